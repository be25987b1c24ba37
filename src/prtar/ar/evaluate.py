"""Tracking accuracy against a synthetic sequence's ground truth (used by tests and docs).

Figures: corner error (detected vs. true projected corners, pixels), pose error
(translation in millimetres, rotation in degrees), PnP reprojection error (pixels), and
jitter on the still segment (standard deviation of the drawn pose over still frames).
"""

from __future__ import annotations

import math

import numpy as np

from prtar.ar.markers import detect, make_detector
from prtar.ar.pose import MarkerTracker, PoseFilter, rotation_angle
from prtar.ar.synthetic import SyntheticSequence


def true_corners(sequence: SyntheticSequence, index: int) -> np.ndarray:
    """The marker's true image corners in frame ``index``.

    Parameters
    ----------
    sequence : SyntheticSequence
    index : int
        The frame.

    Returns
    -------
    (4, 2) float
        Pixels.
    """
    pts = sequence.target.object_points()[sequence.target.marker_id]
    pose = sequence.marker_to_camera[index]
    cam = pts @ pose[:3, :3].T + pose[:3, 3]
    uv = cam @ sequence.camera_matrix.T
    return uv[:, :2] / uv[:, 2:]


def corner_errors(sequence: SyntheticSequence, refinement: str, linearize: bool = True) -> dict:
    """Detected vs. true corners over frames where the marker is fully visible.

    Parameters
    ----------
    sequence : SyntheticSequence
    refinement : str
        The ArUco corner refinement (``prtar.ar.markers``).
    linearize : bool
        Detect on the linearised grey image.

    Returns
    -------
    dict
        ``"mean_px"``, ``"max_px"``, ``"inward_px"`` (mean signed shift towards the marker's
        centre), ``"detected"`` (fraction of visible frames where the marker was found).
    """
    detector = make_detector(sequence.target.dictionary, refinement)
    errs, inward, found = [], [], 0
    visible = np.flatnonzero(sequence.marker_visible)
    for i in visible:
        corners, ids = detect(sequence.frames[i], detector, linearize)
        hit = np.flatnonzero(ids == sequence.target.marker_id)
        if not len(hit):
            continue
        found += 1
        got, true = corners[hit[0]], true_corners(sequence, i)
        errs.append(np.linalg.norm(got - true, axis=1))
        centre = true.mean(axis=0)
        towards = (centre - true) / np.linalg.norm(centre - true, axis=1, keepdims=True)
        inward.append(np.sum((got - true) * towards, axis=1))
    errs = np.concatenate(errs) if errs else np.array([math.nan])
    inward = np.concatenate(inward) if inward else np.array([math.nan])
    return {
        "mean_px": float(np.mean(errs)),
        "max_px": float(np.max(errs)),
        "inward_px": float(np.mean(inward)),
        "detected": found / max(len(visible), 1),
    }


def tracking_errors(
    sequence: SyntheticSequence,
    refinement: str | None = None,
    filtered: bool = True,
    pose_filter: PoseFilter | None = None,
    linearize: bool = True,
) -> dict:
    """Run a :class:`MarkerTracker` over the sequence and compare with the truth.

    Parameters
    ----------
    sequence : SyntheticSequence
    refinement : str, optional
        The ArUco corner refinement (None: the tracker's default).
    filtered : bool
        Filter the pose (:class:`PoseFilter`); False: the raw PnP poses.
    pose_filter : PoseFilter, optional
        The filter to use instead of the tracker's own.
    linearize : bool
        Detect on the linearised grey image.

    Returns
    -------
    dict
        Per-frame (frames,) arrays ``"status"``, ``"translation_mm"``, ``"rotation_deg"``
        (drawn pose vs. truth, nan when not drawn), ``"raw_translation_mm"``,
        ``"raw_rotation_deg"``, ``"reprojection_px"``; and scalars ``"still_jitter_mm"``,
        ``"still_jitter_deg"`` (std of the drawn pose's translation norm deviation and
        rotation about its mean over the still segment).
    """
    tracker = MarkerTracker(
        sequence.target,
        sequence.camera_matrix,
        sequence.distortion,
        refinement=refinement,
        filtered=filtered,
        pose_filter=pose_filter,
        linearize=linearize,
    )
    n = len(sequence)
    out = {
        k: np.full(n, math.nan)
        for k in (
            "translation_mm",
            "rotation_deg",
            "raw_translation_mm",
            "raw_rotation_deg",
            "reprojection_px",
        )
    }
    status, drawn = [], []
    for i in range(n):
        r = tracker.update(sequence.frames[i], float(sequence.timestamps[i]))
        status.append(r.status)
        truth = sequence.marker_to_camera[i]
        drawn.append(r.marker_to_camera)
        if r.marker_to_camera is not None:
            out["translation_mm"][i] = 1e3 * np.linalg.norm(
                r.marker_to_camera[:3, 3] - truth[:3, 3]
            )
            out["rotation_deg"][i] = math.degrees(rotation_angle(r.marker_to_camera, truth))
        if r.raw is not None:
            out["raw_translation_mm"][i] = 1e3 * np.linalg.norm(r.raw[:3, 3] - truth[:3, 3])
            out["raw_rotation_deg"][i] = math.degrees(rotation_angle(r.raw, truth))
            out["reprojection_px"][i] = r.reprojection_error
    out["status"] = np.array(status)
    still = [drawn[i] for i in np.flatnonzero(sequence.segments == "still") if drawn[i] is not None]
    still = still[len(still) // 4 :]  # let the filter settle after the motion stops
    if len(still) >= 2:
        t = np.array([p[:3, 3] for p in still])
        out["still_jitter_mm"] = float(1e3 * np.sqrt(np.mean(np.sum((t - t.mean(0)) ** 2, 1))))
        ref = still[0]
        angles = np.array([rotation_angle(ref, p) for p in still])
        out["still_jitter_deg"] = float(math.degrees(np.std(angles)))
    else:
        out["still_jitter_mm"] = out["still_jitter_deg"] = math.nan
    return out
