import math

import numpy as np
import pytest

from prtar.ar import evaluate, synthetic
from prtar.ar.markers import square_object_points
from prtar.ar.pose import (
    HOLD_FRAMES,
    OneEuroFilter,
    PoseFilter,
    choose_pose,
    pose_matrix,
    rotation_angle,
    solve_pnp,
)
from prtar.ar.synthetic import default_camera_matrix
from prtar.render.camera import look_at

# Targets on the synthetic sequence (reference: its known poses and intrinsics). Measured
# here: corner error ~0.2 px, pose error ~1.5 mm / ~0.15°, still jitter ~0.02 mm / ~0.01°
# (docs/accuracy.md, section AR).
MAX_MEAN_CORNER_PX = 0.5
MAX_MEAN_REPROJECTION_PX = 0.5
MAX_MEAN_TRANSLATION_MM = 5.0
MAX_MEAN_ROTATION_DEG = 0.5
MAX_STILL_JITTER_MM = 0.5
MAX_STILL_JITTER_DEG = 0.05


@pytest.fixture(scope="module")
def tracked(sequence):
    return evaluate.tracking_errors(sequence)


def test_corner_error_against_the_true_projection(sequence):
    # reference: the true marker corners projected with the sequence's known pose and K
    err = evaluate.corner_errors(sequence, "subpix")
    assert err["detected"] == 1.0
    assert err["mean_px"] <= MAX_MEAN_CORNER_PX


def test_pose_and_reprojection_error(sequence, tracked):
    ok = tracked["status"] == "tracked"
    assert np.array_equal(ok, sequence.marker_visible)  # seen exactly when fully in view
    assert np.nanmean(tracked["reprojection_px"]) <= MAX_MEAN_REPROJECTION_PX
    assert np.mean(tracked["translation_mm"][ok]) <= MAX_MEAN_TRANSLATION_MM
    assert np.mean(tracked["rotation_deg"][ok]) <= MAX_MEAN_ROTATION_DEG
    assert np.mean(tracked["raw_rotation_deg"][ok]) <= MAX_MEAN_ROTATION_DEG


def test_still_camera_gives_a_still_object(tracked):
    assert tracked["still_jitter_mm"] <= MAX_STILL_JITTER_MM
    assert tracked["still_jitter_deg"] <= MAX_STILL_JITTER_DEG


def test_marker_leaving_the_view_holds_then_stops_then_returns(sequence, tracked):
    status = tracked["status"]
    away = np.flatnonzero(sequence.segments == "away")
    lost_run = [i for i in away if not sequence.marker_visible[i]]
    assert len(lost_run) > HOLD_FRAMES  # the sequence really tests the policy
    first = lost_run[0]
    assert list(status[first : first + HOLD_FRAMES]) == ["held"] * HOLD_FRAMES
    assert status[first + HOLD_FRAMES] == "lost"
    assert status[away[-1]] == "tracked"  # reacquired
    # held frames are drawn (at a predicted pose), the first lost one is not
    tracker = evaluate.MarkerTracker(sequence.target, sequence.camera_matrix)
    drawn = [
        tracker.update(f, t).marker_to_camera
        for f, t in zip(sequence.frames, sequence.timestamps, strict=True)
    ]
    assert all(drawn[i] is not None for i in range(first, first + HOLD_FRAMES))
    assert drawn[first + HOLD_FRAMES] is None


def test_extrapolate_continues_a_steady_motion_exactly():
    # reference: poses turning at a constant rate about the camera (a pan) and sliding at a
    # constant velocity (a dolly): k steps of it are the k-th pose
    from prtar.ar.pose import extrapolate, pose_matrix

    start = look_at([0.2, -0.3, 0.4], [0.0, 0.0, 0.0])
    pan = pose_matrix([0.0, 0.03, 0.01], [0.0, 0.0, 0.0])
    dolly = pose_matrix([0.0, 0.0, 0.0], [0.01, 0.0, -0.02])
    for step in (pan, dolly):
        poses = [np.linalg.matrix_power(step, k) @ start for k in range(6)]
        for k in (1, 2, 3):
            np.testing.assert_allclose(extrapolate(poses[0], poses[1], k), poses[1 + k], atol=1e-12)
        np.testing.assert_allclose(extrapolate(poses[0], poses[1], 0), poses[1], atol=1e-12)


def test_held_frames_follow_the_video_as_the_camera_pans():
    # reference: the true poses of a synthetic pan that takes the marker out of view; the
    # object's centre (4 cm above the marker) as seen along the drawn pose against the true
    # one, in degrees from the camera, for each held frame: predicted from the last motion
    # against the last pose kept still (the object then stands still on the screen and the
    # room slides past it)
    poses, segments = synthetic.trajectory(n_orbit=4, n_still=4, n_away=60)
    seq = synthetic.generate(
        "city", poses=poses[:22], segments=segments[:22], seed=1, width=320, height=240
    )
    centre = np.array([0.0, 0.0, 0.04, 1.0])

    def angle_deg(a, b):
        a, b = (a @ centre)[:3], (b @ centre)[:3]
        return np.degrees(np.arccos(np.clip(a @ b / np.linalg.norm(a) / np.linalg.norm(b), -1, 1)))

    errors = {}
    for predicted in (True, False):
        tracker = evaluate.MarkerTracker(seq.target, seq.camera_matrix)
        if not predicted:
            tracker.predict = lambda t, tracker=tracker: tracker._last.copy()
        errors[predicted] = []
        for i, (f, t) in enumerate(zip(seq.frames, seq.timestamps, strict=True)):
            r = tracker.update(f, t)
            if r.status == "held" and seq.segments[i] == "away":
                errors[predicted].append(angle_deg(r.marker_to_camera, seq.marker_to_camera[i]))
    assert len(errors[True]) == HOLD_FRAMES
    # each held frame at most half as far off as the still pose, which slides away
    assert all(p <= 0.5 * s for p, s in zip(errors[True], errors[False], strict=True)), errors
    assert errors[False][-1] > 10  # the pan is fast enough for the still pose to slide


