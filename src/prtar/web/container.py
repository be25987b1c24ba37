"""The web viewer's binary container: one JSON header and the raw bytes of its textures.

The page reads it with ``fetch`` + ``DataView`` (``web/src/container.js``); no zip, no
base64. Layout, all little-endian:

    bytes 0–3    b"PRTW"
    bytes 4–7    uint32 container version (:data:`VERSION`)
    bytes 8–11   uint32 length J of the JSON header (padded with spaces to a multiple of 4)
    bytes 12…    J bytes of UTF-8 JSON
    then         the texture bytes; each texture starts at a multiple of 4 from here

The header's ``"textures"`` maps a name to ``{"kind", "shape", "dtype", "offset", "length"}``
with ``offset`` counted from the end of the header, ``dtype`` ``"float32"``, ``"float16"``
(IEEE half, what WebGL2's ``HALF_FLOAT`` uploads) or ``"int32"``, and ``kind``:

- ``"cube"``: shape (6, R, R, C), faces +X −X +Y −Y +Z −Z (``prtar.sg.grids``, the order
  ``texImage2D`` uploads), row 0 of a face first;
- ``"2d"``: shape (H, W, C), row 0 first (uploaded at t = 0, as the GL renderer does);
- ``"array"``: shape (D, H, W, C), layer 0 first;
- ``"data"``: any shape, C order (not a texture: e.g. the floor receivers' occlusion runs).

Every other header key is the writer's (lobes, frames, …).
"""

from __future__ import annotations

import json
import os
import struct

import numpy as np

from prtar.errors import PrtarError
from prtar.fileio import atomic_write_bytes

MAGIC = b"PRTW"
VERSION = 1
KINDS = {"cube": 4, "2d": 3, "array": 4, "data": None}
DTYPES = {"float32": np.float32, "float16": np.float16, "int32": np.int32}


def pack(meta: dict, textures: dict[str, tuple[str, np.ndarray]]) -> bytes:
    """The container's bytes.

    meta : JSON-able header entries;  textures : name → (kind, array of that kind's shape)
    """
    entries, chunks, offset = {}, [], 0
    for name, (kind, array) in textures.items():
        array = np.asarray(array)
        if kind not in KINDS or KINDS[kind] not in (None, array.ndim):
            raise ValueError(f"texture {name!r}: kind {kind!r} needs {KINDS.get(kind)}-D data")
        if kind == "cube" and (array.shape[0] != 6 or array.shape[1] != array.shape[2]):
            raise ValueError(f"texture {name!r}: cube must be (6, R, R, C), got {array.shape}")
        if array.dtype == np.float16:
            dtype = "float16"
        elif np.issubdtype(array.dtype, np.integer):
            dtype = "int32"
        else:
            dtype = "float32"
        raw = np.ascontiguousarray(array, dtype=np.dtype(DTYPES[dtype]).newbyteorder("<"))
        blob = raw.tobytes()
        entries[name] = {
            "kind": kind,
            "shape": [int(v) for v in raw.shape],
            "dtype": dtype,
            "offset": offset,
            "length": len(blob),
        }
        pad = (-len(blob)) % 4
        chunks.append(blob + b"\0" * pad)
        offset += len(blob) + pad
    header = dict(meta, textures=entries)
    text = json.dumps(header, separators=(",", ":")).encode()
    text += b" " * ((-len(text)) % 4)
    return MAGIC + struct.pack("<II", VERSION, len(text)) + text + b"".join(chunks)


def write(path: str | os.PathLike, meta: dict, textures: dict) -> int:
    """Write a container atomically; returns its size in bytes."""
    data = pack(meta, textures)
    atomic_write_bytes(path, data)
    return len(data)


def unpack(data: bytes, path: str | os.PathLike | None = None) -> tuple[dict, dict]:
    """Header and textures (name → array) of a container's bytes; PrtarError if malformed."""
    if len(data) < 12 or data[:4] != MAGIC:
        raise PrtarError("not a prtar web container (no PRTW header)", path)
    version, length = struct.unpack("<II", data[4:12])
    if version != VERSION:
        raise PrtarError(f"web container version {version} (this prtar reads {VERSION})", path)
    try:
        header = json.loads(data[12 : 12 + length])
    except (UnicodeDecodeError, json.JSONDecodeError) as exc:
        raise PrtarError(f"web container header is not JSON ({exc})", path) from None
    base = 12 + length
    textures = {}
    for name, entry in header.get("textures", {}).items():
        start = base + entry["offset"]
        if start + entry["length"] > len(data):
            raise PrtarError(f"web container is truncated (texture {name!r})", path)
        dtype = np.dtype(DTYPES[entry["dtype"]]).newbyteorder("<")
        array = np.frombuffer(data, dtype, entry["length"] // dtype.itemsize, start)
        textures[name] = array.reshape(entry["shape"])
    return header, textures


def read(path: str | os.PathLike) -> tuple[dict, dict]:
    """:func:`unpack` of a file."""
    with open(path, "rb") as f:
        return unpack(f.read(), path)
