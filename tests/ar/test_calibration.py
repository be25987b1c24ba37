import numpy as np
import pytest

from prtar.ar import calibration as cal
from prtar.errors import PrtarError

# `prtar calibrate` must recover synthetic views' known intrinsics within 1 % (issue 6).
# Measured over seeds 0–2: pinhole ≤ 0.6 % (20 views, 640×480), fisheye ≤ 0.9 % (16 views,
# 480×360, ~90° field of view). Rendering is not supersampled here, to keep the test quick.
MAX_INTRINSIC_ERROR = 0.01
MAX_RMS_PX = 0.4
MAX_LENS_PX = 1.0  # found vs. true undistortion over the image (measured 0.64 px, at a corner)

SPEC = cal.BoardSpec(7, 5, 0.04, 0.03, "4x4_50")


def _relative_errors(found, truth):
    f, t = found.camera_matrix, truth
    return np.abs(
        [f[0, 0] / t[0, 0] - 1, f[1, 1] / t[1, 1] - 1, f[0, 2] / t[0, 2] - 1, f[1, 2] / t[1, 2] - 1]
    )


def test_pinhole_calibration_recovers_known_intrinsics(tmp_path):
    # reference: the K and distortion the views were rendered with
    k = np.array([[620.0, 0, 322.0], [0, 615.0, 236.0], [0, 0, 1]])
    d = np.array([-0.12, 0.05, 0.001, -0.0005, 0.0])
    images, _ = cal.synthetic_views(SPEC, k, d, (640, 480), count=20, seed=0, supersample=1)
    found = cal.calibrate(images, SPEC)
    assert found.views == 20 and found.rms < MAX_RMS_PX
    assert np.all(_relative_errors(found, k) < MAX_INTRINSIC_ERROR)
    # The lens model as a whole: undistorting a grid of pixels (each with its own K) with
    # the found and the true parameters agrees (k2 and k3 alone trade off, not unique).
    import cv2

    grid = np.stack(np.meshgrid(np.linspace(20, 620, 16), np.linspace(20, 460, 12)), -1)
    grid = grid.reshape(-1, 1, 2)
    ideal = cv2.undistortPoints(grid, k, d, P=k).reshape(-1, 2)
    f = found.camera_matrix
    got = cv2.undistortPoints(grid, f, found.distortion, P=f).reshape(-1, 2)
    assert np.max(np.linalg.norm(got - ideal, axis=1)) < MAX_LENS_PX
    # round trip through OpenCV YAML
    path = tmp_path / "calib.yaml"
    cal.save(path, found)
    back = cal.load(path)
    np.testing.assert_allclose(back.camera_matrix, found.camera_matrix)
    np.testing.assert_allclose(back.distortion, found.distortion)
    assert back.image_size == (640, 480) and back.rms == pytest.approx(found.rms)
    assert "camera_matrix" in path.read_text() and "distortion_coefficients" in path.read_text()


def test_fisheye_calibration_recovers_known_intrinsics(tmp_path):
    k = np.array([[250.0, 0, 241.0], [0, 250.0, 178.0], [0, 0, 1]])
    d = np.array([0.05, -0.01, 0.002, 0.0])
    images, _ = cal.synthetic_views(
        SPEC, k, d, (480, 360), count=16, seed=0, fisheye=True, supersample=1
    )
    found = cal.calibrate(images, SPEC, fisheye=True)
    assert found.model == "fisheye" and found.distortion.shape == (4,)
    assert np.all(_relative_errors(found, k) < MAX_INTRINSIC_ERROR)
    # the lighting layer reads it as a calibrated lens
    from prtar.lighting.fisheye import load_lens

    path = tmp_path / "fisheye.yaml"
    cal.save(path, found)
    lens = load_lens(str(path))
    assert lens.model == "calibrated"
    np.testing.assert_allclose(lens.D, found.distortion)


def test_too_few_views_are_refused_clearly():
    k = np.array([[310.0, 0, 160.0], [0, 310.0, 120.0], [0, 0, 1]])
    images, _ = cal.synthetic_views(SPEC, k, None, (320, 240), count=3, seed=2, supersample=1)
    blank = [np.full((240, 320), 128, np.uint8)] * 4
    with pytest.raises(PrtarError, match=r"only 3 of 7 views"):
        cal.calibrate(images + blank, SPEC)


def test_parse_board_and_bad_specs():
    b = cal.parse_board("charuco:9x6,0.025,0.018,5x5_100")
    assert (b.cols, b.rows, b.square, b.marker, b.dictionary) == (9, 6, 0.025, 0.018, "5x5_100")
    assert cal.parse_board(b.spec()) == b
    for bad in (
        "chess:9x6",
        "charuco:9x6,0.02",
        "charuco:9x6,0.02,0.03,4x4_50",
        "charuco:2x2,0.02,0.01,4x4_50",
    ):
        with pytest.raises(PrtarError):
            cal.parse_board(bad)


def test_load_reports_missing_and_bad_files(tmp_path):
    with pytest.raises(PrtarError, match="no such calibration file"):
        cal.load(tmp_path / "none.yaml")
    bad = tmp_path / "bad.yaml"
    bad.write_text("%YAML:1.0\n---\nfoo: 1\n")
    with pytest.raises(PrtarError):
        cal.load(bad)


