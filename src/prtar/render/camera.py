"""The pinhole camera every renderer shares (OpenCV convention) and its OpenGL matrices.

Frames (``docs/architecture.md``): world = marker frame, metres, +Z up. The camera frame is
OpenCV's: x right, y down, z forward (the camera looks along +z). ``world_to_camera`` is a
4×4 rigid transform mapping world column vectors into the camera frame.

Pixels: OpenCV's convention — pixel (row i, col j) has its *centre* at image coordinates
(u, v) = (j, i); the image spans u ∈ [−½, W − ½], v ∈ [−½, H − ½]. So a point X_c in the
camera frame lands at

    [u, v, 1]ᵀ ∝ K X_c,        K = [[fx, s, cx], [0, fy, cy], [0, 0, 1]],

and the ray of pixel (i, j) is K⁻¹ [j, i, 1]ᵀ. Lens distortion (from a calibration) is kept
on the camera but not rendered: renderers produce the undistorted pinhole image.

OpenGL (for ``prtar.render.gl``, which must put pixel centres at the same places):

* ``gl_view()`` = diag(1, −1, −1, 1) · world_to_camera — OpenGL eye space (x right, y up,
  looking down −z).
* ``gl_projection(near, far)`` maps eye space to clip space so that, with the viewport
  (0, 0, W, H), window coordinates are x_w = u + ½ and y_w = v + ½: OpenCV's pixel centre
  (u, v) = (j, i) is GL's fragment centre (j + ½, i + ½), and framebuffer row i holds image
  row i (the top row first), so ``glReadPixels`` returns rows in image order with no flip
  (the convention of ``prtar.render.gl.layout.opencv_to_clip``; the image is upside down
  in GL's own frame, so the triangle winding seen on screen is reversed). Derivation, with
  z = −z_e > 0 the depth and x = x_e, y = −y_e the OpenCV coordinates, w_clip = −z_e:

      x_ndc = 2 (u + ½)/W − 1,  u = (fx x + s y)/z + cx
            ⇒ x_clip = (2fx/W) x_e − (2s/W) y_e + (1 − 2(cx + ½)/W) z_e
      y_ndc = 2 (v + ½)/H − 1,  v = fy y/z + cy
            ⇒ y_clip = −(2fy/H) y_e + (1 − 2(cy + ½)/H) z_e
      z_ndc = (f + n)/(f − n) − 2fn/((f − n) z): −1 at z = n, +1 at z = f
            ⇒ z_clip = −(f + n)/(f − n) z_e − 2fn/(f − n)
"""

from __future__ import annotations

import json
import os
from dataclasses import dataclass, field

import numpy as np

from prtar.errors import PrtarError
from prtar.intrinsics import scale_intrinsics


def look_at(eye: np.ndarray, target: np.ndarray, up=(0.0, 0.0, 1.0)) -> np.ndarray:
    """The pose of an OpenCV camera at ``eye`` looking at ``target``.

    The camera's y (down) axis is −``up`` projected onto the image plane.

    Parameters
    ----------
    eye, target : (3,) float
        The camera's centre and the point it looks at, world frame.
    up : (3,) float
        The world's up.

    Returns
    -------
    (4, 4) float
        world_to_camera.
    """
    eye = np.asarray(eye, dtype=float)
    forward = np.asarray(target, dtype=float) - eye
    norm = np.linalg.norm(forward)
    if norm == 0:
        raise ValueError("look_at: eye and target coincide")
    z = forward / norm
    x = np.cross(z, np.asarray(up, dtype=float))
    if np.linalg.norm(x) < 1e-9:  # looking straight along up: pick any right vector
        x = np.cross(z, [0.0, 1.0, 0.0])
    x /= np.linalg.norm(x)
    y = np.cross(z, x)
    world_to_camera = np.eye(4)
    world_to_camera[:3, :3] = np.stack([x, y, z])  # rows: camera axes in world coordinates
    world_to_camera[:3, 3] = -world_to_camera[:3, :3] @ eye
    return world_to_camera


