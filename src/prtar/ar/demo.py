"""``prtar demo``: the whole pipeline from the embedded data alone, with an HTML report.

1. Precompute the bunny's SSDF visibility (``prtar.visibility.precompute``).
2. Render a synthetic 185° fisheye view of a sample HDRI (``environment_to_fisheye``) —
   the "room camera" — and write it as EXR (linear) and PNG (a preview).
3. Render the synthetic marker sequence (``prtar.ar.synthetic``) under the same HDRI, and
   write it as an mp4 with its calibration and a scene file, as a user's inputs would be.
4. Run ``prtar ar`` on those inputs (``prtar.ar.video.run_ar``): light from the fisheye
   (fisheye → environment → SG fit + prefilter), track, render, composite.
5. Write stills and ``report.html`` (relative image paths; opens offline).
6. Write the same bunny in the same light as a web page (``prtar.web.export_site``) in
   ``web/``, linked from the report.
"""

from __future__ import annotations

import html
import json
import platform
import time
from pathlib import Path

import numpy as np
from rich.console import Console

from prtar import data, visibility
from prtar.ar import calibration, markers, scene, synthetic
from prtar.ar.compose import linear_to_srgb8
from prtar.ar.exposure import run_stops
from prtar.ar.session import run_ar
from prtar.ar.video import VideoWriter, write_image, write_json
from prtar.errors import PrtarError
from prtar.fileio import atomic_write_bytes
from prtar.lighting.envmap import write_environment
from prtar.materials import from_gltf
from prtar.progress import display
from prtar.render.gl import create_context
from prtar.sg import evaluate, grids
from prtar.web import export_site

#: The demo's HDRI, marker and object size (metres): a 15 cm marker, a 13 cm tall bunny.
HDRI = "studio"
MARKER = "4x4_50:0:0.15"
BUNNY_HEIGHT = 0.13
RESOLUTION = 32
FISHEYE_SIZE = 640
STILLS = (8, 20, 40)
#: Camera path: orbit, still, pan away and back (frames); a shorter one when only the numpy
#: renderer can run (seconds a frame instead of a fraction of one with OpenGL).
FRAMES = (40, 12, 20)
FRAMES_NUMPY = (12, 4, 8)
#: The demo bunny is clay-coloured (the glTF's 0.8 grey looks flat under a white lamp).
MATERIAL = {"base_color": [0.62, 0.5, 0.42], "roughness": 0.45, "metallic": 0.0}

SCENE_TEXT = """\
# Scene written by `prtar demo` (see `prtar init-scene` for every option).
[marker]
dictionary = "{dictionary}"
id = {marker_id}
size = {size}

[camera]
calibration = "calib.yaml"
# measured every frame on the marker's white paper; the synthetic camera's true value is
# {exposure:.6f} (radiance → display-linear)
exposure = "auto"

[asset]
path = "bunny.prtar"

[material]
base_color = {base_color}
roughness = {roughness}
metallic = {metallic}

[light]
kind = "image"
path = "fisheye.exr"
lobes = 8

[light.lens]
model = "equidistant"
fov_deg = 185.0
"""


def _srgb8(linear: np.ndarray, exposure: float = 1.0) -> np.ndarray:
    return linear_to_srgb8(np.asarray(linear, np.float32) * np.float32(exposure))


def lobe_image(lobes, height: int = 128) -> np.ndarray:
    """The SG light L*(ω) on an equirect grid (for looking at).  returns (h, 2h, 3) linear"""
    d = grids.equirect_directions(height, 2 * height).reshape(-1, 3)
    amp = np.asarray(lobes.amplitude, float)
    amp = amp if amp.ndim == 2 else amp[:, None].repeat(3, 1)
    return evaluate(d, lobes.axes, lobes.sharpness, amp).reshape(height, 2 * height, 3)


