"""The exported page in a real browser (Debian's headless Chromium, SwiftShader WebGL2,
driven by playwright from a loopback http.server): it draws what `prtar render` draws.

Reference: the GL renderer's PNG from the real `prtar render` command at the same camera,
size and material (an independent pipeline around the same shader sources: moderngl on
Mesa, coverage anti-aliasing, CPU compositing and sRGB encoding). A failing comparison
writes both images and their difference beside the test's temporary files.
"""

from __future__ import annotations

from pathlib import Path

import numpy as np
import pytest

from prtar import tol
from prtar.cli import main

pytestmark = [pytest.mark.gl, pytest.mark.slow]

SIZE = "240x180"


def psnr(a: np.ndarray, b: np.ndarray) -> float:
    """PSNR (dB) of two 8-bit images over all pixels and channels."""
    mse = np.mean((a.astype(float) - b.astype(float)) ** 2)
    return float("inf") if mse == 0 else float(10 * np.log10(255.0**2 / mse))


@pytest.fixture(autouse=True)
def plain_coverage_resolve(monkeypatch):
    """The page's coverage resolve has no occlusion edges (WebGL2 cannot read a multisampled
    depth; coverage.frag): the GL renderer is compared with the same resolve. Both refine
    (``prtar.render.gl.refine``, the page's ``web/src/refine.js``) with their defaults."""
    from prtar.render import settings

    monkeypatch.setattr(settings, "STILL", settings.STILL.replace(occlusion_edges=False))


def gl_png(
    web_files,
    tmp_path,
    camera,
    background="plain",
    light="studio",
    material=None,
    refine=None,
    exposure=None,
    tonemap=None,
    extra=(),
):
    """`prtar render` with the GL renderer → (h, w, 3) uint8 RGB (``refine``: its --refine;
    ``exposure``: its --exposure, default auto; ``extra``: more of its options)."""
    import cv2

    tag = camera.replace(":", "_").replace(",", "_") + "_" + Path(background).stem
    out = tmp_path / f"gl_{tag}_{light}_{refine}.png"
    args = [
        "render",
        str(web_files["asset"]),
        "--light",
        str(web_files["lights"][light]),
        "-o",
        str(out),
        "--camera",
        camera,
        "--size",
        SIZE,
        "--background",
        background,
        "--renderer",
        "gl",
        "--quiet",
    ]
    if material:
        args += ["--material", material]
    if refine is not None:
        args += ["--refine", str(refine)]
    if exposure is not None:
        args += ["--exposure", str(exposure)]
    if tonemap is not None:
        args += ["--tonemap", tonemap]
    args += list(extra)
    if "--floor-albedo" not in args:  # the direct light alone, as web_files' site
        args += ["--floor-albedo", "0"]
    assert main(args) == 0
    return cv2.imread(str(out), cv2.IMREAD_COLOR)[..., ::-1].copy()


def open_page(browser, server, query):
    from tests.web.browser import Page

    page = Page(browser, f"{server}/index.html?{query}")
    assert page.ready, page.console_errors
    return page


def site_pixels(browser, site, query, actions=None):
    """The canvas of another exported site (served for this call) as (h, w, 3) uint8 RGB; the
    page must load and draw without a console error. actions : optional callable(Page) run
    before the canvas is read (filling its controls, say)."""
    from tests.web.browser import Page, serve

    with serve(site) as url:
        page = Page(browser, f"{url}/index.html?{query}")
        try:
            assert page.ready, page.console_errors
            if actions is not None:
                actions(page)
            shown = page.pixels()
            assert page.console_errors == []
        finally:
            page.close()
    return shown


def gl_composite(asset, light, material, camera):
    """``GLRenderer``'s frame over ``prtar render``'s plain grey, sRGB 8-bit (h, w, 3)."""
    from prtar.render import composite
    from prtar.render.gl import GLRenderer
    from prtar.render.image import to_srgb8
    from prtar.render.picture import PLAIN_GREY

    with GLRenderer(asset, light, material, camera.width, camera.height) as renderer:
        out = renderer.render(camera)
    background = np.full((camera.height, camera.width, 3), PLAIN_GREY, np.float32)
    return to_srgb8(composite(background, out["color"], out["alpha"], out["floor_ratio"]))


