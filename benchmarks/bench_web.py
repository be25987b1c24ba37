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
- ``navigation_to_pixels_s``: to the moment a one-pixel read of the canvas returns after the
  page says it is ready (the complete frame drawn, not only queued: comparable across
  versions of the page);
- ``navigation_to_complete_s``: to the refined frame, where the page draws its first frame
  without the adaptive supersampling and the refined one next (``timings`` on pages that
  have them: ``fetch_s``, ``decode_s``, ``first_draw_s``, ``refined_draw_s``, per load);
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

- sizes: each file on disk (``files_bytes``: what a plain static server sends), with HTTP
  gzip (``gzip_bytes``, level 6: what a compressing server sends) and decoded
  (``decoded_bytes``: a container's raw textures, what the page holds once it inflated
  them), from ``export_site``'s report when it gives them (else gzip measured here).

``--sites NAME=DIR,NAME=DIR``: no export, no fps: the first-frame times of sites already
exported (say, one by an older prtar and one by this one), their loads interleaved round by
round so that a shared machine's changing load falls on each alike, and each site's sizes.

Usage: .venv/bin/python benchmarks/bench_web.py [--json OUT] [--quick] [--big-asset PATH]
[--models bunny,big] [--loads N] [--no-fps] [--sites NAME=DIR,…] (``--quick``: bunny only, 1
load, 1 run of 2 s; ``--no-fps``: sizes and first-frame times only).
"""

from __future__ import annotations

import argparse
import gzip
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
    from prtar.cli._load import frame_object
    from prtar.render.gl import GLRenderer

    w, h = SIZE
    camera = frame_object(asset, 30.0, 25.0, None, w, h, 40.0)
    with GLRenderer(asset, light, material, w, h, refine=refine) as renderer:

        def frame():
            renderer.draw(camera)
            renderer.ctx.finish()

        timing = _common.timeit(frame, repeat=15, warmup=3)
        return {"fps": 1.0 / timing["median_s"], **timing, "antialias": renderer.antialias}


#: the page's clock once a one-pixel read of the canvas returns: the GPU process (SwiftShader)
#: has then drawn the frame the page queued (its draw calls return before it is drawn)
PIXELS_READ = """(() => {
  const gl = window.prtar.viewer.renderer.getContext();
  gl.readPixels(0, 0, 1, 1, gl.RGBA, gl.UNSIGNED_BYTE, new Uint8Array(4));
  return performance.now() / 1000;
})()"""


def page_figures(browser, url: str, loads: int, runs: int, seconds: float, fps=True) -> dict:
    from tests.web.browser import Page

    w, h = SIZE
    load, ready, timings, pixels = [], [], [], []
    for _ in range(loads):
        page = Page(browser, f"{url}/index.html?camera={CAMERA}&size={w}x{h}&ui=0")
        assert page.ready, page.evaluate("document.getElementById('status').textContent")
        load.append(page.evaluate("window.prtar.loadSeconds"))
        ready.append(page.evaluate("window.prtar.readySeconds"))
        timings.append(page.evaluate("window.prtar.timings || null"))
        pixels.append(page.evaluate(PIXELS_READ))
        page.close()
    out = {
        "load_s": statistics.median(load),
        "load_runs_s": load,
        "navigation_to_first_frame_s": statistics.median(ready),
        "navigation_runs_s": ready,
        # before the page drew its first frame unrefined, that frame was the complete one
        "navigation_to_complete_s": statistics.median(
            t["navigation_complete_s"] if t else r for t, r in zip(timings, ready, strict=True)
        ),
        "navigation_to_pixels_s": statistics.median(pixels),
        "navigation_pixels_runs_s": pixels,
        "timings": timings,
    }
    for variant, query in VARIANTS.items() if fps else ():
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


def load_once(browser, url: str) -> dict:
    """One cold load of a site's page: the page's own figures and the pixels-read time."""
    from tests.web.browser import Page

    w, h = SIZE
    page = Page(browser, f"{url}/index.html?camera={CAMERA}&size={w}x{h}&ui=0")
    try:
        assert page.ready, page.evaluate("document.getElementById('status').textContent")
        timings = page.evaluate("window.prtar.timings || null")
        return {
            "load_s": page.evaluate("window.prtar.loadSeconds"),
            "navigation_first_frame_s": page.evaluate("window.prtar.readySeconds"),
            "navigation_pixels_s": page.evaluate(PIXELS_READ),
            "navigation_complete_s": None if timings is None else timings["navigation_complete_s"],
            "timings": timings,
        }
    finally:
        page.close()


def compare_sites(sites: dict, loads: int, out: str) -> int:
    """--sites: interleaved loads of exported sites, and their sizes."""
    import contextlib

    from tests.web.browser import chromium, chromium_path, serve

    results = {
        name: {
            "files_bytes": {
                str(p.relative_to(d)): p.stat().st_size for p in sorted(d.rglob("*")) if p.is_file()
            },
            "loads": [],
        }
        for name, d in sites.items()
    }
    for name, d in sites.items():
        files = results[name]["files_bytes"]
        results[name]["gzip_bytes"] = {
            f: len(gzip.compress((d / f).read_bytes(), 6)) for f in files
        }
        results[name]["site_bytes"] = sum(files.values())
        results[name]["site_gzip_bytes"] = sum(results[name]["gzip_bytes"].values())
    with chromium() as browser, contextlib.ExitStack() as stack:
        urls = {name: stack.enter_context(serve(d)) for name, d in sites.items()}
        for _ in range(loads):
            for name, url in urls.items():
                results[name]["loads"].append(load_once(browser, url))
        version = browser.version
    for name, r in results.items():
        first = [x["navigation_first_frame_s"] for x in r["loads"]]
        pixels = [x["navigation_pixels_s"] for x in r["loads"]]
        complete = [x["navigation_complete_s"] or x["navigation_pixels_s"] for x in r["loads"]]
        # a page without timings draws one (complete) frame: its first frame is on screen
        # when its pixels read back
        if r["loads"][0]["timings"] is None:
            first = pixels
        r["navigation_to_first_frame_s"] = statistics.median(first)
        r["navigation_to_complete_s"] = statistics.median(complete)
        r["navigation_to_pixels_s"] = statistics.median(pixels)
        print(
            f"{name}: site {r['site_bytes'] / 1e6:.2f} MB (gzip {r['site_gzip_bytes'] / 1e6:.2f}"
            f" MB), navigation to first frame {r['navigation_to_first_frame_s']:.2f} s, to the "
            f"complete frame {r['navigation_to_complete_s']:.2f} s "
            f"(medians of {loads}, interleaved)",
            flush=True,
        )
    meta = _common.machine(chromium=version, chromium_path=chromium_path(), size=list(SIZE))
    meta["camera"] = CAMERA
    written = _common.write_json(out, {"machine": meta, "sites": results})
    print(f"wrote {written}")
    return 0


def main() -> int:
    parser = argparse.ArgumentParser(description=__doc__.splitlines()[0])
    parser.add_argument("--json", default="web.json")
    parser.add_argument("--quick", action="store_true")
    parser.add_argument("--big-asset", default=str(Path(tempfile.gettempdir()) / "big.prtar"))
    parser.add_argument("--models", default="bunny,big", help="comma-separated: bunny, big")
    parser.add_argument("--loads", type=int, default=None, help="page loads timed (default 3)")
    parser.add_argument("--no-fps", action="store_true", help="sizes and first frame only")
    parser.add_argument("--sites", help="NAME=DIR,…: time exported sites, interleaved")
    args = parser.parse_args()
    if args.sites:
        sites = dict(item.split("=", 1) for item in args.sites.split(","))
        return compare_sites({k: Path(v) for k, v in sites.items()}, args.loads or 7, args.json)
    loads, runs, seconds = (1, 1, 2.0) if args.quick else (3, 3, 3.0)
    loads = args.loads or loads

    from tests.web.browser import chromium, chromium_path, serve

    from prtar import data, lighting, visibility, web
    from prtar.cli._load import asset_material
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
                figures = page_figures(browser, url, loads, runs, seconds, not args.no_fps)
            gzipped = report.get("gzip") or {
                name: len(gzip.compress((site / name).read_bytes(), 6)) for name in report["files"]
            }
            results[case] = {
                "vertices": report["vertices"],
                "components": report["components"],
                "site_bytes": report["total"],
                "site_gzip_bytes": sum(gzipped.values()),
                "files_bytes": report["files"],
                "gzip_bytes": gzipped,
                "decoded_bytes": report.get("decoded"),
                "export_s": export_s,
                **figures,
            }
            if not args.no_fps:
                results[case]["baseline_gl"] = gl_baseline(asset, light, material)
                results[case]["baseline_gl_no_refine"] = gl_baseline(
                    asset, light, material, refine=False
                )
            r = results[case]
            line = (
                f"{case}: {r['vertices']} vertices, site {r['site_bytes'] / 1e6:.2f} MB "
                f"(gzip {r['site_gzip_bytes'] / 1e6:.2f} MB), export {export_s:.2f} s, "
                f"load {r['load_s']:.2f} s, navigation to first frame "
                f"{r['navigation_to_first_frame_s']:.2f} s, to the complete frame "
                f"{r['navigation_to_complete_s']:.2f} s, to its pixels read "
                f"{r['navigation_to_pixels_s']:.2f} s"
            )
            if not args.no_fps:
                line += (
                    ", page "
                    + ", ".join(f"{k} {r[f'fps_{k}']['median']:.1f}" for k in VARIANTS)
                    + f" fps; GL {r['baseline_gl']['fps']:.1f} fps "
                    f"({r['baseline_gl']['antialias']}), without the refinement "
                    f"{r['baseline_gl_no_refine']['fps']:.1f}"
                )
            print(line, flush=True)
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
