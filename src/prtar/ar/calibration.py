"""Camera calibration from ChArUco board views, saved as OpenCV-compatible YAML.

``cv2.aruco.CharucoDetector`` finds the board's chessboard corners (interpolated from its
ArUco markers, sub-pixel refined); ``cv2.calibrateCamera`` (pinhole + 5 radial/tangential
coefficients) or ``cv2.fisheye.calibrate`` (Kannala-Brandt, 4 coefficients) fits the
intrinsics. The fisheye model cannot represent rays at or beyond 90° from the axis
(docs/method.md §6): use it for lenses up to ~160°, not for the 185° lighting camera.

The YAML holds ``camera_matrix``, ``distortion_coefficients``, ``image_width``,
``image_height``, ``rms`` (pixels), ``model`` ("pinhole" | "fisheye") and ``views``, written
with ``cv2.FileStorage`` so OpenCV programs read it directly; a fisheye calibration also
carries ``K`` and ``D``, the keys cv2.fisheye programs read. :func:`read` is the one reader
of calibration files for every command (``track``, ``render --calib``, ``ar``, ``live``, a
fisheye ``--lens``): it takes this layout, OpenCV's other usual key names and ROS
``camera_info``.
"""

from __future__ import annotations

from dataclasses import dataclass, replace

import numpy as np

from prtar.errors import PrtarError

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
        import cv2

        from prtar.ar.markers import dictionary

        return cv2.aruco.CharucoBoard(
            (self.cols, self.rows), self.square, self.marker, dictionary(self.dictionary)
        )

    def spec(self) -> str:
        return f"charuco:{self.cols}x{self.rows},{self.square:g},{self.marker:g},{self.dictionary}"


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
    from prtar.ar.markers import dictionary_attribute

    dictionary_attribute(out.dictionary)
    return out


#: The distortion-free aspect ratios of a calibration and of the images it is used for may
#: differ by this much (relative) before the pair is refused as a crop of another size.
ASPECT_TOLERANCE = 0.01
#: A calibration whose reprojection RMS is above this (pixels) is worth redoing: warn.
RMS_WARNING_PX = 1.0


@dataclass
class Calibration:
    """Intrinsics: K (3, 3), distortion (k,), image size (w, h) pixels or None when the
    file does not say (the images then give it), RMS pixels; ``source`` names the file."""

    camera_matrix: np.ndarray
    distortion: np.ndarray
    image_size: tuple[int, int] | None
    rms: float = float("nan")
    model: str = "pinhole"
    views: int = 0
    source: str = ""

    def scaled_to(self, width: int, height: int) -> Calibration:
        """The same lens at another resolution (K scaled about the image corner, pixel centres
        at integers). A calibration without an image size is taken to be for this one.

        PrtarError when the aspect ratios differ: a 16:9 crop of a 4:3 sensor is another
        camera, and scaling K to it puts the pose centimetres off.
        """
        if self.image_size is None:
            return replace(self, image_size=(int(width), int(height)))
        w0, h0 = self.image_size
        if (w0, h0) == (width, height):
            return self
        if abs((width / height) / (w0 / h0) - 1.0) > ASPECT_TOLERANCE:
            raise PrtarError(
                f"the calibration is for {w0}×{h0} images (aspect {w0 / h0:.3f}) but these are "
                f"{width}×{height} (aspect {width / height:.3f}): a crop or another mode of the "
                "camera needs its own calibration",
                self.source or None,
            )
        from prtar.render.camera import scale_intrinsics

        k = scale_intrinsics(self.camera_matrix, (w0, h0), (width, height))
        return replace(self, camera_matrix=k, image_size=(int(width), int(height)))

    def problems(self) -> list[str]:
        """Reasons to distrust this calibration (empty when there are none): a reprojection
        RMS above :data:`RMS_WARNING_PX`, or radial distortion that folds back (r_d(r) not
        increasing) inside the image — the sign of a wild k3 fitted to too few views."""
        out = []
        if np.isfinite(self.rms) and self.rms > RMS_WARNING_PX:
            out.append(f"reprojection RMS {self.rms:.2f} px is above {RMS_WARNING_PX:g} px")
        k = self.camera_matrix
        fx, fy, cx, cy = k[0, 0], k[1, 1], k[0, 2], k[1, 2]
        w, h = self.image_size or (2 * (cx + 0.5), 2 * (cy + 0.5))
        corner = max(np.hypot((u - cx) / fx, (v - cy) / fy) for u in (0, w) for v in (0, h))
        d = np.zeros(8)
        d[: min(8, self.distortion.size)] = self.distortion.ravel()[:8]
        r = np.linspace(0.0, corner, 200)
        if self.model == "fisheye":  # Kannala-Brandt: θ_d = θ (1 + k1 θ² + … + k4 θ⁸)
            t = np.arctan(r)
            rd = t * (1 + t**2 * (d[0] + t**2 * (d[1] + t**2 * (d[2] + t**2 * d[3]))))
            what = "k1 … k4"
        else:  # (1 + k1 r² + k2 r⁴ + k3 r⁶) / (1 + k4 r² + k5 r⁴ + k6 r⁶)
            r2 = r * r
            num = 1 + r2 * (d[0] + r2 * (d[1] + r2 * d[4]))
            den = 1 + r2 * (d[5] + r2 * (d[6] + r2 * d[7]))
            rd = r * num / den
            what = f"k3 = {d[4]:.3g}"
        if np.any(np.diff(rd) <= 0) or np.any(rd < 0):
            out.append(
                f"its radial distortion ({what}) folds back inside the image (r_d not "
                "increasing out to the corner): recalibrate with more views covering the edges"
            )
        return out


