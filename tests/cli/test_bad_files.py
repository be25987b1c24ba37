"""Every value read from a file is checked before use: bad assets, light files, scene files and
images, each through the command that reads it, give exit 2, one line naming the file and the
problem, no traceback and nothing written (``test_bad_input._run``'s contract).

The bad files are made here from good ones (``test_bad_input.files``), edited by hand: a
manifest value of the wrong type or out of range, NaN or infinite arrays, indices out of
range, archive members larger than the manifest says, images whose header promises more
pixels than prtar reads.
"""

# ruff: noqa: F811 (the tests take the imported fixture `files` by name)
from __future__ import annotations

import json
import time
import tracemalloc
import zlib
from pathlib import Path

import numpy as np
import pytest

from prtar.cli import main
from tests.asset_files import replace_member, rewrite, rewrite_light
from tests.cli.test_bad_input import _run, files  # noqa: F401 (the shared fixture)

# -- assets ----------------------------------------------------------------------------------


def _set(key, value):
    return lambda m, a: m.update({key: value})


def _nan(name, index=0):
    def change(m, a):
        a[name] = a[name].copy()
        a[name].reshape(-1)[index] = np.nan

    return change


def _faces_out_of_range(m, a):
    a["faces"] = a["faces"].copy()
    a["faces"][0, 0] = m["vertices"]


def _sample_out_of_range(m, a):
    a["visibility_sample"] = a["visibility_sample"].copy()
    a["visibility_sample"][0] = -1


def _texture(channels):
    def change(m, a):
        m["parts"][0]["textures"] = ["baseColorTexture"]
        a["texture_0_baseColorTexture"] = np.zeros((4, 4, channels), np.uint8)

    return change


#: (change to the manifest and arrays, what the line says)
ASSETS = [
    (_set("resolution", "8"), "resolution: expected int, got str"),
    (_set("resolution", 0), "resolution: expected int >= 1"),
    (_set("resolution", 10**9), "resolution: expected int <= 1024"),
    (_set("parts", 5), "parts: expected array, got int"),
    (_set("parts", []), "parts"),
    (_set("vertices", -1), "vertices"),
    (_set("has_uvs", "no"), "has_uvs: expected bool"),
    (_set("floor_shape", [3]), "floor_shape"),
    (_set("version", 99), "version 99 is not supported"),
    (_set("version", "4"), "version '4' is not supported"),
    (_set("version", 2), "older prtar"),
    (_set("format", "prtar-light"), "is a light file"),
    (_set("format", "prtar-scene"), "not a prtar asset"),
    (_set("resolutoin", 4), "unknown key 'resolutoin'; did you mean 'resolution'?"),
    (lambda m, a: m["parts"][0].update(faces="all"), "parts[0].faces"),
    (lambda m, a: m["parts"][0]["material"].update(roughnessFactor=float("nan")), "roughness"),
    (lambda m, a: m["parts"][0]["material"].update(baseColorFactor=[2, 0, 0, 1]), "baseColor"),
    (lambda m, a: m["parts"][0].update(textures=["albedoTexture"]), "textures[0]"),
    (_nan("coefficients"), "coefficients holds 1 NaN"),
    (_nan("ssdf_mean"), "ssdf_mean holds 1 NaN"),
    (_nan("vertices"), "vertices holds 1 NaN"),
    (_nan("normals", 4), "normals holds 1 NaN"),
    (_nan("local_to_world"), "local_to_world"),
    (_faces_out_of_range, "faces index vertices out of range"),
    (_sample_out_of_range, "visibility_sample index out of range"),
    (_texture(7), "has shape (4, 4, 7), expected ('any', 'any', '1–4')"),
    (_texture(0), "has shape (4, 4, 0)"),
    (lambda m, a: m["parts"][0].update(textures=["baseColorTexture"]), "no array"),
    (lambda m, a: a.update(coefficients=a["coefficients"][:-1]), "coefficients has shape"),
    (lambda m, a: a.update(faces=a["faces"].astype(np.float32)), "faces has dtype"),
]


@pytest.mark.parametrize("change,expect", ASSETS, ids=[e for _, e in ASSETS])
def test_a_bad_asset_is_one_line(files, tmp_path, capsys, change, expect):
    bad = tmp_path / "bad.prtar"
    rewrite(files / "asset.prtar", bad, change)
    err = _run(["inspect", bad], capsys)
    assert expect in err and str(bad) in err, err


