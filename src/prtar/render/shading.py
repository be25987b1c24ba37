"""THE DEFINITION of a shaded point (docs/method.md §5, thesis eqs. 11–17). ``prtar.render.gl``
mirrors these functions line by line; the numpy reference renderer is nothing but them, per pixel.

Notation: SG G(v; p, λ, μ) = μ exp(λ (v·p − 1)); the clamped cosine max(0, n·i) ≈
G(i; n, 2.133, 1.170) (``prtar.sg.COSINE_*``); ⊗ is the SG product (``prtar.sg.product``);
f_h(θ, λ) = ∫_H exp(λ (v·p − 1)) dv over the hemisphere whose boundary great circle lies at
signed angle θ from the lobe axis p (docs/method.md §3), used through the *visible fraction*
F(θ, λ) = f_h(θ, λ) / ∫_S² G(·; p, λ, 1) (the table ``prtar.sg.visibility`` ships to the GPU).

**SSDF lookup** V^d(p) = mean(p) + Σ_k c_k basis_k(p): the mean and the K basis cube maps
are sampled bilinearly with seam handling and the per-point coefficients c are dotted in
(sampling is linear, so this equals sampling the reconstructed SSDF). Seam handling is a
one-texel border per face (:func:`pad_cube`): border texel = the texel, on whichever face,
that contains the border texel's centre direction. Along an edge that is exactly what
``GL_TEXTURE_CUBE_MAP_SEAMLESS`` + ``GL_LINEAR`` fetches (the adjacent face's edge texel);
each of the 24 corner pads is the mean of the three texels around it (Mesa's seamless rule;
GL leaves corners implementation-defined, so a bit-faithful GPU port may instead upload the
padded faces as a 2-D array texture, layer = face, sampled at ((x + ½)/(R + 2),
(y + ½)/(R + 2)) with x, y from :func:`cube_lookup_coords`).

**Diffuse** (docs/method.md §5): for each light lobe L*_j, P_j = G(·; n, 2.133, 1.170) ⊗ L*_j =
(p_j, λ_j, μ_j); θ_j = V^d(p_j); R_d = Σ_j μ_j f_h(θ_j, λ_j) — the cosine-weighted,
visibility-masked irradiance. ``cosine="accurate"`` instead keeps the single-SG cosine only
for the *shadowing*: R_d = Σ_j E_j(n) · f_h(θ_j, λ_j) / f_h(θ⁰_j, λ_j), with E_j(n) the
accurate unoccluded irradiance of lobe j (``prtar.lighting.fit.lobe_irradiance``, i.e.
``prtar.sg.cosine``; the operator ``Light.irradiance`` uses) and θ⁰_j = asin(p_j·n) the
signed angle from p_j to the point's own horizon (what V^d would be with nothing but the
tangent plane closing the sphere). An unoccluded point then gets exactly E_j; the ratio
carries the occlusion. :data:`DEFAULT_COSINE` = "accurate", from the measurements in
``docs/accuracy.md`` (``## Renderer accuracy``: +3.5–5.5 dB on the diffuse term of the bunny
under every sample HDRI against the brute-force ground truth).

**Hybrid diffuse** (when the light carries ``residual_sh`` and the asset ``sh_transfer``):
the SG lobes L* do not hold all of the light; what they leave, R = L − L*, is smooth (the
lamps and the bright regions are in the lobes) and is shaded the low-frequency PRT way
(Sloan 2002): R_d += t · R_lm, with t the point's order-3 SH transfer vector
∫ V max(0, n·ω) Y dω (``prtar.visibility.transfer``, from ray-cast visibility, interpolated
like the SSDF coefficients) and R_lm the residual's SH coefficients
(``prtar.lighting.light.residual_sh``). With no lobes at all this *is* order-3 SH PRT, so it
can only add to the SG term what that method would get right. :data:`DEFAULT_HYBRID` = True.

**Specular**: for each warped BRDF lobe ρ*_k (``material.specular_lobes``: incident-domain
SGs with ks and M_o(p_W) folded in), Q_k = G(·; n, 2.133, 1.170) ⊗ ρ*_k = (q_k, λ_k, μ_k);
R_s = Σ_k μ_k · F(V^d(q_k), λ_k) · Γ_L(q'_k, λ_k) (``light.specular``): the fraction of the
lobe that is visible times the lobe's integral against the real environment, read at q'_k.

**Visible part** (:func:`lobe_visibility`): F(V^d, λ) Γ_L(q, λ) would assume the light
uniform across the lobe, and a specular lobe is narrow enough to be cut where the light
changes fastest — the floor's horizon under a low sun or a bright sky over a dark ground:
the part the cut leaves open is the bright part. So Γ_L is read at the axis q' of the
visible part instead: in the tangent plane at q the lobe is a Gaussian of spread σ = 1/√λ,
the boundary the SSDF model assumes is a straight line at signed distance θ = V^d(q) across
the SSDF's gradient g (the direction away from the occluder), and the part beyond it has its
mean at σ φ(θ/σ) / Φ(θ/σ) along g — a truncated normal's, with Φ(θ/σ) ≈ F(θ, λ), the table's
exact visible fraction. q' = normalize(q + tan(s) g) with that mean s (at most
VISIBLE_SHIFT_MAX), for lobes within VISIBLE_SHIFT_RANGE σ of the boundary (the gradient
once a point, shared by its lobes, by forward differences of the SSDF's leading components);
the sharpness stays. On the validation's metal it
halves the visibility's error (docs/accuracy.md, "Metals: where the error comes from").

**Specular anti-aliasing** (optional, ``normal_variance``): one shading sample stands for a
pixel if each BRDF lobe is widened by the spread of the normal over the pixel (geometric
specular AA: Kaplanyan et al. 2016, "Stable specular highlights"; Tokuyoshi & Kaplanyan
2019; Filament's ``specularAntiAliasingVariance``/``Threshold``). In SG form it is exact
algebra: averaging a half-vector lobe G(h; p, λ_D, μ) over normals spread as a normalised
SG-like Gaussian of per-axis variance σ² gives, for large λ, the lobe of sharpness
1/λ'_D = 1/λ_D + σ² and amplitude μ λ'_D/λ_D (the integral is kept). After the warp
(λ_W = λ_D / (4 |c|), c = o·p_D, and 2c² − 1 = o·p_W gives c from the warped axis alone) the
same reads 1/λ'_W = 1/λ_W + 4 |c| σ², applied to every material's incident-domain lobes
(:func:`widen_lobes`). The normal's spread comes from its screen-space derivatives (GLSL
``dFdx``/``dFdy`` of the normalised interpolated normal; the reference differentiates the
same interpolant on the hit triangle's plane across the 2 × 2 pixel quad, as GL does,
``reference.normal_derivatives``): σ² = min(SPECULAR_AA_VARIANCE ·
(|∂n/∂x|² + |∂n/∂y|²), SPECULAR_AA_THRESHOLD), derivatives per pixel (per sub-pixel step
in a supersampled reference). One Gaussian stands badly for a box of normals wider than the
lobe (a studio lamp's highlight smaller than a pixel on a toe or an ear's rim: the Gaussian's
peak is too high and its tails too long), so the specular term is taken at
SPECULAR_AA_TAPS normals n + a ∂n/∂x + b ∂n/∂y, the centres of the pixel's four quarters,
each lobe widened by its quarter's σ²/4, and averaged (:func:`specular_aa_taps`); the
taps share the centre lobes' SSDF value V^d (a lookup is most of a lobe's cost: four of
them doubled a frame on the fast path, for a fifth to a third of the taps' gain), and the
diffuse term stays at the centre (docs/accuracy.md, "Anti-aliasing", has the measurements).

**Colour** = a/π · R_d + R_s (a = diffuse albedo; a white furnace returns a exactly).
The normal n is the normalised interpolated vertex normal, then the material's normal map
(glTF tangent space, ``material.shading_normals``) where it has one; the SSDF stays the
vertices' (computed with their geometric tangent planes).

**Floor shadow ratio** (RGB) at a floor point: exact on the asset's direction grid, from the
receivers' ray-cast occlusion (``prtar.visibility.floor``): per light, each receiver's
ratio = ∫ L V ω_z / ∫ L ω_z over the upper hemisphere with L the light's own environment map
(not its SG fit), so separate lamps cast separate shadows and coloured light casts coloured
shadows (:func:`floor_ratio_grid`); per pixel the (gy, gx, 3) grid is interpolated bilinearly
(:func:`floor_grid_interpolate`), 1 outside it. Over the grid's outer FLOOR_FADE of its width
on each side the ratio fades to 1 (smoothstep), so the receiver grid's edge does not show as
a step; the grid is sized so the shadow has mostly faded there already
(``prtar.visibility``).
"""

