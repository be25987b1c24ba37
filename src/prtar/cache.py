"""A small on-disk cache for derived tables that cost seconds to compute (f_h, SG×cosine, the
GGX lobe fit): computed once per machine instead of once per process.

Entries live in ``$PRTAR_CACHE``, else ``$XDG_CACHE_HOME/prtar`` (default ``~/.cache/prtar``);
``PRTAR_CACHE=off`` disables the cache. The key covers the parameters *and the source code of
the modules that compute the values*, so editing the math rebuilds the table. An unreadable or
unwritable cache is ignored: the values are then simply computed.
"""

from __future__ import annotations

import hashlib
import inspect
import os
import sys
from collections.abc import Callable, Iterable
from pathlib import Path

import numpy as np

from prtar.errors import PrtarError
from prtar.fileio import atomic_path


def cache_dir() -> Path | None:
    """Where entries are kept, or None when the cache is off."""
    root = os.environ.get("PRTAR_CACHE")
    if root == "off":
        return None
    if root:
        return Path(root)
    return Path(os.environ.get("XDG_CACHE_HOME") or Path.home() / ".cache") / "prtar"


def entry_path(
    name: str, parameters: object, modules: Iterable[str], suffix: str = ".npz"
) -> Path | None:
    """The file of one entry (None when the cache is off): ``name-KEY{suffix}``, the key a
    hash of ``repr(parameters)`` and the source of ``modules`` (as :func:`cached_arrays`)."""
    source = "".join(inspect.getsource(sys.modules[m]) for m in sorted(set(modules)))
    key = hashlib.sha256((repr(parameters) + source).encode()).hexdigest()[:24]
    folder = cache_dir()
    return None if folder is None else folder / f"{name}-{key}{suffix}"


def cached_arrays(
    name: str,
    parameters: object,
    compute: Callable[[], dict[str, np.ndarray]],
    modules: Iterable[str],
) -> dict[str, np.ndarray]:
    """``compute()`` (a dict of arrays), memoised on disk.

    name : a readable prefix for the file;  parameters : anything with a stable ``repr``;
    modules : names of the modules whose source the values depend on.
    """
    path = entry_path(name, parameters, modules)
    if path is not None and path.is_file():
        try:
            with np.load(path) as data:
                return {k: data[k] for k in data.files}
        except (OSError, ValueError, EOFError):
            pass
    values = {k: np.asarray(v) for k, v in compute().items()}
    if path is not None:
        try:
            with atomic_path(path) as tmp:
                np.savez(tmp, **values)
        except (OSError, PrtarError):  # no room or no right to write: the cache is skipped
            pass
    return values
