import numpy as np
import pytest
from scipy.special import eval_legendre

from prtar.lighting import sh
from prtar.sg import grids

# reference: Gauss–Legendre(cos θ) × uniform-φ product rule, exact for these polynomials
QUADRATURE_TOLERANCE = 1e-10
# closed-form SG projection vs a 1024×2048 pixel quadrature (its own error ~1e-4 of the largest)
SG_PROJECTION_TOLERANCE = 2e-3


def _gauss_grid(n=24):
    z, w = np.polynomial.legendre.leggauss(n)
    phi = 2 * np.pi * (np.arange(2 * n) + 0.5) / (2 * n)
    r = np.sqrt(1 - z**2)
    d = np.stack(
        np.broadcast_arrays(r[:, None] * np.cos(phi), r[:, None] * np.sin(phi), z[:, None]), -1
    )
    return d.reshape(-1, 3), np.repeat(w * np.pi / n, 2 * n)


def test_orthonormal():
    d, w = _gauss_grid()
    b = sh.sh_basis(d, 6)
    np.testing.assert_allclose((b * w[:, None]).T @ b, np.eye(36), atol=QUADRATURE_TOLERANCE)


def test_closed_forms(rng):
    d = rng.normal(size=(50, 3))
    d /= np.linalg.norm(d, axis=1, keepdims=True)
    x, y, z = d.T
    b = sh.sh_basis(d, 3)
    # reference: standard real SH tables (e.g. Sloan, "Stupid SH tricks", 2008, without CS phase)
    np.testing.assert_allclose(b[:, 0], 0.5 / np.sqrt(np.pi))
    np.testing.assert_allclose(b[:, 1], np.sqrt(3 / (4 * np.pi)) * y)
    np.testing.assert_allclose(b[:, 2], np.sqrt(3 / (4 * np.pi)) * z)
    np.testing.assert_allclose(b[:, 3], np.sqrt(3 / (4 * np.pi)) * x)
    np.testing.assert_allclose(b[:, 6], np.sqrt(5 / (16 * np.pi)) * (3 * z**2 - 1))
    np.testing.assert_allclose(b[:, 4], 0.5 * np.sqrt(15 / np.pi) * x * y)


def test_cosine_zonal_against_quadrature():
    t, w = np.polynomial.legendre.leggauss(60)
    t, w = 0.5 * (t + 1), 0.5 * w  # [0, 1]
    for l, a in enumerate(sh.cosine_zonal(9)):
        # reference: Â_l = 2π ∫_0^1 t P_l(t) dt (Funk–Hecke)
        assert abs(a - 2 * np.pi * np.sum(w * t * eval_legendre(l, t))) < QUADRATURE_TOLERANCE


def test_irradiance_of_constant_and_linear_light():
    h, w = 64, 128
    d = grids.equirect_directions(h, w).reshape(-1, 3)
    wt = grids.equirect_solid_angles(h, w).reshape(-1)
    a = np.array([0.3, -0.2, 0.5])
    light = 1.0 + d @ a  # bands 0 and 1 only: SH-L2 irradiance is exact
    n = grids.fibonacci_directions(50)
    got = sh.irradiance(sh.project(light, d, wt, 3), n)
    # reference: E(n) = π + (2π/3) a·n (Funk–Hecke, exact)
    np.testing.assert_allclose(got, np.pi + 2 * np.pi / 3 * n @ a, rtol=2e-3)


@pytest.mark.parametrize("sharpness", [0.5, 5.0, 200.0])
def test_sg_coefficients_match_quadrature(sharpness):
    from prtar.sg import grids

    axes = np.array([[0.3, -0.5, 0.81], [-0.9, 0.1, -0.42]])
    axes /= np.linalg.norm(axes, axis=1, keepdims=True)
    lam = np.array([sharpness, 2.0 * sharpness])
    amp = np.array([[1.0, 0.5, 0.2], [0.3, 0.3, 0.9]])
    closed = sh.sg_coefficients(axes, lam, amp, 3)
    # reference: pixel quadrature of the evaluated mixture on a 1024×2048 map
    d = grids.equirect_directions(1024, 2048).reshape(-1, 3)
    w = grids.equirect_solid_angles(1024, 2048).reshape(-1)
    values = np.exp(lam[None, :] * (d @ axes.T - 1.0)) @ amp
    quadrature = sh.project(values, d, w, 3)
    scale = np.abs(quadrature).max()
    np.testing.assert_allclose(closed, quadrature, atol=SG_PROJECTION_TOLERANCE * scale)


def test_rotation_matrix_rotates_a_projection():
    from scipy.spatial.transform import Rotation

    rotation = Rotation.from_euler("xyz", [20, -35, 70], degrees=True).as_matrix()
    d, w = _gauss_grid(24)
    f = np.exp(3.0 * (d @ np.array([0.6, 0.0, 0.8]) - 1.0)) + d[:, 0] ** 2  # band-limited-ish
    c = sh.project(f, d, w, 3)
    # reference: projection of the rotated function f(Rᵀ ω) by the same quadrature
    f_rotated = np.exp(3.0 * ((d @ rotation) @ np.array([0.6, 0.0, 0.8]) - 1.0)) + (
        (d @ rotation)[:, 0] ** 2
    )
    np.testing.assert_allclose(
        sh.rotation_matrix(rotation, 3) @ c, sh.project(f_rotated, d, w, 3), atol=1e-8
    )
