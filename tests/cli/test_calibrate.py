"""``prtar calibrate`` reports each view: its reprojection error, or why it was rejected."""

import re

import cv2
import numpy as np

from prtar.ar import calibration
from prtar.cli import main


def test_each_view_has_its_error_or_its_reason(tmp_path, capsys):
    k = np.array([[500.0, 0, 319.5], [0, 500.0, 239.5], [0, 0, 1]])
    spec = calibration.BoardSpec()
    images, _ = calibration.synthetic_views(spec, k, None, (640, 480), count=6, supersample=1)
    for i, im in enumerate(images):
        cv2.imwrite(str(tmp_path / f"view{i}.png"), im)
    cv2.imwrite(str(tmp_path / "view6_blank.png"), np.full((480, 640, 3), 200, np.uint8))
    # a view with the board cut down to its left part: too few corners
    pts, _ = calibration.detect_board(images[0], spec)
    cut = images[0].copy()
    cut[:, int(pts[:, 0].min() + 0.4 * np.ptp(pts[:, 0])) :] = 255
    cv2.imwrite(str(tmp_path / "view7_cut.png"), cut)
    out = tmp_path / "calib.yaml"
    assert main(["calibrate", str(tmp_path), "-o", str(out), "--board", spec.spec()]) == 0
    text = capsys.readouterr().out
    lines = {m.group(1): m.group(2) for m in re.finditer(r"^  (view\S+)\s+(.*)$", text, re.M)}
    assert set(lines) == {f"view{i}.png" for i in range(6)} | {"view6_blank.png", "view7_cut.png"}
    assert lines["view6_blank.png"] == "rejected: no board found"
    assert re.fullmatch(r"rejected: \d corners \(< 8\)", lines["view7_cut.png"])
    # reference: each used view reprojected independently here with the written calibration
    found = calibration.load(out)
    for i in range(6):
        corners, rms = re.fullmatch(
            r"\s*(\d+) corners, RMS ([\d.]+) px", lines[f"view{i}.png"]
        ).groups()
        pts, ids = calibration.detect_board(images[i], spec)
        assert int(corners) == len(ids)
        obj = np.asarray(spec.board().getChessboardCorners(), float)[ids]
        ok, rvec, tvec = cv2.solvePnP(obj, pts, found.camera_matrix, found.distortion)
        seen = cv2.projectPoints(obj, rvec, tvec, found.camera_matrix, found.distortion)[0]
        mine = np.sqrt(np.mean(np.sum((seen.reshape(-1, 2) - pts) ** 2, axis=1)))
        assert float(rms) <= mine + 0.01  # the fit's own extrinsics are at least as good
        assert float(rms) < 0.5
    assert "6 of 8 views used, 2 rejected" in text
