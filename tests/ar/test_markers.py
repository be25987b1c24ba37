import cv2
import numpy as np
import pytest

from prtar.ar import markers
from prtar.ar.pose import MarkerTracker
from prtar.errors import PrtarError


def _printed(dictionary, marker_id, px=200, margin=40):
    img = markers.marker_image(dictionary, marker_id, px)
    return cv2.copyMakeBorder(img, margin, margin, margin, margin, cv2.BORDER_CONSTANT, value=255)


@pytest.mark.parametrize("name", ["4x4_50", "DICT_6X6_250", "apriltag_36h11", "aruco_original"])
def test_detects_each_dictionary_with_the_right_id_and_corner_order(name):
    img = _printed(name, 7)
    corners, ids = markers.detect(img, markers.make_detector(name))
    assert list(ids) == [7]
    # reference: the marker occupies pixels [40, 240) as printed; corners in OpenCV order
    # top-left, top-right, bottom-right, bottom-left (pixel edges at −0.5)
    expected = np.array([[39.5, 39.5], [239.5, 39.5], [239.5, 239.5], [39.5, 239.5]])
    np.testing.assert_allclose(corners[0], expected, atol=1.0)


def test_square_object_points_in_the_spec_order():
    np.testing.assert_array_equal(
        markers.square_object_points(2.0),
        [[-1, 1, 0], [1, 1, 0], [1, -1, 0], [-1, -1, 0]],
    )


def test_parse_target():
    t = markers.parse_target("apriltag_36h11:5:0.08")
    assert (t.dictionary, t.marker_id, t.size, t.grid) == ("apriltag_36h11", 5, 0.08, None)
    g = markers.parse_target("4x4_50:grid:3x2:0.04:0.01:10")
    assert g.grid == (3, 2) and list(g.ids) == [10, 11, 12, 13, 14, 15]
    assert markers.parse_target(g.spec()) == g
    for bad in ("4x4_50:0", "nodict:0:0.1", "4x4_50:x:0.1", "4x4_50:0:-1"):
        with pytest.raises(PrtarError):
            markers.parse_target(bad)
    with pytest.raises(PrtarError):
        markers.marker_image("4x4_50", 50, 100)  # ids 0..49


def test_grid_target_is_centred_with_z_up():
    g = markers.MarkerTarget("4x4_50", 0, 0.04, (3, 2), 0.01)
    pts = g.object_points()
    allp = np.concatenate(list(pts.values()))
    np.testing.assert_allclose(allp.mean(axis=0), 0.0, atol=1e-7)  # float32 board
    # marker 0 is printed top-left: negative x, positive y, corners in docs/method.md §6 order
    p0 = pts[0]
    assert p0[:, 0].mean() < 0 and p0[:, 1].mean() > 0
    np.testing.assert_allclose(p0[1] - p0[0], [0.04, 0, 0], atol=1e-7)  # TL → TR: +x
    np.testing.assert_allclose(p0[3] - p0[0], [0, -0.04, 0], atol=1e-7)  # TL → BL: −y


def test_grid_board_pose_from_a_printed_board():
    # reference: a board image viewed head-on is a pinhole view with f = ppm · distance
    g = markers.MarkerTarget("4x4_50", 0, 0.04, (3, 2), 0.01)
    ppm = 2000.0  # pixels per metre on the "print"
    w, h = int(0.14 * ppm), int(0.09 * ppm)
    img = cv2.copyMakeBorder(
        g.board().generateImage((w, h)), 60, 60, 60, 60, cv2.BORDER_CONSTANT, value=255
    )
    distance = 0.5
    k = np.array(
        [
            [ppm * distance, 0, (img.shape[1] - 1) / 2],
            [0, ppm * distance, (img.shape[0] - 1) / 2],
            [0, 0, 1],
        ]
    )
    r = MarkerTracker(g, k, filtered=False).update(img, 0.0)
    assert r.status == "tracked"
    np.testing.assert_allclose(r.raw[:3, 3], [0.0, 0.0, distance], atol=2e-3)
    # marker frame +Z (up, out of the print) points at the camera: camera −z
    assert r.raw[2, 2] < -0.99


def test_linearized_grey_undoes_srgb():
    grey = markers.to_gray(np.array([[0, 188, 255]], np.uint8))
    np.testing.assert_array_equal(grey, [[0, 128, 255]])  # sRGB 188 ≈ linear 0.5
    with pytest.raises(ValueError):
        markers.to_gray(np.zeros((4, 4, 2), np.uint8))
