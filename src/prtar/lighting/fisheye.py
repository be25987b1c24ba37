"""Upward fisheye image ↔ environment map in the marker frame (docs/method.md §1 run time 1, §6).

Fisheye camera frame: OpenCV (x right, y down in the image, z along the optical axis). A ray
d_f at angle θ from the axis and azimuth φ = atan2(d_f,y, d_f,x) lands at image offset
r(θ)·(cos φ, sin φ) from the circle centre, with r from the lens model:

    equidistant    r = f θ               (default)
    equisolid      r = 2 f sin(θ/2)
    stereographic  r = 2 f tan(θ/2)
    calibrated     r = θ (1 + k1 θ² + k2 θ⁴ + k3 θ⁶ + k4 θ⁸), then u = fx r cos φ + cx,
                   v = fy r sin φ + cy  (Kannala–Brandt, OpenCV's ``cv2.fisheye`` form, K, D
                   from a YAML). ``cv2.fisheye`` itself rejects rays at ≥ 90° (docs/method.md §6),
                   so θ is mapped directly here, which is valid for a 185° lens.

For the first three, f follows from the image circle: radius = r(fov/2). Marker-frame
directions are d_m = R d_f with R the rotation part of ``fisheye_to_marker`` (the thesis's
M_fm); identity means the camera looks along marker +Z (up) with image x along marker +X.

Lower hemisphere policy (directions the lens does not see): ``lower_fill=None`` → black;
a float albedo a → the floor as a Lambertian reflector lit by the captured light:
L = a/π · E_up, E_up = ∫_{z>0} L(v) v_z dv over the covered directions (uniform radiance).
Uncovered directions above the horizon are black either way.

Resampling maps depend only on the geometry and are cached, so converting a live frame is
one ``cv2.remap``.
"""

from __future__ import annotations

import os
from dataclasses import dataclass
from functools import lru_cache
from pathlib import Path

import cv2
import numpy as np

from prtar.errors import PrtarError
from prtar.intrinsics import read as read_calibration
from prtar.lighting.envmap import _pad_equirect
from prtar.sg import grids

LENS_MODELS = ("equidistant", "equisolid", "stereographic")
DEFAULT_FOV_DEGREES = 185.0


@dataclass(frozen=True)
class Lens:
    """A fisheye projection.

    Parameters
    ----------
    model : str
        One of ``LENS_MODELS``, or "calibrated".
    K : (fx, fy, cx, cy), optional
        The calibrated camera matrix's entries (pixels); "calibrated" only.
    D : (k1, k2, k3, k4), optional
        The Kannala–Brandt coefficients; "calibrated" only.
    """

    model: str = "equidistant"
    K: tuple | None = None  # (fx, fy, cx, cy) for "calibrated"
    D: tuple | None = None  # (k1, k2, k3, k4)

    def radius(self, theta: np.ndarray) -> np.ndarray:
        """Unit-focal image radius r(θ).

        Parameters
        ----------
        theta : (...) float
            Angle from the optical axis, radians.

        Returns
        -------
        (...) float
            Radius in focal lengths.
        """
        t = np.asarray(theta, dtype=float)
        if self.model == "equidistant":
            return t
        if self.model == "equisolid":
            return 2.0 * np.sin(0.5 * t)
        if self.model == "stereographic":
            return 2.0 * np.tan(0.5 * t)
        k1, k2, k3, k4 = self.D
        t2 = t * t
        return t * (1 + t2 * (k1 + t2 * (k2 + t2 * (k3 + t2 * k4))))

    def theta(self, radius: np.ndarray) -> np.ndarray:
        """Inverse of :meth:`radius` (Newton for the calibrated polynomial).

        Parameters
        ----------
        radius : (...) float
            Radius in focal lengths.

        Returns
        -------
        (...) float
            Angle from the optical axis, radians.
        """
        r = np.asarray(radius, dtype=float)
        if self.model == "equidistant":
            return r
        if self.model == "equisolid":
            return 2.0 * np.arcsin(np.clip(0.5 * r, -1.0, 1.0))
        if self.model == "stereographic":
            return 2.0 * np.arctan(0.5 * r)
        k1, k2, k3, k4 = self.D
        t = r.copy()
        for _ in range(12):
            t2 = t * t
            f = t * (1 + t2 * (k1 + t2 * (k2 + t2 * (k3 + t2 * k4)))) - r
            df = 1 + t2 * (3 * k1 + t2 * (5 * k2 + t2 * (7 * k3 + t2 * 9 * k4)))
            t = t - f / np.where(np.abs(df) < 1e-9, 1e-9, df)
        return t