def run(out_dir, console=None, frames: tuple[int, int, int] | None = None) -> dict:
    """Run the demo into ``out_dir``; returns the timings dict (also in report.json)."""
    console = console or Console()
    out = Path(out_dir)
    out.mkdir(parents=True, exist_ok=True)
    timings: dict[str, float] = {}
    wall = time.perf_counter()

    def step(name):
        console.print(f"[bold]·[/bold] {name}")
        return time.perf_counter()

    # 1. visibility precompute
    t = step(f"precompute the bunny's visibility (cube map {RESOLUTION}², floor receiver)")
    mesh = visibility.load_mesh(data.path("bunny.glb"), height=BUNNY_HEIGHT)
    asset = visibility.precompute(
        mesh,
        resolution=RESOLUTION,
        progress=True,
    )
    asset.save(out / "bunny.prtar")
    timings["precompute_s"] = time.perf_counter() - t

    # 2. the synthetic fisheye
    t = step(f"render the 185° fisheye view of the '{HDRI}' HDRI")
    env = synthetic.load_environment(HDRI)
    fisheye = synthetic.fisheye_view(env, FISHEYE_SIZE)
    write_environment(out / "fisheye.exr", fisheye)
    timings["fisheye_s"] = time.perf_counter() - t

    # 3. the synthetic user-camera sequence
    t = step("render the synthetic marker sequence (known poses)")
    target = markers.parse_target(MARKER)
    gl = _gl_available()
    if gl is not True:
        console.print(
            f"  no OpenGL context here ({gl}): the numpy renderer draws a shorter sequence"
        )
    poses, segments = synthetic.trajectory(*(frames or (FRAMES if gl is True else FRAMES_NUMPY)))
    with display("prtar demo", transient=True, console=console) as bar:
        task = bar.add_task("frames", total=None)
        seq = synthetic.generate(
            env,
            target,
            poses=poses,
            segments=segments,
            progress=lambda i, n: bar.update(task, completed=i, total=n),
        )
    with VideoWriter(out / "input.mp4", 30.0, seq.size) as w:
        for f in seq.frames:
            w.write(f)
    calibration.save(
        out / "calib.yaml", calibration.Calibration(seq.camera_matrix, np.zeros(5), seq.size)
    )
    atomic_write_bytes(
        out / "scene.toml",
        SCENE_TEXT.format(
            dictionary=target.dictionary,
            marker_id=target.marker_id,
            size=target.size,
            exposure=seq.exposure,
            **MATERIAL,
        ).encode(),
    )
    write_json(
        out / "true_poses.json",
        {"marker_to_camera": seq.marker_to_camera.tolist(), "segments": seq.segments.tolist()},
    )
    timings["sequence_s"] = time.perf_counter() - t

    # 4. prtar ar on those inputs
    t = step("prtar ar: light from the fisheye, track, render, composite")
    sc = scene.load(out / "scene.toml")
    stills = {}
    wanted = {min(i, len(seq) - 1) for i in STILLS}

    def keep(i, rgb, composite, status):
        if i in wanted:
            stills[i] = (rgb, composite)

    with display("prtar demo", transient=True, console=console) as bar:
        task = bar.add_task("compositing", total=len(seq))
        summary = run_ar(
            sc,
            out / "input.mp4",
            out / "composite.mp4",
            poses_path=out / "poses.json",
            progress=lambda done, total: bar.update(task, completed=done),
            on_frame=keep,
            samples=4 if gl is True else 1,
        )
    timings["ar_s"] = time.perf_counter() - t
    light = summary.pop("light")
    light_info = {
        "lobes": int(len(light.lobes)),
        "fit_s": light.source.get("fit_seconds"),
        "prefilter_s": light.source.get("prefilter_seconds"),
    }

    # 5. stills and report
    t = step("stills and report")
    for i, (rgb, comp) in sorted(stills.items()):
        write_image(out / f"input_{i:03d}.png", rgb)
        write_image(out / f"composite_{i:03d}.png", comp)
    write_image(out / "fisheye.png", _srgb8(fisheye, seq.exposure))
    write_image(out / "environment.png", _srgb8(env, seq.exposure))
    write_image(out / "sg_light.png", _srgb8(lobe_image(light.lobes), seq.exposure))
    timings["report_s"] = time.perf_counter() - t

    # 6. the same bunny and light as a web page (prtar export; docs/web.md), exposed as the AR
    # run metered the marker's paper, so that the page shows the bunny the composite shows
    tracked = json.loads((out / "poses.json").read_text())
    measured = [r["exposure"] for r in tracked if r.get("exposure") is not None]
    t = step("web page: prtar export of the bunny in the fisheye's light")
    web = _web_page(out / "web", asset, light, run_stops(measured), summary.get("floor_albedo"))
    timings["web_s"] = time.perf_counter() - t
    timings["total_s"] = time.perf_counter() - wall
    errors_mm = [
        1e3 * float(np.linalg.norm(np.array(r["marker_to_camera"])[:3, 3] - truth[:3, 3]))
        for r, truth in zip(tracked, seq.marker_to_camera, strict=True)
        if r["status"] == "tracked"
    ]
    report = {
        "timings_s": {k: round(v, 2) for k, v in timings.items()},
        "exposure": {
            "true": round(float(seq.exposure), 5),
            "measured_median_rgb": np.median(measured, axis=0).round(5).tolist()
            if measured
            else None,
        },
        "ar": summary,
        # the floor's albedo: the synthetic floor texture's mean, and what the AR run measured
        # on the camera image (prtar.ar.floor; it samples a ring near the marker)
        "floor_albedo": {
            "texture_mean_rgb": np.asarray(seq.floor_albedo_mean, float).round(4).tolist(),
            "measured_rgb": summary.get("floor_albedo"),
        },
        "light": light_info,
        "tracking": {
            "frames": len(seq),
            "tracked": summary["tracked"],
            "mean_translation_error_mm": round(float(np.mean(errors_mm)), 2) if errors_mm else None,
        },
        "asset": {
            "vertices": int(len(asset.vertices)),
            "components": int(asset.ssdf_basis.shape[0]),
            "resolution": RESOLUTION,
        },
        "machine": {
            "python": platform.python_version(),
            "platform": platform.platform(),
            "processor": platform.processor() or platform.machine(),
        },
        "stills": sorted(stills),
        "web": web,
    }
    write_json(out / "report.json", report)
    atomic_write_bytes(out / "report.html", _html(report).encode())
    # (no path here: ``out`` may be the temporary folder the CLI renames into place)
    console.print(f"[bold green]done[/bold green] in {timings['total_s']:.1f} s")
    return report


