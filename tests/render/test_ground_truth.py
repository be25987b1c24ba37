"""The brute-force integrator on cases with exact answers."""

import numpy as np

from prtar.render import ground_truth
from prtar.render.camera import Camera
from tests.render import scenes

#: equirectangular quadrature of a cosine-weighted hemisphere at 48 × 96 (relative)
QUADRATURE_REL_TOL = 2e-3


def test_ground_truth_white_furnace_and_open_floor():
    from prtar.materials.material import BlinnPhong

    plate = scenes.flat_plate()
    albedo = np.array([0.9, 0.6, 0.3])
    cam = Camera.orbit(45.0, 50.0, 1.5, width=24, height=18)
    out = ground_truth.render(
        plate, scenes.constant_light(2.0), BlinnPhong(kd=albedo, ks=0.0), cam, quadrature=(48, 96)
    )
    covered = out["alpha"] == 1
    assert covered.sum() > 50
    # reference: a constant radiance L over an open hemisphere gives irradiance π L → a L
    np.testing.assert_allclose(
        out["color"][covered],
        np.broadcast_to(2.0 * albedo, (covered.sum(), 3)),
        rtol=QUADRATURE_REL_TOL,
    )
    assert np.all(out["specular"] == 0)
    floor = out["alpha"] == 0
    # the plate is 1 mm thick: only floor right at its edge loses sky
    assert floor.sum() > 50 and np.median(out["floor_ratio"][floor]) > 0.999


def test_environment_quadrature_preserves_the_integral(rng):
    env = rng.uniform(0, 1, (64, 128, 3)).astype(np.float32)
    from prtar.sg import grids

    full = (env * grids.equirect_solid_angles(64, 128)[..., None]).sum(axis=(0, 1))
    for size in ((16, 32), (20, 40)):  # an exact block average and a bilinear resample
        dirs, weights, radiance = ground_truth.environment_quadrature(env, *size)
        assert dirs.shape == (size[0] * size[1], 3) and np.isclose(weights.sum(), 4 * np.pi)
        tol = 1e-5 if size == (16, 32) else 0.02
        np.testing.assert_allclose((radiance * weights[:, None]).sum(axis=0), full, rtol=tol)


def test_psnr():
    ref = np.zeros((4, 4))
    ref[0, 0] = 2.0
    est = ref.copy()
    est[1, 1] = 0.2
    value, max_error = ground_truth.psnr(est, ref)
    # reference: by hand — MSE = 0.04 / 16, peak 2 → 10 log10(4 / 0.0025) = 32.04 dB
    np.testing.assert_allclose(value, 10 * np.log10(4 / 0.0025))
    np.testing.assert_allclose(max_error, 0.2)
    assert ground_truth.psnr(ref, ref)[0] == np.inf
