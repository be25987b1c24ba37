"""The validation report: ``index.html`` with images side by side, error images, the metric
tables, and ``metrics.json`` with the same numbers (written atomically)."""

from __future__ import annotations

import html
import json
import os
import re
from pathlib import Path

import numpy as np

from prtar.fileio import atomic_write_bytes, atomic_write_image
from prtar.validate import metrics


def _slug(name: str) -> str:
    return re.sub(r"[^a-z0-9]+", "_", name.lower()).strip("_")


def _write_png(path: Path, rgb01: np.ndarray) -> None:
    """(h, w, 3) display values in [0, 1] → an 8-bit PNG, atomically."""
    rgb8 = (np.clip(rgb01, 0, 1) * 255 + 0.5).astype(np.uint8)
    atomic_write_image(path, rgb8[..., ::-1])


def summary(validation) -> dict:
    """The JSON-able numbers of a :class:`prtar.validate.compare.Validation`."""
    return {
        "settings": validation.settings,
        "noise_floor_db": validation.noise_floor_db,
        "seconds": validation.seconds,
        "errors": validation.errors,
        "metrics": validation.metrics,
        "terms": validation.terms,
    }


def write(validation, out_dir: str | os.PathLike, title: str = "prtar validation") -> Path:
    """Write the report folder; returns the path of ``index.html``."""
    out = Path(out_dir)
    out.mkdir(parents=True, exist_ok=True)
    direct = validation.composites["mitsuba direct"]
    region = validation.regions["all"]
    scale = metrics.exposure(direct, region)
    names = list(validation.composites)
    for name in names:
        _write_png(out / f"{_slug(name)}.png", metrics.display(validation.composites[name], scale))
        if name != "mitsuba direct":
            _write_png(
                out / f"{_slug(name)}_error.png",
                metrics.error_image(validation.composites[name], direct, region),
            )
    _write_png(out / "region.png", np.repeat(region[..., None].astype(float), 3, axis=-1))
    atomic_write_bytes(out / "metrics.json", json.dumps(summary(validation), indent=1).encode())

    e = html.escape
    cells = []
    for name in names:
        err = (
            ""
            if name == "mitsuba direct"
            else (f'<br><img src="{_slug(name)}_error.png" alt="error of {e(name)}">')
        )
        secs = validation.seconds.get(name)
        t = f" ({secs:.1f} s)" if secs is not None else ""
        cells.append(
            f'<figure><img src="{_slug(name)}.png" alt="{e(name)}">{err}'
            f"<figcaption>{e(name)}{t}</figcaption></figure>"
        )
    rows = []
    for m in validation.metrics:
        rows.append(
            "<tr>"
            + "".join(f"<td>{e(str(v))}</td>" for v in (m["method"], m["reference"], m["region"]))
            + f"<td>{m['psnr_db']:.2f}</td><td>{m['ssim']:.4f}</td>"
            f"<td>{m['max_error']:.3f}</td><td>{m['rel_rmse']:.4f}</td></tr>"
        )
    noise = "".join(f"<li>{e(k)}: {v:.1f} dB</li>" for k, v in validation.noise_floor_db.items())
    failures = "".join(f"<li>{e(k)}: {e(v)}</li>" for k, v in validation.errors.items())
    terms = "".join(
        f"<tr><td>{e(t['term'])}</td><td>{t['error_over_total']:.4f}</td>"
        f"<td>{t['term_share_of_total']:.3f}</td></tr>"
        for t in validation.terms
    )
    page = f"""<!doctype html>
<html><head><meta charset="utf-8"><title>{e(title)}</title>
<style>body{{font-family:sans-serif;margin:1em}} figure{{display:inline-block;margin:4px;
text-align:center}} img{{max-width:256px;image-rendering:pixelated}}
table{{border-collapse:collapse}} td,th{{border:1px solid #999;padding:2px 6px;
text-align:right}}</style></head><body>
<h1>{e(title)}</h1>
<p>Settings: {e(json.dumps(validation.settings))}. Images: the AR composite (object + floor
shadow over Mitsuba's background render), one exposure for all (reference's 99th percentile
→ 0.8), sRGB. Error images: |display difference| against Mitsuba direct lighting
(black 0, white ≥ 0.1), grey outside the compared region.</p>
<div>{"".join(cells)}</div>
<h2>Metrics</h2>
<p>PSNR / SSIM / max error on the display image (see <code>prtar.validate.metrics</code>),
relative RMSE in linear light. Mitsuba's own noise floor (two half-spp renders):</p>
<ul>{noise}</ul>
<table><tr><th>method</th><th>reference</th><th>region</th><th>PSNR dB</th><th>SSIM</th>
<th>max err</th><th>rel RMSE</th></tr>{"".join(rows)}</table>
<h2>Which term carries prtar's error (object, vs the quadrature ground truth)</h2>
<table><tr><th>term</th><th>‖prtar − truth‖ / ‖truth colour‖</th><th>term's share</th></tr>
{terms}</table>
{f"<h2>Methods that failed</h2><ul>{failures}</ul>" if failures else ""}
</body></html>
"""
    index = out / "index.html"
    atomic_write_bytes(index, page.encode("utf-8"))
    return index
