"""Materials: the contract of ``docs/architecture.md`` over the lobe kernels in ``lobes``.

Every material is ρ(o, i) = a/π + ρ_spec(o, i) with a the diffuse albedo (a white furnace
returns a) and the specular part given twice: as warped SG lobes over incident directions
(``specular_lobes``, for the PRT renderers) and analytically (``brdf``, for the ground truth).

    diffuse_albedo(uv (n, 2) | None, count) -> (n, 3)
    specular_lobes(normals (n, 3), views (n, 3), uv) -> axes (n, k, 3), sharpness (n, k),
                                                        amplitude (n, k, 3)
    brdf(normals, views, incident (n, m, 3), uv) -> (n, m, 3)   (diffuse a/π included)

Lobe amplitudes include ks and M_o at the lobe axis, but neither the cosine nor visibility.
Where n·o ≤ 0 (the view behind the shading normal) the specular part is zero, in both forms.
Anisotropic models take keyword ``tangents=(n, 3 | 4)``; without them the tangent is
horizontal (see ``lobes.tangent_frame``). ``views`` point from the surface to the eye.

For the GL renderer each class gives ``gpu_uniforms()`` (plain floats / tuples / small arrays),
``gpu_textures()`` (linear float32 ``(h, w, c)``, uv as in ``texture``) and ``gpu_samplers()``
(each texture's glTF wrap modes and filter, ``texture.Sampler``: the numpy lookups use the
same); the formulas the shader must mirror are in each class's docstring.
"""

from __future__ import annotations

import numpy as np

from prtar.errors import PrtarError
from prtar.materials import lobes
from prtar.materials.texture import (
    Sampler,
    as_float_texture,
    luminance,
    perturb_normals,
    sample_texture,
)


def _rgb(value, name: str) -> np.ndarray:
    """A scalar or 3-vector colour as (3,) float; PrtarError otherwise."""
    try:
        v = np.asarray(value, dtype=float).ravel()
    except (TypeError, ValueError):
        raise PrtarError(f"{name} must be a number or three numbers, got {value!r}") from None
    if v.size == 1:
        v = np.repeat(v, 3)
    if v.size != 3 or not np.all(np.isfinite(v)) or np.any(v < 0):
        raise PrtarError(f"{name} must be one or three non-negative numbers, got {value!r}")
    return v


def _positive(value, name: str) -> float:
    try:
        v = float(value)
    except (TypeError, ValueError):
        raise PrtarError(f"{name} must be a number, got {value!r}") from None
    if not np.isfinite(v) or v <= 0:
        raise PrtarError(f"{name} must be positive, got {value!r}")
    return v


def _unit_interval(value, name: str) -> float:
    try:
        v = float(value)
    except (TypeError, ValueError):
        raise PrtarError(f"{name} must be a number, got {value!r}") from None
    if not 0.0 <= v <= 1.0:
        raise PrtarError(f"{name} must be in [0, 1], got {value!r}")
    return v


def _check_normals_views(normals, views):
    n = lobes.check_directions("normals", normals)
    o = lobes.check_directions("views", views)
    if n.shape != o.shape:
        raise ValueError(f"normals {n.shape} and views {o.shape} must match")
    return n, o


def _need_uv(uv, count: int | None, what: str) -> np.ndarray:
    if uv is None:
        raise PrtarError(
            f"{what} needs texture coordinates and the mesh has none "
            "(make some with prtar.materials.uv)"
        )
    uv = np.asarray(uv, dtype=float)
    if uv.ndim != 2 or uv.shape[1] != 2 or (count is not None and len(uv) != count):
        raise ValueError(f"uv must be ({count}, 2), got {uv.shape}")
    return uv


def _front(normals: np.ndarray, views: np.ndarray) -> np.ndarray:
    """1 where the view is in front of the surface (n·o > 0), else 0: (n,).

    A view behind the shading normal (silhouettes of smooth-shaded meshes) has no specular
    reflection; without this, M_o's 1/(n·o) terms would make huge lobes there. GLSL: multiply
    the specular lobes by step(0, n·o) with n·o > 0 strict.
    """
    return (np.sum(normals * views, axis=-1) > 0.0).astype(float)