def test_an_asset_manifest_that_is_a_list_is_one_line(files, tmp_path, capsys):
    import zipfile

    bad = tmp_path / "list.prtar"
    blob = np.frombuffer(json.dumps([1, 2, 3]).encode(), np.uint8)
    with np.load(files / "asset.prtar") as z:
        arrays = {k: z[k] for k in z.files if k != "manifest"}
    with open(bad, "wb") as f:
        np.savez(f, manifest=blob, **arrays)
    assert zipfile.is_zipfile(bad)
    err = _run(["inspect", bad], capsys)
    assert "not a prtar asset" in err


@pytest.mark.parametrize(
    "argv,folder",
    [
        (["render", "IN", "--light", "{d}/room.light", "--renderer", "numpy", "-o", "OUT.png"], 0),
        (["export", "IN", "--light", "{d}/room.light", "-o", "OUT"], 1),
        (["validate", "IN", "--light", "{d}/room.light", "-o", "OUT"], 1),
    ],
)
def test_nan_vertices_reach_no_command(files, tmp_path, capsys, argv, folder):
    # the web page's JSON once held NaN and did not parse; the renderers drew nothing
    bad = tmp_path / "nan.prtar"
    rewrite(files / "asset.prtar", bad, _nan("vertices"))
    out = tmp_path / "out"
    filled = [
        str(bad) if a == "IN" else a.replace("{d}", str(files)).replace("OUT", str(out))
        for a in argv
    ]
    target = Path(filled[-1])
    err = _run(filled, capsys, target, folder_out=bool(folder))
    assert "vertices holds 1 NaN" in err, err


def _peak_of(call) -> tuple[int, float]:
    """(peak bytes Python and numpy allocated, seconds) while ``call()`` runs."""
    tracemalloc.start()
    start = time.perf_counter()
    try:
        call()
    finally:
        _, peak = tracemalloc.get_traced_memory()
        tracemalloc.stop()
    return peak, time.perf_counter() - start


def test_an_asset_member_larger_than_its_manifest_says_is_not_decompressed(
    files,
    tmp_path,
    capsys,
):
    # 256 MiB of zeros deflate to ~250 KB: "vertices" claims 2²⁴ rows where the manifest says 8
    bad = tmp_path / "bomb.prtar"
    rows = 1 << 24
    header = {"descr": "<f4", "fortran_order": False, "shape": (rows, 4)}
    replace_member(files / "asset.prtar", bad, "vertices", header, rows * 16)
    assert bad.stat().st_size < 4 << 20
    err = None

    def run():
        nonlocal err
        err = _run(["inspect", bad], capsys)

    peak, seconds = _peak_of(run)
    assert "vertices has shape (16777216, 4), expected" in err, err
    assert peak < 32 << 20 and seconds < 5, (peak, seconds)


def test_an_asset_member_whose_zip_entry_disagrees_with_its_header_is_one_line(
    files,
    tmp_path,
    capsys,
):
    from prtar.visibility import load

    good = load(files / "asset.prtar")
    n = len(good.vertices)
    bad = tmp_path / "long.prtar"
    header = {"descr": "<f4", "fortran_order": False, "shape": (n, 3)}
    replace_member(files / "asset.prtar", bad, "vertices", header, n * 12 + (64 << 20))
    err = _run(["inspect", bad], capsys)
    assert "member vertices is corrupt" in err and "declares" in err, err


def test_an_unknown_member_is_never_read(files, tmp_path):
    from prtar.visibility import load

    bad = tmp_path / "extra.prtar"
    header = {"descr": "<f4", "fortran_order": False, "shape": (1 << 26,)}
    replace_member(files / "asset.prtar", bad, "extra", header, 1 << 28)
    peak, _ = _peak_of(lambda: load(bad))
    assert peak < 32 << 20, peak


# -- light files -----------------------------------------------------------------------------


def _light_value(name, value, index=0):
    def change(m, a):
        a[name] = a[name].copy()
        a[name].reshape(-1)[index] = value

    return change


def _light_level_bomb(m, a):
    m["level_resolutions"][0] = 1024
    m["level_resolutions"][1] = 1024


