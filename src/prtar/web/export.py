"""``export_site``: an asset, its lights and a material as a static web page (``docs/web.md``).

The folder it writes works from any static server (``python -m http.server``)::

    index.html          the page (``prtar/web/static``, built from ``web/`` by esbuild)
    prtar-viewer.js     the bundle: three.js and the viewer
    asset.glb           the mesh, SSDF coefficients as ``_SSDF0``… (``prtar.web.gltf``)
    asset.prtw          textures: SSDF mean and basis cube maps, the f_h and cosine tables,
                        the material's textures; the floor receivers' occlusion as runs of
                        blocked directions (``prtar.visibility.floor``) (``prtar.web.container``)
    scene.json          shaders (GLSL ES 3.00, ``prtar.web.shaders``), the material's
                        uniforms, the floor frame, the framing, the list of lights, the
                        adaptive supersampling's constants (``prtar.render.gl.refine``)
    lights/NAME.prtw    one per light: the lobes (JSON header), the prefiltered levels
                        (seam-padded cube maps) and the floor weights T(ω) = L ω_z dΩ on the
                        asset's direction grid; the page's drop zone takes these files
    background.*        the photo to composite over, when one is given: a PNG, JPEG or WebP
                        that decodes, under this fixed name with its format's extension

Everything is written under a temporary folder beside the output, which then replaces it
whole (``prtar.fileio.atomic_folder``: no half-written site).
"""

from __future__ import annotations

import gzip
import hashlib
import json
import os
import shutil
from importlib import resources
from pathlib import Path

import cv2
import numpy as np

from prtar.errors import PrtarError
from prtar.fileio import atomic_folder
from prtar.materials.parts import Parts, each
from prtar.render import hybrid, indirect, shading, tone
from prtar.render.geometry import (
    asset_mesh,
    truncated_components,
    world_sh_transfer,
    world_to_local_rotation,
)
from prtar.render.gl import layout
from prtar.render.gl import materials as glmat
from prtar.render.gl.fh import cosine_texture_data, fh_texture_data
from prtar.render.gl.floor import floor_mesh, has_floor
from prtar.render.gl.light import MAX_LOBES
from prtar.render.gl.objects import NORMAL_MAP_MAX_COMPONENTS, coefficient_groups, upload_mesh
from prtar.render.hybrid import HybridSample
from prtar.render.shading import SPECULAR_AA_THRESHOLD, SPECULAR_AA_VARIANCE, residual_transfer
from prtar.web import container, gltf, shaders

FORMAT = "prtar-web"
VERSION = 1
LIGHT_FORMAT = "prtar-web-light"
#: half floats (IEEE binary16, WebGL2's filterable HALF_FLOAT) for the prefiltered levels
#: when every value fits: half the download of float32 for ≤ 2⁻¹¹ relative rounding
HALF_MAX = 65000.0
#: the prefiltered levels' mantissa bits (of half's 10; ``container.round_half``): a relative
#: rounding error ≤ 2⁻⁸, below what an 8-bit sRGB pixel shows, and zero low bits the
#: container's delta codec stores in fewer bytes (docs/web.md: the size and the pixels)
LEVEL_MANTISSA_BITS = 7
STATIC_FILES = ("index.html", "embed.html", "prtar-viewer.js")
#: The backdrops the page takes (formats every browser shows), by the suffix a user's file
#: may have, and the signature its first bytes must carry → the site's file's extension.
BACKGROUND_SUFFIXES = frozenset({".png", ".jpg", ".jpeg", ".webp"})
BACKGROUND_SIGNATURES = ((b"\x89PNG\r\n\x1a\n", ".png"), (b"\xff\xd8\xff", ".jpg"))