class Material:
    """Base class: the contract. Subclasses define ``_albedo`` and ``_lobes``/``_specular``."""

    #: Lobes per point returned by ``specular_lobes``.
    lobe_count: int = 1
    #: Model name as in ``from_spec``.
    model: str = ""
    #: texture name (as in ``gpu_textures``) → its :class:`~prtar.materials.texture.Sampler`;
    #: a texture not named here repeats (glTF's default)
    samplers: dict = {}

    @property
    def needs_uv(self) -> bool:
        """Whether lookups need texture coordinates (a mesh without them: ``uv.ensure_uv``)."""
        return bool(self.gpu_textures())

    def diffuse_albedo(self, uv: np.ndarray | None, count: int) -> np.ndarray:
        """Diffuse albedo a per point.

        Parameters
        ----------
        uv : (count, 2) float, optional
            Texture coordinates (needed by textured materials).
        count : int
            Number of points.

        Returns
        -------
        (count, 3) float
        """
        return np.broadcast_to(self._albedo(uv, count), (count, 3)).astype(float)

    def emission(self, uv: np.ndarray | None, count: int) -> np.ndarray:
        """Emitted radiance per point (glTF emissive), added to the reflected light.

        Parameters
        ----------
        uv : (count, 2) float, optional
            Texture coordinates.
        count : int
            Number of points.

        Returns
        -------
        (count, 3) float
            Zeros for materials that do not emit.
        """
        return np.zeros((count, 3))

    def specular_lobes(self, normals, views, uv=None, *, tangents=None):
        """Warped specular SG lobes over incident directions (see module docstring).

        Parameters
        ----------
        normals : (n, 3) float
            Unit shading normals.
        views : (n, 3) float
            Unit directions from the surface to the eye.
        uv : (n, 2) float, optional
            Texture coordinates.
        tangents : (n, 3) or (n, 4) float, optional
            For anisotropic models (``lobes.tangent_frame``).

        Returns
        -------
        axes : (n, k, 3) float
        sharpness : (n, k) float
        amplitude : (n, k, 3) float
            ks and M_o at the lobe axis included; zero where n·o ≤ 0.
        """
        n, o = _check_normals_views(normals, views)
        axes, sharp, amp = self._lobes(n, o, uv, tangents)
        amp = np.asarray(amp, dtype=float)
        if amp.ndim == 2:
            amp = amp[..., None]
        amp = np.broadcast_to(amp, (*sharp.shape, 3)) * _front(n, o)[:, None, None]
        return axes, sharp, amp

    def specular_brdf(self, normals, views, incident, uv=None, *, tangents=None):
        """The analytic specular part alone.

        Parameters
        ----------
        normals, views, uv, tangents
            As for :meth:`specular_lobes`.
        incident : (n, m, 3) float
            Unit incident directions per point.

        Returns
        -------
        (n, m, 3) float
        """
        n, o = _check_normals_views(normals, views)
        i = lobes.check_directions("incident", incident, ndim=3)
        s = np.asarray(self._specular(n, o, i, uv, tangents), dtype=float)
        s = s[..., None] * np.ones(3) if s.ndim == 2 else s
        return s * _front(n, o)[:, None, None]

    def brdf(self, normals, views, incident, uv=None, *, tangents=None):
        """The analytic BRDF a/π + ρ_spec, 0 where n·i ≤ 0.

        Parameters
        ----------
        normals, views, uv, tangents
            As for :meth:`specular_lobes`.
        incident : (n, m, 3) float
            Unit incident directions per point.

        Returns
        -------
        (n, m, 3) float
        """
        spec = self.specular_brdf(normals, views, incident, uv, tangents=tangents)
        up = np.sum(np.asarray(incident) * np.asarray(normals)[:, None, :], axis=-1) > 0
        diffuse = self.diffuse_albedo(uv, len(normals))[:, None, :] / np.pi
        return spec + np.where(up[..., None], diffuse, 0.0)

    def shading_normals(self, normals, tangents=None, uv=None) -> np.ndarray:
        """Normals after normal mapping; the geometric normals where the material has none.

        Parameters
        ----------
        normals : (n, 3) float
            Geometric (interpolated) normals.
        tangents : (n, 4) float, optional
            glTF tangents with handedness, for a normal map.
        uv : (n, 2) float, optional
            Texture coordinates, for a normal map.

        Returns
        -------
        (n, 3) float
        """
        return np.asarray(normals, dtype=float)

    def gpu_uniforms(self) -> dict:
        """The shader's uniforms (formulas in each class's docstring).

        Returns
        -------
        dict
            Name → float, tuple or small array; ``model`` names the shading branch.
        """
        return {"model": self.model}

    def gpu_textures(self) -> dict:
        """The shader's textures.

        Returns
        -------
        dict
            Name → linear float32 (h, w, c) array (uv as in ``texture``).
        """
        return {}

    def sampler(self, name: str) -> Sampler:
        """The sampler of a texture: wrap modes and filter.

        Parameters
        ----------
        name : str
            A ``gpu_textures`` key.

        Returns
        -------
        Sampler
            REPEAT and bilinear where none was given.
        """
        return self.samplers.get(name, Sampler())

    def gpu_samplers(self) -> dict:
        """The sampler of each of ``gpu_textures()``.

        Returns
        -------
        dict
            Name → ``texture.Sampler``.
        """
        return {name: self.sampler(name) for name in self.gpu_textures()}

    def _sample(self, name: str, texture: np.ndarray, uv: np.ndarray) -> np.ndarray:
        """``texture.sample_texture`` of texture ``name`` through its own sampler."""
        return sample_texture(texture, uv, self.sampler(name))