def compare(page_rgb, gl_rgb, tmp_path, name):
    import cv2

    value = psnr(page_rgb, gl_rgb)
    if value < tol.WEB_PSNR_DB:
        diff = np.clip(np.abs(page_rgb.astype(int) - gl_rgb.astype(int)) * 8, 0, 255)
        for tag, img in (("page", page_rgb), ("gl", gl_rgb), ("diff", diff.astype(np.uint8))):
            cv2.imwrite(str(tmp_path / f"{name}_{tag}.png"), img[..., ::-1])
    return value


@pytest.mark.parametrize(
    "camera,background",
    [("orbit:30,25", "plain"), ("orbit:200,40,0.6", "plain"), ("orbit:120,15", "none")],
)
def test_page_draws_what_prtar_render_draws(
    web_files, browser, server, tmp_path, camera, background
):
    page = open_page(browser, server, f"camera={camera}&size={SIZE}&background={background}")
    try:
        shown = page.pixels()
        assert shown.shape == (180, 240, 3)
        assert page.console_errors == []
    finally:
        page.close()
    value = compare(shown, gl_png(web_files, tmp_path, camera, background), tmp_path, "view")
    assert value >= tol.WEB_PSNR_DB, f"{value:.1f} dB (images in {tmp_path})"


@pytest.mark.parametrize("tonemap,exposure", [("agx", "-1.5"), ("reinhard", "auto"), ("clip", "0")])
def test_page_tone_query_is_prtar_render_s(web_files, browser, server, tmp_path, tonemap, exposure):
    """?tonemap= and ?exposure= draw what `prtar render --tonemap --exposure` draws."""
    camera = "orbit:200,40,0.6"
    query = f"camera={camera}&size={SIZE}&ui=0&tonemap={tonemap}&exposure={exposure}"
    page = open_page(browser, server, query)
    try:
        shown = page.pixels()
        assert page.console_errors == []
    finally:
        page.close()
    reference = gl_png(web_files, tmp_path, camera, exposure=exposure, tonemap=tonemap)
    value = compare(shown, reference, tmp_path, f"tone_{tonemap}")
    assert value >= tol.WEB_PSNR_DB, f"{value:.1f} dB (images in {tmp_path})"


def test_page_draws_the_floor_bounce_as_prtar_render(web_files, browser, tmp_path):
    """`prtar export --floor-albedo` bakes the floor's bounce into each light's per-vertex term
    (the GL renderer's in_transfer), and the page then draws what `prtar render
    --floor-albedo` draws; the bounce changes the picture."""
    camera = "orbit:200,10,0.6"
    site = tmp_path / "bounce"
    args = ["export", str(web_files["asset"]), "--light", str(web_files["lights"]["studio"])]
    assert main([*args, "-o", str(site), "--floor-albedo", "0.8", "--quiet"]) == 0
    query = f"camera={camera}&size={SIZE}&ui=0&exposure=0"
    shown = site_pixels(browser, site, query)
    bounce = gl_png(web_files, tmp_path, camera, exposure="0", extra=["--floor-albedo", "0.8"])
    value = compare(shown, bounce, tmp_path, "floor_bounce")
    assert value >= tol.WEB_PSNR_DB, f"{value:.1f} dB (images in {tmp_path})"
    black = gl_png(web_files, tmp_path, camera, exposure="0")
    assert psnr(bounce, black) < tol.WEB_PSNR_DB  # the bounce is there to see
    assert bounce.astype(float).mean() > black.astype(float).mean()


