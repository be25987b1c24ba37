"""Texture lookup for SVBRDFs: bilinear filtering with wrap, sRGB decoding, normal maps.

UV convention (glTF 2.0): u runs right along a row, v runs *down* from the top row, so texel
``tex[i, j]`` (row i from the top, column j) has its centre at
``u = (j + ½) / w``, ``v = (i + ½) / h``. Lookup is bilinear with wrap (GL_REPEAT) in both
directions — exactly what ``texture()`` in GLSL does with ``GL_LINEAR`` and ``GL_REPEAT`` on a
texture uploaded row 0 first and sampled at ``(u, v)`` (glTF textures are uploaded unflipped,
so GL's t coordinate equals v).

Colour textures (base colour, kd, ks maps) store sRGB-encoded values and are decoded to linear
light *before* filtering, as a GPU does with an ``SRGB8_ALPHA8`` texture. Data textures
(exponent map, metallic-roughness, normal map) are linear: ``value / 255``.
"""

from __future__ import annotations

import numpy as np

from prtar import color
from prtar.errors import PrtarError

#: Rec. 709 luminance weights (applied to linear values).
LUMINANCE_WEIGHTS = np.array([0.2126, 0.7152, 0.0722])


def srgb_to_linear(c: np.ndarray) -> np.ndarray:
    """IEC 61966-2-1 sRGB decoding of values in [0, 1]: (...) → (...) float."""
    return color.srgb_to_linear(c, clip=False)


def linear_to_srgb(c: np.ndarray) -> np.ndarray:
    """Inverse of :func:`srgb_to_linear` (values clipped to [0, 1] first)."""
    return color.linear_to_srgb(c)


def as_float_texture(texture: np.ndarray, srgb: bool) -> np.ndarray:
    """A texture as linear float32 ``(h, w, c)``.

    texture : (h, w) or (h, w, c) uint8 (÷255), uint16 (÷65535) or float (taken as is)
    srgb : decode sRGB → linear (colour textures); the alpha channel (c = 4) stays linear
    """
    tex = np.asarray(texture)
    if tex.ndim == 2:
        tex = tex[..., None]
    if tex.ndim != 3 or tex.shape[0] < 1 or tex.shape[1] < 1:
        raise PrtarError(f"texture must be (h, w) or (h, w, c), got {np.shape(texture)}")
    if tex.dtype == np.uint8:
        out = tex.astype(np.float32) / 255.0
    elif tex.dtype == np.uint16:
        out = tex.astype(np.float32) / 65535.0
    elif np.issubdtype(tex.dtype, np.floating):
        out = tex.astype(np.float32)
    else:
        raise PrtarError(f"texture dtype {tex.dtype} is not uint8, uint16 or float")
    if srgb:
        colour = min(out.shape[-1], 3)
        out[..., :colour] = srgb_to_linear(out[..., :colour])
    return out


def sample_texture(texture: np.ndarray, uv: np.ndarray) -> np.ndarray:
    """Bilinear lookup with wrap at texture coordinates ``uv``.

    texture : (h, w, c) float (already linear; see :func:`as_float_texture`)
    uv : (n, 2) float, glTF convention (v down from the top row), any real values (wrap)
    returns : (n, c) float

    Continuous texel coordinates are x = u·w − ½ (column), y = v·h − ½ (row); the four
    neighbours are taken modulo the size, so u = 0 blends the last and first columns.
    """
    tex = np.asarray(texture)
    if tex.ndim == 2:
        tex = tex[..., None]
    uv = np.asarray(uv, dtype=float)
    if uv.ndim != 2 or uv.shape[1] != 2:
        raise ValueError(f"uv must be (n, 2), got {uv.shape}")
    h, w = tex.shape[:2]
    x = uv[:, 0] * w - 0.5
    y = uv[:, 1] * h - 0.5
    x0 = np.floor(x)
    y0 = np.floor(y)
    fx = (x - x0)[:, None]
    fy = (y - y0)[:, None]
    i0 = np.mod(y0.astype(np.int64), h)
    j0 = np.mod(x0.astype(np.int64), w)
    i1 = np.mod(i0 + 1, h)
    j1 = np.mod(j0 + 1, w)
    top = tex[i0, j0] * (1.0 - fx) + tex[i0, j1] * fx
    bottom = tex[i1, j0] * (1.0 - fx) + tex[i1, j1] * fx
    return top * (1.0 - fy) + bottom * fy


def luminance(rgb: np.ndarray) -> np.ndarray:
    """Rec. 709 luminance of (..., 3) values; (..., 1) or (...,) greyscale passes through."""
    rgb = np.asarray(rgb, dtype=float)
    if rgb.shape[-1] == 1:
        return rgb[..., 0]
    if rgb.shape[-1] >= 3:
        return rgb[..., :3] @ LUMINANCE_WEIGHTS
    raise ValueError(f"need 1 or ≥ 3 channels, got {rgb.shape}")


