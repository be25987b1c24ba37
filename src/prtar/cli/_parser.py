"""The command line's parser class and its checks of a command's outputs: what ``prtar.cli``
needs before a command's module loads, so it imports no numpy (``prtar --help`` loads it)."""

from __future__ import annotations

import argparse
import os
import sys
import tempfile
import time
from pathlib import Path

from prtar import suffixes
from prtar.errors import PrtarError
from prtar.fileio import FOLDER_MARKER

#: When the command line started (``time.perf_counter``, as ``prtar.cli`` loads): a command's
#: "first frame after" counts from here, the command modules' imports included.
STARTED = time.perf_counter()

#: What each kind of output may be called (None: any name). Checked before any work starts.
OUTPUT_SUFFIXES: dict[str, frozenset[str] | None] = {
    "image": suffixes.LDR_IMAGE | {".exr"},  # prtar.render.image.write_image
    "png": frozenset({".png"}),
    "board": frozenset({".png", ".pdf"}),
    "video": suffixes.VIDEO | suffixes.LDR_IMAGE,  # an image when the input is one image
    "json": frozenset({".json"}),
    "calibration": suffixes.CALIBRATION,
    "toml": frozenset({".toml"}),
    "recording": suffixes.VIDEO,  # prtar live --record: a video, never an image
    "file": None,  # light files and assets: binary archives under any name
    "folder": None,  # a folder prtar writes whole (prtar.fileio.atomic_folder)
    "batch": None,  # a folder a batch writes its files into, one by one
}


class OneLineParser(argparse.ArgumentParser):
    """An argument parser whose mistakes are one line on stderr and exit 2, like prtar's own
    errors: ``prtar COMMAND: error: …``."""

    def error(self, message: str):
        sys.stderr.write(f"{self.prog}: error: {message} (see {self.prog} --help)\n")
        raise SystemExit(2)


def check_output(
    path: str | os.PathLike,
    kind: str = "file",
    option: str = "-o",
    force: bool = False,
    check_replaceable: bool = True,
) -> Path:
    """PrtarError (one line naming the path and the option) unless ``path`` can be written.

    Refused before any work: a name that is a folder (or, for a folder kind, a file), a
    suffix the writer does not know, a parent that is a file, a folder we may not write in.
    A ``"folder"`` output replaces the whole folder, so an existing one must be empty or
    prtar's own (it holds ``prtar.fileio.FOLDER_MARKER``) unless ``force``; the current
    folder, one above it and the home folder are refused even then (:func:`check_outputs`
    asks first whether the folder holds an input, the more precise reason).
    """
    text = os.fspath(path)
    path = Path(path)
    if not text or (text.endswith(("/", os.sep)) and kind not in ("folder", "batch")):
        raise PrtarError(f"{option}: give a file name, not a folder", text)
    allowed = OUTPUT_SUFFIXES[kind]
    if kind in ("folder", "batch"):
        if path.exists() and not path.is_dir():
            raise PrtarError(f"{option}: this is a file; the output is a folder", path)
    else:
        if path.is_dir():
            raise PrtarError(f"{option}: this is a folder; give a file name", path)
        if allowed is not None and suffixes.suffix(path) not in allowed:
            got = f"unknown extension {path.suffix!r}" if path.suffix else "no extension"
            raise PrtarError(f"{option}: {got} (use {', '.join(sorted(allowed))})", path)
    parent = path.absolute().parent
    while not parent.exists():
        parent = parent.parent
    if not parent.is_dir():
        raise PrtarError(f"{option}: {parent} is a file, not a folder", path)
    try:  # the real test (os.access says yes to root on a read-only file system)
        fd, probe = tempfile.mkstemp(prefix=".prtar-probe.", dir=parent)
        os.close(fd)
        os.unlink(probe)
    except OSError as exc:
        why = exc.strerror or type(exc).__name__
        raise PrtarError(f"{option}: cannot write in {parent} ({why.lower()})", path) from None
    if kind == "folder" and check_replaceable:
        _check_replaceable(path, option, force)
    return path


def _check_replaceable(path: Path, option: str, force: bool) -> None:
    """PrtarError unless the folder ``path`` may be replaced whole (see :func:`check_output`)."""
    where = path.resolve()
    cwd = Path.cwd().resolve()
    if where == cwd or where in cwd.parents or where == Path.home().resolve():
        what = "the home folder" if where == Path.home().resolve() else "the current folder"
        raise PrtarError(
            f"{option}: this is {what} or holds it, and the output replaces the whole "
            "folder: give a folder of its own",
            path,
        )
    if not path.is_dir() or force or (path / FOLDER_MARKER).is_file():
        return
    if any(path.iterdir()):
        raise PrtarError(
            f"{option}: this folder holds files prtar did not write, and the output replaces "
            "the whole folder: give a new or empty folder, or --force to replace it",
            path,
        )


def _same_file(a: Path, b: Path) -> bool:
    """Whether two paths name one file (or folder): the same inode where both exist (hard
    links, symbolic links, ``./x`` and ``x``), else the same resolved path."""
    try:
        return os.path.samefile(a, b)
    except OSError:
        return a.resolve() == b.resolve()


def input_paths(args: argparse.Namespace, outputs=()) -> list[Path]:
    """Every argument of the command, other than the ``outputs`` (dests), that names an
    existing file or folder: what the command reads."""
    found = []
    for dest, value in vars(args).items():
        if dest.startswith("_") or dest in outputs or dest in ("func", "command"):
            continue
        for v in value if isinstance(value, (list, tuple)) else [value]:
            if isinstance(v, (str, os.PathLike)) and os.fspath(v) and os.path.exists(v):
                found.append(Path(v))
    return found


def check_distinct(outputs, inputs) -> None:
    """PrtarError when an output is an input, two outputs are one file, or a ``"folder"``
    output (replaced whole) holds an input. ``outputs``: (option, path, kind) triples."""
    outputs = [(option, Path(path), kind) for option, path, kind in outputs]
    for option, out, kind in outputs:
        for given in inputs:
            if _same_file(out, Path(given)):
                raise PrtarError(f"{option} is also an input: write the output elsewhere", out)
            if kind == "folder" and out.resolve() in Path(given).resolve().parents:
                raise PrtarError(
                    f"{option}: this folder holds the input {given}, and the output replaces "
                    "the whole folder: give a folder of its own",
                    out,
                )
    for i, (option, out, _) in enumerate(outputs):
        for other, out2, _ in outputs[i + 1 :]:
            if _same_file(out, out2):
                raise PrtarError(f"{option} and {other} name the same file", out)


def check_outputs(args: argparse.Namespace) -> None:
    """:func:`check_output` for every output :func:`declare_outputs` named and that was
    given, then :func:`check_distinct` against the command's :func:`input_paths`, then
    whether each folder output may be replaced whole (``--force``)."""
    declared = getattr(args, "_outputs", {})
    force = bool(getattr(args, "force", False))
    given = []
    for dest, (kind, option) in declared.items():
        value = getattr(args, dest, None)
        if value:
            check_output(value, kind, option, force, check_replaceable=False)
            given.append((option, value, kind))
    if given:
        check_distinct(given, input_paths(args, declared))
    for option, value, kind in given:
        if kind == "folder":
            _check_replaceable(Path(value), option, force)