def test_sliders_apply_the_material_live(web_files, browser, server, tmp_path):
    """Moving the sliders re-renders at once, and the result is `prtar render` with that
    material (the slider values go to the same uniforms the GL renderer sets)."""
    camera = "orbit:60,20"
    page = open_page(browser, server, f"camera={camera}&size={SIZE}")
    try:
        before = page.pixels()
        page.page.fill("#roughness", "0.2")
        page.page.fill("#metallic", "1")
        page.page.fill("#base_color", "#d8a040")  # sRGB-ish hex, decoded with γ 2.2
        after = page.pixels()
        colour = page.evaluate("window.prtar.viewer.objectUniforms.m_base_color.value.toArray()")
        # the page keeps the stops metered at export for the exported material
        stops = page.evaluate("window.prtar.viewer.stops")
        assert page.console_errors == []
    finally:
        page.close()
    assert psnr(before, after) < 30  # the object changed visibly
    spec = "ggx:roughness=0.2,metallic=1,color=" + ",".join(f"{c:.6f}" for c in colour[:3])
    reference = gl_png(web_files, tmp_path, camera, material=spec, exposure=stops)
    value = compare(after, reference, tmp_path, "sliders")
    assert value >= tol.WEB_PSNR_DB, f"{value:.1f} dB (images in {tmp_path})"


def test_refinement_takes_the_page_to_prtar_render(web_files, browser, server, tmp_path):
    """A glossy metal under the studio's lamps, where one shading per pixel aliases: the
    page's adaptive supersampling (on by default) draws what `prtar render`'s does, far closer
    than the page without it (``?refine=0``), which in turn is `prtar render --refine 0`."""
    camera = "orbit:60,20"
    shown = {}
    for query in ("", "&refine=0"):
        page = open_page(browser, server, f"camera={camera}&size={SIZE}&ui=0{query}")
        try:
            page.evaluate("window.prtar.viewer.setMaterial('m_roughness', 0.1)")
            page.evaluate("window.prtar.viewer.setMaterial('m_metallic', 1.0)")
            page.evaluate("window.prtar.viewer.render()")
            shown[query] = page.pixels()
            refining = page.evaluate("window.prtar.viewer.refinement !== null")
            colour = page.evaluate(
                "window.prtar.viewer.objectUniforms.m_base_color.value.toArray()"
            )
            stops = page.evaluate("window.prtar.viewer.stops")  # metered at export
            assert page.console_errors == []
        finally:
            page.close()
        assert refining == (query == "")
    spec = "ggx:roughness=0.1,metallic=1,color=" + ",".join(f"{c:.6f}" for c in colour[:3])
    desktop = gl_png(web_files, tmp_path, camera, material=spec, exposure=stops)
    refined = compare(shown[""], desktop, tmp_path, "refined")
    plain = psnr(shown["&refine=0"], desktop)
    assert refined >= tol.WEB_PSNR_DB, f"{refined:.1f} dB (images in {tmp_path})"
    assert refined - plain >= tol.WEB_REFINE_GAIN_DB, f"{refined:.1f} against {plain:.1f} dB"
    off = gl_png(web_files, tmp_path, camera, material=spec, refine=0, exposure=stops)
    value = compare(shown["&refine=0"], off, tmp_path, "unrefined")
    assert value >= tol.WEB_PSNR_DB, f"?refine=0 against --refine 0: {value:.1f} dB"


#: the page's refinement mask (an R8 target) read back as (h, w) bytes, row 0 = image row 0
READ_MASK = """() => {
  const v = window.prtar.viewer;
  const t = v.refinement.mask;
  const out = new Uint8Array(t.width * t.height);
  v.renderer.readRenderTargetPixels(t, 0, 0, t.width, t.height, out);
  return Array.from(out);
}"""


