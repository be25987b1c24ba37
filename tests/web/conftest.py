"""Fixtures for the web viewer: the bunny precomputed by the real pipeline (at a low cube
resolution, to keep it quick), two real lights from the sample HDRIs, the site
``prtar export`` writes for them, and a headless Chromium (skipped, saying why, where the
Debian package or playwright is missing: ``make test`` installs both)."""

from __future__ import annotations

import pytest

from prtar.cli import main


@pytest.fixture(scope="session")
def web_files(tmp_path_factory):
    from prtar import data, lighting
    from prtar.lighting.envmap import downsample_equirect

    root = tmp_path_factory.mktemp("web")
    asset = root / "bunny.prtar"
    code = main(
        [
            "precompute",
            str(data.path("bunny.glb")),
            "-o",
            str(asset),
            "--height",
            "0.2",
            "--resolution",
            "16",
            "--floor-resolution",
            "48",
            # K ≈ 12, as when the 40 dB bar was measured; at the 0.016 rad default (K = 48) the
            # page's half-float textures leave the no-background view at 39.96 dB
            "--error-target",
            "0.05",
            "--quiet",
        ]
    )
    assert code == 0
    lights = {}
    for name in ("city", "studio"):
        env = downsample_equirect(lighting.read_environment(data.path(f"{name}.exr")), 2)
        lights[name] = root / f"{name}.light"
        lighting.from_environment(env).save(lights[name])
    site = root / "site"
    code = main(
        [
            "export",
            str(asset),
            "--light",
            str(lights["studio"]),
            "--light",
            str(lights["city"]),
            "-o",
            str(site),
            # the direct light alone, as the desktop renders the tests compare with
            # (test_page_draws_the_floor_bounce_as_prtar_render: global illumination)
            "--floor-albedo",
            "0",
            "--quiet",
        ]
    )
    assert code == 0
    return {"root": root, "asset": asset, "lights": lights, "site": site}


@pytest.fixture(scope="session")
def browser():
    from prtar.errors import PrtarError
    from tests.web import browser as web_browser

    if web_browser.chromium_path() is None:
        pytest.skip("no headless Chromium (make installs Debian's chromium-headless-shell)")
    try:
        import playwright  # noqa: F401
    except ImportError:
        pytest.skip("playwright is not installed (pip install -e '.[dev]')")
    try:
        with web_browser.chromium() as b:
            yield b
    except PrtarError as exc:  # pragma: no cover - reported, not hidden
        pytest.skip(str(exc))


@pytest.fixture(scope="session")
def server(web_files):
    from tests.web.browser import serve

    with serve(web_files["site"]) as url:
        yield url
