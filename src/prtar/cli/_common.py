"""Helpers shared by CLI commands (not a command: the leading underscore hides it)."""

from __future__ import annotations

import argparse
import math
import os
import tempfile
from pathlib import Path

from prtar import suffixes
from prtar.errors import PrtarError

#: What each kind of output may be called (None: any name). Checked before any work starts.
OUTPUT_SUFFIXES: dict[str, frozenset[str] | None] = {
    "image": suffixes.LDR_IMAGE - {".webp"} | {".exr"},  # prtar.render.image.write_image
    "png": frozenset({".png"}),
    "board": frozenset({".png", ".pdf"}),
    "video": suffixes.VIDEO | suffixes.LDR_IMAGE,  # an image when the input is one image
    "json": frozenset({".json"}),
    "calibration": suffixes.CALIBRATION,
    "toml": frozenset({".toml"}),
    "file": None,  # light files and assets: binary archives under any name
    "folder": None,
}


def add_command(
    sub, name: str, help: str, description: str | None = None
) -> argparse.ArgumentParser:
    """Add a sub-parser whose help shows every option's default."""
    return sub.add_parser(
        name,
        help=help,
        description=description or help,
        formatter_class=argparse.ArgumentDefaultsHelpFormatter,
    )


def declare_outputs(p: argparse.ArgumentParser, **kinds: str) -> None:
    """Name the parser's outputs (dest → a kind of :data:`OUTPUT_SUFFIXES`), so that
    :func:`check_outputs` checks them before the command does any work."""
    for kind in kinds.values():
        if kind not in OUTPUT_SUFFIXES:
            raise ValueError(f"unknown output kind {kind!r}")
    labels = {}
    for action in p._actions:
        if action.dest in kinds:
            labels[action.dest] = (
                action.option_strings[0]
                if action.option_strings
                else (action.metavar or action.dest).upper()
            )
    p.set_defaults(_outputs={dest: (kind, labels[dest]) for dest, kind in kinds.items()})


def check_output(path: str | os.PathLike, kind: str = "file", option: str = "-o") -> Path:
    """PrtarError (one line naming the path and the option) unless ``path`` can be written.

    Refused before any work: a name that is a folder (or, for ``kind="folder"``, a file), a
    suffix the writer does not know, a parent that is a file, a folder we may not write in.
    """
    text = os.fspath(path)
    path = Path(path)
    if not text or (text.endswith(("/", os.sep)) and kind != "folder"):
        raise PrtarError(f"{option}: give a file name, not a folder", text)
    allowed = OUTPUT_SUFFIXES[kind]
    if kind == "folder":
        if path.exists() and not path.is_dir():
            raise PrtarError(f"{option}: this is a file; the output is a folder", path)
    else:
        if path.is_dir():
            raise PrtarError(f"{option}: this is a folder; give a file name", path)
        if allowed is not None and suffixes.suffix(path) not in allowed:
            got = f"unknown extension {path.suffix!r}" if path.suffix else "no extension"
            raise PrtarError(f"{option}: {got} (use {', '.join(sorted(allowed))})", path)
    parent = path.absolute().parent
    while not parent.exists():
        parent = parent.parent
    if not parent.is_dir():
        raise PrtarError(f"{option}: {parent} is a file, not a folder", path)
    try:  # the real test (os.access says yes to root on a read-only file system)
        fd, probe = tempfile.mkstemp(prefix=".prtar-probe.", dir=parent)
        os.close(fd)
        os.unlink(probe)
    except OSError as exc:
        why = exc.strerror or type(exc).__name__
        raise PrtarError(f"{option}: cannot write in {parent} ({why.lower()})", path) from None
    return path


def check_outputs(args: argparse.Namespace) -> None:
    """:func:`check_output` for every output :func:`declare_outputs` named and that was given."""
    for dest, (kind, option) in getattr(args, "_outputs", {}).items():
        value = getattr(args, dest, None)
        if value:
            check_output(value, kind, option)


def check_input(path: str | os.PathLike, what: str = "file", option: str | None = None) -> Path:
    """PrtarError unless ``path`` is an existing file: "no such WHAT" or "a folder, not a WHAT"."""
    path = Path(path)
    where = f"{option}: " if option else ""
    if path.is_dir():
        raise PrtarError(f"{where}this is a folder, not a {what}", path)
    if not path.is_file():
        raise PrtarError(f"{where}no such {what}", path)
    return path