@pytest.mark.parametrize("camera", [(30.0, 25.0), (200.0, 40.0)])
def test_page_refines_the_pixels_the_desktop_refines(web_files, browser, server, camera):
    """The page's refinement mask (contrast against the object's RMS colour, summed exactly
    in two passes, occlusion edges from a DepthTexture of the centres' depth) against
    ``GLRenderer``'s (``RefinePass.mask_texture``) at the same camera: they agree but for a
    few pixels where the two first resolves differ by a rounding."""
    from prtar import lighting, visibility
    from prtar.cli._load import asset_material, frame_object
    from prtar.render.gl import GLRenderer

    w, h = (int(v) for v in SIZE.split("x"))
    page = open_page(browser, server, f"camera=orbit:{camera[0]},{camera[1]}&size={SIZE}&ui=0")
    try:
        shown = np.array(page.evaluate(READ_MASK), np.uint8).reshape(h, w) > 127
        assert page.console_errors == []
    finally:
        page.close()
    asset = visibility.load(web_files["asset"])
    light = lighting.load(web_files["lights"]["studio"])
    view = frame_object(asset, *camera, None, w, h, 40.0)
    with GLRenderer(asset, light, asset_material(asset), w, h, occlusion_edges=False) as r:
        r.render(view)
        desktop = np.frombuffer(r.refinement.mask_texture.read(), np.uint8).reshape(h, w) > 0
    assert desktop.sum() > 300  # the view has highlights and edges to refine
    agreement = (shown & desktop).sum() / (shown | desktop).sum()
    assert agreement >= tol.WEB_REFINE_MASK_AGREEMENT, f"{agreement:.3f}"


def test_sparse_and_dense_fine_draws_agree(browser, server):
    """On a software rasteriser the page scissors the refinement's fine draw to the blocks of
    refined pixels (``RefinePass.sparse``, read back from the mask); the whole tile's draw,
    which a GPU runs, shades the same texels: the two pictures are equal to the byte."""
    page = open_page(browser, server, f"camera=orbit:200,40&size={SIZE}&ui=0")
    try:
        assert page.evaluate("window.prtar.viewer.refinement.sparse") is True  # SwiftShader
        sparse = page.pixels()
        page.evaluate("window.prtar.viewer.refinement.sparse = false")
        page.evaluate("window.prtar.viewer.render()")
        dense = page.pixels()
        assert page.console_errors == []
    finally:
        page.close()
    np.testing.assert_array_equal(sparse, dense)


def test_light_chooser_and_drop_zone(web_files, browser, server, tmp_path):
    """The chooser offers every exported light; a light file given to the drop zone's file
    input (the same handler as a drop) is added and lights the object."""
    camera = "orbit:30,25"
    page = open_page(browser, server, f"camera={camera}&size={SIZE}")
    try:
        options = page.evaluate("[...document.querySelectorAll('#light option')].map(o => o.value)")
        assert options == ["studio", "city"]
        page.page.select_option("#light", "city")
        page.page.wait_for_function("window.prtar.viewer.lightName === 'city'")
        city = page.pixels()
        page.page.set_input_files("#light_file", str(web_files["site"] / "lights" / "studio.prtw"))
        page.page.wait_for_function("window.prtar.viewer.lightName === 'studio'")
        studio = page.pixels()
        bad = web_files["root"] / "bad.prtw"
        bad.write_bytes(b"not a light")
        # the message line already says which light the drop above loaded: wait for a new one
        before = page.evaluate("document.querySelector('.message').textContent")
        page.page.set_input_files("#light_file", str(bad))
        page.page.wait_for_function(
            "before => document.querySelector('.message').textContent !== before", arg=before
        )
        message = page.evaluate("document.querySelector('.message').textContent")
        assert page.console_errors == []
    finally:
        page.close()
    assert "not a prtar web file" in message
    value = compare(city, gl_png(web_files, tmp_path, camera, light="city"), tmp_path, "city")
    assert value >= tol.WEB_PSNR_DB, f"city: {value:.1f} dB"
    value = compare(studio, gl_png(web_files, tmp_path, camera), tmp_path, "studio")
    assert value >= tol.WEB_PSNR_DB, f"dropped studio: {value:.1f} dB"


