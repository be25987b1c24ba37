"""``prtar ar`` end to end: a real video in, tracking, the real renderer, a video out."""

import json

import cv2
import numpy as np
import pytest

from prtar.ar import compose, scene
from prtar.ar.session import run_ar
from prtar.ar.video import FrameSource, VideoWriter
from prtar.cli import main
from prtar.errors import PrtarError
from tests.ar.conftest import SPHERE_RADIUS

# mp4v round trip of an unchanged frame: mean |difference| in 8-bit levels (measured ~1).
MAX_CODEC_LEVELS = 4.0
# the sphere's centre pixel must change by at least this much where it is drawn
MIN_DRAWN_LEVELS = 30.0


def _read(path):
    return [rgb for _, _, rgb in FrameSource(path)]


def test_ar_draws_the_object_where_the_marker_is(sequence, ar_inputs):
    d, clip, keep, _ = ar_inputs
    out, poses = d / "out.mp4", d / "poses.json"
    summary = run_ar(scene.load(d / "scene.toml"), clip, out, poses_path=poses)
    assert summary["frames"] == len(keep)
    before, after = _read(clip), _read(out)
    assert len(after) == len(keep)
    records = json.loads(poses.read_text())
    k = sequence.camera_matrix
    for rec, i, a, b in zip(records, keep, before, after, strict=True):
        diff = np.abs(a.astype(float) - b.astype(float))
        if rec["status"] == "lost":
            assert diff.mean() < MAX_CODEC_LEVELS  # nothing drawn
            continue
        # reference: the sphere's centre projected with the TRUE pose; a held frame's
        # (predicted from the last motion) is checked where it puts the sphere in view
        truth = sequence.marker_to_camera[i]
        if rec["status"] == "held":
            truth = np.asarray(rec["marker_to_camera"])
        c = truth[:3, :3] @ [0, 0, SPHERE_RADIUS] + truth[:3, 3]
        u, v = (k @ c)[:2] / c[2]
        if rec["status"] == "held" and not (2 <= u < a.shape[1] - 3 and 2 <= v < a.shape[0] - 3):
            continue  # the prediction carries the sphere out of the frame, as the pan does
        patch = diff[int(v) - 2 : int(v) + 3, int(u) - 2 : int(u) + 3]
        # a held frame's sphere stands on another part of the floor: a lower contrast, still
        # well above the codec's
        least = MIN_DRAWN_LEVELS if rec["status"] == "tracked" else 3 * MAX_CODEC_LEVELS
        assert patch.mean() > least, (i, rec["status"])
    statuses = [r["status"] for r in records]
    assert statuses[:4] == ["tracked"] * 4 and "held" in statuses and "lost" in statuses


@pytest.mark.gl
def test_held_frames_draw_no_line_of_an_earlier_frame(ar_inputs, tmp_path):
    # reference: the same run unbounded (every frame cleared and composited whole): the
    # bounded run's held frames, where the marker has left the view, are the same pixels
    # (no stale 1-pixel line at the object box's edge)
    d, clip, _, _ = ar_inputs
    out = {}
    for bounded in (True, False):
        frames = {}
        run_ar(
            scene.load(d / "scene.toml"),
            clip,
            tmp_path / f"{bounded}.mp4",
            renderer="gl",
            compositor_options={"bounded": bounded},
            on_frame=lambda i, rgb, comp, status, frames=frames: frames.update(
                {i: (status, comp.astype(int))}
            ),
        )
        out[bounded] = frames
    held = [i for i, (status, _) in out[True].items() if status == "held"]
    assert held
    for i in held:
        assert np.abs(out[True][i][1] - out[False][i][1]).max() <= 1, i


@pytest.mark.gl
def test_a_step_left_in_gl_reads_back_as_the_offline_step(ar_inputs):
    # reference: the offline step (prtar ar's: composited and read back in one call); the
    # live window's step (left in the GL target, read back only to record or snapshot)
    # gives the same records, drawn poses and pixels, over tracked, held and lost frames
    from prtar.ar.session import ARSession

    d, clip, _, _ = ar_inputs
    runs = {}
    for read_back in (True, False):
        session = ARSession(scene.load(d / "scene.toml"), renderer="gl", diffuse="auto")
        try:
            poses, images = [], []
            for i, t, rgb in FrameSource(clip):
                step = session.step(i, t, rgb, read_back=read_back)
                assert (step.image is None) == (not read_back and step.pose is not None)
                poses.append(step.pose)
                images.append(session.read(step).copy())
            runs[read_back] = (session.records, poses, images)
        finally:
            session.close()
    (records, poses, images), (live_records, live_poses, live_images) = runs[True], runs[False]
    assert {r["status"] for r in records} == {"tracked", "held", "lost"}
    assert live_records == records
    for a, b in zip(poses, live_poses, strict=True):
        assert (a is None) == (b is None) and (a is None or np.array_equal(a, b))
    for a, b in zip(images, live_images, strict=True):
        np.testing.assert_array_equal(a, b)


