"""Out-of-core SSDF rows (prtar.visibility.store) and the precompute that streams through them."""

import numpy as np
import pytest

from prtar.visibility import load_mesh, precompute
from prtar.visibility import store as store_


@pytest.mark.parametrize(
    "text, value",
    [("4GB", 4_000_000_000), ("512MiB", 512 << 20), ("3e9", 3_000_000_000), ("1.5 g", 1.5e9)],
)
def test_parse_bytes(text, value):
    assert store_.parse_bytes(text) == int(value)


@pytest.mark.parametrize("text", ["", "four", "4XB", "-1GB"])
def test_parse_bytes_refuses(text):
    with pytest.raises(ValueError, match="not a memory size"):
        store_.parse_bytes(text)


def test_plan_follows_the_budget():
    # 1.5M rows at R = 16 (1,536 directions): 4.6 GB of float16, out of core under 4 GB
    big = store_.plan(1_500_000, 1536, 4_000_000_000, 1 << 30)
    assert big.out_of_core and big.dtype == np.float16
    assert big.rows_per_file % store_.ROW_ALIGN == 0
    assert big.rows_per_file * 1536 * 2 <= store_.CHUNK_FILE_BYTES
    assert not store_.plan(1_500_000, 1536, None, 1 << 30).out_of_core  # no budget: as before
    small = store_.plan(1000, 384, 4_000_000_000, 1 << 30)
    assert not small.out_of_core and small.dtype == np.float32


def test_rows_written_out_of_order_read_back(tmp_path):
    # reference: the same rows in an in-memory array
    rng = np.random.default_rng(1)
    x = rng.standard_normal((1000, 24)).astype(np.float32)
    s = store_.RowStore(1000, 24, np.float32, 256, str(tmp_path))
    order = [(s0, min(s0 + 70, 1000)) for s0 in range(0, 1000, 70)]
    for a, b in order[::-1]:  # backwards, chunks straddling file boundaries
        s.write(a, x[a:b])
    assert s.files == 4 and len(list((tmp_path / s.folder).iterdir())) == 4
    np.testing.assert_array_equal(s[:], x)
    np.testing.assert_array_equal(s[250:530], x[250:530])
    np.testing.assert_array_equal(s[999:2000], x[999:])
    assert s[5:5].shape == (0, 24)
    with pytest.raises(TypeError):
        s[[1, 2]]
    folder = s.folder
    s.close()
    assert not (tmp_path / folder).exists()


def test_out_of_core_precompute_equals_the_in_memory_one(tmp_path):
    # reference: the in-memory path; a budget so small that every row goes through chunk
    # files (a file per 256 rows: 3 for the 642-vertex sphere) must give the same PCA, down
    # to float rounding
    import trimesh

    path = tmp_path / "sphere3.ply"
    trimesh.creation.icosphere(subdivisions=3, radius=0.5).export(path)
    mesh = load_mesh(path, up="+Z")
    kw = dict(resolution=8, floor_resolution=6, progress=False)
    a = precompute(mesh, **kw)
    b = precompute(mesh, memory=100_000, scratch=str(tmp_path), **kw)
    assert not a.info["out_of_core"] and b.info["out_of_core"] and b.info["chunk_files"] >= 2
    assert a.components == b.components
    np.testing.assert_allclose(a.ssdf(), b.ssdf(), atol=1e-5)
    np.testing.assert_array_equal(a.floor_runs, b.floor_runs)
    assert b.info["rms_error_rad"] == pytest.approx(a.info["rms_error_rad"], rel=1e-6)
    assert [p.name for p in tmp_path.iterdir()] == ["sphere3.ply"]  # chunk files removed


def test_a_failed_precompute_leaves_no_chunk_files(tmp_path, monkeypatch):
    import trimesh

    from prtar.visibility import pca

    path = tmp_path / "sphere.ply"
    trimesh.creation.icosphere(subdivisions=2, radius=0.5).export(path)
    mesh = load_mesh(path, up="+Z")
    scratch = tmp_path / "scratch"
    scratch.mkdir()

    def broken(*args, **kwargs):
        raise RuntimeError("PCA failed")

    monkeypatch.setattr(pca, "fit", broken)
    with pytest.raises(RuntimeError, match="PCA failed"):
        precompute(
            mesh,
            resolution=8,
            floor_resolution=6,
            progress=False,
            memory=50_000,
            scratch=str(scratch),
        )
    assert list(scratch.iterdir()) == []
