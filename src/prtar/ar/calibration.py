"""Camera calibration from ChArUco board views.

``cv2.aruco.CharucoDetector`` finds the board's chessboard corners (interpolated from its
ArUco markers, sub-pixel refined); ``cv2.calibrateCamera`` (pinhole + 5 radial/tangential
coefficients) or ``cv2.fisheye.calibrate`` (Kannala-Brandt, 4 coefficients) fits the
intrinsics. The fisheye model cannot represent rays at or beyond 90° from the axis
(docs/method.md §6): use it for lenses up to ~160°, not for the 185° lighting camera.

The result is a :class:`prtar.intrinsics.Calibration`, saved and read by
:mod:`prtar.intrinsics` (OpenCV-compatible YAML; re-exported here as ``load``, ``read``,
``save``).
"""

from __future__ import annotations

from dataclasses import dataclass

import cv2
import numpy as np

from prtar.ar.markers import dictionary, dictionary_attribute, to_gray
from prtar.errors import PrtarError
from prtar.intrinsics import Calibration, load, read, save  # noqa: F401 - this module's API
from prtar.render.camera import look_at

#: Fewest usable board views accepted; and fewest corners for a view to count.
MIN_VIEWS = 5
MIN_CORNERS = 8


@dataclass(frozen=True)
class BoardSpec:
    """A ChArUco board: squares across × down, square and marker sides in metres."""

    cols: int = 7
    rows: int = 5
    square: float = 0.04
    marker: float = 0.03
    dictionary: str = "4x4_50"

    def board(self):
        return cv2.aruco.CharucoBoard(
            (self.cols, self.rows), self.square, self.marker, dictionary(self.dictionary)
        )

    def spec(self) -> str:
        return f"charuco:{self.cols}x{self.rows},{self.square:g},{self.marker:g},{self.dictionary}"


@dataclass
class ViewReport:
    """One calibration view: its index in the input, the board corners found, and either
    its RMS reprojection error under the fitted model (pixels) or why it was not used."""

    index: int
    corners: int
    rms_px: float | None = None
    rejected: str | None = None


def parse_board(spec: str) -> BoardSpec:
    """Parse ``charuco:COLSxROWS,SQUARE,MARKER,DICT`` (metres).

    e.g. ``charuco:7x5,0.04,0.03,4x4_50``
    """
    text = str(spec).strip()
    if not text.lower().startswith("charuco:"):
        raise PrtarError(f"bad board {spec!r}: expected charuco:COLSxROWS,SQUARE,MARKER,DICT")
    try:
        size, square, marker, dict_name = text.split(":", 1)[1].split(",")
        cols, rows = (int(v) for v in size.lower().split("x"))
        out = BoardSpec(cols, rows, float(square), float(marker), dict_name.strip())
    except ValueError:
        raise PrtarError(
            f"bad board {spec!r}: expected charuco:COLSxROWS,SQUARE,MARKER,DICT"
        ) from None
    if cols < 3 or rows < 3 or not 0 < out.marker < out.square:
        raise PrtarError(f"bad board {spec!r}: need ≥ 3×3 squares and 0 < MARKER < SQUARE")

    dictionary_attribute(out.dictionary)
    return out


def detect_board(image: np.ndarray, spec: BoardSpec, detector=None):
    """ChArUco corners of one view.

    Parameters
    ----------
    image : (h, w, 3) or (h, w) uint8
        RGB or grey.
    spec : BoardSpec
        The printed board.
    detector : cv2.aruco.CharucoDetector, optional
        One made beforehand for ``spec`` (default: a new one).

    Returns
    -------
    corners : (n, 2) float
        Pixels; possibly empty.
    ids : (n,) int
        The corners' ids.
    """
    detector = detector or cv2.aruco.CharucoDetector(spec.board())
    corners, ids, _, _ = detector.detectBoard(to_gray(image, linearize=False))
    if ids is None or len(ids) == 0:
        return np.zeros((0, 2)), np.zeros(0, dtype=int)
    return np.asarray(corners, float).reshape(-1, 2), np.asarray(ids).ravel().astype(int)


