"""Square fiducial markers: dictionaries, targets (one marker or a grid board), detection.

The marker frame (docs/architecture.md; the world frame when ``world_to_marker`` is the
identity) has its origin at the marker's centre, +X to the right and +Y up as the marker is
printed, +Z out of the paper (up, off the floor). Its corners, in OpenCV's detection order
(top-left, top-right, bottom-right, bottom-left as printed), are the object points
``SOLVEPNP_IPPE_SQUARE`` requires, in this order: (−s/2, s/2, 0), (s/2, s/2, 0),
(s/2, −s/2, 0), (−s/2, −s/2, 0).

OpenCV 5.x: only ``cv2.aruco.ArucoDetector(...).detectMarkers`` exists (the free functions
are gone). Corner refinement is a choice with measurable consequences; the default
here, ``DEFAULT_REFINEMENT``, is the one measured best on the synthetic sequence (see
``docs/accuracy.md``, section AR).
"""

from __future__ import annotations

from dataclasses import dataclass

import cv2
import numpy as np

from prtar.color import srgb_to_linear
from prtar.errors import PrtarError

#: Corner refinement methods by name → the ``cv2.aruco.CORNER_REFINE_*`` attribute.
REFINEMENTS = {
    "none": "CORNER_REFINE_NONE",
    "subpix": "CORNER_REFINE_SUBPIX",
    "contour": "CORNER_REFINE_CONTOUR",
    "apriltag": "CORNER_REFINE_APRILTAG",
}
#: Measured best on the synthetic sequence (mean corner error and still-camera jitter).
DEFAULT_REFINEMENT = "subpix"
DEFAULT_DICTIONARY = "4x4_50"


def dictionary_attribute(name: str) -> str:
    """The ``cv2.aruco.DICT_*`` attribute for a user-facing name.

    Accepts ``4x4_50``, ``DICT_4X4_50``, ``apriltag_36h11``, ``aruco_original`` (any case).
    """
    key = str(name).strip().upper()
    if not key.startswith("DICT_"):
        key = "DICT_" + key
    if not hasattr(cv2.aruco, key) or not key.startswith("DICT_"):
        known = sorted(
            a[5:].lower()
            for a in dir(cv2.aruco)
            if a.startswith("DICT_") and a[5:] == a[5:].upper()
        )
        raise PrtarError(f"unknown marker dictionary {name!r}; known: {', '.join(known)}")
    return key


def dictionary(name: str):
    """The OpenCV ``cv2.aruco.Dictionary`` for ``name`` (see :func:`dictionary_attribute`)."""
    return cv2.aruco.getPredefinedDictionary(getattr(cv2.aruco, dictionary_attribute(name)))


def square_object_points(size: float) -> np.ndarray:
    """Corners of a square marker of side ``size`` metres in the order
    ``SOLVEPNP_IPPE_SQUARE`` requires: (−s/2, s/2), (s/2, s/2), (s/2, −s/2), (−s/2, −s/2).

    Parameters
    ----------
    size : float
        Side, metres.

    Returns
    -------
    (4, 3) float64
        The corners (z = 0).
    """
    h = 0.5 * float(size)
    return np.array([[-h, h, 0.0], [h, h, 0.0], [h, -h, 0.0], [-h, -h, 0.0]])


@dataclass(frozen=True)
class MarkerTarget:
    """What to track: one square marker, or a grid board of markers.

    Attributes
    ----------
    dictionary : str
        The dictionary's name (``4x4_50``, ``apriltag_36h11`` …).
    marker_id : int
        The single marker's id, or the grid's first id.
    size : float
        Marker side, metres.
    grid : (2,) tuple of int or None
        (cols, rows) for a ``cv2.aruco.GridBoard``, or None for a single marker.
    separation : float
        Gap between grid markers, metres.
    """

    dictionary: str = DEFAULT_DICTIONARY
    marker_id: int = 0
    size: float = 0.15
    grid: tuple[int, int] | None = None
    separation: float = 0.0

    def __post_init__(self):
        if not 0 < self.size < float("inf"):  # inf once read as "marker not found"
            raise PrtarError(f"marker size must be a finite number > 0 metres, got {self.size}")
        dictionary_attribute(self.dictionary)

    @property
    def ids(self) -> np.ndarray:
        """Marker ids that belong to the target.

        Returns
        -------
        (k,) int
            The ids.
        """
        count = 1 if self.grid is None else self.grid[0] * self.grid[1]
        return np.arange(self.marker_id, self.marker_id + count)

    def object_points(self) -> dict[int, np.ndarray]:
        """Each member marker's corners in the target (marker) frame, in the order of
        :func:`square_object_points`.

        A grid board is centred, +Y up, +Z up (OpenCV's board frame has y down and z into
        the board; it is turned 180° about x).

        Returns
        -------
        dict of int to (4, 3) float64
            Each marker id's corners.
        """
        if self.grid is None:
            return {self.marker_id: square_object_points(self.size)}
        board = self.board()
        pts = np.asarray(board.getObjPoints(), dtype=float)  # (k, 4, 3), y down
        centre = 0.5 * (pts.reshape(-1, 3).min(axis=0) + pts.reshape(-1, 3).max(axis=0))
        flip = np.array([1.0, -1.0, -1.0])
        ids = np.asarray(board.getIds()).ravel()
        return {int(i): (p - centre) * flip for i, p in zip(ids, pts, strict=True)}

    def board(self):
        """The ``cv2.aruco.GridBoard`` (grid targets only)."""
        if self.grid is None:
            raise ValueError("a single-marker target has no board")
        ids = self.ids.astype(np.int32)
        return cv2.aruco.GridBoard(
            tuple(int(g) for g in self.grid),
            float(self.size),
            float(self.separation),
            dictionary(self.dictionary),
            ids,
        )

    def spec(self) -> str:
        """The ``DICT:ID:SIZE`` (or ``DICT:grid:CxR:SIZE:SEP:FIRST``) string."""
        if self.grid is None:
            return f"{self.dictionary}:{self.marker_id}:{self.size:g}"
        c, r = self.grid
        return f"{self.dictionary}:grid:{c}x{r}:{self.size:g}:{self.separation:g}:{self.marker_id}"


