"""The camera's exposure and white balance, measured on the marker's white paper each frame.

The paper around a printed marker is a diffuse surface of known albedo a lying on the floor
z = 0, lit by the same room light as the object. Its radiance is a · E / π, with E the
irradiance of the light on an upward normal (``Light.irradiance``). Where the camera shows
it with display-linear value p (sRGB-decoded), the per-channel factor

    exposure_c = p_c / (a · E_c / π)

is exactly what ``prtar.ar.compose`` multiplies the rendered radiance by, so the object keeps
the camera's brightness and white balance when the camera changes them.

Samples lie on a ring of the paper around the target (``RING``, in marker sizes beyond its
black edge: the printed margin of ``prtar board`` is a quarter of the marker size). The
object's shadow only darkens samples: the fit keeps those within ``SHADOW_REJECT`` of the
bright end (the 80th percentile), then takes their median; saturated and off-image samples
are dropped. Frames are smoothed in log space (``ExposureTracker``).
"""

from __future__ import annotations

import json

import cv2
import numpy as np

from prtar.ar.compose import srgb8_to_linear
from prtar.errors import PrtarError

#: Ring of paper sampled, as distances beyond the marker's black edge in marker sizes. Inner
#: 0.05: clear of the black edge's blur (~2 px); outer 0.17: inside the 0.25 printed margin.
RING = (0.05, 0.17)
#: Samples per side of the ring (×4 sides × 3 rows).
RING_SAMPLES = 24
#: A sample darker than this fraction of the bright end is taken as shadowed and dropped.
#: The object's cast shadow darkens the paper by more, sensor noise by less (the figures:
#: docs/accuracy.md, "AR", exposure and white balance).
SHADOW_REJECT = 0.9
#: 8-bit levels at or above which a sample is saturated (its value is a lower bound).
SATURATED = 250
#: Fewest usable samples for a measurement (else the frame keeps the last exposure).
MIN_SAMPLES = 12
#: Default albedo of the paper (plain office paper; the synthetic sequence uses 0.8).
PAPER_ALBEDO = 0.8
#: Smoothing: each frame moves log exposure this fraction of the way to the measurement
#: (time constant ~2 frames); a change above ``JUMP`` (log) is taken at once, so a camera's
#: exposure step is followed within a frame while noise is averaged.
SMOOTHING = 0.5
JUMP = 0.15


def ring_points(target, ring: tuple[float, float] = RING, count: int = RING_SAMPLES):
    """Points on the paper around the target, on the floor of the marker frame.

    Parameters
    ----------
    target : prtar.ar.markers.MarkerTarget
        The marker (its outer bounding square is used).
    ring : (2,) float
        Inner and outer distance beyond the black edge, in marker sizes.
    count : int
        Samples per side of the ring (×4 sides × 3 rows).

    Returns
    -------
    (m, 3) float
        Metres, z = 0.
    """
    corners = np.concatenate(list(target.object_points().values()))
    lo, hi = corners[:, :2].min(axis=0), corners[:, :2].max(axis=0)
    out = []
    for d in np.linspace(ring[0], ring[1], 3) * target.size:
        a, b = lo - d, hi + d
        t = (np.arange(count) + 0.5) / count
        xs = a[0] + t * (b[0] - a[0])
        ys = a[1] + t * (b[1] - a[1])
        out += [np.c_[xs, np.full(count, a[1])], np.c_[xs, np.full(count, b[1])]]
        out += [np.c_[np.full(count, a[0]), ys], np.c_[np.full(count, b[0]), ys]]
    pts = np.concatenate(out)
    return np.c_[pts, np.zeros(len(pts))]


def sample_pixels(
    rgb: np.ndarray,
    points: np.ndarray,
    marker_to_camera: np.ndarray,
    camera_matrix: np.ndarray,
    distortion: np.ndarray | None = None,
    return_index: bool = False,
):
    """The 8-bit pixels under marker-frame ``points`` (nearest pixel; off-image dropped).

    Parameters
    ----------
    rgb : (h, w, 3) uint8
        The camera frame.
    points : (m, 3) float
        Marker-frame points.
    marker_to_camera : (4, 4) float
        The marker's pose.
    camera_matrix : (3, 3) float
        Intrinsics.
    distortion : (k,) float, optional
        OpenCV coefficients.
    return_index : bool
        Also return which point each pixel came from.

    Returns
    -------
    pixels : (k, 3) uint8
        k ≤ m.
    index : (k,) int
        Only with ``return_index``.
    """
    m = np.asarray(marker_to_camera, float)
    cam = points @ m[:3, :3].T + m[:3, 3]
    front = np.flatnonzero(cam[:, 2] > 1e-6)
    if not len(front):
        empty = np.zeros((0, 3), np.uint8)
        return (empty, np.zeros(0, np.intp)) if return_index else empty
    uv, _ = cv2.projectPoints(
        cam[front],
        np.zeros(3),
        np.zeros(3),
        np.asarray(camera_matrix, float),
        None if distortion is None else np.asarray(distortion, float),
    )
    ij = np.rint(uv.reshape(-1, 2)).astype(int)
    h, w = rgb.shape[:2]
    inside = (ij[:, 0] >= 0) & (ij[:, 0] < w) & (ij[:, 1] >= 0) & (ij[:, 1] < h)
    pixels = rgb[ij[inside, 1], ij[inside, 0]]
    return (pixels, front[inside]) if return_index else pixels