from __future__ import annotations

from dataclasses import dataclass

import numpy as np

from prtar.lighting.envmap import equirect_to_cube, sample_cube
from prtar.lighting.fit import lobe_irradiance
from prtar.materials.lobes import GRAZING_COS
from prtar.sg import core as sgc
from prtar.sg import cosine as sg_cosine
from prtar.sg import grids, visibility
from prtar.visibility import bounce, floor

#: The diffuse cosine treatment used unless a caller picks one: "sg" (the thesis's single
#: cosine SG throughout) or "accurate" (accurate unoccluded irradiance × SG shadow ratio).
DEFAULT_COSINE = "accurate"
COSINE_MODES = ("sg", "accurate")
#: The specular term's cosine (:func:`specular_radiance`): "sg", the thesis's product of each
#: BRDF lobe with the single cosine SG, in both renderers. "accurate" (the lobe × its exact
#: cosine-weighted fraction, as the diffuse term's cosine; numpy only) makes the lobes
#: themselves more accurate, but the SSDF visibility's error is larger and the single SG's
#: partly cancels it, so the pictures do not improve (docs/accuracy.md, "Metals: where the
#: error comes from", and "Figures behind the shading constants").
SPECULAR_COSINE = "sg"
#: The visible part (module docstring): the prefiltered light is read at the axis of the
#: part of each specular lobe its SSDF leaves open, not at the lobe's axis (its gain on the
#: metals: docs/accuracy.md, "Metals: where the error comes from").
DEFAULT_VISIBLE_SHIFT = True
#: ... for lobes whose axis lies within this many σ = 1/√λ of the visibility boundary
#: (|V^d| < 3σ: beyond, the lobe is all open or all shut and the shift vanishes)
VISIBLE_SHIFT_RANGE = 3.0
#: ... by at most this angle (radians; a lobe all but shut is weightless anyway)
VISIBLE_SHIFT_MAX = 0.5
#: ... the gradient of V^d by forward differences of this step (radians, 1.1°: under half the
#: R = 32 cube texel at a face's centre, 2.8°)
SSDF_GRADIENT_STEP = 0.02
#: ... from the mean and this many leading PCA components (a multiple of 4: vec4 groups on
#: the GPU): a direction needs less than the value, and 16 keep nearly all of the full
#: SSDF's accuracy (the lamps' shadows need more than the floor's horizon; docs/accuracy.md,
#: "Figures behind the shading constants"; the cost: docs/benchmarks.md, "The price of the
#: specular lobes' visible part").
SSDF_GRADIENT_COMPONENTS = 16
#: Shade the light's SH residual through the asset's SH transfer vectors (module docstring)
#: when both are there.
DEFAULT_HYBRID = True
#: Width of the floor ratio's fade to 1 at the receiver grid's border, as a fraction of the
#: grid's index range on each side (GLSL: floor.frag): a shadow longer than the grid fades
#: out instead of stopping at a visible edge. On the default grid (``prtar.visibility``) the
#: outer 1/16 of the index is the outer 21 % of its extent.
FLOOR_FADE = 0.0625

#: Specular AA (module docstring): σ² = SPECULAR_AA_VARIANCE · (|∂n/∂x|² + |∂n/∂y|²). A
#: normal varying linearly over a box pixel has total variance (|∂n/∂x|² + |∂n/∂y|²)/12,
#: i.e. 1/24 per axis, which is also the value measured best against the 4 × 4
#: supersampled reference (docs/accuracy.md, "Anti-aliasing" and "Figures behind the shading
#: constants").
SPECULAR_AA_VARIANCE = 1.0 / 24.0
#: ... clamped to this per-axis variance (rad²), so a triangle seen edge-on (huge
#: derivatives) cannot flatten a lobe into a uniform one (Filament clamps likewise); the
#: figures do not depend on it until it cuts real spread (same section).
SPECULAR_AA_THRESHOLD = 0.1

#: Specular AA taps: offsets (a, b) in pixels of the normals n + a ∂n/∂x + b ∂n/∂y the
#: specular term is averaged over, each with the variance σ²/4 of its quarter pixel (module
#: docstring). Four taps sharing the centre's SSDF lookup come closer to the supersampled
#: reference than one widened lobe, and the true sub-sample normals closer still: the
#: normal's spread is the whole error; the quarters' normals extrapolated from one
#: triangle's derivative miss where triangles are smaller than a pixel (docs/accuracy.md,
#: "Figures behind the shading constants").
SPECULAR_AA_TAPS = ((-0.25, -0.25), (0.25, -0.25), (-0.25, 0.25), (0.25, 0.25))

#: Rec. 709 luminance weights (linear RGB), for the scalar floor ratio.
LUMINANCE = np.array([0.2126, 0.7152, 0.0722])


# --------------------------------------------------------------------------- f_h


