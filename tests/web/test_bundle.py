"""The committed viewer bundle (package data) is what the sources build to: esbuild from the
lockfile's packages, rebuilt into a temporary folder and compared byte for byte."""

from __future__ import annotations

import shutil
import subprocess
from pathlib import Path

import pytest

ROOT = Path(__file__).resolve().parents[2]
STATIC = ROOT / "src" / "prtar" / "web" / "static"


def test_committed_bundle_is_built_from_the_sources(tmp_path):
    if shutil.which("node") is None or not (ROOT / "web" / "node_modules" / "three").is_dir():
        pytest.skip("node or web/node_modules absent (make web installs them with npm ci)")
    subprocess.run(["node", "build.mjs", str(tmp_path)], cwd=ROOT / "web", check=True, timeout=120)
    for name in ("prtar-viewer.js", "index.html", "embed.html"):
        assert (tmp_path / name).read_bytes() == (STATIC / name).read_bytes(), (
            f"{name} is stale: run `make web` and commit src/prtar/web/static"
        )
