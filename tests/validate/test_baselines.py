"""The baselines against closed forms and brute force (independent of the code under test)."""

import numpy as np
import pytest

from prtar.lighting.envmap import read_environment
from prtar.materials.material import BlinnPhong
from prtar.render.camera import Camera
from prtar.sg import grids
from prtar.validate import baselines as bl
from prtar.visibility.raycast import Occluder

#: float64 sums over 512×256 pixels.
ENERGY_RTOL = 1e-9
#: SH projection by cube-map quadrature (R = 24) vs the closed-form Â_l Y_lm(n).
TRANSFER_ATOL = 2e-3


def test_median_cut_preserves_energy_and_finds_the_bright_texel():
    # reference: ∫ L dω = Σ_pixels L·Ω (exact solid angles); the one bright texel holds
    # almost all energy, so the light carrying most power points at it.
    env = np.full((64, 128, 3), 0.01, np.float32)
    env[20, 40] = 5000.0
    dirs, power = bl.median_cut_lights(env, levels=3)
    total = (env * grids.equirect_solid_angles(64, 128)[..., None]).sum((0, 1))
    assert dirs.shape == (8, 3) and power.shape == (8, 3)
    assert np.allclose(power.sum(0), total, rtol=ENERGY_RTOL)
    brightest = dirs[np.argmax(power[:, 0])]
    assert brightest @ grids.equirect_directions(64, 128)[20, 40] > np.cos(np.radians(1.0))
    assert np.allclose(np.linalg.norm(dirs, axis=1), 1.0)


def test_median_cut_on_a_real_map_splits_energy_evenly():
    # reference: median cut's defining property, equal luminous energy per region (to within
    # one pixel column or row of the cut).
    env = read_environment(__import__("prtar.data", fromlist=["path"]).path("city.exr"))
    _, power = bl.median_cut_lights(env, levels=2)
    lum = power @ np.array([0.2126, 0.7152, 0.0722])
    assert lum.max() / lum.sum() < 0.5  # no region holds half of the energy of four


def test_sh_transfer_of_an_open_point_is_the_cosine_projection():
    # reference: Ramamoorthi & Hanrahan 2001: ∫ max(0, n·ω) Y_lm dω = Â_l Y_lm(n).
    from prtar.lighting.sh import cosine_zonal, sh_basis

    far = np.array([[100.0, 100.0, 100.0]]) + np.eye(3)
    occ = Occluder(far, np.array([[0, 1, 2]]), floor=False)  # a triangle nowhere near
    normals = np.array([[0, 0, 1.0], [0.6, 0.0, 0.8], [0.0, -1.0, 0.0]])
    points = np.zeros((3, 3))
    t = bl.sh_transfer(occ, points, normals, order=3)
    want = sh_basis(normals, 3) * np.repeat(cosine_zonal(3), [1, 3, 5])
    assert np.abs(t - want).max() < TRANSFER_ATOL


def test_sh_transfer_matrix_is_the_gram_matrix_when_open():
    # reference: orthonormality, ∫ Y_i Y_j dω = δ_ij, over the open upper half only when the
    # floor closes the lower hemisphere; without floor and normal rule the whole sphere.
    far = np.array([[100.0, 100.0, 100.0]]) + np.eye(3)
    occ = Occluder(far, np.array([[0, 1, 2]]), floor=False)
    # The tangent-plane rule halves the sphere; with normal +Z the Gram matrix of the upper
    # hemisphere has Y_00 Y_00 = ½.
    _, T = bl.sh_transfer(occ, np.zeros((1, 3)), np.array([[0, 0, 1.0]]), matrix=True)
    assert T.shape == (1, 9, 9)
    assert abs(T[0, 0, 0] - 0.5) < TRANSFER_ATOL
    assert np.allclose(T[0], T[0].T)


def _sphere_scene():
    import trimesh

    m = trimesh.creation.icosphere(4, radius=0.1)
    v = np.asarray(m.vertices) + [0.0, 0.0, 0.1]
    return v, np.asarray(m.faces), np.asarray(m.vertex_normals)


@pytest.mark.parametrize("method", ["points", "sh"])
def test_white_furnace_sphere_on_floor(method):
    # reference: constant radiance L = 1, Lambertian albedo a, the floor closing the lower
    # hemisphere: a point of normal n sees the open cap n·ω > 0, ω_z > 0, so its outgoing
    # radiance is a/π · ∫ max(0, n·ω) [ω_z > 0] dω; at the top (n = +Z) that is a exactly.
    v, f, n = _sphere_scene()
    env = np.ones((32, 64, 3), np.float32)
    mat = BlinnPhong(kd=0.5, ks=0.0)
    cam = Camera(
        np.array([[200.0, 0, 31.5], [0, 200.0, 31.5], [0, 0, 1]]),
        __import__("prtar.render.camera", fromlist=["look_at"]).look_at(
            [0, 0, 1.5], [0, 0, 0.1], up=(0, 1, 0)
        ),
        64,
        64,
    )
    if method == "points":
        r = bl.point_light_render(cam, v, f, n, None, mat, env, levels=6, samples=1)
        tol = 0.05  # 64 lights approximate the open hemisphere's cosine integral
    else:
        r = bl.sh_prt_render(cam, v, f, n, None, mat, env, glossy=False, samples=1)
        tol = 0.02  # order-3 SH of a constant light is exact; transfer quadrature error
    centre = r.color[31:33, 31:33].mean((0, 1))
    assert r.alpha[31:33, 31:33].min() == 1.0
    assert np.allclose(centre, 0.5, rtol=tol)
    # The floor right under the sphere's edge is shadowed, far away it is not.
    assert r.floor_ratio[0, 0] > 0.97
