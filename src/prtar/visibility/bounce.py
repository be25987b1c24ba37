"""The floor and the object seen from the object: which floor regions and which parts of the
object each vertex sees, and how much (the bounce light of global illumination,
``prtar.render.indirect``; its accuracy and cost: docs/accuracy.md, "Global illumination",
docs/benchmarks.md, "The floor-bounce rays").

A Lambertian floor z = 0 of albedo ρ_f, lit by the room and shadowed by the object, has
radiance L_f(x) = ρ_f/π · E · r(x) (E the unshadowed irradiance, the same at every floor
point under distant light; r the object's shadow ratio, ``prtar.visibility.floor``). A vertex
x with normal n receives from it the irradiance

    E_b(x) = ∫_{ω_z < 0} V_x(ω) max(0, n·ω) L_f(hit(x, ω)) dω
           ≈ Σ_c W[x, c] L_f(c)                                                   (n, 3)

where hit(x, ω) is where the ray meets the floor and W[x, c] is the cosine-weighted solid
angle of the open directions of the asset's cube-map grid whose rays land in floor cell c.
Likewise it receives from the object's own surface, of radiance L_o at its vertices,

    E_o(x) ≈ Σ_y F[x, y] L_o(y)                                                   (n, 3)

F[x, y] the cosine-weighted solid angle of the directions whose rays meet a face with corner
y, weighted by the hit's barycentric coordinate of y (:func:`corner_weights`). One
intersection ray per grid direction in front of the vertex's tangent plane answers both
(:func:`bounce_weights`): a ray that meets the object feeds F, one below the horizon that
reaches the floor (its length ends there) feeds W. The vertex pass's visibility closes every
direction below the horizon without a ray (the floor rule of ``raycast.Occluder``), so these
rays are their own.

The cells are blocks of ``stride`` × ``stride`` floor receivers (the receiver grid of
``prtar.visibility.floor``), so that a cell's radiance is the mean of its receivers' ratio
(:func:`cell_of_receivers`); hits beyond the receiver grid go to one last cell, where the
floor is unshadowed (the renderers fade the ratio to 1 towards the grid's edge). W and F are
sparse, kept as CSR arrays in the asset (``floor_bounce_*``, ``object_bounce_*``).
"""

from __future__ import annotations

import numpy as np
from scipy import sparse

from prtar.sg import grids

#: Receivers per floor cell along each axis: 128² receivers → 64² cells (and the one beyond
#: the grid); a cell near the object is ~1/16 of its footprint across. The cells'
#: piecewise-constant radiance is the weights' main error against brute-force quadrature, near
#: the contact shadow, and shrinks with the cell as the nonzeros grow (the trade:
#: docs/accuracy.md, "The floor's bounce light onto the object").
STRIDE = 2
#: The floor rays' direction grid is this share of the asset's R (at least 4): the bounce is
#: a cosine-weighted integral of a smooth radiance, which a coarser grid than the vertex
#: pass's resolves (against brute force the cells' binning, not the grid, is the larger
#: error), with (3/8)² as many directions: R = 32 → 12.
RESOLUTION_SHARE = 3 / 8


def resolution_for(resolution: int) -> int:
    """The floor rays' grid R for an asset of grid R (:data:`RESOLUTION_SHARE`)."""
    return max(4, int(round(int(resolution) * RESOLUTION_SHARE)))


def asset_arrays(weights, stride: int = STRIDE) -> dict:
    """The asset's fields of a floor-bounce weight matrix.

    Parameters
    ----------
    weights : scipy.sparse.csr_matrix (n, cells + 1) or None
        The weights; None: an asset without the floor bounce.
    stride : int
        Receivers per floor cell along each axis.

    Returns
    -------
    dict
        ``floor_bounce_indptr`` (n + 1,) int64, ``floor_bounce_indices`` (z,) int32,
        ``floor_bounce_weights`` (z,) float32 and ``floor_bounce_stride``.
    """
    if weights is None:
        return {}
    weights = weights.tocsr()
    weights.sort_indices()
    return {
        "floor_bounce_indptr": np.asarray(weights.indptr, np.int64),
        "floor_bounce_indices": np.asarray(
            weights.indices, np.uint16 if weights.shape[1] <= 1 << 16 else np.int32
        ),
        "floor_bounce_weights": np.asarray(weights.data, np.float16),
        "floor_bounce_stride": int(stride),
    }


