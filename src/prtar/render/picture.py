"""One call from an asset, a light, a material and a camera to a composited picture.

:func:`picture` is what ``prtar render`` does, as a function: the real-time GL renderer where a
headless OpenGL context can be made (else the numpy reference, which defines the result), the
object over a background darkened by its floor shadow (``prtar.render.composite``), all in
linear light. Write it with ``prtar.render.image.write_image``.
"""

from __future__ import annotations

import os
import time
from dataclasses import dataclass

import cv2
import numpy as np

from prtar import lighting, materials, visibility
from prtar.render import backend, composite
from prtar.render.camera import Camera
from prtar.render.geometry import asset_mesh
from prtar.suffixes import is_image

#: Linear radiance of the plain backdrop (``background="plain"``; sRGB ≈ 0.8).
PLAIN_GREY = 0.6


@dataclass
class Picture:
    """A rendered picture (:func:`picture`).

    Attributes
    ----------
    image : (h, w, 3) float32
        Linear (composited; the object alone when there was no background).
    alpha : (h, w) float32
        Coverage.
    renderer : str
        ``"gl"`` or ``"numpy"``.
    why_not_gl : str or None
        Why GL was not used (None when it was).
    seconds : float
        Render time.
    """

    image: np.ndarray
    alpha: np.ndarray
    renderer: str
    why_not_gl: str | None
    seconds: float


def frame(
    asset,
    azimuth: float = 30.0,
    elevation: float = 25.0,
    distance: float | None = None,
    width: int = 640,
    height: int = 480,
    fov: float = 40.0,
) -> Camera:
    """An orbit camera (degrees; metres) around the asset's bounding-box centre; ``distance``
    None frames the whole object in the field of view (``fov`` vertical, degrees)."""
    target, framed = orbit_target(asset, width, height, fov)
    distance = framed if distance is None else distance
    return Camera.orbit(azimuth, elevation, distance, target, width, height, fov)


def orbit_target(asset, width: int, height: int, fov: float) -> tuple[np.ndarray, float]:
    """What :func:`frame` orbits: the asset's bounding-box centre (3,) in the world, and the
    distance at which the whole object fits the field of view (``fov`` vertical, degrees)."""
    vertices = asset_mesh(asset)[0]
    lo, hi = vertices.min(axis=0), vertices.max(axis=0)
    radius = 0.5 * float(np.linalg.norm(hi - lo))
    half_fov = np.radians(min(fov, fov * width / height)) / 2
    return (lo + hi) / 2, 1.25 * radius / float(np.sin(half_fov))


def picture(
    asset,
    light,
    material=None,
    camera: Camera | None = None,
    *,
    background="plain",
    renderer: str = "auto",
    samples: int = 4,
    cosine: str | None = None,
    progress=None,
    refine: float | bool | None = None,
    floor_albedo=None,
    bounces: int | None = None,
) -> Picture:
    """Render and composite in one call.

    Parameters
    ----------
    asset : Asset or str
        An ``Asset`` or the path of an asset file.
    light : Light, str or (H, W, 3) float
        A ``Light``, a light file, or an environment map (path or array).
    material : Material, str or None
        A ``prtar.materials`` material, a ``--material`` spec string, or None (the asset's
        own glTF material).
    camera : Camera, optional
        None: :func:`frame` at 640×480.
    background : str, None or (h, w, 3) float
        ``"plain"`` (a light-grey floor and backdrop that shows the shadow), None (the
        object alone, with alpha), or a linear image resized to the camera.
    renderer : str
        ``"auto"`` (GL where it runs, else numpy), ``"gl"`` or ``"numpy"``.
    samples : int
        Anti-aliasing samples per pixel (the numpy renderer uses the nearest s × s grid).
    cosine : str, optional
        The diffuse cosine (``settings.Cosine``; None: the default).
    progress : callable, optional
        ``progress(done, total)`` for the numpy renderer.
    refine : float or bool, optional
        The GL renderer's adaptive supersampling (``GLRenderer(refine=...)``; None: its
        default); the numpy renderer supersamples every pixel.
    floor_albedo : float or (3,) float, optional
        The real floor's albedo: global illumination (``prtar.render.indirect``;
        docs/method.md, "Global illumination"); None or 0: the direct light alone.
    bounces : int, optional
        The bounces gathered (None: ``indirect.DEFAULT_BOUNCES``).

    Returns
    -------
    Picture
    """
    if isinstance(asset, (str, os.PathLike)):
        asset = visibility.load(asset)
    if isinstance(light, (str, os.PathLike)):
        light = lighting.from_environment(light) if is_image(light) else lighting.load(light)
    elif isinstance(light, np.ndarray):
        light = lighting.from_environment(light)
    if isinstance(material, str):
        material = materials.from_spec(material)
    material = materials.for_asset(asset, material)
    camera = camera or frame(asset)
    start = time.perf_counter()
    overrides = {"cosine": cosine, "refine": refine, "bounces": bounces}
    drawer, why = backend.open_renderer(
        asset,
        light,
        material,
        camera.width,
        camera.height,
        renderer,
        samples=samples,
        floor_albedo=floor_albedo,
        **{k: v for k, v in overrides.items() if v is not None},
    )
    with drawer:
        out = drawer.render(camera) if why is None else drawer.render(camera, progress)
    used = drawer.name
    seconds = time.perf_counter() - start
    h, w = camera.height, camera.width
    if background is None:
        image = out["color"]
    else:
        if isinstance(background, str):
            if background != "plain":
                raise ValueError(
                    f"background must be 'plain', None or an image, got {background!r}"
                )
            bg = np.full((h, w, 3), PLAIN_GREY, np.float32)
        else:
            bg = np.asarray(background, dtype=np.float32)
            if bg.shape[:2] != (h, w):
                bg = cv2.resize(bg, (w, h), interpolation=cv2.INTER_AREA)
        image = composite(bg, out["color"], out["alpha"], out["floor_ratio"])
    return Picture(image, out["alpha"], used, None if used == "gl" else why, seconds)
