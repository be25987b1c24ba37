"""The object pass: the mesh, its SSDF and material on the GPU, and the draws that shade it.

Uploads: the SSDF PCA basis as RGBA32F cube maps (four components each, K ≤ 48 → ≤ 12 maps)
plus the mean; per-vertex coefficients as vertex attributes, interpolated per pixel
(perspective-correct, i.e. barycentric in 3-D, as the reference interpolates); the f_h and
cosine tables (``prtar.sg.table`` layout); the material's uniforms and textures
(``materials.py``). Draws: depth only (pre-pass, coverage) and the shading
(``object.frag``, mirroring ``prtar.render.shading``); with ``diffuse="vertex"`` R_d is
evaluated once per light at the vertices by transform feedback (``transfer.vert``). The hybrid
diffuse term t · R_lm (``prtar.render.shading``) is linear in the per-vertex transfer vectors,
so it is evaluated per light at the vertices on the CPU (n × 9 × 3 products) and interpolated
like them — the same value the reference gets by interpolating t — in the ``in_transfer``
attribute (with ``diffuse="vertex"`` added to the R_d the transform feedback wrote there).
"""

from __future__ import annotations

import moderngl
import numpy as np

from prtar.errors import PrtarError
from prtar.materials.parts import each
from prtar.materials.texture import split_corners
from prtar.render import settings
from prtar.render.geometry import asset_mesh, asset_tangents, world_sh_transfer
from prtar.render.gl import layout, shaders
from prtar.render.gl import materials as glmat
from prtar.render.gl.light import MAX_LOBES
from prtar.render.gl.resources import TextureUnits, set_uniforms
from prtar.render.shading import (
    DEFAULT_HYBRID,
    SPECULAR_AA_THRESHOLD,
    SPECULAR_AA_VARIANCE,
    residual_transfer,
)

#: most SSDF components a pass takes (12 RGBA cube maps)
MAX_GROUPS = 12
#: most SSDF components a normal-mapped material's pass draws: its tangent takes the 16th
#: vertex input (the first 44 of a K = 48 asset: PCA orders them by variance)
NORMAL_MAP_MAX_COMPONENTS = 44


