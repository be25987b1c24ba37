"""Marker pose: IPPE PnP, the planar two-fold ambiguity, One-Euro filtering, marker loss.

Conventions (docs/architecture.md): OpenCV camera (x right, y down, z forward);
``marker_to_camera`` is the thesis's M_cm, a 4×4 array mapping marker-frame column vectors
(metres) into the camera frame.

The two-fold ambiguity (docs/accuracy.md): a planar square seen nearly head-on has two poses that
reproject almost equally well; ``cv2.solvePnPGeneric`` with ``SOLVEPNP_IPPE_SQUARE``
returns both, with their RMS reprojection errors. :func:`choose_pose` takes the better one
when their errors differ by a wide margin (ratio < ``AMBIGUITY_RATIO``), and otherwise — the
ambiguous case, where the error ordering is noise — the one nearest the previous pose.
"""

from __future__ import annotations

import math
from dataclasses import dataclass

import cv2
import numpy as np
from scipy.spatial.transform import Rotation

from prtar.ar.markers import DEFAULT_REFINEMENT, MarkerTarget, detect, make_detector

#: Error ratio (best / second) above which the two IPPE solutions are called ambiguous and
#: continuity decides. Measured (tests/ar/test_pose.py setting, 0.3 px corner noise on a
#: 5 cm marker 1.5 m away, tilted 20°): lowest-error picks the mirrored pose in 86 of 200
#: draws; this rule at 0.6 in 23, at 0.3 in 3, at 0.15 in 1.
AMBIGUITY_RATIO = 0.15
#: Frames a lost marker is held (drawn at the pose its last motion predicts,
#: :func:`extrapolate`) before the object stops being drawn.
HOLD_FRAMES = 5
#: The next frame's marker search runs inside the last frame's corners' box grown by this
#: share of its size on each side (at least ``ROI_MIN_PIXELS``); where the marker is not
#: found there the whole frame is searched the same frame. It finds the same corners as the
#: whole-frame search (tests/ar/test_pose.py) in less time (docs/benchmarks.md, "Figures
#: behind the code's constants").
ROI_MARGIN = 0.5
ROI_MIN_PIXELS = 24


@dataclass
class PoseCandidate:
    """One PnP solution: rotation vector (3,), translation (3,) metres, RMS error pixels."""

    rvec: np.ndarray
    tvec: np.ndarray
    error: float

    @property
    def matrix(self) -> np.ndarray:
        return pose_matrix(self.rvec, self.tvec)


def pose_matrix(rvec: np.ndarray, tvec: np.ndarray) -> np.ndarray:
    """4×4 ``marker_to_camera`` from a Rodrigues vector (3,) and translation (3,) metres."""
    m = np.eye(4)
    m[:3, :3] = cv2.Rodrigues(np.asarray(rvec, dtype=float).reshape(3))[0]
    m[:3, 3] = np.asarray(tvec, dtype=float).reshape(3)
    return m


def rotation_vector(matrix: np.ndarray) -> np.ndarray:
    """Rodrigues vector (3,) of a 4×4 or 3×3 transform's rotation."""
    return cv2.Rodrigues(np.asarray(matrix, dtype=float)[:3, :3])[0].ravel()


def rotation_angle(a: np.ndarray, b: np.ndarray) -> float:
    """Angle (radians) of the rotation between two 4×4 / 3×3 transforms."""
    r = np.asarray(a)[:3, :3].T @ np.asarray(b)[:3, :3]
    return float(math.acos(np.clip((np.trace(r) - 1.0) / 2.0, -1.0, 1.0)))