def visible_fraction(theta: np.ndarray, sharpness: np.ndarray) -> np.ndarray:
    """F(θ, λ) = f_h(θ, λ) / ∫_S² G(·; p, λ, 1): the table lookup of ``prtar.sg.visibility``.

    theta : (...) radians (signed angle from the lobe axis to the visibility boundary)
    sharpness : (...) — broadcast together; returns (...) float in [0, 1]
    """
    return visibility.visible_fraction(theta, sharpness)


def hemisphere_integral(theta: np.ndarray, sharpness: np.ndarray) -> np.ndarray:
    """f_h(θ, λ) = F(θ, λ) · ∫_S² G(·; p, λ, 1) = F · 2π (1 − e^(−2λ)) / λ.  (...) → (...)"""
    sharpness = np.asarray(sharpness, dtype=float)
    return visible_fraction(theta, sharpness) * sgc.unit_integral(sharpness)


# --------------------------------------------------------------------------- SSDF lookup


def pad_cube(cube: np.ndarray) -> np.ndarray:
    """One-texel border per face from the neighbouring faces (module docstring).

    cube : (6, R, R, ...) float  →  (6, R + 2, R + 2, ...) float32
    """
    cube = np.asarray(cube)
    r = cube.shape[1]
    if cube.ndim < 3 or cube.shape[:3] != (6, r, r):
        raise ValueError(f"cube must be (6, R, R, ...), got {cube.shape}")
    padded = np.empty((6, r + 2, r + 2) + cube.shape[3:], dtype=np.float32)
    padded[:, 1:-1, 1:-1] = cube
    ring, faces, s, t = grids.cube_border(r)
    # the neighbour's texel that contains the border texel's centre direction (not bilinear
    # as prtar.lighting.envmap pads the light: GL's seamless cube sampling fetches this texel)
    col = np.clip((s * r).astype(int), 0, r - 1)
    row = np.clip((t * r).astype(int), 0, r - 1)
    padded[:, ring[:, 0], ring[:, 1]] = cube[faces, row, col]
    # a corner pad is the mean of the three texels around it (Mesa's seamless rule; the same
    # as prtar.lighting.envmap's padding)
    return grids.average_cube_corners(padded)


def cube_lookup_coords(directions: np.ndarray, resolution: int):
    """Face and continuous padded-texel coordinates of directions (texel centre j ↦ j + 1).

    directions : (...) × 3  →  face (...) int, x (...) float (column), y (...) float (row),
    both in [½, R + ½]
    """
    face, s, t = grids.cube_face_coords(directions)
    return face, s * resolution + 0.5, t * resolution + 0.5


@dataclass
class SSDFTexture:
    """The SSDF mean and PCA basis as padded cube maps, channel 0 = mean, 1..K = basis.

    stack : (6, R + 2, R + 2, 1 + K) float32
    world_to_local : (3, 3) rotation applied to world directions before the lookup, for an
    asset whose ``local_to_world`` rotates it (its SSDFs are in the local frame); None = I
    """

    stack: np.ndarray
    world_to_local: np.ndarray | None = None

    @classmethod
    def from_pca(cls, mean: np.ndarray, basis: np.ndarray, resolution: int) -> SSDFTexture:
        """mean : (6R²,) radians;  basis : (K, 6R²)."""
        r = int(resolution)
        mean = np.asarray(mean, dtype=np.float32).reshape(1, 6 * r * r)
        basis = np.asarray(basis, dtype=np.float32).reshape(-1, 6 * r * r)
        channels = np.concatenate([mean, basis], axis=0).T.reshape(6, r, r, -1)
        return cls(pad_cube(channels))

    def truncated(self, components: int) -> SSDFTexture:
        """The mean and the first ``components`` basis maps (all when there are fewer)."""
        k = min(int(components), self.components)
        return SSDFTexture(self.stack[..., : 1 + k], self.world_to_local)

    @property
    def resolution(self) -> int:
        return self.stack.shape[1] - 2

    @property
    def components(self) -> int:
        return self.stack.shape[3] - 1

    def sample(self, directions: np.ndarray, coefficients: np.ndarray) -> np.ndarray:
        """V^d at ``directions (m, j, 3)`` for points with PCA ``coefficients (m, K)``.

        returns : (m, j) float radians
        """
        directions = np.asarray(directions, dtype=float)
        if self.world_to_local is not None:
            directions = directions @ self.world_to_local.T
        coefficients = np.asarray(coefficients, dtype=np.float32)
        m = directions.shape[0]
        if coefficients.shape != (m, self.components):
            raise ValueError(
                f"coefficients must be ({m}, {self.components}), got {coefficients.shape}"
            )
        r = self.resolution
        face, x, y = cube_lookup_coords(directions, r)
        x0 = np.clip(np.floor(x).astype(np.intp), 0, r)
        y0 = np.clip(np.floor(y).astype(np.intp), 0, r)
        fx, fy = x - x0, y - y0
        out = np.zeros(directions.shape[:2])
        for dy, dx, w in (
            (0, 0, (1 - fx) * (1 - fy)),
            (0, 1, fx * (1 - fy)),
            (1, 0, (1 - fx) * fy),
            (1, 1, fx * fy),
        ):
            texels = self.stack[face, y0 + dy, x0 + dx]  # (m, j, 1 + K)
            value = texels[..., 0]
            if self.components:  # K = 0: the mean alone (numpy's einsum over an empty k
                # has returned uninitialised memory, NaN, in CI)
                value = value + np.einsum("mjk,mk->mj", texels[..., 1:], coefficients)
            out += w * value
        return out


# --------------------------------------------------------------------------- terms


def cosine_products(normals: np.ndarray, axes, sharpness, amplitude):
    """G(·; n, 2.133, 1.170) ⊗ lobes, per point.

    normals : (m, 3);  axes : (j, 3) or (m, j, 3);  sharpness : (j,) or (m, j);
    amplitude : (j, c) or (m, j, c)  →  axes (m, j, 3), sharpness (m, j), amplitude (m, j, c)
    """
    n = np.asarray(normals, dtype=float)[:, None, :]
    axes = np.asarray(axes, dtype=float)
    sharpness = np.asarray(sharpness, dtype=float)
    amplitude = np.asarray(amplitude, dtype=float)
    if axes.ndim == 2:
        axes, sharpness, amplitude = axes[None], sharpness[None], amplitude[None]
    return sgc.product(
        n,
        np.full(n.shape[:2], sgc.COSINE_SHARPNESS),
        np.full(n.shape[:2] + (1,), sgc.COSINE_AMPLITUDE),
        axes,
        sharpness,
        amplitude,
    )


