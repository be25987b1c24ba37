"""Texture lookup for SVBRDFs: bilinear or nearest filtering with glTF's wrap modes, sRGB
decoding, normal maps.

UV convention (glTF 2.0): u runs right along a row, v runs *down* from the top row, so texel
``tex[i, j]`` (row i from the top, column j) has its centre at
``u = (j + ½) / w``, ``v = (i + ½) / h``. Lookup follows a glTF texture sampler
(:class:`Sampler`: ``wrapS`` along u, ``wrapT`` along v — REPEAT, the default,
CLAMP_TO_EDGE or MIRRORED_REPEAT — and ``magFilter`` NEAREST or LINEAR) exactly as OpenGL
defines it (OpenGL 4.6 core, §8.14.2, "Coordinate Wrapping and Texel Selection", table 8.20):
what ``texture()`` in GLSL does with those modes on a texture uploaded row 0 first and sampled
at ``(u, v)`` (glTF textures are uploaded unflipped, so GL's t coordinate equals v). prtar
builds no mipmaps, so the sampler's filter holds at every scale (``minFilter`` is not read).

Colour textures (base colour, kd, ks maps) store sRGB-encoded values and are decoded to linear
light *before* filtering, as a GPU does with an ``SRGB8_ALPHA8`` texture. Data textures
(exponent map, metallic-roughness, normal map) are linear: ``value / 255``.
"""

from __future__ import annotations

import array
from dataclasses import dataclass

import numpy as np

from prtar import color
from prtar.errors import PrtarError

#: Rec. 709 luminance weights (applied to linear values).
LUMINANCE_WEIGHTS = np.array([0.2126, 0.7152, 0.0722])


def srgb_to_linear(c: np.ndarray) -> np.ndarray:
    """IEC 61966-2-1 sRGB decoding.

    Parameters
    ----------
    c : (...) float
        sRGB-encoded values in [0, 1].

    Returns
    -------
    (...) float
        Linear values.
    """
    return color.srgb_to_linear(c, clip=False)


def linear_to_srgb(c: np.ndarray) -> np.ndarray:
    """Inverse of :func:`srgb_to_linear` (values clipped to [0, 1] first).

    Parameters
    ----------
    c : (...) float
        Linear values.

    Returns
    -------
    (...) float
        sRGB-encoded values in [0, 1].
    """
    return color.linear_to_srgb(c)


