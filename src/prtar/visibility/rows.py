"""SSDF rows of points seen through an occluder, the one loop both the local precompute
and the cluster's workers run: Embree ray casting in the calling thread (embreex holds the
GIL), the SSDF kernel of earlier chunks in worker threads at the same time (the numba kernel
releases the GIL), so both cores work."""

from __future__ import annotations

import threading
import time
from concurrent.futures import ThreadPoolExecutor

import numpy as np

from prtar.sg import grids
from prtar.visibility import store
from prtar.visibility.raycast import Occluder
from prtar.visibility.ssdf import ssdf as ssdf_of

#: SSDF worker threads beside the ray-casting thread. Two: the SSDF costs more CPU than the
#: rays (how much more: docs/benchmarks.md, "Visibility precompute"), so on two cores the
#: second worker takes the time the ray thread leaves (the kernel releases the GIL; Embree's
#: calls do not).
SSDF_WORKERS = 2
#: Points per chunk (bounded memory: a chunk holds chunk × 6R² bools and float32s).
CHUNK = 256


def visibility_ssdf(
    occluder: Occluder,
    points: np.ndarray,
    normals: np.ndarray,
    resolution: int,
    chunk: int = CHUNK,
    on_chunk=None,
    template: np.ndarray | None = None,
    out=None,
    also=None,
) -> tuple[np.ndarray, dict]:
    """SSDFs of points seen through the occluder: rays here, SSDF kernel in a worker thread.

    points, normals : (m, 3) float  →  (m, 6R²) float32 (float16 if big) radians,
    or written into ``out`` (an (m, 6R²) array or a :class:`~prtar.visibility.store.RowStore`),
    which is returned,
    template : (6R²,) bool, a visibility row the rows are near (speed only, see ``ssdf``);
    also : a callable ``(start, stop)`` run in the ray thread after each chunk's rays (more
    rays of the same points, overlapping the SSDF workers: ``prtar.visibility.bounce``);
    timings {"rays", "ssdf"} (seconds spent in each; they overlap in wall time) and their
    CPU seconds {"rays_cpu", "ssdf_cpu"} (each stage's own thread: what a loaded machine
    does not inflate)
    """
    directions = grids.cube_directions(resolution).reshape(-1, 3)
    if out is None:
        dtype = store.plan(len(points), len(directions), None, store.FLOAT32_LIMIT_BYTES).dtype
        out = np.empty((len(points), len(directions)), dtype=dtype)
    put = out.write if isinstance(out, store.RowStore) else None
    timing = {"rays": 0.0, "ssdf": 0.0, "rays_cpu": 0.0, "ssdf_cpu": 0.0}

    lock = threading.Lock()

    def job(vis, start):
        t, c = time.perf_counter(), time.thread_time()
        rows = ssdf_of(vis, resolution, template=template)
        if put is None:
            out[start : start + len(vis)] = rows
        else:
            put(start, rows)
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
            if also is not None:
                t, c = time.perf_counter(), time.thread_time()
                also(start, stop)
                timing["rays"] += time.perf_counter() - t
                timing["rays_cpu"] += time.thread_time() - c
            while len(pending) > SSDF_WORKERS:  # bounded memory: few chunks in flight
                done = pending.pop(0).result()
                if on_chunk:
                    on_chunk(done)
        for future in pending:
            done = future.result()
            if on_chunk:
                on_chunk(done)
    return out, timing
