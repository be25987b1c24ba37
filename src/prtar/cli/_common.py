"""Helpers shared by CLI commands' parsers and runs (not a command: the leading underscore
hides it): argparse additions, the option parsers and the input checks.

It imports neither numpy nor the library, so that a command's parser
(``prtar.cli.options``) builds without them: ``prtar COMMAND --help`` stays fast. The
loaders of the library's files and objects are :mod:`prtar.cli._load`'s.
"""

from __future__ import annotations

import argparse
import math
import os
import sys
import warnings
from pathlib import Path

from prtar.cli._parser import OUTPUT_SUFFIXES
from prtar.errors import PrtarError, PrtarWarning

# The library's figures that the options' defaults and help quote, copied here because their
# modules load numpy and the renderers (tests/cli/test_main.py holds each equal to the
# library's).
#: ``prtar.render.indirect.DEFAULT_BOUNCES``.
DEFAULT_BOUNCES = 2
#: ``prtar.render.settings.REFINE_THRESHOLD``.
REFINE_THRESHOLD = 0.5
#: ``prtar.render.tone.OPERATORS`` and ``DEFAULT_OPERATOR``.
TONE_OPERATORS = ("neutral", "agx", "clip", "reinhard")
DEFAULT_TONE = "neutral"
#: ``prtar.ar.compose.AR_TONEMAP``: the AR composite's (``prtar ar``, ``prtar live``).
AR_TONE = "clip"
#: ``prtar.render.settings.PRESETS``: a preset's name → its SSDF component budget and its
#: multisamples (``shading.max_components``, ``sampling.samples``), for the presets the
#: options' help names.
PRESET_FIGURES = {
    "still": (None, 4),
    "cpu-camera-rate": (32, 4),
    "cpu-interactive": (24, 0),
}


class DefaultsHelpFormatter(argparse.ArgumentDefaultsHelpFormatter):
    """Shows "(default: X)" once, and not on flags (``store_true``/``store_false``) or where
    there is no default or the help already says it."""

    def _get_help_string(self, action):
        text = action.help or ""
        if (
            "default" in text.lower()
            or action.default in (None, argparse.SUPPRESS, [], ())
            or isinstance(action, (argparse._StoreTrueAction, argparse._StoreFalseAction))
        ):
            return text
        return super()._get_help_string(action)


def add_command(
    sub, name: str, help: str, description: str | None = None
) -> argparse.ArgumentParser:
    """Add a sub-parser whose help shows every option's default."""
    return sub.add_parser(
        name,
        help=help,
        description=description or help,
        formatter_class=DefaultsHelpFormatter,
    )


def declare_outputs(p: argparse.ArgumentParser, **kinds: str) -> None:
    """Name the parser's outputs, so that :func:`check_outputs` checks them before the
    command does any work.

    Parameters
    ----------
    p : argparse.ArgumentParser
        The command's parser, its output arguments already added.
    **kinds : str
        Each output's ``dest`` → its kind, a key of :data:`OUTPUT_SUFFIXES`.
    """
    for kind in kinds.values():
        if kind not in OUTPUT_SUFFIXES:
            raise ValueError(f"unknown output kind {kind!r}")
    labels = {}
    for action in p._actions:
        if action.dest in kinds:
            labels[action.dest] = (
                action.option_strings[0]
                if action.option_strings
                else (action.metavar or action.dest).upper()
            )
    p.set_defaults(_outputs={dest: (kind, labels[dest]) for dest, kind in kinds.items()})


#: ``--force`` of a command whose outputs are files, which are always replaced: accepted, so
#: that every command that writes takes it, and changes nothing.
FORCE_FILES = "replace existing outputs (an output file is replaced with or without it)"
#: ``--force`` of the commands that write a folder whole (``export``, ``validate``, ``demo``).
FORCE_FOLDER = (
    "replace the output folder even if it holds files prtar did not write (they are deleted)"
)


def add_force(p: argparse.ArgumentParser, help: str = FORCE_FOLDER) -> None:
    """``--force``, of every command that writes an output: replace what is there (a folder
    prtar did not write, a batch's current outputs, an existing scene file; an output file
    is replaced anyway: :data:`FORCE_FILES`)."""
    p.add_argument("--force", action="store_true", help=help)


def add_quiet(p: argparse.ArgumentParser, help: str = "no progress display") -> None:
    """``--quiet``, of every command that shows progress: no progress bar or lines (the
    results, warnings and errors still print)."""
    p.add_argument("--quiet", action="store_true", help=help)


#: What a deprecated spelling's warning says will happen to it.
DEPRECATED_UNTIL = "the old name goes in the next release"