def intrinsics_from_fov(width: int, height: int, fov_deg: float) -> np.ndarray:
    """K (3, 3) with square pixels, principal point at the image centre and the given
    *vertical* field of view (degrees). The centre of a W-pixel row is u = (W − 1)/2."""
    if not 0 < fov_deg < 180:
        raise ValueError(f"fov_deg must be in (0, 180), got {fov_deg}")
    f = 0.5 * height / np.tan(np.radians(fov_deg) / 2)
    return np.array([[f, 0.0, (width - 1) / 2], [0.0, f, (height - 1) / 2], [0.0, 0.0, 1.0]])


@dataclass
class Camera:
    """A pinhole camera: OpenCV intrinsics ``K (3, 3)``, pose ``world_to_camera (4, 4)``,
    image size in pixels, and (unused by the renderers) distortion coefficients."""

    K: np.ndarray
    world_to_camera: np.ndarray
    width: int
    height: int
    distortion: np.ndarray = field(default_factory=lambda: np.zeros(5))

    def __post_init__(self):
        self.K = np.asarray(self.K, dtype=float)
        self.world_to_camera = np.asarray(self.world_to_camera, dtype=float)
        self.distortion = np.asarray(self.distortion, dtype=float).ravel()
        self.width, self.height = int(self.width), int(self.height)
        if self.K.shape != (3, 3):
            raise ValueError(f"K must be (3, 3), got {self.K.shape}")
        if self.world_to_camera.shape != (4, 4):
            raise ValueError(f"world_to_camera must be (4, 4), got {self.world_to_camera.shape}")
        if self.width < 1 or self.height < 1:
            raise ValueError(f"image size must be positive, got {self.width}×{self.height}")

    # -- construction ------------------------------------------------------------------------

    @classmethod
    def orbit(
        cls,
        azimuth_deg: float,
        elevation_deg: float,
        distance: float,
        target=(0.0, 0.0, 0.0),
        width: int = 640,
        height: int = 480,
        fov_deg: float = 40.0,
    ) -> Camera:
        """A camera on a sphere around ``target`` (metres), looking at it, world +Z up.

        Azimuth from +X towards +Y, elevation above the floor plane, both in degrees.
        """
        az, el = np.radians(azimuth_deg), np.radians(elevation_deg)
        target = np.asarray(target, dtype=float)
        eye = target + distance * np.array(
            [np.cos(el) * np.cos(az), np.cos(el) * np.sin(az), np.sin(el)]
        )
        return cls(intrinsics_from_fov(width, height, fov_deg), look_at(eye, target), width, height)

    # -- geometry ----------------------------------------------------------------------------

    @property
    def camera_to_world(self) -> np.ndarray:
        return np.linalg.inv(self.world_to_camera)

    @property
    def centre(self) -> np.ndarray:
        """Camera centre in world coordinates (3,)."""
        R, t = self.world_to_camera[:3, :3], self.world_to_camera[:3, 3]
        return -R.T @ t

    def to_camera(self, points: np.ndarray) -> np.ndarray:
        """World points to the camera frame.

        Parameters
        ----------
        points : (n, 3) float
            World points.

        Returns
        -------
        (n, 3) float
            Camera-frame points.
        """
        points = np.asarray(points, dtype=float)
        return points @ self.world_to_camera[:3, :3].T + self.world_to_camera[:3, 3]

    def project(self, points: np.ndarray) -> np.ndarray:
        """World points to pixel coordinates, OpenCV convention (pixel centres at integers).

        Parameters
        ----------
        points : (n, 3) float
            World points.

        Returns
        -------
        (n, 2) float
            (u, v) = (col, row); NaN for points behind the camera.
        """
        xc = self.to_camera(points)
        uvw = xc @ self.K.T
        with np.errstate(divide="ignore", invalid="ignore"):
            uv = uvw[:, :2] / uvw[:, 2:3]
        uv[xc[:, 2] <= 0] = np.nan
        return uv

    def pixel_rays(self, pixels: np.ndarray | None = None) -> tuple[np.ndarray, np.ndarray]:
        """World-space rays through image points.

        Parameters
        ----------
        pixels : (n, 2) float, optional
            (u, v), or None for every pixel centre in row-major order (n = H·W, pixel
            (i, j) at index i·W + j).

        Returns
        -------
        origins : (n, 3) float
            All the camera centre.
        directions : (n, 3) float
            Unit directions.
        """
        if pixels is None:
            v, u = np.meshgrid(np.arange(self.height), np.arange(self.width), indexing="ij")
            pixels = np.stack([u.ravel(), v.ravel()], axis=-1).astype(float)
        pixels = np.asarray(pixels, dtype=float)
        homo = np.concatenate([pixels, np.ones((len(pixels), 1))], axis=1)
        d_cam = homo @ np.linalg.inv(self.K).T
        d_world = d_cam @ self.world_to_camera[:3, :3]  # Rᵀ d, row-vector form
        d_world /= np.linalg.norm(d_world, axis=1, keepdims=True)
        return np.broadcast_to(self.centre, d_world.shape).copy(), d_world

    # -- OpenGL ------------------------------------------------------------------------------

    def gl_view(self) -> np.ndarray:
        """OpenGL view matrix (4, 4): diag(1, −1, −1, 1) · world_to_camera (eye looks down −z)."""
        return np.diag([1.0, -1.0, -1.0, 1.0]) @ self.world_to_camera

    def gl_projection(self, near: float, far: float) -> np.ndarray:
        """OpenGL projection (4, 4) from K for the viewport (0, 0, W, H); see the module
        docstring for the derivation and the pixel-centre convention (rows in image order)."""
        if not 0 < near < far:
            raise ValueError(f"need 0 < near < far, got {near}, {far}")
        (fx, s, cx), (_, fy, cy) = self.K[0], self.K[1]
        W, H = self.width, self.height
        P = np.zeros((4, 4))
        P[0, 0] = 2 * fx / W
        P[0, 1] = -2 * s / W
        P[0, 2] = 1 - 2 * (cx + 0.5) / W
        P[1, 1] = -2 * fy / H
        P[1, 2] = 1 - 2 * (cy + 0.5) / H
        P[2, 2] = -(far + near) / (far - near)
        P[2, 3] = -2 * far * near / (far - near)
        P[3, 2] = -1.0
        return P

    def resized(self, width: int, height: int) -> Camera:
        """The same camera at another image size (K scaled about the pixel-corner origin)."""
        K = scale_intrinsics(self.K, (self.width, self.height), (width, height))
        return Camera(K, self.world_to_camera, width, height, self.distortion)