def as_float_texture(texture: np.ndarray, srgb: bool) -> np.ndarray:
    """A texture as linear float32.

    Parameters
    ----------
    texture : (h, w) or (h, w, c) array
        uint8 (÷255), uint16 (÷65535) or float (taken as is).
    srgb : bool
        Decode sRGB → linear (colour textures); the alpha channel (c = 4) stays linear.

    Returns
    -------
    (h, w, c) float32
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


#: glTF 2.0 sampler values (the OpenGL enums): ``wrapS`` / ``wrapT`` and ``magFilter``
REPEAT, CLAMP_TO_EDGE, MIRRORED_REPEAT = 10497, 33071, 33648
NEAREST, LINEAR = 9728, 9729
WRAP_MODES = {REPEAT: "REPEAT", CLAMP_TO_EDGE: "CLAMP_TO_EDGE", MIRRORED_REPEAT: "MIRRORED_REPEAT"}
MAG_FILTERS = {NEAREST: "NEAREST", LINEAR: "LINEAR"}


@dataclass(frozen=True)
class Sampler:
    """A glTF texture sampler as prtar applies it. The default is glTF's: REPEAT both ways,
    bilinear.

    Parameters
    ----------
    wrap_s, wrap_t : int
        Wrap mode along u and along v, each one of :data:`WRAP_MODES`.
    nearest : bool
        ``magFilter`` NEAREST; else bilinear.
    """

    wrap_s: int = REPEAT
    wrap_t: int = REPEAT
    nearest: bool = False

    def __post_init__(self):
        for name in ("wrap_s", "wrap_t"):
            value = getattr(self, name)
            if value not in WRAP_MODES:
                raise PrtarError(
                    f"texture sampler {name} {value!r} is not a glTF wrap mode "
                    f"({', '.join(f'{k} {v}' for k, v in WRAP_MODES.items())})"
                )

    @classmethod
    def from_gltf(cls, sampler: dict | Sampler | None) -> Sampler:
        """A Sampler from a glTF ``samplers[i]`` object. A value glTF does not allow raises
        PrtarError.

        Parameters
        ----------
        sampler : dict, Sampler or None
            The glTF object (``wrapS``, ``wrapT``, ``magFilter``; missing keys take glTF's
            defaults, ``minFilter`` is not read); a Sampler passes through; None: the
            default.

        Returns
        -------
        Sampler
        """
        if sampler is None:
            return cls()
        if isinstance(sampler, Sampler):
            return sampler
        if not isinstance(sampler, dict):
            raise PrtarError(f"a texture sampler must be a glTF sampler object, got {sampler!r}")
        mag = sampler.get("magFilter", LINEAR)
        if mag not in MAG_FILTERS:
            raise PrtarError(
                f"texture sampler magFilter {mag!r} is not a glTF filter (9728 NEAREST, "
                "9729 LINEAR)"
            )
        return cls(sampler.get("wrapS", REPEAT), sampler.get("wrapT", REPEAT), mag == NEAREST)

    def gltf(self) -> dict:
        """The glTF sampler object of this sampler.

        Returns
        -------
        dict
            ``wrapS``, ``wrapT``, ``magFilter``.
        """
        return {
            "wrapS": int(self.wrap_s),
            "wrapT": int(self.wrap_t),
            "magFilter": NEAREST if self.nearest else LINEAR,
        }


def wrap_texels(index: np.ndarray, size: int, mode: int) -> np.ndarray:
    """Integer texel coordinates wrapped into ``[0, size)`` as OpenGL's table 8.20 defines:
    REPEAT ``i mod size``; CLAMP_TO_EDGE ``clamp(i, 0, size − 1)``; MIRRORED_REPEAT
    ``(size − 1) − mirror((i mod 2·size) − size)`` with mirror(a) = a for a ≥ 0, else −(1 + a).

    Parameters
    ----------
    index : (...) int
        Texel coordinates, any integers.
    size : int
        Texels along the axis.
    mode : int
        One of :data:`WRAP_MODES`.

    Returns
    -------
    (...) int64
        In [0, size).
    """
    i = np.asarray(index, dtype=np.int64)
    if mode == REPEAT:
        return np.mod(i, size)
    if mode == CLAMP_TO_EDGE:
        return np.clip(i, 0, size - 1)
    if mode == MIRRORED_REPEAT:
        a = np.mod(i, 2 * size) - size
        return (size - 1) - np.where(a >= 0, a, -(1 + a))
    raise PrtarError(f"wrap mode {mode!r} is not a glTF wrap mode")


def sample_texture(
    texture: np.ndarray, uv: np.ndarray, sampler: Sampler | None = None
) -> np.ndarray:
    """Texture lookup at texture coordinates ``uv`` through a glTF ``sampler`` (None: REPEAT,
    bilinear), as OpenGL defines it (module docstring).

    Continuous texel coordinates are x = u·w (column), y = v·h (row). Bilinear (GL_LINEAR):
    the four texels ⌊x − ½⌋, ⌊x − ½⌋ + 1 (and the same in y), each wrapped by
    :func:`wrap_texels`, weighted by the fractions of x − ½, y − ½ — so with REPEAT u = 0
    blends the last and first columns, with CLAMP_TO_EDGE it is the first column alone.
    Nearest (GL_NEAREST): the texel ⌊x⌋, ⌊y⌋, wrapped.

    Parameters
    ----------
    texture : (h, w, c) float
        Already linear (see :func:`as_float_texture`).
    uv : (n, 2) float
        glTF convention (v down from the top row), any real values.
    sampler : Sampler, optional
        Wrap modes and filter (None: REPEAT, bilinear).

    Returns
    -------
    (n, c) float
    """
    sampler = Sampler() if sampler is None else sampler
    tex = np.asarray(texture)
    if tex.ndim == 2:
        tex = tex[..., None]
    uv = np.asarray(uv, dtype=float)
    if uv.ndim != 2 or uv.shape[1] != 2:
        raise ValueError(f"uv must be (n, 2), got {uv.shape}")
    h, w = tex.shape[:2]
    x = uv[:, 0] * w
    y = uv[:, 1] * h
    if sampler.nearest:
        j = wrap_texels(np.floor(x), w, sampler.wrap_s)
        i = wrap_texels(np.floor(y), h, sampler.wrap_t)
        return tex[i, j]
    x0 = np.floor(x - 0.5)
    y0 = np.floor(y - 0.5)
    fx = (x - 0.5 - x0)[:, None]
    fy = (y - 0.5 - y0)[:, None]
    j0 = wrap_texels(x0, w, sampler.wrap_s)
    j1 = wrap_texels(x0 + 1, w, sampler.wrap_s)
    i0 = wrap_texels(y0, h, sampler.wrap_t)
    i1 = wrap_texels(y0 + 1, h, sampler.wrap_t)
    top = tex[i0, j0] * (1.0 - fx) + tex[i0, j1] * fx
    bottom = tex[i1, j0] * (1.0 - fx) + tex[i1, j1] * fx
    return top * (1.0 - fy) + bottom * fy


def luminance(rgb: np.ndarray) -> np.ndarray:
    """Rec. 709 luminance of linear RGB; a single channel passes through.

    Parameters
    ----------
    rgb : (..., 1) or (..., c ≥ 3) float
        Linear values (channels after the third are ignored).

    Returns
    -------
    (...) float
    """
    rgb = np.asarray(rgb, dtype=float)
    if rgb.shape[-1] == 1:
        return rgb[..., 0]
    if rgb.shape[-1] >= 3:
        return rgb[..., :3] @ LUMINANCE_WEIGHTS
    raise ValueError(f"need 1 or ≥ 3 channels, got {rgb.shape}")


def corner_tangents(
    vertices: np.ndarray,
    faces: np.ndarray,
    normals: np.ndarray,
    uvs: np.ndarray,
    tangents: np.ndarray | None = None,
) -> np.ndarray:
    """Tangents (with handedness) at every face corner, glTF 2.0's convention: the file's
    ``TANGENT`` when it has one, else MikkTSpace (Mikkelsen 2008, through ``pymikktspace``),
    which glTF names for files without.

    Corners, not vertices: MikkTSpace may give one vertex different tangents in different
    faces (a mirrored uv seam); :func:`split_corners` turns them into per-vertex attributes
    for a GPU.

    MikkTSpace is run on the unindexed corners (its own welding decides which corners share a
    tangent, as the reference implementation requires) with texture coordinates v up
    (t = 1 − v), the frame it and Blender's glTF exporter use: its bitangent ∂p/∂t is then
    ∂p/∂(−v), the image-up direction glTF's normal maps encode as +Y.

    Parameters
    ----------
    vertices : (n, 3) float
        Mesh vertices.
    faces : (f, 3) int
        Triangles.
    normals : (n, 3) float
        Unit vertex normals.
    uvs : (n, 2) float
        Texture coordinates, glTF convention (v down).
    tangents : (n, 4) float, optional
        The file's TANGENT.

    Returns
    -------
    (f, 3, 4) float
        xyz the unit tangent along +u, w = ±1 so that ``bitangent = w · cross(normal,
        tangent)`` points along −v (up in the image), glTF's tangent-space +Y.
    """
    f = np.asarray(faces, dtype=np.int64)
    if tangents is not None:
        return np.asarray(tangents, dtype=float)[f]

    try:
        import mikktspace
    except ImportError:
        raise PrtarError(
            "a normal map without the file's TANGENT needs MikkTSpace tangents: "
            "CYTHON_FORCE_REGEN=1 pip install --build-constraint lock/build-constraints.txt "
            "'prtar[normalmaps]' "
            "(or `make`)"
        ) from None

    corners = f.reshape(-1)
    position = np.ascontiguousarray(np.asarray(vertices, float)[corners], np.float32).ravel()
    normal = np.ascontiguousarray(np.asarray(normals, float)[corners], np.float32).ravel()
    uv = np.asarray(uvs, dtype=float)[corners] * [1.0, -1.0] + [0.0, 1.0]
    uv = np.ascontiguousarray(uv, np.float32).ravel()
    out = mikktspace.gen_default(array.array("i", range(len(corners))), position, normal, uv)
    if out is None:  # pragma: no cover - MikkTSpace fails only on allocation failure
        raise PrtarError("MikkTSpace could not compute tangents for this mesh")
    result = np.frombuffer(out, dtype=np.float32).reshape(len(f), 3, 4).astype(float)
    result[..., 3] = np.where(result[..., 3] < 0, -1.0, 1.0)
    return result


def split_corners(
    faces: np.ndarray, corner_values: np.ndarray, decimals: int = 6
) -> tuple[np.ndarray, np.ndarray, np.ndarray]:
    """Per-corner values as per-vertex attributes: a vertex whose corners disagree (to
    ``decimals``) is split into one vertex per distinct value.

    Parameters
    ----------
    faces : (f, 3) int
        Triangles.
    corner_values : (f, 3, c) float
        A value per face corner (e.g. :func:`corner_tangents`).
    decimals : int
        Rounding before values are compared.

    Returns
    -------
    source : (m,) int64
        The original vertex of each new vertex (m ≥ the vertices used).
    values : (m, c) float
        Each new vertex's value.
    faces : (f, 3) int64
        The triangles, indexing the new vertices.
    """
    f = np.asarray(faces, dtype=np.int64)
    values = np.asarray(corner_values, dtype=float).reshape(f.size, -1)
    key = np.column_stack([f.reshape(-1, 1).astype(float), np.round(values, decimals)])
    _, first, inverse = np.unique(key, axis=0, return_index=True, return_inverse=True)
    return f.reshape(-1)[first], values[first], inverse.reshape(f.shape)


def perturb_normals(
    normals: np.ndarray, tangents: np.ndarray, normal_texels: np.ndarray, scale: float = 1.0
) -> np.ndarray:
    """Shading normals from a tangent-space normal map (glTF ``normalTexture``).

    The result is normalize(t·x + b·y + n·z) with (x, y, z) = (2c − 1)·(s, s, 1),
    b = w · cross(n, t), t first re-orthogonalised against n.

    Parameters
    ----------
    normals : (n, 3) float
        Unit geometric normals.
    tangents : (n, 4) float
        xyz and handedness w, as from :func:`corner_tangents` (glTF's TANGENT convention).
    normal_texels : (n, 3) float
        c, the *linear* sampled normal-map values in [0, 1].
    scale : float
        s, glTF ``normalTexture.scale`` (multiplies the tangent-space x and y).

    Returns
    -------
    (n, 3) float
        Unit shading normals.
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