#: (change to the manifest and arrays, what the line says)
LIGHTS = [
    (_light_value("residual_sh", np.nan), "residual_sh holds 1 NaN"),
    (_light_value("lobe_sharpness", -3.0), "lobe_sharpness must be > 0"),
    (_light_value("lobe_sharpness", 0.0), "lobe_sharpness must be > 0"),
    (_light_value("lobe_sharpness", 1e9), "lobe_sharpness must be ≤"),
    (_light_value("lobe_amplitude", -598.0), "lobe_amplitude must be ≥ 0"),
    (_light_value("lobe_amplitude", np.inf), "lobe_amplitude holds 1 NaN or infinite"),
    (_light_value("level_0", np.inf), "level_0 holds 1 NaN or infinite"),
    (_light_value("level_3", -1.0), "level_3 must be ≥ 0"),
    (_light_value("environment", np.nan), "environment holds 1 NaN"),
    (_light_value("lobe_axes", 5.0), "lobe_axes must be unit vectors"),
    (lambda m, a: m.update(lobes="3"), "lobes: expected int, got str"),
    (lambda m, a: m.update(lobes=10**6), "lobes: expected int <="),
    (lambda m, a: m.update(lobes=m["lobes"] + 1), "lobe_axes has shape"),
    (lambda m, a: m.update(version="2"), "version '2' is not supported"),
    (lambda m, a: m.update(levles=3), "unknown key 'levles'; did you mean 'lobes'?"),
    (lambda m, a: m.update(sharpness_levels=[float("nan")] * 7), "sharpness_levels[0]"),
    (lambda m, a: m.update(sharpness_levels=m["sharpness_levels"][::-1]), "must decrease"),
    (lambda m, a: m.update(level_resolutions=[10**7] * 7), "level_resolutions[0]"),
    (lambda m, a: m.update(level_resolutions=[16] * 3), "level_resolutions"),
    (_light_level_bomb, "level_0 has shape"),
    (
        lambda m, a: m.update(
            sharpness_levels=[256.0 / 2**i for i in range(9)], level_resolutions=[1304] * 9
        ),
        "GiB of levels",
    ),
    (lambda m, a: a.pop("level_2"), "no array 'level_2'"),
    (lambda m, a: a.update(residual_sh=np.zeros((4, 3))), "residual_sh has shape"),
    (lambda m, a: a.update(environment=np.ones((8, 8, 3), np.float32)), "environment shape"),
]


@pytest.mark.parametrize("change,expect", LIGHTS, ids=[e for _, e in LIGHTS])
def test_a_bad_light_file_is_one_line(files, tmp_path, capsys, change, expect):
    bad = tmp_path / "bad.light"
    rewrite_light(files / "room.light", bad, change)
    out = tmp_path / "out.png"
    argv = ["render", files / "asset.prtar", "--light", bad, "--renderer", "numpy", "-o", out]
    err = _run(argv, capsys, out)
    assert expect in err and str(bad) in err, err


def test_validate_refuses_a_nan_light(files, tmp_path, capsys):
    # it once reported "PSNR nan" and exited 0
    bad = tmp_path / "nan.light"
    rewrite_light(files / "room.light", bad, _light_value("residual_sh", np.nan))
    out = tmp_path / "report"
    argv = ["validate", files / "asset.prtar", "--light", bad, "-o", out]
    err = _run(argv, capsys, out, folder_out=True)
    assert "residual_sh" in err


def test_a_light_level_larger_than_declared_is_not_decompressed(
    files,
    tmp_path,
    capsys,
):
    bad = tmp_path / "bomb.light"
    r = 2048
    header = {"descr": "<f4", "fortran_order": False, "shape": (6, r, r, 3)}
    replace_member(files / "room.light", bad, "level_0", header, 6 * r * r * 12)
    err = None

    def run():
        nonlocal err
        out = tmp_path / "out.png"
        err = _run(["render", files / "asset.prtar", "--light", bad, "-o", out], capsys, out)

    peak, _ = _peak_of(run)
    assert "level_0 has shape (6, 2048, 2048, 3)" in err, err
    assert peak < 64 << 20, peak


# -- scene files -----------------------------------------------------------------------------

