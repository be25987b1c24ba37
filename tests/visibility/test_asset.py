import zipfile

import numpy as np
import pytest

from prtar.errors import PrtarError
from prtar.visibility import asset as asset_
from prtar.visibility import load, load_mesh, precompute
from tests.asset_files import rewrite


@pytest.fixture(scope="module")
def small_asset(tmp_path_factory):
    import trimesh

    path = tmp_path_factory.mktemp("m") / "sphere.ply"
    trimesh.creation.icosphere(subdivisions=1, radius=0.3).export(path)
    return precompute(load_mesh(path, up="+Z"), resolution=4, floor_resolution=4, progress=False)


def test_round_trip(small_asset, tmp_path):
    small_asset.textures = {"baseColorTexture": np.arange(48, dtype=np.uint8).reshape(4, 4, 3)}
    small_asset.uvs = np.zeros((len(small_asset.vertices), 2), np.float32)
    path = tmp_path / "a.prtar"  # any name: no ".npz" appended
    small_asset.save(path)
    assert path.is_file() and not (tmp_path / "a.prtar.npz").exists()
    back = load(path)
    for name in (
        "vertices",
        "faces",
        "normals",
        "uvs",
        "ssdf_mean",
        "ssdf_basis",
        "coefficients",
        "floor_points",
        "floor_run_indptr",
        "floor_runs",
        "local_to_world",
        "visibility_sample",
        "visibility_sample_bits",
    ):
        np.testing.assert_array_equal(getattr(back, name), getattr(small_asset, name))
    assert back.floor_shape == small_asset.floor_shape
    assert back.material == small_asset.material
    np.testing.assert_array_equal(
        back.textures["baseColorTexture"], small_asset.textures["baseColorTexture"]
    )
    np.testing.assert_allclose(back.ssdf([0, 3]), small_asset.ssdf([0, 3]))
    np.testing.assert_array_equal(back.floor_visibility([1]), small_asset.floor_visibility([1]))
    assert back.info["rays"] == small_asset.info["rays"]


@pytest.mark.parametrize(
    "change, message",
    [
        (lambda m, a: m.update(version=99), "version 99 is not supported"),
        (lambda m, a: m.update(format="other"), "not a prtar asset"),
        (lambda m, a: a.update(coefficients=a["coefficients"][:, :-1]), "coefficients has shape"),
        (lambda m, a: a.pop("normals"), "no array 'normals'"),
        (lambda m, a: a.update(faces=a["faces"].astype(np.int64)), "faces has dtype"),
        (lambda m, a: m.pop("resolution"), "lacks resolution"),
        (lambda m, a: m.update(floor_shape=[3, 3]), "floor_shape"),
    ],
)
def test_wrong_assets_are_refused_saying_why(small_asset, tmp_path, change, message):
    good = tmp_path / "good.npz"
    small_asset.save(good)
    bad = tmp_path / "bad.npz"
    rewrite(good, bad, change)
    with pytest.raises(PrtarError, match=message) as info:
        load(bad)
    assert str(bad) in str(info.value)


def test_corrupt_files_are_refused(small_asset, tmp_path):
    good = tmp_path / "good.npz"
    small_asset.save(good)
    truncated = tmp_path / "truncated.npz"
    truncated.write_bytes(good.read_bytes()[: good.stat().st_size // 2])
    garbage = tmp_path / "garbage.npz"
    garbage.write_bytes(b"\x00not an archive" * 10)
    for path in (truncated, garbage):
        with pytest.raises(PrtarError, match="not a prtar asset|corrupt"):
            load(path)
    with zipfile.ZipFile(tmp_path / "nomanifest.npz", "w") as z:
        z.writestr("x.npy", b"")
    with pytest.raises(PrtarError):
        load(tmp_path / "nomanifest.npz")
    with pytest.raises(PrtarError, match="no such asset"):
        load(tmp_path / "missing.npz")


def test_failed_save_leaves_no_file(small_asset, tmp_path):
    broken = asset_.Asset(**{**small_asset.__dict__, "coefficients": np.zeros((1, 1))})
    with pytest.raises(PrtarError):
        broken.save(tmp_path / "x.npz")
    assert list(tmp_path.iterdir()) == []