def _web_page(site, asset, light, stops: float | None = None, floor_albedo=None) -> dict | None:
    """``prtar export`` of the demo's asset and light in the demo's material into ``site``, at
    ``stops`` of exposure (None: 0), with the floor albedo the AR run measured (global
    illumination; None: the direct light alone); None (and no page) where the viewer bundle
    is missing."""
    material = from_gltf(
        {
            "baseColorFactor": list(MATERIAL["base_color"]) + [1.0],
            "roughnessFactor": MATERIAL["roughness"],
            "metallicFactor": MATERIAL["metallic"],
        }
    )
    try:
        report = export_site(
            asset, {"fisheye": light}, material, site, exposure=stops, floor_albedo=floor_albedo
        )
    except PrtarError:
        return None
    return {"bytes": report["total"], "files": len(report["files"])}


def _gl_available():
    """True when a headless OpenGL context can be made here, else the reason (a string)."""
    try:
        create_context().release()
        return True
    except Exception as exc:  # moderngl raises plain Exceptions
        return f"{type(exc).__name__}: {exc}".splitlines()[0]


def _web_paragraph(web: dict | None) -> str:
    if not web:
        return ""
    return (
        '<h2>In the browser</h2>\n<p><a href="web/index.html">The same bunny in the same light '
        "as a web page</a> (three.js, WebGL2; orbit it, edit its material, switch the "
        f"background), {web['bytes'] / 1e6:.1f} MB in {web['files']} files. It needs a "
        "web server, not a file URL: <code>python -m http.server -d web</code> in this "
        "folder, then open http://localhost:8000/.</p>"
    )