#: (TOML text replacing or adding to the template's, what the line says)
SCENES = [
    ("[marker]\nsise = 0.15\n", "unknown key '[marker] sise'; did you mean 'size'?"),
    ("[lights]\nkind = 'image'\n", "unknown section [lights]; did you mean [light]?"),
    ("[material]\ncolour = [1, 1, 1]\n", "unknown key '[material] colour'"),
    ("[light.lens]\nfov = 185\n", "did you mean 'fov_deg'?"),
    ("[marker]\nsize = 'big'\n", "[marker] size: expected float, got str"),
    ("[marker]\nsize = nan\n", "[marker] size: expected float > 0.0"),
    ("[marker]\nsize = inf\n", "[marker] size"),
    ("[marker]\nid = 1.5\n", "[marker] id: expected int, got float"),
    ("[marker]\nhold_frames = -1\n", "[marker] hold_frames"),
    ("[marker]\ngrid = [0, 2]\n", "[marker] grid[0]"),
    ("[marker]\npaper_albedo = 2\n", "[marker] paper_albedo"),
    ("[camera]\nexposure = true\n", "[camera] exposure"),
    ("[camera]\nexposure = [1, nan, 1]\n", "[camera] exposure[1]"),
    ("[camera]\ncalibration = 3\n", "[camera] calibration"),
    ("[transforms]\nlocal_to_world = 'eye'\n", "[transforms] local_to_world"),
    ("[transforms]\nlocal_to_world = [[nan,0,0,0],[0,1,0,0],[0,0,1,0],[0,0,0,1]]\n", "[0][0]"),
    ("[material]\nbase_color = [nan, 0.5, 0.5]\n", "[material] base_color[0]"),
    ("[material]\nroughness = -0.5\n", "[material] roughness"),
    ("[material]\nbase_color = 0.5\n", "[material] base_color"),
    ("[light.lens]\nradius = -5\n", "[light.lens] radius: expected float > 0.0"),
    ("[light.lens]\nfov_deg = 'wide'\n", "[light.lens] fov_deg"),
    ("[light.lens]\ncentre = [1]\n", "[light.lens] centre"),
    ("[light]\nlobes = '8'\n", "[light] lobes: expected int, got str"),
    ("[light]\nlobes = 0\n", "[light] lobes"),
    ("[light]\nkind = 'sun'\n", "[light] kind"),
    ("[light]\ndevice = -1\n", "[light] device"),
    (
        "[light]\nkind = 'bracketed'\nimages = ['a.jpg', 'b.jpg']\nexposure_times = [-1, 1]\n",
        "[light] exposure_times[0]",
    ),  # fmt: skip
    ("[asset]\npath = 5\n", "[asset] path"),
]


def _scene(files, tmp_path, text: str) -> Path:
    """The template scene of ``files`` (its paths made absolute) with the sections of
    ``text`` in place of the template's."""
    import tomllib

    doc = tomllib.loads((files / "scene.toml").read_text())
    lines = [
        "[camera]",
        f'calibration = "{files / "calib.yaml"}"',
        "[asset]",
        f'path = "{files / "asset.prtar"}"',
        "[light]",
        'kind = "image"',
        f'path = "{files / "fisheye.jpg"}"',
    ]
    assert doc["light"]["kind"] == "image"
    sections = {s.split("]")[0] for s in text.split("[")[1:]}
    keep, section = [], None
    for line in lines:
        if line.startswith("["):
            section = line[1:-1]
        if section not in sections:
            keep.append(line)
    path = tmp_path / "bad.toml"
    path.write_text("\n".join(keep) + "\n" + text)
    return path


@pytest.mark.parametrize("text,expect", SCENES, ids=[e for _, e in SCENES])
def test_a_bad_scene_file_is_one_line(files, tmp_path, capsys, text, expect):
    scene = _scene(files, tmp_path, text)
    out = tmp_path / "out.mp4"
    argv = ["ar", "--scene", scene, "--video", files / "image.png", "-o", out]
    err = _run(argv, capsys, out)
    assert expect in err and str(scene) in err, err


def test_the_good_scene_used_above_is_good(files, tmp_path):
    from prtar.ar import scene

    s = scene.load(_scene(files, tmp_path, "[marker]\nsize = 0.1\n"))
    assert s.target.size == 0.1 and s.light.kind == "image" and s.material == {}


# -- images ----------------------------------------------------------------------------------