def test_scaled_calibration_keeps_pixel_centres():
    c = cal.Calibration(
        np.array([[600.0, 0, 319.5], [0, 600, 239.5], [0, 0, 1]]), np.zeros(5), (640, 480)
    )
    half = c.scaled_to(320, 240)
    np.testing.assert_allclose(half.camera_matrix[:2, 2], [159.5, 119.5])
    assert half.camera_matrix[0, 0] == 300.0


# reference for the reader tests: the K and distortion written into each file by hand
K_TRUE = np.array([[500.0, 0, 319.5], [0, 510.0, 239.5], [0, 0, 1]])
D_TRUE = np.array([-0.1, 0.01, 0.001, -0.002, 0.0])


def _write_storage(path, k_key, d_key, size=True):
    import cv2

    fs = cv2.FileStorage(str(path), cv2.FILE_STORAGE_WRITE)
    if size:
        fs.write("image_width", 640)
        fs.write("image_height", 480)
    fs.write(k_key, K_TRUE)
    fs.write(d_key, D_TRUE.reshape(1, -1))
    fs.release()


ROS_CAMERA_INFO = """image_width: 640
image_height: 480
camera_name: narrow_stereo
camera_matrix:
  rows: 3
  cols: 3
  data: [500.0, 0.0, 319.5, 0.0, 510.0, 239.5, 0.0, 0.0, 1.0]
distortion_model: plumb_bob
distortion_coefficients:
  rows: 1
  cols: 5
  data: [-0.1, 0.01, 0.001, -0.002, 0.0]
rectification_matrix:
  rows: 3
  cols: 3
  data: [1.0, 0.0, 0.0, 0.0, 1.0, 0.0, 0.0, 0.0, 1.0]
"""


@pytest.mark.parametrize(
    "keys",
    [
        ("camera_matrix", "distortion_coefficients"),
        ("cameraMatrix", "distCoeffs"),
        ("K", "D"),
    ],
)
@pytest.mark.parametrize("suffix", [".yaml", ".xml"])
def test_every_opencv_layout_reads_the_same(tmp_path, keys, suffix):
    path = tmp_path / f"calib{suffix}"
    _write_storage(path, *keys)
    c = cal.read(path)
    np.testing.assert_array_equal(c.camera_matrix, K_TRUE)
    np.testing.assert_array_equal(c.distortion, D_TRUE)
    assert c.image_size == (640, 480) and c.model == "pinhole"


def test_ros_camera_info(tmp_path):
    path = tmp_path / "camera_info.yaml"
    path.write_text(ROS_CAMERA_INFO)
    c = cal.read(path)
    np.testing.assert_array_equal(c.camera_matrix, K_TRUE)
    np.testing.assert_array_equal(c.distortion, D_TRUE)
    assert c.image_size == (640, 480) and c.model == "pinhole"
    path.write_text(
        ROS_CAMERA_INFO.replace("plumb_bob", "equidistant")
        .replace("cols: 5", "cols: 4")
        .replace("-0.002, 0.0]", "-0.002]")
    )
    c = cal.read(path)
    assert c.model == "fisheye" and c.distortion.size == 4


def test_no_image_size_takes_the_images(tmp_path):
    path = tmp_path / "calib.yaml"
    _write_storage(path, "K", "D", size=False)
    c = cal.read(path)
    assert c.image_size is None
    at = c.scaled_to(1280, 720)  # whatever the command sees
    assert at.image_size == (1280, 720)
    np.testing.assert_array_equal(at.camera_matrix, K_TRUE)


def test_aspect_mismatch_names_both_sizes(tmp_path):
    path = tmp_path / "calib.yaml"
    _write_storage(path, "camera_matrix", "distortion_coefficients")
    c = cal.read(path)
    with pytest.raises(PrtarError, match="640×480.*1280×720") as info:
        c.scaled_to(1280, 720)
    assert str(path) in str(info.value)
    assert c.scaled_to(1280, 960).image_size == (1280, 960)  # same aspect: scaled


@pytest.mark.parametrize(
    "text",
    ["", "foo: [1, 2\n::", "%YAML:1.0\n---\nfoo: 1\n", "camera_matrix: [1, 2, 3]\n"],
)
def test_bad_files_are_one_line(tmp_path, text):
    path = tmp_path / "calib.yaml"
    path.write_text(text)
    with pytest.raises(PrtarError) as info:
        cal.read(path)
    assert "\n" not in str(info.value) and str(path) in str(info.value)
    with pytest.raises(PrtarError, match="folder"):
        cal.read(tmp_path)


def test_poor_calibrations_warn(tmp_path):
    from prtar.errors import PrtarWarning

    good = cal.Calibration(K_TRUE, D_TRUE, (640, 480), rms=0.3)
    assert good.problems() == []
    assert "RMS 1.80 px" in cal.Calibration(K_TRUE, D_TRUE, (640, 480), rms=1.8).problems()[0]
    # k3 = -5: r_d = r (1 - 0.1 r² + 0.01 r⁴ - 5 r⁶) peaks at r ≈ 0.52, inside the corner
    # (r = 0.8 at 640×480, f = 500): the model folds back there.
    wild = cal.Calibration(K_TRUE, np.array([-0.1, 0.01, 0, 0, -5.0]), (640, 480), rms=0.3)
    assert "folds back" in wild.problems()[0] and "k3 = -5" in wild.problems()[0]
    path = tmp_path / "wild.yaml"
    cal.save(path, wild)
    with pytest.warns(PrtarWarning, match="folds back"):
        cal.load(path)