def calibrate(
    images, spec: BoardSpec, fisheye: bool = False, progress=None, views: list | None = None
) -> Calibration:
    """Calibrate from board views (an iterable of images of one size).

    Views with fewer than ``MIN_CORNERS`` corners are skipped; fewer than ``MIN_VIEWS``
    usable views raise :class:`PrtarError`.

    Parameters
    ----------
    images : iterable of (h, w, 3) or (h, w) uint8
        The views, RGB or grey, all of one size.
    spec : BoardSpec
        The printed board.
    fisheye : bool
        Fit OpenCV's fisheye model instead of the pinhole one.
    progress : callable, optional
        Called with the number of views seen after each.
    views : list, optional
        A list to append one :class:`ViewReport` per image to, in order (each used view's
        RMS reprojection error under the fitted model, or why it was rejected), as OpenCV's
        calibration samples report them.

    Returns
    -------
    Calibration
    """
    board = spec.board()
    detector = cv2.aruco.CharucoDetector(board)
    chess = np.asarray(board.getChessboardCorners(), dtype=np.float64)
    object_points, image_points, size, seen = [], [], None, 0
    reports = []
    for image in images:
        seen += 1
        h, w = image.shape[:2]
        if size is None:
            size = (w, h)
        elif size != (w, h):
            raise PrtarError(f"calibration views differ in size: {size} and {(w, h)}")
        corners, ids = detect_board(image, spec, detector)
        if len(ids) >= MIN_CORNERS:
            object_points.append(chess[ids])
            image_points.append(corners)
            reports.append(ViewReport(seen - 1, len(ids)))
        else:
            why = "no board found" if len(ids) == 0 else f"{len(ids)} corners (< {MIN_CORNERS})"
            reports.append(ViewReport(seen - 1, len(ids), rejected=why))
        if progress is not None:
            progress(seen)
    if views is not None:
        views.extend(reports)
    if len(object_points) < MIN_VIEWS:
        raise PrtarError(
            f"only {len(object_points)} of {seen} views show the board ({spec.spec()}) with "
            f"≥ {MIN_CORNERS} corners; need ≥ {MIN_VIEWS} views from different angles"
        )
    if fisheye:
        flags = cv2.fisheye.CALIB_RECOMPUTE_EXTRINSIC | cv2.fisheye.CALIB_FIX_SKEW
        rms, k, d, rvecs, tvecs = cv2.fisheye.calibrate(
            [p.reshape(-1, 1, 3) for p in object_points],
            [p.reshape(-1, 1, 2) for p in image_points],
            size,
            np.eye(3),
            np.zeros(4),
            flags=flags,
            criteria=(cv2.TERM_CRITERIA_COUNT + cv2.TERM_CRITERIA_EPS, 100, 1e-9),
        )
    else:
        rms, k, d, rvecs, tvecs = cv2.calibrateCamera(
            [p.astype(np.float32) for p in object_points],
            [p.astype(np.float32) for p in image_points],
            size,
            None,
            None,
        )
    used = [r for r in reports if r.rejected is None]
    for r, obj, img, rvec, tvec in zip(
        used, object_points, image_points, rvecs, tvecs, strict=True
    ):
        if fisheye:
            seen_at = cv2.fisheye.projectPoints(obj.reshape(-1, 1, 3), rvec, tvec, k, d)[0]
        else:
            seen_at = cv2.projectPoints(obj, rvec, tvec, k, d)[0]
        r.rms_px = float(np.sqrt(np.mean(np.sum((seen_at.reshape(-1, 2) - img) ** 2, axis=1))))
    return Calibration(
        np.asarray(k, float),
        np.asarray(d, float).ravel(),
        size,
        float(rms),
        "fisheye" if fisheye else "pinhole",
        len(object_points),
    )


def board_image(spec: BoardSpec, pixels_per_metre: float = 4000.0, margin: int = 40):
    """The board to print: (h, w) uint8 with a white margin (print at the stated scale)."""
    square = int(round(spec.square * pixels_per_metre))  # whole pixels per square
    w, h = spec.cols * square, spec.rows * square
    img = spec.board().generateImage((w, h))
    return np.pad(img, margin, constant_values=255)