@pytest.mark.parametrize(
    "query,message",
    [
        ("camera=orbit:30", "camera must be orbit:AZ,EL[,DIST]"),
        ("size=12", "size must be WxH"),
        ("background=photo", "exported without --background"),
        ("light=nowhere", "light nowhere is not one of studio, city"),
        ("refine=-1", "refine must be a number ≥ 0 (0: off), got -1"),
        ("exposure=bright", "exposure must be auto or a number of stops"),
        ("tonemap=aces", "tonemap must be neutral, agx, clip, reinhard, got aces"),
        ("background=sky", "background must be plain, none, photo or hdri, got sky"),
    ],
)
def test_bad_query_says_what_is_wrong(browser, server, query, message):
    """The status line and, in the page's centre, a box with the error and the grammar."""
    from tests.web.browser import Page

    page = Page(browser, f"{server}/index.html?{query}")
    try:
        assert not page.ready
        assert message in page.evaluate("document.getElementById('status').textContent")
        box = page.evaluate(
            "(() => { const e = document.getElementById('error'); const r = "
            "e.getBoundingClientRect(); return {text: e.textContent, visible: "
            "e.checkVisibility(), x: r.x + r.width / 2, y: r.y + r.height / 2}; })()"
        )
        assert box["visible"] and message in box["text"]
        assert "camera=orbit:AZ,EL[,DIST]" in box["text"] and "tonemap=" in box["text"]
        assert box["x"] == pytest.approx(400, abs=2) and box["y"] == pytest.approx(300, abs=2)
    finally:
        page.close()


def test_webxr_is_offered_only_where_supported(browser, server):
    """Headless Chromium has no XR device: the page says so instead of offering a button."""
    page = open_page(browser, server, f"size={SIZE}")
    try:
        page.page.wait_for_selector(".note")
        assert "not offered" in page.evaluate("document.querySelector('.note').textContent")
        assert page.evaluate("document.getElementById('xr')") is None
    finally:
        page.close()


