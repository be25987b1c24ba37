"""The AR commands end to end, as a user runs them (real files, real OpenCV I/O)."""

import json

import cv2
import numpy as np
import pytest

from prtar.ar import calibration, markers
from prtar.ar.video import FrameSource
from prtar.cli import main
from prtar.cli.options.board import DEFAULT_BOARD

# mp4v compression moves corners a little: pose from the video vs. truth (measured ~2 mm).
MAX_VIDEO_TRANSLATION_MM = 10.0


def test_board_and_marker_print_files_are_detectable(tmp_path):
    out = tmp_path / "board.png"
    assert main(["board", "-o", str(out), "--dpi", "150"]) == 0
    img = cv2.imread(str(out))
    spec = calibration.parse_board(DEFAULT_BOARD)
    corners, ids = calibration.detect_board(img, spec)
    assert len(ids) == (7 - 1) * (5 - 1)  # every inner corner
    out = tmp_path / "marker.png"
    assert main(["board", "-o", str(out), "--marker", "apriltag_36h11:3:0.1", "--dpi", "150"]) == 0
    img = cv2.imread(str(out))
    _, ids = markers.detect(img, markers.make_detector("apriltag_36h11"))
    assert list(ids) == [3]
    # 0.1 m at 150 dpi = 590.6 px for the marker itself, on an A4 page of 1240 px across
    ink = np.flatnonzero(img[: img.shape[1]].min(axis=(0, 2)) < 128)
    assert img.shape[1] == 1240 and ink[-1] - ink[0] + 1 == pytest.approx(591, abs=1)
    out = tmp_path / "grid.png"
    assert main(["board", "-o", str(out), "--marker", "4x4_50:grid:3x2:0.04:0.01:4"]) == 0
    _, ids = markers.detect(cv2.imread(str(out)), markers.make_detector("4x4_50"))
    assert sorted(ids) == [4, 5, 6, 7, 8, 9]


def test_init_scene_writes_a_loadable_template(tmp_path, capsys):
    from prtar.ar import scene

    p = tmp_path / "scene.toml"
    assert main(["init-scene", str(p)]) == 0
    assert scene.load(p).target.size == 0.15
    assert main(["init-scene", str(p)]) == 2  # refuses to overwrite
    assert "exists" in capsys.readouterr().err


def test_calibrate_from_image_files(tmp_path, capsys):
    k = np.array([[500.0, 0, 319.5], [0, 500.0, 239.5], [0, 0, 1]])
    spec = calibration.BoardSpec()
    images, _ = calibration.synthetic_views(spec, k, None, (640, 480), count=8, supersample=1)
    for i, im in enumerate(images):
        cv2.imwrite(str(tmp_path / f"view{i}.png"), im)
    out = tmp_path / "calib.yaml"
    assert main(["calibrate", str(tmp_path), "-o", str(out), "--board", spec.spec()]) == 0
    assert "RMS" in capsys.readouterr().out
    found = calibration.load(out)
    np.testing.assert_allclose(np.diag(found.camera_matrix)[:2], [500, 500], rtol=0.01)
    # too few views: a clear one-line error, exit 2
    for i in range(3, 8):
        (tmp_path / f"view{i}.png").unlink()
    assert main(["calibrate", str(tmp_path), "-o", str(tmp_path / "c2.yaml")]) == 2
    err = capsys.readouterr().err
    assert "only 3 of 3 views" in err and err.count("\n") == 1


def test_track_a_video_prints_poses(sequence, sequence_video, capsys):
    video, calib = sequence_video
    assert (
        main(["track", str(video), "--calib", str(calib), "--marker", "4x4_50:0:0.15", "--json"])
        == 0
    )
    records = json.loads(capsys.readouterr().out)
    assert len(records) == len(sequence)
    status = np.array([r["status"] for r in records])
    assert np.array_equal(status == "tracked", sequence.marker_visible)
    for r, truth in zip(records, sequence.marker_to_camera, strict=True):
        if r["status"] == "tracked":
            err_mm = 1e3 * np.linalg.norm(np.array(r["tvec"]) - truth[:3, 3])
            assert err_mm < MAX_VIDEO_TRANSLATION_MM
            assert r["reprojection_error_px"] < 0.5


def test_track_fails_cleanly_on_bad_inputs(tmp_path, sequence_video, capsys):
    _, calib = sequence_video
    blank = tmp_path / "blank.png"
    cv2.imwrite(str(blank), np.full((240, 320, 3), 128, np.uint8))
    bad = tmp_path / "bad.mp4"
    bad.write_bytes(b"\x00" * 1000)
    cases = [
        ([str(blank), "--calib", str(calib)], "not found in any of 1 frame"),
        ([str(bad), "--calib", str(calib)], "cannot read video"),
        ([str(tmp_path / "none.mp4"), "--calib", str(calib)], "file not found"),
        ([str(blank), "--calib", str(tmp_path / "none.yaml")], "no such calibration file"),
        ([str(blank), "--calib", str(calib), "--marker", "4x4_50"], "bad marker"),
    ]
    for argv, message in cases:
        assert main(["track", *argv]) == 2
        err = capsys.readouterr().err
        assert message in err and err.count("\n") == 1, err


def test_missing_camera_device_is_a_clean_error():
    from prtar.errors import PrtarError

    with pytest.raises(PrtarError, match="camera 97 not found"):
        FrameSource(97)


def test_ar_batch_names_the_failing_video_and_finishes_the_rest(ar_inputs, tmp_path, capsys):
    # several videos into a folder (issue 14's batches): one progress display, a video that
    # fails is named and the rest are written, exit 2 at the end; a rerun skips the current
    d, clip, _, short = ar_inputs
    broken = tmp_path / "broken.mp4"
    broken.write_bytes(b"not a video at all")
    out = tmp_path / "composites"
    argv = ["ar", "--scene", str(d / "scene.toml"), "--video", str(clip), str(short), str(broken)]
    assert main([*argv, "-o", str(out)]) == 2
    captured = capsys.readouterr()
    assert "broken.mp4" in captured.err and "clip.mp4" not in captured.err
    assert "2 composited, 0 current (skipped), 1 failed" in captured.out
    assert sorted(p.name for p in out.iterdir()) == ["clip.mp4", "short.mp4"]
    assert main([*argv, "-o", str(out)]) == 2
    assert "0 composited, 2 current (skipped), 1 failed" in capsys.readouterr().out
    # one video and an existing folder without the final / is refused, as before
    single = ["ar", "--scene", str(d / "scene.toml"), "--video", str(clip), "-o", str(out)]
    assert main(single) == 2
    assert "this is a folder" in capsys.readouterr().err


def test_ar_max_components_is_a_budget_or_a_clean_error(ar_inputs, tmp_path, capsys):
    d, clip, _, short = ar_inputs
    argv = ["ar", "--scene", str(d / "scene.toml"), "--video", str(short)]
    out = tmp_path / "k0.mp4"
    assert main([*argv, "-o", str(out), "--max-components", "0"]) == 2
    err = capsys.readouterr().err
    assert "--max-components must be ≥ 1" in err and "Traceback" not in err
    assert not out.exists()
    assert main([*argv, "-o", str(tmp_path / "k4.mp4"), "--max-components", "4"]) == 0
    assert (tmp_path / "k4.mp4").stat().st_size > 0