def lobe_terms(
    normals: np.ndarray,
    ssdf: SSDFTexture,
    coefficients: np.ndarray,
    lobes: sgc.SGArray,
    cosine: str = DEFAULT_COSINE,
) -> np.ndarray:
    """Each SG lobe's visibility-masked, cosine-weighted irradiance (module docstring), apart.

    normals : (m, 3) unit;  coefficients : (m, K);  lobes : the light's L* (RGB amplitudes)
    returns : (m, j, 3) float — :func:`diffuse_transfer` is their sum over j (plus the hybrid
    term)
    """
    if cosine not in COSINE_MODES:
        raise ValueError(f"cosine must be one of {COSINE_MODES}, got {cosine!r}")
    normals = np.asarray(normals, dtype=float)
    amplitude = lobes.rgb_amplitude()
    axes, sharpness, amp = cosine_products(normals, lobes.axes, lobes.sharpness, amplitude)
    theta = ssdf.sample(axes, coefficients)  # (m, j)
    occluded = hemisphere_integral(theta, sharpness)  # (m, j)
    if cosine == "sg":
        return occluded[..., None] * amp

    horizon = np.arcsin(np.clip(np.einsum("mjk,mk->mj", axes, normals), -1.0, 1.0))
    open_ = hemisphere_integral(horizon, sharpness)
    ratio = np.where(open_ > 0, occluded / np.where(open_ > 0, open_, 1.0), 0.0)
    # E_j(n) = ∫ G(v; p_j, λ_j, 1) max(0, n·v) dv, the operator Light.irradiance uses
    # (prtar.sg.cosine when present): the light's amplitudes were fitted for it.
    irradiance = lobe_irradiance(normals, lobes.axes, lobes.sharpness)  # (m, j)
    return (ratio * irradiance)[..., None] * amplitude[None]


def diffuse_transfer(
    normals: np.ndarray,
    ssdf: SSDFTexture,
    coefficients: np.ndarray,
    lobes: sgc.SGArray,
    cosine: str = DEFAULT_COSINE,
    sh_transfer: np.ndarray | None = None,
    residual_sh: np.ndarray | None = None,
    bounce: np.ndarray | None = None,
) -> np.ndarray:
    """R_d: visibility-masked, cosine-weighted irradiance from the SG light (module docstring),
    plus the hybrid term t · R_lm when ``sh_transfer (m, 9)`` and ``residual_sh (9, 3)`` are
    given, plus the floor's bounce irradiance ``bounce (m, 3)`` (:func:`floor_bounce`,
    interpolated from the vertices as t is) when given.

    normals : (m, 3) unit;  coefficients : (m, K);  lobes : the light's L* (RGB amplitudes)
    returns : (m, 3) float — multiply by a/π for outgoing radiance
    """
    residual = 0.0
    if sh_transfer is not None and residual_sh is not None:
        residual = residual_transfer(sh_transfer, residual_sh)
    if bounce is not None:
        residual = residual + np.asarray(bounce, dtype=float)
    # Irradiance is ≥ 0. The residual L − L* is negative where the lobes outshine the map; it
    # cancels against the lobes' SSDF term where the SSDF sees the light, but an SSDF that
    # sees little (few PCA components: K = 0 keeps only the mean of every vertex's signed
    # distances, which reads as blocked nearly everywhere) leaves it alone and negative.
    return np.maximum(
        lobe_terms(normals, ssdf, coefficients, lobes, cosine).sum(axis=1) + residual, 0.0
    )


def residual_transfer(sh_transfer: np.ndarray, residual_sh: np.ndarray) -> np.ndarray:
    """The hybrid term t · R_lm (module docstring).

    sh_transfer : (m, c) transfer vectors;  residual_sh : (c', 3) with c' ≥ c (a longer
    residual is truncated to the asset's order)  →  (m, 3) float
    """
    t = np.asarray(sh_transfer, dtype=float)
    r = np.asarray(residual_sh, dtype=float)
    if r.shape[0] < t.shape[1]:
        raise ValueError(f"residual_sh has {r.shape[0]} coefficients for {t.shape[1]}")
    return t @ r[: t.shape[1]]


def normal_variance(dn_dx: np.ndarray, dn_dy: np.ndarray) -> np.ndarray:
    """σ², the per-axis variance (rad²) of the normal over a pixel (module docstring).

    dn_dx, dn_dy : (m, 3) derivatives of the unit normal per pixel step  →  (m,) float
    """
    spread = np.sum(np.square(dn_dx), axis=-1) + np.sum(np.square(dn_dy), axis=-1)
    return np.minimum(SPECULAR_AA_VARIANCE * spread, SPECULAR_AA_THRESHOLD)


def specular_aa_taps(
    normals: np.ndarray, dn_dx: np.ndarray, dn_dy: np.ndarray, offsets=SPECULAR_AA_TAPS
) -> np.ndarray:
    """The normals the specular term is averaged over (SPECULAR_AA_TAPS, module docstring).

    normals, dn_dx, dn_dy : (m, 3)  →  (t, m, 3) unit normals, t = len(offsets)
    """
    n = np.asarray(normals, dtype=float)
    dx, dy = np.asarray(dn_dx), np.asarray(dn_dy)
    taps = np.stack([n + a * dx + b * dy for a, b in offsets])
    length = np.linalg.norm(taps, axis=-1, keepdims=True)
    return taps / np.where(length > 0, length, 1.0)


def widen_lobes(
    views: np.ndarray,
    axes: np.ndarray,
    sharpness: np.ndarray,
    amplitude: np.ndarray,
    variance: np.ndarray,
) -> tuple[np.ndarray, np.ndarray]:
    """Incident-domain BRDF lobes widened by a normal variance, their integral kept.

    1/λ' = 1/λ + 4 |c| σ², μ' = μ λ'/λ, |c| = max(√((1 + o·p)/2), GRAZING_COS) (module
    docstring). views : (m, 3);  axes : (m, k, 3);  sharpness : (m, k);  amplitude :
    (m, k, 3);  variance : (m,) σ²  →  sharpness (m, k), amplitude (m, k, 3)
    """
    cos_o = np.einsum("mc,mkc->mk", np.asarray(views, dtype=float), axes)
    c = np.maximum(np.sqrt(np.clip(0.5 * (1.0 + cos_o), 0.0, 1.0)), GRAZING_COS)
    sharpness = np.asarray(sharpness, dtype=float)
    widened = sharpness / (1.0 + sharpness * 4.0 * c * np.asarray(variance)[:, None])
    scale = widened / np.where(sharpness > 0, sharpness, 1.0)
    return widened, np.asarray(amplitude, dtype=float) * scale[..., None]