def _node_matrix(node):
    """A FileStorage node as an array: an ``!!opencv-matrix``, a ROS ``{rows, cols, data}``
    mapping, or a plain sequence; None when the node is absent."""
    import cv2

    if node is None or node.empty():
        return None
    if node.isMap() and not node.getNode("data").empty() and node.getNode("dt").empty():
        data = node.getNode("data")
        values = np.array([data.at(i).real() for i in range(data.size())], dtype=float)
        rows, cols = node.getNode("rows").real(), node.getNode("cols").real()
        if rows > 0 and cols > 0 and rows * cols == values.size:
            return values.reshape(int(rows), int(cols))
        return values
    if node.isSeq():
        return np.array([node.at(i).real() for i in range(node.size())], dtype=float)
    try:
        m = node.mat()
    except cv2.error:
        return None
    return None if m is None else np.asarray(m, dtype=float)


#: Key names, in order of preference: prtar's and OpenCV's samples, OpenCV's C++ names,
#: cv2.fisheye users' K / D, ROS camera_info's (the same words as prtar's).
_K_KEYS = ("camera_matrix", "cameraMatrix", "K")
_D_KEYS = ("distortion_coefficients", "distCoeffs", "dist_coeffs", "D")


def read(path) -> Calibration:
    """Read a calibration file, whichever common layout it has; PrtarError on one line if it
    is none of them.

    - OpenCV ``FileStorage`` YAML/XML/JSON with ``camera_matrix`` / ``distortion_coefficients``
      (prtar's and OpenCV's samples), ``cameraMatrix`` / ``distCoeffs``, or ``K`` / ``D``;
      optional ``image_width`` / ``image_height`` (or ``imageSize``), ``rms`` (or
      ``avg_reprojection_error``), ``model``;
    - ROS ``camera_info`` YAML: ``image_width``, ``image_height``, ``camera_matrix: {rows,
      cols, data}``, ``distortion_model`` (``plumb_bob``, ``rational_polynomial``;
      ``equidistant`` is the fisheye model), ``distortion_coefficients: {rows, cols, data}``.

    Without an image size the calibration takes the size of the images it is used with
    (:meth:`Calibration.scaled_to`).
    """
    import os

    import cv2

    if os.path.isdir(path):
        raise PrtarError("this is a folder, not a calibration file", path)
    if not os.path.isfile(path):
        raise PrtarError("no such calibration file", path)
    try:
        fs = cv2.FileStorage(os.fspath(path), cv2.FILE_STORAGE_READ)
    except (cv2.error, SystemError):  # SystemError: cv2's wrapper on an empty or bad file
        fs = None
    if fs is None or not fs.isOpened():
        raise PrtarError(
            "not a calibration file (OpenCV YAML/XML/JSON or ROS camera_info YAML); "
            "empty or not parseable",
            path,
        )
    try:

        def first(keys):
            for key in keys:
                node = fs.getNode(key)
                if not node.empty():
                    return key, node
            return None, None

        k_key, k_node = first(_K_KEYS)
        k = _node_matrix(k_node)
        d = _node_matrix(first(_D_KEYS)[1])
        w, h = fs.getNode("image_width").real(), fs.getNode("image_height").real()
        size_node = _node_matrix(fs.getNode("imageSize"))
        if not (w > 0 and h > 0) and size_node is not None and size_node.size == 2:
            w, h = size_node.ravel()
        model = fs.getNode("model").string() or ""
        ros_model = fs.getNode("distortion_model").string() or ""
        rms = fs.getNode("rms").real() if not fs.getNode("rms").empty() else float("nan")
        if not np.isfinite(rms) and not fs.getNode("avg_reprojection_error").empty():
            rms = fs.getNode("avg_reprojection_error").real()
        views = fs.getNode("views").real()
    except cv2.error as exc:
        raise PrtarError(f"cannot read calibration ({exc.err.strip()})", path) from None
    finally:
        fs.release()
    if k is None:
        raise PrtarError(f"no camera matrix (looked for {', '.join(_K_KEYS)})", path)
    if k.size == 9:
        k = k.reshape(3, 3)
    if k.shape != (3, 3) or not np.all(np.isfinite(k)):
        raise PrtarError(f"{k_key} must be a finite 3×3 matrix, got shape {k.shape}", path)
    if not (k[0, 0] > 0 and k[1, 1] > 0) or not np.allclose(k[2], (0, 0, 1)):
        raise PrtarError(f"{k_key} is not a camera matrix (fx, fy > 0; last row 0 0 1)", path)
    d = np.zeros(5) if d is None else np.asarray(d, float).ravel()
    if not np.all(np.isfinite(d)) or d.size not in (4, 5, 8, 12, 14):
        raise PrtarError(f"distortion must be 4, 5, 8, 12 or 14 finite numbers, got {d}", path)
    if not model:
        model = "fisheye" if ros_model in ("equidistant", "fisheye") else "pinhole"
    if model not in ("pinhole", "fisheye"):
        raise PrtarError(f"unknown calibration model {model!r} (pinhole, fisheye)", path)
    size = (int(w), int(h)) if w > 0 and h > 0 else None
    return Calibration(k, d, size, float(rms), model, int(views), os.fspath(path))


