"""``prtar calibrate``: camera intrinsics from ChArUco board views."""

from __future__ import annotations

from prtar.cli._common import add_command, declare_outputs
from prtar.cli.board import DEFAULT_BOARD


def register(sub) -> None:
    p = add_command(
        sub,
        "calibrate",
        "calibrate a camera from ChArUco board views (images, a folder or a video)",
        "Detect a ChArUco board in every view, fit the intrinsics with cv2.calibrateCamera "
        "(or cv2.fisheye.calibrate with --fisheye: lenses below ~160°; a 185° lens needs "
        "the θ-based model of the scene file's [light.lens]) and write OpenCV YAML.",
    )
    p.add_argument("inputs", nargs="+", help="images, a folder of images, or one video")
    p.add_argument("-o", "--output", required=True, help="calibration YAML to write")
    p.add_argument(
        "--board",
        default=DEFAULT_BOARD,
        help="charuco:COLSxROWS,SQUARE,MARKER,DICT (metres)",
    )
    p.add_argument("--fisheye", action="store_true", help="Kannala-Brandt fisheye model")
    p.add_argument("--step", type=int, default=1, help="use every STEP-th video frame")
    declare_outputs(p, output="calibration")
    p.set_defaults(func=run)


def run(args) -> int:
    from rich.progress import Progress

    from prtar.ar import calibration
    from prtar.ar.video import FrameSource
    from prtar.errors import PrtarError

    if args.step < 1:
        raise PrtarError(f"--step must be ≥ 1, got {args.step}")
    spec = calibration.parse_board(args.board)
    source = FrameSource(args.inputs if len(args.inputs) > 1 else args.inputs[0])
    step = int(args.step)
    frames = (rgb for i, _, rgb in source if i % step == 0)
    with Progress(transient=True) as bar:
        task = bar.add_task("detecting the board", total=(len(source) // step) or None)
        result = calibration.calibrate(
            frames, spec, args.fisheye, progress=lambda n: bar.update(task, completed=n)
        )
    calibration.save(args.output, result)
    k = result.camera_matrix
    print(
        f"wrote {args.output}: {result.model}, {result.views} views, RMS {result.rms:.3f} px, "
        f"fx {k[0, 0]:.2f} fy {k[1, 1]:.2f} cx {k[0, 2]:.2f} cy {k[1, 2]:.2f}, "
        f"{result.image_size[0]}×{result.image_size[1]}"
    )
    return 0
