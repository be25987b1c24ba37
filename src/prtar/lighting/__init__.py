"""Environment lighting (docs/method.md §1 run time 1–3, §6, §7): maps and fisheye frames in, a
:class:`Light` out — the diffuse SG mixture and the prefiltered specular levels.

Modules: ``envmap`` (EXR/HDR/PNG I/O, equirect ↔ cube resampling), ``fisheye`` (lens models,
fisheye ↔ environment), ``hdr`` (bracketed exposures → radiance), ``sh`` (real spherical
harmonics, SH-L2 irradiance), ``fit`` (the SG fit), ``prefilter`` (Γ_L levels), ``light``
(the Light and its file).
"""

from __future__ import annotations

import os

import cv2
import numpy as np

from prtar import checks
from prtar.errors import PrtarError
from prtar.lighting.envmap import read_environment, read_image, write_environment
from prtar.lighting.fisheye import (
    Lens,
    detect_circle,
    environment_to_fisheye,
    fisheye_to_environment,
    load_lens,
)
from prtar.lighting.hdr import merge_exposures
from prtar.lighting.light import Light, load
from prtar.lighting.light import from_environment as _from_map


def from_environment(env, *args, **kwargs) -> Light:
    """The Light of an equirectangular environment map (marker frame, +Z up): the diffuse SG
    fit and the prefiltered specular levels.

    Parameters
    ----------
    env : (H, 2H, 3) float, or str or os.PathLike
        Linear radiance, or the path of an EXR/HDR/PNG/JPEG map (``read_environment``).
    *args, **kwargs
        ``prtar.lighting.light.from_environment``'s other arguments.

    Returns
    -------
    Light
    """
    if isinstance(env, (str, os.PathLike)):
        kwargs.setdefault("source", {"input": os.fspath(env)})
        env = check_radiance_range(read_environment(env), env)
    else:
        env = check_radiance_range(env)
    return _from_map(env, *args, **kwargs)


#: Radiance above this (in any unit) is no photograph: float32 sums over a map of it overflow
#: in the fit (an EXR of 3e38 once ended in a traceback). The sun is ~1e9 in W/(m² sr).
MAX_RADIANCE = 1e20


def check_radiance_range(env, path=None):
    """``env`` unchanged, or PrtarError when its largest value is beyond :data:`MAX_RADIANCE`.

    Parameters
    ----------
    env : (H, W, 3) array
        Radiance.
    path : str or os.PathLike, optional
        Where it came from, for the message.

    Returns
    -------
    (H, W, 3) array
        ``env`` itself.
    """
    peak = float(np.nanmax(np.abs(env))) if np.size(env) else 0.0
    if peak > MAX_RADIANCE:
        raise PrtarError(
            f"radiance up to {peak:.3g} is beyond {MAX_RADIANCE:g}: not a photographed map "
            "(a corrupt file, or wrong units)",
            path,
        )
    return env


def from_file(
    path: str | os.PathLike,
    fisheye: bool = False,
    lens: str | Lens = "equidistant",
    fov: float = 185.0,
    center: tuple[float, float] | None = None,
    radius: float | None = None,
    detect: bool = False,
    fisheye_to_marker: np.ndarray | None = None,
    floor_albedo: float | None = None,
    exposures: list[tuple[str | os.PathLike, float]] | None = None,
    lobes: int | None = None,
    previous: Light | None = None,
) -> Light:
    """Build a Light from an equirect map, a fisheye image, or bracketed fisheye exposures.

    Parameters
    ----------
    path : str or os.PathLike
        The map or fisheye image (ignored with ``exposures``).
    fisheye : bool
        ``path`` is a circular fisheye image, not an equirectangular map.
    lens, fov, center, radius, fisheye_to_marker
        The fisheye's geometry, as for ``prtar.lighting.fisheye.fisheye_to_environment``.
    detect : bool
        Find the image circle (else ``center`` / ``radius``, or the image's inscribed circle).
    floor_albedo : float, optional
        The fisheye's unseen lower hemisphere as a floor of this albedo (None: black).
    exposures : list of (path, seconds), optional
        Bracketed 8-bit fisheye images merged to HDR (:func:`merge_exposures`).
    lobes : int, optional
        Smooth-lobe count; None chooses it by fit error (``prtar.lighting.fit``).
    previous : Light, optional
        An earlier light, for a warm-started fit.

    Returns
    -------
    Light
        With what it was made from in ``source``.
    """
    source: dict = {"input": os.fspath(path)}
    if exposures:
        images = []
        for p, _ in exposures:
            images.append(checks.read_image(p, cv2.IMREAD_COLOR)[..., ::-1])
        if all(int(im.max()) == 0 for im in images):
            # Debevec's merge has no light to calibrate on and once returned a bright map
            raise PrtarError(
                f"all {len(images)} exposures are black: no light to merge (lens cap on?)",
                exposures[0][0],
            )
        image, saturated = merge_exposures(images, [t for _, t in exposures])
        source.update(
            {
                "exposures": [[os.fspath(p), float(t)] for p, t in exposures],
                "saturated_pixels": int(saturated.sum()),
            }
        )
        fisheye = True
    else:
        image = check_radiance_range(read_image(path), path)
    if fisheye:
        if detect:
            cx, cy, radius = detect_circle(image)
            center = (cx, cy)
        lens_obj = load_lens(lens) if isinstance(lens, str) else lens
        env = fisheye_to_environment(
            image, lens_obj, fov, center, radius, fisheye_to_marker, floor_albedo
        )
        source.update(
            {
                "fisheye": True,
                "lens": lens_obj.model if isinstance(lens, Lens) else str(lens),
                "fov_degrees": float(fov),
                "center": None if center is None else [float(c) for c in center],
                "radius": None if radius is None else float(radius),
                "floor_albedo": floor_albedo,
            }
        )
    else:
        env = image
        if env.shape[1] != 2 * env.shape[0]:
            raise PrtarError(
                f"an equirectangular map must be twice as wide as high, got "
                f"{env.shape[1]}×{env.shape[0]} (a fisheye image needs --fisheye)",
                path,
            )
    return from_environment(env, lobes=lobes, previous=previous, source=source)


__all__ = [
    "Lens",
    "Light",
    "detect_circle",
    "environment_to_fisheye",
    "fisheye_to_environment",
    "from_environment",
    "from_file",
    "load",
    "load_lens",
    "merge_exposures",
    "read_environment",
    "read_image",
    "write_environment",
]
