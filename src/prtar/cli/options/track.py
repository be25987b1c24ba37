"""``prtar track``'s parser: its options, their defaults and help (the command's run is
:mod:`prtar.cli.track`, which loads only when the command runs)."""

from __future__ import annotations

from prtar.cli._common import FORCE_FILES, add_command, add_force, add_quiet, declare_outputs


def register(sub) -> None:
    p = add_command(
        sub,
        "track",
        "print the marker pose per frame of a video or image",
        "Detect the marker (cv2.aruco.ArucoDetector), solve IPPE PnP with the planar "
        "ambiguity rule, One-Euro filter the pose, and print per frame the rotation vector "
        "(radians), translation (metres) and reprojection error (pixels).",
    )
    p.add_argument("input", help="a video, an image, or a folder of images")
    p.add_argument(
        "--calib",
        required=True,
        help="camera calibration (prtar calibrate; any OpenCV YAML/XML with camera_matrix, "
        "cameraMatrix or K, or ROS camera_info); no image size: the video's",
    )
    p.add_argument("--marker", default="4x4_50:0:0.15", help="DICT:ID:SIZE (metres)")
    p.add_argument(
        "--refinement",
        default=None,
        choices=["none", "subpix", "contour", "apriltag"],
        help="corner refinement (default: the measured best, subpix)",
    )
    p.add_argument("--raw", action="store_true", help="no temporal filter")
    p.add_argument("--json", action="store_true", help="print JSON (one list of frames)")
    p.add_argument("-o", "--output", help="also write the JSON here")
    add_force(p, FORCE_FILES)
    add_quiet(p)
    declare_outputs(p, output="json")
