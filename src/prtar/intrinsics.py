"""Camera intrinsics on file: the calibration (K, distortion, image size) every command reads.

:func:`read` is the one reader of calibration files (``track``, ``render --calib``, ``ar``,
``live``, a fisheye lens for ``prtar light``): prtar's own YAML (written by :func:`save` with
``cv2.FileStorage``, so OpenCV programs read it directly: ``camera_matrix``,
``distortion_coefficients``, ``image_width``, ``image_height``, ``rms`` in pixels, ``model``
"pinhole" | "fisheye" and ``views``; a fisheye calibration also carries ``K`` and ``D``, the
keys cv2.fisheye programs read), OpenCV's other usual key names and ROS ``camera_info``.
It sits below every layer because the lighting camera's lens and the tracking camera's
intrinsics come from the same files; fitting a calibration from board views is
``prtar.ar.calibration``.
"""

from __future__ import annotations

import os
import warnings
from dataclasses import dataclass, replace

import cv2
import numpy as np

from prtar.errors import PrtarError, PrtarWarning
from prtar.fileio import atomic_path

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
    calibration = read(path)
    for problem in calibration.problems():
        warnings.warn(f"{path}: {problem}", PrtarWarning, stacklevel=2)
    return calibration


def save(path, calibration: Calibration) -> None:
    """Write OpenCV-compatible YAML (or the XML / JSON the suffix names) atomically.

    Written to memory first and then by Python: ``cv2.FileStorage`` writing a file says
    nothing when the disk is full and leaves it cut short.
    """
    suffix = {".xml": ".xml", ".json": ".json"}.get(os.path.splitext(str(path))[1].lower())
    with atomic_path(path) as tmp:
        fs = cv2.FileStorage(suffix or ".yml", cv2.FILE_STORAGE_WRITE | cv2.FILE_STORAGE_MEMORY)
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
        tmp.write_text(fs.releaseAndGetString())


def scale_intrinsics(K: np.ndarray, size_from: tuple[int, int], size_to: tuple[int, int]):
    """Rescale K (3, 3) from image size (W, H) to another. Pixel centres sit at integers, so the
    scaling is about the image corner (−½, −½): u' + ½ = (u + ½) · W'/W."""
    sx, sy = size_to[0] / size_from[0], size_to[1] / size_from[1]
    K = np.asarray(K, dtype=float).copy()
    K[0, 0] *= sx
    K[0, 1] *= sx
    K[1, 1] *= sy
    K[0, 2] = (K[0, 2] + 0.5) * sx - 0.5
    K[1, 2] = (K[1, 2] + 0.5) * sy - 0.5
    return K
