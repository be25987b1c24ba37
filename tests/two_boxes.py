"""A two-material object made in the test: a red dielectric box and a blue metal box side by
side in one GLB (trimesh's glTF writer), each box its own glTF primitive and material, with
unshared vertices carrying the face normals (hard edges) and uvs."""

from __future__ import annotations

import numpy as np

#: the two materials (glTF factors, linear): name → (baseColorFactor, metallic, roughness)
BOXES = {
    "red_dielectric": ((0.8, 0.1, 0.1, 1.0), 0.0, 0.5),
    "blue_metal": ((0.1, 0.2, 0.9, 1.0), 1.0, 0.3),
}
#: box edge (file units = metres) and the centres' separation along file x
SIZE, GAP = 0.1, 0.15


def write(path) -> dict:
    """Write the GLB; returns name → file-frame x of the box's centre."""
    import trimesh
    from trimesh.visual.material import PBRMaterial

    scene = trimesh.Scene()
    centres = {}
    for i, (name, (colour, metal, rough)) in enumerate(BOXES.items()):
        box = trimesh.creation.box((SIZE, SIZE, SIZE))
        box.unmerge_vertices()
        x = (i - 0.5) * GAP
        vertices = np.asarray(box.vertices) + [x, 0.0, 0.0]
        normals = np.asarray(box.face_normals).repeat(3, axis=0)
        uv = vertices[:, :2] / SIZE + 0.5
        mesh = trimesh.Trimesh(vertices, box.faces, vertex_normals=normals, process=False)
        mesh.visual = trimesh.visual.TextureVisuals(
            uv=uv,
            material=PBRMaterial(
                name=name,
                baseColorFactor=[int(round(255 * c)) for c in colour],
                metallicFactor=metal,
                roughnessFactor=rough,
            ),
        )
        scene.add_geometry(mesh, geom_name=name)
        centres[name] = x
    scene.export(path, include_normals=True)
    return centres