def weight_matrix(indptr, indices, weights, floor_shape, stride: int = STRIDE):
    """The CSR matrix of an asset's arrays (:func:`asset_arrays`).

    Parameters
    ----------
    indptr : (n + 1,) int
        CSR row pointers.
    indices : (z,) int
        Column (cell) indices.
    weights : (z,) float
        The weights.
    floor_shape : (2,) int
        The receiver grid (gy, gx).
    stride : int
        Receivers per floor cell along each axis.

    Returns
    -------
    scipy.sparse.csr_matrix (n, cells + 1)
        The weight matrix (the last column: the cell beyond the grid).
    """
    cy, cx = cell_shape(floor_shape, stride)
    n = len(indptr) - 1
    return sparse.csr_matrix(
        (
            np.asarray(weights, np.float32),
            np.asarray(indices, np.int32),
            np.asarray(indptr, np.int64),
        ),
        shape=(n, cy * cx + 1),
    )


def object_arrays(object_weights, floor_object_weights) -> dict:
    """The asset's fields of the object's interreflection weights F and of the receivers'
    weights G.

    Parameters
    ----------
    object_weights : scipy.sparse.csr_matrix (n, n) or None
        F; None when not computed.
    floor_object_weights : scipy.sparse.csr_matrix (p, n) or None
        G; None when not computed.

    Returns
    -------
    dict
        ``object_bounce_indptr`` (n + 1,) int64, ``object_bounce_indices`` (z,) uint16
        (int32 beyond 65,536 vertices), ``object_bounce_weights`` (z,) float16 (a ray's
        weight is ≥ 1e-4 sr at the bounce grids' R, well inside float16's normal range), and
        ``floor_object_*`` the same for G.
    """
    out = {}
    for prefix, matrix in (
        ("object_bounce", object_weights),
        ("floor_object", floor_object_weights),
    ):
        if matrix is None:
            continue
        matrix = matrix.tocsr()
        matrix.sort_indices()
        out[f"{prefix}_indptr"] = np.asarray(matrix.indptr, np.int64)
        wide = matrix.shape[1] > 1 << 16
        out[f"{prefix}_indices"] = np.asarray(matrix.indices, np.int32 if wide else np.uint16)
        out[f"{prefix}_weights"] = np.asarray(matrix.data, np.float16)
    return out


def vertex_matrix(indptr, indices, weights, vertices: int):
    """The CSR matrix of :func:`object_arrays`' arrays.

    Parameters
    ----------
    indptr : (rows + 1,) int
        CSR row pointers.
    indices : (z,) int
        Vertex indices.
    weights : (z,) float
        The weights.
    vertices : int
        Columns.

    Returns
    -------
    scipy.sparse.csr_matrix (rows, vertices) float32
        The weight matrix.
    """
    return sparse.csr_matrix(
        (
            np.asarray(weights, np.float32),
            np.asarray(indices, np.int32),
            np.asarray(indptr, np.int64),
        ),
        shape=(len(indptr) - 1, int(vertices)),
    )


