"""Asset files edited by hand for the tests: an older format, a corrupt table."""

from __future__ import annotations

import json

import numpy as np


def rewrite(path, out, change) -> None:
    """Copy the asset file ``path`` to ``out`` with ``change(manifest dict, arrays dict)``
    applied in place first (the file's own npz layout, the manifest as JSON bytes)."""
    with np.load(path) as z:
        arrays = {k: z[k] for k in z.files}
    manifest = json.loads(arrays.pop("manifest").tobytes())
    change(manifest, arrays)
    blob = np.frombuffer(json.dumps(manifest).encode(), np.uint8)
    with open(out, "wb") as f:
        np.savez(f, manifest=blob, **arrays)
