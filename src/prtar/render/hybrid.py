"""The hybrid split: how much of each SG lobe the SSDF shades and how much the SH transfer.

The diffuse term has two visibility models (``prtar.render.shading``, docs/method.md): the
SSDF lookup per lobe (the thesis's model: sharp shadows, a half-space picture of what blocks
a lobe) and the order-3 SH transfer vectors (Sloan 2002: exact ray-cast visibility, but only
the light's lowest 9 SH coefficients). Each is right where the other is wrong: the SSDF
model is far off for a broad lobe (λ ≤ 2) — one distance to the nearest blocked direction
cannot tell a small ear from a wall — where the SH transfer is close; for lobes sharper than
λ ≈ 8 the order is reversed (the errors on the sample models: docs/method.md, the hybrid
diffuse; docs/validation.md, "Two fixes under this table"). Where the crossover lies depends
on the object and on the lobe's elevation (the floor's horizon is a half-space, the SSDF's
best case), and lobes' errors partly cancel, so no fixed threshold is right everywhere.

So the split is fitted per light, on the asset's own exact visibility: the asset keeps the
ray-cast visibility of up to 512 sample vertices (``visibility_sample``). For a light, the
exact diffuse irradiance of those vertices, t_i = Σ_d w_d V_i(d) max(0, n_i·d) L(d), is
formed from the light's own map on the asset's direction grid; each lobe j's SSDF term S_ij
and SH term H_ij are evaluated there, and the shares m_j ∈ [0, 1] of each lobe moved to the
SH residual minimise

    Σ_i ‖ Σ_j (S_ij + m_j (H_ij − S_ij)) + t·R_i − t_i ‖²      (R = the light's SH residual)

(a bounded linear least-squares problem, ``scipy.optimize.lsq_linear``). The lamps and lobes
sharper than :data:`MAX_SHARPNESS` stay whole in the SSDF (the SH cannot hold them, and the
direction grid does not resolve them). The renderers then shade ``light.split(m)``
(``prtar.lighting.light.Light.split``): numpy and GL the same light, so they agree.

Done once per light update, off the frame loop (its cost on the bunny, 512 vertices:
docs/benchmarks.md, "Lighting", the live update).
"""

from __future__ import annotations

from dataclasses import dataclass, field

import numpy as np
from scipy.optimize import lsq_linear

from prtar.lighting import sh as _sh
from prtar.lighting.envmap import resample_equirect
from prtar.render import shading
from prtar.render.geometry import asset_mesh, world_sh_transfer, world_to_local_rotation
from prtar.sg import grids

#: Lobes sharper than this stay whole in the SSDF term: the order-3 SH of a lobe this sharp
#: is mostly ringing, and a 32² cube's texels (≈ 3°) no longer resolve it for the fit.
MAX_SHARPNESS = 64.0


@dataclass
class HybridSample:
    """The asset's sample vertices, in the world frame, with what the split needs.

    normals (s, 3) unit, coefficients (s, K) float32, sh_transfer (s, 9), visible (s, 6R²)
    bool (exact ray-cast, on the asset's local direction grid), world_to_local (3, 3), ssdf:
    the asset's ``shading.SSDFTexture`` (world lookups)
    """

    normals: np.ndarray
    coefficients: np.ndarray
    sh_transfer: np.ndarray
    visible: np.ndarray
    world_to_local: np.ndarray
    ssdf: shading.SSDFTexture
    _map_transfer: np.ndarray | None = field(default=None, repr=False)

    @property
    def resolution(self) -> int:
        return int(round(np.sqrt(self.visible.shape[1] / 6)))

    @classmethod
    def from_asset(cls, asset, ssdf: shading.SSDFTexture | None = None) -> HybridSample | None:
        """The sample of ``asset`` (None when it keeps no visibility sample or no SH
        transfer: then every lobe stays in the SSDF, as before the split existed)."""
        visible = asset.sample_visibility() if hasattr(asset, "sample_visibility") else None
        transfer = world_sh_transfer(asset)
        if visible is None or transfer is None or not len(visible):
            return None
        index = np.asarray(asset.visibility_sample, dtype=np.intp)
        _, _, normals, _ = asset_mesh(asset)
        r = int(asset.resolution)
        rotation = world_to_local_rotation(asset)
        if ssdf is None:
            ssdf = shading.SSDFTexture.from_pca(asset.ssdf_mean, asset.ssdf_basis, r)
            if not np.allclose(rotation, np.eye(3)):
                ssdf.world_to_local = rotation
        return cls(
            normals=np.asarray(normals, dtype=float)[index],
            coefficients=np.asarray(asset.coefficients, dtype=np.float32)[index],
            sh_transfer=np.asarray(transfer, dtype=float)[index],
            visible=visible,
            world_to_local=rotation,
            ssdf=ssdf,
        )


