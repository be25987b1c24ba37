"""The one error type users see.

A :class:`PrtarError` is bad input or a missing resource, not a bug: the CLI prints its
message on one line and exits non-zero, with no traceback. Bugs stay ordinary exceptions.
"""

from __future__ import annotations

import os
import warnings


class PrtarError(Exception):
    """Bad input, reported as one line: ``<file>: <problem>`` when a file is involved."""

    def __init__(self, problem: str, path: str | os.PathLike | None = None):
        self.problem = problem
        self.path = None if path is None else os.fspath(path)
        super().__init__(f"{self.path}: {problem}" if self.path else problem)


class PrtarWarning(UserWarning):
    """Input that works but deserves a look (a poor calibration, a truncated video): the CLI
    prints it as one line, ``prtar COMMAND: warning: …``."""


def warn(problem: str, path: str | os.PathLike | None = None) -> None:
    """Issue a :class:`PrtarWarning` reading ``<file>: <problem>`` (at the caller's caller)."""
    message = f"{os.fspath(path)}: {problem}" if path is not None else problem
    warnings.warn(message, PrtarWarning, stacklevel=3)
