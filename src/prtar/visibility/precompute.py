"""The offline pipeline: mesh → visibility → SSDF → PCA → :class:`Asset` (``docs/method.md``).

The floor receiver grid is ray cast first and kept as its exact occlusion
(``prtar.visibility.floor``: runs of blocked directions, no SSDF; always in this process).
The vertices are processed in chunks: Embree ray
casting in the calling thread (embreex holds the GIL), the SSDFs of earlier chunks in
worker threads at the same time (the numba kernel releases the GIL), so both cores work.
SSDFs are kept as float32, or beyond 1 GiB as float16 (angles to ~1e-3 rad, well under the
0.049 rad texel pitch at R = 32: 12 KiB per point, 1.2 GB for 100k vertices) — the only
O(n · 6R²) memory. Under a memory budget (``memory``) rows that would take more than a
quarter of it stream to chunk files on disk instead (:mod:`prtar.visibility.store`) and the
PCA reads them back chunk by chunk; with a Dask client (``client``) the chunks are computed
and compressed on the cluster's workers (:mod:`prtar.visibility.cluster`). What runs where,
and the measured curves: docs/scaling.md.
"""

from __future__ import annotations

import dataclasses
import time
from contextlib import ExitStack
from contextlib import nullcontext as _null

import numpy as np
from rich.console import Console
from rich.progress import (
    BarColumn,
    MofNCompleteColumn,
    Progress,
    TextColumn,
    TimeElapsedColumn,
    TimeRemainingColumn,
)
from scipy import sparse

from prtar.visibility import bounce, cluster, store
from prtar.visibility import pca as pca_
from prtar.visibility.asset import Asset
from prtar.visibility.floor import floor_pass
from prtar.visibility.mesh import Mesh
from prtar.visibility.raycast import Occluder
from prtar.visibility.rows import CHUNK, visibility_ssdf
from prtar.visibility.transfer import sh_transfer, visibility_sample

#: Default floor receiver: a square grid reaching FLOOR_EXTENT × the footprint's larger
#: half-size from its centre, FLOOR_RESOLUTION points a side, spaced finely near the object
#: and coarsely far from it (:func:`floor_grid`; the renderers fade the ratio to 1 at its
#: edge). Measured against Mitsuba direct (bunny, 192², 256 spp, prtar validate; floor-ratio
#: MAE in red, studio / sunset / city): a uniform 96² grid of extent 3 cut the low sunset
#: sun's long shadow (0.0072 / 0.0124 / 0.0020); extent 12, which keeps the fade beyond the
#: 4 object heights the validation's floor region covers, at 96² and a = 0.25 blurred the
#: studio lamps' mid-range shadows (0.0089 / 0.0027 / 0.0019); at 128², a = 1/3:
#: 0.0066 / 0.0026 / 0.0018 (Mitsuba's own noise 0.0008 / 0.0022 / 0.0015), for twice the
#: floor pass's rays.
FLOOR_EXTENT = 12.0
FLOOR_RESOLUTION = 128
#: Share of the grid's half-size that the spacing at its centre stands for: positions
#: t = s (a + (1 − a)|s|) for uniform s ∈ [−1, 1], so the spacing near the object is
#: a × extent / resolution × 2 (a = 1/3 at extent 12 and 128²: the 3/96 × 2 of the uniform
#: extent-3 grid it replaced) and grows 5× to the edge, where shadows are soft.
FLOOR_LINEAR_SHARE = 1.0 / 3.0


def floor_grid(
    vertices: np.ndarray,
    extent: float = FLOOR_EXTENT,
    resolution: int = FLOOR_RESOLUTION,
    linear_share: float = FLOOR_LINEAR_SHARE,
) -> tuple[np.ndarray, tuple[int, int]]:
    """Floor receiver points on z = 0 around the footprint (a rectilinear square grid).

    Parameters
    ----------
    vertices : (n, 3) float
        The mesh's vertices, metres.
    extent : float
        How far the square reaches, in the footprint's larger half-size.
    resolution : int
        g, the points along each side.
    linear_share : float
        a, the share of the half-size the spacing at the centre stands for.

    Returns
    -------
    points : (g², 3) float
        Row-major over (y, x), z = 0.
    shape : (int, int)
        (g, g).

    Notes
    -----
    The square is centred on the footprint's bounding box and reaches ``extent`` × its larger
    half-size from the centre on each side. Along each axis the points sit at
    t = s (a + (1 − a)|s|) of the half-size for the cell centres s of a uniform grid over
    [−1, 1] (a = ``linear_share``; 1 gives a uniform grid): fine near the object, coarse far.
    """
    lo, hi = vertices[:, :2].min(axis=0), vertices[:, :2].max(axis=0)
    centre = (lo + hi) / 2
    half = extent * float(np.max(hi - lo)) / 2
    g = int(resolution)
    a = float(linear_share)
    if not 0.0 < a <= 1.0:
        raise ValueError(f"linear_share must be in (0, 1], got {linear_share}")
    s = (np.arange(g) + 0.5) / g * 2.0 - 1.0
    c = s * (a + (1.0 - a) * np.abs(s))
    y, x = np.meshgrid(centre[1] + half * c, centre[0] + half * c, indexing="ij")
    points = np.stack([x.ravel(), y.ravel(), np.zeros(g * g)], axis=1)
    return points, (g, g)


