"""``prtar export``: the site's files, read back by independent readers (trimesh for the
glTF, the container's own layout for the textures), and its one-line errors."""

from __future__ import annotations

import io
import json

import numpy as np
import pytest

from prtar.ar.exposure import run_stops
from prtar.cli import main
from prtar.web import container, export


def test_site_has_every_file(web_files):
    site = web_files["site"]
    for name in (
        "index.html",
        "embed.html",
        "prtar-viewer.js",
        "asset.glb",
        "asset.prtw",
        "scene.json",
        "lights/studio.prtw",
        "lights/city.prtw",
    ):
        assert (site / name).is_file(), name
    scene = json.loads((site / "scene.json").read_text())
    assert scene["lights"] == ["studio", "city"]
    assert set(scene["programs"]) == {
        "object",
        "object_plain",
        "floor",
        "depth",
        "coverage",
        "refine_stats",
        "refine_mask",
        "refine_depth",
        "refine_resolve",
        "refine_total",
        "display",
        "display_photo",
        "display_passthrough",
        "backdrop",
    }
    # the refinement's sub-pixel shading: the object program without specular AA
    assert "#define SPECULAR_AA 1\n" in scene["programs"]["object"]["fragment"]
    assert "#define SPECULAR_AA 0\n" in scene["programs"]["object_plain"]["fragment"]
    # its constants are the desktop renderer's
    from prtar.render.gl import refine

    assert scene["refine"] == {
        "threshold": refine.THRESHOLD,
        "same_surface": refine.SAME_SURFACE,
        "factor": refine.FACTOR,
        "max_tile": refine.MAX_TILE,
        "stats_block": refine.STATS_BLOCK,
    }
    assert [p["plain_program"] for p in scene["parts"]] == ["object_plain"]
    for program in scene["programs"].values():
        for source in program.values():
            assert source.startswith("#version 300 es\n")
            assert "precision highp float;" in source
            assert "//@" not in source  # every snippet marker was filled


