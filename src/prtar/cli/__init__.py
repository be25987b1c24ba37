"""The ``prtar`` command line.

Each command is two modules of the same name: its parser in ``prtar.cli.options``, whose
``register(subparsers)`` adds the command's sub-parser (options, defaults, help), and its run
in this package, whose ``run(args)`` is called with the parsed arguments and returns an exit
code; :data:`COMMANDS` names them, so adding a command is adding the two files and its line
there. Commands parse options and call the library; they hold no math.

A command's run module imports the library at module level (about a second): it is loaded only
when that command runs (:func:`command_module`). Its parser imports neither numpy nor the
library (``prtar.cli._common``), and only the named command's parser is loaded
(:func:`options_module`): the command line's two lazy imports, so that ``prtar --help`` and
``prtar COMMAND --help`` stay fast. This module itself imports no numpy: :func:`main` sets
``OPENBLAS_NUM_THREADS`` before numpy loads.
"""

from __future__ import annotations

import argparse
import ctypes
import importlib
import os
import signal
import sys
import threading
import warnings

from prtar import __version__, fileio
from prtar.cli._parser import OneLineParser, check_outputs
from prtar.errors import PrtarError, PrtarWarning
from prtar.fileio import no_room

#: Every command: its name → (its modules' name: its run in this package, its parser in
#: ``prtar.cli.options``; its one-line help as its ``register`` gives it;
#: tests/cli/test_main.py checks that the two agree).
COMMANDS: dict[str, tuple[str, str]] = {
    "ar": ("ar", "draw the scene's object into a video at the marker, lit by the fisheye's light"),
    "board": ("board", "write a ChArUco calibration board or a marker (PNG or PDF) to print"),
    "calibrate": (
        "calibrate",
        "calibrate a camera from ChArUco board views (images, a folder or a video)",
    ),
    "demo": ("demo", "run the whole pipeline on the embedded sample data and write an HTML report"),
    "export": (
        "export",
        "write a static web page (three.js, WebGL2) showing an asset in its lights",
    ),
    "init-scene": ("init_scene", "write a commented scene file (TOML) template"),
    "inspect": (
        "inspect",
        "show what a precomputed asset holds, and one vertex's visibility/SSDF/PCA",
    ),
    "light": ("light", "build a light file from an HDR environment map or an upward fisheye image"),
    "live": (
        "live",
        "show the composite live from a camera in a window, with an fps/latency overlay",
    ),
    "precompute": (
        "precompute",
        "precompute a model's SSDF visibility (ray casting, SSDF, PCA) into an asset",
    ),
    "render": (
        "render",
        "render an asset lit by a light (optionally composited over a background)",
    ),
    "track": ("track", "print the marker pose per frame of a video or image"),
    "validate": (
        "validate",
        "compare prtar with a Mitsuba 3 path tracer and the SH / point-light baselines",
    ),
    "view": ("view", "look at an asset in a light interactively (orbit with the mouse, fps shown)"),
}


def command_module(name: str):
    """The run module of the command ``name`` (:data:`COMMANDS`), imported on first use: one
    of the command line's two lazy imports, so that a command loads the library only when it
    runs."""
    return importlib.import_module(f"{__name__}.{COMMANDS[name][0]}")


def options_module(name: str):
    """The parser module of the command ``name`` (``prtar.cli.options``), imported on first
    use: the other lazy import, so that only the command named gets its parser built."""
    return importlib.import_module(f"{__name__}.options.{COMMANDS[name][0]}")


def build_parser(argv: list[str] | None = None) -> argparse.ArgumentParser:
    """The ``prtar`` parser. ``argv``: the arguments it will parse, of which only the command
    they name gets its parser module loaded and its full sub-parser (the others: their name
    and help, all ``prtar --help`` shows); None loads every command's parser (and no run
    module)."""
    parser = OneLineParser(
        prog="prtar",
        description="Photorealistic AR: PRT with SSDF visibility and spherical Gaussian light.",
    )
    parser.add_argument("--version", action="version", version=f"prtar {__version__}")
    sub = parser.add_subparsers(dest="command", metavar="COMMAND")
    # the command is the first argument that is not an option (prtar's own take no value)
    named = next((a for a in argv if not a.startswith("-")), None) if argv is not None else None
    for name, (_, help) in COMMANDS.items():
        if argv is None or name == named:
            options_module(name).register(sub)
        else:
            sub.add_parser(name, help=help)
    return parser


