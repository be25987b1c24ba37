"""The real floor's albedo measured on the camera image (``prtar.ar.floor``), against the
synthetic sequence's own wood floor (its albedo texture is known), and the AR loop drawing
global illumination with it."""

import numpy as np

from prtar.ar import floor, synthetic

#: The pooled estimate against the texture's albedo under the same samples (median per
#: channel): relative error, each channel (measured 1.8, 1.4, 3.0 % for R, G, B: sensor noise,
#: blur across the planks' gaps and the light fit's irradiance E).
ALBEDO_REL_TOL = 0.05


def _truth_at_ring(target) -> np.ndarray:
    """The floor texture's albedo at the ring's points (the median per channel)."""
    texture = synthetic.floor_texture(2.0)
    s = synthetic.texture_to_floor(texture.shape[0] / 4.0, -2.0, 2.0)
    points = floor.ring_points(target, floor.RING, floor.RING_SAMPLES)
    uv = np.linalg.solve(s, np.c_[points[:, :2], np.ones(len(points))].T).T
    i = np.clip(np.floor(uv[:, 1]).astype(int), 0, texture.shape[0] - 1)
    j = np.clip(np.floor(uv[:, 0]).astype(int), 0, texture.shape[1] - 1)
    return np.median(texture[i, j], axis=0)


def test_the_floor_albedo_is_measured_against_the_paper(sequence):
    from prtar import lighting

    light = lighting.from_environment(sequence.environment)
    bare = type("Bare", (), {"floor_points": None})()  # no object: no shadow on the floor
    tracker = floor.FloorAlbedoTracker(sequence.target, bare, light, np.eye(4))
    found = []
    for i in np.flatnonzero(sequence.marker_visible):
        exposure = sequence.exposure * (1.0 if sequence.gains is None else sequence.gains[i])
        value = tracker.update(
            sequence.frames[i],
            sequence.marker_to_camera[i],
            np.broadcast_to(exposure, (3,)),
            sequence.camera_matrix,
        )
        if value is not None:
            found.append(value)
    assert found and tracker.albedo is not None
    # the estimate settles: a handful of changes passed on, not one a frame
    assert len(found) <= 4
    truth = _truth_at_ring(sequence.target)
    error = np.abs(tracker.albedo / truth - 1.0)
    assert error.max() < ALBEDO_REL_TOL, (tracker.albedo, truth)


def test_no_pose_or_too_few_samples_keeps_the_last_estimate():
    pixels = np.full((floor.MIN_SAMPLES - 1, 3), 120, np.uint8)
    ratio = np.ones((len(pixels), 3))
    assert floor.measure_albedo(pixels, ratio, np.ones(3), np.full(3, np.pi)) is None
    # deep in the object's shadow: dropped
    pixels = np.full((64, 3), 120, np.uint8)
    assert floor.measure_albedo(pixels, np.full((64, 3), 0.3), np.ones(3), np.ones(3)) is None
    # a bright reading is no diffuse albedo above MAX_ALBEDO
    value = floor.measure_albedo(pixels, np.ones((64, 3)), np.ones(3), np.full(3, 0.01))
    assert np.all(value == floor.MAX_ALBEDO)


def test_the_ar_loop_draws_with_the_measured_floor(ar_inputs, tmp_path):
    # the same clip with [floor] albedo = "auto" (the default: measured) and = 0 (the direct
    # light alone): the measured value is in the summary, and its bounce light is drawn
    import re

    from prtar.ar import scene
    from prtar.ar.session import run_ar
    from prtar.ar.video import FrameSource

    d, clip, keep, _ = ar_inputs
    # the clip's exposure is the city's, under which the fixture's brighter sky saturates the
    # sphere: a twentieth of it keeps its shading in range
    text = re.sub(
        r"exposure = ([0-9.e+-]+)",
        lambda m: f"exposure = {float(m.group(1)) / 20:g}",
        (d / "scene.toml").read_text(),
    )
    runs = {}
    # a white dielectric (the fixture's asset has no glTF material: glTF's default is a metal,
    # which no diffuse bounce light shows on)
    text += "\n[material]\nbase_color = [0.8, 0.8, 0.8]\nmetallic = 0.0\n"
    for name, section in (("auto", ""), ("direct", "[floor]\nalbedo = 0\n")):
        path = d / f"scene_{name}.toml"
        path.write_text(text + section)
        out = tmp_path / f"{name}.mp4"
        summary = run_ar(scene.load(path), clip, out)
        runs[name] = (summary, [rgb.astype(float) for _, _, rgb in FrameSource(out)])
    measured = runs["auto"][0]["floor_albedo"]
    assert measured is not None and all(0 < v <= floor.MAX_ALBEDO for v in measured)
    assert runs["direct"][0]["floor_albedo"] == [0.0, 0.0, 0.0]
    lit = sum(f.sum() for f in runs["auto"][1])
    dark = sum(f.sum() for f in runs["direct"][1])
    assert lit > dark