#: Rows of the equirect grid the exact irradiance is summed over, per cube-face texel row: its
#: pixels (≈ 5.6° at R = 32) average the map (lamps' energy kept) and see the visibility of the
#: grid direction they fall in. 2 (pixels ≈ the texels) gives the same shares to within the
#: bunny's per-vertex error for 4× the sample's matrix, whose build is the first frame's cost
#: in ``prtar ar`` (docs/accuracy.md, "Figures behind the shading constants").
MAP_ROWS_PER_TEXEL = 1


def map_transfer(sample: HybridSample) -> np.ndarray:
    """V_i(d_p) max(0, n_i·d_p) ω_p over the pixels p of an equirect grid of
    MAP_ROWS_PER_TEXEL · R rows, each pixel
    seen through the visibility of the grid direction it falls in (once per sample).

    Parameters
    ----------
    sample : HybridSample
        The asset's sample vertices and their visibility.

    Returns
    -------
    (s, m · 2m) float32
        Per sample vertex and pixel, m = MAP_ROWS_PER_TEXEL · R.
    """
    if sample._map_transfer is None:
        rows = MAP_ROWS_PER_TEXEL * sample.resolution
        directions = grids.equirect_directions(rows, 2 * rows).reshape(-1, 3)
        texel = grids.cube_texel_index(directions @ sample.world_to_local.T, sample.resolution)
        weights = grids.equirect_solid_angles(rows, 2 * rows).reshape(-1)
        cosine = np.maximum(sample.normals @ directions.T, 0.0) * weights
        sample._map_transfer = (cosine * sample.visible[:, texel]).astype(np.float32)
    return sample._map_transfer


def exact_irradiance(sample: HybridSample, environment: np.ndarray) -> np.ndarray:
    """t_i = ∫ V_i(ω) max(0, n_i·ω) L(ω) dω of the sample vertices under a map: the map
    solid-angle averaged to the grid of :func:`map_transfer` (each pixel's energy kept,
    lamps included).

    Parameters
    ----------
    sample : HybridSample
        The asset's sample vertices and their visibility.
    environment : (H, 2H, 3) float
        Equirect radiance.

    Returns
    -------
    (s, 3) float
        t_i per sample vertex.
    """
    rows = MAP_ROWS_PER_TEXEL * sample.resolution
    env = resample_equirect(np.asarray(environment, dtype=np.float32), rows)
    return (map_transfer(sample) @ env.reshape(-1, 3)).astype(float)