class _DeprecatedAlias(argparse.Action):
    """An old spelling of an option: warns (one line on stderr naming the new option), then
    does what the new option does with the same values, or stores ``value`` (a flag that
    stood for ``NEW VALUE``)."""

    def __init__(self, option_strings, dest, target=None, value=None, **kwargs):
        super().__init__(option_strings, dest, **kwargs)
        self.target, self.value = target, value

    def __call__(self, parser, namespace, values, option_string=None):
        new = self.target.option_strings[-1]
        use = new if self.value is None else f"{new} {self.value}"
        sys.stderr.write(
            f"{parser.prog}: warning: {option_string} is deprecated, use {use} "
            f"({DEPRECATED_UNTIL})\n"
        )
        if self.value is None:
            self.target(parser, namespace, values, new)
        else:
            setattr(namespace, self.dest, self.value)


def add_option(p, *names: str, deprecated=(), **kwargs) -> argparse.Action:
    """``p.add_argument(*names, **kwargs)``, and each old spelling in ``deprecated`` kept for
    one release: it works as before, warns on stderr naming the new option, and is hidden
    from ``--help`` (the new option's help names it).

    Parameters
    ----------
    p : argparse.ArgumentParser or argument group
        Where the option goes.
    *names : str
        The option's strings, as ``add_argument`` takes them.
    deprecated : sequence of str or (str, str)
        Old option strings, each taking what the new one takes; or ``(OLD, VALUE)``: a flag
        that stands for ``NEW VALUE`` (``calibrate --fisheye`` = ``--lens-model fisheye``).
    **kwargs
        ``add_argument``'s keywords for the new option.

    Returns
    -------
    argparse.Action
        The new option's action.
    """
    olds = [(d, None) if isinstance(d, str) else tuple(d) for d in deprecated]
    if olds and kwargs.get("help") not in (None, argparse.SUPPRESS):
        named = ", ".join(o if v is None else f"{o} (= {names[-1]} {v})" for o, v in olds)
        kwargs["help"] = f"{kwargs['help']} (deprecated name: {named})"
    action = p.add_argument(*names, **kwargs)
    for old, value in olds:
        p.add_argument(
            old,
            action=_DeprecatedAlias,
            dest=action.dest,
            target=action,
            value=value,
            nargs=0 if value is not None else action.nargs,
            type=None if value is not None else action.type,
            choices=None if value is not None else action.choices,
            metavar=action.metavar,
            default=argparse.SUPPRESS,
            help=argparse.SUPPRESS,
        )
    return action


def check_input(path: str | os.PathLike, what: str = "file", option: str | None = None) -> Path:
    """PrtarError unless ``path`` is an existing file: "no such WHAT" or "a folder, not a WHAT"."""
    path = Path(path)
    where = f"{option}: " if option else ""
    if path.is_dir():
        raise PrtarError(f"{where}this is a folder, not a {what}", path)
    if not path.is_file():
        raise PrtarError(f"{where}no such {what}", path)
    return path


def finite(
    value: float,
    option: str,
    low: float | None = None,
    high: float | None = None,
    low_open: bool = True,
) -> float:
    """``value`` if it is a finite number in (low, high], else PrtarError naming ``option``."""
    v = float(value)
    bad = not math.isfinite(v)
    if low is not None:
        bad = bad or (v <= low if low_open else v < low)
    if high is not None:
        bad = bad or v > high
    if bad:
        lo = "" if low is None else (f"> {low:g}" if low_open else f"≥ {low:g}")
        hi = "" if high is None else f"≤ {high:g}"
        span = " and ".join(t for t in (lo, hi) if t)
        raise PrtarError(
            f"{option} must be a finite number{' ' + span if span else ''}, got {value}"
        )
    return v


def auto_or_number(text, option: str, expected: str) -> float | None:
    """An option that takes ``auto`` or a number: None for auto, else the number (its range
    is the caller's to check); PrtarError ``OPTION must be auto or EXPECTED`` otherwise."""
    if str(text).strip().lower() == "auto":
        return None
    try:
        return float(text)
    except ValueError:
        raise PrtarError(f"{option} must be auto or {expected}, got {text!r}") from None


def add_floor_albedo(p: argparse.ArgumentParser, auto: str = "a black floor") -> None:
    """``--floor-albedo A|R,G,B|auto`` and ``--bounces N``: the real floor's albedo, which
    turns global illumination on (``prtar.render.indirect``), and the bounces gathered.

    Parameters
    ----------
    p : argparse.ArgumentParser
        The command's parser.
    auto : str
        What ``auto`` (the default) means for this command, in words.
    """
    p.add_argument(
        "--floor-albedo",
        default="auto",
        metavar="A|R,G,B|auto",
        help="albedo of the floor the object stands on, 0–1 (one value or R,G,B): global "
        "illumination, the floor's and the object's bounce light (docs/method.md, 'Global "
        f"illumination'); 0: the direct light alone; auto (default): {auto}",
    )
    p.add_argument(
        "--bounces",
        type=int,
        default=DEFAULT_BOUNCES,
        metavar="N",
        help="bounces of indirect light gathered with a floor albedo (0: the direct light "
        f"alone; default {DEFAULT_BOUNCES})",
    )


