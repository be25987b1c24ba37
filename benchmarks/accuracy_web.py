"""How closely the web page draws what `prtar render` draws: PSNR (8-bit sRGB, whole image)
and the share of pixels off by more than 2 and 8 levels, page canvas vs the GL renderer's
PNG, at several cameras, lights and backgrounds, for both of the page's anti-aliasing modes,
each with its adaptive supersampling (the default, ``web/src/refine.js``) and without
(``refine=0``, what the page drew before it had one).

Asset: the bunny precomputed at R = 32 (``bench_precompute.make_mesh("bunny")``, floor
receiver), lights from the city and studio HDRIs (``prtar.lighting.from_environment``),
the asset's glTF material. Page: Debian's chromium-headless-shell, SwiftShader WebGL2
(``tests/web/browser.py``). Reference: ``prtar render --renderer gl`` (moderngl on llvmpipe,
its defaults: 4 samples, coverage AA with occlusion edges on a software rasteriser, specular
AA, the refinement).

``--tonemap OP --exposure STOPS``: both sides drawn with them (the page's ``?tonemap=`` and
``?exposure=``, ``prtar render``'s options); default each one's own (PBR Neutral, metered).

Usage: .venv/bin/python benchmarks/accuracy_web.py [--json OUT] [--size 640x480]
[--tonemap OP] [--exposure STOPS]
"""

from __future__ import annotations

import argparse
import sys
import tempfile
from pathlib import Path

import numpy as np

HERE = Path(__file__).resolve().parent
sys.path.insert(0, str(HERE))

import _common  # noqa: E402

#: the page's variants: (antialias, refine query or "" for the default)
VARIANTS = [("auto", ""), ("auto", "&refine=0"), ("msaa", ""), ("msaa", "&refine=0")]
VIEWS = [
    ("orbit:30,25", "plain", "studio"),
    ("orbit:200,40,0.6", "plain", "studio"),
    ("orbit:120,15", "none", "studio"),
    ("orbit:30,25", "plain", "city"),
    ("orbit:300,60", "plain", "city"),
]


def main() -> int:
    parser = argparse.ArgumentParser(description=__doc__.splitlines()[0])
    parser.add_argument("--json", default="accuracy_web.json")
    parser.add_argument("--size", default="640x480")
    parser.add_argument("--tonemap", default=None)
    parser.add_argument("--exposure", default=None)
    args = parser.parse_args()
    tone_args, tone_query = [], ""
    if args.tonemap is not None:
        tone_args += ["--tonemap", args.tonemap]
        tone_query += f"&tonemap={args.tonemap}"
    if args.exposure is not None:
        tone_args += ["--exposure", args.exposure]
        tone_query += f"&exposure={args.exposure}"

    import cv2
    from tests.web.browser import Page, chromium, serve

    from bench_web import make_asset
    from prtar import data, lighting
    from prtar.cli import main as prtar
    from prtar.lighting.envmap import read_environment

    rows = []
    with tempfile.TemporaryDirectory() as tmp, chromium() as browser:
        tmp = Path(tmp)
        asset = make_asset("bunny", Path(tempfile.gettempdir()) / "bench_web_bunny.prtar")
        lights = {}
        for name in ("studio", "city"):
            lights[name] = tmp / f"{name}.light"
            lighting.from_environment(read_environment(data.path(f"{name}.exr"))).save(lights[name])
        site = tmp / "site"
        args_light = [a for n in ("studio", "city") for a in ("--light", str(lights[n]))]
        assert prtar(["export", str(asset), *args_light, "-o", str(site), "--quiet"]) == 0
        with serve(site) as url:
            for camera, background, light in VIEWS:
                out = tmp / "gl.png"
                assert (
                    prtar(
                        [
                            "render",
                            str(asset),
                            "--light",
                            str(lights[light]),
                            "-o",
                            str(out),
                            "--camera",
                            camera,
                            "--size",
                            args.size,
                            "--background",
                            background,
                            "--renderer",
                            "gl",
                            "--quiet",
                            *tone_args,
                        ]
                    )
                    == 0
                )
                gl = cv2.imread(str(out), cv2.IMREAD_COLOR)[..., ::-1].astype(float)
                for antialias, refine in VARIANTS:
                    page = Page(
                        browser,
                        f"{url}/index.html?camera={camera}&size={args.size}"
                        f"&background={background}&light={light}&ui=0"
                        f"&antialias={antialias}{refine}{tone_query}",
                    )
                    status = page.evaluate("document.getElementById('status').textContent")
                    assert page.ready, status
                    shown = page.pixels().astype(float)
                    errors = page.console_errors
                    mode = page.evaluate("window.prtar.viewer.antialias")
                    refined = page.evaluate("window.prtar.viewer.refinement !== null")
                    page.close()
                    mse = np.mean((shown - gl) ** 2)
                    off = np.abs(shown - gl).max(axis=-1)
                    rows.append(
                        {
                            "camera": camera,
                            "background": background,
                            "light": light,
                            "antialias": mode,
                            "refine": refined,
                            "psnr_db": round(float(10 * np.log10(255.0**2 / mse)), 2)
                            if mse
                            else None,
                            "pixels_off_gt2": round(float(np.mean(off > 2)), 5),
                            "pixels_off_gt8": round(float(np.mean(off > 8)), 5),
                            "max_abs": int(off.max()),
                            "console_errors": errors,
                        }
                    )
                    print(rows[-1], flush=True)
        version = browser.version
    meta = _common.machine(
        "moderngl", chromium=version, size=args.size, tonemap=args.tonemap, exposure=args.exposure
    )
    print(f"wrote {_common.write_json(args.json, {'machine': meta, 'rows': rows})}")
    return 0


if __name__ == "__main__":
    sys.exit(main())
