"""The web viewer (``prtar export``): site size, export time, page load time and fps in a real
browser, with the desktop GL renderer's fps at the same size and settings as the baseline,
measured in the same run.

Models (the visibility benchmark's, ``bench_precompute.make_mesh``), precomputed at R = 32:
``bunny`` (2,826 vertices) and ``big`` (the bunny subdivided and simplified to ~100k
vertices; its asset is made once and kept, ``--big-asset``). Light: the city HDRI through
``prtar.lighting.from_environment`` (8 SG lobes + 7 prefiltered levels). Material: the
asset's glTF material (GGX).

Browser: Debian's chromium-headless-shell, WebGL2 on SwiftShader (the CPU: this machine has
no GPU), via playwright from a loopback http.server (``tests/web/browser.py``).

- ``load_s``: from the page's script start to its first frame drawn (fetching and parsing
  the glTF and the textures, uploads, shader compilation, the floor ratio map), read from
  the page (``window.prtar.loadSeconds``), each load in a fresh browser context (cold
  cache); median of ``--loads``;
- ``navigation_to_first_frame_s``: the same from the navigation's start (the HTML and the
  bundle too);
- ``fps``: ``requestAnimationFrame`` timing on the page (``window.prtar.fps``): every frame
  a full render (object, coverage, floor, the refinement, display) and a one-pixel read of
  the canvas (so that each frame is drawn before the next is timed: without it the browser
  queues frames faster than SwiftShader draws them — a first run counted ~27 frames in 3 s
  on the 100k asset, the next ones 2) as the camera orbits 0.57° per frame;
  1 s of warm-up, then the median of ``--runs`` runs of ``--seconds`` each, at 640×480, with
  ``antialias=auto`` (coverage AA on a software rasteriser, as the GL renderer's auto) and
  ``msaa``, each with the adaptive supersampling (the default) and without (``refine=0``);
- baseline: ``GLRenderer`` (moderngl on Mesa llvmpipe) at 640×480 with its defaults and with
  ``refine=False``, ``draw`` + ``finish`` per frame (no read-back, as the page), median of
  15 frames after 3.

Usage: .venv/bin/python benchmarks/bench_web.py [--json OUT] [--quick] [--big-asset PATH]
[--models bunny,big] (``--quick``: bunny only, 1 load, 1 run of 2 s).
"""

from __future__ import annotations

import argparse
import statistics
import sys
import tempfile
import time
from pathlib import Path

HERE = Path(__file__).resolve().parent
sys.path.insert(0, str(HERE))

import _common  # noqa: E402

SIZE = (640, 480)
CAMERA = "orbit:30,25"
#: the page's variants timed: name → query
VARIANTS = {
    "auto": "antialias=auto",
    "auto_no_refine": "antialias=auto&refine=0",
    "msaa": "antialias=msaa",
    "msaa_no_refine": "antialias=msaa&refine=0",
}


def make_asset(case: str, path: Path) -> Path:
    """The case's asset at R = 32 (made once; the big one takes ~1–2 min and ~2 GB)."""
    if path.is_file():
        return path
    from bench_precompute import RESOLUTION, make_mesh
    from prtar.visibility import precompute

    precompute(make_mesh(case), resolution=RESOLUTION, progress=False).save(path)
    return path


def gl_baseline(asset, light, material, refine=None) -> dict:
    from prtar.cli._common import frame_object
    from prtar.render.gl import GLRenderer

    w, h = SIZE
    camera = frame_object(asset, 30.0, 25.0, None, w, h, 40.0)
    with GLRenderer(asset, light, material, w, h, refine=refine) as renderer:

        def frame():
            renderer.draw(camera)
            renderer.ctx.finish()

        timing = _common.timeit(frame, repeat=15, warmup=3)
        return {"fps": 1.0 / timing["median_s"], **timing, "antialias": renderer.antialias}


