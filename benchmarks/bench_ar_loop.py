"""The whole AR loop, per stage (docs/benchmarks.md, "AR loop").

    .venv/bin/python benchmarks/bench_ar_loop.py [--frames 72] [--size 640x480] [--passes 2]
        [--variants baseline vertex ...] [--fresh] [--inputs DIR] [--json OUT]

``prtar ar`` (``prtar.ar.session.run_ar``) on the demo's inputs: the bunny (R = 32, 13 cm)
lit from a synthetic fisheye view of the studio HDRI, a synthetic 640×480 marker sequence
written as mp4 (the demo's orbit / still / pan path), GL renderer with 4× coverage AA. Each
variant runs the whole file once untimed (warm-up: kernels cached, shaders compiled by the
driver), then ``--passes`` times; per pass: frames per second end to end (``fps``: every
frame of the file, first read → last handed to the encoder), ``drawn_fps`` (1000 / the
median loop time of the frames where the object is drawn), first-frame latency, and the
median of each stage over the drawn frames (decode, track, light, exposure, render,
readback, composite, sink, loop), and the process CPU time per frame (all threads, the
steadier figure on a shared machine).

Variants, one lever added at a time, all timed in the same run:
- ``baseline``: per-pixel diffuse, decode and encode on the loop's thread, float read-back
  of the whole resolved targets, composite in numpy (the loop before issue 11);
- ``vertex``: + per-vertex diffuse (``diffuse="auto"`` on llvmpipe, what ``prtar live`` uses);
- ``threads``: + decode and encode on their own threads;
- ``gl_composite``: + the composite as a GL pass, one 8-bit read-back of the whole frame;
- ``bounded``: + render, composite and read back only inside the object's and floor's
  projected bounds (scissor);
- ``floor_lookup``: + the floor ratio looked up in the composite pass instead of drawn by the
  floor pass (``prtar.ar.compose.FloorLookup``);
- ``budget``: + the SSDF component budget on llvmpipe
  (``settings.CPU_CAMERA_RATE``'s ``max_components``);
- ``preset``: + libx264 at ``video.ENCODE_PRESET`` instead of ffmpeg's default (medium) —
  the ``prtar ar`` default; from here on every variant has it; ``budget_k24``,
  ``budget_k16``: smaller budgets;
- ``budget_no_aa``: the default without anti-aliasing (for reference; AA stays on);
- ``budget_feed``: the default with the light following a fisheye *video* (the HDRI turning
  1° a frame, 8-bit): the fit runs on its own thread, the loop pays the swap (``light``);
- ``budget_lens``: the default with a k1 = −0.3 calibration (the cost of rendering the
  larger undistorted canvas and warping it in the composite pass; the frames themselves are
  not distorted, so tracking is slightly off — only the time is read here).
``--floor-albedo 0|A`` (issue 20) draws every variant with that [floor] albedo instead of the
scene's ("auto": measured on the clip, the global illumination on; 0: the direct light alone).
Each variant's ``first_frame_s``: in this process, every table and kernel cached. ``--fresh``
adds ``prtar ar`` run as a new process (the command line, twice: the second with every disk
cache warm), its "first frame after" (from the command's start, imports included).
Writes benchmarks/results/ar_loop.json with machine metadata.
"""

from __future__ import annotations

import argparse
import json
import os
import re
import statistics
import subprocess
import sys
import tempfile
import time
from pathlib import Path

# as the command line does (prtar.cli.main): OpenBLAS's threads thrash the fit's small
# products on 2 cores (set before numpy loads)
os.environ.setdefault("OPENBLAS_NUM_THREADS", "1")

import _common  # noqa: E402
from prtar.render import settings  # noqa: E402

OUT = _common.RESULTS / "ar_loop.json"