def measure_exposure(pixels: np.ndarray, paper_radiance: np.ndarray) -> np.ndarray | None:
    """Per-channel exposure from paper samples, robust to shadow; None when too few.

    Parameters
    ----------
    pixels : (k, 3) uint8
        sRGB samples of the paper.
    paper_radiance : (3,) float
        a · E / π.

    Returns
    -------
    (3,) float or None
        Display-linear value per unit radiance; None when too few samples are usable.
    """
    pixels = np.asarray(pixels)
    pixels = pixels[np.all(pixels < SATURATED, axis=1) & np.all(pixels > 0, axis=1)]
    if len(pixels) < MIN_SAMPLES:
        return None
    ratio = srgb8_to_linear(pixels).astype(float) / np.maximum(paper_radiance, 1e-12)
    luminance = ratio.mean(axis=1)
    bright = np.percentile(luminance, 80)
    lit = ratio[luminance >= SHADOW_REJECT * bright]
    if len(lit) < MIN_SAMPLES:
        return None
    return np.median(lit, axis=0)


class ExposureTracker:
    """Per-frame exposure and white balance from the paper, smoothed (module docstring).

    Parameters
    ----------
    target : prtar.ar.markers.MarkerTarget
        The marker the paper surrounds.
    light : prtar.lighting.light.Light
        The current light (in the asset's local frame; the floor normal is +Z).
    albedo : float
        The paper's albedo.
    initial : float or (3,) float
        Exposure before any measurement.
    """

    def __init__(self, target, light, albedo: float = PAPER_ALBEDO, initial=1.0):
        self.points = ring_points(target)
        self.albedo = float(albedo)
        self.exposure = np.broadcast_to(np.asarray(initial, float), (3,)).copy()
        self.measured = False
        self.set_light(light)

    def set_light(self, light) -> None:
        e = np.asarray(light.irradiance(np.array([[0.0, 0.0, 1.0]])), float).reshape(3)
        self.paper_radiance = self.albedo * np.maximum(e, 1e-12) / np.pi

    def update(self, rgb, marker_to_camera, camera_matrix, distortion=None) -> np.ndarray:
        """Measure on this frame (when the pose is known) and return the smoothed (3,)."""
        if marker_to_camera is None:
            return self.exposure
        pixels = sample_pixels(rgb, self.points, marker_to_camera, camera_matrix, distortion)
        found = measure_exposure(pixels, self.paper_radiance)
        if found is None:
            return self.exposure
        log_new, log_old = np.log(found), np.log(self.exposure)
        if not self.measured or np.max(np.abs(log_new - log_old)) > JUMP:
            self.exposure = found
        else:
            self.exposure = np.exp(log_old + SMOOTHING * (log_new - log_old))
        self.measured = True
        return self.exposure


def run_stops(exposures) -> float | None:
    """An AR run's metered exposure as a page's stops (``prtar export --exposure RUN``, the
    demo's page): log2 of the Rec. 709 luminance of the median per-frame (3,) exposure.

    Parameters
    ----------
    exposures : sequence of (3,) float
        The frames' measured exposures (radiance → display-linear).

    Returns
    -------
    float or None
        Stops; None when no frame was metered.
    """
    if not len(exposures):
        return None
    median = np.median(np.asarray(exposures, dtype=float), axis=0)
    return float(np.log2(max(float(median @ [0.2126, 0.7152, 0.0722]), 1e-12)))


def measured_exposures(path) -> list:
    """The per-frame measured exposures of a ``prtar ar`` / ``prtar live --poses`` JSON (its
    frame records, ``prtar.ar.session.frame_record``: "exposure" where measured).

    Parameters
    ----------
    path : str or path
        The run's ``--poses`` file.

    Returns
    -------
    list of (3,) float
        One per metered frame (PrtarError where the file is no such run or none was metered).
    """
    try:
        with open(path, encoding="utf-8") as f:
            records = json.load(f)
    except (OSError, UnicodeDecodeError, json.JSONDecodeError) as exc:
        raise PrtarError(f"not a prtar ar run's --poses JSON: {exc}", path) from None
    if not isinstance(records, list) or not all(isinstance(r, dict) for r in records):
        raise PrtarError("not a prtar ar run's --poses JSON (a list of frame records)", path)
    measured = [r["exposure"] for r in records if r.get("exposure") is not None]
    if not measured:
        raise PrtarError(
            "no frame of this AR run has a measured exposure (its scene's [camera] exposure is "
            "not 'auto', or the marker's paper was never seen)",
            path,
        )
    return measured