def _html(report: dict) -> str:
    t = report["timings_s"]
    ar = report["ar"]
    rows = "".join(f"<tr><td>{html.escape(k)}</td><td>{v:.2f}</td></tr>" for k, v in t.items())
    stills = "".join(
        f'<figure><img src="composite_{i:03d}.png" alt="composite frame {i}">'
        f"<figcaption>frame {i}</figcaption></figure>"
        for i in report["stills"]
    )
    first = report["stills"][0] if report["stills"] else 0
    light = report["light"]
    tracking = report["tracking"]
    return f"""<!doctype html>
<html lang="en"><head><meta charset="utf-8"><title>prtar demo</title>
<style>
body {{ font: 15px/1.45 system-ui, sans-serif; margin: 2em auto; max-width: 1100px;
       color: #222; }}
figure {{ display: inline-block; margin: 0 1em 1em 0; vertical-align: top; }}
img {{ max-width: 100%; border: 1px solid #ccc; }}
figure img {{ width: 340px; }}
td {{ padding: 0.1em 1em 0.1em 0; }} code {{ background: #f3f3f3; padding: 0 0.2em; }}
</style></head><body>
<h1>prtar demo</h1>
<p>A virtual bunny on a printed marker, lit by the room's light seen through an upward
185° fisheye, with soft self-shadows and its shadow on the real floor — precomputed
radiance transfer with SSDF visibility and spherical Gaussian light (Wang et al. 2009).
Everything here is made from the embedded sample data by <code>prtar demo</code>.</p>
<h2>Input and output</h2>
<figure><img src="input_{first:03d}.png" alt="input frame"><figcaption>input frame
{first} (synthetic camera, known pose)</figcaption></figure>
<figure><img src="composite_{first:03d}.png" alt="composite"><figcaption>composite
</figcaption></figure>
<video src="composite.mp4" controls loop muted width="640"></video>
<p>Video: <a href="composite.mp4">composite.mp4</a> (input: <a href="input.mp4">input.mp4</a>).
The marker was tracked in {ar["tracked"]} of {ar["frames"]} frames (held {ar["held"]},
not drawn in {ar["lost"]}: the camera pans away); mean translation error
{tracking["mean_translation_error_mm"]} mm against the true poses.</p>
<h2>Light</h2>
<figure><img src="fisheye.png" alt="fisheye"><figcaption>the fisheye view (185°,
equidistant)</figcaption></figure>
<figure><img src="environment.png" alt="environment"><figcaption>the source HDRI
({HDRI})</figcaption></figure>
<figure><img src="sg_light.png" alt="SG light"><figcaption>the fitted SG light
({light["lobes"]} lobes)</figcaption></figure>
{_web_paragraph(report.get("web"))}
<h2>Stills</h2>
{stills}
<h2>Timings (seconds)</h2>
<table>{rows}
<tr><td>light (in prtar ar): fisheye → map, fit, prefilter</td>
<td>{ar["light_seconds"]:.2f}</td></tr>
<tr><td>light: SG fit</td><td>{light["fit_s"]}</td></tr>
<tr><td>light: prefilter</td><td>{light["prefilter_s"]}</td></tr>
<tr><td>render + composite per frame</td><td>{ar["render_seconds_per_frame"]}</td></tr>
</table>
<p>Renderer: {html.escape(str(ar["renderer"]))}. Machine:
{html.escape(report["machine"]["platform"])}, Python {report["machine"]["python"]}.
Details: <a href="report.json">report.json</a>; rerun the AR step with
<code>prtar ar --scene scene.toml --video input.mp4 -o out.mp4</code> in this folder.</p>
</body></html>
"""
