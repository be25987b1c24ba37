"""Checks at the file boundaries: every value read from a file passes here before use.

Three kinds, used by every reader (asset, light file, scene file, images):

- :func:`decode`: a manifest or scene document (JSON or TOML, already parsed) against a
  msgspec ``Struct`` schema — types, ranges, required and unknown keys — as one
  :class:`~prtar.errors.PrtarError` line naming the key (and, for an unknown key, the nearest
  known one);
- :func:`read_members`: ``.npz`` members read only once their ``.npy`` header (shape, dtype)
  and the zip entry's declared uncompressed size agree with what the manifest implies, so
  nothing is decompressed or allocated before its size is known;
- :func:`finite`, :func:`nonnegative`, :func:`indices`: the values of arrays;
- :func:`check_image_size`: an image file's dimensions from its header, against
  :data:`PIXEL_BUDGET`, before it is decoded.
"""

from __future__ import annotations

import difflib
import os
import re
import zipfile
from typing import Annotated, Any

import cv2
import msgspec
import numpy as np
import OpenEXR
from msgspec import Meta
from PIL import Image

from prtar.errors import PrtarError

#: Largest magnitude a float in a schema may have: beyond it a number is as good as infinite
#: (and NaN fails every range).
LARGE = 1e30
Finite = Annotated[float, Meta(ge=-LARGE, le=LARGE)]
Positive = Annotated[float, Meta(gt=0, le=LARGE)]
NonNegative = Annotated[float, Meta(ge=0, le=LARGE)]
Count = Annotated[int, Meta(ge=0, le=2**40)]

#: Most pixels an image file may hold: 2²⁷ = 16384 × 8192, a 16K equirectangular HDRI (its
#: float32 RGB copy 1.6 GB). Checked from the file's header, before decoding.
PIXEL_BUDGET = 1 << 27


# -- schemas ---------------------------------------------------------------------------------


def _where(path: str) -> tuple[str, list[str]]:
    """msgspec's ``$.a.b[0]`` → ``"a.b[0]"`` and the key names along it."""
    text = path.removeprefix("$").removeprefix(".")
    return text, re.findall(r"[A-Za-z_][\w-]*", text)


def _fields_at(schema, keys: list[str]) -> list[str]:
    """The field names of the Struct reached from ``schema`` along ``keys`` ([] if none)."""
    info = msgspec.inspect.type_info(schema)
    for key in [*keys, None]:
        while True:  # through Optional, lists and dicts to the Struct inside
            if isinstance(info, msgspec.inspect.UnionType):
                structs = [t for t in info.types if isinstance(t, msgspec.inspect.StructType)]
                if not structs:
                    return []
                info = structs[0]
            elif isinstance(info, (msgspec.inspect.ListType, msgspec.inspect.DictType)):
                info = getattr(info, "item_type", None) or info.value_type
            else:
                break
        if not isinstance(info, msgspec.inspect.StructType):
            return []
        names = [f.encode_name for f in info.fields]
        if key is None:
            return names
        found = [f for f in info.fields if f.encode_name == key]
        if not found:
            return []
        info = found[0].type
    return []


