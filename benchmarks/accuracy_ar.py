"""Accuracy of prtar.ar tracking and calibration (docs/accuracy.md, "AR").

    .venv/bin/python benchmarks/accuracy_ar.py

Against the synthetic ground truth (``prtar.ar.synthetic``: 640×480, f = 600 px, a 15 cm
4x4_50 marker 0.45–0.6 m away, 2× supersampled, 0.6 px blur, 1.5-level noise; 88 frames:
48 orbit, 16 still, 24 pan away and back):
- every corner refinement, detecting on the sRGB grey image or on the linearised one:
  corner error against the true projection (mean, max, mean inward shift), and pose error;
- the One-Euro filter's effect (default parameters) on error and still-camera jitter;
- ChArUco calibration of synthetic views (known K) over seeds.
Prints a Markdown table per part.
"""

from __future__ import annotations

import numpy as np


def main() -> None:
    from prtar.ar import calibration, evaluate, synthetic

    seq = synthetic.generate("city", seed=0)
    print(f"sequence: {len(seq)} frames, marker fully visible in {seq.marker_visible.sum()}\n")
    print("| refinement | grey | corner mean px | corner max px | inward px | pose mm | pose ° |")
    print("|---|---|---|---|---|---|---|")
    for refinement in ("none", "subpix", "contour", "apriltag"):
        for linearize in (False, True):
            c = evaluate.corner_errors(seq, refinement, linearize)
            e = evaluate.tracking_errors(seq, refinement, filtered=False, linearize=linearize)
            ok = e["status"] == "tracked"
            print(
                f"| {refinement} | {'linear' if linearize else 'sRGB'} | {c['mean_px']:.3f} | "
                f"{c['max_px']:.3f} | {c['inward_px']:+.3f} | "
                f"{np.mean(e['raw_translation_mm'][ok]):.2f} | "
                f"{np.mean(e['raw_rotation_deg'][ok]):.3f} |"
            )
    print(
        "\n| pose | mean mm | max mm | mean ° | max ° | still jitter mm | still jitter ° |"
        " reprojection px |"
    )
    print("|---|---|---|---|---|---|---|---|")
    for filtered in (False, True):
        e = evaluate.tracking_errors(seq, filtered=filtered)
        ok = e["status"] == "tracked"
        print(
            f"| {'One-Euro' if filtered else 'raw'} | {np.mean(e['translation_mm'][ok]):.2f} | "
            f"{np.max(e['translation_mm'][ok]):.2f} | {np.mean(e['rotation_deg'][ok]):.3f} | "
            f"{np.max(e['rotation_deg'][ok]):.3f} | {e['still_jitter_mm']:.3f} | "
            f"{e['still_jitter_deg']:.4f} | {np.nanmean(e['reprojection_px']):.3f} |"
        )
    print("\n| calibration | seed | views | RMS px | fx | fy | cx | cy (relative error) |")
    print("|---|---|---|---|---|---|---|---|")
    spec = calibration.BoardSpec()
    k = np.array([[620.0, 0, 322.0], [0, 615.0, 236.0], [0, 0, 1]])
    d = np.array([-0.12, 0.05, 0.001, -0.0005, 0.0])
    for seed in range(3):
        images, _ = calibration.synthetic_views(spec, k, d, (640, 480), 20, seed, 1)
        c = calibration.calibrate(images, spec)
        f = c.camera_matrix
        rel = [
            f[0, 0] / k[0, 0] - 1,
            f[1, 1] / k[1, 1] - 1,
            f[0, 2] / k[0, 2] - 1,
            f[1, 2] / k[1, 2] - 1,
        ]
        print(
            f"| pinhole | {seed} | {c.views} | {c.rms:.3f} | "
            + " | ".join(f"{100 * r:+.2f} %" for r in rel)
            + " |"
        )


if __name__ == "__main__":
    main()
