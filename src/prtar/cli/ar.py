"""``prtar ar``: composite the scene's object into a video at the marker's pose.

Several videos (or ``-o`` ending in ``/``) are a batch: each ``--video V`` goes to
``OUTPUT/<stem of V>.mp4`` (its poses to ``POSES/<stem>.json`` when ``--poses`` names a
folder), under one progress display; a video that fails is named and the rest finish (exit 2
at the end); an output newer than its video, the scene file and the ``--fisheye-video``, that
decodes with as many frames as the video has, is current and skipped unless ``--force``.
An image ``--video`` with an image ``-o`` writes the one composite as that image; a video
never goes to an image name.
"""

from __future__ import annotations

import copy
import os
import sys
import threading

from prtar import suffixes
from prtar.ar import scene as scene_
from prtar.ar.session import run_ar
from prtar.ar.video import FrameSource, decoded_frames
from prtar.cli._common import (
    check_input,
    gi_words,
    warn_if_truncated,
)
from prtar.cli._parser import STARTED, check_distinct, check_output, input_paths
from prtar.errors import PrtarError
from prtar.progress import display
from prtar.suffixes import is_image as suffixes_is_image


def components_option(max_components: int | None) -> dict:
    """The compositor's ``max_components`` from ``--max-components`` (None: "auto")."""
    if max_components is None:
        return {}
    if max_components < 1:
        raise PrtarError(f"--max-components must be ≥ 1, got {max_components}")
    return {"max_components": int(max_components)}


def check_ar_inputs(args) -> None:
    """Before any work: the inputs exist, and an image output goes with a one-image input
    (an mp4 for a video: an image output once kept only the last of its frames)."""
    check_input(args.scene, "scene file", "--scene")
    if not str(args.video).isdigit():
        check_input(args.video, "video or image", "--video")
    if args.fisheye is not None and not str(args.fisheye).isdigit():
        check_input(args.fisheye, "fisheye image or video", "--fisheye-video")
    if suffixes.suffix(args.output) in suffixes.LDR_IMAGE and not suffixes.is_image(args.video):
        raise PrtarError(
            f"-o is an image but --video {args.video} is a video: write an .mp4", args.output
        )


def _one(args, bar=None, started=None) -> dict:
    """One video through the AR session; the summary (PrtarError on bad input)."""
    # the first light's hybrid split needs scipy.optimize (its import time: docs/benchmarks.md,
    # "AR loop"): import it beside the session's start-up (asset, video, GL context) instead
    # of after it
    threading.Thread(target=__import__, args=("scipy.optimize",), daemon=True).start()

    check_ar_inputs(args)
    scene = scene_.load(args.scene)
    shown_bar = display("prtar ar", not args.quiet) if bar is None else _kept(bar)
    with shown_bar as shown:
        task = shown.add_task(f"compositing {os.path.basename(str(args.video))}", total=None)
        summary = run_ar(
            scene,
            args.video,
            args.output,
            args.fisheye,
            args.poses,
            args.renderer,
            diffuse=args.diffuse,
            compositor_options={
                **components_option(args.max_components),
                "tonemap": args.tonemap,
            },
            started=started,
            progress=lambda done, total: shown.update(task, completed=done, total=total or None),
        )
        if bar is not None:
            shown.remove_task(task)
    summary.pop("light")
    if not suffixes_is_image(args.video) and not str(args.video).isdigit():
        source = FrameSource(args.video)
        warn_if_truncated(source, summary["frames"])
        source.close()
    gi = gi_words(summary.get("floor_albedo"), summary.get("bounces") or 0)
    why = f" ({summary['why_not_gl']})" if summary["why_not_gl"] else ""
    print(
        f"wrote {args.output}: {summary['frames']} frames, marker tracked in "
        f"{summary['tracked']}, held {summary['held']}, lost {summary['lost']}; renderer "
        f"{summary['renderer']}{why}; {summary['fps']:.1f} fps end to end, first frame after "
        f"{summary['first_frame_seconds']} s; {gi}"
    )
    return summary


class _kept:
    """A batch's shared Progress, entered by each video without being stopped by it."""

    def __init__(self, bar):
        self.bar = bar

    def __enter__(self):
        return self.bar

    def __exit__(self, *exc):
        return False


def run(args) -> int:
    videos = list(args.video)
    if len(videos) == 1 and not str(args.output).endswith(("/", os.sep)):
        args.video = videos[0]
        check_output(args.output, "video", "-o")
        outputs = [("-o", args.output, "video")]
        if args.poses:
            check_output(args.poses, "json", "--poses")
            outputs.append(("--poses", args.poses, "json"))
        check_distinct(outputs, input_paths(args, ("output", "poses")))

        _one(args, started=STARTED)  # its first frame counted from the command's start
        return 0
    check_output(args.output, "batch", "-o")
    if args.poses:
        check_output(args.poses, "batch", "--poses")
    stems = [os.path.splitext(os.path.basename(str(v)))[0] for v in videos]
    twice = sorted({s for s in stems if stems.count(s) > 1})
    if twice:
        raise PrtarError(f"two videos would write {twice[0]}.mp4: rename one", args.output)
    outputs = [("-o", os.path.join(args.output, s + ".mp4"), "video") for s in stems]
    if args.poses:
        outputs += [("--poses", os.path.join(args.poses, s + ".json"), "json") for s in stems]
    check_distinct(outputs, input_paths(args, ("output", "poses")))
    return _batch(args, videos, stems)


def _current(output: str, inputs: list[str], video: str) -> bool:
    """An output newer than every input file that decodes with as many frames as ``video``
    (its header's count; one for an image): a damaged or cut earlier output is not current."""
    if not os.path.isfile(output) or os.path.getsize(output) == 0:
        return False
    newest = max((os.path.getmtime(p) for p in inputs if p and os.path.isfile(p)), default=0.0)
    if os.path.getmtime(output) < newest:
        return False
    try:
        source = FrameSource(video)
    except Exception:  # an unreadable video is the run's to report, not this check's
        return False
    try:
        expected = len(source)
    finally:
        source.close()
    return expected > 0 and decoded_frames(output) == expected


def _batch(args, videos: list[str], stems: list[str]) -> int:
    os.makedirs(args.output, exist_ok=True)
    if args.poses:
        os.makedirs(args.poses, exist_ok=True)
    done, skipped, failed = [], [], []
    with display("prtar ar", not args.quiet) as bar:
        overall = bar.add_task("videos", total=len(videos))
        for video, stem in zip(videos, stems, strict=True):
            one = copy.copy(args)
            one.video = video
            one.output = os.path.join(args.output, stem + ".mp4")
            one.poses = os.path.join(args.poses, stem + ".json") if args.poses else None
            if not args.force and _current(one.output, [video, args.scene, args.fisheye], video):
                skipped.append(video)
            else:
                try:
                    _one(one, bar)
                    done.append(video)
                except PrtarError as exc:
                    failed.append(video)
                    print(f"prtar ar: error: {exc}", file=sys.stderr)
            bar.advance(overall)
    print(f"{len(done)} composited, {len(skipped)} current (skipped), {len(failed)} failed")
    return 2 if failed else 0
