"""Atomic writes: a result appears whole under its name, or not at all.

Every temporary file or folder a write makes is listed here until it is renamed into place or
removed, so that a signal handler (``prtar.cli``) can remove what a killed run leaves
behind (:func:`remove_pending`). :func:`request_cancel` marks the run as interrupted: from
then on no temporary result replaces its target, even if some library swallowed the
``KeyboardInterrupt`` (trimesh's optional imports catch ``BaseException``).
"""

from __future__ import annotations

import contextlib
import os
import shutil
import tempfile
import threading
from collections.abc import Iterator
from pathlib import Path

_PENDING: set[Path] = set()
_LOCK = threading.Lock()
_CANCEL = threading.Event()


def request_cancel() -> None:
    """Mark the run as interrupted: no pending result will be renamed into place."""
    _CANCEL.set()


def clear_cancel() -> None:
    """Forget an earlier :func:`request_cancel` (a new run starts)."""
    _CANCEL.clear()


def cancelled() -> bool:
    """Whether :func:`request_cancel` was called since the last :func:`clear_cancel`."""
    return _CANCEL.is_set()


def check_cancelled() -> None:
    """Raise ``KeyboardInterrupt`` if the run was interrupted (a swallowed Ctrl-C counts)."""
    if _CANCEL.is_set():
        raise KeyboardInterrupt


def remove_pending() -> None:
    """Remove every temporary file and folder not yet renamed into place."""
    with _LOCK:
        pending = list(_PENDING)
        _PENDING.clear()
    for tmp in pending:
        if tmp.is_dir() and not tmp.is_symlink():
            shutil.rmtree(tmp, ignore_errors=True)
        else:
            tmp.unlink(missing_ok=True)


def _track(tmp: Path) -> None:
    with _LOCK:
        _PENDING.add(tmp)


def _untrack(tmp: Path) -> None:
    with _LOCK:
        _PENDING.discard(tmp)


@contextlib.contextmanager
def atomic_path(path: str | os.PathLike) -> Iterator[Path]:
    """Yield a temporary path beside ``path``; rename it onto ``path`` if the block succeeds.

    The temporary name ``.NAME.XXXX.SUFFIX`` ends in ``path``'s suffix so that writers which
    choose a format by extension (OpenCV, imageio) still do; a path without a suffix gets
    ``.tmp``, never the random part as its "extension". On error, or when the run was
    cancelled, the temporary file is removed and ``path`` is left as it was.
    """
    path = Path(path)
    path.parent.mkdir(parents=True, exist_ok=True)
    fd, tmp = tempfile.mkstemp(
        prefix=f".{path.stem}.", suffix=path.suffix or ".tmp", dir=path.parent
    )
    os.close(fd)
    tmp = Path(tmp)
    _track(tmp)
    # mkstemp makes the file private (0600); a result gets the usual permissions instead.
    umask = os.umask(0)
    os.umask(umask)
    os.chmod(tmp, 0o666 & ~umask)
    try:
        yield tmp
        check_cancelled()
        os.replace(tmp, path)
    except BaseException:
        tmp.unlink(missing_ok=True)
        raise
    finally:
        _untrack(tmp)


@contextlib.contextmanager
def atomic_folder(path: str | os.PathLike) -> Iterator[Path]:
    """Yield a temporary folder beside ``path``; it replaces ``path`` if the block succeeds.

    An earlier folder at ``path`` stays whole until the new one is complete, so an
    interrupted run never leaves a folder that mixes two runs.
    """
    path = Path(path)
    path.parent.mkdir(parents=True, exist_ok=True)
    tmp = Path(tempfile.mkdtemp(prefix=f".{path.name}.", dir=path.parent))
    _track(tmp)
    umask = os.umask(0)
    os.umask(umask)
    os.chmod(tmp, 0o777 & ~umask)
    try:
        yield tmp
        check_cancelled()
        old = None
        if path.exists():
            old = Path(tempfile.mkdtemp(prefix=f".{path.name}.old.", dir=path.parent))
            _track(old)
            os.replace(path, old / path.name)
        os.replace(tmp, path)
        if old is not None:
            shutil.rmtree(old, ignore_errors=True)
            _untrack(old)
    except BaseException:
        shutil.rmtree(tmp, ignore_errors=True)
        raise
    finally:
        _untrack(tmp)


def atomic_write_bytes(path: str | os.PathLike, data: bytes) -> None:
    """Write ``data`` to ``path`` atomically."""
    with atomic_path(path) as tmp:
        tmp.write_bytes(data)
