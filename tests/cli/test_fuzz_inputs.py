"""Fuzzed files at the boundaries: hypothesis edits the manifests of a good asset and a good
light file, and writes scene files, with values of the wrong type, NaN and infinities, huge
and negative sizes, keys dropped and keys added. For each example the reader either refuses
the file with one line (the CLI's exit 2, nothing written) or gives a finite result.

The budget (``MAX_EXAMPLES`` each) keeps the three tests to ~20 s on two cores;
``--hypothesis-show-statistics`` prints their examples per second.
"""

# ruff: noqa: F811 (the tests take the imported fixture `files` by name)
from __future__ import annotations

import json
import math
import os

import numpy as np
import pytest
from hypothesis import HealthCheck, event, given, settings
from hypothesis import strategies as st

from prtar.cli import main
from prtar.errors import PrtarError
from tests.asset_files import rewrite, rewrite_light
from tests.cli.test_bad_input import OLD, files  # noqa: F401 (the shared fixture)

MAX_EXAMPLES = int(os.environ.get("PRTAR_FUZZ_EXAMPLES", "120"))
FUZZ = settings(
    max_examples=MAX_EXAMPLES,
    deadline=None,
    database=None,  # nothing written into the checkout
    # the same examples every run, so that CI cannot turn red by chance; PRTAR_FUZZ_RANDOM=1
    # draws new ones (with PRTAR_FUZZ_EXAMPLES, a longer hunt)
    derandomize=os.environ.get("PRTAR_FUZZ_RANDOM") != "1",
    suppress_health_check=[HealthCheck.too_slow, HealthCheck.function_scoped_fixture],
)

#: Values a file may hold where another was expected: every JSON / TOML type, the edges of
#: the numbers (NaN, ±inf, huge, negative, zero) and nested containers.
NUMBERS = st.one_of(
    st.sampled_from([0, -1, 1, 2, 3, 7, 2**31, 2**40, -(2**40), 10**18]),
    st.integers(-(2**70), 2**70),
    st.sampled_from([0.0, -0.0, 0.5, -1.5, 1e308, -1e308, math.nan, math.inf, -math.inf]),
    st.floats(allow_nan=True, allow_infinity=True),
)
SCALARS = st.one_of(NUMBERS, st.booleans(), st.text(max_size=8), st.none())
VALUES = st.recursive(
    SCALARS,
    lambda inner: st.one_of(
        st.lists(inner, max_size=5), st.dictionaries(st.text(max_size=6), inner, max_size=4)
    ),
    max_leaves=8,
)


def _edits(keys: list[str]):
    """A list of manifest edits: (key, "set", value) | (key, "drop") | (new key, "add", v)."""
    known = st.sampled_from(keys)
    return st.lists(
        st.one_of(
            st.tuples(known, st.just("set"), VALUES),
            st.tuples(known, st.just("drop"), st.none()),
            st.tuples(st.text(min_size=1, max_size=10), st.just("add"), VALUES),
        ),
        min_size=1,
        max_size=3,
    )


def _apply(manifest: dict, edits) -> None:
    for key, what, value in edits:
        if what == "drop":
            manifest.pop(key, None)
        else:
            manifest[key] = value


def _one_line(argv, capsys, out=None) -> int:
    """Run prtar; on exit 2 check the contract (one line, no traceback, ``out`` untouched)."""
    try:
        code = main([str(a) for a in argv])
    except SystemExit as exc:
        code = exc.code
    err = capsys.readouterr().err
    assert code in (0, 2), (argv, code, err)
    event(f"exit {code}" + (f": {err.split(': ')[-1].split(' ')[0]}" if code else ""))
    if code == 2:
        lines = [line for line in err.splitlines() if ": warning: " not in line]
        assert len(lines) == 1 and lines[0].startswith("prtar ") and "Traceback" not in err, err
        if out is not None:
            assert out.read_bytes() == OLD
    return code


@pytest.fixture(scope="module")
def fuzz_dir(tmp_path_factory):
    return tmp_path_factory.mktemp("fuzz")


ASSET_KEYS = [
    "format", "version", "resolution", "directions", "components", "floor_runs", "vertices",
    "faces", "floor_points", "floor_shape", "has_uvs", "has_tangents", "sh_order",
    "visibility_sample", "parts", "info",
]  # fmt: skip


@FUZZ
@given(edits=_edits(ASSET_KEYS), part=st.one_of(st.none(), _edits(["faces", "vertices", "name",
       "material", "textures", "samplers"])))  # fmt: skip