def cell_shape(floor_shape, stride: int = STRIDE) -> tuple[int, int]:
    """(cy, cx) floor cells over a (gy, gx) receiver grid."""
    gy, gx = (int(v) for v in floor_shape)
    s = int(stride)
    return -(-gy // s), -(-gx // s)


def cell_of_receivers(floor_shape, stride: int = STRIDE) -> np.ndarray:
    """The floor cell of each receiver, row-major.

    Parameters
    ----------
    floor_shape : (2,) int
        The receiver grid (gy, gx).
    stride : int
        Receivers per floor cell along each axis.

    Returns
    -------
    (gy·gx,) int64
        Cell indices in [0, cy·cx).
    """
    gy, gx = (int(v) for v in floor_shape)
    _, cx = cell_shape(floor_shape, stride)
    rows, cols = np.meshgrid(np.arange(gy), np.arange(gx), indexing="ij")
    return ((rows // stride) * cx + cols // stride).ravel().astype(np.int64)


def _axis_nearest(x: np.ndarray, positions: np.ndarray) -> np.ndarray:
    """Index of the receiver nearest ``x`` along one axis, −1 beyond half a spacing out."""
    g = len(positions)
    if g == 1:
        return np.zeros(len(x), np.int64)
    edges = np.concatenate(
        [
            [positions[0] - (positions[1] - positions[0]) / 2],
            (positions[1:] + positions[:-1]) / 2,
            [positions[-1] + (positions[-1] - positions[-2]) / 2],
        ]
    )
    index = np.searchsorted(edges, x, side="right") - 1
    return np.where((index >= 0) & (index < g), index, -1)


def hit_cells(
    hits: np.ndarray, floor_points: np.ndarray, floor_shape, stride: int = STRIDE
) -> np.ndarray:
    """The floor cell of floor points: their nearest receiver's, or cy·cx (the cell
    beyond the grid) outside it.

    Parameters
    ----------
    hits : (m, 2) or (m, 3) float
        Floor points (x, y[, 0]).
    floor_points : (gy·gx, 3) float
        The receivers, row-major.
    floor_shape : (2,) int
        The receiver grid (gy, gx).
    stride : int
        Receivers per floor cell along each axis.

    Returns
    -------
    (m,) int64
        Cell indices in [0, cy·cx].
    """
    gy, gx = (int(v) for v in floor_shape)
    cy, cx = cell_shape(floor_shape, stride)
    grid = np.asarray(floor_points, dtype=float).reshape(gy, gx, 3)
    col = _axis_nearest(np.asarray(hits[:, 0], float), grid[0, :, 0])
    row = _axis_nearest(np.asarray(hits[:, 1], float), grid[:, 0, 1])
    inside = (col >= 0) & (row >= 0)
    return np.where(inside, (row // stride) * cx + col // stride, cy * cx).astype(np.int64)


def lower_directions(resolution: int) -> tuple[np.ndarray, np.ndarray]:
    """The grid directions below the horizon and their solid angles.

    Parameters
    ----------
    resolution : int
        The cube grid's R.

    Returns
    -------
    indices : (l,) int64
        Into the flat grid (6R² directions).
    solid_angles : (l,) float64
        Their solid angles, sr.
    """
    directions = grids.cube_directions(resolution).reshape(-1, 3)
    index = np.flatnonzero(directions[:, 2] < 0)
    return index, grids.cube_solid_angles(resolution).reshape(-1)[index].astype(np.float64)


def corner_weights(
    owner: np.ndarray,
    face: np.ndarray,
    barycentric: np.ndarray,
    weight: np.ndarray,
    directions: np.ndarray,
    faces: np.ndarray,
    vertex_normals: np.ndarray,
    shape: tuple[int, int],
):
    """The sparse matrix that gathers the object's radiance along rays that hit it.

    A ray of weight w (its cosine-weighted solid angle) from point ``owner`` that meets face
    f at barycentric (b0, b1, b2) sees the radiance interpolated from f's corners, so it adds
    w·b_k to entry (owner, corner k). A ray that meets a face from behind (the interpolated
    vertex normal facing away from the ray's origin) sees the inside of the surface and adds
    nothing.

    Parameters
    ----------
    owner : (h,) int
        The row (point) each hit ray belongs to.
    face : (h,) int
        The face it meets.
    barycentric : (h, 3) float
        Where on the face.
    weight : (h,) float
        Its cosine-weighted solid angle (sr).
    directions : (h, 3) float
        Its direction.
    faces : (f, 3) int
        The mesh's faces.
    vertex_normals : (n, 3) float
        The mesh's unit vertex normals.
    shape : (rows, n)
        The matrix's shape.

    Returns
    -------
    scipy.sparse.csr_matrix
        ``shape`` float32 (sr), duplicates summed.
    """
    corners = np.asarray(faces, np.int64)[np.asarray(face, np.int64)]  # (h, 3)
    bary = np.asarray(barycentric, np.float64)
    normal = np.einsum("hk,hkc->hc", bary, np.asarray(vertex_normals, np.float64)[corners])
    front = np.einsum("hc,hc->h", normal, np.asarray(directions, np.float64)) < 0
    values = (np.asarray(weight, np.float64)[front, None] * bary[front]).ravel()
    rows = np.repeat(np.asarray(owner, np.int64)[front], 3)
    matrix = sparse.coo_matrix(
        (values, (rows, corners[front].ravel())), shape=shape, dtype=np.float64
    ).tocsr()
    matrix.sum_duplicates()
    matrix.eliminate_zeros()
    return matrix.astype(np.float32)


def bounce_weights(
    occluder,
    points: np.ndarray,
    normals: np.ndarray,
    resolution: int,
    floor_points: np.ndarray | None,
    floor_shape,
    faces: np.ndarray | None = None,
    vertex_normals: np.ndarray | None = None,
    stride: int = STRIDE,
):
    """W and F for points on the object (module docstring): one intersection ray along every
    open grid direction in front of the point's tangent plane, those below the horizon ending
    on the floor. A ray that meets the object feeds F (:func:`corner_weights`), one below the
    horizon that reaches the floor feeds W.

    Parameters
    ----------
    occluder : prtar.visibility.raycast.Occluder
        The object's Embree scene.
    points, normals : (m, 3) float
        Vertices on or above the floor, unit normals.
    resolution : int
        The cube-map grid's R (6R² directions).
    floor_points : (gy·gx, 3) float or None
        The floor receivers, row-major; ``floor_shape`` (gy, gx). None: no floor (no W, and
        the rays below the horizon go on to infinity).
    faces : (f, 3) int, optional
        The object's faces (None: no F).
    vertex_normals : (n, 3) float, optional
        The object's vertex normals, with ``faces``.

    Returns
    -------
    W : scipy.sparse.csr_matrix or None
        (m, cy·cx + 1) float32, steradians (cosine-weighted).
    F : scipy.sparse.csr_matrix or None
        (m, n) float32, steradians (cosine-weighted) per object vertex.
    """
    from prtar.visibility._ray_kernel import select_hemisphere_rays

    floor = floor_points is not None and len(floor_points) > 0
    points = np.ascontiguousarray(points, dtype=np.float64)
    normals = np.ascontiguousarray(normals, dtype=np.float64)
    dirs = np.ascontiguousarray(grids.cube_directions(resolution).reshape(-1, 3))
    solid = grids.cube_solid_angles(resolution).reshape(-1).astype(np.float64)
    cap = len(points) * len(dirs)
    origins, ray_dirs = np.empty((cap, 3), np.float32), np.empty((cap, 3), np.float32)
    lengths, weights = np.empty(cap, np.float32), np.empty(cap, np.float64)
    owner, which = np.empty(cap, np.int64), np.empty(cap, np.int64)
    count = select_hemisphere_rays(
        points, normals, dirs, solid, float(occluder.offset), floor, origins, ray_dirs,
        lengths, weights, owner, which,
    )  # fmt: skip
    origins, ray_dirs, lengths = origins[:count], ray_dirs[:count], lengths[:count]
    weights, owner, which = weights[:count], owner[:count], which[:count]
    face, bary = occluder.intersect(origins, ray_dirs, lengths)
    hit = face >= 0
    floor_matrix = object_matrix = None
    if floor:
        cy, cx = cell_shape(floor_shape, stride)
        down = ~hit & (ray_dirs[:, 2] < 0)
        ends = origins[down, :2] + lengths[down, None] * ray_dirs[down, :2]
        cells = hit_cells(ends, floor_points, floor_shape, stride)
        floor_matrix = sparse.coo_matrix(
            (weights[down], (owner[down], cells)),
            shape=(len(points), cy * cx + 1),
            dtype=np.float64,
        ).tocsr()  # duplicates summed
        floor_matrix.sum_duplicates()
        floor_matrix = floor_matrix.astype(np.float32)
    if faces is not None:
        object_matrix = corner_weights(
            owner[hit], face[hit], bary[hit], weights[hit], ray_dirs[hit], faces,
            vertex_normals, (len(points), len(vertex_normals)),
        )  # fmt: skip
    return floor_matrix, object_matrix