def test_composite_over_a_photo(web_files, browser, tmp_path):
    """An exported background photo: the page composites over it (display.frag with its
    background map) as `prtar render --background PHOTO` does."""
    import cv2

    h, w = 180, 240
    y, x = np.mgrid[0:h, 0:w]
    photo = np.stack([x * 255 // w, y * 255 // h, (x + y) * 127 // (w + h) + 60], -1)
    path = tmp_path / "photo.png"
    cv2.imwrite(str(path), photo.astype(np.uint8)[..., ::-1])
    site = tmp_path / "site"
    asset, light = str(web_files["asset"]), str(web_files["lights"]["studio"])
    assert (
        main(
            [
                "export",
                asset,
                "--light",
                light,
                "--background",
                str(path),
                "-o",
                str(site),
                "--floor-albedo",
                "0",
                "--quiet",
            ]
        )
        == 0
    )
    camera = "orbit:30,25"
    shown = site_pixels(browser, site, f"camera={camera}&size={SIZE}")
    reference = gl_png(web_files, tmp_path, camera, background=str(path))
    value = compare(shown, reference, tmp_path, "photo")
    assert value >= tol.WEB_PSNR_DB, f"{value:.1f} dB (images in {tmp_path})"


def test_floor_ratio_is_the_desktop_one(web_files, browser, server):
    """The page's receiver ratios (floor.js from the asset's runs and the light's weights)
    are prtar.render.shading.floor_ratio_grid's, for both exported lights."""
    from prtar import lighting, visibility
    from prtar.render import shading

    asset = visibility.load(web_files["asset"])
    page = open_page(browser, server, f"size={SIZE}&ui=0")
    try:
        for name in ("studio", "city"):
            page.evaluate(f"window.prtar.setLight('{name}')")
            shown = np.array(page.evaluate("Array.from(window.prtar.viewer.floorRatio)"))
            light = lighting.load(web_files["lights"][name])
            reference = shading.floor_ratio_grid(asset, light).ravel()
            np.testing.assert_allclose(shown, reference, atol=1e-6)
            assert reference.min() < 0.9  # the bunny shadows some receivers
        assert page.console_errors == []
    finally:
        page.close()


def test_asset_without_floor(web_files, browser, tmp_path):
    """An asset precomputed without floor receivers: no floor program, the page draws the
    object alone over the backdrop, as `prtar render` does."""
    from prtar import data

    asset = tmp_path / "nofloor.prtar"
    assert (
        main(
            [
                "precompute",
                str(data.path("bunny.glb")),
                "-o",
                str(asset),
                "--height",
                "0.2",
                "--resolution",
                "8",
                "--no-floor",
                "--quiet",
            ]
        )
        == 0
    )
    site = tmp_path / "site"
    light = str(web_files["lights"]["city"])
    args = ["export", str(asset), "--light", light, "-o", str(site), "--floor-albedo", "0"]
    assert main([*args, "--quiet"]) == 0
    camera = "orbit:30,25"
    shown = site_pixels(browser, site, f"camera={camera}&size={SIZE}&ui=0")
    reference = {**web_files, "asset": asset}
    value = compare(shown, gl_png(reference, tmp_path, camera, light="city"), tmp_path, "nofloor")
    assert value >= tol.WEB_PSNR_DB, f"{value:.1f} dB (images in {tmp_path})"


def test_normal_mapped_material(web_files, browser, tmp_path):
    """A glTF normal map (the sample bumpy GGX): the export carries the GL renderer's
    tangents, and the page draws what GLRenderer draws with that material."""
    from prtar import lighting, visibility, web
    from prtar.cli._load import asset_material, frame_object
    from prtar.materials import samples
    from prtar.render.picture import PLAIN_GREY

    asset = visibility.load(web_files["asset"])
    material = asset_material(asset, samples.normal_mapped_ggx())  # projects uvs
    light = lighting.load(web_files["lights"]["studio"])
    site = tmp_path / "site"
    web.export_site(asset, {"studio": light}, material, site, plain_grey=PLAIN_GREY)
    w, h = (int(v) for v in SIZE.split("x"))
    camera = frame_object(asset, 60.0, 20.0, None, w, h, 40.0)
    reference = gl_composite(asset, light, material, camera)
    shown = site_pixels(browser, site, f"camera=orbit:60,20&size={SIZE}&ui=0")
    value = compare(shown, reference, tmp_path, "normal_map")
    assert value >= tol.WEB_PSNR_DB, f"{value:.1f} dB (images in {tmp_path})"


def test_an_asset_of_two_parts(web_files, browser, tmp_path):
    """A two-material asset (tests/two_boxes.py): one draw per part on the page, each with its
    own program and material, drawing what GLRenderer draws with the same parts; its sliders
    change the part a chooser picks."""
    import dataclasses
    import json

    from prtar import lighting, visibility, web
    from prtar.cli._load import asset_material, frame_object
    from prtar.render.picture import PLAIN_GREY
    from tests.render.test_parts import _asset_file

    folder = tmp_path / "asset"
    folder.mkdir()
    asset = visibility.load(_asset_file(str(folder)))
    material = asset_material(asset)  # a Parts: each box its own
    light = lighting.load(web_files["lights"]["studio"])
    site = tmp_path / "site"
    web.export_site(asset, {"studio": light}, material, site, plain_grey=PLAIN_GREY)
    scene = json.loads((site / "scene.json").read_text())
    assert [p["program"] for p in scene["parts"]] == ["object", "object_1"]
    assert [p["plain_program"] for p in scene["parts"]] == ["object_plain", "object_plain_1"]
    assert [p["name"] for p in scene["parts"]] == [p.name for p in asset.parts]
    assert [p["count"] for p in scene["parts"]] == [36, 36]  # 12 triangles each
    colours = [p["material"]["uniforms"]["m_base_color"][:3] for p in scene["parts"]]
    assert colours[0] != colours[1]
    w, h = (int(v) for v in SIZE.split("x"))
    camera = frame_object(asset, -70.0, 25.0, None, w, h, 40.0)
    reference = gl_composite(asset, light, material, camera)
    shown = site_pixels(browser, site, f"camera=orbit:-70,25&size={SIZE}&ui=0")
    value = compare(shown, reference, tmp_path, "parts")
    assert value >= tol.WEB_PSNR_DB, f"{value:.1f} dB (images in {tmp_path})"

    # the sliders act on the part the chooser picks: the second box made rough and metal,
    # against GLRenderer with that part's material changed alike (the first's kept)
    from prtar.materials.parts import with_factors

    def second_part_rough_metal(page):
        page.page.select_option("#part", "1")
        page.page.fill("#roughness", "0.9")
        page.page.fill("#metallic", "1")

    changed = with_factors(asset, {"roughnessFactor": 0.9, "metallicFactor": 1.0})
    expected = dataclasses.replace(material, materials=(material.materials[0],
                                                         changed.materials[1]))  # fmt: skip
    shown = site_pixels(
        browser, site, f"camera=orbit:-70,25&size={SIZE}", actions=second_part_rough_metal
    )
    reference = gl_composite(asset, light, expected, camera)
    value = compare(shown, reference, tmp_path, "parts_sliders")
    assert value >= tol.WEB_PSNR_DB, f"{value:.1f} dB (images in {tmp_path})"
    assert psnr(shown, gl_composite(asset, light, material, camera)) < tol.WEB_PSNR_DB


def test_a_clamped_and_mirrored_texture(web_files, browser, tmp_path):
    """A texture through a glTF sampler (tests/sampled_quad.py: uvs from −1 to 2, CLAMP_TO_EDGE
    along u, MIRRORED_REPEAT along v): scene.json carries the sampler, and the page draws what
    GLRenderer draws with it — not what it draws when the texture repeats. The flat quad's
    asset has K = 0 SSDF components (the page drew those black before layout.basis_maps)."""
    import json

    from prtar import lighting, visibility, web
    from prtar.cli._load import asset_material, frame_object
    from prtar.render.picture import PLAIN_GREY
    from tests.render.test_samplers import CASES, _asset_file

    folder = tmp_path / "asset"
    folder.mkdir()
    light = lighting.load(web_files["lights"]["city"])
    w, h = (int(v) for v in SIZE.split("x"))
    references = {}
    for case in ("clamp_mirror", "repeat"):
        asset = visibility.load(_asset_file(str(folder), case))
        material = asset_material(asset)
        camera = frame_object(asset, -90.0, 10.0, None, w, h, 40.0)
        references[case] = gl_composite(asset, light, material, camera)
    asset = visibility.load(_asset_file(str(folder), "clamp_mirror"))
    site = tmp_path / "site"
    web.export_site(asset, {"city": light}, asset_material(asset), site, plain_grey=PLAIN_GREY)
    scene = json.loads((site / "scene.json").read_text())
    assert asset.components == 0 and scene["ssdf_groups"] == 1  # one basis map of zeros
    sampler = scene["material"]["samplers"]["m_base_color_map"]
    assert sampler == {**CASES["clamp_mirror"], "magFilter": 9729}
    assert scene["material"]["uniforms"]["m_base_color_mirror"] == [0.0, 1.0]
    shown = site_pixels(browser, site, f"camera=orbit:-90,10&size={SIZE}&ui=0")
    value = compare(shown, references["clamp_mirror"], tmp_path, "sampler")
    # measured 61.2 dB (SwiftShader against llvmpipe, 240 × 180)
    assert value >= tol.WEB_PSNR_DB, f"{value:.1f} dB (images in {tmp_path})"
    # the sampler matters: against the repeating texture's picture the page is far off
    # (measured 23.7 dB)
    assert psnr(shown, references["repeat"]) < tol.WEB_PSNR_DB - 10