def progress_display(enabled: bool, label: str = "visibility", terminal_only: bool = False):
    """The rich progress display of precompute runs (stderr: stdout keeps the summaries).

    Parameters
    ----------
    enabled : bool
        False: a display that shows nothing.
    label : str
        A bold word before each task's description.
    terminal_only : bool
        Show it only when stderr is a terminal (a log, or a failed run's one-line error,
        then gets no frozen bar).
    """
    console = Console(stderr=True)
    enabled = enabled and (console.is_terminal or not terminal_only)
    return Progress(
        TextColumn(
            f"[bold]{label}[/] {{task.description}}" if label else "[bold]{task.description}"
        ),
        BarColumn(),
        MofNCompleteColumn(),
        TimeElapsedColumn(),
        TextColumn("ETA"),
        TimeRemainingColumn(),
        disable=not enabled,
        transient=False,
        console=console,
    )


def _timed_fit(x, components, error_target):
    t, c = time.perf_counter(), time.thread_time()  # BLAS single-threaded: this thread
    return (
        pca_.fit(x, components, error_target),
        time.perf_counter() - t,
        time.thread_time() - c,
    )


def _rows(n: int, d: int, memory: int | None, scratch: str | None):
    """Where n SSDF rows go under the budget: an array, or a RowStore (closed by the caller)."""
    holding = store.plan(n, d, memory, store.FLOAT32_LIMIT_BYTES)
    if holding.out_of_core:
        return store.RowStore(n, d, holding.dtype, holding.rows_per_file, scratch)
    return np.empty((n, d), dtype=holding.dtype)


def _close(rows) -> None:
    if isinstance(rows, store.RowStore):
        rows.close()


def _bounce_chunk(occluder, mesh, resolution, floor_points, floor_shape, start, stop):
    """W and F of vertices ``start:stop`` (``bounce.bounce_weights`` on the bounce grid;
    W None without a floor)."""
    with_floor = floor_points is not None and len(floor_points) > 0
    sl = slice(start, stop)
    return bounce.bounce_weights(
        occluder,
        mesh.vertices[sl],
        mesh.normals[sl],
        bounce.resolution_for(resolution),
        floor_points if with_floor else None,
        floor_shape,
        mesh.faces,
        mesh.normals,
    )


def _stack_bounce(pieces):
    """The chunks' (W, F) stacked into the whole mesh's: CSR each, or None."""
    if not pieces:
        return None, None
    weights = None
    if pieces[0][0] is not None:
        weights = sparse.vstack([p[0] for p in pieces], format="csr")
    return weights, sparse.vstack([p[1] for p in pieces], format="csr")


def _passes_local(
    occluder,
    mesh,
    resolution,
    components,
    error_target,
    chunk,
    advance,
    memory,
    scratch,
    floor_points=None,
    floor_shape=None,
):
    """The vertex pass and its PCA in this process (module docstring).

    floor_points, floor_shape : the receiver grid, for the floor-bounce weights (None: none)
    returns : vertex fit, (SH transfer vectors (n, 9), the visibility sample: indices, bits)
    (``prtar.visibility.transfer``, both from the exact SSDF rows), timings (see
    ``precompute``), wall seconds after the last ray, rows_info, the floor-bounce weights
    and the interreflection weights (``prtar.visibility.bounce``: W CSR (n, cells + 1) or None
    without a floor, F CSR (n, n))
    """
    n = len(mesh.vertices)
    d = 6 * resolution**2
    embree0, rays0 = occluder.embree_seconds, occluder.rays_cast
    with ExitStack() as cleanup:  # the chunk files go at the end, even on an error
        t = time.perf_counter()
        vertex_rows = _rows(n, d, memory, scratch)
        cleanup.callback(_close, vertex_rows)
        pieces = []  # the floor-bounce and interreflection weights of each chunk
        bounce_rays = [0]

        def also(start, stop):
            before = occluder.rays_cast
            pieces.append(
                _bounce_chunk(occluder, mesh, resolution, floor_points, floor_shape, start, stop)
            )
            bounce_rays[0] += occluder.rays_cast - before

        _, t_vertex = visibility_ssdf(
            occluder,
            mesh.vertices,
            mesh.normals,
            resolution,
            chunk,
            advance,
            out=vertex_rows,
            also=also,
        )
        t_vertex["wall"] = time.perf_counter() - t
        t_last = time.perf_counter()
        fit, t_pca, c_pca = _timed_fit(vertex_rows, components, error_target)
        t = time.perf_counter()
        transfer = sh_transfer(vertex_rows, mesh.normals, resolution)
        sample = visibility_sample(vertex_rows)
        t_transfer = time.perf_counter() - t
        t_tail = time.perf_counter() - t_last
    t_vertex.update(
        embree=occluder.embree_seconds - embree0,
        rays_cast=occluder.rays_cast - rays0 - bounce_rays[0],
        floor_bounce_rays=bounce_rays[0],
        pca=t_pca,
        pca_cpu=c_pca,
        sh_transfer=t_transfer,
    )
    rows_info = {
        "out_of_core": isinstance(vertex_rows, store.RowStore),
        "ssdf_dtype": str(vertex_rows.dtype),
        "chunk_files": vertex_rows.files if isinstance(vertex_rows, store.RowStore) else 0,
    }
    weights, object_weights = _stack_bounce(pieces)
    return fit, (transfer, sample), t_vertex, t_tail, rows_info, (weights, object_weights)