def _samplers(samplers: dict | None, names) -> dict:
    """``{name: Sampler}`` from ``{name: Sampler | glTF sampler dict}``; PrtarError for a name
    that is none of the material's textures ``names``."""
    out = {}
    for name, value in (samplers or {}).items():
        if name not in names:
            raise PrtarError(f"no texture {name!r} to sample (textures: {', '.join(names)})")
        out[name] = Sampler.from_gltf(value)
    return out


class BlinnPhong(Material):
    """Blinn-Phong: a = kd, ρs = ks (n+2)/(8π) exp(−n(1 − h·n)) (eqs. 18–19).

    ``normalization="thesis"`` uses eq. 18's (n+2)/(2π) instead (4× brighter; see ``lobes``).
    One lobe: axis 2(o·n)n − o, sharpness n/(4|n·o|), amplitude ks·M_o.
    GPU: uniforms kd, ks (vec3), exponent, norm_factor (M_o).

    Parameters
    ----------
    kd, ks : float or (3,) float
        Diffuse albedo and specular scale, grey or RGB.
    exponent : float
        The Blinn-Phong exponent n > 0.
    normalization : {"energy", "thesis"}
    """

    model = "blinn-phong"

    def __init__(self, kd=0.6, ks=0.3, exponent=200.0, normalization: str = "energy"):
        self.kd = _rgb(kd, "kd")
        self.ks = _rgb(ks, "ks")
        self.exponent = _positive(exponent, "exponent")
        lobes.blinn_phong_normalization(1.0, normalization)  # validates the name
        self.normalization = normalization

    def _albedo(self, uv, count):
        return self.kd

    def _lobes(self, n, o, uv, tangents):
        axes, sharp, mo = lobes.blinn_phong_lobes(n, o, self.exponent, self.normalization)
        return axes, sharp, mo[..., None] * self.ks

    def _specular(self, n, o, i, uv, tangents):
        s = lobes.blinn_phong_specular(n, o, i, self.exponent, self.normalization)
        return s[..., None] * self.ks

    def gpu_uniforms(self) -> dict:
        norm = float(lobes.blinn_phong_normalization(self.exponent, self.normalization))
        return {
            "model": self.model,
            "kd": tuple(self.kd),
            "ks": tuple(self.ks),
            "exponent": self.exponent,
            "norm_factor": norm,
        }