def finite(
    value: float,
    option: str,
    low: float | None = None,
    high: float | None = None,
    low_open: bool = True,
) -> float:
    """``value`` if it is a finite number in (low, high], else PrtarError naming ``option``."""
    v = float(value)
    bad = not math.isfinite(v)
    if low is not None:
        bad = bad or (v <= low if low_open else v < low)
    if high is not None:
        bad = bad or v > high
    if bad:
        lo = "" if low is None else (f"> {low:g}" if low_open else f"≥ {low:g}")
        hi = "" if high is None else f"≤ {high:g}"
        span = " and ".join(t for t in (lo, hi) if t)
        raise PrtarError(
            f"{option} must be a finite number{' ' + span if span else ''}, got {value}"
        )
    return v


def add_asset_and_light(p: argparse.ArgumentParser) -> None:
    """The ``ASSET`` positional and ``--light LIGHT`` (``prtar render``, ``prtar view``)."""
    p.add_argument("asset", metavar="ASSET", help="asset file (prtar precompute)")
    p.add_argument(
        "--light",
        required=True,
        metavar="LIGHT",
        help="light file (prtar light), or an equirectangular HDR/EXR map to light from",
    )


def add_material(p: argparse.ArgumentParser, help: str) -> None:
    """``--material SPEC`` (``prtar.materials.from_spec``; default: the asset's own)."""
    p.add_argument("--material", metavar="SPEC", default=None, help=help)


def add_size(p: argparse.ArgumentParser, default: str, what: str = "image") -> None:
    """``--size WxH``, read with :func:`parse_size`."""
    p.add_argument("--size", default=default, metavar="WxH", help=f"{what} size in pixels")


def parse_size(text: str) -> tuple[int, int]:
    """``"640x480"`` → ``(640, 480)``; PrtarError unless both are positive, ≤ 8192²."""
    from prtar.errors import PrtarError

    try:
        w, h = (int(v) for v in text.lower().split("x"))
    except ValueError:
        raise PrtarError(f"--size must be WxH, e.g. 640x480, got {text!r}") from None
    if w < 1 or h < 1 or w * h > 8192 * 8192:
        raise PrtarError(f"--size must be positive and at most 8192×8192, got {text!r}")
    return w, h


def parse_material(spec: str | None):
    """The material a ``--material`` SPEC names, or None (the asset's own) when not given."""
    if not spec:
        return None
    from prtar.materials import from_spec

    return from_spec(spec)


def asset_material(asset, material=None):
    """``material``, else the asset's glTF material (``prtar.materials.from_gltf``).

    A textured material on an asset without texture coordinates gets the documented
    projection (``prtar.materials.uv.ensure_uv``) written into ``asset.uvs``, so that every
    renderer sees the same texture layout.
    """
    if material is None:
        from prtar.materials import from_gltf

        material = from_gltf(asset.material, asset.textures)
    if material.needs_uv and asset.uvs is None:
        from prtar.materials import uv as uv_

        asset.uvs = uv_.ensure_uv(asset.vertices, None)
    return material


#: Suffixes of light files given as an environment map (fit and prefilter on the fly).
IMAGE_LIGHT_SUFFIXES = {".exr", ".hdr", ".png", ".jpg", ".jpeg"}


def load_light(path: str):
    """A Light from a light file, or built from an environment map (fit + prefilter)."""
    from pathlib import Path

    from prtar import lighting
    from prtar.errors import PrtarError

    if not Path(path).is_file():
        raise PrtarError("no such light file", path)
    suffix = Path(path).suffix.lower()
    if suffix in IMAGE_LIGHT_SUFFIXES:
        build = getattr(lighting, "from_environment", None)
        if build is None:
            raise PrtarError("build a light file from this map first (prtar light)", path)
        from prtar.lighting.envmap import read_environment

        return build(read_environment(path))
    return lighting.load(path)


def frame_object(asset, azimuth, elevation, distance, width, height, fov):
    """An orbit Camera around the asset's bounding-box centre; ``distance`` None frames it."""
    import numpy as np

    from prtar.render.camera import Camera
    from prtar.render.reference import asset_mesh

    vertices = asset_mesh(asset)[0]
    lo, hi = vertices.min(axis=0), vertices.max(axis=0)
    target = (lo + hi) / 2
    if distance is None:
        radius = 0.5 * float(np.linalg.norm(hi - lo))
        half_fov = np.radians(min(fov, fov * width / height)) / 2
        distance = 1.25 * radius / np.sin(half_fov)
    return Camera.orbit(azimuth, elevation, distance, target, width, height, fov)
