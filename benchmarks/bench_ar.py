"""Speed of prtar.ar (docs/benchmarks.md, "AR").

    .venv/bin/python benchmarks/bench_ar.py

On the synthetic 640×480 marker sequence (``prtar.ar.synthetic``), warm-up and the median of
several passes, baselines timed in the same run:
- tracking per frame (``MarkerTracker.update``: linearised grey, ArucoDetector with the
  default sub-pixel refinement, IPPE_SQUARE PnP with the ambiguity rule, One-Euro filter)
  against the bare ``ArucoDetector.detectMarkers`` with no corner refinement on the plain
  grey image (the least any ArUco tracker does);
- the composite step alone (sRGB decode, ``prtar.render.composite``, sRGB encode) per frame;
- the AR frame with the GL renderer (headless EGL, here Mesa llvmpipe on the CPU) when a
  context can be made.
Writes benchmarks/results/ar.json with machine metadata.
"""

from __future__ import annotations

import json

import numpy as np

import _common

OUT = _common.RESULTS / "ar.json"


def per_frame(f, frames, passes: int = 5, warmup: int = 1) -> dict:
    """``_common.timeit`` of whole passes over ``frames``, per frame in milliseconds."""
    r = _common.timeit(lambda: [f(fr) for fr in frames], repeat=passes, warmup=warmup)
    ms = 1e3 / len(frames)
    return {
        "median_ms": ms * r["median_s"],
        "min_ms": ms * r["min_s"],
        "max_ms": ms * r["max_s"],
        "passes": passes,
        "frames": len(frames),
    }


def main() -> None:
    import cv2

    from prtar.ar import compose, markers, synthetic
    from prtar.ar.pose import MarkerTracker
    from prtar.render.composite import composite

    poses, segments = synthetic.trajectory(24, 8, 8)
    seq = synthetic.generate("city", poses=poses, segments=segments, seed=1)
    frames = seq.frames
    result = {
        "machine": _common.machine("cv2"),
        "frame_size": list(seq.size),
    }

    tracker = MarkerTracker(seq.target, seq.camera_matrix)
    clock = iter(range(10**9))
    result["track"] = per_frame(lambda f: tracker.update(f, next(clock) / 30.0), frames)
    bare = markers.make_detector(seq.target.dictionary, "none")
    result["baseline_detect_no_refinement"] = per_frame(
        lambda f: bare.detectMarkers(cv2.cvtColor(f, cv2.COLOR_RGB2GRAY)), frames
    )
    h, w = frames[0].shape[:2]
    rng = np.random.default_rng(0)
    color = rng.random((h, w, 3), dtype=np.float32) * 0.2
    alpha = (rng.random((h, w), dtype=np.float32) > 0.7).astype(np.float32)
    ratio = np.ones((h, w), np.float32)
    result["composite_only"] = per_frame(
        lambda f: compose.linear_to_srgb8(
            composite(compose.srgb8_to_linear(f), color, alpha, ratio)
        ),
        frames,
    )
    try:
        result["gl_frame"] = _gl_frame(seq, frames[:8])
    except Exception as exc:  # no GL here: say so in the JSON
        result["gl_frame"] = {"skipped": f"{type(exc).__name__}: {exc}".splitlines()[0]}
    _common.write_json(OUT, result)
    print(json.dumps(result, indent=1))


def _gl_frame(seq, frames) -> dict:
    """Render + composite of a 4 cm sphere (real precompute, R = 16) on the marker."""
    import trimesh

    from prtar.ar.compose import Compositor
    from prtar.lighting.light import from_environment
    from prtar.materials import from_gltf
    from prtar.visibility import Mesh, precompute

    ico = trimesh.creation.icosphere(subdivisions=3, radius=0.04)
    mesh = Mesh(
        np.asarray(ico.vertices) + [0, 0, 0.04],
        np.asarray(ico.faces),
        np.asarray(ico.vertices) / 0.04,
    )
    asset = precompute(mesh, resolution=16, progress=False)
    light = from_environment(seq.environment, lobes=8)
    c = Compositor(
        asset, from_gltf(None), light, *seq.size, seq.camera_matrix, seq.exposure, renderer="gl"
    )
    pose = seq.marker_to_camera[0]
    out = per_frame(lambda f: c.frame(f, pose), frames, passes=3)
    c.release()
    return out


if __name__ == "__main__":
    main()
