"""Helpers shared by CLI commands (not a command: the leading underscore hides it)."""

from __future__ import annotations

import argparse


def add_command(
    sub, name: str, help: str, description: str | None = None
) -> argparse.ArgumentParser:
    """Add a sub-parser whose help shows every option's default."""
    return sub.add_parser(
        name,
        help=help,
        description=description or help,
        formatter_class=argparse.ArgumentDefaultsHelpFormatter,
    )
