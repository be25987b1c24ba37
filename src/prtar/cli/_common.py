"""Helpers shared by CLI commands (not a command: the leading underscore hides it)."""

from __future__ import annotations

import argparse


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