#: the levers after ``bounded`` switched off, for the variants before them
_ALL_K = {"max_components": None}
_BEFORE_LOOKUP = {"floor_lookup": False, **_ALL_K}
_MEDIUM = {"encode_preset": "medium"}  # ffmpeg's default preset, before prtar chose one
VARIANTS = {
    "baseline": {
        "threads": False,
        "diffuse": "pixel",
        "compositor_options": {"gl_composite": False, **_ALL_K},
        **_MEDIUM,
    },
    "vertex": {
        "threads": False,
        "compositor_options": {"gl_composite": False, **_ALL_K},
        **_MEDIUM,
    },
    "threads": {"compositor_options": {"gl_composite": False, **_ALL_K}, **_MEDIUM},
    "gl_composite": {"compositor_options": {"bounded": False, **_BEFORE_LOOKUP}, **_MEDIUM},
    "bounded": {"compositor_options": _BEFORE_LOOKUP, **_MEDIUM},
    "floor_lookup": {"compositor_options": _ALL_K, **_MEDIUM},
    "budget": {**_MEDIUM},
    "preset": {},
    # the GL renderer's own anti-aliasing defaults (four specular taps, the occlusion-edge
    # resolve) instead of the loop's settings.CPU_CAMERA_RATE on llvmpipe: what they cost the loop
    "preset_full_aa": {
        "compositor_options": {
            "preset": settings.CPU_CAMERA_RATE.replace(specular_aa="taps", occlusion_edges=True)
        }
    },
    # the specular light at each lobe's visible part (GLRenderer's default) instead of
    # CPU_CAMERA_RATE's lobe axis: what it would cost the loop
    "preset_visible_part": {
        "compositor_options": {"preset": settings.CPU_CAMERA_RATE.replace(visible_part=True)}
    },
    "superfast": {"encode_preset": "superfast"},  # the default before ultrafast
    "budget_k24": {"compositor_options": {"max_components": 24}},
    "budget_k16": {"compositor_options": {"max_components": 16}},
    "budget_no_aa": {"samples": 0},
    "budget_feed": {"scene": "scene_feed.toml"},
    "budget_lens": {"scene": "scene_lens.toml"},
}