def load_lens(spec: str | os.PathLike) -> Lens:
    """A lens from a model name or a calibration file (``prtar.intrinsics.read``: OpenCV
    YAML/XML with K / D or camera_matrix / distortion_coefficients, or ROS camera_info with
    the ``equidistant`` model), whose 4 Kannala-Brandt coefficients drive the θ polynomial.

    Parameters
    ----------
    spec : str or os.PathLike
        A name in ``LENS_MODELS``, or a calibration file.

    Returns
    -------
    Lens
    """
    name = str(spec)
    if name in LENS_MODELS:
        return Lens(name)
    path = Path(name)
    if not path.exists() and path.suffix.lower() not in {".yaml", ".yml", ".xml", ".json"}:
        raise PrtarError(f"unknown lens {name!r}: use {', '.join(LENS_MODELS)} or a calib .yaml")
    calibration = read_calibration(path)
    k, d = calibration.camera_matrix, calibration.distortion
    if d.size != 4:
        raise PrtarError(
            f"a fisheye lens needs the 4 Kannala-Brandt coefficients (prtar calibrate "
            f"--fisheye); this calibration has {d.size}",
            path,
        )
    return Lens("calibrated", (k[0, 0], k[1, 1], k[0, 2], k[1, 2]), tuple(float(x) for x in d))


def detect_circle(image: np.ndarray, threshold: float = 0.02) -> tuple[float, float, float]:
    """Centre (x, y) and radius (pixels) of the bright image circle of a circular fisheye.

    Pixels brighter than ``threshold`` × the 99th-percentile luminance, largest contour,
    ``cv2.minEnclosingCircle``.

    Parameters
    ----------
    image : (H, W, 3) float
        Linear RGB fisheye image.
    threshold : float
        Share of the 99th-percentile luminance that counts as inside the circle.

    Returns
    -------
    x, y, radius : float
        Pixels.
    """
    lum = np.asarray(image, dtype=np.float32).mean(axis=2)
    ref = float(np.percentile(lum, 99))
    if ref <= 0:
        raise PrtarError("fisheye image is black; cannot find the image circle")
    mask = (lum > threshold * ref).astype(np.uint8)
    mask = cv2.morphologyEx(mask, cv2.MORPH_CLOSE, np.ones((5, 5), np.uint8))
    contours, _ = cv2.findContours(mask, cv2.RETR_EXTERNAL, cv2.CHAIN_APPROX_NONE)
    if not contours:
        raise PrtarError("no image circle found in the fisheye image")
    (x, y), r = cv2.minEnclosingCircle(max(contours, key=cv2.contourArea))
    return float(x), float(y), float(r)


def _geometry(lens: Lens, fov_degrees: float, center, radius, size):
    """(fx, fy, cx, cy) in pixels per unit lens radius, and θ_max."""
    theta_max = np.radians(fov_degrees) / 2.0
    if lens.model == "calibrated":
        fx, fy, cx, cy = lens.K
        return (fx, fy, cx, cy), theta_max
    w, h = size
    cx, cy = (w / 2.0 - 0.5, h / 2.0 - 0.5) if center is None else center
    rad = min(w, h) / 2.0 if radius is None else radius
    f = rad / float(lens.radius(theta_max))
    return (f, f, cx, cy), theta_max


def _rotation(fisheye_to_marker) -> np.ndarray:
    if fisheye_to_marker is None:
        return np.eye(3)
    r = np.asarray(fisheye_to_marker, dtype=float)[:3, :3]
    if not np.allclose(r @ r.T, np.eye(3), atol=1e-6):
        raise PrtarError("fisheye_to_marker must have an orthonormal rotation part")
    return r


@lru_cache(maxsize=8)
def _env_maps(lens, fov, center, radius, size, rot_key, height):
    rot = np.frombuffer(rot_key).reshape(3, 3)
    (fx, fy, cx, cy), theta_max = _geometry(lens, fov, center, radius, size)
    d_m = grids.equirect_directions(height, 2 * height)
    d_f = d_m @ rot  # R^T d_m, row vectors
    theta = np.arccos(np.clip(d_f[..., 2], -1.0, 1.0))
    phi = np.arctan2(d_f[..., 1], d_f[..., 0])
    r = lens.radius(np.minimum(theta, theta_max))
    mx = (cx + fx * r * np.cos(phi)).astype(np.float32)
    my = (cy + fy * r * np.sin(phi)).astype(np.float32)
    covered = theta <= theta_max
    return mx, my, covered, d_m[..., 2]


