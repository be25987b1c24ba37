"""Checks and pictures of a Light: its irradiance error against brute force (beside SH-L2),
and the preview map | SG reconstruction | irradiance."""

from __future__ import annotations

import os

import numpy as np

from prtar.fileio import atomic_write_image
from prtar.lighting import fit, sh
from prtar.lighting.envmap import linear_to_srgb, resample_equirect
from prtar.sg import grids

#: Normals at which the irradiance error is measured (Fibonacci sphere).
CHECK_NORMALS = 1000
#: Map rows used for the brute-force irradiance (what averaging down changes:
#: docs/accuracy.md, "Lighting").
CHECK_HEIGHT = 128


def irradiance_errors(light, normals: int = CHECK_NORMALS) -> dict[str, float]:
    """Relative RMS irradiance error of the SG lobes alone, of the lobes + the SH residual
    (the hybrid the renderer shades with; equal to the lobes' for a light without a residual)
    and of SH-L2 projection of the same map.

    Reference: Σ_k w_k max(0, n·v_k) L_k over every pixel of the map (CHECK_HEIGHT rows).

    Parameters
    ----------
    light : Light
        A light that keeps its map (``environment``).
    normals : int
        Number of Fibonacci normals.

    Returns
    -------
    dict of str to float
        ``irradiance_error_sg``, ``irradiance_error_hybrid``, ``irradiance_error_sh2``.
    """
    env = resample_equirect(light.environment, min(CHECK_HEIGHT, light.environment.shape[0]))
    n = grids.fibonacci_directions(normals)
    reference = fit.map_irradiance(env, n)
    coeffs = sh.project_equirect(env, 3)
    return {
        "irradiance_error_sg": fit.relative_rms(light.irradiance(n, hybrid=False), reference),
        "irradiance_error_hybrid": fit.relative_rms(light.irradiance(n), reference),
        "irradiance_error_sh2": fit.relative_rms(sh.irradiance(coeffs, n), reference),
    }


def tonemap(image: np.ndarray, exposure: float) -> np.ndarray:
    """Reinhard x/(1+x) after scaling by ``exposure``, then sRGB.

    Parameters
    ----------
    image : (..., 3) float
        Linear radiance.
    exposure : float
        Scale before the tone curve.

    Returns
    -------
    (..., 3) uint8
    """
    x = np.maximum(image, 0.0) * exposure
    return (linear_to_srgb(x / (1.0 + x)) * 255.0 + 0.5).astype(np.uint8)


def write_preview(path: str | os.PathLike, light, height: int = 128) -> None:
    """PNG of three equirect panels: the map, the SG mixture's radiance, and the irradiance
    seen by a white Lambertian surface facing each direction (E/π, from the SG fit).

    Parameters
    ----------
    path : str or os.PathLike
        The PNG to write.
    light : Light
        A light that keeps its map (``environment``).
    height : int
        Rows of each panel.
    """
    env = resample_equirect(light.environment, height)
    d = grids.equirect_directions(height, 2 * height).reshape(-1, 3)
    recon = light.lobes.evaluate(d).reshape(env.shape)
    irr = (light.irradiance(d) / np.pi).reshape(env.shape)
    exposure = 0.8 / max(float(np.mean(irr)), 1e-12)
    gap = np.full((height, 4, 3), 255, np.uint8)
    panels = [tonemap(env, exposure), gap, tonemap(recon, exposure), gap, tonemap(irr, exposure)]
    picture = np.concatenate(panels, axis=1)
    atomic_write_image(path, picture[..., ::-1])
