"""Materials: BRDFs as SG lobes (half-vector domain + warp), SVBRDFs, glTF metallic-roughness.

Modules: ``lobes`` (pure kernels: per-model lobes, the warp of eqs. 34–39, analytic BRDFs,
the GGX SG table), ``material`` (the ``Material`` classes of the contract in
``docs/architecture.md``), ``texture`` (lookups through glTF samplers — REPEAT,
CLAMP_TO_EDGE, MIRRORED_REPEAT; bilinear or nearest —, sRGB, tangents, normal maps),
``uv`` (projections for meshes without uvs), ``samples`` (a procedural SVBRDF),
``quadrature`` (reference integration used by the tests and the accuracy script).

``from_spec`` turns the CLI's ``--material`` string into a material::

    blinn-phong:exponent=200,kd=0.6,ks=0.3[,normalization=thesis]
    svbrdf[:exponent_map=PATH|sample,kd_map=PATH,ks_map=PATH,kd=..,ks=..,n_min=5,n_max=1000]
    cook-torrance:m=0.2,kd=0.5,f0=0.04[,ks=1,normalization=thesis]
    ggx:roughness=0.3,metallic=0,color=0.8,0.8,0.8[,lobes=2]      (alias: metallic-roughness)
    ward:alpha_x=0.3,alpha_y=0.1,kd=0.5,ks=0.3
    ashikhmin-shirley:nu=1000,nv=100,kd=0.5,f0=0.05
    lafortune:kd=0.5,lobe=-1,-1,1,50[,lobe=...]

Values are comma separated; a bare number after a colour key continues it (``color=r,g,b``).
``from_gltf`` builds a :class:`MetallicRoughness` from a glTF material dict, its textures and
their samplers;
``for_asset`` gives an asset's own material, a :class:`Parts` (``parts``: one material per
part) when it has several parts.
"""

from __future__ import annotations

from pathlib import Path

import cv2
import numpy as np

from prtar import checks
from prtar.errors import PrtarError
from prtar.materials import samples
from prtar.materials import uv as uv_
from prtar.materials.gltf import from_gltf
from prtar.materials.material import (
    AshikhminShirley,
    BlinnPhong,
    BlinnPhongSVBRDF,
    CookTorrance,
    Lafortune,
    Material,
    MetallicRoughness,
    Ward,
)
from prtar.materials.parts import Parts, of_asset

__all__ = [
    "AshikhminShirley",
    "BlinnPhong",
    "BlinnPhongSVBRDF",
    "CookTorrance",
    "Lafortune",
    "Material",
    "MetallicRoughness",
    "Parts",
    "Ward",
    "for_asset",
    "from_gltf",
    "from_spec",
    "MODELS",
    "SPEC_HELP",
]

#: Keys each model accepts in a spec; the value says how it is parsed.
_KEYS = {
    "blinn-phong": {"exponent": "num", "kd": "rgb", "ks": "rgb", "normalization": "str"},
    "svbrdf": {
        "exponent_map": "str",
        "kd_map": "str",
        "ks_map": "str",
        "kd": "rgb",
        "ks": "rgb",
        "n_min": "num",
        "n_max": "num",
        "normalization": "str",
    },
    "cook-torrance": {"m": "num", "kd": "rgb", "ks": "rgb", "f0": "rgb", "normalization": "str"},
    "ggx": {"roughness": "num", "metallic": "num", "color": "rgb", "lobes": "int"},
    "ward": {"alpha_x": "num", "alpha_y": "num", "kd": "rgb", "ks": "rgb"},
    "ashikhmin-shirley": {"nu": "num", "nv": "num", "kd": "rgb", "ks": "rgb", "f0": "rgb"},
    "lafortune": {"kd": "rgb", "ks": "rgb", "lobe": "lobe"},
}
#: One-paragraph grammar for a CLI's ``--material`` help.
SPEC_HELP = (
    "MODEL[:key=value,...] with MODEL one of blinn-phong (exponent, kd, ks), svbrdf "
    "(exponent_map=PATH|sample, kd_map, ks_map, kd, ks, n_min, n_max), cook-torrance (m, kd, "
    "ks, f0), ggx (roughness, metallic, color=r,g,b, lobes), ward (alpha_x, alpha_y, kd, ks), "
    "ashikhmin-shirley (nu, nv, kd, ks, f0), lafortune (kd, ks, lobe=Cx,Cy,Cz,n ...); "
    "e.g. blinn-phong:exponent=200,kd=0.6,ks=0.3"
)
_ALIASES = {"metallic-roughness": "ggx", "phong": "blinn-phong", "ct": "cook-torrance"}
MODELS = tuple(_KEYS)