def fisheye_to_environment(
    image: np.ndarray,
    lens: Lens | str = "equidistant",
    fov: float = DEFAULT_FOV_DEGREES,
    center: tuple[float, float] | None = None,
    radius: float | None = None,
    fisheye_to_marker: np.ndarray | None = None,
    lower_fill: float | None = None,
    height: int = 256,
) -> np.ndarray:
    """Equirect environment map (marker frame, +Z up) from a circular fisheye image.

    Parameters
    ----------
    image : (h, w, 3) float
        Linear RGB fisheye image.
    lens : Lens or str
        The projection, or a name / calibration file for :func:`load_lens`.
    fov : float
        Field of view, degrees.
    center : (float, float), optional
        Image-circle centre (x, y), pixels (default: the image centre;
        :func:`detect_circle` finds it).
    radius : float, optional
        Image-circle radius, pixels (default: half the shorter side).
    fisheye_to_marker : (3, 3) or (4, 4) float, optional
        M_fm, whose rotation part takes camera directions to the marker frame (default
        identity).
    lower_fill : float, optional
        None: the unseen lower hemisphere is black; a float: the floor albedo (module
        docstring).
    height : int
        Rows of the map.

    Returns
    -------
    (height, 2·height, 3) float32
        Equirectangular map in the marker frame.
    """
    lens = load_lens(lens) if isinstance(lens, str) else lens
    image = np.asarray(image, dtype=np.float32)
    size = (image.shape[1], image.shape[0])
    rot = _rotation(fisheye_to_marker)
    center = None if center is None else (float(center[0]), float(center[1]))
    radius = None if radius is None else float(radius)
    mx, my, covered, up = _env_maps(lens, float(fov), center, radius, size, rot.tobytes(), height)
    env = cv2.remap(image, mx, my, cv2.INTER_LINEAR, borderMode=cv2.BORDER_CONSTANT)
    env[~covered] = 0.0
    if lower_fill is not None:
        albedo = float(lower_fill)
        if not 0.0 <= albedo <= 1.0:
            raise PrtarError(f"floor albedo must be in [0, 1], got {albedo}")
        w = grids.equirect_solid_angles(height, 2 * height)
        weight = (w * np.maximum(up, 0.0) * covered)[..., None]
        e_up = np.sum(env * weight, axis=(0, 1))
        env[~covered & (up < 0)] = albedo / np.pi * e_up
    return env


@lru_cache(maxsize=8)
def _fisheye_maps(lens, fov, center, radius, size, rot_key, env_height):
    rot = np.frombuffer(rot_key).reshape(3, 3)
    (fx, fy, cx, cy), theta_max = _geometry(lens, fov, center, radius, size)
    w, h = size
    u, v = np.meshgrid(np.arange(w, dtype=float), np.arange(h, dtype=float))
    x, y = (u - cx) / fx, (v - cy) / fy
    r = np.hypot(x, y)
    theta = lens.theta(r)
    phi = np.arctan2(y, x)
    st = np.sin(theta)
    d_f = np.stack([st * np.cos(phi), st * np.sin(phi), np.cos(theta)], axis=-1)
    d_m = d_f @ rot.T
    ex, ey = grids.equirect_pixel_coords(d_m, env_height, 2 * env_height)
    inside = theta <= theta_max
    return (ex + 1.0).astype(np.float32), (ey + 1.0).astype(np.float32), inside


def environment_to_fisheye(
    env: np.ndarray,
    lens: Lens | str = "equidistant",
    fov: float = DEFAULT_FOV_DEGREES,
    center: tuple[float, float] | None = None,
    radius: float | None = None,
    fisheye_to_marker: np.ndarray | None = None,
    size: tuple[int, int] = (1024, 768),
) -> np.ndarray:
    """Render the circular fisheye view of an equirect map (the synthetic camera; inverse of
    :func:`fisheye_to_environment`); outside the circle is 0.

    Parameters
    ----------
    env : (H, 2H, 3) float
        Equirectangular map in the marker frame.
    lens, fov, center, radius, fisheye_to_marker
        As for :func:`fisheye_to_environment`.
    size : (int, int)
        (width, height) of the image, pixels.

    Returns
    -------
    (height, width, 3) float32
    """
    lens = load_lens(lens) if isinstance(lens, str) else lens
    env = np.asarray(env, dtype=np.float32)
    rot = _rotation(fisheye_to_marker)
    center = None if center is None else (float(center[0]), float(center[1]))
    radius = None if radius is None else float(radius)
    size = (int(size[0]), int(size[1]))
    mx, my, inside = _fisheye_maps(
        lens, float(fov), center, radius, size, rot.tobytes(), env.shape[0]
    )
    out = cv2.remap(_pad_equirect(env), mx, my, cv2.INTER_LINEAR, borderMode=cv2.BORDER_REPLICATE)
    out[~inside] = 0.0
    return out
