"""Visibility precompute (docs/method.md §1, §3): mesh → Embree visibility → SSDF → PCA → asset.

Modules: ``mesh`` (loading and placement), ``raycast`` (Embree occlusion: "is direction d
open from point x"), ``ssdf`` (exact SSDF on the cube grid), ``pca`` (randomized-SVD PCA and
its error figures), ``precompute`` (the chunked pipeline and the floor receiver grid),
``asset`` (the versioned asset file).
"""

from prtar.visibility.asset import Asset, load
from prtar.visibility.mesh import Mesh, load_mesh
from prtar.visibility.precompute import floor_grid, precompute
from prtar.visibility.raycast import Occluder

__all__ = ["Asset", "Mesh", "Occluder", "floor_grid", "load", "load_mesh", "precompute"]
