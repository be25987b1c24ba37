"""The offline pipeline: mesh → visibility → SSDF → PCA → :class:`Asset` (SPEC §1 steps 2–6).

Points (the vertices, then the floor receiver grid) are processed in chunks: Embree ray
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
from prtar.visibility.mesh import Mesh
from prtar.visibility.raycast import Occluder
from prtar.visibility.ssdf import ssdf as ssdf_of
from prtar.visibility.transfer import sh_transfer

#: Default floor receiver: a square grid FLOOR_EXTENT × the footprint's larger half-size
#: on each side of its centre, FLOOR_RESOLUTION points a side (the renderers fade the ratio to
#: 1 over its outer eighth). Measured against Mitsuba (256², prtar validate): extent 2 (64²)
#: cuts the studio lamps' long shadows (bunny 21.7 dB with the fade), extent 4 shows the SSDF
#: model's over-darkening of far floor points (suzi/city 34.8 dB); extent 3 at 96² (the
#: same spacing as 2 at 64²) gives 24.6 and 35.4 dB.
FLOOR_EXTENT = 3.0
FLOOR_RESOLUTION = 96
#: SSDFs are kept as float32 up to this many bytes, as float16 beyond.
FLOAT32_LIMIT_BYTES = 1 << 30
#: SSDF worker threads beside the ray-casting thread. Two: the SSDF costs more CPU than the
#: rays (measured 1.7× on the 5,734-vertex bunny), so on two cores the second worker takes
#: the time the ray thread leaves (the kernel releases the GIL; Embree's calls do not).
SSDF_WORKERS = 2
#: Points per chunk (bounded memory: a chunk holds chunk × 6R² bools and float32s).
CHUNK = 256


def floor_grid(
    vertices: np.ndarray, extent: float = FLOOR_EXTENT, resolution: int = FLOOR_RESOLUTION
) -> tuple[np.ndarray, tuple[int, int]]:
    """Floor receiver points on z = 0 around the footprint (cell centres of a square grid).

    vertices : (n, 3) float metres  →  points (g², 3) float, row-major over (y, x); shape (g, g)
    The square is centred on the footprint's bounding box and reaches ``extent`` × its larger
    half-size from the centre on each side.
    """
    lo, hi = vertices[:, :2].min(axis=0), vertices[:, :2].max(axis=0)
    centre = (lo + hi) / 2
    half = extent * float(np.max(hi - lo)) / 2
    g = int(resolution)
    c = (np.arange(g) + 0.5) / g * 2.0 - 1.0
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
    split (seconds: rays, ssdf, pca — ssdf overlaps rays, the floor's PCA the vertex pass;
    pca_tail is the wall time after the last ray — and wall)."""
    wall = time.perf_counter()
    occluder = Occluder(mesh.vertices, mesh.faces, floor=floor)
    if floor:
        floor_points, floor_shape = floor_grid(mesh.vertices, floor_extent, floor_resolution)
    else:
        floor_points, floor_shape = np.zeros((0, 3)), (0, 0)
    up = np.broadcast_to([0.0, 0.0, 1.0], floor_points.shape)
    n, p = len(mesh.vertices), len(floor_points)
    d = 6 * resolution**2

    def timed_fit(x):
        t, c = time.perf_counter(), time.thread_time()  # BLAS single-threaded: this thread
        return (
            pca_.fit(x, components, error_target),
            time.perf_counter() - t,
            time.thread_time() - c,
        )

    # the floor pass first: its PCA runs in a worker while the vertices' rays are cast, so only
    # the vertices' PCA is left after the last ray
    with _progress(progress, n + p) as bar, ThreadPoolExecutor(max_workers=1) as pca_pool:
        task = bar.add_task("floor" if p else "vertices", total=n + p)

        def advance(count):
            bar.advance(task, count)

        floor_job = None
        t_floor = {"rays": 0.0, "ssdf": 0.0, "rays_cpu": 0.0, "ssdf_cpu": 0.0, "wall": 0.0}
        if p:
            t = time.perf_counter()
            # a floor point sees the open upper hemisphere less the object's blob
            above = grids.cube_directions(resolution).reshape(-1, 3)[:, 2] > 0
            floor_ssdf, t_floor = visibility_ssdf(
                occluder, floor_points, up, resolution, chunk, advance, template=above
            )
            t_floor["wall"] = time.perf_counter() - t
            floor_job = pca_pool.submit(timed_fit, floor_ssdf)
        floor_embree, floor_rays = occluder.embree_seconds, occluder.rays_cast
        bar.update(task, description="vertices")
        t = time.perf_counter()
        vertex_ssdf, t_vertex = visibility_ssdf(
            occluder, mesh.vertices, mesh.normals, resolution, chunk, advance
        )
        t_vertex["wall"] = time.perf_counter() - t
        t_last = time.perf_counter()
        fit, t_pca, c_pca = timed_fit(vertex_ssdf)
        t = time.perf_counter()
        transfer = sh_transfer(vertex_ssdf, mesh.normals, resolution)
        t_transfer = time.perf_counter() - t
        if floor_job is not None:
            floor_fit, t_pca_floor, c_pca_floor = floor_job.result()
        else:
            floor_fit = pca_.PCA(
                np.zeros(d, np.float32),
                np.zeros((0, d), np.float32),
                np.zeros(0),
                np.zeros((0, 0), np.float32),
                0.0,
                0.0,
            )
            t_pca_floor = c_pca_floor = 0.0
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
        "floor_rms_error_rad": floor_fit.rms_error,
        "floor_sign_flips": floor_fit.sign_flips,
        "rays": int(rays_cast),
        "vertex_rays": int(vertex_rays),
        "directions_total": int((n + p) * d),
        "timings_s": {
            "rays": t_vertex["rays"] + t_floor["rays"],
            "embree": occluder.embree_seconds,
            "ssdf": t_vertex["ssdf"] + t_floor["ssdf"],
            "pca": t_pca + t_pca_floor,
            "pca_tail": t_tail,
            "sh_transfer": t_transfer,
            "wall": time.perf_counter() - wall,
            "rays_cpu": t_vertex["rays_cpu"] + t_floor["rays_cpu"],
            "ssdf_cpu": t_vertex["ssdf_cpu"] + t_floor["ssdf_cpu"],
            "pca_cpu": c_pca + c_pca_floor,
        },
        # the same split for the two passes (a pass's wall = its rays + the last SSDF chunk;
        # the floor pass runs first, its PCA beside the vertex pass)
        "vertex_timings_s": {**t_vertex, "embree": vertex_embree, "pca": t_pca, "pca_cpu": c_pca},
        "floor_timings_s": {
            **t_floor,
            "embree": floor_embree,
            "pca": t_pca_floor,
            "pca_cpu": c_pca_floor,
        },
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
        floor_ssdf_mean=floor_fit.mean,
        floor_ssdf_basis=floor_fit.basis,
        floor_coefficients=floor_fit.coefficients,
        info=info,
        sh_transfer=transfer,
    )
