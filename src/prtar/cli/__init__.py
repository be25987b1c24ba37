"""The ``prtar`` command line.

Each command lives in its own module in this package and defines
``register(subparsers)``, which adds a sub-parser and sets ``func`` (called with the parsed
arguments, returning an exit code). Modules are discovered, so adding a command is adding a
file. Commands parse options and call the library; they hold no math.
"""

from __future__ import annotations

import argparse
import importlib
import os
import pkgutil
import sys

from prtar import __version__
from prtar.errors import PrtarError


def build_parser() -> argparse.ArgumentParser:
    parser = argparse.ArgumentParser(
        prog="prtar",
        description="Photorealistic AR: PRT with SSDF visibility and spherical Gaussian light.",
    )
    parser.add_argument("--version", action="version", version=f"prtar {__version__}")
    sub = parser.add_subparsers(dest="command", metavar="COMMAND")
    for info in sorted(pkgutil.iter_modules(__path__), key=lambda m: m.name):
        if info.name.startswith("_"):
            continue
        module = importlib.import_module(f"{__name__}.{info.name}")
        module.register(sub)
    return parser


def _warnings_on_one_line(command: str | None) -> None:
    """Show prtar's own warnings as ``prtar CMD: warning: …`` (no source line, no category)."""
    import warnings

    from prtar.errors import PrtarWarning

    def show(message, category, filename, lineno, file=None, line=None):
        if issubclass(category, PrtarWarning):
            print(f"prtar {command}: warning: {message}", file=file or sys.stderr)
        else:
            default(message, category, filename, lineno, file, line)

    default = warnings.showwarning
    warnings.showwarning = show
    warnings.simplefilter("always", PrtarWarning)


def main(argv: list[str] | None = None) -> int:
    # A bad input is reported once, by prtar, on one line: keep OpenCV's and FFmpeg's own
    # warnings about the same file or camera off the terminal (set before cv2 loads).
    os.environ.setdefault("OPENCV_LOG_LEVEL", "ERROR")
    os.environ.setdefault("OPENCV_FFMPEG_LOGLEVEL", "-8")
    parser = build_parser()
    args = parser.parse_args(argv)
    _warnings_on_one_line(args.command)
    if not getattr(args, "func", None):
        parser.print_help()
        return 2
    try:
        return int(args.func(args) or 0)
    except PrtarError as exc:
        print(f"prtar {args.command}: error: {exc}", file=sys.stderr)
        return 2
    except KeyboardInterrupt:
        print("prtar: interrupted", file=sys.stderr)
        return 130