def specular_radiance(
    normals: np.ndarray,
    ssdf: SSDFTexture,
    coefficients: np.ndarray,
    lobe_axes: np.ndarray,
    lobe_sharpness: np.ndarray,
    lobe_amplitude: np.ndarray,
    light,
    visibility: tuple[np.ndarray, np.ndarray] | None = None,
    cosine: str = SPECULAR_COSINE,
    shift: bool = DEFAULT_VISIBLE_SHIFT,
    floor_radiance: np.ndarray | None = None,
) -> np.ndarray:
    """R_s, the specular term (module docstring), with the cosine as ``cosine`` says:

    "sg": R_s = Σ_k μ_k F(V^d(q_k), λ_k) Γ_L(q'_k, λ_k), Q_k = cosine SG ⊗ ρ*_k;
    "accurate": R_s = Σ_k μ_k C(β_k, λ_k) F(V^d(p_k), λ_k) / F(β_k, λ_k) Γ_L(p'_k, λ_k) on the
    lobe ρ*_k = (p_k, λ_k, μ_k) itself, C the exact cosine-weighted fraction of the lobe
    (:func:`specular_cosine`);
    q'_k (p'_k) the axis of the lobe's visible part (:func:`lobe_visibility`; the lobe's own
    axis with ``shift`` False).

    normals : (m, 3);  lobe_axes : (m, k, 3);  lobe_sharpness : (m, k);
    lobe_amplitude : (m, k, 3) (``material.specular_lobes``);  light : has ``specular``;
    visibility : (V^d (m, k), axis offset (m, k, 3)) to use instead of looking them up
    (:func:`lobe_visibility`; the specular AA taps share their centre's);
    floor_radiance : (3,) the floor's radiance (``prtar.render.indirect``), which the part of
    each lobe below the horizon, 1 − F(elevation of its axis, λ), reflects (None: a black
    floor, closed as the SSDF closes it)
    returns : (m, 3) float outgoing radiance
    """
    m, k = np.shape(lobe_sharpness)
    if k == 0 or m == 0:
        return np.zeros((m, 3))
    axes, sharpness, amp, horizon = specular_lobes_shaded(
        normals, lobe_axes, lobe_sharpness, lobe_amplitude, cosine
    )
    if visibility is None:
        visibility = lobe_visibility(ssdf, coefficients, axes, sharpness, shift)
    theta, offset = visibility
    fraction = visible_fraction(theta, sharpness)  # (m, k)
    if horizon is not None:
        open_ = visible_fraction(horizon, sharpness)
        fraction = np.where(open_ > 0, fraction / np.where(open_ > 0, open_, 1.0), 0.0)
    seen = axes + offset
    seen /= np.linalg.norm(seen, axis=-1, keepdims=True)
    gamma = np.asarray(light.specular(seen.reshape(-1, 3), sharpness.reshape(-1)), dtype=float)
    out = np.einsum("mk,mkc->mc", fraction, amp * gamma.reshape(m, k, 3))
    if floor_radiance is not None:
        out += floor_reflection(axes, sharpness, amp, horizon, floor_radiance)
    return out


def floor_reflection(axes, sharpness, amplitude, horizon, floor_radiance) -> np.ndarray:
    """The floor's share of the specular term: each lobe's part below the horizon times the
    floor's radiance, μ_k (1 − F(asin(p_k,z), λ_k)) ∫G(·; λ_k) L_f (the visible fraction F
    of a lobe cut by the horizon's great circle, :func:`visible_fraction`; with the accurate
    cosine, over the part above the tangent plane as the light's term is).

    Parameters
    ----------
    axes : (m, k, 3) float
    sharpness : (m, k) float
    amplitude : (m, k, 3) float
        The lobes as ``specular_lobes_shaded`` gives them.
    horizon : (m, k) float or None
        Their tangent-plane boundary angle (the accurate cosine), else None.
    floor_radiance : (3,) float

    Returns
    -------
    (m, 3) float
    """
    elevation = np.arcsin(np.clip(np.asarray(axes)[..., 2], -1.0, 1.0))
    above = visible_fraction(elevation, sharpness)
    if horizon is None:
        below = 1.0 - above
    else:
        open_ = visible_fraction(horizon, sharpness)
        below = np.where(
            open_ > 0, np.maximum(open_ - above, 0.0) / np.where(open_ > 0, open_, 1.0), 0.0
        )
    gamma = sgc.unit_integral(np.asarray(sharpness, float))[..., None] * np.asarray(
        floor_radiance, float
    )
    return np.einsum("mk,mkc->mc", below, np.asarray(amplitude, float) * gamma)


def lobe_visibility(
    ssdf: SSDFTexture,
    coefficients: np.ndarray,
    axes: np.ndarray,
    sharpness: np.ndarray,
    shift: bool = DEFAULT_VISIBLE_SHIFT,
) -> tuple[np.ndarray, np.ndarray]:
    """V^d at each lobe's axis and the offset to the axis of its visible part (module
    docstring, "Visible part"): offset = tan(s) g, s = min(σ φ(θ/σ) / F(θ, λ),
    VISIBLE_SHIFT_MAX), σ = 1/√λ, θ = V^d(q) — the mean of a Gaussian of spread σ cut by a
    straight boundary at θ — for lobes with |θ| < VISIBLE_SHIFT_RANGE σ, else 0. g is the unit
    gradient of V^d in the tangent plane, taken once per point (a point's lobes share their
    mirror direction) at the axis of its first lobe within range, by forward differences of
    SSDF_GRADIENT_STEP of the SSDF's mean and first SSDF_GRADIENT_COMPONENTS (three cheap
    lookups); 0 where |∇V^d| ≤ ½.

    axes : (m, k, 3) unit, the lobes as the specular term integrates them;  sharpness : (m, k)
    returns : θ (m, k) radians, offset (m, k, 3)
    """
    axes = np.asarray(axes, dtype=float)
    theta = ssdf.sample(axes, coefficients)
    offset = np.zeros(axes.shape)
    sigma = 1.0 / np.sqrt(np.asarray(sharpness, dtype=float))
    partial = np.abs(theta) < VISIBLE_SHIFT_RANGE * sigma
    rows = np.nonzero(partial.any(axis=1))[0]
    if not shift or not len(rows):
        return theta, offset
    first = np.argmax(partial[rows], axis=1)  # the first lobe within range
    q = axes[rows, first][:, None, :]  # (r, 1, 3)
    t1, t2 = tangent_basis(q)
    h = SSDF_GRADIENT_STEP
    # the steps read the first SSDF_GRADIENT_COMPONENTS of the PCA only (a direction; the
    # GPU's lookups are most of the cost), the value at q the full reconstruction's
    coarse = ssdf.truncated(SSDF_GRADIENT_COMPONENTS)
    c = np.asarray(coefficients)[rows, : coarse.components]
    at_q = coarse.sample(q, c)
    d1 = (coarse.sample(_normalise(q + h * t1), c) - at_q) / h
    d2 = (coarse.sample(_normalise(q + h * t2), c) - at_q) / h
    g = (d1[..., None] * t1 + d2[..., None] * t2)[:, 0]  # (r, 3)
    length = np.linalg.norm(g, axis=-1)
    unit = np.where((length > 0.5)[:, None], g / np.maximum(length, 1e-12)[:, None], 0.0)
    a = theta[rows] / sigma[rows]
    mills = np.exp(-0.5 * a * a) / np.sqrt(2.0 * np.pi)
    fraction = visible_fraction(theta[rows], sharpness[rows])
    s = np.minimum(sigma[rows] * mills / np.maximum(fraction, 1e-6), VISIBLE_SHIFT_MAX)
    s = np.where(partial[rows], s, 0.0)
    offset[rows] = np.tan(s)[..., None] * unit[:, None, :]
    return theta, offset


