"""Exposure and white balance from the marker's paper, against the synthetic camera's truth."""

import cv2
import numpy as np
import pytest

from prtar.ar import exposure, synthetic
from prtar.ar.markers import MarkerTarget

# the goal: object brightness error after a 1-stop change
MAX_BRIGHTNESS_ERROR = 0.03
#: frames after the change before the error is counted (the tracker jumps at once)
SETTLE_FRAMES = 1
#: the SG light's irradiance error on the floor normal (docs/accuracy.md: ≤ 1.3 % on the
#: sample HDRIs) is part of what the fit absorbs; the test's light is the city HDRI's fit.
WHITE_BALANCE = (1.0, 0.9, 0.78)


@pytest.fixture(scope="module")
def changing_camera():
    """A still camera and a slow orbit whose camera drops one stop and re-balances white
    at frame 6, with a dark 'shadow' laid over a quarter of the paper ring."""
    poses, segments = synthetic.trajectory(n_orbit=8, n_still=4, n_away=0)
    gains = synthetic.exposure_change(len(poses), at=6, stops=-1.0, white_balance=WHITE_BALANCE)
    seq = synthetic.generate("city", poses=poses, segments=segments, seed=5, gains=gains)
    return seq


def _shadowed(frame, pose, k, target):
    """The frame with the paper left of the marker darkened to 40 % (linear), like the
    object's cast shadow falling on part of the ring."""
    from prtar.ar.compose import linear_to_srgb8, srgb8_to_linear

    s = target.size
    quad = np.array([[-0.8 * s, -0.8 * s, 0], [-0.5 * s, -0.8 * s, 0], [-0.5 * s, 0.8 * s, 0]])
    quad = np.vstack([quad, [-0.8 * s, 0.8 * s, 0]])
    cam = quad @ pose[:3, :3].T + pose[:3, 3]
    uv = (cam @ k.T)[:, :2] / (cam @ k.T)[:, 2:]
    mask = np.zeros(frame.shape[:2], np.uint8)
    cv2.fillConvexPoly(mask, np.rint(uv).astype(np.int32), 1)
    lin = srgb8_to_linear(frame)
    lin[mask > 0] *= 0.4
    return linear_to_srgb8(lin), mask.sum()


def test_exposure_follows_a_one_stop_change_despite_a_shadow(changing_camera):
    from prtar.lighting.light import from_environment

    seq = changing_camera
    light = from_environment(seq.environment, lobes=8)
    tracker = exposure.ExposureTracker(seq.target, light, albedo=0.8)
    k = seq.camera_matrix
    errors, fixed = [], []
    for i, (frame, pose) in enumerate(zip(seq.frames, seq.marker_to_camera, strict=True)):
        shaded, area = _shadowed(frame, pose, k, seq.target)
        assert area > 200  # the 'shadow' covers part of the paper in every frame
        found = tracker.update(shaded, pose, k)
        # reference: the synthetic camera's true display-linear factor for this frame
        truth = seq.exposure * seq.gains[i]
        if i >= 6 + SETTLE_FRAMES or i < 6:
            errors.append(np.abs(found / truth - 1.0))
            fixed.append(np.abs(seq.exposure / truth - 1.0))  # today's fixed exposure
    errors = np.array(errors)
    assert errors.max() <= MAX_BRIGHTNESS_ERROR, errors.max(axis=0)
    assert np.max(fixed) > 0.5  # the fixed exposure is off by the whole stop


def test_measure_rejects_shadow_saturation_and_too_few_samples():
    from prtar.ar.compose import linear_to_srgb8

    reference = np.array([0.2, 0.2, 0.2])
    lit = linear_to_srgb8(np.full((60, 3), 0.5, np.float32))
    shadow = linear_to_srgb8(np.full((30, 3), 0.2, np.float32))
    burnt = np.full((30, 3), 255, np.uint8)
    found = exposure.measure_exposure(np.vstack([lit, shadow, burnt]), reference)
    # reference: the lit samples' exact sRGB decode (IEC 61966-2-1) over the reference
    from prtar.color import srgb_to_linear

    np.testing.assert_allclose(found, srgb_to_linear(lit[0] / 255.0) / 0.2, rtol=1e-6)
    assert exposure.measure_exposure(lit[:5], reference) is None
    assert exposure.measure_exposure(burnt, reference) is None


def test_ring_points_lie_on_the_paper_outside_the_marker():
    target = MarkerTarget(size=0.1)
    pts = exposure.ring_points(target)
    assert pts.shape[1] == 3 and np.all(pts[:, 2] == 0)
    beyond = np.max(np.abs(pts[:, :2]), axis=1) - 0.05
    # reference: the ring (RING, marker sizes) beyond the black edge, inside the 1/4 margin
    assert beyond.min() >= exposure.RING[0] * 0.1 - 1e-12
    assert beyond.max() <= exposure.RING[1] * 0.1 + 1e-12 < 0.25 * 0.1
