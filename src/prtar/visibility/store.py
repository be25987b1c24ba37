"""Out-of-core SSDF rows: an (n, D) matrix kept as a folder of ``.npy`` chunk files.

The precompute writes the rows chunk by chunk (in any order, from worker threads) and the
PCA reads them back in row slices (``store[a:b]``), so only a chunk or two is in memory at a
time whatever n is (docs/scaling.md). Chunk files are read whole with ``np.load``, not
memory-mapped: a mapped file's touched pages count in the process's RSS until the kernel
evicts them, a file read into the page cache does not.

Memory budgets: :func:`parse_bytes` reads "4GB", "512MiB", "2e9"; :func:`plan` decides from a
budget whether the rows fit in memory and how many rows a chunk file holds.
"""

from __future__ import annotations

import os
import re
import shutil
import tempfile
import threading
from dataclasses import dataclass

import numpy as np

#: Share of the memory budget the SSDF matrix may take in memory; beyond it rows go to disk.
#: The rest is for the mesh, the Embree scene, the PCA's (n, K + 16) float32 blocks and the
#: interpreter (what they hold for the 1.5M-vertex bunny at R = 16: docs/scaling.md).
IN_MEMORY_SHARE = 0.25
#: Largest chunk file: big enough that the PCA's passes stream from disk at full speed, small
#: enough that two open chunks (one being filled out of order, one being read) stay far below
#: any budget worth running.
CHUNK_FILE_BYTES = 64 << 20
#: Rows of a chunk file are a multiple of this (the PCA's row slices, ``pca.CHUNK_ROWS``).
ROW_ALIGN = 256

_UNITS = {"": 1, "b": 1, "k": 1e3, "m": 1e6, "g": 1e9, "t": 1e12}
_BINARY = {"ki": 1 << 10, "mi": 1 << 20, "gi": 1 << 30, "ti": 1 << 40}


def parse_bytes(text: str) -> int:
    """A size in bytes: ``"4GB"`` → 4·10⁹, ``"512MiB"`` → 512·2²⁰, ``"3e9"`` → 3·10⁹.

    Parameters
    ----------
    text : str
        A number with an optional SI or binary unit.

    Returns
    -------
    int
        Bytes; ValueError when ``text`` is no size.
    """
    m = re.fullmatch(r"\s*([0-9]*\.?[0-9]+(?:e[0-9]+)?)\s*([kmgt]i?)?b?\s*", str(text).lower())
    if not m:
        raise ValueError(f"not a memory size: {text!r} (e.g. 4GB, 512MiB)")
    value, unit = float(m.group(1)), m.group(2) or ""
    scale = _BINARY[unit] if unit in _BINARY else _UNITS[unit]
    return int(value * scale)


@dataclass(frozen=True)
class Plan:
    """How the (n, D) SSDF rows are held: ``out_of_core`` or not, their dtype, and (out of
    core) the rows of one chunk file."""

    out_of_core: bool
    dtype: np.dtype
    rows_per_file: int


#: SSDFs are kept as float32 up to this many bytes, as float16 beyond.
FLOAT32_LIMIT_BYTES = 1 << 30


def plan(n: int, d: int, memory: int | None, float32_limit: int) -> Plan:
    """The holding of n rows of d directions under a memory budget (bytes; None: no budget,
    in memory as before). float16 beyond ``float32_limit`` bytes of float32 rows, in memory or
    not (the same values either way, so both paths give the same PCA)."""
    dtype = np.dtype(np.float32 if n * d * 4 <= float32_limit else np.float16)
    size = n * d * dtype.itemsize
    if memory is None or size <= IN_MEMORY_SHARE * memory:
        return Plan(False, dtype, n)
    limit = min(CHUNK_FILE_BYTES, int(memory * IN_MEMORY_SHARE / 4))
    rows = max(ROW_ALIGN, limit // (d * dtype.itemsize) // ROW_ALIGN * ROW_ALIGN)
    return Plan(True, dtype, rows)


class RowStore:
    """An (n, d) matrix in chunk files under ``folder`` (made and owned: :meth:`close`
    removes it). Written with :meth:`write` (any order, any thread; a chunk file is written
    once all its rows are in), read with ``store[a:b]`` once complete.

    A store behaves as far as the PCA needs like an array: ``shape``, ``dtype``, ``len``,
    row slices.
    """

    def __init__(self, n: int, d: int, dtype, rows_per_file: int, folder: str | None = None):
        self.shape = (int(n), int(d))
        self.dtype = np.dtype(dtype)
        self.rows_per_file = int(rows_per_file)
        self.folder = tempfile.mkdtemp(prefix="prtar-ssdf-", dir=folder)
        self._filling: dict[int, tuple[np.ndarray, int]] = {}
        self._lock = threading.Lock()
        self._cached: tuple[int, np.ndarray] | None = None

    def __len__(self) -> int:
        return self.shape[0]

    @property
    def files(self) -> int:
        return -(-self.shape[0] // self.rows_per_file)

    def _path(self, index: int) -> str:
        return os.path.join(self.folder, f"rows_{index:06d}.npy")

    def _rows_of(self, index: int) -> int:
        return min(self.rows_per_file, self.shape[0] - index * self.rows_per_file)

    def write(self, start: int, rows: np.ndarray) -> None:
        """Write rows ``start : start + len(rows)``.

        Parameters
        ----------
        start : int
            The first row's index.
        rows : (m, d) float
            Any float dtype (cast to the store's).
        """
        stop = start + len(rows)
        while start < stop:
            index = start // self.rows_per_file
            first = index * self.rows_per_file
            take = min(stop, first + self._rows_of(index)) - start
            done = None
            with self._lock:  # the copy too: a file is saved only once every copy into it ended
                buffer, filled = self._filling.get(index, (None, 0))
                if buffer is None:
                    buffer = np.empty((self._rows_of(index), self.shape[1]), self.dtype)
                buffer[start - first : start - first + take] = rows[:take]
                filled += take
                if filled == len(buffer):
                    self._filling.pop(index, None)
                    done = buffer
                else:
                    self._filling[index] = (buffer, filled)
            rows = rows[take:]
            start += take
            if done is not None:  # every row of this file is in: to disk, out of memory
                np.save(self._path(index), done)

    def __getitem__(self, key) -> np.ndarray:
        if not isinstance(key, slice) or key.step not in (None, 1):
            raise TypeError("a RowStore reads row slices only")
        start, stop, _ = key.indices(self.shape[0])
        parts = []
        while start < stop:
            index = start // self.rows_per_file
            first = index * self.rows_per_file
            if self._cached is None or self._cached[0] != index:
                self._cached = (index, np.load(self._path(index)))
            chunk = self._cached[1]
            take = min(stop, first + len(chunk)) - start
            parts.append(chunk[start - first : start - first + take])
            start += take
        if not parts:
            return np.empty((0, self.shape[1]), self.dtype)
        return parts[0] if len(parts) == 1 else np.concatenate(parts)

    def close(self) -> None:
        """Remove the chunk files and the folder."""
        self._cached = None
        self._filling.clear()
        shutil.rmtree(self.folder, ignore_errors=True)

    def __enter__(self):
        return self

    def __exit__(self, *exc):
        self.close()