def test_ippe_square_recovers_an_exact_pose():
    # reference: corners projected from a known pose, no noise
    k = default_camera_matrix()
    truth = look_at([0.2, -0.3, 0.4], [0.0, 0.0, 0.0])
    obj = square_object_points(0.15)
    cam = obj @ truth[:3, :3].T + truth[:3, 3]
    uv = (cam @ k.T)[:, :2] / cam[:, 2:]
    best = solve_pnp(obj, uv, k)[0]
    np.testing.assert_allclose(best.matrix, truth, atol=1e-6)
    assert best.error < 1e-6


def test_ambiguity_rule_keeps_the_pose_nearest_the_previous(rng):
    # A 5 cm marker 1.5 m away, tilted 20°, 0.3 px corner noise: the two IPPE solutions
    # reproject about equally well, and the lowest-error one is often the mirrored pose.
    # reference: the known pose; "wrong" = the chosen solution is the one farther from it.
    k = default_camera_matrix()
    tilt = math.radians(20)
    truth = look_at([0.0, -1.5 * math.sin(tilt), 1.5 * math.cos(tilt)], [0.0, 0.0, 0.0])
    obj = square_object_points(0.05)
    cam = obj @ truth[:3, :3].T + truth[:3, 3]
    uv = (cam @ k.T)[:, :2] / cam[:, 2:]
    wrong_by_error = wrong_by_rule = 0
    for _ in range(200):
        candidates = solve_pnp(obj, uv + rng.normal(0, 0.3, uv.shape), k)
        assert len(candidates) == 2
        near = min(candidates, key=lambda c: rotation_angle(c.matrix, truth))
        wrong_by_error += candidates[0] is not near
        chosen, _ = choose_pose(candidates, truth)
        wrong_by_rule += chosen is not near
    assert wrong_by_error > 40  # the case is genuinely ambiguous
    assert wrong_by_rule <= 3


def test_one_euro_removes_jitter_and_follows_a_step(rng):
    # With beta = 0 it is exponential smoothing, α = 1/(1 + τ/Δt), τ = 1/(2π f_c);
    # reference: white noise std shrinks by sqrt(α / (2 − α)) (closed form).
    f = OneEuroFilter(min_cutoff=1.0, beta=0.0)
    t = np.arange(3000) / 30.0
    noisy = 1.0 + rng.normal(0, 0.01, t.size)
    out = np.array([f(np.array([x]), s)[0] for x, s in zip(noisy, t, strict=True)])
    alpha = 1.0 / (1.0 + 30.0 / (2 * np.pi))
    expected = np.sqrt(alpha / (2 - alpha))
    assert np.std(out[60:]) / np.std(noisy[60:]) == pytest.approx(expected, rel=0.1)
    t = t[:300]
    f.reset()
    step = np.array([f(np.array([0.0 if s < 1 else 1.0]), s)[0] for s in t])
    assert abs(step[-1] - 1.0) < 1e-3  # converges, no overshoot
    assert np.all(np.diff(step) >= -1e-12)


def test_pose_filter_passes_a_constant_pose_and_keeps_rotations_proper():
    pose = pose_matrix(np.array([0.3, -0.2, 0.1]), np.array([0.01, 0.02, 0.5]))
    f = PoseFilter()
    for i in range(10):
        out = f(pose, i / 30.0)
    np.testing.assert_allclose(out, pose, atol=1e-9)
    flipped = pose.copy()  # same rotation reached through −q must not swing the filter
    out = f(flipped, 11 / 30.0)
    np.testing.assert_allclose(np.linalg.det(out[:3, :3]), 1.0, atol=1e-9)


#: Corners found in the search box around the last frame's marker against the whole frame's
#: (the same detector on the same pixels: measured 0 px on the synthetic sequence)
REGION_CORNER_PX = 1e-3


def test_search_box_finds_the_whole_frames_corners(sequence):
    from prtar.ar.pose import MarkerTracker

    trackers = {
        region: MarkerTracker(sequence.target, sequence.camera_matrix, region=region)
        for region in (True, False)
    }
    boxed = 0
    for i, (frame, t) in enumerate(zip(sequence.frames, sequence.timestamps, strict=True)):
        boxed += trackers[True]._search_box(frame.shape) is not None
        a, b = (trackers[r].update(frame, t) for r in (True, False))
        assert a.status == b.status, i
        if a.status == "tracked":
            assert np.abs(a.corners - b.corners).max() <= REGION_CORNER_PX, i
            np.testing.assert_allclose(a.marker_to_camera, b.marker_to_camera, atol=1e-6)
    assert boxed > len(sequence.frames) // 2  # the box was used on most frames
