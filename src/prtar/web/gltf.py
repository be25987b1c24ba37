"""An asset's mesh as glTF 2.0 binary, with its SSDF PCA coefficients as vertex attributes.

Written by trimesh's glTF exporter. The vertex data stay in prtar's world frame (metres,
+Z up, ``docs/architecture.md``), the frame the SSDF directions live in, so the viewer's
shaders use them as they are; the one node carries the rotation +Z up → glTF's +Y up, so a
generic glTF viewer shows the object upright.

Attributes: ``POSITION``, ``NORMAL``, ``TEXCOORD_0`` (when the asset has uvs; prtar's v = 0
is the texture's top row, as glTF's) and ``_SSDF0`` … ``_SSDF{g-1}``: the K coefficients in
VEC4 groups, zero-padded (the GL renderer's ``in_c0`` … layout, ``prtar.render.gl.layout``).
glTF's rule for application attributes is the leading underscore; three.js's GLTFLoader
names them ``_ssdf0`` ….
"""

from __future__ import annotations

import numpy as np
import trimesh

#: +Z up (prtar's world) → +Y up (glTF's): a rotation of −90° about x
Z_UP_TO_Y_UP = np.array(
    [[1.0, 0.0, 0.0, 0.0], [0.0, 0.0, 1.0, 0.0], [0.0, -1.0, 0.0, 0.0], [0.0, 0.0, 0.0, 1.0]]
)


def coefficient_groups(coefficients: np.ndarray) -> np.ndarray:
    """Per-vertex coefficients in VEC4 groups.  (n, K) float → (g, n, 4) float32, g = ⌈K/4⌉"""
    coefficients = np.asarray(coefficients, dtype=np.float32)
    n, k = coefficients.shape
    groups = max(1, -(-k // 4))
    padded = np.zeros((n, groups * 4), np.float32)
    padded[:, :k] = coefficients
    return np.ascontiguousarray(padded.reshape(n, groups, 4).transpose(1, 0, 2))


def asset_glb(
    vertices: np.ndarray,
    faces: np.ndarray,
    normals: np.ndarray,
    uvs: np.ndarray | None,
    coefficients: np.ndarray,
    tangents: np.ndarray | None = None,
) -> bytes:
    """glTF 2.0 binary of a mesh with its SSDF coefficients.

    vertices, normals : (n, 3) float, world frame;  faces : (f, 3) int;  uvs : (n, 2) | None
    coefficients : (n, K) float (radians, the asset's PCA coefficients)
    tangents : (n, 4) float | None — for a normal-mapped material, the tangents the GL
        renderer uses (``prtar.render.gl.objects.upload_mesh``: MikkTSpace or the file's,
        glTF's TANGENT convention), written as ``_TANGENT`` (trimesh writes application
        attributes only)
    """
    vertices = np.asarray(vertices, dtype=np.float32)
    n = len(vertices)
    if np.shape(coefficients)[0] != n:
        raise ValueError(f"coefficients must be ({n}, K), got {np.shape(coefficients)}")
    attributes = {f"_SSDF{i}": g for i, g in enumerate(coefficient_groups(coefficients))}
    if tangents is not None:
        attributes["_TANGENT"] = np.asarray(tangents, dtype=np.float32)
    mesh = trimesh.Trimesh(
        vertices=vertices,
        faces=np.asarray(faces, dtype=np.int64),
        vertex_normals=np.asarray(normals, dtype=np.float32),
        vertex_attributes=attributes,
        process=False,
    )
    if uvs is not None:
        # trimesh keeps OpenGL's v (up) and flips it on export; prtar's v is glTF's already
        uv = np.asarray(uvs, dtype=np.float64).copy()
        uv[:, 1] = 1.0 - uv[:, 1]
        mesh.visual = trimesh.visual.TextureVisuals(uv=uv)
    scene = trimesh.Scene()
    scene.add_geometry(
        mesh, node_name="prtar_object", geom_name="prtar_object", transform=Z_UP_TO_Y_UP
    )
    return scene.export(file_type="glb", include_normals=True)