def vertex_tangents(
    vertices: np.ndarray, faces: np.ndarray, normals: np.ndarray, uvs: np.ndarray
) -> np.ndarray:
    """Per-vertex tangents (with handedness) from texture coordinates, glTF convention.

    vertices : (n, 3) float;  faces : (f, 3) int;  normals : (n, 3) float unit;  uvs : (n, 2)
    returns : (n, 4) float — xyz unit tangent along +u, orthogonal to the normal, and w = ±1
    so that ``bitangent = w · cross(normal, tangent)`` points along −v (up in the image),
    glTF's tangent-space +Y. Face contributions are summed area-weighted (Lengyel's method);
    vertices whose faces have degenerate uvs get an arbitrary tangent.
    """
    v = np.asarray(vertices, dtype=float)
    f = np.asarray(faces, dtype=np.int64)
    n = np.asarray(normals, dtype=float)
    t = np.asarray(uvs, dtype=float)
    e1 = v[f[:, 1]] - v[f[:, 0]]
    e2 = v[f[:, 2]] - v[f[:, 0]]
    d1 = t[f[:, 1]] - t[f[:, 0]]
    d2 = t[f[:, 2]] - t[f[:, 0]]
    det = d1[:, 0] * d2[:, 1] - d2[:, 0] * d1[:, 1]
    sign = np.where(det < 0, -1.0, 1.0)
    # Solve [e1 e2] = [dp/du dp/dv] [d1 d2] for dp/du and dp/dv, scaled by |det| (area weight).
    dpdu = (e1 * d2[:, 1:2] - e2 * d1[:, 1:2]) * sign[:, None]
    dpdv = (e2 * d1[:, 0:1] - e1 * d2[:, 0:1]) * sign[:, None]
    tan = np.zeros_like(v)
    bit = np.zeros_like(v)
    for k in range(3):
        np.add.at(tan, f[:, k], dpdu)
        np.add.at(bit, f[:, k], dpdv)
    tan -= n * np.sum(tan * n, axis=1, keepdims=True)
    norm = np.linalg.norm(tan, axis=1, keepdims=True)
    fallback = _any_perpendicular(n)
    tan = np.where(norm > 1e-12, tan / np.where(norm > 1e-12, norm, 1.0), fallback)
    # glTF +Y is image-up = −v, so handedness compares cross(n, t) with −dp/dv.
    w = np.where(np.sum(np.cross(n, tan) * -bit, axis=1) < 0.0, -1.0, 1.0)
    return np.concatenate([tan, w[:, None]], axis=1)


def _any_perpendicular(n: np.ndarray) -> np.ndarray:
    """A unit vector perpendicular to each unit ``n`` (n, 3)."""
    ref = np.where(np.abs(n[:, 2:3]) < 0.9, [[0.0, 0.0, 1.0]], [[1.0, 0.0, 0.0]])
    p = np.cross(ref, n)
    return p / np.linalg.norm(p, axis=1, keepdims=True)


def perturb_normals(
    normals: np.ndarray, tangents: np.ndarray, normal_texels: np.ndarray, scale: float = 1.0
) -> np.ndarray:
    """Shading normals from a tangent-space normal map (glTF ``normalTexture``).

    normals : (n, 3) unit;  tangents : (n, 4) (xyz, handedness w) as from
    :func:`vertex_tangents` (a glTF TANGENT attribute has the same meaning)
    normal_texels : (n, 3) float in [0, 1], the *linear* sampled normal-map values
    scale : glTF ``normalTexture.scale`` (multiplies the tangent-space x and y)
    returns : (n, 3) unit:  normalize(t·x + b·y + n·z) with (x, y, z) = (2c − 1)·(s, s, 1),
    b = w · cross(n, t), t first re-orthogonalised against n.
    """
    n = np.asarray(normals, dtype=float)
    tg = np.asarray(tangents, dtype=float)
    c = 2.0 * np.asarray(normal_texels, dtype=float)[:, :3] - 1.0
    t = tg[:, :3] - n * np.sum(tg[:, :3] * n, axis=1, keepdims=True)
    t /= np.maximum(np.linalg.norm(t, axis=1, keepdims=True), 1e-12)
    w = tg[:, 3:4] if tg.shape[1] == 4 else 1.0
    b = w * np.cross(n, t)
    out = t * (scale * c[:, 0:1]) + b * (scale * c[:, 1:2]) + n * c[:, 2:3]
    return out / np.maximum(np.linalg.norm(out, axis=1, keepdims=True), 1e-12)