def background_image(path: str | os.PathLike) -> tuple[bytes, str]:
    """A backdrop's bytes and the extension its site file gets: PrtarError unless ``path``
    is a PNG, JPEG or WebP image (by suffix and by its first bytes) that decodes. Only an
    image reaches the site, under a fixed name: a page or a script cannot."""
    path = Path(path)
    if path.is_dir():
        raise PrtarError("--background: this is a folder, not an image", path)
    if not path.is_file():
        raise PrtarError("--background: no such background image", path)
    if path.suffix.lower() not in BACKGROUND_SUFFIXES:
        raise PrtarError(
            f"--background must be a PNG, JPEG or WebP image, got {path.suffix or 'no'!s} "
            "extension",
            path,
        )
    data = path.read_bytes()
    suffix = next((s for sig, s in BACKGROUND_SIGNATURES if data.startswith(sig)), None)
    if suffix is None and data[:4] == b"RIFF" and data[8:12] == b"WEBP":
        suffix = ".webp"
    # decoded at an eighth of its size: a check that it is an image, not a full decode
    decoded = (
        None
        if suffix is None
        else cv2.imdecode(np.frombuffer(data, np.uint8), cv2.IMREAD_REDUCED_GRAYSCALE_8)
    )
    if decoded is None or decoded.size == 0:
        raise PrtarError("--background: not a PNG, JPEG or WebP image that decodes", path)
    return data, suffix


