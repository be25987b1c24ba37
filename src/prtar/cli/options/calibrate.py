"""``prtar calibrate``'s parser: its options, their defaults and help (the command's run is
:mod:`prtar.cli.calibrate`, which loads only when the command runs)."""

from __future__ import annotations

from prtar.cli._common import (
    FORCE_FILES,
    add_command,
    add_force,
    add_option,
    add_quiet,
    declare_outputs,
)
from prtar.cli.options.board import DEFAULT_BOARD


def register(sub) -> None:
    p = add_command(
        sub,
        "calibrate",
        "calibrate a camera from ChArUco board views (images, a folder or a video)",
        "Detect a ChArUco board in every view, fit the intrinsics with cv2.calibrateCamera "
        "(or cv2.fisheye.calibrate with --lens-model fisheye: lenses below ~160°; a 185° "
        "lens needs the θ-based model of the scene file's [light.lens]) and write OpenCV YAML.",
    )
    p.add_argument("inputs", nargs="+", help="images, a folder of images, or one video")
    p.add_argument("-o", "--output", required=True, help="calibration YAML to write")
    p.add_argument(
        "--board",
        default=DEFAULT_BOARD,
        help="charuco:COLSxROWS,SQUARE,MARKER,DICT (metres)",
    )
    add_option(
        p,
        "--lens-model",
        choices=("pinhole", "fisheye"),
        default="pinhole",
        help="pinhole: OpenCV's pinhole model with radial-tangential distortion; fisheye: "
        "Kannala-Brandt (cv2.fisheye)",
        deprecated=[("--fisheye", "fisheye")],
    )
    p.add_argument("--step", type=int, default=1, help="use every STEP-th video frame")
    add_force(p, FORCE_FILES)
    add_quiet(p)
    declare_outputs(p, output="calibration")