def precompute(
    mesh: Mesh,
    resolution: int = 32,
    components: int | None = None,
    error_target: float = pca_.DEFAULT_ERROR_TARGET,
    floor: bool = True,
    floor_extent: float = FLOOR_EXTENT,
    floor_resolution: int = FLOOR_RESOLUTION,
    chunk: int = CHUNK,
    progress=True,
    memory: int | None = None,
    scratch: str | None = None,
    client=None,
) -> Asset:
    """Build the asset of a placed mesh. ``asset.info`` holds the figures and the timing
    split (seconds: rays, ssdf, pca — ssdf overlaps rays; pca_tail is the wall time after
    the last ray — and wall).

    Parameters
    ----------
    mesh : Mesh
        The placed mesh (``load_mesh``).
    resolution : int
        The visibility cube map's resolution per face.
    components : int, optional
        The PCA's K fixed; None: chosen by ``error_target``.
    error_target : float
        The PCA's target SSDF error, radians.
    floor : bool
        Also precompute the floor receiver grid's visibility.
    floor_extent, floor_resolution : float, int
        The floor grid (:func:`floor_grid`).
    chunk : int
        Vertices per chunk of the ray casting and SSDF passes.
    progress : bool or callable
        True (a progress bar on stderr), False, or a callable ``(points_done)`` called as
        points finish (a batch's shared display).
    memory : int, optional
        Budget in bytes for the SSDF rows (None: all in memory, as before): rows that would
        take more than ``store.IN_MEMORY_SHARE`` of it go to chunk files in ``scratch``.
    scratch : str, optional
        A folder for the chunk files (default the system's temporary folder), removed at the
        end.
    client : distributed.Client, optional
        The passes and PCAs run on its cluster (:mod:`prtar.visibility.cluster`); ``memory``
        and ``scratch`` are then the workers' own.

    Returns
    -------
    Asset
        With ``info`` as above.
    """
    wall = time.perf_counter()
    if floor:
        floor_points, floor_shape = floor_grid(mesh.vertices, floor_extent, floor_resolution)
    else:
        floor_points, floor_shape = np.zeros((0, 3)), (0, 0)
    n, p = len(mesh.vertices), len(floor_points)
    d = 6 * resolution**2

    bar = progress_display(progress is True) if not callable(progress) else None
    with bar if bar is not None else _null():
        if bar is not None:
            # one bar per pass, so that floor points are not counted as vertices
            tasks = {"floor": bar.add_task("floor points", total=p)} if p else {}
            tasks["vertices"] = bar.add_task("vertices", total=n)
            current = ["floor" if p else "vertices"]

            def advance(count):
                bar.advance(tasks[current[0]], count)
        else:
            current = [None]
            advance = progress if callable(progress) else None
        # the floor receivers' occlusion, here in every case (rays only: the object seen
        # from the floor is a small cone)
        occluder = Occluder(mesh.vertices, mesh.faces, floor=floor)
        t, c = time.perf_counter(), time.thread_time()
        floor_indptr, floor_runs, _ = floor_pass(
            occluder, floor_points, resolution, 4 * chunk, advance
        )
        # the object's bounce light onto the receivers: G on the bounce rays' coarser grid
        # (a smooth cosine-weighted integral, as the floor's bounce onto the object)
        object_rays = occluder.rays_cast
        _, _, floor_object = floor_pass(
            occluder,
            floor_points,
            bounce.resolution_for(resolution),
            4 * chunk,
            None,
            mesh.faces,
            mesh.normals,
        )
        object_rays = occluder.rays_cast - object_rays
        t_floor = {"rays": time.perf_counter() - t, "rays_cpu": time.thread_time() - c}
        t_floor.update(
            wall=t_floor["rays"],
            embree=occluder.embree_seconds,
            rays_cast=occluder.rays_cast - object_rays,
        )
        current[0] = "vertices"
        if client is None:
            fit, (transfer, sample), t_vertex, t_tail, rows_info, (weights, object_weights) = (
                _passes_local(
                    occluder,
                    mesh,
                    resolution,
                    components,
                    error_target,
                    chunk,
                    advance,
                    memory,
                    scratch,
                    floor_points if floor else None,
                    floor_shape,
                )
            )
        else:
            fit, t_vertex, t_tail, rows_info = cluster.passes(
                client, mesh, floor, resolution, components, error_target, advance
            )
            # the rows stay on the workers: no SH transfer (no hybrid term) for such an asset
            transfer, sample = None, (None, None)
            t_vertex["sh_transfer"] = 0.0
            # the bounce rays here, in this process's Embree scene (a fifth of the vertex
            # pass's rays, on the coarser grid)
            before, pieces = occluder.rays_cast, []
            for start in range(0, n, chunk):
                stop = min(start + chunk, n)
                pieces.append(
                    _bounce_chunk(
                        occluder,
                        mesh,
                        resolution,
                        floor_points if floor else None,
                        floor_shape,
                        start,
                        stop,
                    )  # fmt: skip
                )
            weights, object_weights = _stack_bounce(pieces)
            t_vertex["floor_bounce_rays"] = occluder.rays_cast - before
    # float16 coefficients where they still meet the target (pca.compact)
    fit = pca_.compact(fit, error_target)

    info = {
        "source": mesh.source,
        "units": "metres",
        "source_to_local": mesh.source_to_local,
        "floor": bool(floor),
        "floor_extent": float(floor_extent),
        "error_target_rad": float(error_target),
        "components_forced": components,
        "rms_error_rad": fit.rms_error,
        "sign_flips": fit.sign_flips,
        "floor_runs": int(len(floor_runs)),
        "floor_bounce_nonzeros": 0 if weights is None else int(weights.nnz),
        "object_bounce_nonzeros": 0 if object_weights is None else int(object_weights.nnz),
        "floor_object_nonzeros": 0 if floor_object is None else int(floor_object.nnz),
        "coefficient_dtype": str(fit.coefficients.dtype),
        "memory_budget_bytes": memory,
        **rows_info,
        "rays": int(t_vertex["rays_cast"] + t_floor["rays_cast"]),
        "vertex_rays": int(t_vertex["rays_cast"]),
        "floor_bounce_rays": int(t_vertex.get("floor_bounce_rays", 0)),
        "floor_object_rays": int(object_rays),
        "directions_total": int((n + p) * d),
        "timings_s": {
            "rays": t_vertex["rays"] + t_floor["rays"],
            "embree": t_vertex["embree"] + t_floor["embree"],
            "ssdf": t_vertex["ssdf"],
            "pca": t_vertex["pca"],
            "pca_tail": t_tail,
            "sh_transfer": t_vertex["sh_transfer"],
            "wall": time.perf_counter() - wall,
            "rays_cpu": t_vertex["rays_cpu"] + t_floor["rays_cpu"],
            "ssdf_cpu": t_vertex["ssdf_cpu"],
            "pca_cpu": t_vertex["pca_cpu"],
        },
        # the same split for the two passes (the vertex pass's wall = its rays + the last
        # SSDF chunk; the floor pass, first, is rays only)
        "vertex_timings_s": {
            k: v for k, v in t_vertex.items() if k not in ("rays_cast", "floor_bounce_rays")
        },
        "floor_timings_s": {k: v for k, v in t_floor.items() if k != "rays_cast"},
    }
    return Asset(
        vertices=mesh.vertices.astype(np.float32),
        faces=mesh.faces.astype(np.int32),
        normals=mesh.normals.astype(np.float32),
        uvs=None if mesh.uvs is None else mesh.uvs.astype(np.float32),
        parts=[dataclasses.replace(part) for part in mesh.parts],
        tangents=None if mesh.tangents is None else mesh.tangents.astype(np.float32),
        local_to_world=np.eye(4),
        resolution=int(resolution),
        ssdf_mean=fit.mean,
        ssdf_basis=fit.basis,
        coefficients=fit.coefficients,
        floor_points=floor_points.astype(np.float32),
        floor_shape=floor_shape,
        floor_run_indptr=floor_indptr,
        floor_runs=floor_runs,
        info=info,
        sh_transfer=transfer,
        visibility_sample=sample[0],
        visibility_sample_bits=sample[1],
        **bounce.asset_arrays(weights),
        **bounce.object_arrays(object_weights, floor_object),
    )
