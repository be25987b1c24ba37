"""Progress of long work, one mechanism for every command: a rich bar with percent and ETA
on a terminal, and off one (a log, a pipe, CI) one flushed line per finished step.

:func:`display` returns an object with the part of ``rich.progress.Progress``'s interface
the commands use (a context manager with ``add_task``, ``update``, ``advance``,
``remove_task``, ``stop``), so a command is written once for both.

A *step* off a terminal: each unit of a task whose total is at most :data:`MAX_LINES`
(validate's renders, a batch's models), else each tenth of the total (frames, rays); a task
without a total reports when it is removed. A line names the step that finished, the count
and percent, the time so far and the estimated time left:
``prtar validate: Mitsuba: mitsuba direct (256 spp) done, 1/7 (14 %), 12 s, ETA 74 s``.
"""

from __future__ import annotations

import contextlib
import sys
import time

from rich.console import Console
from rich.progress import (
    BarColumn,
    MofNCompleteColumn,
    Progress,
    TaskProgressColumn,
    TextColumn,
    TimeElapsedColumn,
    TimeRemainingColumn,
)

#: A task with at most this many units prints a line for each; a longer one a line per tenth.
MAX_LINES = 20


def display(command: str, enabled: bool = True, transient: bool = False, console=None):
    """The progress display of ``command`` (e.g. ``"prtar validate"``): a bar on stderr
    where stderr is a terminal, else lines on stdout.

    enabled : False shows nothing;  transient : the terminal bar leaves no trace when done
    console : a ``rich.console.Console`` to draw on, lines too (default: stderr's)
    """
    given = console is not None
    console = console or Console(stderr=True)
    if enabled and not console.is_terminal:
        # the lines go with the command's results (stdout), so that stderr keeps its one
        # line of a failure (and the warnings)
        return LineProgress(command, console.file if given else sys.stdout)
    return Progress(
        TextColumn("{task.description}"),
        BarColumn(),
        TaskProgressColumn(),
        MofNCompleteColumn(),
        TimeElapsedColumn(),
        TextColumn("ETA"),
        TimeRemainingColumn(),
        console=console,
        transient=transient,
        disable=not enabled,
    )


class _Task:
    def __init__(self, description: str, total: float | None):
        self.description, self.total = description, total
        self.completed = 0.0
        self.reported = 0  # steps already printed
        self.started = time.perf_counter()


class LineProgress:
    """``rich.progress.Progress``'s interface, printing one line per finished step to
    ``stream`` (flushed at once, so a log shows it while the work goes on)."""

    def __init__(self, command: str, stream=None):
        self.command = command
        self.stream = stream if stream is not None else sys.stderr
        self.tasks: dict[int, _Task] = {}
        self._next = 0

    def __enter__(self):
        return self

    def __exit__(self, *exc) -> None:
        self.stop()

    def start(self) -> None:
        pass

    def stop(self) -> None:
        pass

    def add_task(self, description: str, total: float | None = None, **_) -> int:
        task_id, self._next = self._next, self._next + 1
        self.tasks[task_id] = _Task(str(description), total)
        return task_id

    def advance(self, task_id: int, advance: float = 1) -> None:
        self.update(task_id, advance=advance)

    def update(
        self,
        task_id: int,
        *,
        total: float | None = None,
        completed: float | None = None,
        advance: float | None = None,
        description: str | None = None,
        **_,
    ) -> None:
        task = self.tasks[task_id]
        finished = task.description  # the step a count reached now belongs to
        if total is not None:
            task.total = total
        if completed is not None:
            task.completed = float(completed)
        if advance is not None:
            task.completed += float(advance)
        self._report(task, finished)
        if description is not None:
            task.description = str(description)

    def remove_task(self, task_id: int) -> None:
        task = self.tasks.pop(task_id)
        if task.total is None and task.reported == 0:
            self._line(task, task.description, f"done, {_seconds(task)}")

    def _steps(self, task: _Task) -> int:
        """Steps completed: units for a short task, tenths for a long one."""
        if not task.total or task.total <= 0:
            return 0
        if task.total <= MAX_LINES:
            return int(min(task.completed, task.total))
        return int(10 * min(task.completed, task.total) // task.total)

    def _report(self, task: _Task, finished: str) -> None:
        steps = self._steps(task)
        if steps <= task.reported:
            return
        task.reported = steps
        done, total = task.completed, task.total
        elapsed = time.perf_counter() - task.started
        left = elapsed / done * (total - done) if done > 0 else float("nan")
        count = f"{done:.0f}/{total:.0f}" if total <= MAX_LINES else f"{done:,.0f}/{total:,.0f}"
        eta = f", ETA {left:.0f} s" if done < total else ""
        text = f"{count} ({100 * done / total:.0f} %), {elapsed:.0f} s{eta}"
        self._line(task, finished, ("done, " if total <= MAX_LINES else "") + text)

    def _line(self, task: _Task, description: str, text: str) -> None:
        label = f"{description} " if description else ""
        if description and not text.startswith("done"):
            label = f"{description}: "
        print(f"{self.command}: {label}{text}", file=self.stream, flush=True)


def _seconds(task: _Task) -> str:
    return f"{time.perf_counter() - task.started:.0f} s"


@contextlib.contextmanager
def status(command: str, description: str, console=None):
    """One step without a count (``rich``'s spinner on a terminal): off a terminal, a line
    when it finishes, ``prtar light: building the light done, 2 s``."""
    console = console or Console(stderr=True)
    if console.is_terminal:
        with console.status(f"{description}…"):
            yield
        return
    bar = LineProgress(command, sys.stdout)
    task = bar.add_task(description)
    yield
    bar.remove_task(task)