def make_inputs(folder: Path, frames: int, size: tuple[int, int]) -> Path:
    """The demo's inputs (bunny, fisheye, video, calibration, scene) in ``folder``."""
    import numpy as np

    from prtar import data, visibility
    from prtar.ar import calibration, demo, markers, synthetic
    from prtar.ar.video import VideoWriter
    from prtar.fileio import atomic_write_bytes
    from prtar.lighting.envmap import write_environment

    mesh = visibility.load_mesh(data.path("bunny.glb"), height=demo.BUNNY_HEIGHT)
    visibility.precompute(mesh, resolution=demo.RESOLUTION, progress=False).save(
        folder / "bunny.prtar"
    )
    env = synthetic.load_environment(demo.HDRI)
    write_environment(folder / "fisheye.exr", synthetic.fisheye_view(env, demo.FISHEYE_SIZE))
    target = markers.parse_target(demo.MARKER)
    n = (frames * 40 // 72, frames * 12 // 72, frames - frames * 40 // 72 - frames * 12 // 72)
    poses, segments = synthetic.trajectory(*n)
    w, h = size
    k = synthetic.default_camera_matrix(w, h, synthetic.FOCAL * w / synthetic.WIDTH)
    seq = synthetic.generate(
        env, target, w, h, camera_matrix=k, poses=poses, segments=segments, seed=1
    )
    with VideoWriter(folder / "input.mp4", 30.0, seq.size) as writer:
        for f in seq.frames:
            writer.write(f)
    calibration.save(
        folder / "calib.yaml", calibration.Calibration(seq.camera_matrix, np.zeros(5), seq.size)
    )
    text = demo.SCENE_TEXT.format(
        dictionary=target.dictionary,
        marker_id=target.marker_id,
        size=target.size,
        exposure=seq.exposure,
        **demo.MATERIAL,
    )
    atomic_write_bytes(folder / "scene.toml", text.encode())
    # a fisheye video of the same room turning 1° a frame, for the light-feed variant
    from prtar.ar.compose import linear_to_srgb8
    from prtar.ar.lightsource import rotate_environment

    with VideoWriter(folder / "fisheye.mp4", 30.0, (320, 320)) as writer:
        for i in range(len(seq)):
            a = np.radians(i)
            turn = np.array([[np.cos(a), -np.sin(a), 0], [np.sin(a), np.cos(a), 0], [0, 0, 1]])
            view = synthetic.fisheye_view(rotate_environment(env, turn), 320)
            writer.write(linear_to_srgb8(view * seq.exposure))
    feed = text.replace(
        'kind = "image"\npath = "fisheye.exr"', 'kind = "video"\npath = "fisheye.mp4"'
    )
    assert feed != text
    atomic_write_bytes(folder / "scene_feed.toml", feed.encode())
    calibration.save(
        folder / "calib_lens.yaml",
        calibration.Calibration(seq.camera_matrix, np.array([-0.3, 0, 0, 0, 0.0]), seq.size),
    )
    lens = text.replace('calibration = "calib.yaml"', 'calibration = "calib_lens.yaml"')
    assert lens != text
    atomic_write_bytes(folder / "scene_lens.toml", lens.encode())
    return folder / "scene.toml"


def run_variant(
    scene_path: Path, video: Path, out: Path, passes: int, options: dict, floor_albedo=None
) -> dict:
    from prtar.ar import scene as scene_
    from prtar.ar import video as video_
    from prtar.ar.session import run_ar

    options = dict(options)
    scene_path = scene_path.parent / options.pop("scene", scene_path.name)
    preset = options.pop("encode_preset", video_.ENCODE_PRESET)
    runs = []
    for k in range(passes + 1):  # the first pass is the warm-up
        sc = scene_.load(scene_path)
        if floor_albedo is not None:  # else the scene's [floor] albedo
            sc.floor_albedo = floor_albedo
        kept, video_.ENCODE_PRESET = video_.ENCODE_PRESET, preset
        t0, c0, e0 = time.perf_counter(), time.process_time(), os.times()
        try:
            summary = run_ar(sc, video, out, **options)
        finally:
            video_.ENCODE_PRESET = kept
        wall = time.perf_counter() - t0
        e1 = os.times()
        # process CPU time: every thread (llvmpipe's, decode, encode, light), start-up too;
        # the encoder's ffmpeg is a child process, counted apart
        summary["cpu_ms_per_frame"] = round(1e3 * (time.process_time() - c0) / summary["frames"], 2)
        child = e1.children_user + e1.children_system - e0.children_user - e0.children_system
        summary["encoder_cpu_ms_per_frame"] = round(1e3 * child / summary["frames"], 2)
        summary.pop("light")
        summary["command_wall_s"] = round(wall, 3)
        if k:
            runs.append(summary)
    fps = [r["fps"] for r in runs]
    drawn = [r["drawn_fps"] for r in runs]
    stages = {
        s: statistics.median(r["stage_median_ms"][s] for r in runs)
        for s in runs[0]["stage_median_ms"]
    }
    return {
        "fps_median": statistics.median(fps),
        "fps_runs": fps,
        "drawn_fps_median": statistics.median(drawn),
        "drawn_frames": runs[0]["drawn_frames"],
        "first_frame_s_median": statistics.median(r["first_frame_seconds"] for r in runs),
        "light_s_median": statistics.median(r["light_seconds"] for r in runs),
        "light_updates": [r["light_updates"] for r in runs],
        "light_max_ms": max(r["light_max_ms"] for r in runs),
        "command_wall_s_median": statistics.median(r["command_wall_s"] for r in runs),
        "cpu_ms_per_frame_median": statistics.median(r["cpu_ms_per_frame"] for r in runs),
        "encoder_cpu_ms_per_frame_median": statistics.median(
            r["encoder_cpu_ms_per_frame"] for r in runs
        ),
        "stage_median_ms": stages,
        "frames": runs[0]["frames"],
        "tracked": runs[0]["tracked"],
        "renderer": runs[0]["renderer"],
        "floor_albedo": [r["floor_albedo"] for r in runs],
        "bounces": runs[0]["bounces"],
        "passes": passes,
    }


def fresh_process(scene_path: Path, video: Path, out: Path, runs: int = 2) -> dict:
    """``prtar ar`` as new processes (``runs`` of them, one after another): each one's "first
    frame after" (from the command's start) and its whole wall time."""
    prtar = Path(sys.executable).with_name("prtar")
    first, wall = [], []
    for _ in range(runs):
        t0 = time.perf_counter()
        done = subprocess.run(
            [str(prtar), "ar", "--scene", str(scene_path), "--video", str(video), "-o", str(out)],
            capture_output=True,
            text=True,
            check=True,
        )
        wall.append(round(time.perf_counter() - t0, 3))
        first.append(float(re.search(r"first frame after ([0-9.]+) s", done.stdout).group(1)))
    return {"first_frame_s": first, "command_wall_s": wall}


def floor_pass_cost(scene_path: Path, video: Path, frame: int = 24, repeat: int = 20) -> dict:
    """The renderer's floor pass (the receivers' mesh, ``FloorPass.draw``) on one frame of
    the video, into a full-size, a half-size (a quarter of the pixels: the "reduced
    resolution" lever) and a 1/20-size viewport (next to no pixels: its triangle setup):
    the fastest of ``repeat`` draws each, ms, with ``finish`` around each."""
    import moderngl

    from prtar.ar import scene as scene_
    from prtar.ar.session import ARSession
    from prtar.ar.video import FrameSource
    from prtar.render.gl.layout import glsl_matrix

    frames = [f[2] for f in FrameSource(video)]
    session = ARSession(scene_.load(scene_path), diffuse="auto")
    try:
        for i in range(frame + 1):
            session.step(i, i / 30.0, frames[i])
        comp = session.compositor
        gl, pose = comp._gl, session.scene.local_to_camera(session.tracker._last)
        clip = gl._clip(comp._camera(pose))
        matrix = glsl_matrix(clip)
        target = gl.targets.floor
        target.scissor = None
        w, h = gl.width, gl.height
        out = {"triangles": int(gl.floor.vao.vertices) // 3}
        for name, (vw, vh) in {
            "full": (w, h),
            "half": (w // 2, h // 2),
            "tiny": (w // 20, h // 20),
        }.items():
            times = []
            for _ in range(repeat):
                target.use()
                gl.ctx.viewport = (0, 0, vw, vh)
                gl.ctx.disable(moderngl.DEPTH_TEST)
                gl.ctx.finish()
                t0 = time.perf_counter()
                gl.floor.draw(matrix)
                gl.ctx.finish()
                times.append(time.perf_counter() - t0)
            out[f"{name}_ms"] = round(1e3 * min(times), 3)
        return out
    finally:
        session.close()


def tracker_cost(scene_path: Path, video: Path, passes: int = 3) -> dict:
    """``MarkerTracker.update`` over the video's frames (decoded beforehand), searching near
    the last corners (``region``) or the whole frame: median and fastest ms per frame, the
    two interleaved pass by pass."""
    from prtar.ar import calibration
    from prtar.ar import scene as scene_
    from prtar.ar.pose import MarkerTracker
    from prtar.ar.video import FrameSource

    sc = scene_.load(scene_path)
    c = calibration.load(sc.calibration)
    frames = [f[2] for f in FrameSource(video)]
    times = {True: [], False: []}
    for _ in range(passes):
        for region in (True, False):
            tracker = MarkerTracker(
                sc.target, c.camera_matrix, c.distortion, sc.refinement, sc.hold_frames,
                region=region,
            )  # fmt: skip
            for i, frame in enumerate(frames):
                t0 = time.perf_counter()
                tracker.update(frame, i / 30.0)
                times[region].append(time.perf_counter() - t0)
    return {
        ("region" if r else "whole_frame"): {
            "median_ms": round(1e3 * statistics.median(t), 3),
            "min_ms": round(1e3 * min(t), 3),
            "frames": len(t),
        }
        for r, t in times.items()
    }


def main() -> None:
    from prtar.cli._common import parse_size

    ap = argparse.ArgumentParser(description=__doc__.splitlines()[0])
    ap.add_argument("--frames", type=int, default=72)
    ap.add_argument("--size", default="640x480")
    ap.add_argument("--passes", type=int, default=2)
    ap.add_argument("--variants", nargs="*", default=list(VARIANTS))
    ap.add_argument("--json", default=str(OUT), help="output JSON")
    ap.add_argument("--fresh", action="store_true", help="also time prtar ar as new processes")
    ap.add_argument("--floor-pass", action="store_true", help="also time the floor pass")
    ap.add_argument("--tracker", action="store_true", help="also time the marker search")
    ap.add_argument(
        "--floor-albedo", default="auto", help="the [floor] albedo: auto (the scene's), 0, A"
    )
    ap.add_argument(
        "--inputs",
        help="a folder for the inputs: made there when it has no scene.toml, else reused "
        "(another process, e.g. under LP_NUM_THREADS=1, times the same files)",
    )
    args = ap.parse_args()
    size = parse_size(args.size)
    result = {
        "machine": _common.machine("cv2", "moderngl"),
        "frames": args.frames,
        "size": list(size),
    }
    result["lp_num_threads"] = os.environ.get("LP_NUM_THREADS")
    albedo = None if args.floor_albedo == "auto" else float(args.floor_albedo)
    result["floor_albedo_option"] = args.floor_albedo
    with tempfile.TemporaryDirectory() as tmp:
        folder = Path(tmp) if args.inputs is None else Path(args.inputs)
        folder.mkdir(parents=True, exist_ok=True)
        t0 = time.perf_counter()
        if (folder / "scene.toml").is_file():
            scene_path = folder / "scene.toml"
        else:
            scene_path = make_inputs(folder, args.frames, size)
        result["inputs_s"] = round(time.perf_counter() - t0, 2)
        if args.floor_pass:
            result["floor_pass"] = floor_pass_cost(scene_path, folder / "input.mp4")
            print("floor_pass", json.dumps(result["floor_pass"]), flush=True)
        if args.tracker:
            result["tracker"] = tracker_cost(scene_path, folder / "input.mp4")
            print("tracker", json.dumps(result["tracker"]), flush=True)
        if args.fresh:
            result["fresh_process"] = fresh_process(
                scene_path, folder / "input.mp4", folder / "fresh.mp4"
            )
            print("fresh_process", json.dumps(result["fresh_process"]), flush=True)
        for name in args.variants:
            result[name] = run_variant(
                scene_path,
                folder / "input.mp4",
                folder / "out.mp4",
                args.passes,
                VARIANTS[name],
                albedo,
            )
            print(name, json.dumps(result[name]), flush=True)
    result["machine"]["load_average_after"] = list(__import__("os").getloadavg())
    _common.write_json(args.json, result)


if __name__ == "__main__":
    main()