def solve_pnp(
    object_points: np.ndarray,
    image_points: np.ndarray,
    camera_matrix: np.ndarray,
    distortion: np.ndarray | None = None,
    square: bool = True,
) -> list[PoseCandidate]:
    """All PnP solutions, best (lowest RMS error) first.

    Parameters
    ----------
    object_points : (4, 3) or (n, 3) float
        (4, 3) in the order of ``markers.square_object_points`` for ``square``
        (``SOLVEPNP_IPPE_SQUARE``), else (n, 3) coplanar on z = 0 (``SOLVEPNP_IPPE``).
    image_points : (n, 2) float
        Pixels.
    camera_matrix : (3, 3) float
        Intrinsics.
    distortion : (k,) float, optional
        OpenCV coefficients.
    square : bool
        The points are one square marker's corners.

    Returns
    -------
    list of PoseCandidate
        Best first.
    """
    flag = cv2.SOLVEPNP_IPPE_SQUARE if square else cv2.SOLVEPNP_IPPE  # by name: 4.x ≠ 5.x
    dist = np.zeros(5) if distortion is None else np.asarray(distortion, dtype=float).ravel()
    ok, rvecs, tvecs, errors = cv2.solvePnPGeneric(
        np.ascontiguousarray(object_points, dtype=np.float64).reshape(-1, 1, 3),
        np.ascontiguousarray(image_points, dtype=np.float64).reshape(-1, 1, 2),
        np.asarray(camera_matrix, dtype=float),
        dist,
        flags=flag,
    )
    if not ok:
        return []
    errors = np.asarray(errors, dtype=float).ravel()
    out = [
        PoseCandidate(np.asarray(r).ravel(), np.asarray(t).ravel(), float(e))
        for r, t, e in zip(rvecs, tvecs, errors, strict=True)
    ]
    # A pose that puts the marker behind the camera is not a solution.
    out = [c for c in out if c.tvec[2] > 0]
    return sorted(out, key=lambda c: c.error)


def error_ratio(candidates: list[PoseCandidate]) -> float:
    """best / second RMS error; 0 when there is only one solution, 1 = fully ambiguous."""
    if len(candidates) < 2:
        return 0.0
    return candidates[0].error / max(candidates[1].error, 1e-12)


def choose_pose(
    candidates: list[PoseCandidate], previous: np.ndarray | None
) -> tuple[PoseCandidate | None, bool]:
    """Pick the solution (module docstring rule). Returns (candidate, ambiguous)."""
    if not candidates:
        return None, False
    ambiguous = error_ratio(candidates) > AMBIGUITY_RATIO
    if ambiguous and previous is not None:
        best = min(candidates, key=lambda c: rotation_angle(previous, c.matrix))
        return best, True
    return candidates[0], ambiguous


class OneEuroFilter:
    """One-Euro low-pass filter (Casiez, Roussel, Vogel, CHI 2012) over a vector signal.

    Cut-off f_c = min_cutoff + beta · |ẋ| (Hz); smoothing α = 1 / (1 + τ/Δt), τ = 1/(2π f_c).
    Slow motion → low cut-off (no jitter); fast motion → high cut-off (little lag).
    """

    def __init__(self, min_cutoff: float = 1.0, beta: float = 0.0, d_cutoff: float = 1.0):
        self.min_cutoff, self.beta, self.d_cutoff = float(min_cutoff), float(beta), float(d_cutoff)
        self.reset()

    def reset(self) -> None:
        self._x = None
        self._dx = None
        self._t = None

    @staticmethod
    def _alpha(dt: float, cutoff: float) -> float:
        tau = 1.0 / (2.0 * math.pi * cutoff)
        return 1.0 / (1.0 + tau / dt)

    def __call__(self, x: np.ndarray, t: float) -> np.ndarray:
        x = np.asarray(x, dtype=float)
        if self._x is None or t <= self._t:
            self._x, self._dx, self._t = x.copy(), np.zeros_like(x), float(t)
            return x.copy()
        dt = float(t) - self._t
        dx = (x - self._x) / dt
        a_d = self._alpha(dt, self.d_cutoff)
        self._dx = a_d * dx + (1.0 - a_d) * self._dx
        cutoff = self.min_cutoff + self.beta * float(np.linalg.norm(self._dx))
        a = self._alpha(dt, cutoff)
        self._x = a * x + (1.0 - a) * self._x
        self._t = float(t)
        return self._x.copy()


def _quaternion(r: np.ndarray) -> np.ndarray:
    """Unit quaternion (w, x, y, z) of a 3×3 rotation (Shepperd's method, vectorless)."""
    x, y, z, w = Rotation.from_matrix(r).as_quat()
    return np.array([w, x, y, z])


def _rotation(q: np.ndarray) -> np.ndarray:
    q = q / np.linalg.norm(q)
    return Rotation.from_quat([q[1], q[2], q[3], q[0]]).as_matrix()