def test_ar_command_and_clean_failures(ar_inputs, tmp_path, capsys):
    d, _, _, short = ar_inputs
    out = tmp_path / "o.mp4"
    assert (
        main(["ar", "--scene", str(d / "scene.toml"), "--video", str(short), "-o", str(out)]) == 0
    )
    text = capsys.readouterr().out
    assert "frames" in text and out.is_file()
    # off a terminal the progress is a line per finished step (prtar.progress): one frame
    assert "prtar ar: compositing short.mp4 done, 1/1 (100 %)" in text, text
    blank = tmp_path / "blank.mp4"
    with VideoWriter(blank, 30.0, (320, 240)) as w:
        for _ in range(3):
            w.write(np.full((240, 320, 3), 90, np.uint8))
    none = tmp_path / "none.mp4"
    cases = [
        (blank, "not found in any of 3 frame"),
        (tmp_path / "missing.mp4", "no such video"),
    ]
    for video, message in cases:
        assert (
            main(["ar", "--scene", str(d / "scene.toml"), "--video", str(video), "-o", str(none)])
            == 2
        )
        err = capsys.readouterr().err
        assert message in err and err.count("\n") == 1, err
        assert not none.exists()  # nothing half-written


def test_compositor_leaves_frames_without_a_pose_alone():
    rgb = np.random.default_rng(0).integers(0, 256, (4, 5, 3)).astype(np.uint8)
    c = compose.Compositor.__new__(compose.Compositor)  # no renderer needed for this path
    assert c.frame(rgb, None) is rgb
    np.testing.assert_array_equal(compose.linear_to_srgb8(compose.srgb8_to_linear(rgb)), rgb)
    every = np.arange(256, dtype=np.uint8)
    np.testing.assert_array_equal(compose.linear_to_srgb8(compose.srgb8_to_linear(every)), every)
    # reference: the IEC 61966-2-1 formula, rounded (the table is within one level)
    from prtar.ar.synthetic import srgb_encode

    x = np.random.default_rng(1).random(100_000).astype(np.float32)
    exact = np.rint(srgb_encode(x) * 255.0)
    assert np.max(np.abs(compose.linear_to_srgb8(x).astype(float) - exact)) <= 1.0


def test_scene_without_calibration_or_asset_is_refused(tmp_path, ar_inputs):
    _, clip, _, _ = ar_inputs
    p = tmp_path / "s.toml"
    p.write_text("[light]\nkind = 'environment'\npath = 'x.exr'\n")
    with pytest.raises(PrtarError, match="calibration"):
        run_ar(scene.load(p), clip, tmp_path / "o.mp4")
    _ = cv2  # OpenCV reads/writes every video here


def test_numpy_fallback_draws_the_same_object_as_gl(sequence, ar_inputs):
    # The two renderers are compared in detail by tests/render; here: the compositor's
    # fallback path draws the sphere where the GL path does, on a small frame.
    from prtar import visibility
    from prtar.ar.session import load_material
    from prtar.lighting.light import load

    d = ar_inputs[0]
    sc = scene.load(d / "scene.toml")
    asset = visibility.load(d / "sphere.prtar")
    material = load_material(sc, asset)
    light = load(d / "sky.light")
    k = sequence.camera_matrix.copy()
    k[:2] /= 8.0  # 80 × 60 pixels
    k[:2, 2] = [39.5, 29.5]
    frame = cv2.resize(sequence.frames[0], (80, 60), interpolation=cv2.INTER_AREA)
    pose = sequence.marker_to_camera[0]
    outs = {}
    for name in ("numpy", "gl"):
        try:
            c = compose.Compositor(asset, material, light, 80, 60, k, sc.exposure, name, 1)
        except PrtarError as exc:
            pytest.skip(f"no GL here: {exc}")
        assert c.name == name
        outs[name] = c.render(pose)
        drawn = c.frame(frame, pose)
        c.release()
        inside = outs[name]["alpha"] > 0.5
        assert np.abs(drawn.astype(float) - frame)[inside].mean() > MIN_DRAWN_LEVELS / 3
    a, b = outs["numpy"]["alpha"], outs["gl"]["alpha"]
    assert (a > 0.5).sum() > 20
    assert np.mean((a > 0.5) != (b > 0.5)) < 0.02  # the same silhouette