def read_pose(path: str | os.PathLike) -> np.ndarray:
    """``world_to_camera`` (4, 4) from a pose JSON: ``{"world_to_camera": 4×4}`` (or
    ``"marker_to_camera"``, the same thing since world = marker frame; or
    ``"camera_to_world"``, inverted). PrtarError on one line for anything else.

    The intrinsics come from a calibration file (``prtar.intrinsics.read``).
    """
    if os.path.isdir(path):
        raise PrtarError("this is a folder, not a pose file", path)
    try:
        pose = json.loads(open(path, encoding="utf-8").read())
    except (OSError, ValueError) as exc:
        raise PrtarError(f"cannot read pose: {exc}", path) from None
    if not isinstance(pose, dict):
        raise PrtarError("pose must be a JSON object", path)
    try:
        if "world_to_camera" in pose:
            w2c = np.asarray(pose["world_to_camera"], dtype=float)
        elif "marker_to_camera" in pose:
            w2c = np.asarray(pose["marker_to_camera"], dtype=float)
        elif "camera_to_world" in pose:
            w2c = np.linalg.inv(np.asarray(pose["camera_to_world"], dtype=float))
        else:
            raise PrtarError(
                "pose needs world_to_camera, marker_to_camera or camera_to_world", path
            )
    except (TypeError, ValueError, np.linalg.LinAlgError):
        raise PrtarError("pose matrix must be a 4×4 array of numbers", path) from None
    if w2c.shape != (4, 4) or not np.all(np.isfinite(w2c)):
        raise PrtarError(f"pose matrix must be finite 4×4, got shape {w2c.shape}", path)
    return w2c