class _Signals:
    """SIGINT and SIGTERM during a command: stop it, leave every earlier output as it was.

    The first signal marks the run cancelled (``prtar.fileio.request_cancel``: no pending
    result is renamed into place from then on) and raises ``KeyboardInterrupt``, so that
    ``finally`` blocks run (temporary files go, an ffmpeg child gets its stdin closed). A
    library may swallow that exception (trimesh's optional imports catch ``BaseException``,
    which made Ctrl-C do nothing while a command's imports ran): a watchdog raises it again every
    half second until the command is gone — an exception set on the main thread
    (``PyThreadState_SetAsyncExc``), not a simulated signal, so that one still pending when the
    command ends can be withdrawn. A second signal removes what is pending and exits at once.
    """

    def __init__(self):
        self.signum = None
        self._previous = {}
        self._watchdog = None
        self._closing = False

        self._main = threading.main_thread().ident
        self._stop = threading.Event()
        self._lock = threading.Lock()

    def __enter__(self):
        fileio.clear_cancel()
        # Raised inside a weakref or __del__ callback, the KeyboardInterrupt is "ignored" with
        # a traceback on stderr: keep it quiet (the watchdog raises it again in real code).
        self._unraisable = sys.unraisablehook

        def unraisable(info):
            if not (issubclass(info.exc_type, KeyboardInterrupt) and fileio.cancelled()):
                self._unraisable(info)

        sys.unraisablehook = unraisable
        if threading.current_thread() is threading.main_thread():
            for sig in (signal.SIGINT, signal.SIGTERM):
                self._previous[sig] = signal.signal(sig, self._handle)
        return self

    def _handle(self, signum, frame):
        fileio.request_cancel()
        if self._closing:  # the command is over; nothing left to stop
            return
        if self.signum is not None:  # the second signal: no more waiting
            fileio.remove_pending()
            os._exit(128 + signum)
        self.signum = signum
        self._watchdog = threading.Thread(target=self._repeat, daemon=True)
        self._watchdog.start()
        raise KeyboardInterrupt

    def _raise_in_main(self, exc) -> None:
        """Set (``exc``) or withdraw (None) an exception pending on the main thread."""
        ctypes.pythonapi.PyThreadState_SetAsyncExc(
            ctypes.c_ulong(self._main), None if exc is None else ctypes.py_object(exc)
        )

    def _repeat(self):
        while not self._stop.wait(0.5):
            with self._lock:
                if self._stop.is_set():
                    return
                self._raise_in_main(KeyboardInterrupt)

    def __exit__(self, *exc):
        # The watchdog's repeated KeyboardInterrupt can land anywhere in here, even before the
        # stop below is set; one landing there used to abort this method, leave the watchdog
        # running and kill the process at exit by SIGINT (exit −2 after a SIGTERM). Each step
        # is idempotent: start again until it has run through.
        while True:
            try:
                self._shut_down()
                return False
            except KeyboardInterrupt:
                continue

    def _shut_down(self) -> None:
        with self._lock:
            self._stop.set()
            self._closing = True
        try:
            if self._watchdog is not None:
                self._watchdog.join()  # a repeat set just before may be raised here: finally
        finally:
            if self._watchdog is not None:
                self._raise_in_main(None)  # a repeat not yet raised is withdrawn
            for sig, handler in self._previous.items():
                signal.signal(sig, handler)
            sys.unraisablehook = self._unraisable
            fileio.remove_pending()


def _quiet_stdout() -> None:
    """After a closed pipe (``prtar track … | head``), send what is left to /dev/null."""
    try:
        devnull = os.open(os.devnull, os.O_WRONLY)
        os.dup2(devnull, sys.stdout.fileno())
    except (OSError, ValueError):
        pass