def tangent_basis(axes: np.ndarray) -> tuple[np.ndarray, np.ndarray]:
    """Two unit tangents at each axis: t1 = normalize(ẑ × p) (x̂ × p where |p_z| > 0.9),
    t2 = p × t1.  axes : (..., 3) unit  →  t1, t2 (..., 3)"""
    ref = np.where(np.abs(axes[..., 2:3]) < 0.9, [0.0, 0.0, 1.0], [1.0, 0.0, 0.0])
    t1 = _normalise(np.cross(ref, axes))
    return t1, np.cross(axes, t1)


def _normalise(v: np.ndarray) -> np.ndarray:
    return v / np.linalg.norm(v, axis=-1, keepdims=True)


def specular_cosine(normals: np.ndarray, axes: np.ndarray, sharpness: np.ndarray):
    """The cosine of the "accurate" specular term: C = ∫ G(v; p, λ, 1) max(0, n·v) dv / ∫G, the
    lobe's exact cosine-weighted fraction (``prtar.sg.cosine``'s table, the one the accurate
    diffuse term reads), and β = asin(n·p), the axis' elevation above the tangent plane — the
    SSDF value the tangent plane alone would give, whose visible fraction the lobe's is
    divided by (the cosine already holds the horizon).

    normals : (m, 3);  axes : (m, k, 3);  sharpness : (m, k)  →  C (m, k), β (m, k) radians
    """
    n = np.asarray(normals, dtype=float)
    beta = np.arcsin(np.clip(np.einsum("mkc,mc->mk", axes, n), -1.0, 1.0))
    return sg_cosine.default_table().lookup(beta, sharpness), beta


def specular_lobes_shaded(normals, lobe_axes, lobe_sharpness, lobe_amplitude, cosine):
    """The lobes the specular term integrates, their SSDF looked up at the axes returned.

    "sg": the products cosine SG ⊗ ρ*_k, horizon None; "accurate": ρ*_k with μ_k × C_k, and
    the horizon angles β_k (:func:`specular_cosine`).  →  axes (m, k, 3), sharpness (m, k),
    amplitude (m, k, 3), horizon (m, k) | None
    """
    if cosine not in COSINE_MODES:
        raise ValueError(f"cosine must be one of {COSINE_MODES}, got {cosine!r}")
    if cosine == "sg":
        return (*cosine_products(normals, lobe_axes, lobe_sharpness, lobe_amplitude), None)
    axes = np.asarray(lobe_axes, dtype=float)
    sharpness = np.asarray(lobe_sharpness, dtype=float)
    c, beta = specular_cosine(normals, axes, sharpness)
    return axes, sharpness, np.asarray(lobe_amplitude, dtype=float) * c[..., None], beta


def lobe_ssdf(
    normals,
    ssdf: SSDFTexture,
    coefficients,
    lobe_axes,
    lobe_sharpness,
    lobe_amplitude,
    cosine: str = SPECULAR_COSINE,
    shift: bool = DEFAULT_VISIBLE_SHIFT,
):
    """:func:`lobe_visibility` of the lobes :func:`specular_radiance` integrates (the products'
    q_k for "sg", the lobes' own p_k for "accurate").  normals : (m, 3);  lobes as there
    →  θ (m, k) radians, offset (m, k, 3)"""
    axes, sharpness, _, _ = specular_lobes_shaded(
        normals, lobe_axes, lobe_sharpness, lobe_amplitude, cosine
    )
    return lobe_visibility(ssdf, coefficients, axes, sharpness, shift)


def floor_light_weights(light, resolution: int, world_to_local: np.ndarray | None = None):
    """The light a floor point receives from each grid direction, unoccluded: L ω_z dΩ.

    light : a Light (its ``environment`` map; its SG lobes when it has none);
    world_to_local : (3, 3) rotation of the asset's frame (receivers live in the local frame)
    returns : (6R², 3) float64 (``prtar.visibility.floor.floor_light_weights``)
    """
    r = int(resolution)
    env = getattr(light, "environment", None)
    if env is None:
        # the SG mixture itself, averaged over 4 × 4 samples a texel (a lobe narrower than a
        # texel still lands in the texels it covers)
        s = 4
        local = grids.cube_directions(r * s).reshape(-1, 3)
        world = local if world_to_local is None else local @ np.asarray(world_to_local)
        fine = light.lobes.evaluate(world).reshape(6, r, s, r, s, -1)
        area = grids.cube_solid_angles(r * s).reshape(6, r, s, r, s, 1)
        cube = (fine * area).sum(axis=(2, 4)) / area.sum(axis=(2, 4))
    else:
        cube = equirect_to_cube(env, r)  # area-averaged: a lamp keeps its energy
        if world_to_local is not None and not np.allclose(world_to_local, np.eye(3)):
            local = grids.cube_directions(r).reshape(-1, 3)
            cube = sample_cube(cube, local @ np.asarray(world_to_local)).reshape(6, r, r, -1)
    if cube.shape[-1] == 1:
        cube = np.repeat(cube, 3, axis=-1)
    return floor.floor_light_weights(cube, r)


def floor_lighting(
    asset, light, world_to_local: np.ndarray | None = None
) -> tuple[np.ndarray, np.ndarray]:
    """The floor's light for one light: the RGB shadow ratio at every floor receiver
    (module docstring) and the unshadowed irradiance E = ∫ L ω_z dω over the upper
    hemisphere that the ratio divides by (the same at every point of the floor).

    returns : ratio (gy·gx, 3) float32, 1 = unshadowed;  irradiance (3,) float64
    """
    weights = floor_light_weights(light, asset.resolution, world_to_local)
    ratio = floor.floor_shadow_ratio(asset.floor_run_indptr, asset.floor_runs, weights)
    return ratio, weights.sum(axis=0)


def floor_ratio_grid(asset, light, world_to_local: np.ndarray | None = None) -> np.ndarray:
    """The RGB shadow ratio at every floor receiver for one light (:func:`floor_lighting`).

    returns : (gy·gx, 3) float32, 1 = unshadowed
    """
    return floor_lighting(asset, light, world_to_local)[0]


# --------------------------------------------------------------------------- floor bounce