class BlinnPhongSVBRDF(Material):
    """The thesis's SVBRDF (§4.3): a greyscale texture drives the Blinn-Phong exponent.

    exponent n(uv) = n_min · (n_max / n_min)^lum, lum ∈ [0, 1] the Rec. 709 luminance of the
    *linear* (not sRGB-decoded) exponent-map texels, bilinearly filtered; so black = n_min
    (rough), white = n_max (sharp), log-uniform between. kd(uv), ks(uv) from sRGB colour maps
    (decoded before filtering) times the constant kd, ks; a map left out counts as white.
    Then exactly :class:`BlinnPhong` per point. GPU: uniforms kd, ks, n_min, n_max,
    normalization ("energy": M_o = (n+2)/(8π); "thesis": (n+2)/(2π)); textures exponent_map
    (1 channel linear), kd_map, ks_map (3 channels linear; absent = white). ``samplers``:
    texture name (``exponent_map``, ``kd_map``, ``ks_map``) → ``texture.Sampler`` or glTF
    sampler dict (absent: REPEAT, bilinear).

    Parameters
    ----------
    exponent_map : (h, w) or (h, w, c) array
        The greyscale exponent texture (linear).
    kd, ks : float or (3,) float
        Constant factors of the colour maps.
    kd_map, ks_map : (h, w) or (h, w, c) array, optional
        sRGB colour maps (absent: white).
    n_min, n_max : float
        The exponent at black and at white.
    normalization : {"energy", "thesis"}
    samplers : dict, optional
        Texture name → ``texture.Sampler`` or glTF sampler dict.
    """

    model = "svbrdf"

    def __init__(
        self,
        exponent_map: np.ndarray,
        kd=0.6,
        ks=0.3,
        kd_map: np.ndarray | None = None,
        ks_map: np.ndarray | None = None,
        n_min: float = 5.0,
        n_max: float = 1000.0,
        normalization: str = "energy",
        samplers: dict | None = None,
    ):
        self.samplers = _samplers(samplers, ("exponent_map", "kd_map", "ks_map"))
        self.exponent_map = luminance(as_float_texture(exponent_map, srgb=False))[..., None]
        self.kd = _rgb(kd, "kd")
        self.ks = _rgb(ks, "ks")
        self.kd_map = None if kd_map is None else as_float_texture(kd_map, srgb=True)[..., :3]
        self.ks_map = None if ks_map is None else as_float_texture(ks_map, srgb=True)[..., :3]
        self.n_min = _positive(n_min, "n_min")
        self.n_max = _positive(n_max, "n_max")
        if self.n_max < self.n_min:
            raise PrtarError(f"n_max ({n_max}) must be ≥ n_min ({n_min})")
        lobes.blinn_phong_normalization(1.0, normalization)
        self.normalization = normalization

    def exponent(self, uv) -> np.ndarray:
        """Per-point exponent n.

        Parameters
        ----------
        uv : (n, 2) float
            Texture coordinates.

        Returns
        -------
        (n,) float
        """
        lum = np.clip(self._sample("exponent_map", self.exponent_map, uv)[:, 0], 0.0, 1.0)
        return self.n_min * (self.n_max / self.n_min) ** lum

    def _colour(self, const, name, uv):
        tex = getattr(self, name)
        return const if tex is None else self._sample(name, tex, uv) * const

    def _albedo(self, uv, count):
        if self.kd_map is None:
            return self.kd
        return self._colour(self.kd, "kd_map", _need_uv(uv, count, "the kd map"))

    def _lobes(self, n, o, uv, tangents):
        uv = _need_uv(uv, len(n), "the exponent map")
        axes, sharp, mo = lobes.blinn_phong_lobes(n, o, self.exponent(uv), self.normalization)
        ks = np.broadcast_to(self._colour(self.ks, "ks_map", uv), (len(n), 3))
        return axes, sharp, mo[..., None] * ks[:, None, :]

    def _specular(self, n, o, i, uv, tangents):
        uv = _need_uv(uv, len(n), "the exponent map")
        s = lobes.blinn_phong_specular(n, o, i, self.exponent(uv), self.normalization)
        ks = np.broadcast_to(self._colour(self.ks, "ks_map", uv), (len(n), 3))
        return s[..., None] * ks[:, None, :]

    def gpu_uniforms(self) -> dict:
        return {
            "model": self.model,
            "kd": tuple(self.kd),
            "ks": tuple(self.ks),
            "n_min": self.n_min,
            "n_max": self.n_max,
            "normalization": self.normalization,
        }

    def gpu_textures(self) -> dict:
        out = {"exponent_map": self.exponent_map.astype(np.float32)}
        for name, tex in (("kd_map", self.kd_map), ("ks_map", self.ks_map)):
            if tex is not None:
                out[name] = tex.astype(np.float32)
        return out


