"""An asset's geometry in the world frame, shared by every renderer (numpy, GL, the web
page, validation): the placed mesh, its tangents, the rotation into the asset's own frame,
its SH transfer rotated with it, and the asset cut to fewer PCA components."""

from __future__ import annotations

import dataclasses

import numpy as np

from prtar.lighting.sh import rotation_matrix
from prtar.materials.texture import corner_tangents


def asset_mesh(asset) -> tuple[np.ndarray, np.ndarray, np.ndarray, np.ndarray | None]:
    """World-frame mesh of an asset (``asset.mesh`` or the asset itself holds the arrays).

    Parameters
    ----------
    asset : prtar.visibility.Asset or object
        The asset, or any object with ``vertices``, ``faces``, ``normals``, ``uvs`` (and
        optionally ``mesh``, ``local_to_world``).

    Returns
    -------
    vertices : (n, 3) float
    faces : (f, 3) int
    normals : (n, 3) float
        Unit.
    uvs : (n, 2) float or None
    """
    mesh = getattr(asset, "mesh", asset)
    vertices = np.asarray(mesh.vertices, dtype=float)
    normals = np.asarray(mesh.normals, dtype=float)
    local_to_world = np.asarray(getattr(asset, "local_to_world", np.eye(4)), dtype=float)
    if not np.allclose(local_to_world, np.eye(4)):
        linear = local_to_world[:3, :3]
        vertices = vertices @ linear.T + local_to_world[:3, 3]
        normals = normals @ np.linalg.inv(linear)
        normals /= np.linalg.norm(normals, axis=1, keepdims=True)
    uvs = getattr(mesh, "uvs", None)
    return vertices, np.asarray(mesh.faces), normals, None if uvs is None else np.asarray(uvs)


def asset_tangents(asset, vertices, faces, normals, uvs) -> np.ndarray:
    """World-frame tangents at every face corner (``prtar.materials.texture.corner_tangents``:
    the asset's own glTF TANGENT, rotated with it, else MikkTSpace on the world mesh).

    Parameters
    ----------
    asset : prtar.visibility.Asset
        The asset (its own tangents and ``local_to_world``).
    vertices, faces, normals, uvs : arrays
        :func:`asset_mesh`'s: (n, 3), (f, 3), (n, 3), (n, 2) or None.

    Returns
    -------
    (f, 3, 4) float
        Per corner: xyz and the handedness w.
    """
    own = getattr(asset, "tangents", None)
    if own is not None:
        own = np.asarray(own, dtype=float)
        linear = np.asarray(getattr(asset, "local_to_world", np.eye(4)), dtype=float)[:3, :3]
        xyz = own[:, :3] @ linear.T
        xyz /= np.maximum(np.linalg.norm(xyz, axis=1, keepdims=True), 1e-12)
        own = np.column_stack([xyz, own[:, 3]])
    return corner_tangents(vertices, faces, normals, uvs, own)


def world_to_local_rotation(asset) -> np.ndarray:
    """The rotation (3, 3) from the world into the asset's own frame, where its SSDFs, floor
    receivers and SH transfer vectors live: ``local_to_world``'s linear part less its uniform
    scale, transposed (the identity for an asset that is not placed)."""
    local_to_world = np.asarray(getattr(asset, "local_to_world", np.eye(4)), dtype=float)
    linear = local_to_world[:3, :3]
    return (linear / np.cbrt(np.linalg.det(linear))).T


def world_sh_transfer(asset) -> np.ndarray | None:
    """The asset's SH transfer vectors (``prtar.visibility.transfer``) in the world frame.

    They are projections in the local frame; an asset whose ``local_to_world`` rotates it gets
    them rotated band by band (``prtar.lighting.sh.rotation_matrix``).

    Parameters
    ----------
    asset : prtar.visibility.Asset

    Returns
    -------
    (n, 9) float32 or None
        None when the asset has no SH transfer.
    """
    sh_transfer = getattr(asset, "sh_transfer", None)
    if sh_transfer is None:
        return None
    sh_transfer = np.asarray(sh_transfer, dtype=np.float32)
    local_to_world = np.asarray(getattr(asset, "local_to_world", np.eye(4)), dtype=float)
    if np.allclose(local_to_world, np.eye(4)):
        return sh_transfer
    rotation = world_to_local_rotation(asset).T
    order = int(round(np.sqrt(sh_transfer.shape[1])))
    return (sh_transfer @ rotation_matrix(rotation, order).T).astype(np.float32)


def truncated_components(asset, components: int):
    """The asset with only its first ``components`` SSDF PCA components (a smaller PCA: they
    are ordered by variance) — what ``GLRenderer(max_components=…)`` draws."""
    k = max(int(components), 0)
    return dataclasses.replace(
        asset,
        ssdf_basis=np.asarray(asset.ssdf_basis)[:k],
        coefficients=np.asarray(asset.coefficients)[:, :k],
    )
