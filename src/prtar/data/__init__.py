"""Embedded CC0 sample data (see README.md in this folder)."""

from __future__ import annotations

from pathlib import Path

_HERE = Path(__file__).resolve().parent

HDRIS = ("city", "studio", "sunset")
MODELS = ("bunny", "suzi")


def path(name: str) -> Path:
    """Absolute path of a sample file, e.g. ``path("city.exr")``."""
    p = _HERE / name
    if not p.is_file():
        available = sorted(q.name for q in _HERE.iterdir() if q.suffix in {".exr", ".glb"})
        raise FileNotFoundError(f"no sample file {name!r}; have {available}")
    return p