def page_figures(browser, url: str, loads: int, runs: int, seconds: float) -> dict:
    from tests.web.browser import Page

    w, h = SIZE
    load, ready = [], []
    for _ in range(loads):
        page = Page(browser, f"{url}/index.html?camera={CAMERA}&size={w}x{h}&ui=0")
        assert page.ready, page.evaluate("document.getElementById('status').textContent")
        load.append(page.evaluate("window.prtar.loadSeconds"))
        ready.append(page.evaluate("window.prtar.readySeconds"))
        page.close()
    out = {
        "load_s": statistics.median(load),
        "load_runs_s": load,
        "navigation_to_first_frame_s": statistics.median(ready),
    }
    for variant, query in VARIANTS.items():
        page = Page(browser, f"{url}/index.html?camera={CAMERA}&size={w}x{h}&ui=0&{query}")
        assert page.ready, page.evaluate("document.getElementById('status').textContent")
        page.evaluate("window.prtar.fps(1)")  # warm-up
        results = [page.evaluate(f"window.prtar.fps({seconds})") for _ in range(runs)]
        fps = [r["fps"] for r in results]
        out[f"fps_{variant}"] = {
            "median": statistics.median(fps),
            "min": min(fps),
            "max": max(fps),
            "frames": [r["frames"] for r in results],
            "mode": page.evaluate("window.prtar.viewer.antialias"),
            "refine": page.evaluate("window.prtar.viewer.refinement !== null"),
        }
        assert page.console_errors == [], page.console_errors
        page.close()
    return out


def main() -> int:
    parser = argparse.ArgumentParser(description=__doc__.splitlines()[0])
    parser.add_argument("--json", default="web.json")
    parser.add_argument("--quick", action="store_true")
    parser.add_argument("--big-asset", default=str(Path(tempfile.gettempdir()) / "big.prtar"))
    parser.add_argument("--models", default="bunny,big", help="comma-separated: bunny, big")
    args = parser.parse_args()
    loads, runs, seconds = (1, 1, 2.0) if args.quick else (3, 3, 3.0)

    from tests.web.browser import chromium, chromium_path, serve

    from prtar import data, lighting, visibility, web
    from prtar.cli._common import asset_material
    from prtar.lighting.envmap import read_environment

    light = lighting.from_environment(read_environment(data.path("city.exr")))
    paths = {"bunny": Path(tempfile.gettempdir()) / "bench_web_bunny.prtar"}
    paths["big"] = Path(args.big_asset)
    models = ["bunny"] if args.quick else args.models.split(",")
    cases = {m: paths[m] for m in models}
    results = {}
    with chromium() as browser, tempfile.TemporaryDirectory() as tmp:
        version = browser.version
        for case, path in cases.items():
            asset = visibility.load(make_asset(case, path))
            material = asset_material(asset)
            site = Path(tmp) / case
            t = time.perf_counter()
            report = web.export_site(asset, {"city": light}, material, site)
            export_s = time.perf_counter() - t
            with serve(site) as url:
                figures = page_figures(browser, url, loads, runs, seconds)
            results[case] = {
                "vertices": report["vertices"],
                "components": report["components"],
                "site_bytes": report["total"],
                "files_bytes": report["files"],
                "export_s": export_s,
                **figures,
                "baseline_gl": gl_baseline(asset, light, material),
                "baseline_gl_no_refine": gl_baseline(asset, light, material, refine=False),
            }
            r = results[case]
            print(
                f"{case}: {r['vertices']} vertices, site {r['site_bytes'] / 1e6:.2f} MB, "
                f"export {export_s:.2f} s, load {r['load_s']:.2f} s, page "
                + ", ".join(f"{k} {r[f'fps_{k}']['median']:.1f}" for k in VARIANTS)
                + f" fps; GL {r['baseline_gl']['fps']:.1f} fps ({r['baseline_gl']['antialias']}),"
                f" without the refinement {r['baseline_gl_no_refine']['fps']:.1f}",
                flush=True,
            )
    from importlib.metadata import version as package_version

    meta = _common.machine(
        "moderngl",
        playwright=package_version("playwright"),
        chromium=version,
        chromium_path=chromium_path(),
        size=list(SIZE),
        camera=CAMERA,
    )
    out = _common.write_json(args.json, {"machine": meta, "cases": results})
    print(f"wrote {out}")
    return 0


if __name__ == "__main__":
    sys.exit(main())