def floor_albedo_rgb(albedo) -> np.ndarray | None:
    """The floor's albedo ρ_f as RGB (a float or an RGB triple), or None for a black floor
    (None or 0: no bounce light, today's images exactly).  →  (3,) float | None"""
    if albedo is None:
        return None
    rgb = np.asarray(albedo, dtype=float).reshape(-1)
    if rgb.size == 1:
        rgb = np.repeat(rgb, 3)
    if rgb.shape != (3,) or not np.all(np.isfinite(rgb)) or np.any(rgb < 0) or np.any(rgb > 1):
        raise ValueError(f"floor_albedo must be a float or an RGB triple in [0, 1], got {albedo!r}")
    return None if not np.any(rgb > 0) else rgb


def floor_cell_radiance(
    ratio: np.ndarray,
    irradiance: np.ndarray,
    albedo: np.ndarray,
    floor_points: np.ndarray,
    floor_shape,
    stride: int,
    buried: np.ndarray | None = None,
) -> np.ndarray:
    """L_f = ρ_f/π · E · r per floor cell of ``prtar.visibility.bounce``: r the cell's mean
    shadow ratio over its receivers (each weighted by the floor area it stands for, faded
    to 1 towards the grid's edge as the renderers show it: :func:`floor_edge_weight`), 1 in
    the last cell, beyond the grid. Receivers ``buried`` under the object's footprint are
    left out of a cell that has others: a ray that lands in a cell at the object's foot
    lands beside it, where the floor is seen.

    Parameters
    ----------
    ratio : (gy·gx, 3) float
        The receivers' shadow ratio (:func:`floor_lighting`).
    irradiance : (3,) float
        The floor's unshadowed irradiance E (:func:`floor_lighting`).
    albedo : (3,) float
        ρ_f (:func:`floor_albedo_rgb`).
    floor_points : (gy·gx, 3) float
        The receivers, row-major; ``floor_shape`` (gy, gx); ``stride`` receivers a cell.
    buried : (gy·gx,) bool, optional
        The receivers the object closes in every upper direction
        (``prtar.visibility.floor.buried``).

    Returns
    -------
    (cy·cx + 1, 3) float
        Radiance (W m⁻² sr⁻¹ when E is W m⁻²).
    """
    gy, gx = (int(v) for v in floor_shape)
    grid = np.asarray(floor_points, dtype=float).reshape(gy, gx, 3)
    width_x = np.gradient(grid[0, :, 0]) if gx > 1 else np.ones(1)
    width_y = np.gradient(grid[:, 0, 1]) if gy > 1 else np.ones(1)
    area = np.outer(width_y, width_x).ravel()
    rows, cols = np.meshgrid(np.arange(gy), np.arange(gx), indexing="ij")
    coords = np.stack([cols.ravel(), rows.ravel()], axis=1).astype(float)
    fade = floor_edge_weight(coords, floor_shape)[:, None]
    shown = 1.0 - fade * (1.0 - np.asarray(ratio, dtype=float))
    cells = bounce.cell_of_receivers(floor_shape, stride)
    cy, cx = bounce.cell_shape(floor_shape, stride)
    if buried is not None:
        seen = np.where(np.asarray(buried, bool), 0.0, area)
        has_seen = np.bincount(cells, weights=seen, minlength=cy * cx) > 0
        area = np.where(has_seen[cells], seen, area)
    total = np.bincount(cells, weights=area, minlength=cy * cx)
    mean = (
        np.stack(
            [np.bincount(cells, weights=area * shown[:, c], minlength=cy * cx) for c in range(3)],
            axis=1,
        )
        / np.maximum(total, 1e-300)[:, None]
    )
    mean = np.vstack([mean, np.ones((1, 3))])
    return mean * (np.asarray(albedo, dtype=float) / np.pi * np.asarray(irradiance, float))


def floor_bounce(weights, floor_radiance: np.ndarray) -> np.ndarray:
    """E_b = W · L_f: the irradiance every vertex receives from the floor
    (``prtar.visibility.bounce``).

    Parameters
    ----------
    weights : scipy.sparse matrix or array, (n, c)
        Each vertex's cosine-weighted solid angle of each floor cell (sr).
    floor_radiance : (c, 3) float
        Each cell's radiance (:func:`floor_cell_radiance`).

    Returns
    -------
    (n, 3) float
        Irradiance; a Lambertian surface of albedo a adds a/π times it to its radiance.
    """
    return np.asarray(weights @ np.asarray(floor_radiance, dtype=float), dtype=float)


# --------------------------------------------------------------------------- floor grid


def floor_grid_coords(points: np.ndarray, floor_points: np.ndarray, floor_shape) -> np.ndarray:
    """Continuous (column, row) grid index of floor points (grid points at integers), on a
    rectilinear grid (any increasing spacing per axis: ``prtar.visibility.floor_grid``):
    piecewise linear in position between receivers, extrapolated from the edge cells.

    points : (m, 3) on z = 0;  floor_points : (gy·gx, 3) row-major  →  (m, 2) float
    """
    gy, gx = (int(v) for v in floor_shape)
    grid = np.asarray(floor_points, dtype=float).reshape(gy, gx, 3)
    p = np.asarray(points, dtype=float)
    return np.stack(
        [_axis_index(p[:, 0], grid[0, :, 0]), _axis_index(p[:, 1], grid[:, 0, 1])], axis=1
    )


def _axis_index(x: np.ndarray, positions: np.ndarray) -> np.ndarray:
    """Continuous index of ``x`` among increasing ``positions`` (linear beyond the ends)."""
    g = len(positions)
    if g < 2:
        return np.zeros_like(x)
    index = np.interp(x, positions, np.arange(g, dtype=float))
    below, above = x < positions[0], x > positions[-1]
    index[below] = (x[below] - positions[0]) / (positions[1] - positions[0])
    index[above] = g - 1 + (x[above] - positions[-1]) / (positions[-1] - positions[-2])
    return index


def floor_edge_weight(coords: np.ndarray, floor_shape, fade: float = FLOOR_FADE) -> np.ndarray:
    """How much of the shadow to keep near the grid's border: 0 on it, 1 from ``fade`` of the
    width inwards, smoothstep between (GLSL: floor.frag's ``floor_edge_weight``).

    coords : (m, 2) (column, row) grid index  →  (m,) float in [0, 1]
    """
    gy, gx = (int(v) for v in floor_shape)
    u = np.asarray(coords, dtype=float) / np.maximum([gx - 1, gy - 1], 1)
    edge = np.clip(np.minimum(u, 1.0 - u).min(axis=1) / fade, 0.0, 1.0)
    return edge * edge * (3.0 - 2.0 * edge)