def load(path) -> Calibration:
    """:func:`read`, warning (``prtar.errors.PrtarWarning``) about any of its
    :meth:`Calibration.problems`."""
    import warnings

    from prtar.errors import PrtarWarning

    calibration = read(path)
    for problem in calibration.problems():
        warnings.warn(f"{path}: {problem}", PrtarWarning, stacklevel=2)
    return calibration


def detect_board(image: np.ndarray, spec: BoardSpec, detector=None):
    """ChArUco corners of one view.

    image : (h, w, 3) RGB or (h, w) grey uint8
    returns : corners (n, 2) float pixels, ids (n,) int — possibly empty
    """
    import cv2

    from prtar.ar.markers import to_gray

    detector = detector or cv2.aruco.CharucoDetector(spec.board())
    corners, ids, _, _ = detector.detectBoard(to_gray(image, linearize=False))
    if ids is None or len(ids) == 0:
        return np.zeros((0, 2)), np.zeros(0, dtype=int)
    return np.asarray(corners, float).reshape(-1, 2), np.asarray(ids).ravel().astype(int)


def calibrate(images, spec: BoardSpec, fisheye: bool = False, progress=None) -> Calibration:
    """Calibrate from board views (an iterable of images of one size).

    Views with fewer than ``MIN_CORNERS`` corners are skipped; fewer than ``MIN_VIEWS``
    usable views raise :class:`PrtarError`.
    """
    import cv2

    board = spec.board()
    detector = cv2.aruco.CharucoDetector(board)
    chess = np.asarray(board.getChessboardCorners(), dtype=np.float64)
    object_points, image_points, size, seen = [], [], None, 0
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
        if progress is not None:
            progress(seen)
    if len(object_points) < MIN_VIEWS:
        raise PrtarError(
            f"only {len(object_points)} of {seen} views show the board ({spec.spec()}) with "
            f"≥ {MIN_CORNERS} corners; need ≥ {MIN_VIEWS} views from different angles"
        )
    if fisheye:
        flags = cv2.fisheye.CALIB_RECOMPUTE_EXTRINSIC | cv2.fisheye.CALIB_FIX_SKEW
        rms, k, d, _, _ = cv2.fisheye.calibrate(
            [p.reshape(-1, 1, 3) for p in object_points],
            [p.reshape(-1, 1, 2) for p in image_points],
            size,
            np.eye(3),
            np.zeros(4),
            flags=flags,
            criteria=(cv2.TERM_CRITERIA_COUNT + cv2.TERM_CRITERIA_EPS, 100, 1e-9),
        )
    else:
        rms, k, d, _, _ = cv2.calibrateCamera(
            [p.astype(np.float32) for p in object_points],
            [p.astype(np.float32) for p in image_points],
            size,
            None,
            None,
        )
    return Calibration(
        np.asarray(k, float),
        np.asarray(d, float).ravel(),
        size,
        float(rms),
        "fisheye" if fisheye else "pinhole",
        len(object_points),
    )


def save(path, calibration: Calibration) -> None:
    """Write OpenCV-compatible YAML atomically."""
    import cv2

    from prtar.fileio import atomic_path

    with atomic_path(path) as tmp:
        fs = cv2.FileStorage(str(tmp), cv2.FILE_STORAGE_WRITE)
        fs.write("model", calibration.model)
        if calibration.image_size is not None:
            fs.write("image_width", int(calibration.image_size[0]))
            fs.write("image_height", int(calibration.image_size[1]))
        fs.write("camera_matrix", np.asarray(calibration.camera_matrix, float))
        fs.write(
            "distortion_coefficients", np.asarray(calibration.distortion, float).reshape(1, -1)
        )
        if calibration.model == "fisheye":  # the keys cv2.fisheye programs usually read
            fs.write("K", np.asarray(calibration.camera_matrix, float))
            fs.write("D", np.asarray(calibration.distortion, float).reshape(-1, 1))
        fs.write("rms", float(calibration.rms))
        fs.write("views", int(calibration.views))
        fs.release()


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
    returns : images (grey uint8 (h, w)), board_to_camera poses (count, 4, 4) (OpenCV's
    board frame: origin at the top-left corner, x right, y down)
    """
    import cv2

    from prtar.ar.synthetic import look_at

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
