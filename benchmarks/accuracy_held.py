"""Held frames of a lost marker (docs/accuracy.md, "AR", "Held frames").

    .venv/bin/python benchmarks/accuracy_held.py

Synthetic pans that take the marker out of view (``prtar.ar.synthetic.trajectory``: a short
orbit, a still segment, then a pan of 0.9 m aside over N frames), 640×480. For each held
frame (``MarkerTracker``'s hold after the marker is lost) the object's centre, 4 cm above
the marker, along the drawn pose against the true one: the angle from the camera (degrees)
and the distance in the image (pixels, where both project in front of the camera), for the
pose predicted from the last motion (``MarkerTracker.predict``) and for the last pose kept
still. Prints a Markdown table.
"""

from __future__ import annotations

import numpy as np


def held_errors(n_away: int, seed: int = 1):
    from prtar.ar import synthetic
    from prtar.ar.pose import MarkerTracker

    poses, segments = synthetic.trajectory(n_orbit=4, n_still=4, n_away=n_away)
    seq = synthetic.generate("city", poses=poses, segments=segments, seed=seed)
    centre = np.array([0.0, 0.0, 0.04, 1.0])
    k = seq.camera_matrix

    def errors(drawn, truth):
        a, b = (drawn @ centre)[:3], (truth @ centre)[:3]
        angle = np.degrees(np.arccos(np.clip(a @ b / np.linalg.norm(a) / np.linalg.norm(b), -1, 1)))
        pixels = np.nan
        if a[2] > 0 and b[2] > 0:
            pixels = np.linalg.norm((k @ a)[:2] / a[2] - (k @ b)[:2] / b[2])
        return angle, pixels

    out = {}
    for predicted in (True, False):
        tracker = MarkerTracker(seq.target, k)
        if not predicted:
            tracker.predict = lambda t, tracker=tracker: tracker._last.copy()
        rows = []
        for i, (f, t) in enumerate(zip(seq.frames, seq.timestamps, strict=True)):
            r = tracker.update(f, t)
            if r.status == "held" and seq.segments[i] == "away":
                rows.append(errors(r.marker_to_camera, seq.marker_to_camera[i]))
        out[predicted] = np.array(rows)
    return out


def main() -> None:
    print("| pan frames | held frame | predicted ° | still ° | predicted px | still px |")
    print("|---|---|---|---|---|---|")
    for n_away in (40, 60, 90):
        e = held_errors(n_away)
        for j, (p, s) in enumerate(zip(e[True], e[False], strict=True), start=1):
            print(f"| {n_away} | {j} | {p[0]:.2f} | {s[0]:.2f} | {p[1]:.1f} | {s[1]:.1f} |")


if __name__ == "__main__":
    main()