def light_container(
    light,
    name: str,
    asset=None,
    vertex_source: np.ndarray | None = None,
    sample=None,
    floor_albedo=None,
    material=None,
    bounces: int | None = None,
    asset_id: str | None = None,
) -> tuple[dict, dict]:
    """A light as the page's light file: header (lobes, levels) and textures.

    The levels go in ascending sharpness (``layout.level_layers``'s order), each seam-padded
    (``layout.pad_cube_border``, as the GL renderer uploads them): texture ``level{i}`` is
    (6, R_i + 2, R_i + 2, 3). The page stacks them into one 2-D array texture. With an asset
    that has floor receivers, ``floor_weights`` (6R², 3) is ``shading.floor_light_weights``
    on its direction grid (R = the asset's resolution), what the floor ratio sums over. With
    an asset, the light is split between the SSDF and the SH transfer as the desktop
    renderers split it (``prtar.render.hybrid``), and texture ``residual`` (n, 3) holds the
    hybrid diffuse term t · R_lm at each of its vertices (the GL renderer's ``in_transfer``
    attribute; header ``vertices`` = n). ``vertex_source (m,)``: the asset vertex of each
    vertex the page draws (``prtar.render.gl.objects.upload_mesh``'s ``source``: a normal map
    splits vertices), the residual then given for those m. ``sample``: the asset's
    ``hybrid.HybridSample`` when the caller has it (one per asset, for several lights).
    ``floor_albedo`` (with the asset's ``material``): global illumination
    (``prtar.render.indirect``), as the GL renderer draws it: the indirect irradiance at every
    vertex joins the residual, as the GL renderer adds it to ``in_transfer``, and texture
    ``floor_light`` (p, 3) holds what the object's light adds to each receiver's ratio, and
    header ``floor_radiance`` (3,) what the specular lobes below the horizon reflect (None:
    the direct light alone). Header ``residual_sh`` (c, 3): the split light's SH
    residual, from which a page of another asset recomputes its own hybrid term (with its
    ``sh_transfer``); ``asset_id``: the site's :func:`asset_id`, which tells a page whether
    the per-vertex textures are its own.
    """
    residual = floor_light = floor_radiance = None
    if asset is not None:
        if sample is None:
            sample = hybrid.HybridSample.from_asset(asset)
        light = hybrid.hybrid_light(light, sample)
        transfer = world_sh_transfer(asset)
        if transfer is not None and getattr(light, "residual_sh", None) is not None:
            residual = residual_transfer(transfer, light.residual_sh).astype(np.float32)
        bounce = None
        if floor_albedo is not None and material is not None:
            lighting = None
            if has_floor(asset):
                lighting = shading.floor_lighting(asset, light, world_to_local_rotation(asset))
            gi = indirect.solve(
                asset,
                light,
                material,
                floor_albedo,
                indirect.DEFAULT_BOUNCES if bounces is None else bounces,
                lighting=lighting,
            )
            bounce = gi.vertex
            floor_radiance = gi.floor_radiance
            if lighting is not None and gi.floor_ratio is not None:
                # what the object's light adds to the direct ratio the page computes itself
                floor_light = np.asarray(gi.floor_ratio - lighting[0], np.float32)
        if bounce is not None:
            residual = bounce if residual is None else residual + bounce
            residual = np.asarray(residual, dtype=np.float32)
        if residual is not None and vertex_source is not None:
            residual = np.ascontiguousarray(residual[vertex_source])
    lobes = light.lobes
    count = len(lobes)
    if count > MAX_LOBES:
        raise PrtarError(f"light {name!r} has {count} lobes; the viewer takes ≤ {MAX_LOBES}")
    amplitude = np.asarray(lobes.rgb_amplitude(), dtype=float)
    sharpness = np.asarray(light.sharpness_levels, dtype=float)
    order = np.argsort(sharpness)
    padded = [layout.pad_cube_border(np.asarray(light.prefiltered_levels[i])) for i in order]
    half = all(float(np.abs(p).max(initial=0.0)) < HALF_MAX for p in padded)
    textures = {
        f"level{i}": ("cube", container.round_half(p, LEVEL_MANTISSA_BITS) if half else p)
        for i, p in enumerate(padded)
    }
    floor_resolution = None
    if asset is not None and has_floor(asset):
        floor_resolution = int(asset.resolution)
        weights = shading.floor_light_weights(
            light, floor_resolution, world_to_local_rotation(asset)
        )
        textures["floor_weights"] = ("data", np.asarray(weights, np.float32))
    if residual is not None:
        textures["residual"] = ("data", residual)
    if asset is not None and floor_light is not None:
        textures["floor_light"] = ("data", floor_light)
    meta = {
        "format": LIGHT_FORMAT,
        "version": VERSION,
        "name": name,
        "lobes": {
            "axes": np.asarray(lobes.axes, float).round(7).tolist(),
            "sharpness": np.asarray(lobes.sharpness, float).round(7).tolist(),
            "amplitude": amplitude.round(7).tolist(),
        },
        "sharpness_levels": sharpness[order].tolist(),
        "level_resolution": [int(np.shape(light.prefiltered_levels[i])[1]) for i in order],
        "floor_resolution": floor_resolution,
        "vertices": None if residual is None else int(len(residual)),
        # what the specular lobes below the horizon reflect (prtar.render.indirect)
        "floor_radiance": None
        if floor_radiance is None
        else np.asarray(floor_radiance, float).round(7).tolist(),
        "residual_sh": None
        if getattr(light, "residual_sh", None) is None
        else np.asarray(light.residual_sh, float).round(7).tolist(),
    }
    if asset_id is not None:
        meta["asset_id"] = asset_id
    return meta, textures


def asset_id(glb: bytes) -> str:
    """The site's asset, named by its glTF's bytes (the vertices every per-vertex texture of
    a light file follows): the first 16 hex digits of their SHA-1."""
    return hashlib.sha1(glb).hexdigest()[:16]


def _table(data: dict) -> tuple[dict, tuple[str, np.ndarray]]:
    values = np.asarray(data["values"], np.float32)
    return (
        {"range": list(data["range"]), "shape": list(data["shape"])},
        ("2d", values[..., None]),
    )


def texture_key(part: int, name: str) -> str:
    """The container name of part ``part``'s material texture ``name`` (part 0: ``name``)."""
    return name if part == 0 else f"part{part}/{name}"