def test_fuzzed_asset_manifests(files, fuzz_dir, capsys, edits, part):
    from prtar.visibility import load

    path = fuzz_dir / "fuzzed.prtar"

    def change(manifest, arrays):
        _apply(manifest, edits)
        parts = manifest.get("parts")
        if part is not None and isinstance(parts, list) and parts and isinstance(parts[0], dict):
            _apply(parts[0], part)

    rewrite(files / "asset.prtar", path, change)
    if _one_line(["inspect", path], capsys) == 0:
        asset = load(path)
        for name in ("vertices", "normals", "ssdf_mean", "ssdf_basis", "coefficients"):
            assert np.isfinite(getattr(asset, name)).all(), name
        assert asset.faces.min() >= 0 and asset.faces.max() < len(asset.vertices)


LIGHT_KEYS = ["format", "version", "lobes", "sharpness_levels", "level_resolutions", "source"]


@FUZZ
@given(
    edits=_edits(LIGHT_KEYS),
    array=st.one_of(
        st.none(),
        st.tuples(
            st.sampled_from(["lobe_axes", "lobe_sharpness", "lobe_amplitude", "residual_sh",
                             "level_0", "level_6", "environment"]),
            NUMBERS,
        ),
    ),
)  # fmt: skip
def test_fuzzed_light_files(files, fuzz_dir, capsys, edits, array):
    from prtar.render.image import read_image_linear

    path = fuzz_dir / "fuzzed.light"

    def change(manifest, arrays):
        _apply(manifest, edits)
        if array is not None:
            name, value = array
            a = arrays[name].astype(np.float64)
            a.reshape(-1)[0] = float(value)
            arrays[name] = a

    rewrite_light(files / "room.light", path, change)
    out = fuzz_dir / "out.exr"
    out.write_bytes(OLD)
    argv = ["render", files / "asset.prtar", "--light", path, "--renderer", "numpy"]
    if _one_line([*argv, "--size", "16x12", "-o", out], capsys, out) == 0:
        image = read_image_linear(out)
        assert np.isfinite(image).all() and image.min() >= 0.0


#: The scene file's sections and keys (``prtar.ar.scene``), for edits that hit real keys.
SCENE_KEYS = {
    "marker": ["dictionary", "id", "size", "grid", "separation", "refinement", "hold_frames",
               "paper_albedo"],
    "camera": ["calibration", "exposure"],
    "transforms": ["local_to_world", "world_to_marker", "fisheye_to_marker"],
    "asset": ["path"],
    "material": ["base_color", "roughness", "metallic"],
    "light": ["kind", "path", "images", "exposure_times", "device", "lobes"],
    "light.lens": ["model", "fov_deg", "centre", "radius"],
}  # fmt: skip

TOML_VALUES = st.recursive(
    st.one_of(NUMBERS, st.booleans(), st.text(max_size=8)),
    lambda inner: st.lists(inner, max_size=4),
    max_leaves=8,
)


def _toml(value) -> str:
    """One TOML value (tomllib reads it back as ``value``)."""
    if isinstance(value, bool):
        return "true" if value else "false"
    if isinstance(value, int):
        return str(value)
    if isinstance(value, float):
        if math.isnan(value):
            return "nan"
        if math.isinf(value):
            return "inf" if value > 0 else "-inf"
        return repr(value)
    if isinstance(value, str):
        return json.dumps(value)
    return "[" + ", ".join(_toml(v) for v in value) + "]"


@st.composite
def scene_texts(draw) -> str:
    sections = {}
    for name, keys in SCENE_KEYS.items():
        if draw(st.booleans()):
            chosen = draw(st.lists(st.sampled_from(keys), max_size=3, unique=True))
            sections[name] = {k: draw(TOML_VALUES) for k in chosen}
    if draw(st.booleans()):  # a key or section nobody knows
        name = draw(st.sampled_from([*SCENE_KEYS, "lights", "extra"]))
        key = draw(st.from_regex(r"[a-z_]{1,10}", fullmatch=True))
        sections.setdefault(name, {})[key] = draw(TOML_VALUES)
    return "".join(
        f"[{name}]\n" + "".join(f"{k} = {_toml(v)}\n" for k, v in body.items())
        for name, body in sections.items()
    )


@FUZZ
@given(text=scene_texts())
def test_fuzzed_scene_files(fuzz_dir, text):
    from prtar.ar import scene

    path = fuzz_dir / "fuzzed.toml"
    path.write_text(text)
    try:
        s = scene.load(path)
    except PrtarError as exc:
        assert "\n" not in str(exc) and str(path) in str(exc), str(exc)
        event("refused")
        return
    event("read")
    numbers = [s.target.size, s.target.separation, s.paper_albedo, s.hold_frames]
    numbers += [s.light.lens["fov_deg"], *np.ravel(s.exposure), *s.light.exposure_times]
    numbers += [*np.ravel(s.local_to_world), *np.ravel(s.fisheye_to_marker)]
    numbers += [*s.material.get("base_color", []), s.light.lens.get("radius", 1.0)]
    assert all(math.isfinite(float(v)) for v in numbers), text
    assert s.target.size > 0 and 1 <= s.light.lobes <= 10 and s.hold_frames >= 0
