"""The real floor's albedo, measured on the camera image: what global illumination needs to
know about the room's floor (``prtar.render.indirect``; docs/method.md, "Global
illumination").

The floor around the marker is a diffuse surface of albedo ρ_f on z = 0, lit by the same
light as the marker's paper, and shadowed by the object as the asset's receivers predict
(ratio r(x), ``prtar.render.shading.floor_ratio_points``). Where the camera shows it with
display-linear value p, and the exposure (``prtar.ar.exposure``, measured on the paper:
display-linear value per unit radiance) is k,

    ρ_f = π p / (k · E · r(x))                                           (per channel)

with E the light's irradiance on the floor's upward normal. It is the paper's own
measurement turned around: the paper's known albedo gives k, k gives the floor's albedo.
Samples lie on a ring of the floor well beyond the marker (``RING``, in marker sizes beyond
its black edge: past the printed sheet of any marker that fills most of it); those in the
object's deep shadow (r < ``MIN_RATIO``) and saturated or black pixels are dropped, the
rest give a median per channel. The per-frame values are pooled over frames (the median of
the last ``FRAMES``), so the renderers gather the bounce light anew only when the estimate
moves by more than ``CHANGE``.
"""

from __future__ import annotations

from collections import deque

import numpy as np

from prtar.ar.compose import srgb8_to_linear
from prtar.ar.exposure import SATURATED, ring_points, sample_pixels
from prtar.render import shading
from prtar.render.geometry import world_to_local_rotation

#: The ring of floor sampled, as distances beyond the marker's black edge in marker sizes:
#: an A4 sheet reaches ~0.4 marker sizes beyond a 15 cm marker, so from 0.8 on the ring is
#: floor for any marker that fills half the sheet or more.
RING = (0.8, 1.6)
#: Samples per side of the ring (× 4 sides × 3 rows).
RING_SAMPLES = 24
#: Samples where the object's shadow leaves less than this of the light are dropped (its
#: ratio's error would dominate).
MIN_RATIO = 0.6
#: Fewest usable samples for a frame's measurement.
MIN_SAMPLES = 16
#: Frames pooled (their median).
FRAMES = 15
#: A change of the pooled estimate (any channel, relative to the brightest) that is passed on
#: to the renderer.
CHANGE = 0.05
#: The largest albedo taken from a measurement (a brighter reading is a light or a
#: reflection, not a floor's diffuse albedo).
MAX_ALBEDO = 0.95


def measure_albedo(
    pixels: np.ndarray, ratio: np.ndarray, exposure: np.ndarray, irradiance: np.ndarray
) -> np.ndarray | None:
    """ρ_f from floor samples (module docstring), or None when too few are usable.

    Parameters
    ----------
    pixels : (k, 3) uint8
        sRGB samples of the floor.
    ratio : (k, 3) float
        The predicted shadow ratio at each.
    exposure : (3,) float
        Display-linear value per unit radiance.
    irradiance : (3,) float
        E on the floor's upward normal.

    Returns
    -------
    (3,) float in [0, MAX_ALBEDO], or None
    """
    pixels = np.asarray(pixels)
    ratio = np.asarray(ratio, dtype=float)
    keep = (
        np.all(pixels < SATURATED, axis=1)
        & np.all(pixels > 0, axis=1)
        & np.all(ratio >= MIN_RATIO, axis=1)
    )
    if keep.sum() < MIN_SAMPLES:
        return None
    p = srgb8_to_linear(pixels[keep]).astype(float)
    lit = np.asarray(exposure, float) * np.maximum(np.asarray(irradiance, float), 1e-12) / np.pi
    albedo = np.median(p / (lit * ratio[keep]), axis=0)
    return np.clip(albedo, 0.0, MAX_ALBEDO)


class FloorAlbedoTracker:
    """The floor's albedo over frames (module docstring).

    Parameters
    ----------
    target : prtar.ar.markers.MarkerTarget
    asset : the asset (its floor receivers)
    light : the Light (the asset's local frame)
    local_to_marker : (4, 4)
        The asset's frame in the marker's (``Scene.local_to_marker``).
    """

    def __init__(self, target, asset, light, local_to_marker: np.ndarray):
        self.points = ring_points(target, RING, RING_SAMPLES)  # marker frame
        marker_to_local = np.linalg.inv(np.asarray(local_to_marker, float))
        self._local = self.points @ marker_to_local[:3, :3].T + marker_to_local[:3, 3]
        self.asset = asset
        self.recent: deque = deque(maxlen=FRAMES)
        #: the estimate last passed on (:meth:`update` returns a new one), or None
        self.albedo: np.ndarray | None = None
        self.set_light(light)

    def set_light(self, light) -> None:
        """A new light: its irradiance and the object's shadow where the samples lie."""
        e = np.asarray(light.irradiance(np.array([[0.0, 0.0, 1.0]])), float).reshape(3)
        self.irradiance = e
        self.ratio = np.ones((len(self.points), 3))
        floor_points = getattr(self.asset, "floor_points", None)
        if floor_points is not None and len(floor_points):
            grid = shading.floor_ratio_grid(self.asset, light, world_to_local_rotation(self.asset))
            self.ratio = shading.floor_ratio_points(
                self._local, floor_points, self.asset.floor_shape, grid
            )

    def update(
        self, rgb, marker_to_camera, exposure, camera_matrix, distortion=None
    ) -> np.ndarray | None:
        """Measure on this frame (when the pose is known).

        Returns
        -------
        (3,) float or None
            The pooled estimate when it is new or has moved by more than ``CHANGE`` since
            the last one returned; None otherwise (keep the one in use).
        """
        if marker_to_camera is None:
            return None
        pixels, index = sample_pixels(
            rgb, self.points, marker_to_camera, camera_matrix, distortion, return_index=True
        )
        found = measure_albedo(pixels, self.ratio[index], exposure, self.irradiance)
        if found is None:
            return None
        self.recent.append(found)
        pooled = np.median(np.stack(self.recent), axis=0)
        if self.albedo is None or np.any(
            np.abs(pooled - self.albedo) > CHANGE * max(float(self.albedo.max()), 1e-3)
        ):
            self.albedo = pooled
            return pooled
        return None
