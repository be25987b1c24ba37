"""What users of other web viewers reach for first, in headless Chromium (issue 24): the
tone and exposure defaults, the light's own map as a backdrop, a screenshot, keyboard orbit
and zoom, accessible names and a live status, a panel that starts collapsed on a phone, the
embeddable viewer (``<prtar-viewer>`` and ``createViewer``) and a light file exported with
another asset."""

from __future__ import annotations

import json

import numpy as np
import pytest

from prtar import tol
from prtar.cli import main
from tests.web.test_browser import SIZE, compare, open_page, psnr

pytestmark = [pytest.mark.gl, pytest.mark.slow]


def test_controls_people_expect(web_files, browser, server, tmp_path):
    """One page: the default tone is the export's (PBR Neutral, each light's metered stops);
    the canvas has an accessible name and the status line is live and names the light;
    arrow keys orbit and + zooms; the screenshot button downloads the canvas as a PNG."""
    import cv2

    scene = json.loads((web_files["site"] / "scene.json").read_text())
    page = open_page(browser, server, f"camera=orbit:30,25&size={SIZE}")
    try:
        tone = page.evaluate("window.prtar.viewer.display.tone_operator.value")
        assert tone == scene["tone"]["operators"]["neutral"]
        stops = page.evaluate("window.prtar.viewer.stops")
        assert stops == pytest.approx(scene["tone"]["exposure"]["studio"])
        label = page.evaluate("document.getElementById('view').getAttribute('aria-label')")
        assert "studio" in label and "arrow keys" in label
        assert page.evaluate("document.getElementById('status').getAttribute('aria-live')") == (
            "polite"
        )
        assert "light: studio" in page.evaluate("document.getElementById('status').textContent")

        position = "window.prtar.viewer.camera.position.toArray()"
        start = np.array(page.evaluate(position))
        before = page.pixels()
        page.page.focus("#view")
        page.page.keyboard.press("ArrowLeft")
        turned = np.array(page.evaluate(position))
        target = np.array(page.evaluate("window.prtar.viewer.target.toArray()"))
        # a turn about the vertical through the target: same height and distance
        assert turned[2] == pytest.approx(start[2], abs=1e-6)
        assert np.linalg.norm(turned - target) == pytest.approx(np.linalg.norm(start - target))
        assert not np.allclose(turned, start)
        page.page.keyboard.press("+")
        closer = np.array(page.evaluate(position))
        assert np.linalg.norm(closer - target) == pytest.approx(
            0.9 * np.linalg.norm(start - target)
        )
        assert psnr(page.pixels(), before) < 40  # redrawn from the new view

        with page.page.expect_download() as download:
            page.page.click("#screenshot")
        path = tmp_path / "shot.png"
        download.value.save_as(path)
        shot = cv2.imread(str(path), cv2.IMREAD_COLOR)[..., ::-1]
        assert shot.shape == (180, 240, 3)
        np.testing.assert_array_equal(shot, page.pixels())
        assert page.console_errors == []
    finally:
        page.close()


def test_hdri_backdrop_is_the_lights_own_map(web_files, browser, server):
    """?background=hdri: above the horizon the page shows the light's sharpest prefiltered
    level along each pixel's ray (prtar.lighting.prefilter.lookup), clipped at 0 stops;
    &blur=1 shows its broadest, a smoother backdrop."""
    from prtar import lighting, visibility
    from prtar.cli._common import frame_object
    from prtar.lighting.prefilter import lookup
    from prtar.render.image import to_srgb8

    asset = visibility.load(web_files["asset"])
    light = lighting.load(web_files["lights"]["city"])
    camera = frame_object(asset, 30.0, 5.0, 3.0, 240, 180, 40.0)
    _, directions = camera.pixel_rays()
    rows = 40  # above the horizon: no floor there
    directions = directions.reshape(180, 240, 3)[:rows].reshape(-1, 3)
    levels = light.prefiltered_levels
    sharpest = float(np.max(light.sharpness_levels))
    expected = lookup(
        levels, directions, np.full(len(directions), sharpest), np.asarray(light.sharpness_levels)
    )
    expected = to_srgb8(expected.reshape(rows, 240, 3), 0.0, "clip")
    query = f"camera=orbit:30,5,3&size={SIZE}&ui=0&light=city&exposure=0&tonemap=clip"
    page = open_page(browser, server, f"{query}&background=hdri")
    try:
        shown = page.pixels()[:rows]
        assert page.console_errors == []
    finally:
        page.close()
    value = psnr(shown, expected)
    assert value >= 35.0, f"{value:.1f} dB"
    page = open_page(browser, server, f"{query}&background=hdri&blur=1")
    try:
        blurred = page.pixels()[:rows].astype(float)
    finally:
        page.close()
    assert (
        np.abs(np.diff(blurred, axis=1)).mean()
        < np.abs(np.diff(shown.astype(float), axis=1)).mean()
    )


