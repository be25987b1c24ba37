"""Small synthetic scenes with known visibility, shared by the visibility tests."""

import numpy as np
import pytest
import trimesh


@pytest.fixture
def box_mesh():
    """A 1 m cube standing on the floor, centred on the origin: (vertices, faces)."""
    box = trimesh.creation.box(extents=(1.0, 1.0, 1.0))
    v = np.asarray(box.vertices) + [0.0, 0.0, 0.5]
    return v, np.asarray(box.faces)


@pytest.fixture
def sphere_file(tmp_path):
    """An icosphere (radius 0.5) saved as PLY, +Z up in the file."""
    sphere = trimesh.creation.icosphere(subdivisions=2, radius=0.5)
    path = tmp_path / "sphere.ply"
    sphere.export(path)
    return path
