"""The offline pipeline: mesh → visibility → SSDF → PCA → :class:`Asset` (``docs/method.md``).

The floor receiver grid is ray cast first and kept as its exact occlusion
(``prtar.visibility.floor``: runs of blocked directions, no SSDF). The vertices are processed
in chunks: Embree ray
casting in the calling thread (embreex holds the GIL), the SSDFs of earlier chunks in
worker threads at the same time (the numba kernel releases the GIL), so both cores work.
SSDFs are kept as float32, or beyond 1 GiB as float16 (angles to ~1e-3 rad, well under the
0.049 rad texel pitch at R = 32: 12 KiB per point, 1.2 GB for 100k vertices) — the only
O(n · 6R²) memory.
"""

from __future__ import annotations

import threading
import time
from concurrent.futures import ThreadPoolExecutor

import numpy as np

from prtar.sg import grids
from prtar.visibility import pca as pca_
from prtar.visibility.asset import Asset
from prtar.visibility.floor import floor_occlusion
from prtar.visibility.mesh import Mesh
from prtar.visibility.raycast import Occluder
from prtar.visibility.ssdf import ssdf as ssdf_of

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
#: SSDFs are kept as float32 up to this many bytes, as float16 beyond.
FLOAT32_LIMIT_BYTES = 1 << 30
#: SSDF worker threads beside the ray-casting thread. Two: the SSDF costs more CPU than the
#: rays (measured 1.7× on the 5,734-vertex bunny), so on two cores the second worker takes
#: the time the ray thread leaves (the kernel releases the GIL; Embree's calls do not).
SSDF_WORKERS = 2
#: Points per chunk (bounded memory: a chunk holds chunk × 6R² bools and float32s).
CHUNK = 256


