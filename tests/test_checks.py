"""prtar.checks: schema messages, archive members checked before they are read, array values,
image sizes from their headers."""

from __future__ import annotations

import math
import zipfile
from typing import Annotated

import msgspec
import numpy as np
import pytest
from msgspec import Meta

from prtar import checks
from prtar.errors import PrtarError


class _Lens(msgspec.Struct, forbid_unknown_fields=True):
    fov_deg: Annotated[float, Meta(gt=0, le=360)] = 185.0
    radius: checks.Positive | None = None


class _Light(msgspec.Struct, forbid_unknown_fields=True):
    lobes: int = 8
    lens: _Lens = msgspec.field(default_factory=_Lens)


class _Doc(msgspec.Struct, forbid_unknown_fields=True):
    light: _Light = msgspec.field(default_factory=_Light)
    count: checks.Count = 0


@pytest.mark.parametrize(
    "doc,style,message",
    [
        ({"light": {"lens": {"fov": 1}}}, "toml", "'[light.lens] fov'; did you mean 'fov_deg'?"),
        ({"lihgt": {}}, "toml", "unknown section [lihgt]; did you mean [light]?"),
        ({"light": {"lobes": "8"}}, "toml", "[light] lobes: expected int, got str"),
        ({"light": {"lens": {"radius": math.nan}}}, "toml", "radius: expected float > 0"),
        ({"light": {"lens": {"radius": math.inf}}}, "toml", "[light.lens] radius"),
        ({"count": -1}, "dotted", "m: count: expected int >= 0"),
        ({"light": {"lens": {"fov": 1}}}, "dotted", "m: unknown key 'light.lens.fov'"),
        ({"light": {"x\ny": 1}}, "dotted", "unknown key 'light.x\\ny'"),
        ([1, 2], "dotted", "m: expected object, got array"),
    ],
)  # fmt: skip
def test_decode_names_the_key_in_one_line(doc, style, message):
    with pytest.raises(PrtarError) as info:
        checks.decode(doc, _Doc, "f.toml", "" if style == "toml" else "m", style=style)
    assert message in str(info.value) and "\n" not in str(info.value), str(info.value)
    assert info.value.path == "f.toml"


def test_decode_is_strict_and_fills_defaults():
    assert checks.decode({}, _Doc, "f", "m").light.lens.fov_deg == 185.0
    with pytest.raises(PrtarError, match="expected int, got float"):
        checks.decode({"count": 1.0}, _Doc, "f", "m")
    with pytest.raises(PrtarError, match="expected int, got bool"):
        checks.decode({"count": True}, _Doc, "f", "m")


def _npz(path, **arrays):
    with open(path, "wb") as f:
        np.savez_compressed(f, **arrays)
    return path


def test_members_are_read_as_declared(tmp_path):
    a = np.arange(12, dtype=np.float32).reshape(4, 3)
    path = _npz(tmp_path / "a.npz", a=a, b=np.asfortranarray(a), c=np.zeros((0, 3)))
    got = checks.read_members(
        path, {"a": ((4, 3), ("float32",)), "b": ((None, 3), None), "c": ((0, 3), None)}
    )
    np.testing.assert_array_equal(got["a"], a)
    np.testing.assert_array_equal(got["b"], a)
    assert got["c"].shape == (0, 3)
    assert checks.read_members(path, {"absent": ((1,), None)}) == {}


@pytest.mark.parametrize(
    "expected,message",
    [
        ({"a": ((5, 3), None)}, "a has shape (4, 3), expected (5, 3)"),
        ({"a": ((4,), None)}, "a has shape (4, 3)"),
        ({"a": ((4, range(1, 3)), None)}, "expected (4, '1–2')"),
        ({"a": ((4, 3), ("int32",))}, "a has dtype float32, expected int32"),
        ({"a": ((None, 3), None)}, None),
    ],
)
def test_members_are_refused_from_their_header(tmp_path, expected, message):
    path = _npz(tmp_path / "a.npz", a=np.zeros((4, 3), np.float32))
    if message is None:
        assert checks.read_members(path, expected)["a"].shape == (4, 3)
        with pytest.raises(PrtarError, match="declares"):  # over the bound of an open shape
            checks.read_members(path, expected, max_bytes=8)
        return
    with pytest.raises(PrtarError, match=message.replace("(", r"\(").replace(")", r"\)")):
        checks.read_members(path, expected)


def test_a_member_longer_than_its_header_is_corrupt(tmp_path):
    path = tmp_path / "long.npz"
    with zipfile.ZipFile(path, "w", zipfile.ZIP_DEFLATED) as z, z.open("a.npy", "w") as f:
        np.lib.format.write_array_header_1_0(
            f, {"descr": "<f4", "fortran_order": False, "shape": (2,)}
        )
        f.write(b"\0" * 1000)
    with pytest.raises(PrtarError, match="zip entry holds"):
        checks.read_members(path, {"a": ((2,), None)})


def test_array_values():
    assert checks.finite(np.ones(3), "x", "f").shape == (3,)
    with pytest.raises(PrtarError, match="x holds 2 NaN or infinite"):
        checks.finite([1.0, np.nan, np.inf], "x", "f")
    with pytest.raises(PrtarError, match="must be ≥ 0"):
        checks.nonnegative([1.0, -0.5], "x", "f")
    with pytest.raises(PrtarError, match="must be > 0"):
        checks.nonnegative([1.0, 0.0], "x", "f", positive=True)
    # rounding below the largest magnitude's share reads as 0; beyond it is refused
    out = checks.nonnegative(np.array([1.0, -1e-9]), "x", "f", rounding=1e-6)
    np.testing.assert_array_equal(out, [1.0, 0.0])
    with pytest.raises(PrtarError):
        checks.nonnegative(np.array([1.0, -1e-3]), "x", "f", rounding=1e-6)
    checks.indices(np.array([0, 4]), 5, "i", "f")
    with pytest.raises(PrtarError, match="i index out of range"):
        checks.indices(np.array([0, 5]), 5, "i", "f")


def test_image_sizes_from_headers(tmp_path):
    import cv2

    from prtar.lighting.envmap import write_environment

    cv2.imwrite(str(tmp_path / "a.png"), np.zeros((3, 5, 3), np.uint8))
    cv2.imwrite(str(tmp_path / "a.jpg"), np.zeros((7, 9, 3), np.uint8))
    write_environment(tmp_path / "a.exr", np.ones((4, 8, 3), np.float32))
    (tmp_path / "a.hdr").write_bytes(b"#?RADIANCE\nFORMAT=32-bit_rle_rgbe\n\n-Y 6 +X 12\n")
    assert checks.image_size(tmp_path / "a.png") == (5, 3)
    assert checks.image_size(tmp_path / "a.jpg") == (9, 7)
    assert checks.image_size(tmp_path / "a.exr") == (8, 4)
    assert checks.image_size(tmp_path / "a.hdr") == (12, 6)
    (tmp_path / "junk.png").write_bytes(b"not an image")
    assert checks.image_size(tmp_path / "junk.png") is None  # the decoder reports it
    checks.check_image_size(tmp_path / "a.png")
    with pytest.raises(PrtarError, match="megapixels"):
        checks.check_image_size(tmp_path / "a.png", budget=10)
    with pytest.raises(PrtarError, match="cannot decode"):
        checks.read_image(tmp_path / "junk.png", cv2.IMREAD_COLOR)