def decode(data: Any, schema: type, path, what: str, style: str = "dotted"):
    """``data`` (parsed JSON/TOML) as an instance of the msgspec Struct ``schema``, strictly
    (no "8" for 8, no 8.0 for an int); PrtarError naming ``what`` and the key otherwise.

    Parameters
    ----------
    data : Any
        Parsed JSON or TOML.
    schema : type
        A msgspec Struct.
    path : str or os.PathLike
        The file it came from (named in the error).
    what : str
        What the file is, in words (named in the error).
    style : str
        ``"dotted"`` names a key ``parts[0].faces``; ``"toml"`` names it
        ``[light.lens] radius``.

    Returns
    -------
    schema
        The instance.
    """
    prefix = f"{what}: " if what else ""
    try:
        return msgspec.convert(data, schema, strict=True)
    except msgspec.ValidationError as exc:
        message, _, at = str(exc).partition(" - at `")
        text, keys = _where(at.rstrip("`")) if at else ("", [])
        unknown = re.fullmatch(r"Object contains unknown field `(.*)`", message, re.DOTALL)
        if unknown:
            name = unknown.group(1)
            known = _fields_at(schema, keys)
            near = difflib.get_close_matches(name, known, n=1, cutoff=0.5)
            hint = f"; did you mean {near[0]!r}?" if near else f" (known: {', '.join(known)})"
            if style == "toml" and not text:  # a top-level table
                near = [f"[{n}]" for n in near]
                known = [f"[{n}]" for n in known]
                hint = f"; did you mean {near[0]}?" if near else f" (known: {', '.join(known)})"
                problem = f"{prefix}unknown section [{name}]{hint}"
            else:
                problem = f"{prefix}unknown key {_name(text, name, style)!r}{hint}"
        elif missing := re.fullmatch(r"Object missing required field `(.*)`", message, re.DOTALL):
            problem = f"{what or 'the file'} lacks {_name(text, missing.group(1), style)}"
        else:
            message = message.replace("`", "")
            message = message[:1].lower() + message[1:]
            where = f"{_name(text, '', style)}: " if text else ""
            problem = f"{prefix}{where}{message}"
        # one line whatever the file's keys hold
        raise PrtarError(problem.replace("\r", "\\r").replace("\n", "\\n"), path) from None


def _name(text: str, key: str, style: str) -> str:
    """A key's name for the message: ``a.b.key`` or, for TOML, ``[a.b] key``."""
    full = f"{text}.{key}" if text and key else text or key
    if style != "toml":
        return full
    section, _, last = full.rpartition(".")
    return f"[{section}] {last}" if section else f"[{last}]" if not key else last


# -- archive members ------------------------------------------------------------------------


def npy_header(f) -> tuple[tuple[int, ...], np.dtype, bool, int]:
    """(shape, dtype, fortran order, header bytes) of an open ``.npy`` stream, reading only
    its header."""
    version = np.lib.format.read_magic(f)
    if version == (1, 0):
        shape, fortran, dtype = np.lib.format.read_array_header_1_0(f)
    elif version in ((2, 0), (3, 0)):
        shape, fortran, dtype = np.lib.format.read_array_header_2_0(f)
    else:
        raise ValueError(f"npy format version {version} is not supported")
    return tuple(int(s) for s in shape), dtype, bool(fortran), f.tell()


def _dtype_ok(dtype: np.dtype, accepted) -> bool:
    if accepted is None:
        return not dtype.hasobject
    return dtype.name in accepted or (dtype.kind == "U" and "str" in accepted)


