"""``prtar calibrate``: camera intrinsics from ChArUco board views."""

from __future__ import annotations

from prtar.ar import calibration
from prtar.ar.video import FrameSource
from prtar.errors import PrtarError
from prtar.progress import display


def run(args) -> int:
    if args.step < 1:
        raise PrtarError(f"--step must be ≥ 1, got {args.step}")
    spec = calibration.parse_board(args.board)
    source = FrameSource(args.inputs if len(args.inputs) > 1 else args.inputs[0])
    step = int(args.step)
    frames = (rgb for i, _, rgb in source if i % step == 0)
    files = getattr(source, "_files", None) or []
    views: list = []
    with display("prtar calibrate", not args.quiet, transient=True) as bar:
        task = bar.add_task("detecting the board", total=(len(source) // step) or None)
        try:
            result = calibration.calibrate(
                frames,
                spec,
                args.lens_model == "fisheye",
                progress=lambda n: bar.update(task, completed=n),
                views=views,
            )
        finally:
            bar.stop()
            _print_views(views, files, step)
    calibration.save(args.output, result)
    k = result.camera_matrix
    print(
        f"wrote {args.output}: {result.model}, {result.views} views, RMS {result.rms:.3f} px, "
        f"fx {k[0, 0]:.2f} fy {k[1, 1]:.2f} cx {k[0, 2]:.2f} cy {k[1, 2]:.2f}, "
        f"{result.image_size[0]}×{result.image_size[1]}"
    )
    return 0


def _print_views(views, files, step: int) -> None:
    """One line per view, as OpenCV's calibration samples print them: the corners found and
    the RMS reprojection error of each view used, or why a view was rejected."""
    if not views:
        return
    width = max(len(_view_name(v.index, files, step)) for v in views)
    rejected = 0
    for v in views:
        name = _view_name(v.index, files, step).ljust(width)
        if v.rejected is not None:
            rejected += 1
            print(f"  {name}  rejected: {v.rejected}")
        elif v.rms_px is not None:
            print(f"  {name}  {v.corners:3d} corners, RMS {v.rms_px:.3f} px")
        else:
            print(f"  {name}  {v.corners:3d} corners")
    print(f"{len(views) - rejected} of {len(views)} views used, {rejected} rejected")


def _view_name(index: int, files, step: int) -> str:
    """The view's file name where the input is images, else its video frame number."""
    frame = index * step
    return files[frame].name if frame < len(files) else f"frame {frame}"