def _png(path: Path, width: int, height: int, data: bytes = b"") -> Path:
    """A PNG file whose header says width × height RGB (its pixel data: ``data``, deflated)."""

    def chunk(kind: bytes, body: bytes) -> bytes:
        crc = zlib.crc32(kind + body) & 0xFFFFFFFF
        return len(body).to_bytes(4, "big") + kind + body + crc.to_bytes(4, "big")

    ihdr = width.to_bytes(4, "big") + height.to_bytes(4, "big") + bytes([8, 2, 0, 0, 0])
    path.write_bytes(
        b"\x89PNG\r\n\x1a\n"
        + chunk(b"IHDR", ihdr)
        + chunk(b"IDAT", zlib.compress(data))
        + chunk(b"IEND", b"")
    )
    return path


IMAGE_COMMANDS = {
    "light": ["light", "IN", "--lobes", "2", "-o", "OUT.light"],
    "light --fisheye": ["light", "IN", "--fisheye-input", "--lobes", "2", "-o", "OUT.light"],
    "render --background": [
        "render",
        "{d}/asset.prtar",
        "--light",
        "{d}/room.light",
        "--renderer",
        "numpy",
        "--size",
        "32x24",
        "--background",
        "IN",
        "-o",
        "OUT.png",
    ],
    "render --light map": [
        "render",
        "{d}/asset.prtar",
        "--light",
        "IN",
        "--renderer",
        "numpy",
        "--size",
        "32x24",
        "-o",
        "OUT.png",
    ],
    "render --material svbrdf": [
        "render",
        "{d}/asset.prtar",
        "--light",
        "{d}/room.light",
        "--renderer",
        "numpy",
        "--size",
        "32x24",
        "--material",
        "svbrdf:exponent_map=IN",
        "-o",
        "OUT.png",
    ],
}


def _fill_image(argv, files, image, out):
    return [
        a.replace("{d}", str(files)).replace("IN", str(image)).replace("OUT", str(out))
        for a in argv
    ]


@pytest.mark.parametrize("command", sorted(IMAGE_COMMANDS))
@pytest.mark.parametrize("problem", ["16000 × 16000", "0 × 0", "0 × 5"])
def test_an_image_beyond_the_pixel_budget_is_refused_from_its_header(
    files,
    tmp_path,
    capsys,
    command,
    problem,
):
    w, h = (int(v) for v in problem.split(" × "))
    image = _png(tmp_path / "big.png", w, h)
    argv = _fill_image(IMAGE_COMMANDS[command], files, image, tmp_path / "out")
    out = Path(argv[-1])
    start = time.perf_counter()
    err = _run(argv, capsys, out)
    assert str(image) in err, err
    assert ("megapixels" if w else "no pixels") in err, err
    assert time.perf_counter() - start < 10


def test_a_radiance_hdr_beyond_the_budget_is_refused(files, tmp_path, capsys):
    image = tmp_path / "big.hdr"
    image.write_bytes(b"#?RADIANCE\nFORMAT=32-bit_rle_rgbe\n\n-Y 100000 +X 200000\n")
    out = tmp_path / "out.light"
    err = _run(["light", image, "-o", out], capsys, out)
    assert "200000×100000" in err, err


def test_bracketed_exposures_too_small_to_calibrate_are_one_line(
    files,
    tmp_path,
    capsys,
):
    import cv2

    for name in ("a.png", "b.png"):
        cv2.imwrite(str(tmp_path / name), np.full((1, 1, 3), 128, np.uint8))
    out = tmp_path / "out.light"
    argv = ["light", tmp_path / "a.png", tmp_path / "b.png", "--exposures", "0.1", "0.01"]
    err = _run([*argv, "--fisheye-input", "-o", out], capsys, out)
    assert "too small to calibrate" in err, err


def _edge_images(d: Path) -> list[Path]:
    import cv2

    images = {
        "one.png": np.full((1, 1, 3), 128, np.uint8),
        "one_gray.png": np.full((1, 1), 128, np.uint8),
        "one_by_two.png": np.full((1, 2, 3), 128, np.uint8),
        "gray.png": np.full((32, 64), 128, np.uint8),
        "gray16.png": np.full((32, 64), 30000, np.uint16),
        "rgb16.png": np.full((32, 64, 3), 30000, np.uint16),
        "rgba.png": np.full((32, 64, 4), 200, np.uint8),
    }
    for name, pixels in images.items():
        cv2.imwrite(str(d / name), pixels)
    return [d / name for name in images]