class PoseFilter:
    """One-Euro filter on a 4×4 pose: translation (metres) and rotation (unit quaternion,
    sign-aligned with the last output so that q and −q do not fight).

    Defaults (cut-off 1 Hz at rest, β = 200 per m/s and per quaternion-unit/s) were chosen on
    the synthetic sequence: they keep the lag during the orbit and the pan to ~1.5 mm mean
    while the still segment stays still (docs/accuracy.md, section AR).
    """

    def __init__(
        self,
        min_cutoff: float = 1.0,
        beta_translation: float = 200.0,
        beta_rotation: float = 200.0,
    ):
        self.translation = OneEuroFilter(min_cutoff, beta_translation)
        self.rotation = OneEuroFilter(min_cutoff, beta_rotation)
        self._q = None

    def reset(self) -> None:
        self.translation.reset()
        self.rotation.reset()
        self._q = None

    def __call__(self, pose: np.ndarray, t: float) -> np.ndarray:
        q = _quaternion(pose[:3, :3])
        if self._q is not None and np.dot(q, self._q) < 0:
            q = -q
        qf = self.rotation(q, t)
        qf /= np.linalg.norm(qf)
        self._q = qf
        out = np.eye(4)
        out[:3, :3] = _rotation(qf)
        out[:3, 3] = self.translation(pose[:3, 3], t)
        return out


def extrapolate(previous: np.ndarray, last: np.ndarray, steps: float) -> np.ndarray:
    """``last`` moved on by ``steps`` times the motion from ``previous`` to ``last``.

    previous, last : (4, 4) marker_to_camera of two frames. The motion between them is
    taken in the camera frame, ``delta = last · previous⁻¹`` (a camera pan is a pure
    rotation there, a dolly a pure translation); ``steps`` of it are its rotation vector and
    translation scaled by ``steps`` (the constant-velocity model), applied before ``last``.

    Parameters
    ----------
    previous, last : (4, 4) float
        marker_to_camera of two frames.
    steps : float
        How many of the motions between them to move on.

    Returns
    -------
    (4, 4) float64
        The extrapolated marker_to_camera.
    """
    delta = np.asarray(last, float) @ np.linalg.inv(np.asarray(previous, float))
    rvec = cv2.Rodrigues(delta[:3, :3])[0].ravel()
    step = pose_matrix(rvec * float(steps), delta[:3, 3] * float(steps))
    return step @ np.asarray(last, float)


@dataclass
class TrackResult:
    """One frame's answer.

    Attributes
    ----------
    status : str
        "tracked" (seen this frame), "held" (lost, drawn at the pose predicted from the
        last motion) or "lost" (not drawn).
    marker_to_camera : (4, 4) float or None
        Filtered pose to draw with, None when lost.
    raw : (4, 4) float or None
        Unfiltered PnP pose of this frame.
    reprojection_error : float
        RMS pixels of the chosen PnP solution (nan if not seen).
    ambiguous : bool
        The two IPPE solutions were nearly equally good.
    corners : (n, 2) float
        Detected image points used (pixels), empty when not seen.
    """

    status: str
    marker_to_camera: np.ndarray | None
    raw: np.ndarray | None
    reprojection_error: float
    ambiguous: bool
    corners: np.ndarray

    @property
    def drawn(self) -> bool:
        return self.marker_to_camera is not None