class CookTorrance(Material):
    """Cook-Torrance (eqs. 6–8) with the Gaussian NDF, Schlick Fresnel and V-cavity shadowing.

    D ≈ G(h; n, 2/m², c); M_o = F(o·h) S / (4 (n·i)(n·o)) with c = 1/∫G(h·n)dω_h ("energy",
    default) or M_o = F S / (π (n·i)(n·o)), c = 1 ("thesis", eq. 7). One lobe; F and S at the
    lobe axis (h = n, i = 2(o·n)n − o). ks multiplies the specular term (default 1).
    GPU: kd, ks, f0 (vec3), m, ndf_scale (c), denominator (4 or π).

    Parameters
    ----------
    kd : float or (3,) float
        Diffuse albedo.
    m : float
        Roughness.
    f0 : float or (3,) float
        Reflectance at normal incidence.
    ks : float or (3,) float
        Scale of the specular term.
    normalization : {"energy", "thesis"}
    """

    model = "cook-torrance"

    def __init__(self, kd=0.5, m=0.2, f0=0.04, ks=1.0, normalization: str = "energy"):
        self.kd = _rgb(kd, "kd")
        self.ks = _rgb(ks, "ks")
        self.f0 = _rgb(f0, "f0")
        self.m = _positive(m, "m")
        lobes.cook_torrance_ndf_scale(self.m, normalization)  # checks the name
        self.normalization = normalization

    def _albedo(self, uv, count):
        return self.kd

    def _lobes(self, n, o, uv, tangents):
        axes, sharp, amp = lobes.cook_torrance_lobes(n, o, self.m, self.f0, self.normalization)
        return axes, sharp, amp * self.ks

    def _specular(self, n, o, i, uv, tangents):
        return self.ks * lobes.cook_torrance_specular(n, o, i, self.m, self.f0, self.normalization)

    def gpu_uniforms(self) -> dict:
        return {
            "model": self.model,
            "kd": tuple(self.kd),
            "ks": tuple(self.ks),
            "f0": tuple(self.f0),
            "m": self.m,
            "ndf_scale": float(lobes.cook_torrance_ndf_scale(self.m, self.normalization)),
            "denominator": lobes.cook_torrance_denominator(self.normalization),
        }