def read_members(
    path,
    expected: dict[str, tuple[tuple[int | range | None, ...] | None, tuple[str, ...] | None]],
    what: str = "archive",
    max_bytes: int | None = None,
) -> dict[str, np.ndarray]:
    """Read the members ``expected`` (name → (shape, accepted dtype names)) of an ``.npz``
    archive, each checked before its data is decompressed: its ``.npy`` header's shape
    (``None`` in a shape: any length on that axis, a ``range``: a length in it; a shape of
    None: any shape) and dtype
    ("str": any unicode string), and the zip entry's declared uncompressed size against the
    header's. Members not named are never read. ``max_bytes`` bounds any one member whose
    shape is not fully declared, and any string. PrtarError on anything else; a name absent
    from the archive is absent from the result (the caller decides whether it is required).

    Parameters
    ----------
    path : str or os.PathLike
        The archive.
    expected : dict
        Member name → (shape, accepted dtype names), as above.
    what : str
        What the archive is, in words (named in the error).
    max_bytes : int, optional
        The bound on a member whose shape is not fully declared, and on any string.

    Returns
    -------
    dict
        Member name → its array, for the members present.
    """
    out = {}
    try:
        with zipfile.ZipFile(path) as z:
            entries = {i.filename.removesuffix(".npy"): i for i in z.infolist()}
            for name, (shape, dtypes) in expected.items():
                info = entries.get(name)
                if info is None:
                    continue
                with z.open(info) as f:
                    got, dtype, fortran, offset = npy_header(f)
                    if not _dtype_ok(dtype, dtypes):
                        want = " or ".join(dtypes) if dtypes else "numbers"
                        raise PrtarError(f"{name} has dtype {dtype}, expected {want}", path)
                    if shape is not None and (
                        len(got) != len(shape)
                        or not all(_axis_ok(s, g) for s, g in zip(shape, got, strict=True))
                    ):
                        want = tuple(_axis_text(s) for s in shape)
                        raise PrtarError(f"{name} has shape {got}, expected {want}", path)
                    nbytes = int(np.prod(got, dtype=object)) * dtype.itemsize
                    open_shape = (
                        shape is None
                        or any(s is None or isinstance(s, range) for s in shape)
                        or dtype.kind == "U"
                    )
                    if open_shape and max_bytes is not None and nbytes > max_bytes:
                        raise PrtarError(
                            f"{name} declares {nbytes / 2**20:.0f} MiB (shape {got}); at most "
                            f"{max_bytes / 2**20:.0f} MiB is read",
                            path,
                        )
                    if info.file_size != offset + nbytes:
                        raise PrtarError(
                            f"{what} member {name} is corrupt: its zip entry holds "
                            f"{info.file_size} bytes, its header declares {offset + nbytes}",
                            path,
                        )
                    out[name] = _read_data(f, got, dtype, fortran)
    except PrtarError:
        raise
    except (OSError, ValueError, EOFError, zipfile.BadZipFile, zipfile.LargeZipFile) as exc:
        raise PrtarError(f"{what} is corrupt: {exc}", path) from None
    return out


def _axis_ok(want, got: int) -> bool:
    if want is None:
        return True
    if isinstance(want, range):
        return got in want
    return want == got


def _axis_text(want) -> str | int:
    if want is None:
        return "any"
    if isinstance(want, range):
        return f"{want.start}–{want.stop - 1}"
    return want


def _read_data(f, shape, dtype, fortran) -> np.ndarray:
    array = np.empty(shape[::-1] if fortran else shape, dtype)
    view = memoryview(array.reshape(-1).view(np.uint8)) if array.size else memoryview(b"")
    filled = 0
    while filled < len(view):
        n = f.readinto(view[filled:])
        if not n:
            raise EOFError(f"member ends after {filled} of {len(view)} bytes")
        filled += n
    return array.T if fortran else array


# -- values ---------------------------------------------------------------------------------


def finite(array, name: str, path) -> np.ndarray:
    """``array`` unless it holds NaN or ±Inf; PrtarError naming ``name`` otherwise."""
    a = np.asarray(array)
    if a.dtype.kind in "fc" and not np.all(np.isfinite(a)):
        count = int(np.sum(~np.isfinite(a)))
        raise PrtarError(f"{name} holds {count} NaN or infinite value(s)", path)
    return a


def nonnegative(
    array, name: str, path, positive: bool = False, rounding: float = 0.0
) -> np.ndarray:
    """``array`` if finite and ≥ 0 (``positive``: > 0); PrtarError naming ``name``.

    Parameters
    ----------
    array : array_like
    name : str
        What the array is (named in the error).
    path : str or os.PathLike
        The file it came from (named in the error).
    positive : bool
        Require > 0.
    rounding : float
        Negative values down to −rounding × the array's largest magnitude are a
        computation's rounding (a prefilter's sums), set to 0 in the array returned.

    Returns
    -------
    ndarray
        ``array``, its rounding negatives set to 0.
    """
    a = finite(array, name, path)
    if rounding and a.size:
        floor = -rounding * float(np.max(np.abs(a)))
        a = np.where((a < 0) & (a >= floor), 0, a).astype(a.dtype, copy=False)
    bad = a <= 0 if positive else a < 0
    if np.any(bad):
        low = float(np.min(a))
        sign = "> 0" if positive else "≥ 0"
        raise PrtarError(
            f"{name} must be {sign} ({int(np.sum(bad))} value(s), down to {low:g})", path
        )
    return a


