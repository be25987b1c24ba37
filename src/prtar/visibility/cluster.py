"""The precompute on a Dask cluster: vertex chunks on the workers, PCA with dask.array.

What runs where (docs/scaling.md):
- the client (``prtar precompute``) loads the mesh and sends it to every worker once
  (``Client.scatter(..., broadcast=True)``); it sends only (start, stop) ranges after that;
- each worker builds the Embree scene once per mesh (kept in the worker process, keyed by
  the mesh's digest) and turns a range of vertices (or of floor points) into SSDF rows with
  the same code as the local path (``rows.visibility_ssdf``); the rows stay in the
  workers' memory (spilled to their disks by Dask past its memory limit);
- the PCA runs on the same workers with dask.array: mean, ‖X − μ‖², the randomized SVD
  (``dask.array.linalg.svd_compressed``: Halko et al.'s algorithm, as ``pca.randomized_svd``)
  and the projection; the client gets back the basis (K, D) and the coefficients (n, K);
- K is chosen from the singular values as locally (``pca.choose_components``).

``connect`` opens the client: an existing scheduler's address (``tcp://HOST:PORT``) or a
``LocalCluster`` of N worker processes on this machine.

Trust: Dask's protocol carries pickled functions and data, so whoever controls the scheduler
can run code in this process, and whoever can reach a scheduler can run code on its workers.
``--cluster`` is for a scheduler the user runs and trusts. The LocalCluster that
``--workers`` starts listens on 127.0.0.1 only, over TLS with temporary credentials made for
this run (``distributed.security.Security.temporary``): another local user cannot join it.
"""

from __future__ import annotations

import contextlib
import hashlib
import logging
import time

import numpy as np

from prtar.errors import PrtarError
from prtar.visibility import pca as pca_
from prtar.visibility import store
from prtar.visibility.raycast import Occluder
from prtar.visibility.rows import visibility_ssdf

#: Points per task: large enough that the scheduler's per-task overhead is lost in the rays
#: (4,096 vertices at R = 16 are ~1.5M rays: a quarter of 6R² directions each), small enough
#: to balance two workers.
TASK_POINTS = 4096

#: The Embree scene of the mesh in use, per worker process: {digest: Occluder}.
_SCENES: dict = {}