class MetallicRoughness(Material):
    """glTF 2.0 metallic-roughness: GGX with Smith (height-correlated) and Schlick Fresnel.

    Per point: base = baseColorFactor.rgb × sRGB-decoded baseColorTexture; metallic =
    metallicFactor × texture B; roughness = roughnessFactor × texture G (linear texture);
    F0 = mix(0.04, base, metallic); albedo a = base (1 − metallic) (no (1 − F) diffuse weight).
    Specular = D_GGX(α = r²) F(o·h) V_Smith with r clamped to [0.1, 1]; lobes: the GGX NDF as a
    ``lobe_count``-SG mixture from ``lobes.ggx_table`` (lookup: ``lobes.ggx_ndf_lobes``),
    warped, times F(o·n) · V(n·p_W, n·o, α) at each axis.
    Normal map: :meth:`shading_normals` (needs tangents, e.g. ``texture.vertex_tangents``).
    ``samplers``: texture name (``base_color``, ``metallic_roughness``, ``normal``,
    ``emissive``) → ``texture.Sampler`` or glTF sampler dict (absent: REPEAT, bilinear).
    GPU: uniforms base_color (vec4), metallic, roughness, normal_scale, lobe_count and the
    table (ggx_roughness (N,), ggx_scaled_sharpness (N, k), ggx_scaled_amplitude (N, k));
    textures base_color (linear RGBA), metallic_roughness (linear RGB), normal (linear RGB).

    Parameters
    ----------
    base_color : (4,) float
        glTF baseColorFactor (RGBA).
    metallic, roughness : float
        metallicFactor and roughnessFactor.
    base_color_texture, metallic_roughness_texture, normal_texture : (h, w, c) array, optional
        glTF's textures.
    normal_scale : float
        The normal map's scale.
    lobe_count : int
        SG lobes of the GGX NDF.
    emissive_factor : (3,) float
        glTF emissiveFactor.
    emissive_texture : (h, w, c) array, optional
        sRGB emissive texture.
    samplers : dict, optional
        Texture name → ``texture.Sampler`` or glTF sampler dict.
    """

    model = "ggx"

    def __init__(
        self,
        base_color=(0.8, 0.8, 0.8, 1.0),
        metallic: float = 0.0,
        roughness: float = 0.5,
        base_color_texture: np.ndarray | None = None,
        metallic_roughness_texture: np.ndarray | None = None,
        normal_texture: np.ndarray | None = None,
        normal_scale: float = 1.0,
        lobe_count: int = 2,
        emissive_factor=(0.0, 0.0, 0.0),
        emissive_texture: np.ndarray | None = None,
        samplers: dict | None = None,
    ):
        self.samplers = _samplers(
            samplers, ("base_color", "metallic_roughness", "normal", "emissive")
        )
        bc = np.asarray(base_color, dtype=float).ravel()
        if bc.size == 3:
            bc = np.append(bc, 1.0)
        if bc.size == 1:
            bc = np.array([bc[0], bc[0], bc[0], 1.0])
        if bc.size != 4 or np.any(bc < 0):
            raise PrtarError(
                f"base colour must be 1, 3 or 4 non-negative numbers, got {base_color!r}"
            )
        self.base_color = bc
        self.metallic = _unit_interval(metallic, "metallic")
        self.roughness = _unit_interval(roughness, "roughness")
        self.base_color_texture = (
            None
            if base_color_texture is None
            else _rgba(as_float_texture(base_color_texture, True))
        )
        self.metallic_roughness_texture = (
            None
            if metallic_roughness_texture is None
            else _rgba(as_float_texture(metallic_roughness_texture, False))[..., :3]
        )
        self.normal_texture = (
            None
            if normal_texture is None
            else _rgba(as_float_texture(normal_texture, False))[..., :3]
        )
        self.normal_scale = float(normal_scale)
        self.emissive_factor = _rgb(emissive_factor, "emissive factor")
        self.emissive_texture = (
            None
            if emissive_texture is None or not np.any(self.emissive_factor > 0)
            else _rgba(as_float_texture(emissive_texture, True))[..., :3]
        )
        lobes.ggx_table(lobe_count)  # validates and warms the table
        self.lobe_count = lobe_count

    def parameters(self, uv, count: int) -> tuple[np.ndarray, np.ndarray, np.ndarray]:
        """Per-point glTF parameters, textures applied.

        Parameters
        ----------
        uv : (count, 2) float, optional
            Texture coordinates (needed with textures).
        count : int
            Number of points.

        Returns
        -------
        base : (count, 3) float
            Linear base colour.
        metallic : (count,) float
        roughness : (count,) float
        """
        base = np.broadcast_to(self.base_color[:3], (count, 3))
        metal = np.full(count, self.metallic)
        rough = np.full(count, self.roughness)
        if self.base_color_texture is not None:
            uv = _need_uv(uv, count, "baseColorTexture")
            base = base * self._sample("base_color", self.base_color_texture, uv)[:, :3]
        if self.metallic_roughness_texture is not None:
            uv = _need_uv(uv, count, "metallicRoughnessTexture")
            mr = self._sample("metallic_roughness", self.metallic_roughness_texture, uv)
            metal = metal * mr[:, 2]
            rough = rough * mr[:, 1]
        return base, metal, rough

    def _f0(self, base, metal):
        return lobes.DIELECTRIC_F0 * (1.0 - metal[:, None]) + base * metal[:, None]

    def _albedo(self, uv, count):
        base, metal, _ = self.parameters(uv, count)
        return base * (1.0 - metal[:, None])

    def _lobes(self, n, o, uv, tangents):
        base, metal, rough = self.parameters(uv, len(n))
        return lobes.ggx_lobes(n, o, rough, self._f0(base, metal), self.lobe_count)

    def _specular(self, n, o, i, uv, tangents):
        base, metal, rough = self.parameters(uv, len(n))
        return lobes.ggx_specular(n, o, i, rough, self._f0(base, metal))

    def emission(self, uv, count: int) -> np.ndarray:
        """emissiveFactor × the sRGB-decoded emissiveTexture (glTF 2.0).

        Parameters
        ----------
        uv : (count, 2) float, optional
            Texture coordinates (needed with a texture).
        count : int
            Number of points.

        Returns
        -------
        (count, 3) float
        """
        out = np.broadcast_to(self.emissive_factor, (count, 3)).astype(float)
        if self.emissive_texture is not None:
            uv = _need_uv(uv, count, "emissiveTexture")
            texels = self._sample("emissive", self.emissive_texture, uv)
            out = out * texels[:, :3]
        return out

    def shading_normals(self, normals, tangents=None, uv=None) -> np.ndarray:
        """Normal-mapped normals (glTF tangent space).

        Parameters
        ----------
        normals : (n, 3) float
            Geometric (interpolated) normals.
        tangents : (n, 4) float
            glTF tangents with handedness (needed with a normal map).
        uv : (n, 2) float
            Texture coordinates (needed with a normal map).

        Returns
        -------
        (n, 3) float
        """
        if self.normal_texture is None:
            return np.asarray(normals, dtype=float)
        if tangents is None:
            raise PrtarError("the normal map needs tangents (see prtar.materials.texture)")
        uv = _need_uv(uv, len(normals), "normalTexture")
        texels = self._sample("normal", self.normal_texture, uv)
        return perturb_normals(normals, tangents, texels, self.normal_scale)

    def gpu_uniforms(self) -> dict:
        rough, s, a = lobes.ggx_table(self.lobe_count)
        return {
            "model": self.model,
            "base_color": tuple(self.base_color),
            "metallic": self.metallic,
            "roughness": self.roughness,
            "normal_scale": self.normal_scale,
            "emissive_factor": tuple(self.emissive_factor),
            "dielectric_f0": lobes.DIELECTRIC_F0,
            "lobe_count": self.lobe_count,
            "ggx_roughness": rough.astype(np.float32),
            "ggx_scaled_sharpness": s.astype(np.float32),
            "ggx_scaled_amplitude": a.astype(np.float32),
        }

    def gpu_textures(self) -> dict:
        out = {}
        for name, tex in (
            ("base_color", self.base_color_texture),
            ("metallic_roughness", self.metallic_roughness_texture),
            ("normal", self.normal_texture),
            ("emissive", self.emissive_texture),
        ):
            if tex is not None:
                out[name] = tex.astype(np.float32)
        return out