def test_sources_are_recognised_and_bad_indices_refused(tmp_path):
    from prtar.ar.video import check_device_index, source_kind

    (tmp_path / "a.png").write_bytes(b"")
    assert source_kind(0) == "device" and source_kind("3") == "device"
    assert source_kind("rtsp://host/stream") == "stream"
    assert source_kind("videotestsrc ! appsink") == "stream"
    assert source_kind(str(tmp_path)) == "folder" and source_kind(["a.png"]) == "files"
    assert source_kind(str(tmp_path / "a.png")) == "image"
    assert source_kind(str(tmp_path / "clip.mp4")) == "video"
    for bad, message in [(-1, "≥ 0"), ("x", "integer"), (97, "camera 97 not found")]:
        with pytest.raises(PrtarError, match=message):
            check_device_index(bad)


def test_threaded_source_and_writer_keep_every_frame_in_order(tmp_path):
    from prtar.ar.video import ThreadedSource, ThreadedWriter

    frames = [np.full((48, 64, 3), 10 * i, np.uint8) for i in range(12)]
    for i, f in enumerate(frames):
        cv2.imwrite(str(tmp_path / f"f{i:02d}.png"), f)
    reader = ThreadedSource(FrameSource(tmp_path), depth=2)
    got = list(reader)
    reader.close()
    assert [g[0] for g in got] == list(range(12))  # frames in = frames out, in order
    for (i, t, rgb, decode_s), f in zip(got, frames, strict=True):
        np.testing.assert_array_equal(rgb, f)
        assert t == pytest.approx(i / 30.0) and decode_s >= 0  # a file's own clock
    out = tmp_path / "out.mp4"
    with ThreadedWriter(out, 30.0, depth=2) as w:
        for f in frames:
            w.write(f)
    assert len(_read(out)) == 12
    # an error in the loop leaves nothing half-written
    broken = tmp_path / "broken.mp4"
    with pytest.raises(RuntimeError), ThreadedWriter(broken, 30.0) as w:
        w.write(frames[0])
        raise RuntimeError("the loop failed")
    assert not broken.exists()
    # an error while encoding reaches the loop (a frame of another size)
    with pytest.raises(ValueError, match="frame size"), ThreadedWriter(broken, 30.0) as w:
        w.write(frames[0])
        w.write(np.zeros((10, 10, 3), np.uint8))
        for f in frames:
            w.write(f)
    assert not broken.exists()


def test_a_container_without_a_frame_count_reads_as_zero_frames_known(tmp_path):
    # reference: OpenCV reports a frame count of -1 for an EXR opened as a video, which
    # len() refused with a traceback (``prtar track one.exr``)
    from prtar.lighting.envmap import write_environment

    write_environment(tmp_path / "one.exr", np.ones((8, 16, 3), np.float32))
    try:
        source = FrameSource(str(tmp_path / "one.exr"))
    except PrtarError:
        return  # refused as a video here: one line, which is right too
    try:
        assert len(source) >= 0
    finally:
        source.close()


def test_an_image_folder_checks_each_frame_before_decoding(tmp_path):
    # reference: prtar.checks' pixel budget (2^27), read from the PNG's header: a 16384²
    # frame in a folder is refused without decoding it
    import struct
    import zlib

    cv2.imwrite(str(tmp_path / "f0.png"), np.zeros((4, 4, 3), np.uint8))
    w = h = 16384
    ihdr = struct.pack(">IIBBBBB", w, h, 8, 2, 0, 0, 0)
    chunk = b"IHDR" + ihdr
    png = b"\x89PNG\r\n\x1a\n" + struct.pack(">I", 13) + chunk
    png += struct.pack(">I", zlib.crc32(chunk)) + b"\0\0\0\0IEND\xaeB`\x82"
    (tmp_path / "f1.png").write_bytes(png)
    source = FrameSource(str(tmp_path))
    try:
        assert source.read().shape == (4, 4, 3)
        with pytest.raises(PrtarError, match="f1.png"):
            source.read()
    finally:
        source.close()
