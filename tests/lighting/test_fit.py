import numpy as np
import pytest

from prtar import data
from prtar.lighting import envmap, fit, sh
from prtar.sg import grids
from prtar.sg.core import SGArray

# relative change of the finite-difference step when checking the analytic gradient
GRADIENT_TOLERANCE = 1e-5
# irradiance of a map that *is* an SG mixture must be matched closely
SYNTHETIC_IRRADIANCE_TOLERANCE = 0.01
AXIS_TOLERANCE_DEGREES = 3.0


def _small(name, height=64):
    return envmap.resample_equirect(envmap.read_environment(data.path(f"{name}.exr")), height)


def _sh2_error(env, normals, reference):
    c = sh.project_equirect(env, 3)
    return fit.relative_rms(sh.irradiance(c, normals), reference)


def test_gradient_matches_finite_differences():
    problem = fit.prepare(_small("studio"))
    x = fit.initial_lobes(problem, 4)
    x[3::7] += 0.3  # move off the greedy start
    f, g = fit.loss_and_gradient(x, problem, 4)
    eps = 1e-6
    numeric = np.array(
        [
            (
                fit.loss_and_gradient(x + eps * e, problem, 4)[0]
                - fit.loss_and_gradient(x - eps * e, problem, 4)[0]
            )
            / (2 * eps)
            for e in np.eye(len(x))
        ]
    )
    # reference: central differences
    assert np.max(np.abs(g - numeric)) <= GRADIENT_TOLERANCE * np.max(np.abs(numeric))


def test_constant_map_irradiance():
    # reference: ∫ max(0, n·v) dv = π for a unit constant map
    n = fit.fibonacci_directions(20)
    np.testing.assert_allclose(fit.map_irradiance(np.ones((32, 64, 3)), n), np.pi, rtol=1e-3)


def test_recovers_a_synthetic_sg_light():
    axes = np.array([[0.3, 0.2, 0.93], [-0.8, 0.1, 0.59], [0.0, -0.6, -0.8]])
    axes /= np.linalg.norm(axes, axis=1, keepdims=True)
    truth = SGArray(
        axes, np.array([60.0, 8.0, 2.0]), np.array([[40, 35, 30], [2, 2, 3], [0.3, 0.3, 0.2]])
    )
    env = truth.evaluate(grids.equirect_directions(128, 256).reshape(-1, 3)).reshape(128, 256, 3)
    result = fit.fit_sg(env, lobes=4)
    n = fit.fibonacci_directions(400)
    # reference: brute-force quadrature of the map itself
    reference = fit.map_irradiance(env, n)
    assert (
        fit.relative_rms(fit.sg_irradiance(result.lobes, n), reference)
        < SYNTHETIC_IRRADIANCE_TOLERANCE
    )
    brightest = result.lobes.axes[np.argmax(result.lobes.integral().sum(axis=1))]
    assert np.degrees(np.arccos(np.clip(brightest @ axes[0], -1, 1))) < AXIS_TOLERANCE_DEGREES
    assert np.all(result.lobes.amplitude >= 0)


@pytest.mark.parametrize("name", ["city", "studio"])
def test_at_least_as_good_as_sh2(name):
    env = _small(name)
    n = fit.fibonacci_directions(500)
    reference = fit.map_irradiance(env, n)
    result = fit.fit_sg(env)
    sg_error = fit.relative_rms(fit.sg_irradiance(result.lobes, n), reference)
    assert sg_error <= _sh2_error(env, n, reference)
    assert len(result.lobes) == fit.DEFAULT_LOBES and np.all(result.lobes.amplitude >= 0)
    # directional detail: at least one lobe sharper than SH-L2 can represent (λ ≫ 3)
    assert result.lobes.sharpness.max() > 20


def test_warm_start_tracks_a_change():
    env = _small("sunset")
    n = fit.fibonacci_directions(300)
    cold = fit.fit_sg(env)
    rotated = np.roll(env, 3, axis=1)  # the light turned by 3 columns (~17°)
    warm = fit.fit_sg(rotated, previous=cold.lobes)
    assert warm.iterations <= fit.WARM_ITERATIONS
    reference = fit.map_irradiance(rotated, n)
    assert fit.relative_rms(fit.sg_irradiance(warm.lobes, n), reference) <= _sh2_error(
        rotated, n, reference
    )


def test_bad_lobe_count():
    with pytest.raises(ValueError):
        fit.fit_sg(np.ones((32, 64, 3)), lobes=11)
