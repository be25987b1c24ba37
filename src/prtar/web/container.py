"""The web viewer's binary container: one JSON header and the raw bytes of its textures.

The page reads it with ``fetch`` + ``DataView`` (``web/src/container.js``) and inflates
it with the browser's own ``DecompressionStream``: no decoder in the bundle, no base64.
Layout, all little-endian:

    bytes 0–3    b"PRTW"
    bytes 4–7    uint32 container version (:data:`VERSION`; 1 is read too: no codecs)
    bytes 8–11   uint32 length J of the JSON header (padded with spaces to a multiple of 4)
    bytes 12…    J bytes of UTF-8 JSON
    then         the texture bytes; each texture starts at a multiple of 4 from here

The header's ``"textures"`` maps a name to ``{"kind", "shape", "dtype", "offset", "length"}``
with ``offset`` and ``length`` (the stored bytes) counted from the end of the header,
``dtype`` ``"float32"``, ``"float16"``
(IEEE half, what WebGL2's ``HALF_FLOAT`` uploads) or ``"int32"``, and ``kind``:

- ``"cube"``: shape (6, R, R, C), faces +X −X +Y −Y +Z −Z (``prtar.sg.grids``, the order
  ``texImage2D`` uploads), row 0 of a face first;
- ``"2d"``: shape (H, W, C), row 0 first (uploaded at t = 0, as the GL renderer does);
- ``"array"``: shape (D, H, W, C), layer 0 first;
- ``"data"``: any shape, C order (not a texture: e.g. the floor receivers' occlusion runs).

A texture stored compressed (:func:`pack`'s default) also has ``"codec": "delta-deflate"``,
``"axes"`` and ``"raw_length"``: its values as unsigned integers of their own width (a
float's bits), differenced along each of ``axes`` in turn with wrap-around (a smooth map's
neighbours differ in few low bits), split into byte planes (all elements' byte 0, then byte
1, …), then zlib's deflate (RFC 1950, what ``DecompressionStream("deflate")`` reads). The
codec is lossless: a reader inflates, joins the planes and sums along the axes in reverse
order. What precision a texture needs is the writer's choice before packing
(:func:`round_half`).

Every other header key is the writer's (lobes, frames, …).
"""

from __future__ import annotations

import json
import os
import struct
import zlib

import numpy as np

from prtar.errors import PrtarError
from prtar.fileio import atomic_write_bytes

MAGIC = b"PRTW"
VERSION = 2
READABLE = (1, 2)
CODEC = "delta-deflate"
#: the axes a kind's values are differenced along: a cube face's or an image's rows and
#: columns, an array layer's; a data array's first (runs, indices, per-vertex values)
DELTA_AXES = {"cube": (1, 2), "2d": (0, 1), "array": (1, 2), "data": (0,)}
UNSIGNED = {1: np.uint8, 2: np.uint16, 4: np.uint32}
KINDS = {"cube": 4, "2d": 3, "array": 4, "data": None}
DTYPES = {"float32": np.float32, "float16": np.float16, "int32": np.int32}


def round_half(array: np.ndarray, mantissa_bits: int = 10) -> np.ndarray:
    """``array`` as float16 with its mantissa rounded to ``mantissa_bits`` of half's 10, in
    one rounding from float32 (round half up on the magnitude: relative error ≤
    2^-(bits+1) in half's normal range); the dropped low bits are zero, so the delta codec
    stores less. Values must fit half (|x| < 65504 after rounding)."""
    drop = 23 - int(mantissa_bits)
    if mantissa_bits >= 10:
        return np.asarray(array, dtype=np.float16)
    bits = np.ascontiguousarray(array, dtype=np.float32).view(np.uint32)
    sign, magnitude = bits & 0x80000000, bits & 0x7FFFFFFF
    magnitude = ((magnitude + np.uint32(1 << (drop - 1))) >> drop) << drop
    return (sign | magnitude).astype(np.uint32).view(np.float32).astype(np.float16)


def _encode(raw: np.ndarray, axes: tuple[int, ...]) -> bytes:
    values = raw.view(UNSIGNED[raw.dtype.itemsize]).astype(
        np.dtype(UNSIGNED[raw.dtype.itemsize]).newbyteorder("<")
    )
    for axis in axes:
        if values.shape[axis] > 1:
            values = np.diff(values, axis=axis, prepend=np.zeros_like(values.take([0], axis)))
    planes = values.view(np.uint8).reshape(-1, raw.dtype.itemsize).T
    return zlib.compress(np.ascontiguousarray(planes).tobytes(), 6)


def _decode(blob: bytes, entry: dict, dtype: np.dtype, where) -> np.ndarray:
    try:
        planes = zlib.decompress(blob)
    except zlib.error as exc:
        raise PrtarError(f"web container texture does not inflate ({exc})", where) from None
    size = dtype.itemsize
    if len(planes) != entry["raw_length"]:
        raise PrtarError("web container texture inflates to the wrong length", where)
    joined = np.frombuffer(planes, np.uint8).reshape(size, -1).T
    values = np.ascontiguousarray(joined).view(np.dtype(UNSIGNED[size]).newbyteorder("<"))
    values = values.reshape(entry["shape"])
    for axis in reversed(entry["axes"]):
        values = np.cumsum(values, axis=axis, dtype=values.dtype)
    return values.view(dtype)


def pack(meta: dict, textures: dict[str, tuple[str, np.ndarray]], compress: bool = True) -> bytes:
    """The container's bytes.

    meta : JSON-able header entries;  textures : name → (kind, array of that kind's shape)
    compress : store each texture with the lossless ``delta-deflate`` codec (else raw)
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
        entry = {"kind": kind, "shape": [int(v) for v in raw.shape], "dtype": dtype}
        if compress:
            axes = tuple(a for a in DELTA_AXES[kind] if a < raw.ndim)
            blob = _encode(raw, axes)
            entry.update(codec=CODEC, axes=list(axes), raw_length=raw.nbytes)
        else:
            blob = raw.tobytes()
        entries[name] = {**entry, "offset": offset, "length": len(blob)}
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
    if version not in READABLE:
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
        codec = entry.get("codec")
        if codec is None:
            array = np.frombuffer(data, dtype, entry["length"] // dtype.itemsize, start)
            textures[name] = array.reshape(entry["shape"])
        elif codec == CODEC:
            blob = data[start : start + entry["length"]]
            textures[name] = _decode(blob, entry, dtype, path)
        else:
            raise PrtarError(f"web container texture {name!r} has codec {codec!r}", path)
    return header, textures


def read(path: str | os.PathLike) -> tuple[dict, dict]:
    """:func:`unpack` of a file."""
    with open(path, "rb") as f:
        return unpack(f.read(), path)