def split_shares(sample: HybridSample, light, cosine: str = shading.DEFAULT_COSINE):
    """The share of each lobe that the SH residual shades (module docstring).

    Parameters
    ----------
    sample : HybridSample
        The asset's sample vertices and their visibility.
    light : prtar.lighting.light.Light
        With an environment map and a residual.
    cosine : str
        The diffuse cosine model (``shading.DEFAULT_COSINE``).

    Returns
    -------
    (j,) float
        Shares in [0, 1] (zeros when nothing can move).
    """
    lobes = light.lobes
    j = len(lobes)
    shares = np.zeros(j)
    if j == 0 or light.residual_sh is None or light.environment is None:
        return shares
    lamps = int(light.source.get("lamp_lobes", 0))
    free = np.asarray(lobes.sharpness, dtype=float) <= MAX_SHARPNESS
    free[:lamps] = False
    if not free.any():
        return shares
    target = exact_irradiance(sample, light.environment)  # (s, 3)
    s_terms = shading.lobe_terms(sample.normals, sample.ssdf, sample.coefficients, lobes, cosine)
    amplitude = lobes.rgb_amplitude()
    h_terms = np.stack(
        [
            shading.residual_transfer(
                sample.sh_transfer,
                _sh.sg_coefficients(
                    lobes.axes[k : k + 1], lobes.sharpness[k : k + 1], amplitude[k : k + 1], 3
                ),
            )
            for k in np.flatnonzero(free)
        ],
        axis=1,
    )  # (s, f, 3)
    residual = shading.residual_transfer(sample.sh_transfer, light.residual_sh)
    scale = max(float(np.abs(target).mean()), 1e-12)
    a = (h_terms - s_terms[:, free]).transpose(0, 2, 1).reshape(-1, int(free.sum())) / scale
    b = (target - s_terms.sum(axis=1) - residual).reshape(-1) / scale
    shares[free] = lsq_linear(a, b, bounds=(0.0, 1.0)).x
    return shares


def hybrid_light(
    light,
    sample: HybridSample | None,
    cosine: str = shading.DEFAULT_COSINE,
    max_lobes: int | None = None,
):
    """The light as both renderers shade it: split between the SSDF and the SH residual for
    this asset's sample (as it is when there is no sample or no residual), then cut to
    ``max_lobes`` (``Light.limited``: the lamps kept, the rest into the residual).

    Parameters
    ----------
    light : prtar.lighting.light.Light
        The light.
    sample : HybridSample or None
        The asset's sample (None: no split).
    cosine : str
        The diffuse cosine model.
    max_lobes : int, optional
        Most lobes kept (None: all).

    Returns
    -------
    prtar.lighting.light.Light
        The light to shade.
    """
    out = light
    if sample is not None and getattr(light, "residual_sh", None) is not None:
        shares = split_shares(sample, light, cosine)
        out = light.split(shares)
        if out is not light:
            out.source = {**out.source, "hybrid_shares": [round(float(m), 4) for m in shares]}
    if max_lobes is not None and hasattr(out, "limited"):
        out = out.limited(max_lobes)
    return out


class LightSplits:
    """:func:`hybrid_light` of one asset, once per light: what both renderers shade.

    The asset's :class:`HybridSample` is built at the first light that can be split (its
    map transfer is the costly part, so once per asset); the last light's result is kept
    for as long as the same light (by identity) and settings come again.

    Parameters
    ----------
    asset : prtar.visibility.Asset
        The asset as the renderer draws it (``geometry.truncated_components`` of it under
        a component budget).
    ssdf : shading.SSDFTexture, optional
        Its SSDF texture when the caller has one.
    """

    def __init__(self, asset, ssdf: shading.SSDFTexture | None = None):
        self.asset, self.ssdf = asset, ssdf
        self._sample: list = []  # [HybridSample | None], once made
        self._last: tuple | None = None  # (light, settings, result)

    def sample(self) -> HybridSample | None:
        """The asset's sample (None: it has no visibility sample or SH transfer)."""
        if not self._sample:
            self._sample.append(HybridSample.from_asset(self.asset, self.ssdf))
        return self._sample[0]

    def __call__(
        self,
        light,
        cosine: str = shading.DEFAULT_COSINE,
        max_lobes: int | None = None,
        hybrid: bool = shading.DEFAULT_HYBRID,
    ):
        """``light`` split for this asset (``hybrid``: else only cut to ``max_lobes``)."""
        settings = (cosine, max_lobes, hybrid)
        if self._last is not None and self._last[0] is light and self._last[1] == settings:
            return self._last[2]
        splits = hybrid and hasattr(light, "split")
        splits = splits and getattr(light, "residual_sh", None) is not None
        out = hybrid_light(light, self.sample() if splits else None, cosine, max_lobes)
        self._last = (light, settings, out)
        return out