def _rgba(tex: np.ndarray) -> np.ndarray:
    """(h, w, c) → (h, w, 4): grey replicated, alpha 1 where missing."""
    c = tex.shape[-1]
    if c == 1:
        tex = np.repeat(tex, 3, axis=-1)
    elif c == 2:  # grey + alpha
        tex = np.concatenate([np.repeat(tex[..., :1], 3, -1), tex[..., 1:]], -1)
    if tex.shape[-1] == 3:
        tex = np.concatenate([tex, np.ones_like(tex[..., :1])], -1)
    return tex


class _Anisotropic(Material):
    """Shared part of Ward and Ashikhmin-Shirley: one SG fit per material (local frame)."""

    def _fit(self, ndf, width_x, width_y, max_pairs):
        axes, sharp, amp, err = lobes.fit_anisotropic_ndf(ndf, width_x, width_y, max_pairs)
        self.local_lobes = (axes, sharp, amp)
        self.ndf_fit_error = err
        self.lobe_count = len(sharp)

    def _albedo(self, uv, count):
        return self.kd

    def gpu_uniforms(self) -> dict:
        axes, sharp, amp = self.local_lobes
        return {
            "model": self.model,
            "kd": tuple(self.kd),
            "ks": tuple(self.ks),
            "local_axes": axes.astype(np.float32),
            "local_sharpness": sharp.astype(np.float32),
            "local_amplitude": amp.astype(np.float32),
            **self._params(),
        }


class Ward(_Anisotropic):
    """Ward (1992): ks · exp(−tan²θ_h (cos²φ/αx² + sin²φ/αy²)) / (4π αx αy √((n·i)(n·o))).

    The NDF part is fitted once by 2M+1 isotropic SGs along the wider tangent axis
    (``lobes.fit_anisotropic_ndf``); per point the local lobes are rotated into (t, b, n),
    warped, and multiplied by 1/(4π αx αy √((n·p_W)(n·o))). GPU: the local lobes.

    Parameters
    ----------
    kd, ks : float or (3,) float
        Diffuse albedo and specular scale.
    alpha_x, alpha_y : float
        Roughness along t and b.
    max_pairs : int
        The most lobe pairs of the NDF fit.
    """

    model = "ward"

    def __init__(self, kd=0.5, ks=0.3, alpha_x=0.3, alpha_y=0.1, max_pairs: int = 4):
        self.kd, self.ks = _rgb(kd, "kd"), _rgb(ks, "ks")
        self.alpha_x = _positive(alpha_x, "alpha_x")
        self.alpha_y = _positive(alpha_y, "alpha_y")
        ax, ay = self.alpha_x, self.alpha_y
        self._fit(lambda h: lobes.ward_ndf_local(h, ax, ay), ax, ay, max_pairs)

    def _params(self):
        return {"alpha_x": self.alpha_x, "alpha_y": self.alpha_y}

    def _lobes(self, n, o, uv, tangents):
        axes, sharp, amp = lobes.anisotropic_lobes(
            "ward", self.local_lobes, n, o, self._params(), tangents
        )
        return axes, sharp, amp * self.ks

    def _specular(self, n, o, i, uv, tangents):
        s = lobes.ward_specular(n, o, i, self.alpha_x, self.alpha_y, tangents)
        return s[..., None] * self.ks