def _material_entry(material, prepared: dict, part: int) -> dict:
    """scene.json's entry of one part's material: model, uniforms, its textures as sampler
    uniform → container texture name, and each texture's glTF sampler (``{"wrapS", "wrapT",
    "magFilter"}``: the page sets three.js's wrapS / wrapT and filters from it as
    ``prtar.render.gl.materials.gl_wrap`` sets the desktop's; MIRRORED_REPEAT is the shaders'
    ``mirror_uv`` before a clamped lookup, its flags among the uniforms)."""
    return {
        "model": material.model,
        "uniforms": {**shaders.material_uniforms(prepared), **_specular_aa_uniforms()},
        "textures": sorted(prepared["textures"]),
        "texture_keys": {n: texture_key(part, n) for n in sorted(prepared["textures"])},
        "samplers": {n: prepared["samplers"][n].gltf() for n in sorted(prepared["textures"])},
    }


def asset_container(asset, prepared_material: dict | list) -> tuple[dict, dict]:
    """The asset's textures (SSDF cube maps, lobe tables, material maps — a list of prepared
    materials: each part's, named by :func:`texture_key`), its floor receivers' occlusion
    runs, and the header entries the page needs to bind them. The SSDF maps are half floats
    (WebGL2's filterable HALF_FLOAT; the GL renderer's float32 maps to ≤ 2⁻¹¹ relative)."""
    r = int(asset.resolution)
    mean = layout.cube_maps(np.asarray(asset.ssdf_mean)[None], r)[0]
    basis = layout.basis_maps(asset.ssdf_basis, r)
    textures = {"ssdf_at_mean": ("cube", mean.astype(np.float16))}
    textures.update(
        {f"ssdf_at_basis{i}": ("cube", b.astype(np.float16)) for i, b in enumerate(basis)}
    )
    meta = {}
    meta["fh"], textures["fh_table"] = _table(fh_texture_data())
    meta["cosine"], textures["cosine_table"] = _table(cosine_texture_data())
    if has_floor(asset):
        gy, gx = (int(v) for v in asset.floor_shape)
        textures["floor_run_indptr"] = ("data", np.asarray(asset.floor_run_indptr, np.int32))
        textures["floor_runs"] = ("data", np.asarray(asset.floor_runs, np.int32))
        # the receivers' own mesh, as the GL floor pass draws it (a rectilinear grid)
        xy, index, triangles = floor_mesh(asset.floor_points, asset.floor_shape)
        textures["floor_xy"] = ("data", xy)
        textures["floor_index"] = ("data", index)
        textures["floor_triangles"] = ("data", triangles.astype(np.int32))
        meta["floor"] = {
            "count": [gx, gy],
            "resolution": r,
            "points_min": np.asarray(asset.floor_points).min(axis=0).tolist(),
            "points_max": np.asarray(asset.floor_points).max(axis=0).tolist(),
        }
    prepared = prepared_material if isinstance(prepared_material, list) else [prepared_material]
    for i, mat in enumerate(prepared):
        for name, data in mat["textures"].items():
            textures[texture_key(i, name)] = ("2d", np.asarray(data, np.float32))
    return meta, textures


def _specular_aa_uniforms() -> dict[str, float]:
    """The specular anti-aliasing constants the object program reads (as GLRenderer sets)."""
    return {
        "specular_aa_variance": float(SPECULAR_AA_VARIANCE),
        "specular_aa_threshold": float(SPECULAR_AA_THRESHOLD),
    }


def _decoded_size(path: Path) -> int:
    """A site file's size once the page has decoded it: a container's header and its
    textures' raw bytes, any other file's own size."""
    if path.suffix != ".prtw":
        return path.stat().st_size
    header, textures = container.read(path)
    return 12 + len(json.dumps(header)) + sum(t.nbytes for t in textures.values())


def _static_dir() -> Path:
    return Path(str(resources.files("prtar.web") / "static"))