def synthetic_views(
    spec: BoardSpec,
    camera_matrix: np.ndarray,
    distortion: np.ndarray | None,
    size: tuple[int, int],
    count: int = 12,
    seed: int = 0,
    supersample: int = 2,
    noise: float = 1.0,
    fisheye: bool = False,
) -> tuple[list[np.ndarray], np.ndarray]:
    """Rendered views of a printed board with known intrinsics and poses (ground truth).

    Each output pixel is traced back exactly: supersampled pixel → undistorted normalised
    ray (``cv2.undistortPoints`` or ``cv2.fisheye.undistortPoints``, iterative) → the
    board plane through the inverse of the homography [r₁ r₂ t] → the board texture
    (``cv2.remap``). Box-filtered down, mild noise.

    Parameters
    ----------
    spec : BoardSpec
        The printed board.
    camera_matrix : (3, 3) float
        The true intrinsics.
    distortion : (k,) float or None
        The true OpenCV distortion coefficients (fisheye: 4).
    size : (int, int)
        (w, h) pixels.
    count : int
        Views.
    seed : int
        The random poses' and the noise's seed.
    supersample : int
        Samples per pixel along each axis, box-filtered down.
    noise : float
        Gaussian noise, 8-bit levels (standard deviation).
    fisheye : bool
        Distort with OpenCV's fisheye model.

    Returns
    -------
    images : list of (h, w) uint8
        Grey views.
    poses : (count, 4, 4) float
        board_to_camera (OpenCV's board frame: origin at the top-left corner, x right,
        y down).
    """
    rng = np.random.default_rng(seed)
    ppm = 3000.0
    margin = 0.02
    texture = board_image(spec, ppm, int(round(margin * ppm))).astype(np.float32) / 255.0
    width, height = size
    f = int(supersample)
    v, u = np.mgrid[0 : height * f, 0 : width * f].astype(np.float64)
    pix = np.stack([(u + 0.5) / f - 0.5, (v + 0.5) / f - 0.5], axis=-1).reshape(-1, 1, 2)
    dist = np.zeros(5) if distortion is None else np.asarray(distortion, float)
    k = np.asarray(camera_matrix, float)
    if fisheye:  # Kannala-Brandt, 4 coefficients
        normal = cv2.fisheye.undistortPoints(
            pix,
            k,
            dist[:4],
            R=np.eye(3),
            P=np.eye(3),
            criteria=(cv2.TERM_CRITERIA_COUNT | cv2.TERM_CRITERIA_EPS, 40, 1e-10),
        ).reshape(-1, 2)
    else:
        normal = cv2.undistortPoints(
            pix,
            k,
            dist,
            R=np.eye(3),
            P=np.eye(3),
            criteria=(cv2.TERM_CRITERIA_COUNT | cv2.TERM_CRITERIA_EPS, 40, 1e-10),
        ).reshape(-1, 2)
    rays = np.column_stack([normal, np.ones(len(normal))])
    centre = np.array([spec.cols * spec.square / 2, spec.rows * spec.square / 2, 0.0])
    images, poses = [], []
    texel = np.array([[ppm, 0, margin * ppm - 0.5], [0, ppm, margin * ppm - 0.5], [0, 0, 1]])
    for _ in range(count):
        # Camera 0.3–0.45 m from the board centre, 15–50° off its normal.
        dist_m = rng.uniform(0.3, 0.45)
        tilt, az = np.radians(rng.uniform(15, 50)), rng.uniform(0, 2 * np.pi)
        offset = dist_m * np.array(
            [np.sin(tilt) * np.cos(az), np.sin(tilt) * np.sin(az), -np.cos(tilt)]
        )
        aim = centre + np.append(rng.uniform(-0.05, 0.05, 2), 0.0)
        m = look_at(centre + offset, aim)  # board z points away from the camera side
        roll = rng.uniform(-0.3, 0.3)
        c, s = np.cos(roll), np.sin(roll)
        m[:3] = np.array([[c, -s, 0], [s, c, 0], [0, 0, 1]]) @ m[:3]
        plane = m[:3, [0, 1, 3]]
        board = rays @ np.linalg.inv(plane).T
        board = board[:, :2] / board[:, 2:]
        tex = np.column_stack([board, np.ones(len(board))]) @ texel.T
        mx = tex[:, 0].reshape(height * f, width * f).astype(np.float32)
        my = tex[:, 1].reshape(height * f, width * f).astype(np.float32)
        big = cv2.remap(
            texture, mx, my, cv2.INTER_LINEAR, borderMode=cv2.BORDER_CONSTANT, borderValue=0.45
        )
        small = cv2.resize(big, (width, height), interpolation=cv2.INTER_AREA)
        out = small * 255.0 + rng.normal(0.0, noise, small.shape)
        images.append(np.clip(np.rint(out), 0, 255).astype(np.uint8))
        poses.append(m)
    return images, np.array(poses)
