"""The command line's loaders of the library's files and objects (assets, lights, materials,
markers): what a command's run needs, not its parser, so :mod:`prtar.cli._common` and the
option modules (``prtar.cli.options``) stay free of numpy and the library (``prtar COMMAND
--help`` loads neither)."""

from __future__ import annotations

import json
import os
import zipfile

import numpy as np

from prtar import checks, lighting, suffixes, visibility
from prtar.ar import markers
from prtar.cli._common import check_input, finite
from prtar.errors import PrtarError
from prtar.materials import for_asset, from_spec
from prtar.render.picture import frame


def parse_material(spec: str | None):
    """The material a ``--material`` SPEC names, or None (the asset's own) when not given."""
    if not spec:
        return None

    return from_spec(spec)


def asset_material(asset, material=None):
    """``prtar.materials.for_asset``: ``material``, else the asset's glTF material."""
    return for_asset(asset, material)


def archive_format(path: str | os.PathLike) -> str | None:
    """The ``format`` a prtar archive's manifest names (``"prtar-asset"``, ``"prtar-light"``),
    or None when ``path`` is no such archive. Reads only the manifest."""
    if not zipfile.is_zipfile(path):
        return None
    try:  # the manifest member alone, its size checked before it is decompressed
        members = checks.read_members(path, {"manifest": (None, ("uint8", "str"))}, "", 64 << 20)
        raw = members.get("manifest")
        if raw is None:
            return None
        text = raw.tobytes().decode() if raw.dtype == np.uint8 else str(raw)
        manifest = json.loads(text)
    except (PrtarError, ValueError, UnicodeDecodeError, RecursionError):
        return None
    return manifest.get("format") if isinstance(manifest, dict) else None


def load_asset(path: str, option: str = "ASSET"):
    """An Asset from an asset file; a mesh, a light file or a folder is named as such."""
    check_input(path, "asset file", option)
    if suffixes.is_mesh(path):
        raise PrtarError(
            f"{option} is a mesh; make an asset first: prtar precompute {path} -o ASSET.prtar",
            path,
        )
    if archive_format(path) == "prtar-light":
        raise PrtarError(f"{option} is a light file (prtar light), not an asset", path)
    return visibility.load(path)


def load_light(path: str, option: str = "--light"):
    """A Light from a light file, or built from an environment map (fit + prefilter).

    A light whose lobes or levels are not finite is refused: it would render NaN pixels.
    """
    check_input(path, "light file", option)
    if suffixes.is_image(path):
        light = lighting.from_environment(path)
    else:
        if archive_format(path) == "prtar-asset":
            raise PrtarError(f"{option} is an asset (prtar precompute), not a light file", path)
        light = lighting.load(path)
    arrays = [light.lobes.axes, light.lobes.sharpness, light.lobes.amplitude]
    arrays += list(light.prefiltered_levels)
    if not all(np.all(np.isfinite(a)) for a in arrays):
        raise PrtarError("light file holds NaN or infinite values (lobes or levels)", path)
    return light


def parse_marker(spec: str, option: str = "--marker"):
    """``prtar.ar.markers.parse_target`` with the sizes checked: finite and positive metres,
    a grid of at least 1×1 markers."""
    target = markers.parse_target(spec)
    finite(target.size, f"{option} marker size (metres)", 0.0)
    if target.grid is not None:
        cols, rows = target.grid
        if cols < 1 or rows < 1:
            raise PrtarError(f"{option}: a grid needs at least 1×1 markers, got {cols}x{rows}")
        finite(target.separation, f"{option} grid separation (metres)", 0.0, low_open=False)
    count = len(markers.dictionary(target.dictionary).bytesList)
    if not (0 <= target.ids.min() and target.ids.max() < count):
        raise PrtarError(
            f"{option}: marker id {target.ids.max()} is not in {target.dictionary} "
            f"(ids 0 … {count - 1})"
        )
    return target


def frame_object(asset, azimuth, elevation, distance, width, height, fov):
    """``prtar.render.picture.frame``: an orbit Camera framing the asset."""
    return frame(asset, azimuth, elevation, distance, width, height, fov)