def indices(array, bound: int, name: str, path) -> np.ndarray:
    """``array`` if every entry indexes ``range(bound)``; PrtarError naming ``name``."""
    a = np.asarray(array)
    if a.size and (a.min() < 0 or a.max() >= bound):
        raise PrtarError(
            f"{name} index out of range ({int(a.min())} … {int(a.max())}, expected 0 … "
            f"{bound - 1})",
            path,
        )
    return a


# -- images ---------------------------------------------------------------------------------


def image_size(path) -> tuple[int, int] | None:
    """(width, height) of an image file from its header alone, or None when the header is
    not one this reads (the decoder then reports the file)."""
    p = os.fspath(path)
    suffix = os.path.splitext(p)[1].lower()
    if suffix == ".exr":
        try:
            window = OpenEXR.File(p, header_only=True).header()["dataWindow"]
        except Exception:  # the binding raises plain exceptions; the decoder says what is wrong
            return None
        (x0, y0), (x1, y1) = window
        return int(x1) - int(x0) + 1, int(y1) - int(y0) + 1
    if suffix in (".hdr", ".pic"):
        return _radiance_size(p)
    try:
        with open(p, "rb") as f:
            head = f.read(24)
    except OSError:
        return None
    if head[:8] == b"\x89PNG\r\n\x1a\n" and head[12:16] == b"IHDR":  # PNG: exact, and 0 too
        return int.from_bytes(head[16:20], "big"), int.from_bytes(head[20:24], "big")

    try:
        with Image.open(p) as im:
            return im.size
    except Image.DecompressionBombError:
        return (PIXEL_BUDGET + 1, 1)  # PIL's own guard agrees: far beyond the budget
    except Exception:  # PIL cannot identify it: leave the verdict to the decoder
        return None


def _radiance_size(path: str) -> tuple[int, int] | None:
    """A Radiance .hdr file's resolution line (``-Y H +X W``, any of the eight orders)."""
    try:
        with open(path, "rb") as f:
            head = f.read(8192)
    except OSError:
        return None
    m = re.search(rb"\n\n([-+])([XY]) (\d+) ([-+])([XY]) (\d+)\n", head)
    if not m:
        return None
    sizes = {m.group(2): int(m.group(3)), m.group(5): int(m.group(6))}
    return sizes.get(b"X", 0), sizes.get(b"Y", 0)


def check_image_size(path, budget: int = PIXEL_BUDGET) -> None:
    """PrtarError unless the image file's header gives a non-empty size within ``budget``
    pixels; read before decoding, so a small file that inflates to gigabytes never does."""
    size = image_size(path)
    if size is None:
        return
    w, h = size
    if w < 1 or h < 1:
        raise PrtarError(f"the image has no pixels ({w}×{h})", path)
    if w * h > budget:
        raise PrtarError(
            f"the image is {w}×{h} = {w * h / 1e6:.0f} megapixels; prtar reads at most "
            f"{budget / 1e6:.0f} (e.g. {16384}×{8192})",
            path,
        )


def read_image(path, flags: int) -> np.ndarray:
    """``cv2.imread(path, flags)`` after :func:`check_image_size`; PrtarError when OpenCV
    cannot decode it.

    Parameters
    ----------
    path : str or os.PathLike
    flags : int
        ``cv2.IMREAD_*``.

    Returns
    -------
    (h, w) or (h, w, c) ndarray
        As OpenCV gives it (BGR order).
    """
    check_image_size(path)
    try:
        image = cv2.imread(os.fspath(path), flags)
    except cv2.error as exc:
        raise PrtarError(f"cannot decode image ({exc.err or exc})", path) from None
    if image is None or image.size == 0:
        raise PrtarError("cannot decode image", path)
    return image
