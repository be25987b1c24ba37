"""What the AR loop's speed levers cost in quality (docs/benchmarks.md, "AR loop").

    .venv/bin/python benchmarks/accuracy_ar_loop.py [--inputs DIR] [--every 3] [--json OUT]

On ``bench_ar_loop``'s inputs (the demo's bunny, K = 48, under the studio HDRI through a
synthetic fisheye; the 72-frame 640×480 marker video), every ``--every``-th frame through
``prtar.ar.session.ARSession`` (GL, 4× coverage AA):

- ``budgets``: the SSDF component budget (``Compositor(max_components=K)``) against all 48
  components, the cast shadow off (the floor does not depend on K): PSNR over the pixels the
  full render changed in the frame (the object's), and the largest difference in 8-bit levels;
- ``floor_lookup``: the floor ratio looked up in the composite pass against the floor pass
  (whole composites, shadow on);
- ``encode_presets``: the composite video's encoder at each libx264 preset: the CPU of
  ffmpeg's process per frame, the file size, and PSNR of the decoded frames against the
  frames sent.

Writes benchmarks/results/accuracy_ar_loop.json with machine metadata.
"""

from __future__ import annotations

import argparse
import os
import tempfile
import time
from pathlib import Path

os.environ.setdefault("OPENBLAS_NUM_THREADS", "1")  # as the command line

import numpy as np  # noqa: E402

import _common  # noqa: E402
from bench_ar_loop import make_inputs  # noqa: E402

OUT = _common.RESULTS / "accuracy_ar_loop.json"
BUDGETS = (40, 32, 24, 16, 12)
PRESETS = ("medium", "veryfast", "superfast", "ultrafast")


def composites(folder: Path, frames: list, options: dict, shadow: bool = True) -> list:
    from prtar.ar import scene as scene_
    from prtar.ar.session import ARSession

    session = ARSession(
        scene_.load(folder / "scene.toml"), diffuse="auto", compositor_options=options
    )
    session.shadow = shadow
    try:
        return [session.step(i, i / 30.0, f).image.astype(int) for i, f in enumerate(frames)]
    finally:
        session.close()


def compare(reference: list, other: list, frames: list) -> dict:
    """PSNR (dB, 8-bit) over the pixels ``reference`` changed from the input frames, the
    largest difference (levels) and the share of pixels more than one level apart."""
    changed = [
        np.abs(r - f.astype(int)).max(axis=2) > 1 for r, f in zip(reference, frames, strict=True)
    ]
    err = sum(((r - o) ** 2)[m].sum() for r, o, m in zip(reference, other, changed, strict=True))
    count = sum(3 * int(m.sum()) for m in changed)
    mse = err / max(count, 1)
    return {
        "psnr_db": round(float(10 * np.log10(255.0**2 / max(mse, 1e-12))), 2),
        "max_levels": int(max(np.abs(r - o).max() for r, o in zip(reference, other, strict=True))),
        "share_over_1_level": round(
            float(
                np.mean(
                    [
                        np.mean(np.abs(r - o).max(axis=2) > 1)
                        for r, o in zip(reference, other, strict=True)
                    ]
                )
            ),
            6,
        ),
        "changed_pixels_per_frame": round(count / 3 / len(reference), 1),
    }


def encode_presets(frames: list, folder: Path) -> dict:
    from prtar.ar.video import FrameSource, h264_writer

    out = {}
    for preset in PRESETS:
        path = folder / f"preset_{preset}.mp4"
        e0, t0 = os.times(), time.perf_counter()
        gen = h264_writer(path, (frames[0].shape[1], frames[0].shape[0]), 30.0, preset)
        for f in frames:
            gen.send(np.ascontiguousarray(f, dtype=np.uint8))
        gen.close()
        e1, wall = os.times(), time.perf_counter() - t0
        back = [f[2] for f in FrameSource(path)]
        mse = np.mean(
            [np.mean((a.astype(float) - b) ** 2) for a, b in zip(frames, back, strict=True)]
        )
        cpu = e1.children_user + e1.children_system - e0.children_user - e0.children_system
        out[preset] = {
            "ffmpeg_cpu_ms_per_frame": round(1e3 * cpu / len(frames), 2),
            "wall_s": round(wall, 3),
            "bytes": path.stat().st_size,
            "psnr_db": round(float(10 * np.log10(255.0**2 / mse)), 2),
            "frames": len(back),
        }
        print(preset, out[preset], flush=True)
    return out


def main() -> None:
    ap = argparse.ArgumentParser(description=__doc__.splitlines()[0])
    ap.add_argument("--inputs", help="bench_ar_loop's inputs folder (made when empty)")
    ap.add_argument("--every", type=int, default=3, help="use every N-th frame")
    ap.add_argument("--json", default=str(OUT), help="output JSON")
    args = ap.parse_args()
    from prtar.ar.video import FrameSource

    result = {"machine": _common.machine("cv2", "moderngl"), "every": args.every}
    with tempfile.TemporaryDirectory() as tmp:
        folder = Path(tmp) if args.inputs is None else Path(args.inputs)
        folder.mkdir(parents=True, exist_ok=True)
        if not (folder / "scene.toml").is_file():
            make_inputs(folder, 72, (640, 480))
        frames = [f[2] for f in FrameSource(folder / "input.mp4")]
        some = frames[:: args.every]
        full = composites(folder, some, {"max_components": None}, shadow=False)
        result["budgets"] = {}
        for k in BUDGETS:
            result["budgets"][k] = compare(
                full, composites(folder, some, {"max_components": k}, False), some
            )
            print("K", k, result["budgets"][k], flush=True)
        floor_pass = composites(folder, some, {"floor_lookup": False})
        lookup = composites(folder, some, {})
        result["floor_lookup"] = compare(floor_pass, lookup, some)
        print("floor_lookup", result["floor_lookup"], flush=True)
        result["encode_presets"] = encode_presets(frames, Path(tmp))
    result["machine"]["load_average_after"] = list(os.getloadavg())
    _common.write_json(args.json, result)


if __name__ == "__main__":
    main()
