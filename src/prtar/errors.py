"""The one error type users see.

A :class:`PrtarError` is bad input or a missing resource, not a bug: the CLI prints its
message on one line and exits non-zero, with no traceback. Bugs stay ordinary exceptions.
A :class:`PrtarWarning` is input that prtar accepted after repairing it (say, clamped
compression ringing): :func:`warn` issues it, and the CLI prints it on one line.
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
    """Input accepted after a repair the user should know of: one line, like an error."""


def warn(problem: str, path: str | os.PathLike | None = None) -> None:
    """Issue a :class:`PrtarWarning` reading ``<file>: <problem>`` (the caller's caller)."""
    message = f"{os.fspath(path)}: {problem}" if path is not None else problem
    warnings.warn(message, PrtarWarning, stacklevel=3)
