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
# a detected lamp's axis against the disk's centre (the working map's pixels are 0.7°)
LAMP_AXIS_TOLERANCE_DEGREES = 0.5
# its power against the disk's excess power (same pixels: only the background estimate differs)
LAMP_POWER_TOLERANCE = 0.02
# its sharpness against the disk's spread (pixelisation of a 2° disk on 0.7° pixels)
LAMP_SHARPNESS_TOLERANCE = 0.25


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
    n = grids.fibonacci_directions(20)
    np.testing.assert_allclose(fit.map_irradiance(np.ones((32, 64, 3)), n), np.pi, rtol=1e-3)


def test_recovers_a_synthetic_sg_light():
    axes = np.array([[0.3, 0.2, 0.93], [-0.8, 0.1, 0.59], [0.0, -0.6, -0.8]])
    axes /= np.linalg.norm(axes, axis=1, keepdims=True)
    truth = SGArray(
        axes, np.array([60.0, 8.0, 2.0]), np.array([[40, 35, 30], [2, 2, 3], [0.3, 0.3, 0.2]])
    )
    env = truth.evaluate(grids.equirect_directions(128, 256).reshape(-1, 3)).reshape(128, 256, 3)
    result = fit.fit_sg(env, lobes=4)
    n = grids.fibonacci_directions(400)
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
    n = grids.fibonacci_directions(500)
    reference = fit.map_irradiance(env, n)
    result = fit.fit_sg(env)
    sg_error = fit.relative_rms(fit.sg_irradiance(result.lobes, n), reference)
    assert sg_error <= _sh2_error(env, n, reference)
    assert len(result.lobes) <= fit.MAX_LOBES and np.all(result.lobes.amplitude >= 0)
    # directional detail: at least one lobe sharper than SH-L2 can represent (λ ≫ 3)
    assert result.lobes.sharpness.max() > 20


def test_warm_start_tracks_a_change():
    env = _small("sunset")
    n = grids.fibonacci_directions(300)
    cold = fit.fit_sg(env)
    rotated = np.roll(env, 3, axis=1)  # the light turned by 3 columns (~17°)
    warm = fit.fit_sg(rotated, previous=cold.lobes, previous_lamps=cold.lamps)
    assert warm.iterations <= fit.WARM_ITERATIONS
    reference = fit.map_irradiance(rotated, n)
    assert fit.relative_rms(fit.sg_irradiance(warm.lobes, n), reference) <= _sh2_error(
        rotated, n, reference
    )


def test_bad_lobe_count():
    for bad in (0, fit.MAX_LOBES + 1):
        with pytest.raises(ValueError):
            fit.fit_sg(np.ones((32, 64, 3)), lobes=bad)


def test_lobe_count_chosen_by_error():
    n = grids.fibonacci_directions(500)
    # a map that is two broad lobes: the first count already meets the target
    axes = np.array([[0.0, 0.0, 1.0], [1.0, 0.0, 0.0]])
    simple = SGArray(axes, np.array([3.0, 5.0]), np.array([[2.0, 2.0, 2.0], [1.0, 0.8, 0.5]]))
    env = simple.evaluate(grids.equirect_directions(64, 128).reshape(-1, 3)).reshape(64, 128, 3)
    easy = fit.fit_sg(env)
    assert len(easy.lobes) == fit.START_LOBES
    # a real sky: the count grows until the error target is met (or the cap), and beats the
    # first count
    env = _small("sunset")
    # reference: brute-force quadrature of the map (every pixel)
    reference = fit.map_irradiance(env, n)
    chosen = fit.fit_sg(env)
    target = max(fit.SH_ERROR_FRACTION * chosen.sh2_error, fit.ERROR_FLOOR)
    assert chosen.irradiance_error <= target or len(chosen.lobes) == fit.MAX_LOBES
    assert len(chosen.lobes) > fit.START_LOBES
    error = fit.relative_rms(fit.sg_irradiance(chosen.lobes, n), reference)
    assert error <= _sh2_error(env, n, reference)
    fixed = fit.fit_sg(env, lobes=fit.START_LOBES)
    assert error < fit.relative_rms(fit.sg_irradiance(fixed.lobes, n), reference)


def _two_lamp_map(height=256, radius_deg=2.0, sky=0.5, lamp=2000.0):
    """A dim sky and two round lamps 90° apart (45° up, azimuths 0° and 90°)."""
    d = grids.equirect_directions(height, 2 * height)
    env = np.full(d.shape, sky) * (1.0 + 0.3 * d[..., 2:3])
    e = np.radians(45.0)
    centres = np.array([[np.cos(e), 0.0, np.sin(e)], [0.0, np.cos(e), np.sin(e)]])
    inside = [d @ c > np.cos(np.radians(radius_deg)) for c in centres]
    for mask in inside:
        env[mask] = lamp
    return env.astype(np.float32), centres, inside


def test_two_lamps_get_sharp_lobes_of_their_own():
    radius = np.radians(2.0)
    env, centres, inside = _two_lamp_map(radius_deg=2.0)
    lamps, smooth = fit.detect_lamps(env)
    assert len(lamps) == 2
    omega = grids.equirect_solid_angles(*env.shape[:2])
    for c, mask in zip(centres, inside, strict=True):
        j = int(np.argmax(lamps.axes @ c))
        angle = np.degrees(np.arccos(np.clip(lamps.axes[j] @ c, -1, 1)))
        assert angle < LAMP_AXIS_TOLERANCE_DEGREES
        # reference: the lamp's excess power over the sky, by pixel quadrature
        excess = ((env[mask] - smooth[mask]) * omega[mask][:, None]).sum(axis=0)
        power = lamps.integral()[j]
        np.testing.assert_allclose(power, excess, rtol=LAMP_POWER_TOLERANCE)
        # reference: a uniform disk of angular radius r has E[1 − cos] = (1 − cos r)/2
        expected = 1.0 / ((1.0 - np.cos(radius)) / 2.0)
        assert abs(lamps.sharpness[j] / expected - 1.0) < LAMP_SHARPNESS_TOLERANCE
    assert smooth.max() < 2.0, "the lamps' pixels are replaced by the sky"
    result = fit.fit_sg(env)
    assert result.lamps == 2
    assert np.all(result.lobes.sharpness[:2] > fit.MAX_SHARPNESS)
    n = grids.fibonacci_directions(500)
    # reference: brute-force quadrature of the map
    reference = fit.map_irradiance(env, n)
    error = fit.relative_rms(fit.sg_irradiance(result.lobes, n), reference)
    assert error <= _sh2_error(env, n, reference) and error < SYNTHETIC_IRRADIANCE_TOLERANCE
