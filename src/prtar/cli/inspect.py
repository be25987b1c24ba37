"""``prtar inspect ASSET``: what an asset holds; one vertex's visibility, SSDF and PCA."""

from __future__ import annotations

import json

import numpy as np
from rich.console import Console
from rich.table import Table

from prtar.cli._load import load_asset
from prtar.errors import PrtarError
from prtar.materials.texture import LINEAR, MAG_FILTERS, NEAREST, WRAP_MODES, Sampler
from prtar.visibility import Occluder
from prtar.visibility.figures import plot_vertex
from prtar.visibility.ssdf import ssdf


def run(args) -> int:
    if args.png and args.vertex is None and args.floor_point is None:
        raise PrtarError("--png needs --vertex I or --floor-point J")
    if args.vertex is not None and args.floor_point is not None:
        raise PrtarError("give --vertex or --floor-point, not both")
    asset = load_asset(args.asset)
    info = asset.info
    console = Console()
    table = Table(title=f"prtar asset {args.asset}", show_header=False)
    lo, hi = asset.vertices.min(axis=0), asset.vertices.max(axis=0)
    table.add_row(
        "mesh",
        f"{len(asset.vertices):,} vertices, {len(asset.faces):,} triangles, "
        f"uvs: {'yes' if asset.uvs is not None else 'no'}",
    )
    table.add_row(
        "size", " × ".join(f"{v:.3g}" for v in hi - lo) + f" m; z from {lo[2]:.3g} to {hi[2]:.3g}"
    )
    for i, part in enumerate(asset.parts):
        # one row pair per part (a multi-material file keeps each part's material)
        label = "" if len(asset.parts) == 1 else f" {i} {part.name!r}"
        if len(asset.parts) > 1:
            table.add_row(f"part{label}", f"faces {part.faces[0]}–{part.faces[1]}")
        table.add_row(f"material{label}", json.dumps(part.material))
        table.add_row(
            f"textures{label}",
            ", ".join(
                f"{k} {v.shape}{_sampler_text(part.samplers.get(k))}"
                for k, v in part.textures.items()
            )
            or "none",
        )
    table.add_row("grid", f"cube map R = {asset.resolution}, {asset.directions.shape[0]:,} dirs")
    table.add_row(
        "SSDF PCA",
        f"K = {asset.components}, RMS {info.get('rms_error_rad', 0):.4f}"
        f" rad, sign flips {100 * info.get('sign_flips', 0):.2f} %",
    )
    if len(asset.floor_points):
        gy, gx = asset.floor_shape
        fp = asset.floor_points
        table.add_row(
            "floor",
            f"{gy}×{gx} points over x [{fp[:, 0].min():.3g}, "
            f"{fp[:, 0].max():.3g}], y [{fp[:, 1].min():.3g}, {fp[:, 1].max():.3g}] m; "
            f"exact occlusion, {len(asset.floor_runs):,} runs of blocked directions",
        )
    else:
        table.add_row("floor", "none (precomputed with --no-floor)")
    if "timings_s" in info:
        table.add_row(
            "precompute", ", ".join(f"{k} {v:.2f} s" for k, v in info["timings_s"].items())
        )
    if info.get("source"):
        table.add_row("source", str(info["source"]))
    console.print(table)

    if args.vertex is None and args.floor_point is None:
        return 0
    occluder = Occluder(asset.vertices, asset.faces, floor=bool(info.get("floor", True)))
    dirs = asset.directions
    if args.vertex is not None:
        i, count, what = args.vertex, len(asset.vertices), "vertex"
        components = f"K = {asset.components}"
        if not 0 <= i < count:
            raise PrtarError(f"--vertex must be in [0, {count - 1}], got {i}")
        point, normal = asset.vertices[i : i + 1], asset.normals[i : i + 1]
        approx = asset.ssdf([i])[0]
    else:
        i, count, what = args.floor_point, len(asset.floor_points), "floor point"
        if not 0 <= i < count:
            raise PrtarError(f"--floor-point must be in [0, {max(count - 1, 0)}], got {i}")
        point, normal = asset.floor_points[i : i + 1], np.array([[0.0, 0.0, 1.0]])
        stored = asset.floor_visibility([i])[0]
        vis = occluder.visible(point, dirs, normal)
        differ = np.count_nonzero(stored != vis[0])
        console.print(
            f"{what} {i} at {np.round(point[0].astype(float), 4).tolist()} m: "
            f"open {100 * vis.mean():.1f} % of directions, the object blocks "
            f"{np.count_nonzero(~stored & (dirs[:, 2] > 0))} of the upper hemisphere's; "
            f"stored occlusion differs from a fresh ray cast in {differ} directions"
        )
        if args.png:
            plot_vertex(
                args.png,
                asset.resolution,
                [
                    ("visibility (ray cast; white = open)", vis[0].astype(float), "vis"),
                    ("stored occlusion (white = open)", stored.astype(float), "vis"),
                ],
                f"{what} {i} of {args.asset}",
            )
            console.print(f"wrote {args.png}")
        return 0
    vis = occluder.visible(point, dirs, normal)
    exact = ssdf(vis, asset.resolution)[0]
    flips = np.count_nonzero((approx > 0) != vis[0])
    rms = float(np.sqrt(np.mean((approx - exact) ** 2)))
    console.print(
        f"{what} {i} at {np.round(point[0].astype(float), 4).tolist()} m, normal "
        f"{np.round(normal[0].astype(float), 3).tolist()}: "
        f"open {100 * vis.mean():.1f} % of directions; "
        f"SSDF range [{exact.min():.3f}, {exact.max():.3f}] rad; PCA RMS error {rms:.4f} rad, "
        f"{flips} of {len(dirs)} signs flipped"
    )
    if args.png:
        plot_vertex(
            args.png,
            asset.resolution,
            [
                ("visibility (ray cast; white = open)", vis[0].astype(float), "vis"),
                ("exact SSDF", exact, "ssdf"),
                (f"PCA SSDF ({components})", approx, "ssdf"),
                ("PCA sign (white = open)", (approx > 0).astype(float), "vis"),
            ],
            f"{what} {i} of {args.asset}",
        )
        console.print(f"wrote {args.png}")
    return 0


def _sampler_text(sampler: dict | None) -> str:
    """A texture's glTF sampler as ``inspect`` shows it ("" for glTF's default, REPEAT and
    LINEAR, which the asset does not store)."""
    if not sampler:
        return ""
    s = Sampler.from_gltf(sampler)
    filter_ = MAG_FILTERS[NEAREST if s.nearest else LINEAR]
    return f" {WRAP_MODES[s.wrap_s]}/{WRAP_MODES[s.wrap_t]} {filter_}"
