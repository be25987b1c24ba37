"""Atomic writes: a result appears whole under its name, or not at all.

Every temporary file or folder a write makes is listed here until it is renamed into place or
removed, so that a signal handler (``prtar.cli``) can remove what a killed run leaves
behind (:func:`remove_pending`). :func:`request_cancel` marks the run as interrupted: from
then on no temporary result replaces its target, even if some library swallowed the
``KeyboardInterrupt`` (trimesh's optional imports catch ``BaseException``). Each result
renamed into place is noted (:func:`written`), so that a signal arriving just after the
rename is not reported as "no output written".

A write that fails for want of room (a full disk, a quota, a read-only file system, a file
size limit) is a :class:`~prtar.errors.PrtarError` naming the output, and the earlier output
stays as it was. A folder :func:`atomic_folder` writes holds :data:`FOLDER_MARKER`, by which
``prtar.cli`` tells prtar's own output folders (which a later run may replace) from a user's.
"""

from __future__ import annotations

import contextlib
import errno
import os
import shutil
import tempfile
import threading
from collections.abc import Iterator
from pathlib import Path

from prtar.errors import PrtarError

#: The file every folder written by :func:`atomic_folder` holds: the mark of prtar's output.
FOLDER_MARKER = ".prtar-output"
FOLDER_MARKER_TEXT = (
    '{"format": "prtar-output", "note": "written by prtar, which replaces this whole folder '
    'when it writes here again"}\n'
)
#: The errors of a write that found no room: disk full, quota, read-only, file size limit.
NO_ROOM = frozenset({errno.ENOSPC, errno.EDQUOT, errno.EROFS, errno.EFBIG})

_PENDING: set[Path] = set()
_LOCK = threading.Lock()
_CANCEL = threading.Event()
_WRITTEN: list[Path] = []


def request_cancel() -> None:
    """Mark the run as interrupted: no pending result will be renamed into place."""
    _CANCEL.set()


def clear_cancel() -> None:
    """Forget an earlier :func:`request_cancel` and the results :func:`written` (a new run
    starts)."""
    _CANCEL.clear()
    with _LOCK:
        _WRITTEN.clear()


def written() -> list[Path]:
    """The results renamed into place since the last :func:`clear_cancel`, in order."""
    with _LOCK:
        return list(_WRITTEN)


def _note_written(path: Path) -> None:
    with _LOCK:
        _WRITTEN.append(path)


def no_room(exc: BaseException, path: str | os.PathLike | None) -> PrtarError | None:
    """The one-line error for a write ``exc`` that found no room (:data:`NO_ROOM`), naming
    ``path`` (where known); None for any other error."""
    if not isinstance(exc, OSError) or exc.errno not in NO_ROOM:
        return None
    why = (exc.strerror or os.strerror(exc.errno)).lower()
    return PrtarError(f"cannot write: {why}; the earlier output is kept", path)


def no_room_in_words(text: str, path: str | os.PathLike) -> PrtarError | None:
    """:func:`no_room` for a library that reports a failed write as text (OpenEXR's
    ``RuntimeError``): the error whose words (``os.strerror``) the text holds, else None."""
    for code in sorted(NO_ROOM):
        if os.strerror(code).lower() in text.lower():
            return no_room(OSError(code, os.strerror(code)), path)
    return None


@contextlib.contextmanager
def _room_for(path: Path) -> Iterator[None]:
    """Turn an OSError of :data:`NO_ROOM` in the block into :func:`no_room`'s PrtarError."""
    try:
        yield
    except OSError as exc:
        error = no_room(exc, path)
        if error is None:
            raise
        raise error from None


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
    cancelled, the temporary file is removed and ``path`` is left as it was; an error of
    :data:`NO_ROOM` becomes a one-line PrtarError naming ``path``.
    """
    path = Path(path)
    with _room_for(path):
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
    renaming = False
    try:
        with _room_for(path):
            yield tmp
        check_cancelled()
        renaming = True
        os.replace(tmp, path)
    except BaseException as exc:
        if renaming and not os.path.lexists(tmp):  # renamed; the exception came just after
            _note_written(path)
            raise
        tmp.unlink(missing_ok=True)
        error = no_room(exc, path) if isinstance(exc, OSError) else None
        if error is not None:
            raise error from None
        raise
    else:
        _note_written(path)
    finally:
        _untrack(tmp)


@contextlib.contextmanager
def atomic_folder(path: str | os.PathLike) -> Iterator[Path]:
    """Yield a temporary folder beside ``path``; it replaces ``path`` if the block succeeds.

    An earlier folder at ``path`` stays whole until the new one is complete, so an
    interrupted run never leaves a folder that mixes two runs: it is moved aside, the new
    one renamed into place, and only then removed; an exception between the two renames
    moves it back. The new folder holds :data:`FOLDER_MARKER` from the start. Whether
    ``path`` may be replaced at all (a user's folder) is the caller's question
    (``prtar.cli._parser.check_output``).
    """
    path = Path(path)
    with _room_for(path):
        path.parent.mkdir(parents=True, exist_ok=True)
        tmp = Path(tempfile.mkdtemp(prefix=f".{path.name}.", dir=path.parent))
    _track(tmp)
    umask = os.umask(0)
    os.umask(umask)
    os.chmod(tmp, 0o777 & ~umask)
    # the earlier folder while it is out of the way: not in _PENDING, so that even a hard
    # exit (a second signal) in that moment leaves it on disk rather than removing it
    aside = moved = None
    renaming = False
    try:
        with _room_for(path):
            (tmp / FOLDER_MARKER).write_text(FOLDER_MARKER_TEXT)
            yield tmp
        check_cancelled()
        if os.path.lexists(path):
            aside = Path(tempfile.mkdtemp(prefix=f".{path.name}.old.", dir=path.parent))
            moved = aside / path.name
            os.replace(path, moved)
        renaming = True
        os.replace(tmp, path)
    except BaseException as exc:
        if renaming and not os.path.lexists(tmp):  # renamed; the exception came just after
            _note_written(path)
            raise
        if moved is not None and os.path.lexists(moved) and not os.path.lexists(path):
            os.replace(moved, path)  # the earlier folder back where it was
        shutil.rmtree(tmp, ignore_errors=True)
        error = no_room(exc, path) if isinstance(exc, OSError) else None
        if error is not None:
            raise error from None
        raise
    else:
        _note_written(path)
    finally:
        _untrack(tmp)
        if aside is not None:
            shutil.rmtree(aside, ignore_errors=True)


def atomic_write_bytes(path: str | os.PathLike, data: bytes) -> None:
    """Write ``data`` to ``path`` atomically."""
    with atomic_path(path) as tmp:
        tmp.write_bytes(data)


def atomic_write_image(path: str | os.PathLike, bgr) -> None:
    """Write an 8- or 16-bit BGR(A) image (OpenCV's order) atomically, in the format
    ``path``'s suffix names. Encoded in memory (``cv2.imencode``) and written by Python, so
    that a failed write is an OSError (one line: :func:`no_room`), not libpng's own words on
    stderr and a bare False."""
    import cv2
    import numpy as np

    ok, data = cv2.imencode(Path(path).suffix.lower(), np.ascontiguousarray(bgr))
    if not ok:
        raise PrtarError("could not encode the image", path)
    atomic_write_bytes(path, data.tobytes())