def floor_grid(
    vertices: np.ndarray,
    extent: float = FLOOR_EXTENT,
    resolution: int = FLOOR_RESOLUTION,
    linear_share: float = FLOOR_LINEAR_SHARE,
) -> tuple[np.ndarray, tuple[int, int]]:
    """Floor receiver points on z = 0 around the footprint (a rectilinear square grid).

    vertices : (n, 3) float metres  →  points (g², 3) float, row-major over (y, x); shape (g, g)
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


def _progress(enabled: bool, total: int):
    from rich.console import Console
    from rich.progress import (
        BarColumn,
        MofNCompleteColumn,
        Progress,
        TextColumn,
        TimeElapsedColumn,
        TimeRemainingColumn,
    )

    return Progress(
        TextColumn("[bold]visibility[/] {task.description}"),
        BarColumn(),
        MofNCompleteColumn(),
        TimeElapsedColumn(),
        TextColumn("ETA"),
        TimeRemainingColumn(),
        disable=not enabled,
        transient=False,
        console=Console(stderr=True),  # stdout keeps the summary
    )


def visibility_ssdf(
    occluder: Occluder,
    points: np.ndarray,
    normals: np.ndarray,
    resolution: int,
    chunk: int = CHUNK,
    on_chunk=None,
    template: np.ndarray | None = None,
) -> tuple[np.ndarray, dict]:
    """SSDFs of points seen through the occluder: rays here, SSDF kernel in a worker thread.

    points, normals : (m, 3) float  →  (m, 6R²) float32 (float16 if big) radians,
    template : (6R²,) bool, a visibility row the rows are near (speed only, see ``ssdf``);
    timings {"rays", "ssdf"} (seconds spent in each; they overlap in wall time) and their
    CPU seconds {"rays_cpu", "ssdf_cpu"} (each stage's own thread: what a loaded machine
    does not inflate)
    """
    directions = grids.cube_directions(resolution).reshape(-1, 3)
    small = len(points) * len(directions) * 4 <= FLOAT32_LIMIT_BYTES
    out = np.empty((len(points), len(directions)), dtype=np.float32 if small else np.float16)
    timing = {"rays": 0.0, "ssdf": 0.0, "rays_cpu": 0.0, "ssdf_cpu": 0.0}

    lock = threading.Lock()

    def job(vis, start):
        t, c = time.perf_counter(), time.thread_time()
        out[start : start + len(vis)] = ssdf_of(vis, resolution, template=template)
        with lock:  # summed over the workers
            timing["ssdf"] += time.perf_counter() - t
            timing["ssdf_cpu"] += time.thread_time() - c
        return len(vis)

    with ThreadPoolExecutor(max_workers=SSDF_WORKERS) as pool:
        pending = []
        for start in range(0, len(points), chunk):
            stop = min(start + chunk, len(points))
            t, c = time.perf_counter(), time.thread_time()
            vis = occluder.visible(points[start:stop], directions, normals[start:stop])
            timing["rays"] += time.perf_counter() - t
            timing["rays_cpu"] += time.thread_time() - c
            pending.append(pool.submit(job, vis, start))
            while len(pending) > SSDF_WORKERS:  # bounded memory: few chunks in flight
                done = pending.pop(0).result()
                if on_chunk:
                    on_chunk(done)
        for future in pending:
            done = future.result()
            if on_chunk:
                on_chunk(done)
    return out, timing


def precompute(
    mesh: Mesh,
    resolution: int = 32,
    components: int | None = None,
    error_target: float = pca_.DEFAULT_ERROR_TARGET,
    floor: bool = True,
    floor_extent: float = FLOOR_EXTENT,
    floor_resolution: int = FLOOR_RESOLUTION,
    chunk: int = CHUNK,
    progress: bool = True,
) -> Asset:
    """Build the asset of a placed mesh. ``asset.info`` holds the figures and the timing
    split (seconds: rays, ssdf, pca — ssdf overlaps rays; pca_tail is the wall time after
    the last ray — and wall)."""
    wall = time.perf_counter()
    occluder = Occluder(mesh.vertices, mesh.faces, floor=floor)
    if floor:
        floor_points, floor_shape = floor_grid(mesh.vertices, floor_extent, floor_resolution)
    else:
        floor_points, floor_shape = np.zeros((0, 3)), (0, 0)
    n, p = len(mesh.vertices), len(floor_points)
    d = 6 * resolution**2

    with _progress(progress, n + p) as bar:
        # one bar per pass, so that floor points are not counted as vertices
        tasks = {"floor": bar.add_task("floor points", total=p)} if p else {}
        tasks["vertices"] = bar.add_task("vertices", total=n)
        current = ["floor" if p else "vertices"]

        def advance(count):
            bar.advance(tasks[current[0]], count)

        t = time.perf_counter()
        c = time.thread_time()
        floor_indptr, floor_runs = floor_occlusion(
            occluder, floor_points, resolution, 4 * chunk, advance
        )
        t_floor = {"rays": time.perf_counter() - t, "rays_cpu": time.thread_time() - c}
        t_floor["wall"] = t_floor["rays"]
        floor_embree, floor_rays = occluder.embree_seconds, occluder.rays_cast
        current[0] = "vertices"
        t = time.perf_counter()
        vertex_ssdf, t_vertex = visibility_ssdf(
            occluder, mesh.vertices, mesh.normals, resolution, chunk, advance
        )
        t_vertex["wall"] = time.perf_counter() - t
        t_last = time.perf_counter()
        c = time.thread_time()  # BLAS single-threaded: this thread
        fit = pca_.fit(vertex_ssdf, components, error_target)
        t_pca, c_pca = time.perf_counter() - t_last, time.thread_time() - c
        t_tail = time.perf_counter() - t_last
    rays_cast = occluder.rays_cast
    vertex_rays = rays_cast - floor_rays
    vertex_embree = occluder.embree_seconds - floor_embree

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
        "rays": int(rays_cast),
        "vertex_rays": int(vertex_rays),
        "directions_total": int((n + p) * d),
        "timings_s": {
            "rays": t_vertex["rays"] + t_floor["rays"],
            "embree": occluder.embree_seconds,
            "ssdf": t_vertex["ssdf"],
            "pca": t_pca,
            "pca_tail": t_tail,
            "wall": time.perf_counter() - wall,
            "rays_cpu": t_vertex["rays_cpu"] + t_floor["rays_cpu"],
            "ssdf_cpu": t_vertex["ssdf_cpu"],
            "pca_cpu": c_pca,
        },
        # the same split for the two passes (the vertex pass's wall = its rays + the last
        # SSDF chunk; the floor pass is rays only)
        "vertex_timings_s": {**t_vertex, "embree": vertex_embree, "pca": t_pca, "pca_cpu": c_pca},
        "floor_timings_s": {**t_floor, "embree": floor_embree},
    }
    return Asset(
        vertices=mesh.vertices.astype(np.float32),
        faces=mesh.faces.astype(np.int32),
        normals=mesh.normals.astype(np.float32),
        uvs=None if mesh.uvs is None else mesh.uvs.astype(np.float32),
        material=dict(mesh.material),
        textures=dict(mesh.textures),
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
    )