def parse_target(spec: str) -> MarkerTarget:
    """Parse ``DICT:ID:SIZE`` (e.g. ``4x4_50:0:0.15``) or ``DICT:grid:CxR:SIZE:SEP[:FIRST]``.

    Sizes are metres. Raises :class:`PrtarError` on a malformed string.
    """
    parts = str(spec).split(":")
    try:
        if len(parts) >= 5 and parts[1].lower() == "grid":
            cols, rows = (int(v) for v in parts[2].lower().split("x"))
            first = int(parts[5]) if len(parts) > 5 else 0
            return MarkerTarget(parts[0], first, float(parts[3]), (cols, rows), float(parts[4]))
        if len(parts) == 3:
            return MarkerTarget(parts[0], int(parts[1]), float(parts[2]))
    except ValueError as exc:
        raise PrtarError(f"bad marker {spec!r}: {exc}") from None
    raise PrtarError(
        f"bad marker {spec!r}: expected DICT:ID:SIZE (e.g. 4x4_50:0:0.15) "
        "or DICT:grid:COLSxROWS:SIZE:SEP[:FIRST_ID]"
    )


def make_detector(dictionary_name: str, refinement: str = DEFAULT_REFINEMENT):
    """A ``cv2.aruco.ArucoDetector`` for the dictionary with the named corner refinement."""
    if refinement not in REFINEMENTS:
        raise PrtarError(f"unknown corner refinement {refinement!r}; known: {sorted(REFINEMENTS)}")
    params = cv2.aruco.DetectorParameters()
    params.cornerRefinementMethod = getattr(cv2.aruco, REFINEMENTS[refinement])
    params.cornerRefinementWinSize = 5
    params.cornerRefinementMaxIterations = 50
    params.cornerRefinementMinAccuracy = 0.01
    return cv2.aruco.ArucoDetector(dictionary(dictionary_name), params)


#: Decode 8-bit sRGB to linear 8-bit grey: corner refinement on gamma-encoded edges is
#: pulled towards the dark side (measured on the synthetic sequence, docs/accuracy.md).
def _srgb_to_linear_table() -> np.ndarray:
    linear = srgb_to_linear(np.arange(256) / 255.0)
    return np.clip(np.rint(255.0 * linear), 0, 255).astype(np.uint8)


_LINEARIZE = _srgb_to_linear_table()


def to_gray(image: np.ndarray, linearize: bool = True) -> np.ndarray:
    """8-bit grey from an RGB or grey image.

    Parameters
    ----------
    image : (h, w, 3) or (h, w) uint8
        RGB or grey, sRGB-encoded.
    linearize : bool
        Undo the sRGB encoding (so edges are where the light steps, not where the encoded
        values do).

    Returns
    -------
    (h, w) uint8
        The grey image.
    """
    image = np.asarray(image)
    if image.ndim == 3 and image.shape[2] in (3, 4):
        code = cv2.COLOR_RGB2GRAY if image.shape[2] == 3 else cv2.COLOR_RGBA2GRAY
        image = cv2.cvtColor(image, code)
    elif image.ndim != 2:
        raise ValueError(f"image must be (h, w) or (h, w, 3), got {image.shape}")
    if image.dtype != np.uint8:
        raise ValueError(f"image must be uint8, got {image.dtype}")
    return cv2.LUT(image, _LINEARIZE) if linearize else image


def detect(image: np.ndarray, detector, linearize: bool = True) -> tuple[np.ndarray, np.ndarray]:
    """Detect markers.

    Parameters
    ----------
    image : (h, w, 3) or (h, w) uint8
        RGB or grey, sRGB-encoded (as cameras deliver).
    detector : cv2.aruco.ArucoDetector
        From :func:`make_detector`.
    linearize : bool
        Detect on the linearised grey image (:func:`to_gray`).

    Returns
    -------
    corners : (k, 4, 2) float64
        Pixels, OpenCV's corner order.
    ids : (k,) int
        The markers' ids.
    """
    corners, ids, _ = detector.detectMarkers(to_gray(image, linearize))
    if ids is None or len(ids) == 0:
        return np.zeros((0, 4, 2)), np.zeros(0, dtype=int)
    return np.asarray(corners, dtype=float).reshape(-1, 4, 2), np.asarray(ids).ravel().astype(int)


def marker_image(dictionary_name: str, marker_id: int, pixels: int, border_bits: int = 1):
    """The printable marker (black bits, no white margin).

    Parameters
    ----------
    dictionary_name : str
        The dictionary (``4x4_50`` …).
    marker_id : int
        The marker's id.
    pixels : int
        Image side.
    border_bits : int
        Width of the black border, in bits.

    Returns
    -------
    (pixels, pixels) uint8
        The marker image.
    """
    d = dictionary(dictionary_name)
    if not 0 <= marker_id < d.bytesList.shape[0]:
        raise PrtarError(
            f"marker id {marker_id} is outside {dictionary_name} (0..{d.bytesList.shape[0] - 1})"
        )
    return cv2.aruco.generateImageMarker(d, int(marker_id), int(pixels), borderBits=border_bits)