class MarkerTracker:
    """Per-frame marker pose with ambiguity handling, filtering and the lost-marker policy.

    Thin state around :func:`detect`, :func:`solve_pnp`, :func:`choose_pose` and
    :class:`PoseFilter`. ``filtered=False`` gives the raw PnP poses (still with the
    ambiguity rule and the hold policy).

    The hold policy: for up to ``hold_frames`` frames after the marker is lost, the pose is
    the last drawn pose moved on at the velocity of the last two tracked frames
    (:func:`extrapolate`, by the time since the last one), so that the object stays on the
    floor where the video moves it (the marker leaves the view mostly as the camera pans),
    instead of standing still on the screen while the room slides past. With one tracked
    frame only, the last pose itself is kept.
    """

    def __init__(
        self,
        target: MarkerTarget,
        camera_matrix: np.ndarray,
        distortion: np.ndarray | None = None,
        refinement: str | None = None,
        hold_frames: int = HOLD_FRAMES,
        filtered: bool = True,
        pose_filter: PoseFilter | None = None,
        linearize: bool = True,
        region: bool = True,
    ):
        self.target = target
        self.camera_matrix = np.asarray(camera_matrix, dtype=float)
        self.distortion = None if distortion is None else np.asarray(distortion, dtype=float)
        self.detector = make_detector(target.dictionary, refinement or DEFAULT_REFINEMENT)
        self.hold_frames = int(hold_frames)
        self.linearize = bool(linearize)
        self.filter = (pose_filter or PoseFilter()) if filtered else None
        self._object = target.object_points()
        self._last = None  # last drawn pose
        self._history: list[tuple[float, np.ndarray]] = []  # the last two tracked (t, pose)
        self._last_raw = None
        self._missed = 0
        #: search near the last frame's corners first (``ROI_MARGIN``)
        self.region = bool(region)
        self._last_corners = None  # (k, 2) image points of the last frame that saw it

    def _search_box(self, shape) -> tuple[int, int, int, int] | None:
        """(x0, y0, x1, y1) pixels around the last frame's corners, or None."""
        if not self.region or self._last_corners is None or len(self._last_corners) == 0:
            return None
        lo, hi = self._last_corners.min(axis=0), self._last_corners.max(axis=0)
        pad = np.maximum(ROI_MARGIN * (hi - lo), ROI_MIN_PIXELS)
        h, w = shape[:2]
        x0, y0 = (int(max(np.floor(v), 0)) for v in lo - pad)
        x1, y1 = int(min(np.ceil(hi[0] + pad[0]), w)), int(min(np.ceil(hi[1] + pad[1]), h))
        if x1 - x0 < 2 * ROI_MIN_PIXELS or y1 - y0 < 2 * ROI_MIN_PIXELS:
            return None
        return x0, y0, x1, y1

    def _detect(self, image: np.ndarray) -> tuple[np.ndarray, np.ndarray, list[int]]:
        """Corners, ids and the indices of this target's markers: inside the search box
        when one of them is found there, else over the whole frame."""
        box = self._search_box(image.shape)
        if box is not None:
            x0, y0, x1, y1 = box
            corners, ids = detect(image[y0:y1, x0:x1], self.detector, self.linearize)
            keep = [k for k, i in enumerate(ids) if int(i) in self._object]
            if keep:
                return corners + np.array([x0, y0], dtype=float), ids, keep
        corners, ids = detect(image, self.detector, self.linearize)
        return corners, ids, [k for k, i in enumerate(ids) if int(i) in self._object]

    def measure(self, image: np.ndarray) -> tuple[PoseCandidate | None, bool, np.ndarray]:
        """Detect and solve PnP on one frame, without touching the filter/hold state (the
        search box follows the corners found)."""
        corners, ids, keep = self._detect(image)
        self._last_corners = np.concatenate([corners[k] for k in keep]) if keep else None
        if not keep:
            return None, False, np.zeros((0, 2))
        obj = np.concatenate([self._object[int(ids[k])] for k in keep])
        img = np.concatenate([corners[k] for k in keep])
        square = self.target.grid is None
        candidates = solve_pnp(obj, img, self.camera_matrix, self.distortion, square=square)
        chosen, ambiguous = choose_pose(candidates, self._last_raw)
        return chosen, ambiguous, img

    def update(self, image: np.ndarray, timestamp: float) -> TrackResult:
        """Track one frame taken at ``timestamp`` seconds."""
        chosen, ambiguous, img = self.measure(image)
        if chosen is None:
            self._missed += 1
            self._last_raw = None if self._missed > self.hold_frames else self._last_raw
            if self._last is not None and self._missed <= self.hold_frames:
                return TrackResult("held", self.predict(timestamp), None, math.nan, False, img)
            self._last = None
            self._history = []
            if self.filter is not None:
                self.filter.reset()
            return TrackResult("lost", None, None, math.nan, False, img)
        self._missed = 0
        raw = chosen.matrix
        self._last_raw = raw
        pose = raw if self.filter is None else self.filter(raw, timestamp)
        self._last = pose
        self._history = [*self._history[-1:], (float(timestamp), pose.copy())]
        return TrackResult("tracked", pose.copy(), raw, chosen.error, ambiguous, img)

    def predict(self, timestamp: float) -> np.ndarray:
        """The pose at ``timestamp`` seconds continued from the last two tracked frames'
        motion (:func:`extrapolate`); the last pose where there is no motion to continue."""
        if len(self._history) < 2:
            return self._last.copy()
        (t0, p0), (t1, p1) = self._history
        if not t1 > t0 or not math.isfinite(timestamp):
            return self._last.copy()
        return extrapolate(p0, p1, (float(timestamp) - t1) / (t1 - t0))
