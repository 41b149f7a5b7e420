"""Progress reports for long runs: a rich bar on a terminal, plain lines otherwise.

The bar lives on stderr. A result printed while it runs goes through ``Progress.say``, which
takes the bar off the screen, writes the line and puts the bar back below it, so that a
result line never shares a terminal line with the bar, and no bar is left in the scrollback
(the bar is transient: it is gone when the run ends)."""

from __future__ import annotations

import os
from collections.abc import Iterator
from contextlib import contextmanager
from typing import Any, TextIO

__all__ = ["Progress", "colour_on", "progress", "wanted"]


class Progress:
    """``report(task, done, total)`` moves the bar (or prints a plain line at each quarter of
    every task, or nothing when not enabled); ``report.say(text, file)`` prints a line of
    output while the bar runs.

    ``single``: one bar for the whole run, whose label is the task in progress (plain lines:
    one per new task)."""

    def __init__(self, stream: TextIO, enabled: bool, single: bool, bar: Any = None) -> None:
        self.stream = stream
        self.enabled = enabled
        self.single = single
        self.bar = bar  # a rich Progress, on a terminal only
        self._tasks: dict[str, Any] = {}
        self._shown: dict[str, int] = {}

    def __call__(self, task: str, done: int, total: int) -> None:
        if not self.enabled:
            return
        if self.bar is not None:
            key = "" if self.single else task
            if key not in self._tasks:
                self._tasks[key] = self.bar.add_task(task, total=total)
            self.bar.update(self._tasks[key], completed=done, total=total, description=task)
            return
        if self.single:
            if task not in self._shown:
                self._shown[task] = done
                print(f"{task} ({done}/{total})", file=self.stream, flush=True)
            return
        quarter = 4 * done // max(total, 1)
        if self._shown.get(task, -1) < quarter:
            self._shown[task] = quarter
            print(f"{task}: {done}/{total}", file=self.stream, flush=True)

    def say(self, text: str, file: TextIO) -> None:
        """Print ``text`` (a line of output) on ``file``, the bar cleared first and drawn
        again below it."""
        if self.bar is None:
            print(text, file=file, flush=True)
            return
        self.bar.stop()  # transient: erases the bar
        try:
            self.stream.flush()
            print(text, file=file, flush=True)
        finally:
            self.bar.start()


@contextmanager
def progress(stream: TextIO, enabled: bool = True, single: bool = False) -> Iterator[Progress]:
    """A ``Progress`` on ``stream``: a rich bar when ``stream`` is a terminal, else plain lines
    (nothing at all when not ``enabled``)."""
    if not enabled or not stream.isatty():
        yield Progress(stream, enabled, single)
        return
    from rich.console import Console
    from rich.progress import BarColumn, MofNCompleteColumn, TextColumn, TimeElapsedColumn
    from rich.progress import Progress as Bar

    with Bar(
        TextColumn("{task.description}"),
        BarColumn(),
        MofNCompleteColumn(),
        TimeElapsedColumn(),
        console=Console(file=stream),
        transient=True,
        redirect_stdout=False,  # the results go to stdout, never moved to the bar's stream
    ) as bar:
        yield Progress(stream, enabled, single, bar)


def wanted(args: object, stream: TextIO) -> bool:
    """Whether to show progress on ``stream``: on a terminal unless -q; elsewhere only with -v."""
    if getattr(args, "quiet", False):
        return False
    return bool(getattr(args, "verbose", False)) or stream.isatty()


def colour_on(stream: TextIO) -> bool:
    """Colour on a terminal only, and never when NO_COLOR is set (https://no-color.org)."""
    return stream.isatty() and not os.environ.get("NO_COLOR") and os.environ.get("TERM") != "dumb"