class AshikhminShirley(_Anisotropic):
    """Ashikhmin-Shirley (2000) specular term with Schlick Fresnel (f0 = Rs), Lambertian kd.

    √((nu+1)(nv+1))/(8π) (n·h)^(nu cos²φ + nv sin²φ) F(h·i) / ((h·i) max(n·i, n·o)); the NDF
    part fitted like :class:`Ward` (widths √(2/nu), √(2/nv)). (The paper's coupled diffuse
    term is replaced by a/π with a = kd, as every material here.)

    Parameters
    ----------
    kd : float or (3,) float
        Diffuse albedo.
    nu, nv : float
        Exponents along t and b.
    f0 : float or (3,) float
        Rs, the reflectance at normal incidence.
    ks : float or (3,) float
        Scale of the specular term.
    max_pairs : int
        The most lobe pairs of the NDF fit.
    """

    model = "ashikhmin-shirley"

    def __init__(self, kd=0.5, nu=1000.0, nv=100.0, f0=0.05, ks=1.0, max_pairs: int = 4):
        self.kd, self.ks, self.f0 = _rgb(kd, "kd"), _rgb(ks, "ks"), _rgb(f0, "f0")
        self.nu = _positive(nu, "nu")
        self.nv = _positive(nv, "nv")
        nu_, nv_ = self.nu, self.nv
        self._fit(
            lambda h: lobes.ashikhmin_shirley_ndf_local(h, nu_, nv_),
            np.sqrt(2.0 / nu_),
            np.sqrt(2.0 / nv_),
            max_pairs,
        )

    def _params(self):
        return {"nu": self.nu, "nv": self.nv, "f0": self.f0}

    def _lobes(self, n, o, uv, tangents):
        axes, sharp, amp = lobes.anisotropic_lobes(
            "ashikhmin-shirley", self.local_lobes, n, o, self._params(), tangents
        )
        return axes, sharp, amp * self.ks

    def _specular(self, n, o, i, uv, tangents):
        return self.ks * lobes.ashikhmin_shirley_specular(
            n, o, i, self.nu, self.nv, self.f0, tangents
        )

    def gpu_uniforms(self) -> dict:
        out = super().gpu_uniforms()
        out["f0"] = tuple(self.f0)
        return out


class Lafortune(Material):
    """Lafortune et al. (1997): ks · Σ_j max(0, Cx o_x i_x + Cy o_y i_y + Cz o_z i_z)^n_j.

    Each cosine lobe is one SG over incident directions (``lobes.lafortune_lobes``: axis ŵ,
    sharpness n_j, amplitude |w|^n_j with w = (Cx o_x, Cy o_y, Cz o_z) in (t, b, n)); no warp.
    ``cosine_lobes`` : (L, 4) rows (Cx, Cy, Cz, n); the default is one Phong-like lobe
    (−1, −1, 1, 50) scaled to directional albedo ≈ 1 at normal incidence.
    GPU: kd, ks, lobes (L, 4).

    Parameters
    ----------
    kd, ks : float or (3,) float
        Diffuse albedo and specular scale.
    cosine_lobes : (L, 4) float, optional
        Rows (Cx, Cy, Cz, n > 0).
    """

    model = "lafortune"

    def __init__(self, kd=0.5, ks=0.3, cosine_lobes=None):
        self.kd, self.ks = _rgb(kd, "kd"), _rgb(ks, "ks")
        if cosine_lobes is None:
            e = 50.0
            c = ((e + 2.0) / (2.0 * np.pi)) ** (1.0 / e)  # ∫ cosⁿ α cos θ ≈ 2π/(n+2)
            cosine_lobes = [(-c, -c, c, e)]
        lob = np.atleast_2d(np.asarray(cosine_lobes, dtype=float))
        if lob.ndim != 2 or lob.shape[1] != 4 or np.any(lob[:, 3] <= 0):
            raise PrtarError(
                f"Lafortune lobes must be rows (Cx, Cy, Cz, n > 0), got {cosine_lobes!r}"
            )
        self.cosine_lobes = lob  # not `lobes`: that is the module of BRDF terms
        self.lobe_count = len(lob)

    def _albedo(self, uv, count):
        return self.kd

    def _lobes(self, n, o, uv, tangents):
        axes, sharp, amp = lobes.lafortune_lobes(n, o, self.cosine_lobes, tangents)
        return axes, sharp, amp[..., None] * self.ks

    def _specular(self, n, o, i, uv, tangents):
        return lobes.lafortune_specular(n, o, i, self.cosine_lobes, tangents)[..., None] * self.ks

    def gpu_uniforms(self) -> dict:
        return {
            "model": self.model,
            "kd": tuple(self.kd),
            "ks": tuple(self.ks),
            "lobes": self.cosine_lobes.astype(np.float32),
        }
