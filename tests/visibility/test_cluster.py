"""The precompute on a real Dask cluster: a scheduler and two workers started here, on
127.0.0.1, as a user would (``dask scheduler``, ``dask worker``), and always stopped."""

import socket
import subprocess
import sys
import time
from pathlib import Path

import numpy as np
import pytest

from prtar.visibility import cluster, load_mesh, precompute

pytest.importorskip("distributed")

#: max |SSDF difference| between the cluster's asset and the local one (radians; issue 14)
CLUSTER_SSDF_TOLERANCE = 0.05


def _free_port() -> int:
    with socket.socket() as s:
        s.bind(("127.0.0.1", 0))
        return s.getsockname()[1]


@pytest.fixture(scope="module")
def scheduler(tmp_path_factory):
    """tcp://127.0.0.1:PORT of a scheduler with two single-threaded workers."""
    from distributed import Client

    dask = str(Path(sys.executable).with_name("dask"))
    port = _free_port()
    address = f"tcp://127.0.0.1:{port}"
    logs = tmp_path_factory.mktemp("dask")
    procs = []

    def start(name, *argv):
        log = open(logs / f"{name}.log", "w")  # closed with its process
        procs.append((subprocess.Popen([dask, *argv], stdout=log, stderr=log), log))

    try:
        start(
            "scheduler", "scheduler", "--host", "127.0.0.1", "--port", str(port), "--no-dashboard"
        )
        for i in range(2):
            start(
                f"worker{i}",
                "worker",
                address,
                "--host",
                "127.0.0.1",
                "--nthreads",
                "1",
                "--nworkers",
                "1",
                "--no-dashboard",
                "--memory-limit",
                "1GiB",
                "--local-directory",
                str(logs / f"w{i}"),
            )
        deadline = time.monotonic() + 120
        while True:  # the scheduler takes a moment to listen
            try:
                with Client(address, timeout="5s") as client:
                    client.wait_for_workers(2, timeout=max(1.0, deadline - time.monotonic()))
                break
            except OSError:
                if time.monotonic() > deadline:
                    raise
                time.sleep(0.5)
        yield address
    finally:
        for proc, _log in procs[::-1]:  # workers first, then the scheduler
            proc.terminate()
        for proc, log in procs[::-1]:
            try:
                proc.wait(timeout=20)
            except subprocess.TimeoutExpired:
                proc.kill()
                proc.wait()
            log.close()


@pytest.fixture(scope="module")
def sphere3(tmp_path_factory):
    import trimesh

    path = tmp_path_factory.mktemp("m") / "sphere3.ply"
    trimesh.creation.icosphere(subdivisions=3, radius=0.5).export(path)
    return load_mesh(path, up="+Z")


def test_cluster_precompute_matches_the_local_one(scheduler, sphere3):
    # reference: the local path on the same mesh; 642 vertices in tasks of 200 (4 tasks
    # over the two workers), floor 6 × 6
    # error target 0.05 rad (K ≈ 12): dask's randomized SVD draws another sketch than the local
    # one, and at the 0.016 rad default (K = 48) their poorly determined tail components
    # differ by up to 0.058 rad (measured) while both meet the target
    kw = dict(resolution=8, floor_resolution=6, progress=False, error_target=0.05)
    local = precompute(sphere3, **kw)
    old = cluster.TASK_POINTS
    cluster.TASK_POINTS = 200
    try:
        with cluster.connect(scheduler) as client:
            remote = precompute(sphere3, client=client, **kw)
            workers = {w["id"] for w in client.scheduler_info()["workers"].values()}
    finally:
        cluster.TASK_POINTS = old
    assert len(workers) == 2 and remote.info["workers"] == 2
    assert remote.info["rays"] == local.info["rays"]  # the same rays cast, split over workers
    assert remote.components == local.components, (remote.components, local.components)
    assert np.abs(remote.ssdf() - local.ssdf()).max() <= CLUSTER_SSDF_TOLERANCE
    assert abs(remote.info["rms_error_rad"] - local.info["rms_error_rad"]) < 1e-3
    assert remote.floor_shape == local.floor_shape
    # global illumination's weights (cast in the client's process): the local path's exactly
    # (a sphere does not see itself: F is empty, and still kept)
    for name in ("floor_bounce", "object_bounce", "floor_object"):
        mine, theirs = getattr(remote, name)(), getattr(local, name)()
        assert mine is not None and mine.shape == theirs.shape, name
        assert (mine != theirs).nnz == 0, name
    assert remote.floor_bounce().nnz > 0 and remote.floor_object().nnz > 0


def test_worker_rows_are_the_local_rows(scheduler, sphere3):
    # reference: visibility_ssdf in this process; the worker's rows (before PCA) must be the
    # same numbers, and the scene is built once per worker for all its tasks
    from prtar.visibility import Occluder
    from prtar.visibility.rows import visibility_ssdf

    arrays = {
        "vertices": sphere3.vertices,
        "faces": sphere3.faces,
        "normals": sphere3.normals,
        "floor_points": np.zeros((0, 3)),
    }
    digest = cluster.mesh_digest(sphere3.vertices, sphere3.faces, True)
    local, _ = visibility_ssdf(
        Occluder(sphere3.vertices, sphere3.faces), sphere3.vertices[:100], sphere3.normals[:100], 8
    )
    with cluster.connect(scheduler) as client:
        mesh = client.scatter(arrays, broadcast=True, hash=False)
        pairs = [
            client.submit(
                cluster.ssdf_task,
                digest,
                mesh,
                True,
                "vertices",
                s,
                s + 50,
                8,
                np.float32,
                pure=False,
            )
            for s in (0, 50)
        ]
        rows = np.concatenate([p.result()[0] for p in pairs])
        scenes = client.run(lambda: sorted(cluster._SCENES))
    np.testing.assert_array_equal(rows, local)
    assert all(v in ([], [digest]) for v in scenes.values())


def test_unreachable_scheduler_is_one_line():
    from prtar.errors import PrtarError

    with pytest.raises(PrtarError, match="cannot reach the Dask scheduler"):
        with cluster.connect(f"tcp://127.0.0.1:{_free_port()}", timeout="1s"):
            pass


def test_local_workers_listen_on_loopback_over_tls_only():
    # reference: distributed itself — a client without this run's credentials is refused
    from distributed import Client

    with cluster.connect(workers=1) as client:
        address = client.scheduler.address
        assert address.startswith("tls://127.0.0.1:"), address
        assert client.submit(sum, [1, 2]).result() == 3
        with pytest.raises(OSError):
            Client(address.replace("tls://", "tcp://"), timeout="2s")