def test_phone_width_panel_starts_collapsed(browser, server):
    """At 390 × 760 the controls start collapsed to their toggle, which opens them."""
    from tests.web.browser import Page

    page = Page(browser, f"{server}/index.html?camera=orbit:30,25", viewport=(390, 760))
    try:
        assert page.ready
        box = "document.getElementById('panel').getBoundingClientRect()"
        assert page.evaluate(f"{box}.width") < 150
        assert page.evaluate("document.getElementById('panel_toggle').ariaExpanded") == "false"
        assert not page.evaluate("document.getElementById('roughness').checkVisibility()")
        page.page.click("#panel_toggle")
        assert page.evaluate("document.getElementById('roughness').checkVisibility()")
        assert page.evaluate("document.getElementById('panel_toggle').ariaExpanded") == "true"
        assert page.console_errors == []
    finally:
        page.close()


def test_embedded_viewers(web_files, browser, server):
    """embed.html: a <prtar-viewer> element and a createViewer call in one page. The API's
    viewer draws what the page draws at the same query and material; the element shows its
    controls (without the page's ids), the API's (ui: 0) none."""
    from tests.web.browser import Page

    page = Page(browser, f"{server}/embed.html")
    try:
        assert page.ready, page.console_errors
        embedded = page.evaluate("window.embedded.api.pixels().split(',')[1]")
        size = page.evaluate(
            "[window.embedded.element.viewer.canvas.width, "
            "window.embedded.element.viewer.canvas.height]"
        )
        assert size == [360, 270]
        assert page.evaluate("window.embedded.element.viewer.backgroundMode") == "hdri"
        assert (
            page.evaluate("document.querySelectorAll('#element [data-control=roughness]').length")
            == 1
        )
        assert page.evaluate("document.getElementById('roughness')") is None
        assert (
            page.evaluate("document.querySelector('#api .prtar-panel').checkVisibility()") is False
        )
        assert page.console_errors == []
    finally:
        page.close()
    import base64

    import cv2

    api = cv2.imdecode(np.frombuffer(base64.b64decode(embedded), np.uint8), cv2.IMREAD_COLOR)
    page = open_page(browser, server, f"camera=orbit:30,25&size={SIZE}&ui=0")
    try:
        page.evaluate("window.prtar.viewer.setMaterial('m_roughness', 0.35); window.prtar.render()")
        np.testing.assert_array_equal(api[..., ::-1], page.pixels())
    finally:
        page.close()


def test_light_from_another_asset(web_files, browser, server, tmp_path):
    """A light file exported with another asset (Suzanne) lights the bunny's page: the hybrid
    term recomputed from the light's SH residual and the bunny's transfer vectors, close to
    the bunny's own export of the same light. Printed: the per-vertex term's error against
    the exported one, and the pixels' PSNR (docs/web.md)."""
    from prtar import data
    from prtar.web import container

    other = tmp_path / "suzi.prtar"
    args = ["precompute", str(data.path("suzi.glb")), "-o", str(other), "--height", "0.2"]
    args += ["--resolution", "16", "--floor-resolution", "24", "--error-target", "0.05"]
    assert main([*args, "--quiet"]) == 0
    site = tmp_path / "suzi_site"
    args = ["export", str(other), "--light", str(web_files["lights"]["studio"]), "-o", str(site)]
    assert main([*args, "--floor-albedo", "0", "--quiet"]) == 0
    foreign = site / "lights" / "studio.prtw"

    # the term the page recomputes, against the bunny's own export
    own_header, own = container.read(web_files["site"] / "lights" / "studio.prtw")
    header, _ = container.read(foreign)
    _, asset_textures = container.read(web_files["site"] / "asset.prtw")
    transfer = asset_textures["sh_transfer"].astype(float)
    residual_sh = np.asarray(header["residual_sh"])[: transfer.shape[1]]
    recomputed = transfer @ residual_sh
    exported = own["residual"].astype(float)
    error = np.sqrt(np.mean((recomputed - exported) ** 2)) / np.sqrt(np.mean(exported**2))
    print(f"hybrid term: RMS {error:.3f} of the exported one's")
    assert header["asset_id"] != own_header["asset_id"]

    camera = "orbit:30,25"
    page = open_page(browser, server, f"camera={camera}&size={SIZE}&ui=0")
    try:
        own_pixels = page.pixels()
    finally:
        page.close()
    page = open_page(browser, server, f"camera={camera}&size={SIZE}")
    try:
        page.page.set_input_files("#light_file", str(foreign))
        page.page.wait_for_function(
            "document.getElementById('status').textContent.includes('dropped')"
        )
        message = page.evaluate("document.querySelector('.message').textContent")
        shown = page.evaluate("window.prtar.pixels().split(',')[1]")
        status = page.evaluate("document.getElementById('status').textContent")
        assert page.console_errors == []
    finally:
        page.close()
    import base64

    import cv2

    shown = cv2.imdecode(np.frombuffer(base64.b64decode(shown), np.uint8), cv2.IMREAD_COLOR)
    value = compare(shown[..., ::-1].copy(), own_pixels, tmp_path, "foreign")
    print(f"pixels: {value:.1f} dB against the bunny's own export of the light")
    assert "recomputed" in message
    assert "dropped studio.prtw" in status
    assert value >= tol.WEB_PSNR_DB - 10.0, f"{value:.1f} dB"