def coefficient_groups(k: int, what: str = "SSDF") -> int:
    """vec4 groups for ``k`` PCA components; ``PrtarError`` beyond :data:`MAX_GROUPS`."""
    groups = max(1, -(-k // 4))
    if groups > MAX_GROUPS:
        raise PrtarError(f"the GL renderer takes K ≤ {4 * MAX_GROUPS} {what} components, got {k}")
    return groups


def table_uniforms(prefix: str, data: dict) -> dict[str, object]:
    """A lobe table's ``{prefix}_range`` / ``{prefix}_shape`` uniforms (``common.glsl``)."""
    return {f"{prefix}_range": data["range"], f"{prefix}_shape": data["shape"]}


def ssdf_textures(units: TextureUnits, resources, name: str, mean, basis, resolution) -> None:
    """Upload an SSDF mean (6R²,) and basis (K, 6R²) as the cube maps of ``glsl_ssdf(name)``."""
    r = int(resolution)
    units.add(f"{name}_mean", resources.cube(layout.cube_maps(np.asarray(mean)[None], r)[0]))
    for i, rgba in enumerate(layout.basis_maps(basis, r)):
        units.add(f"{name}_basis{i}", resources.cube(rgba))


def object_sources(
    prepared: dict,
    groups: int,
    level_count: int,
    shading: settings.Shading,
    sampling: settings.Sampling,
    target: str = "gl330",
) -> dict:
    """The object and transfer programs' sources for one material and asset layout.

    Parameters
    ----------
    prepared : dict
        ``materials.prepare(material)``.
    groups : int
        vec4s of SSDF coefficients.
    level_count : int
        The light's prefiltered levels.
    shading, sampling : prtar.render.settings.Shading, Sampling
        Resolved settings (``settings.resolve``): their ``glsl_defines``.
    target : str
        ``shaders.TARGETS``.

    Returns
    -------
    dict
        ``object`` {vertex, fragment}, ``transfer`` {vertex}, ``defines``.
    """
    defines = {
        **settings.glsl_defines(shading, sampling, MAX_LOBES, level_count),
        **prepared["defines"],
    }
    shader = prepared["shader"]
    transfer = shaders.object_snippets(shader, groups, program="transfer")
    sample_shading = sampling.antialias == settings.Antialias.SAMPLE
    extensions = ("GL_ARB_gpu_shader5",) if sample_shading else ()
    return {
        "object": shaders.assemble(
            "object", target, defines, shaders.object_snippets(shader, groups), extensions
        ),
        "transfer": shaders.assemble("transfer", target, defines, transfer),
        "defines": defines,
    }


def upload_mesh(asset, normal_mapped: bool) -> dict:
    """The mesh as the GPU draws it (the GL object pass, the web page): world frame
    (``geometry.asset_mesh``), and with ``normal_mapped`` the corner tangents of
    ``reference.asset_tangents`` as per-vertex attributes, vertices split where their corners
    disagree (``prtar.materials.texture.split_corners``).

    Parameters
    ----------
    asset : prtar.visibility.Asset
        The precomputed asset.
    normal_mapped : bool
        Whether a part's material has a normal map (tangents are computed and corners split).

    Returns
    -------
    dict
        ``source`` (m,) int, each vertex's vertex in the asset; ``vertices`` (m, 3) float;
        ``normals`` (m, 3) float; ``uvs`` (m, 2) float or None; ``tangents`` (m, 4) float
        (zeros without a normal map); ``faces`` (f, 3) int indexing them.
    """
    vertices, faces, normals, uvs = asset_mesh(asset)
    source = np.arange(len(vertices))
    tangents = np.zeros((len(vertices), 4))
    if normal_mapped:
        if uvs is None:
            raise PrtarError("the normal map needs texture coordinates; the mesh has none")

        corners = asset_tangents(asset, vertices, faces, normals, uvs)  # as the reference
        source, tangents, faces = split_corners(faces, corners)
    return {
        "source": source,
        "vertices": vertices[source],
        "normals": normals[source],
        "uvs": None if uvs is None else uvs[source],
        "tangents": tangents,
        "faces": np.asarray(faces),
    }


class ObjectPass:
    """The GL object pass: the asset's mesh shaded by the PRT programs, one draw per part.

    Parameters
    ----------
    resources : prtar.render.gl.resources.Resources
        The renderer's GL objects, which this pass's buffers and textures join.
    asset : prtar.visibility.Asset
        The layer contract.
    material : Material or prtar.materials.Parts
        One draw per part, each with its own material's program, uniforms and textures.
    tables : dict
        ``{"fh": ..., "cosine": ...}`` texture data (``fh.table_texture_data``).
    shading, sampling : prtar.render.settings.Shading, Sampling
        Resolved settings (``max_components`` draws only the first so many SSDF PCA
        components).
    level_count : int
        The light's number of prefiltered levels.

    Notes
    -----
    The parts share one vertex buffer (position, normal, uv, tangent, coefficients) and one
    index buffer; part i draws its own range of it. A normal-mapped part needs tangents per
    face corner (``prtar.materials.texture.corner_tangents``); vertices whose corners
    disagree are split for the upload (``texture.split_corners``), so the GPU interpolates
    what the reference interpolates."""

    def __init__(
        self,
        resources,
        asset,
        material,
        tables,
        shading: settings.Shading,
        sampling: settings.Sampling,
        level_count,
    ):
        self.resources = resources
        self.shading, self.sampling = shading, sampling
        self.diffuse = diffuse = sampling.diffuse
        components = shading.max_components
        vertices, faces, normals, uvs = asset_mesh(asset)  # world frame, as the reference
        pieces = each(material, len(faces))
        prepared = [glmat.prepare(m) for _, _, m in pieces]
        normal_mapped = any(p["defines"].get("NORMAL_MAP") for p in prepared)
        # a budget of SSDF components: PCA orders them by variance, so the first ones are
        # the best smaller PCA (the reference renders ``truncated_components(asset, k)``)
        keep = None if components is None else max(int(components), 0)
        if normal_mapped:
            # GL 3.3 guarantees 16 vertex inputs: position, normal, uv, transfer and the
            # tangent leave 11 vec4s of coefficients (K ≤ 44) to a normal-mapped material
            keep = min(NORMAL_MAP_MAX_COMPONENTS, keep if keep is not None else 10**9)
        coefficients = np.asarray(asset.coefficients, dtype=np.float32)[:, :keep]
        basis = np.asarray(asset.ssdf_basis)[:keep]
        n, k = coefficients.shape
        groups = coefficient_groups(k)
        self.world_vertices = vertices
        for _, _, m in pieces:
            if uvs is None and m.needs_uv:  # as the reference refuses it, not flat
                raise PrtarError(
                    f"{type(m).__name__} needs texture coordinates and the mesh has "
                    "none (make some with prtar.materials.uv)"
                )
        mesh = upload_mesh(asset, normal_mapped)
        source, faces = mesh["source"], mesh["faces"]
        uvs = np.zeros((len(source), 2)) if mesh["uvs"] is None else mesh["uvs"]
        packed = np.zeros((n, groups * 4), np.float32)
        packed[:, :k] = coefficients
        interleaved = np.hstack(
            [mesh["vertices"], mesh["normals"], uvs, mesh["tangents"], packed[source]]
        ).astype(np.float32)
        vbo = resources.buffer(interleaved)
        ibo = resources.buffer(np.asarray(faces, dtype=np.int32))
        attributes = (
            vbo,
            "3f 3f 2f 4f " + " ".join(["4f"] * groups),
            "in_position",
            "in_normal",
            "in_uv",
            "in_tangent",
            *[f"in_c{i}" for i in range(groups)],
        )
        self.vertex_count = len(source)
        self.transfer = resources.buffer(reserve=self.vertex_count * 12)  # R_d per vertex
        sh_transfer = world_sh_transfer(asset)  # (n, 9) or None
        self.sh_transfer = None if sh_transfer is None else sh_transfer[source]
        self._source = source  # the asset's vertex of each uploaded vertex

        self.depth_program = resources.program(shaders.assemble("depth"))
        self.depth_vao = resources.vertex_array(self.depth_program, [attributes], ibo)
        self.units = TextureUnits()  # the passes' shared textures (also in each part's)
        ssdf_textures(self.units, resources, "ssdf_at", asset.ssdf_mean, basis, asset.resolution)
        self.units.add("fh_table", resources.table(tables["fh"]["values"]))
        self.units.add("cosine_table", resources.table(tables["cosine"]["values"]))

        shared = {
            "specular_aa_variance": SPECULAR_AA_VARIANCE,
            "specular_aa_threshold": SPECULAR_AA_THRESHOLD,
            **table_uniforms("fh", tables["fh"]),
            **table_uniforms("cosine", tables["cosine"]),
        }
        #: each part's (first face, stop face, prepared material)
        self._parts = [(a, b, m) for (a, b, _), m in zip(pieces, prepared, strict=True)]
        #: each part's material textures, uploaded once for every shader variant's draws
        self._textures = [
            {
                name: resources.image(data, m["samplers"][name])
                for name, data in m["textures"].items()
            }
            for m in prepared
        ]
        self._build = {
            "groups": groups,
            "level_count": level_count,
            "attributes": attributes,
            "ibo": ibo,
            "shared": shared,
        }
        self._light = None  # the last update_light's (uniforms, levels texture)
        #: the draws of each shader variant, by its Shading → one draw per part
        self._variants = {}
        #: one draw per part: (first index, index count, program, vertex array, units)
        self.draws = self._draws(shading)
        self.program = self.draws[0][2]
        self.transfer_program = None
        if diffuse == settings.Diffuse.VERTEX:
            transfer_sources = object_sources(
                self._parts[0][2], groups, level_count, shading, sampling
            )["transfer"]
            # R_d does not depend on the material: one capture over every part's vertices
            self.transfer_program = resources.program(transfer_sources, varyings=["out_transfer"])
            self.transfer_vao = resources.vertex_array(self.transfer_program, [attributes])
            set_uniforms(self.transfer_program, shared)

    def _draws(self, variant: settings.Shading) -> list:
        """The draws of one shader variant (the pass's Shading, or another), made once."""
        if variant in self._variants:
            return self._variants[variant]
        b = self._build
        draws = []
        for (first, stop, mat), textures in zip(self._parts, self._textures, strict=True):
            sources = object_sources(mat, b["groups"], b["level_count"], variant, self.sampling)
            program = self.resources.program(sources["object"])
            vao = self.resources.vertex_array(
                program, [b["attributes"], (self.transfer, "3f", "in_transfer")], b["ibo"]
            )
            units = TextureUnits()
            for name, (texture, _) in self.units.items():
                units.add(name, texture)
            for name, texture in textures.items():
                units.add(name, texture)
            set_uniforms(program, {**b["shared"], **mat["uniforms"]})
            if self._light is not None:
                set_uniforms(program, self._light[0])
                units.add("prefiltered_levels", self._light[1])
            draws.append((3 * first, 3 * (stop - first), program, vao, units))
            if first == 0 and variant == self.shading:
                self.defines = sources["defines"]
        self._variants[variant] = draws
        return draws

    @property
    def programs(self) -> list:
        return [d[2] for draws in self._variants.values() for d in draws] + (
            [] if self.transfer_program is None else [self.transfer_program]
        )

    def update_light(
        self,
        light_uniforms: dict,
        levels_texture,
        residual_sh: np.ndarray | None = None,
        bounce: np.ndarray | None = None,
    ) -> None:
        """New light: its uniforms into every program, its levels texture bound by name;
        ``diffuse="vertex"``: R_d at every vertex again (transform feedback); the hybrid term
        from ``residual_sh (9, 3)`` (None: no term) at every vertex, plus the floor's bounce
        irradiance ``bounce (n, 3)`` per asset vertex (``prtar.render.indirect``; None:
        none) — both ride ``in_transfer``."""
        residual = None
        if DEFAULT_HYBRID and residual_sh is not None and self.sh_transfer is not None:
            residual = residual_transfer(self.sh_transfer, residual_sh).astype(np.float32)
        if bounce is not None:
            extra = np.asarray(bounce, dtype=np.float32)[self._source]
            residual = extra if residual is None else residual + extra
        self._light = (light_uniforms, levels_texture)
        self.units.add("prefiltered_levels", levels_texture)
        for draws in self._variants.values():
            for *_, units in draws:
                units.add("prefiltered_levels", levels_texture)
        for prog in self.programs:
            set_uniforms(prog, light_uniforms)
        if self.transfer_program is not None:
            self._update_transfer()
            if residual is not None:
                written = np.frombuffer(self.transfer.read(), np.float32).reshape(-1, 3)
                self.transfer.write((written + residual).tobytes())
        else:
            if residual is None:
                residual = np.zeros((self.vertex_count, 3), np.float32)
            self.transfer.write(np.ascontiguousarray(residual).tobytes())

    def _update_transfer(self) -> None:
        # a headless context has no default framebuffer, and a draw (even one that only
        # captures vertices) needs a complete one bound
        if getattr(self, "_scratch_fbo", None) is None:
            self._scratch_fbo = self.resources.framebuffer(
                [self.resources.renderbuffer((1, 1), dtype="f1")]
            )
        self._scratch_fbo.use()
        self.units.bind(self.transfer_program)
        self.transfer_vao.transform(self.transfer, moderngl.POINTS, vertices=self.vertex_count)

    def draw_depth(self, matrix) -> None:
        """Depth (and α = 1 in a colour target) of the mesh.

        Parameters
        ----------
        matrix : (16,) float
            World → clip, column-major.
        """
        self.depth_program["world_to_clip"].value = matrix
        self.depth_vao.render(moderngl.TRIANGLES)

    def draw(self, matrix, eye, shading: settings.Shading | None = None) -> None:
        """The shaded mesh, part by part.

        Parameters
        ----------
        matrix : (16,) float
            World → clip, column-major.
        eye : (3,) float
            The camera's position, world frame.
        shading : prtar.render.settings.Shading, optional
            Another shader variant than the pass's (e.g. without specular AA for the
            refinement's plain sub-pixel shading).
        """
        eye = tuple(float(v) for v in eye)
        draws = self.draws if shading is None else self._draws(shading)
        for first, count, program, vao, units in draws:
            program["world_to_clip"].value = matrix
            program["eye"].value = eye
            units.bind(program)
            vao.render(moderngl.TRIANGLES, vertices=count, first=first)
