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
    from prtar.cli._load import frame_object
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


#: A stand-in for an Android phone's WebXR (installed before the page's scripts run):
#: isSessionSupported("immersive-ar") true; a session whose viewer sits at the local-floor
#: origin, 0.3 m up, looking along −Z with a 60° vertical field of view; every hit test
#: returns one pose, the floor 1 m ahead (y = 0, z = −1). It records what the page asks for.
XR_MOCK = """
(() => {
  const log = window.xrLog = { requests: [], spaces: [], hitSources: [], frames: 0 };
  const translation = (x, y, z) => new Float32Array([1,0,0,0, 0,1,0,0, 0,0,1,0, x,y,z,1]);
  const eye = translation(0, 0.3, 0);
  const eyeInverse = translation(0, -0.3, 0);
  const f = 1 / Math.tan(Math.PI / 6), near = 0.05, far = 100;
  const projection = (aspect) => new Float32Array([f / aspect,0,0,0, 0,f,0,0,
    0,0,(far + near) / (near - far),-1, 0,0,(2 * far * near) / (near - far),0]);
  const hitPose = { transform: { matrix: translation(0, 0, -1) } };
  class Session extends EventTarget {
    constructor(options) {
      super();
      this.options = options;
      this.renderState = { baseLayer: null, depthNear: near, depthFar: far };
      this.inputSources = [];
      this.environmentBlendMode = "alpha-blend";
      this.enabledFeatures = options.requiredFeatures || [];
      this.visibilityState = "visible";
      this.callbacks = new Map();
      this.next = 1;
    }
    updateRenderState(state) { Object.assign(this.renderState, state); }
    async requestReferenceSpace(type) { log.spaces.push(type); return { type }; }
    async requestHitTestSource(options) { log.hitSources.push(options.space.type); return {}; }
    requestAnimationFrame(callback) {
      const id = this.next++;
      this.callbacks.set(id, window.requestAnimationFrame((time) => {
        this.callbacks.delete(id);
        log.frames++;
        const layer = this.renderState.baseLayer;
        const view = { eye: "none", projectionMatrix: projection(layer.framebufferWidth /
          layer.framebufferHeight), transform: { matrix: eye, inverse: { matrix: eyeInverse },
          position: { x: 0, y: 0.3, z: 0 }, orientation: { x: 0, y: 0, z: 0, w: 1 } } };
        callback(time, {
          session: this,
          getViewerPose: () => ({ transform: view.transform, views: [view] }),
          getHitTestResults: () => [{ getPose: () => hitPose }],
        });
      }));
      return id;
    }
    cancelAnimationFrame(id) {
      window.cancelAnimationFrame(this.callbacks.get(id));
      this.callbacks.delete(id);
    }
    async end() { this.dispatchEvent(new Event("end")); }
  }
  window.XRWebGLLayer = class {
    constructor(session, gl) {
      this.framebuffer = null;
      this.framebufferWidth = gl.drawingBufferWidth;
      this.framebufferHeight = gl.drawingBufferHeight;
      this.ignoreDepthValues = true;
    }
    getViewport() { return { x: 0, y: 0, width: this.framebufferWidth,
                             height: this.framebufferHeight }; }
  };
  // Chromium's own binding and layer take only its own sessions: three.js then uses the
  // XRWebGLLayer above
  Object.defineProperty(window, "XRWebGLBinding", { value: undefined });
  // Chromium's own waits for an XR device that is not there
  WebGL2RenderingContext.prototype.makeXRCompatible = async () => {};
  Object.defineProperty(navigator, "xr", { value: {
    isSessionSupported: async (mode) => mode === "immersive-ar",
    requestSession: async (mode, options) => {
      log.requests.push({ mode, options });
      return (window.xrSession = new Session(options));
    },
  }});
})();
"""


def test_webxr_session_and_hit_test_with_a_mocked_device(browser, server):
    """With a mocked navigator.xr (XR_MOCK), the AR button runs xr.js's flow: an
    immersive-ar session asking for hit-test and local-floor, a hit-test source on the viewer
    space, the object drawn at the hit pose (1 m ahead on the floor, below the view's centre)
    into the XR layer with the passthrough α (opaque on the object, clear elsewhere), placed
    on select, and the page's own view back after the session ends. Not a device: what the
    mock cannot say (ARCore's tracking, the camera feed, real poses) is in docs/web.md."""
    import base64

    import cv2

    page = browser.new_page(viewport={"width": 320, "height": 240})
    errors = []
    page.on("pageerror", lambda e: errors.append(str(e)))
    page.on("console", lambda m: m.type == "error" and errors.append(m.text))
    page.add_init_script(XR_MOCK)
    try:
        page.goto(f"{server}/index.html?camera=orbit:30,25")
        page.wait_for_function("document.body.dataset.ready", timeout=120_000)
        page.wait_for_selector("#xr", state="attached")
        if not page.is_visible("#xr"):  # a narrow window: the panel starts collapsed
            page.click("#panel_toggle")
        page.click("#xr")
        page.wait_for_function("window.xrLog && window.xrLog.frames >= 3", timeout=120_000)
        log = page.evaluate("window.xrLog")
        assert log["requests"][0]["mode"] == "immersive-ar"
        assert set(log["requests"][0]["options"]["requiredFeatures"]) == {"hit-test", "local-floor"}
        assert "viewer" in log["hitSources"] and "local-floor" in log["spaces"]
        shown = page.evaluate("document.getElementById('view').toDataURL('image/png')")
        page.evaluate("window.xrSession.dispatchEvent(new Event('select'))")
        page.evaluate("window.xrSession.end()")
        page.wait_for_function("!window.prtar.viewer.renderer.xr.isPresenting")
        assert errors == []
    finally:
        page.close()
    rgba = cv2.imdecode(
        np.frombuffer(base64.b64decode(shown.split(",", 1)[1]), np.uint8), cv2.IMREAD_UNCHANGED
    )
    alpha = rgba[..., 3]
    opaque = np.argwhere(alpha > 200)
    assert len(opaque) > 50, "the object is not in the XR layer"
    h = alpha.shape[0]
    # 1 m ahead and 0.3 m down: below the centre; nothing opaque in the top third
    assert opaque[:, 0].mean() > h / 2 and not (alpha[: h // 3] > 200).any()
    assert (alpha == 0).mean() > 0.5  # the feed shows through elsewhere
