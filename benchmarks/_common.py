"""What every benchmark and accuracy script shares: machine metadata, timing, JSON output.

Imported as ``import _common`` (each script runs from this folder, so it is on ``sys.path``);
it puts the repository's root there too, for the test suite's browser harness
(``tests/web/browser.py``).
"""

from __future__ import annotations

import importlib
import json
import os
import platform
import statistics
import sys
import time
from pathlib import Path

RESULTS = Path(__file__).resolve().parent / "results"
ROOT = RESULTS.parent.parent
if str(ROOT) not in sys.path:
    sys.path.append(str(ROOT))


def cpu_model() -> str:
    """The CPU's model name (``/proc/cpuinfo``), else what ``platform`` knows."""
    try:
        for line in Path("/proc/cpuinfo").read_text().splitlines():
            if line.startswith("model name"):
                return line.split(":", 1)[1].strip()
    except OSError:
        pass
    return platform.processor() or platform.machine()


def machine(*modules: str, **extra) -> dict:
    """Machine metadata: CPU, cores, load average, Python, numpy and each named module's version.

    ``modules`` are import names (``"scipy"``, ``"cv2"``); the key is the name (``cv2`` is
    written ``opencv``). ``extra`` items are appended as given.
    """
    import numpy as np

    meta = {
        "cpu": cpu_model(),
        "cores": os.cpu_count(),
        "load_average": os.getloadavg(),
        "platform": platform.platform(),
        "python": platform.python_version(),
        "numpy": np.__version__,
    }
    for name in modules:
        module = importlib.import_module(name)
        meta["opencv" if name == "cv2" else name] = getattr(module, "__version__", "?")
    meta.update(extra)
    return meta


def timeit(f, repeat: int = 7, warmup: int = 2) -> dict:
    """Call ``f()`` ``warmup`` times untimed, then ``repeat`` times: median, min and max seconds."""
    for _ in range(warmup):
        f()
    runs = []
    for _ in range(repeat):
        t = time.perf_counter()
        f()
        runs.append(time.perf_counter() - t)
    return {
        "median_s": statistics.median(runs),
        "min_s": min(runs),
        "max_s": max(runs),
        "repeat": repeat,
    }


def write_json(out: str | Path, result, indent: int = 1, **dumps) -> Path:
    """Write ``result`` as JSON, atomically; a bare file name goes to ``benchmarks/results/``."""
    from prtar.fileio import atomic_path

    out = Path(out)
    if out.parent == Path("."):
        out = RESULTS / out
    out.parent.mkdir(parents=True, exist_ok=True)
    with atomic_path(out) as tmp:
        tmp.write_text(json.dumps(result, indent=indent, **dumps) + "\n")
    return out
