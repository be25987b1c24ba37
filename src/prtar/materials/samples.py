"""A procedural sample SVBRDF, made by code (no committed texture files).

``sample_textures(size)`` gives an exponent map and a kd map on a (size, 2·size) texture
meant for ``uv.spherical_uv`` (u around the object, v top to bottom):

- exponent map (greyscale, linear): bands of constant value along v — rough (black),
  medium, sharp (white) — with a soft sinusoidal edge, then a checker of 8 × 4 cells that
  alternates sharp and rough within the middle band; so one object shows the whole range of
  ``BlinnPhongSVBRDF``'s n_min … n_max.
- kd map (sRGB): a warm/cool pair of colours following the same checker, so the eye can tell
  which cells are which.

The pattern repeats an integer number of times in u (seamless at u = 0 ≡ 1).
"""

from __future__ import annotations

import numpy as np

from prtar.materials.material import (
    AshikhminShirley,
    BlinnPhong,
    BlinnPhongSVBRDF,
    CookTorrance,
    Lafortune,
    MetallicRoughness,
    Ward,
)


def sample_textures(size: int = 128) -> dict[str, np.ndarray]:
    """The sample SVBRDF's textures: three bands of exponent (rough, checker, sharp) and a
    two-colour checker of albedo.

    Parameters
    ----------
    size : int
        Rows of each texture (columns twice that).

    Returns
    -------
    dict of str to array
        ``exponent_map`` (size, 2·size) uint8 and ``kd_map`` (size, 2·size, 3) uint8.
    """
    h, w = int(size), 2 * int(size)
    v = (np.arange(h) + 0.5) / h
    u = (np.arange(w) + 0.5) / w
    uu, vv = np.meshgrid(u, v)  # [row, col]
    # Three horizontal bands (rough top, checker middle, sharp bottom) with soft edges.
    band = np.clip(0.5 + 0.5 * np.sin(np.pi * (3.0 * vv - 1.0)) * 1.5, 0.0, 1.0)
    checker = (np.floor(uu * 8) + np.floor(vv * 4)) % 2
    middle = (vv > 1 / 3) & (vv < 2 / 3)
    lum = np.where(
        middle, 0.15 + 0.85 * checker, np.where(vv <= 1 / 3, 0.1 * band, 0.9 + 0.1 * band)
    )
    exponent = np.round(255 * np.clip(lum, 0, 1)).astype(np.uint8)
    warm = np.array([200, 120, 80], dtype=float)
    cool = np.array([90, 140, 200], dtype=float)
    kd = np.where(checker[..., None] > 0, warm, cool)
    return {"exponent_map": exponent, "kd_map": np.round(kd).astype(np.uint8)}


def sample_svbrdf(size: int = 128, **kwargs):
    """The sample as a :class:`~prtar.materials.BlinnPhongSVBRDF`.

    Parameters
    ----------
    size : int
        As for :func:`sample_textures`.
    **kwargs
        The material's other arguments (kd 0.8 and ks 0.3 unless given).

    Returns
    -------
    BlinnPhongSVBRDF
    """
    tex = sample_textures(size)
    kwargs.setdefault("kd", 0.8)
    kwargs.setdefault("ks", 0.3)
    return BlinnPhongSVBRDF(tex["exponent_map"], kd_map=tex["kd_map"], **kwargs)


def one_of_each(svbrdf_size: int = 32) -> dict:
    """One material of every model, with the parameters the GL-vs-reference checks use
    (``tests/render/test_gl.py``, ``benchmarks/accuracy_gl.py``).

    Parameters
    ----------
    svbrdf_size : int
        The SVBRDF's texture rows.

    Returns
    -------
    dict of str to Material
        Name → material.
    """
    return {
        "blinn-phong": BlinnPhong(kd=0.6, ks=0.3, exponent=200.0),
        "svbrdf": sample_svbrdf(svbrdf_size),
        "cook-torrance": CookTorrance(kd=0.5, m=0.2),
        "ggx": MetallicRoughness(base_color=(0.8, 0.6, 0.4, 1.0), metallic=0.3, roughness=0.4),
        "ward": Ward(kd=0.4, ks=0.3, alpha_x=0.3, alpha_y=0.1),
        "ashikhmin-shirley": AshikhminShirley(kd=0.4, nu=200.0, nv=20.0),
        "lafortune": Lafortune(kd=0.4, ks=0.3),
    }


def bumpy_normal_map(size: int = 64) -> np.ndarray:
    """A tangent-space normal map of a sinusoidal bump field, glTF-encoded.

    Parameters
    ----------
    size : int
        Texels along each side.

    Returns
    -------
    (size, size, 3) uint8
        Texel = round(255 (n / 2 + ½)) with n the unit normal of slopes
        (0.6 cos 12πx, 0.6 sin 8πy) — 6 × 4 bumps over the texture.
    """
    y, x = np.mgrid[0:size, 0:size] / size
    dx = 0.6 * np.cos(2 * np.pi * 6 * x)
    dy = 0.6 * np.sin(2 * np.pi * 4 * y)
    n = np.stack([-dx, -dy, np.ones_like(dx)], -1)
    n /= np.linalg.norm(n, axis=-1, keepdims=True)
    return np.round((n * 0.5 + 0.5) * 255).astype(np.uint8)


def normal_mapped_ggx(size: int = 64):
    """glTF GGX (base 0.7, 0.6, 0.5; roughness 0.35) with :func:`bumpy_normal_map`.

    Parameters
    ----------
    size : int
        The normal map's size.

    Returns
    -------
    MetallicRoughness
    """
    return MetallicRoughness(
        base_color=(0.7, 0.6, 0.5),
        metallic=0.0,
        roughness=0.35,
        normal_texture=bumpy_normal_map(size),
    )
