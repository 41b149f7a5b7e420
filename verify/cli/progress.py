"""Progress reports for long runs: a rich bar on a terminal, plain lines otherwise."""

from __future__ import annotations

import os
from collections.abc import Callable, Iterator
from contextlib import contextmanager
from typing import Any, TextIO

__all__ = ["colour_on", "progress", "wanted"]

Report = Callable[[str, int, int], None]


@contextmanager
def progress(stream: TextIO, enabled: bool = True, single: bool = False) -> Iterator[Report]:
    """A callback ``report(task, done, total)``: a rich bar when ``stream`` is a terminal,
    else a plain line at each quarter of every task (nothing at all when not ``enabled``).

    ``single``: one bar for the whole run, whose label is the task in progress (plain lines:
    one per new task)."""
    if not enabled:
        yield lambda task, done, total: None
        return
    if stream.isatty():
        from rich.console import Console
        from rich.progress import BarColumn, MofNCompleteColumn, Progress, TextColumn, TimeElapsedColumn

        bars: dict[str, Any] = {}
        with Progress(
            TextColumn("{task.description}"),
            BarColumn(),
            MofNCompleteColumn(),
            TimeElapsedColumn(),
            console=Console(file=stream),
        ) as bar:

            def report(task: str, done: int, total: int) -> None:
                key = "" if single else task
                if key not in bars:
                    bars[key] = bar.add_task(task, total=total)
                bar.update(bars[key], completed=done, total=total, description=task)

            yield report
        return
    shown: dict[str, int] = {}

    def plain(task: str, done: int, total: int) -> None:
        if single:
            if task not in shown:
                shown[task] = done
                print(f"{task} ({done}/{total})", file=stream, flush=True)
            return
        quarter = 4 * done // max(total, 1)
        if shown.get(task, -1) < quarter:
            shown[task] = quarter
            print(f"{task}: {done}/{total}", file=stream, flush=True)

    yield plain


def wanted(args: object, stream: TextIO) -> bool:
    """Whether to show progress on ``stream``: on a terminal unless -q; elsewhere only with -v."""
    if getattr(args, "quiet", False):
        return False
    return bool(getattr(args, "verbose", False)) or stream.isatty()


def colour_on(stream: TextIO) -> bool:
    """Colour on a terminal only, and never when NO_COLOR is set (https://no-color.org)."""
    return stream.isatty() and not os.environ.get("NO_COLOR") and os.environ.get("TERM") != "dumb"