def _interrupted(signum: int | None) -> str:
    """What a signal-ended run says: which outputs were renamed into place before it came
    (``prtar.fileio.written``; a signal can land just after the last rename), else none."""
    name = "terminated" if signum is not None and signum != 2 else "interrupted"
    done = fileio.written()
    if not done:
        return f"{name}; no output written"
    return f"{name}; written before the signal: {', '.join(map(str, done))}; nothing else"


def entry() -> None:
    """The ``prtar`` program (console script and ``python -m prtar``): :func:`main`, then exit.

    A run a signal ended exits at once with its code, after flushing: its pending outputs are
    already removed, and the interpreter's own shutdown would wait for worker threads still
    in their kernels (and could be ended by the signal's default action instead, which shows
    as a kill, not as exit 128 + N).
    """
    code = main()
    if code in (128 + 2, 128 + 15):  # SIGINT, SIGTERM
        for stream in (sys.stdout, sys.stderr):
            try:
                stream.flush()
            except (OSError, ValueError):
                pass
        os._exit(code)
    raise SystemExit(code)


def main(argv: list[str] | None = None) -> int:
    # A bad input is reported once, by prtar, on one line: keep OpenCV's and FFmpeg's own
    # warnings about the same file or camera off the terminal (set before cv2 loads).
    os.environ.setdefault("OPENCV_LOG_LEVEL", "ERROR")
    os.environ.setdefault("OPENCV_FFMPEG_LOGLEVEL", "-8")
    # OpenBLAS's worker threads make prtar's many small products (the SG fit, shading chunks)
    # much slower and gain nothing on its large ones (docs/benchmarks.md, "Figures behind
    # the code's constants"). One thread for the command line, unless the user says
    # otherwise; it takes effect only if numpy is not loaded yet, so a program importing
    # prtar as a library keeps its own setting.
    os.environ.setdefault("OPENBLAS_NUM_THREADS", "1")

    command = "prtar"

    def show(message, category, filename, lineno, file=None, line=None):
        if issubclass(category, PrtarWarning):
            print(f"{command}: warning: {message}", file=sys.stderr)
        else:
            previous_show(message, category, filename, lineno, file, line)

    previous_show = warnings.showwarning
    warnings.showwarning = show
    signals = _Signals()
    try:
        with signals:  # from the start: the import of a command's run module takes a second
            argv = sys.argv[1:] if argv is None else list(argv)
            parser = build_parser(argv)
            args = parser.parse_args(argv)
            if args.command is None:
                parser.print_help()
                return 2
            command = f"prtar {args.command}"
            check_outputs(args)
            code = int(command_module(args.command).run(args) or 0)

            fileio.check_cancelled()  # a swallowed Ctrl-C still ends the run as interrupted
            sys.stdout.flush()  # a closed pipe shows here, not in the interpreter's last flush
            return code
    except PrtarError as exc:
        print(f"{command}: error: {exc}", file=sys.stderr)
        return 2
    except KeyboardInterrupt:
        sig = signals.signum
        print(f"{command}: {_interrupted(sig)}", file=sys.stderr)
        return 128 + (sig or 2)
    except BrokenPipeError:
        _quiet_stdout()
        return 141
    except Exception as exc:
        if signals.signum is None:
            error = no_room(exc, getattr(exc, "filename", None))
            if error is None:
                raise  # a bug: the traceback is for the developers
            # a full disk outside prtar.fileio's writers (a cache, a scratch file)
            print(f"{command}: error: {error}", file=sys.stderr)
            return 2
        # Interrupted inside a library's import: trimesh keeps the KeyboardInterrupt as an
        # "ExceptionWrapper" module that then fails on use. The signal, not a bug, ended it.
        print(f"{command}: {_interrupted(signals.signum)}", file=sys.stderr)
        return 128 + signals.signum
    finally:
        warnings.showwarning = previous_show