def export_site(
    asset,
    lights: dict,
    material,
    out_dir: str | os.PathLike,
    background: str | os.PathLike | None = None,
    cosine: str | None = None,
    plain_grey: float = 0.6,
    exposure: float | dict | None = None,
    tonemap: str | None = None,
    floor_albedo=None,
    bounces: int | None = None,
    asset_name: str | None = None,
) -> dict:
    """Write the static site for ``asset`` lit by ``lights`` (name → Light) in ``material``.

    background : an image file copied beside the page as the default composite backdrop
        (:func:`background_image`: PNG, JPEG or WebP, checked before any work)
    cosine : the diffuse cosine treatment (default ``prtar.render.shading.DEFAULT_COSINE``)
    plain_grey : linear radiance of the page's ``background=plain`` backdrop (`prtar render`'s)
    exposure : the page's default exposure in stops, one for every light or {name: stops}
        (``prtar export``: ``--exposure auto``'s, ``prtar.render.tone.meter``); None: 0
    tonemap : the page's default tone-mapping operator (``prtar.render.tone.OPERATORS``;
        None: ``tone.DEFAULT_OPERATOR``); ``?tonemap=`` and ``?exposure=`` override both
    floor_albedo, bounces : global illumination, baked into each light's file
        (:func:`light_container`); floor_albedo None: the direct light alone
    asset_name : the asset file's name, for the commands the page tells its user to run
    returns : dict(files {name: bytes on disk}, decoded {name: bytes the page holds once
        it has inflated the containers}, gzip {name: bytes with HTTP gzip, level 6}, total
        bytes on disk, vertices, components)
    """
    if not lights:
        raise PrtarError("export needs at least one light")
    tonemap = tone.DEFAULT_OPERATOR if tonemap is None else tonemap
    if tonemap not in tone.OPERATORS:
        raise PrtarError(f"tonemap must be one of {tone.OPERATORS}, got {tonemap!r}")
    if not isinstance(exposure, dict):
        exposure = {name: 0.0 if exposure is None else float(exposure) for name in lights}
    if set(exposure) != set(lights):
        raise PrtarError(f"exposure names {sorted(exposure)} are not the lights' {sorted(lights)}")
    cosine = shading.DEFAULT_COSINE if cosine is None else cosine
    if cosine not in shading.COSINE_MODES:
        raise PrtarError(f"cosine must be one of {shading.COSINE_MODES}, got {cosine!r}")
    backdrop = None if background is None else background_image(background)
    static = _static_dir()
    missing = [f for f in STATIC_FILES if not (static / f).is_file()]
    if missing:
        raise PrtarError(
            f"the viewer bundle is missing ({', '.join(missing)}); build it with `make web`",
            static,
        )

    pieces = each(material, len(asset.faces))
    prepared_parts = [glmat.prepare(m) for _, _, m in pieces]
    prepared = prepared_parts[0]
    normal_mapped = any(p["defines"].get("NORMAL_MAP") for p in prepared_parts)
    if normal_mapped:
        # as the GL object pass: the tangent takes the 16th vertex input, 11 vec4s are left
        if np.shape(asset.coefficients)[1] > NORMAL_MAP_MAX_COMPONENTS:
            asset = truncated_components(asset, NORMAL_MAP_MAX_COMPONENTS)
    coefficients = np.asarray(asset.coefficients)
    vertices, faces, normals, uvs = asset_mesh(asset)
    for _, _, m in pieces:
        if uvs is None and m.needs_uv:
            raise PrtarError(f"{type(m).__name__} needs texture coordinates and the mesh has none")
    levels = {len(light.sharpness_levels) for light in lights.values()}
    if len(levels) != 1:
        raise PrtarError("the lights have different numbers of prefiltered levels")
    floor = has_floor(asset)
    level_count = levels.pop()
    programs = shaders.programs(coefficients.shape[1], floor, prepared_parts, level_count, cosine)
    out_dir = Path(out_dir)
    if out_dir.exists() and not out_dir.is_dir():
        raise PrtarError("output exists and is not a folder", out_dir)
    with atomic_folder(out_dir) as tmp:
        for name in STATIC_FILES:
            shutil.copyfile(static / name, tmp / name)

        mesh = upload_mesh(asset, normal_mapped)  # as GLRenderer's vertex buffer
        glb = gltf.asset_glb(
            mesh["vertices"],
            mesh["faces"],
            mesh["normals"],
            mesh["uvs"],
            coefficients[mesh["source"]],
            mesh["tangents"] if normal_mapped else None,
        )
        (tmp / "asset.glb").write_bytes(glb)
        meta, textures = asset_container(asset, prepared_parts)

        # the SH transfer vectors of the vertices the page draws (a light file of another
        # asset gets its hybrid term from them, light_container's residual_sh)
        transfer = world_sh_transfer(asset)
        if transfer is not None:
            textures["sh_transfer"] = ("data", np.asarray(transfer)[mesh["source"]])
        site_id = asset_id(glb)
        (tmp / "asset.prtw").write_bytes(container.pack({"format": FORMAT}, textures))
        (tmp / "lights").mkdir()
        light_names = []

        sample = HybridSample.from_asset(asset)  # once for every light
        for name, light in lights.items():
            lmeta, ltex = light_container(
                light,
                name,
                asset,
                mesh["source"],
                sample,
                floor_albedo,
                material,
                bounces,
                asset_id=site_id,
            )
            (tmp / "lights" / f"{name}.prtw").write_bytes(container.pack(lmeta, ltex))
            light_names.append(name)
        background_name = None
        if backdrop is not None:
            background_name = "background" + backdrop[1]
            (tmp / background_name).write_bytes(backdrop[0])
        lo, hi = vertices.min(axis=0), vertices.max(axis=0)
        names = material.names if isinstance(material, Parts) else ()
        scene = {
            "format": FORMAT,
            "version": VERSION,
            "programs": programs,
            "material": _material_entry(pieces[0][2], prepared, 0),
            # one draw per part: indices [first, first + count) of asset.glb's one primitive
            # (its faces in the parts' order), with its own program and material
            "parts": [
                {
                    "name": names[i] if i < len(names) else "",
                    "first": 3 * first,
                    "count": 3 * (stop - first),
                    "program": shaders.object_program(i),
                    "plain_program": shaders.object_program(i, plain=True),
                    "material": _material_entry(m, prepared_parts[i], i),
                }
                for i, (first, stop, m) in enumerate(pieces)
            ],
            "ssdf_groups": coefficient_groups(coefficients.shape[1]),
            "levels": int(level_count),
            "tables": {"fh": meta["fh"], "cosine": meta["cosine"]},
            "floor": meta.get("floor"),
            "bounds": {"min": lo.tolist(), "max": hi.tolist()},
            "lights": light_names,
            "asset_id": site_id,
            "asset_name": asset_name,
            "background": background_name,
            "cosine": cosine,
            "fov_deg": 40.0,
            "plain_grey": float(plain_grey),
            # the default tone: the operator and each light's exposure in stops (display.frag)
            "tone": {
                "operator": tonemap,
                "operators": {k: tone.GLSL_INDEX[k] for k in tone.OPERATORS},
                "exposure": {k: float(v) for k, v in exposure.items()},
            },
            # the adaptive supersampling's constants (the page's default; ?refine=T)
            "refine": shaders.refine_settings(),
        }
        (tmp / "scene.json").write_text(json.dumps(scene, indent=1))
        paths = {str(p.relative_to(tmp)): p for p in sorted(tmp.rglob("*")) if p.is_file()}
        files = {name: p.stat().st_size for name, p in paths.items()}
        decoded = {name: _decoded_size(p) for name, p in paths.items()}
        gzipped = {name: len(gzip.compress(p.read_bytes(), 6)) for name, p in paths.items()}
    return {
        "files": files,
        "decoded": decoded,
        "gzip": gzipped,
        "total": sum(files.values()),
        "vertices": len(vertices),
        "components": int(coefficients.shape[1]),
    }
