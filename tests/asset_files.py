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


def rewrite_light(path, out, change) -> None:
    """Copy the light file ``path`` to ``out`` with ``change(manifest dict, arrays dict)``
    applied in place first (the file's own npz layout: compressed, the manifest a JSON
    string)."""
    with np.load(path) as z:
        arrays = {k: z[k] for k in z.files}
    manifest = json.loads(str(arrays.pop("manifest")))
    change(manifest, arrays)
    with open(out, "wb") as f:
        np.savez_compressed(f, manifest=np.array(json.dumps(manifest)), **arrays)


def replace_member(path, out, name: str, header: dict, data_bytes: int, fill: bytes = b"\0"):
    """Copy the archive ``path`` to ``out`` with member ``name`` replaced by a deflated
    ``.npy`` whose header is ``header`` (descr, fortran_order, shape) followed by
    ``data_bytes`` bytes of ``fill``: a member whose size its header or the manifest
    contradicts (a small file that inflates to much more)."""
    import zipfile

    with zipfile.ZipFile(path) as src, zipfile.ZipFile(out, "w", zipfile.ZIP_DEFLATED) as dst:
        for info in src.infolist():
            if info.filename != f"{name}.npy":
                dst.writestr(info.filename, src.read(info))
        with dst.open(f"{name}.npy", "w", force_zip64=True) as f:
            np.lib.format.write_array_header_1_0(f, header)
            chunk = fill * (1 << 20)
            left = data_bytes
            while left > 0:
                f.write(chunk[: min(left, len(chunk))])
                left -= len(chunk)
