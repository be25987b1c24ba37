"""``prtar.progress``: off a terminal, one flushed line per finished step."""

import io
import re

from rich.console import Console

from prtar import progress


def test_off_a_terminal_each_unit_of_a_short_task_is_a_line():
    stream = io.StringIO()
    with progress.display("prtar x", console=Console(file=stream)) as bar:
        assert isinstance(bar, progress.LineProgress)
        task = bar.add_task("first", total=None)
        for k, name in enumerate(["second", "third", "fourth"]):
            bar.update(task, completed=k + 1, total=4, description=name)
        bar.update(task, completed=4)
    lines = stream.getvalue().splitlines()
    # each line names the step that finished
    assert [line.split(" done")[0] for line in lines] == [
        "prtar x: first",
        "prtar x: second",
        "prtar x: third",
        "prtar x: fourth",
    ]
    assert "1/4 (25 %)" in lines[0] and "ETA" in lines[0] and "ETA" not in lines[3]


def test_a_long_task_reports_each_tenth_and_a_task_without_total_its_end():
    stream = io.StringIO()
    bar = progress.LineProgress("prtar y", stream)
    task = bar.add_task("frames", total=1000)
    for _ in range(1000):
        bar.advance(task)
    percents = [int(m) for m in re.findall(r"\((\d+) %\)", stream.getvalue())]
    assert percents == list(range(10, 101, 10))
    stream.truncate(0)
    stream.seek(0)
    other = bar.add_task("loading", total=None)
    bar.advance(other, 5)
    assert stream.getvalue() == ""
    bar.remove_task(other)
    assert re.fullmatch(r"prtar y: loading done, \d+ s\n", stream.getvalue())


def test_on_a_terminal_it_is_rich_and_disabled_it_says_nothing():
    from rich.progress import Progress

    stream = io.StringIO()
    terminal = Console(file=stream, force_terminal=True)
    assert isinstance(progress.display("prtar z", console=terminal), Progress)
    quiet = progress.display("prtar z", enabled=False, console=Console(file=stream))
    with quiet as bar:
        bar.update(bar.add_task("a", total=2), completed=2)
    assert stream.getvalue() == ""