def _parse(spec: str) -> tuple[str, dict[str, list[str]]]:
    model, _, rest = spec.strip().partition(":")
    model = _ALIASES.get(model.strip().lower(), model.strip().lower())
    if model not in _KEYS:
        raise PrtarError(f"unknown material {model!r} in {spec!r}; known: {', '.join(MODELS)}")
    keys = _KEYS[model]
    values: dict[str, list] = {}
    current = None
    for token in filter(None, (t.strip() for t in rest.split(","))):
        if "=" in token:
            key, _, value = token.partition("=")
            key = key.strip().lower()
            if key not in keys:
                raise PrtarError(
                    f"material {model!r} has no parameter {key!r}; it takes {', '.join(keys)}"
                )
            if key in values and keys[key] != "lobe":
                raise PrtarError(f"parameter {key!r} given twice in {spec!r}")
            if keys[key] == "lobe":
                values.setdefault(key, []).append([value.strip()])
            else:
                values[key] = [value.strip()]
            current = key
        elif current is not None and keys[current] in ("rgb", "lobe"):
            (values[current][-1] if keys[current] == "lobe" else values[current]).append(token)
        else:
            raise PrtarError(f"cannot parse {token!r} in material spec {spec!r} (want key=value)")
    out = {}
    for key, raw in values.items():
        kind = keys[key]
        try:
            if kind == "num":
                if len(raw) != 1:
                    raise ValueError
                out[key] = float(raw[0])
            elif kind == "int":
                out[key] = int(raw[0])
            elif kind == "rgb":
                if len(raw) not in (1, 3):
                    raise ValueError
                out[key] = [float(x) for x in raw]
            elif kind == "lobe":
                if any(len(lobe) != 4 for lobe in raw):
                    raise ValueError
                out[key] = [[float(x) for x in lobe] for lobe in raw]
            else:
                out[key] = raw[0]
        except ValueError:
            want = {
                "num": "a number",
                "int": "an integer",
                "rgb": "1 or 3 numbers",
                "lobe": "4 numbers Cx,Cy,Cz,n",
            }.get(kind, "a value")
            raise PrtarError(f"{key} must be {want} in material spec {spec!r}") from None
    return model, out


def _read_texture(path: str) -> np.ndarray:
    """An 8/16-bit image file as (h, w, c) uint array in file (RGB) order."""
    p = Path(path)
    if not p.is_file():
        raise PrtarError("texture file not found", p)
    img = checks.read_image(p, cv2.IMREAD_UNCHANGED)
    if img.ndim == 3 and img.shape[2] >= 3:
        img = np.concatenate([img[..., 2::-1], img[..., 3:]], axis=-1)  # BGR(A) → RGB(A)
    return img


def from_spec(spec: str) -> Material:
    """A material from a ``--material`` string.

    Parameters
    ----------
    spec : str
        The model and its parameters (grammar in the module docstring).

    Returns
    -------
    Material
    """
    model, p = _parse(spec)
    if model == "blinn-phong":
        return BlinnPhong(**{k: p[k] for k in ("kd", "ks", "exponent", "normalization") if k in p})
    if model == "svbrdf":
        src = p.get("exponent_map", "sample")
        if src == "sample":
            sample = samples.sample_textures()
            exponent_map = sample["exponent_map"]
            kd_map = sample["kd_map"] if "kd_map" not in p else _read_texture(p["kd_map"])
        else:
            exponent_map = _read_texture(src)
            kd_map = _read_texture(p["kd_map"]) if "kd_map" in p else None
        ks_map = _read_texture(p["ks_map"]) if "ks_map" in p else None
        kw = {k: p[k] for k in ("kd", "ks", "n_min", "n_max", "normalization") if k in p}
        return BlinnPhongSVBRDF(exponent_map, kd_map=kd_map, ks_map=ks_map, **kw)
    if model == "cook-torrance":
        return CookTorrance(**{k: p[k] for k in ("kd", "ks", "m", "f0", "normalization") if k in p})
    if model == "ggx":
        return MetallicRoughness(
            base_color=p.get("color", (0.8, 0.8, 0.8)),
            metallic=p.get("metallic", 0.0),
            roughness=p.get("roughness", 0.5),
            lobe_count=p.get("lobes", 2),
        )
    if model == "ward":
        return Ward(**{k: p[k] for k in ("kd", "ks", "alpha_x", "alpha_y") if k in p})
    if model == "ashikhmin-shirley":
        return AshikhminShirley(**{k: p[k] for k in ("kd", "ks", "nu", "nv", "f0") if k in p})
    return Lafortune(kd=p.get("kd", 0.5), ks=p.get("ks", 0.3), cosine_lobes=p.get("lobe"))


def for_asset(asset, material: Material | None = None) -> Material | Parts:
    """``material`` (for every part), else the asset's own glTF material (:func:`from_gltf`),
    or for an asset of several parts its :class:`Parts` (each part's own material,
    ``prtar.materials.parts``).

    A textured material on an asset without texture coordinates gets the documented
    projection (``prtar.materials.uv.ensure_uv``) written into ``asset.uvs``, so that every
    renderer sees the same texture layout.

    Parameters
    ----------
    asset
        A loaded asset (``prtar.visibility.mesh``).
    material : Material, optional
        A material for every part.

    Returns
    -------
    Material or Parts
    """
    if material is None:
        material = of_asset(asset) or from_gltf(
            asset.material, asset.textures, getattr(asset, "samplers", None)
        )
    if material.needs_uv and asset.uvs is None:
        asset.uvs = uv_.ensure_uv(asset.vertices, None)
    return material
