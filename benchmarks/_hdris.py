"""The wider HDRI set for the lighting and validation benchmarks, fetched at run time.

Only three of the CC0 HDRIs of ``@pmndrs/assets`` are committed (``src/prtar/data/``, with
their licence note); the benchmarks try every map of the package. :func:`fetch` runs
``npm pack @pmndrs/assets@<VERSION>`` into a cache folder once (13.8 MB; npm is the package's
ordinary client), then decodes each ``hdri/<name>.exr.js`` (a JS module whose default export
is a base64 ``data:`` URL) into ``<cache>/hdri/<name>.exr``. Later runs reuse the files.

    from _hdris import fetch
    paths = fetch()            # {"apartment": Path(...), ..., "workshop": Path(...)}

The cache folder is ``$PRTAR_HDRI_CACHE`` or ``<tmp>/prtar_hdri_cache``.
"""

from __future__ import annotations

import base64
import os
import re
import subprocess
import tarfile
import tempfile
from pathlib import Path

#: The package version the committed samples were decoded from (src/prtar/data/README.md).
VERSION = "1.7.0"
PACKAGE = "@pmndrs/assets"
#: What each map is, for the tables (Poly Haven's scenes, judged by eye from the maps).
KINDS = {
    "apartment": "indoor, window light",
    "bridge": "outdoor, overcast under a bridge",
    "city": "outdoor, overcast city",
    "dawn": "sky at dawn, low sun",
    "esplanade": "outdoor, sunny",
    "forest": "forest, sun through trees",
    "hall": "indoor hall, lamps",
    "lab": "indoor, ceiling lamps",
    "lobby": "indoor lobby, lamps",
    "night": "night street, street lamps",
    "park": "outdoor park, sun",
    "sky": "clear sky, sun",
    "studio": "studio, small bright lamps",
    "sunrise": "sky at sunrise",
    "sunset": "sky at sunset",
    "venice": "outdoor, sunny street",
    "warehouse": "indoor warehouse, lamps",
    "workshop": "indoor workshop, small lamps",
}


def cache_dir() -> Path:
    return Path(
        os.environ.get("PRTAR_HDRI_CACHE", Path(tempfile.gettempdir()) / "prtar_hdri_cache")
    )


def _decode(js: bytes) -> bytes:
    match = re.search(rb"base64,([A-Za-z0-9+/=]+)", js)
    if match is None:
        raise ValueError("no base64 data URL in the module")
    return base64.b64decode(match.group(1))


def fetch(cache: Path | None = None) -> dict[str, Path]:
    """Every HDRI of the package as an EXR file in ``cache``: name → path (sorted by name)."""
    cache = Path(cache or cache_dir())
    out_dir = cache / "hdri"
    out_dir.mkdir(parents=True, exist_ok=True)
    tgz = cache / f"pmndrs-assets-{VERSION}.tgz"
    if not tgz.is_file():
        subprocess.run(
            ["npm", "pack", f"{PACKAGE}@{VERSION}", "--pack-destination", str(cache)],
            check=True,
            stdout=subprocess.DEVNULL,
        )
    paths = {}
    with tarfile.open(tgz) as tar:
        for member in tar.getmembers():
            m = re.fullmatch(r"package/hdri/([a-z0-9_]+)\.exr\.js", member.name)
            if not m:
                continue
            path = out_dir / f"{m.group(1)}.exr"
            if not path.is_file():
                tmp = path.with_suffix(".tmp")
                tmp.write_bytes(_decode(tar.extractfile(member).read()))
                tmp.replace(path)
            paths[m.group(1)] = path
    return dict(sorted(paths.items()))