@contextlib.contextmanager
def connect(
    address: str | None = None,
    workers: int | None = None,
    memory: int | None = None,
    timeout: str = "10s",
):
    """A ``distributed.Client`` for an existing cluster (``address``, reached within
    ``timeout``) or a new LocalCluster of ``workers`` single-threaded worker processes sharing
    ``memory`` bytes (None: Dask's default); closed (and the LocalCluster stopped) on exit.
    Neither: yields None."""
    if address is None and not workers:
        yield None
        return
    try:
        from distributed import Client, LocalCluster
    except ImportError:  # pragma: no cover - the cluster extra is installed by make
        raise PrtarError("--cluster/--workers need Dask: pip install 'prtar[cluster]'") from None
    if address is not None:
        try:
            client = Client(address, timeout=timeout)
        except OSError as exc:
            raise PrtarError(f"cannot reach the Dask scheduler at {address}: {exc}") from None
        with client:
            yield client
        return
    from distributed.security import Security

    limit = "auto" if memory is None else int(memory // workers)
    with (
        LocalCluster(
            host="127.0.0.1",
            security=Security.temporary(),
            n_workers=int(workers),
            threads_per_worker=1,
            processes=True,
            memory_limit=limit,
            dashboard_address=None,
            silence_logs=logging.ERROR,  # its shutdown warnings are not the user's business
        ) as local,
        Client(local) as client,
    ):
        yield client


def mesh_digest(vertices: np.ndarray, faces: np.ndarray, floor: bool) -> str:
    """A short digest naming one mesh's scene on the workers."""
    h = hashlib.blake2b(digest_size=12)
    for a in (vertices, faces):
        a = np.ascontiguousarray(a)
        h.update(str((a.shape, a.dtype.str)).encode())
        h.update(a.tobytes())
    h.update(b"floor" if floor else b"nofloor")
    return h.hexdigest()


def _occluder(digest: str, mesh: dict, floor: bool):
    occluder = _SCENES.get(digest)
    if occluder is None:
        _SCENES.clear()  # one mesh at a time (a batch moves on to the next)
        occluder = _SCENES[digest] = Occluder(mesh["vertices"], mesh["faces"], floor=floor)
    return occluder


def ssdf_task(digest, mesh, floor, kind, start, stop, resolution, dtype):
    """On a worker: SSDF rows of vertices start to stop (kind "vertices", the one kind: the
    floor receivers are ray cast by the caller).  →  ((m, 6R²) dtype radians, stats
    {rays_cast, embree, rays, ssdf, ...})"""
    if kind != "vertices":
        raise ValueError(f"kind must be 'vertices', got {kind!r}")
    occluder = _occluder(digest, mesh, floor)
    rays, embree = occluder.rays_cast, occluder.embree_seconds
    points, normals = mesh["vertices"][start:stop], mesh["normals"][start:stop]
    out = np.empty((len(points), 6 * resolution**2), dtype=dtype)
    _, timing = visibility_ssdf(occluder, points, normals, resolution, out=out)
    timing["rays_cast"] = occluder.rays_cast - rays
    timing["embree"] = occluder.embree_seconds - embree
    return out, timing


def _pass(client, mesh_future, digest, floor, kind, count, resolution, dtype, advance):
    """Submit a pass's tasks; wait for them. → (row futures, their row counts, summed stats)"""
    from distributed import as_completed

    futures, rows = [], []
    for start in range(0, count, TASK_POINTS):
        stop = min(start + TASK_POINTS, count)
        futures.append(
            client.submit(
                ssdf_task,
                digest,
                mesh_future,
                floor,
                kind,
                start,
                stop,
                resolution,
                dtype,
                key=f"prtar-ssdf-{kind}-{digest}-{start}",
                pure=False,
            )
        )
        rows.append(stop - start)
    # the rows stay on the workers; only the small stats come back here
    row_futures = [client.submit(_first, f, pure=False) for f in futures]
    stat_futures = [client.submit(_second, f, pure=False) for f in futures]
    size = {f.key: m for f, m in zip(stat_futures, rows, strict=True)}
    stats = {"rays": 0.0, "ssdf": 0.0, "rays_cpu": 0.0, "ssdf_cpu": 0.0, "embree": 0.0}
    stats["rays_cast"] = 0
    for future, timing in as_completed(stat_futures, with_results=True):
        for key in stats:
            stats[key] += timing[key]
        if advance:
            advance(size[future.key])
    del futures  # released, not cancelled (that would cancel the row futures too)
    return row_futures, rows, stats


def _first(pair):
    return pair[0]


def _second(pair):
    return pair[1]


def fit(client, row_futures, rows, d, dtype, components, error_target, seed=0) -> pca_.PCA:
    """``pca.fit`` on the cluster: rows as futures of (m_i, D) blocks (their counts ``rows``).

    The same steps and rules as the local fit (mean, ‖X − μ‖², randomized SVD of K + 16
    columns without a subspace iteration while K ≤ FAST_COMPONENTS, one above; K from the
    singular values; coefficients, the measured RMS error and sign flips from the data), with
    ``dask.array.linalg.svd_compressed`` for the SVD: its random sketch differs from the local
    one, so the two agree to the SVD's own accuracy, not bit for bit.
    """
    import dask
    import dask.array as da

    n = int(sum(rows))
    blocks = [
        da.from_delayed(f, shape=(m, d), dtype=dtype)
        for f, m in zip(row_futures, rows, strict=True)
    ]
    x = da.concatenate(blocks, axis=0).astype(np.float32)
    mean = x.mean(axis=0, dtype=np.float64)
    centred = x - mean.astype(np.float32)
    total = (centred.astype(np.float64) ** 2).sum()
    rank = min(pca_.MAX_COMPONENTS if components is None else components, n, d)

    def svd(iterations):
        _, s, v = da.linalg.svd_compressed(
            centred,
            k=rank,
            n_power_iter=iterations,
            n_oversamples=pca_.OVERSAMPLE,
            seed=seed,
            compute=False,
        )
        return s, v

    fast = components is None or components <= pca_.FAST_COMPONENTS
    s, v = svd(0 if fast else pca_.POWER_ITERATIONS)
    mean, total, sigma, basis = dask.compute(mean, total, s, v)
    if components is None:
        k = pca_.choose_components(sigma, total, n * d, error_target)
        if k > pca_.FAST_COMPONENTS:
            sigma, basis = dask.compute(*svd(pca_.POWER_ITERATIONS))
            k = pca_.choose_components(sigma, total, n * d, error_target)
    else:
        k = rank
    basis = np.ascontiguousarray(basis[:k], dtype=np.float32)
    mean32 = mean.astype(np.float32)
    coefficients = centred @ basis.T
    recon = coefficients @ basis + mean32
    flips = ((recon > 0) != (x > 0)).sum()
    residual = ((recon - x).astype(np.float64) ** 2).sum()  # measured, as pca.fit does
    coefficients, flips, residual = dask.compute(coefficients, flips, residual)
    coefficients = np.asarray(coefficients, dtype=np.float32)
    return pca_.PCA(
        mean=mean32,
        basis=basis,
        singular_values=np.asarray(sigma[:k], dtype=float),
        coefficients=coefficients,
        rms_error=float(np.sqrt(float(residual) / (n * d))),
        sign_flips=int(flips) / (n * d),
    )


def passes(client, mesh, floor, resolution, components, error_target, advance):
    """The vertex pass and its PCA on the cluster (``precompute``'s ``_passes_local`` there;
    the floor receivers' occlusion stays in the calling process). returns : vertex fit,
    vertex timings, the wall time after the last ray, rows_info"""
    n, d = len(mesh.vertices), 6 * resolution**2
    arrays = {
        "vertices": np.asarray(mesh.vertices, np.float64),
        "faces": np.asarray(mesh.faces),
        "normals": np.asarray(mesh.normals, np.float64),
    }
    digest = mesh_digest(arrays["vertices"], arrays["faces"], floor)
    mesh_future = client.scatter(arrays, broadcast=True, hash=False)
    workers = len(client.scheduler_info().get("workers", {}))
    dtype = store.plan(n, d, None, store.FLOAT32_LIMIT_BYTES).dtype
    t = time.perf_counter()
    futures, rows, stats = _pass(
        client, mesh_future, digest, floor, "vertices", n, resolution, dtype, advance
    )
    stats["wall"] = time.perf_counter() - t
    t_last = time.perf_counter()
    c = time.thread_time()
    vertex_fit = fit(client, futures, rows, d, dtype, components, error_target)
    stats["pca"], stats["pca_cpu"] = time.perf_counter() - t_last, time.thread_time() - c
    del futures  # the rows, released on the workers
    tail = time.perf_counter() - t_last
    del mesh_future
    rows_info = {"out_of_core": False, "ssdf_dtype": "on the cluster", "chunk_files": 0}
    rows_info["workers"] = workers
    return vertex_fit, stats, tail, rows_info