def floor_albedo(text: str | None, auto=None):
    """``--floor-albedo``'s value: None, a float or an RGB triple, each in [0, 1]; ``auto``
    (the option's default) gives ``auto``."""
    if text is None or str(text).strip().lower() == "auto":
        return auto
    parts = [t for t in str(text).split(",") if t.strip()]
    try:
        values = [float(t) for t in parts]
    except ValueError:
        raise PrtarError(
            f"--floor-albedo must be auto, A or R,G,B in [0, 1], got {text!r}"
        ) from None
    if len(values) not in (1, 3) or not all(math.isfinite(v) and 0 <= v <= 1 for v in values):
        raise PrtarError(f"--floor-albedo must be auto, A or R,G,B in [0, 1], got {text!r}")
    return values[0] if len(values) == 1 else tuple(values)


def gi_words(albedo, count: int) -> str:
    """What a run's global illumination was, in words: the floor albedo (a number, an RGB
    triple or None) and the bounces gathered."""
    values = (
        []
        if albedo is None
        else [float(v) for v in (albedo if hasattr(albedo, "__len__") else [albedo])]
    )
    if count <= 0 or not any(v > 0 for v in values):
        return "direct light only"
    shown = ",".join(f"{v:.3g}" for v in values)
    return f"global illumination (floor albedo {shown}, {count} bounces)"


def bounces(value: int) -> int:
    """``--bounces``' value, checked: 0..64."""
    if not 0 <= int(value) <= 64:
        raise PrtarError(f"--bounces must be in 0..64, got {value}")
    return int(value)


def add_asset_and_light(p: argparse.ArgumentParser) -> None:
    """The ``ASSET`` positional and ``--light LIGHT`` (``prtar render``, ``prtar view``)."""
    p.add_argument("asset", metavar="ASSET", help="asset file (prtar precompute)")
    p.add_argument(
        "--light",
        required=True,
        metavar="LIGHT",
        help="light file (prtar light), or an equirectangular HDR/EXR map to light from",
    )


def add_component_budget(
    p: argparse.ArgumentParser, preset: str = "cpu-camera-rate", what: str = ""
) -> None:
    """``--max-components``: the SSDF component budget on a CPU rasteriser, by default the
    ``preset``'s (a name in ``settings.PRESETS``: ``cpu-camera-rate``, the AR commands'
    ``camera_rate``; ``prtar view`` passes ``cpu-interactive``); all components on a GPU."""
    p.add_argument(
        "--max-components",
        type=int,
        default=None,
        help=f"draw only the first K SSDF PCA components{what} (default: "
        f"{PRESET_FIGURES[preset][0]} on a CPU rasteriser such as llvmpipe, the "
        f"{preset} preset; all on a GPU)",
    )


def add_material(p: argparse.ArgumentParser, help: str) -> None:
    """``--material SPEC`` (``prtar.materials.from_spec``; default: the asset's own)."""
    p.add_argument("--material", metavar="SPEC", default=None, help=help)


def add_size(p: argparse.ArgumentParser, default: str, what: str = "image") -> None:
    """``--size WxH``, read with :func:`parse_size`."""
    p.add_argument("--size", default=default, metavar="WxH", help=f"{what} size in pixels")


def parse_size(text: str) -> tuple[int, int]:
    """``--size WxH``'s value: ``"640x480"`` → ``(640, 480)``.

    Parameters
    ----------
    text : str
        ``WxH`` in pixels.

    Returns
    -------
    (int, int)
        Width and height; PrtarError unless both are positive and w × h ≤ 8192².
    """
    try:
        w, h = (int(v) for v in text.lower().split("x"))
    except ValueError:
        raise PrtarError(f"--size must be WxH, e.g. 640x480, got {text!r}") from None
    if w < 1 or h < 1 or w * h > 8192 * 8192:
        raise PrtarError(f"--size must be positive and at most 8192×8192, got {text!r}")
    return w, h


def check_exposure(stops: float, option: str = "--exposure") -> float:
    """Exposure in stops: finite and within ±64 (2^64 already saturates any image)."""
    v = finite(stops, option)
    if abs(v) > 64:
        raise PrtarError(f"{option} must be within ±64 stops, got {stops}")
    return v


def check_fov(degrees: float, option: str = "--fov") -> float:
    """A pinhole camera's vertical field of view: degrees in (0, 180)."""
    v = finite(degrees, option, 0.0)
    if not v < 180:
        raise PrtarError(f"{option} must be in (0, 180) degrees, got {degrees}")
    return v


def warn_if_truncated(source, frames_read: int) -> None:
    """Warn (one line) when a video decoded fewer frames than its header promised."""
    promised = len(source)
    if getattr(source, "_cap", None) is not None and promised and frames_read < promised:
        warnings.warn(
            f"{source.name}: the video says {promised} frames but only {frames_read} could be "
            "decoded (truncated or damaged file?)",
            PrtarWarning,
            stacklevel=2,
        )