def floor_ratio_points(
    points: np.ndarray, floor_points: np.ndarray, floor_shape, ratios: np.ndarray
) -> np.ndarray:
    """The receivers' ratio at floor points as the renderers show it: interpolated on the
    grid (:func:`floor_grid_interpolate`), faded to 1 towards its edge
    (:func:`floor_edge_weight`), 1 off it.

    Parameters
    ----------
    points : (m, 3) float
        Points on z = 0, in the receivers' (the asset's local) frame.
    floor_points : (gy·gx, 3) float
        The receivers; ``floor_shape`` (gy, gx).
    ratios : (gy·gx, 3) float
        Their ratio.

    Returns
    -------
    (m, 3) float
    """
    ratio = np.ones((len(points), 3))
    if len(points) == 0:
        return ratio
    inside, values = floor_grid_interpolate(points, floor_points, floor_shape, ratios)
    if inside.any():
        coords = floor_grid_coords(np.asarray(points)[inside], floor_points, floor_shape)
        weight = floor_edge_weight(coords, floor_shape)[:, None]
        ratio[inside] = 1.0 - weight * (1.0 - values)
    return ratio


def floor_grid_interpolate(
    points: np.ndarray, floor_points: np.ndarray, floor_shape, values: np.ndarray
) -> tuple[np.ndarray, np.ndarray]:
    """Bilinear interpolation of per-receiver values at floor points.

    The receivers form a rectilinear grid, row-major (gy, gx), x along columns
    (:func:`floor_grid_coords`; the GL floor mesh interpolates the same way). Points outside
    the grid's rectangle get none.

    points : (m, 3) on z = 0;  floor_points : (gy·gx, 3);  values : (gy·gx, c)
    returns : inside (m,) bool, values (inside.sum(), c)
    """
    gy, gx = (int(v) for v in floor_shape)
    coeffs = np.asarray(values, dtype=np.float32).reshape(gy, gx, -1)
    c = floor_grid_coords(points, floor_points, floor_shape)
    inside = (c[:, 0] >= 0) & (c[:, 0] <= gx - 1) & (c[:, 1] >= 0) & (c[:, 1] <= gy - 1)
    c = c[inside]
    i0 = np.clip(np.floor(c[:, 1]).astype(np.intp), 0, max(gy - 2, 0))
    j0 = np.clip(np.floor(c[:, 0]).astype(np.intp), 0, max(gx - 2, 0))
    fy, fx = (c[:, 1] - i0)[:, None], (c[:, 0] - j0)[:, None]
    i1, j1 = np.minimum(i0 + 1, gy - 1), np.minimum(j0 + 1, gx - 1)
    out = (
        coeffs[i0, j0] * (1 - fx) * (1 - fy)
        + coeffs[i0, j1] * fx * (1 - fy)
        + coeffs[i1, j0] * (1 - fx) * fy
        + coeffs[i1, j1] * fx * fy
    )
    return inside, out


def shade(
    normals: np.ndarray,
    views: np.ndarray,
    uvs: np.ndarray | None,
    coefficients: np.ndarray,
    ssdf: SSDFTexture,
    light,
    material,
    cosine: str = DEFAULT_COSINE,
    tangents: np.ndarray | None = None,
    normal_derivatives: tuple[np.ndarray, np.ndarray] | None = None,
    sh_transfer: np.ndarray | None = None,
    shared_visibility: bool = True,
    taps=SPECULAR_AA_TAPS,
    visible_part: bool = DEFAULT_VISIBLE_SHIFT,
    floor_bounce: np.ndarray | None = None,
    floor_radiance: np.ndarray | None = None,
) -> dict[str, np.ndarray]:
    """Outgoing radiance of object points: colour = a/π · R_d + R_s (+ the material's
    emission).

    normals, views : (m, 3) unit (views point toward the camera);  uvs : (m, 2) or None;
    coefficients : (m, K) interpolated SSDF PCA coefficients;  tangents : (m, 4) glTF
    tangents or None — with them a material's normal map (``material.shading_normals``)
    perturbs the normals first (visibility stays the vertex SSDF's);  normal_derivatives :
    ∂n/∂x, ∂n/∂y (m, 3) each per pixel step, for specular anti-aliasing (module docstring:
    :func:`normal_variance`, :func:`specular_aa_taps`), or None (off);  shared_visibility :
    the taps share the centre lobes' V^d (default), or False: each tap looks its own up
    (``specular_aa="full"``, ~2× the frame on llvmpipe's fast path);  taps : the tap offsets
    (``((0, 0),)``: one lobe widened by the whole pixel's spread, ``specular_aa="lobe"``);
    sh_transfer :
    (m, 9) interpolated SH transfer vectors or None (no hybrid term);  visible_part : the
    specular lobes' light read at the axis of their visible part (:func:`lobe_visibility`),
    or False: at the lobe's own axis (the thesis's form, cheaper; ``settings.CPU_CAMERA_RATE``'s);
    floor_bounce : (m, 3) the floor's bounce irradiance interpolated from the vertices
    (``prtar.render.indirect``), added to R_d, or None (a black floor);
    floor_radiance : (3,) what the specular lobes below the horizon reflect
    (:func:`floor_reflection`), or None (a black floor)
    returns : dict(color, diffuse, specular) each (m, 3) float
    """
    m = len(normals)
    if tangents is not None and getattr(material, "normal_texture", None) is not None:
        normals = material.shading_normals(normals, tangents, uvs)
    albedo = np.asarray(material.diffuse_albedo(uvs, m), dtype=float).reshape(m, 3)
    residual = getattr(light, "residual_sh", None)
    transfer = diffuse_transfer(
        normals, ssdf, coefficients, light.lobes, cosine, sh_transfer, residual, floor_bounce
    )
    diffuse = albedo / np.pi * transfer
    if normal_derivatives is None:
        axes, sharpness, amplitude = material.specular_lobes(normals, views, uvs)
        specular = specular_radiance(
            normals, ssdf, coefficients, axes, sharpness, amplitude, light, shift=visible_part,
            floor_radiance=floor_radiance,
        )  # fmt: skip
    else:
        dn_dx, dn_dy = normal_derivatives
        variance = normal_variance(dn_dx, dn_dy) / len(taps)  # a tap's share of the pixel
        # the taps share the centre lobes' V^d and visible part (one set of SSDF lookups per
        # lobe, not four)
        visibility = None
        if shared_visibility:
            lobes = material.specular_lobes(normals, views, uvs)
            visibility = lobe_ssdf(normals, ssdf, coefficients, *lobes, shift=visible_part)
        specular = np.zeros((m, 3))
        for tap in specular_aa_taps(normals, dn_dx, dn_dy, taps):
            axes, sharpness, amplitude = material.specular_lobes(tap, views, uvs)
            sharpness, amplitude = widen_lobes(views, axes, sharpness, amplitude, variance)
            specular += specular_radiance(
                tap, ssdf, coefficients, axes, sharpness, amplitude, light, visibility,
                shift=visible_part, floor_radiance=floor_radiance,
            )  # fmt: skip
        specular /= len(taps)
    # glTF emission (material.emission): the surface's own radiance, unshadowed and unlit
    emitted = np.asarray(material.emission(uvs, m), dtype=float).reshape(m, 3)
    return {"color": diffuse + specular + emitted, "diffuse": diffuse, "specular": specular}