@pytest.mark.parametrize("command", sorted(IMAGE_COMMANDS))
def test_edge_case_images_work_or_are_one_line(files, tmp_path, capsys, command):
    # 1×1, single channel, 16-bit, alpha: once ZeroDivisionError and cv2.error tracebacks
    images = _edge_images(tmp_path)
    if command == "render --light map":  # each a light fit: the 2:1 maps (others are refused)
        images = [p for p in images if p.name in ("one_by_two.png", "gray16.png", "rgba.png")]
    if command == "light --fisheye":  # each a light fit: the smallest and the 16-bit
        images = [p for p in images if p.name in ("one.png", "one_gray.png", "gray16.png")]
    for image in images:
        argv = _fill_image(IMAGE_COMMANDS[command], files, image, tmp_path / "out")
        try:
            code = main(argv)
        except SystemExit as exc:
            code = exc.code
        err = capsys.readouterr().err
        assert code in (0, 2), (image.name, code, err)
        if code == 2:
            lines = [line for line in err.splitlines() if "warning" not in line]
            assert len(lines) == 1 and lines[0].startswith("prtar "), (image.name, err)


# -- the asset's own numbers: components, floor, textures -------------------------------------


def test_an_asset_of_zero_components_renders_no_negative_radiance(files, tmp_path):
    # K = 0 keeps only the mean SSDF, which reads as blocked nearly everywhere: the SH
    # residual once shaded alone, negative where the lobes outshine the map
    from prtar import data
    from prtar.render.image import read_image_linear

    asset = tmp_path / "k0.prtar"
    light = tmp_path / "studio.light"
    assert (
        main(
            [
                "precompute",
                str(data.path("bunny.glb")),
                "--components",
                "0",
                "--resolution",
                "8",
                "--floor-resolution",
                "16",
                "--quiet",
                "-o",
                str(asset),
            ]
        )
        == 0
    )
    assert main(["light", str(data.path("studio.exr")), "-o", str(light)]) == 0
    for renderer in ("numpy", "gl"):
        out = tmp_path / f"{renderer}.exr"
        argv = ["render", asset, "--light", light, "--renderer", renderer, "--size", "96x72"]
        assert main([str(a) for a in [*argv, "-o", out]]) == 0
        image = read_image_linear(out)
        assert np.isfinite(image).all() and image.min() >= 0.0, (renderer, image.min())


@pytest.mark.parametrize("value", ["inf", "nan", "-1", "0"])
def test_precompute_floor_extent_must_be_finite_and_positive(
    files,
    tmp_path,
    capsys,
    value,
):
    out = tmp_path / "out.prtar"
    argv = ["precompute", files / "box.ply", "--up", "+Z", "--floor-extent", value, "-o", out]
    err = _run(argv, capsys, out)
    assert "--floor-extent" in err, err


def test_a_gltf_texture_whose_image_is_missing_is_one_line(tmp_path, capsys):
    import trimesh
    from PIL import Image

    box = trimesh.creation.box((0.1, 0.1, 0.1))
    uv = np.random.default_rng(0).random((len(box.vertices), 2))
    image = Image.fromarray(np.full((8, 8, 3), 200, np.uint8))
    material = trimesh.visual.material.PBRMaterial(name="paint", baseColorTexture=image)
    box.visual = trimesh.visual.TextureVisuals(uv=uv, material=material)
    box.export(tmp_path / "box.gltf")
    doc = json.loads((tmp_path / "box.gltf").read_text())
    doc["images"] = [{"uri": "paint.png"}]  # an external image, and no such file
    (tmp_path / "box.gltf").write_text(json.dumps(doc))
    out = tmp_path / "box.prtar"
    argv = ["precompute", tmp_path / "box.gltf", "--resolution", "4", "--floor-resolution", "4"]
    err = _run([*argv, "-o", out], capsys, out)
    assert "baseColorTexture's image 'paint.png' could not be read" in err, err
    # with the image in place the same file precomputes
    image.save(tmp_path / "paint.png")
    assert main([str(a) for a in [*argv, "--quiet", "-o", out]]) == 0