def test_glb_carries_the_coefficients_in_the_world_frame(web_files):
    """trimesh reads the glTF back: positions, normals and the _SSDF attributes are the
    asset's arrays; the node rotates +Z up to glTF's +Y up."""
    import trimesh

    from prtar import visibility
    from prtar.render.geometry import asset_mesh

    asset = visibility.load(web_files["asset"])
    vertices, faces, normals, _ = asset_mesh(asset)
    scene = trimesh.load(
        io.BytesIO((web_files["site"] / "asset.glb").read_bytes()),
        file_type="glb",
        process=False,
    )
    ((name, mesh),) = scene.geometry.items()
    np.testing.assert_allclose(mesh.vertices, vertices, atol=1e-7)
    np.testing.assert_array_equal(mesh.faces, faces)
    k = asset.coefficients.shape[1]
    groups = [mesh.vertex_attributes[f"_SSDF{i}"] for i in range(-(-k // 4))]
    packed = np.concatenate(groups, axis=1)
    np.testing.assert_array_equal(packed[:, :k], asset.coefficients)
    assert np.all(packed[:, k:] == 0)
    transform, _ = scene.graph[scene.graph.nodes_geometry[0]]
    np.testing.assert_allclose(transform[:3, :3] @ [0, 0, 1], [0, 1, 0], atol=1e-12)


def test_textures_are_the_gl_renderers_uploads(web_files):
    """The asset container holds exactly what GLRenderer uploads (layout.cube_maps of the
    SSDF basis, the f_h table) and the asset's floor occlusion runs; the light holds its
    padded levels and the floor weights the GL renderer sums (shading.floor_light_weights)."""
    from prtar import lighting, visibility
    from prtar.render.gl import layout
    from prtar.render.gl.fh import fh_texture_data

    asset = visibility.load(web_files["asset"])
    header, textures = container.read(web_files["site"] / "asset.prtw")
    basis = layout.cube_maps(asset.ssdf_basis, asset.resolution)
    for i, b in enumerate(basis):
        # half floats: GLRenderer's float32 maps rounded to half
        np.testing.assert_array_equal(textures[f"ssdf_at_basis{i}"], b.astype(np.float16))
    np.testing.assert_array_equal(textures["fh_table"][..., 0], fh_texture_data()["values"])
    np.testing.assert_array_equal(textures["floor_run_indptr"], asset.floor_run_indptr)
    np.testing.assert_array_equal(textures["floor_runs"], asset.floor_runs)
    assert header["format"] == "prtar-web"

    light = lighting.load(web_files["lights"]["studio"])
    lheader, ltex = container.read(web_files["site"] / "lights" / "studio.prtw")
    assert lheader["sharpness_levels"] == sorted(light.sharpness_levels)
    stack, order, resolution = layout.level_layers(light.prefiltered_levels, light.sharpness_levels)
    for i in range(len(order)):
        n = int(resolution[i]) + 2
        level = ltex[f"level{i}"].astype(np.float32)
        # float16 storage, the mantissa rounded to export.LEVEL_MANTISSA_BITS: within
        # 2^-(bits + 1) of the float32 stack the GL renderer uses
        bits = export.LEVEL_MANTISSA_BITS
        np.testing.assert_allclose(
            level, stack[6 * i : 6 * i + 6, :n, :n, :3], rtol=2.0 ** -(bits + 1), atol=1e-6
        )
    # the lobes and the per-vertex hybrid term of the light as the GL renderer shades it on
    # this asset (its split between the SSDF and the SH transfer, prtar.render.hybrid)
    from prtar.render import hybrid, reference, shading

    shaded = hybrid.hybrid_light(light, hybrid.HybridSample.from_asset(asset))
    np.testing.assert_allclose(lheader["lobes"]["sharpness"], shaded.lobes.sharpness, rtol=1e-6)
    np.testing.assert_allclose(
        np.asarray(lheader["lobes"]["amplitude"]), shaded.lobes.rgb_amplitude(), rtol=1e-5
    )
    expected = shading.residual_transfer(reference.world_sh_transfer(asset), shaded.residual_sh)
    assert lheader["vertices"] == len(asset.vertices)
    np.testing.assert_allclose(ltex["residual"], expected, rtol=1e-5, atol=1e-6)

    assert lheader["floor_resolution"] == asset.resolution
    np.testing.assert_allclose(
        ltex["floor_weights"], shading.floor_light_weights(light, asset.resolution), rtol=1e-6
    )


def test_container_round_trip_and_bad_files(tmp_path):
    from prtar.errors import PrtarError

    rng = np.random.default_rng(3)
    cube = rng.normal(size=(6, 5, 5, 4)).astype(np.float32)
    flat = rng.normal(size=(3, 7, 1)).astype(np.float16)
    data = container.pack({"note": "x"}, {"c": ("cube", cube), "t": ("2d", flat)})
    header, textures = container.unpack(data)
    assert header["note"] == "x"
    np.testing.assert_array_equal(textures["c"], cube)
    np.testing.assert_array_equal(textures["t"], flat)
    # the codec is lossless for every dtype and kind; a raw container reads the same
    runs = rng.integers(-(2**31), 2**31 - 1, size=(50, 2)).astype(np.int32)
    for compress in (True, False):
        data2 = container.pack({}, {"c": ("cube", cube), "r": ("data", runs)}, compress)
        assert (container.unpack(data2)[0]["textures"]["r"].get("codec") is not None) == compress
        np.testing.assert_array_equal(container.unpack(data2)[1]["r"], runs)
        np.testing.assert_array_equal(container.unpack(data2)[1]["c"], cube)
    # round_half: the mantissa's low bits dropped, within 2^-(bits + 1), sign kept
    values = np.array([1.0, 1.001, -3.3, 6.1e4, 1e-4], np.float32)
    rounded = container.round_half(values, 7)
    assert rounded.dtype == np.float16
    assert not np.any(rounded.view(np.uint16) & 0b111)
    np.testing.assert_allclose(rounded.astype(np.float32), values, rtol=2.0**-8)
    with pytest.raises(PrtarError, match="no PRTW header"):
        container.unpack(b"not a container")
    with pytest.raises(PrtarError, match="truncated"):
        container.unpack(data[:-8])
    with pytest.raises(ValueError, match="cube must be"):
        container.pack({}, {"c": ("cube", cube[:5])})


def test_export_bad_input_is_one_line_and_writes_nothing(web_files, tmp_path, capsys):
    from prtar import data

    asset, light = str(web_files["asset"]), str(web_files["lights"]["city"])
    cases = [
        ([str(data.path("bunny.glb")), "--light", light], "make an asset first"),
        ([asset, "--light", str(tmp_path / "none.light")], "no such light file"),
        (
            [asset, "--light", light, "--background", str(tmp_path / "no.jpg")],
            "no such background image",
        ),
    ]
    for args, message in cases:
        out = tmp_path / "site"
        assert main(["export", *args, "-o", str(out), "--quiet"]) == 2
        err = capsys.readouterr().err.strip()
        assert message in err and len(err.splitlines()) == 1, err
        assert not out.exists()
        assert list(tmp_path.glob(".site*")) == []  # no temporary folder left behind
    (tmp_path / "file").write_text("x")
    assert main(["export", asset, "--light", light, "-o", str(tmp_path / "file")]) == 2
    assert "this is a file; the output is a folder" in capsys.readouterr().err


def test_export_replaces_an_old_site_whole(web_files, tmp_path):
    from prtar.fileio import FOLDER_MARKER, FOLDER_MARKER_TEXT

    asset, light = str(web_files["asset"]), str(web_files["lights"]["city"])
    out = tmp_path / "site"
    out.mkdir()  # an earlier site of prtar's (a user's folder is refused: tests/cli)
    (out / FOLDER_MARKER).write_text(FOLDER_MARKER_TEXT)
    (out / "stale.txt").write_text("old")
    assert main(["export", asset, "--light", light, "-o", str(out), "--quiet"]) == 0
    assert not (out / "stale.txt").exists()
    assert json.loads((out / "scene.json").read_text())["lights"] == ["city"]


def test_demo_writes_the_web_page_and_links_it(web_files, tmp_path):
    """`prtar demo`'s step 6: the demo's asset and light exported beside the report, which
    links it (the page itself is tested in test_browser)."""
    from prtar import lighting, visibility
    from prtar.ar import demo

    asset = visibility.load(web_files["asset"])
    light = lighting.load(web_files["lights"]["city"])
    web = demo._web_page(tmp_path / "web", asset, light)
    assert web["bytes"] == sum(
        p.stat().st_size for p in (tmp_path / "web").rglob("*") if p.is_file()
    )
    scene = json.loads((tmp_path / "web" / "scene.json").read_text())
    assert scene["lights"] == ["fisheye"]
    assert scene["material"]["uniforms"]["m_roughness"] == pytest.approx(demo.MATERIAL["roughness"])
    assert 'href="web/index.html"' in demo._web_paragraph(web)
    assert demo._web_paragraph(None) == ""
    # the page is exposed as the AR run metered: log2 of the median exposure's luminance
    # (reference: 0.25 of radiance to display-linear in every channel is -2 stops)
    assert run_stops([[0.25, 0.25, 0.25], [0.2, 0.3, 0.25], [0.3, 0.2, 0.25]]) == pytest.approx(
        -2.0
    )
    assert run_stops([]) is None
    demo._web_page(tmp_path / "web2", asset, light, -2.0)
    scene = json.loads((tmp_path / "web2" / "scene.json").read_text())
    assert scene["tone"]["exposure"] == {"fisheye": -2.0}


def test_export_takes_the_exposure_an_ar_run_measured(web_files, tmp_path, capsys):
    """``prtar export --exposure FROM_AR_RUN``: the page carries the stops of the run's
    ``--poses`` JSON (``run_stops`` of its frames' measured exposures, as the demo's page)."""
    asset, light = str(web_files["asset"]), str(web_files["lights"]["city"])
    # frame records as prtar.ar.session.frame_record writes them; a lost frame has none
    records = [
        {"frame": i, "status": "tracked", "exposure": e}
        for i, e in enumerate([[0.5, 0.5, 0.5], [0.4, 0.45, 0.6], [0.6, 0.55, 0.4]])
    ] + [{"frame": 3, "status": "lost"}]
    run = tmp_path / "poses.json"
    run.write_text(json.dumps(records))
    stops = run_stops([r["exposure"] for r in records if "exposure" in r])
    # reference: the median exposure (0.5, 0.5, 0.5) has luminance 0.5, −1 stop
    assert stops == pytest.approx(-1.0)
    site = tmp_path / "site"
    assert main(["export", asset, "--light", light, "-o", str(site), "--exposure", str(run)]) == 0
    assert json.loads((site / "scene.json").read_text())["tone"]["exposure"] == {"city": stops}
    assert f"exposure -1.00 stops, as the AR run {run} metered" in capsys.readouterr().err
    # a run with no metered frame, a file that is no run, a missing one: said, exit 2
    (tmp_path / "unmetered.json").write_text(json.dumps(records[3:]))
    (tmp_path / "other.json").write_text(json.dumps({"frames": 4}))
    for name, words in (
        ("unmetered.json", "no frame of this AR run has a measured exposure"),
        ("other.json", "not a prtar ar run's --poses JSON"),
        ("missing.json", "no such prtar ar run"),
    ):
        out = tmp_path / f"site_{name}"
        argv = ["export", asset, "--light", light, "-o", str(out), "--exposure"]
        assert main([*argv, str(tmp_path / name), "--quiet"]) == 2, name
        assert words in capsys.readouterr().err, name


def test_export_says_when_the_site_is_written_off_a_terminal(web_files, tmp_path, capsys):
    # reference: prtar.progress's off-terminal line (pytest's captured stdout is no terminal)
    asset, light = str(web_files["asset"]), str(web_files["lights"]["city"])
    assert main(["export", asset, "--light", light, "-o", str(tmp_path / "site")]) == 0
    out = capsys.readouterr().out
    assert "prtar export: writing the site done" in out
    assert main(["export", asset, "--light", light, "-o", str(tmp_path / "q"), "--quiet"]) == 0
    assert capsys.readouterr().out == ""
