"""Progress reports for long runs: a rich bar on a terminal, plain lines otherwise."""

from __future__ import annotations

from collections.abc import Callable, Iterator
from contextlib import contextmanager
from typing import Any, TextIO

__all__ = ["progress"]

Report = Callable[[str, int, int], None]


@contextmanager
def progress(stream: TextIO, enabled: bool = True) -> Iterator[Report]:
    """A callback ``report(task, done, total)``: a rich bar when ``stream`` is a terminal,
    else a plain line at each quarter of every task (nothing at all when not ``enabled``)."""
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
                if task not in bars:
                    bars[task] = bar.add_task(task, total=total)
                bar.update(bars[task], completed=done, total=total)

            yield report
        return
    shown: dict[str, int] = {}

    def plain(task: str, done: int, total: int) -> None:
        quarter = 4 * done // max(total, 1)
        if shown.get(task, -1) < quarter:
            shown[task] = quarter
            print(f"{task}: {done}/{total}", file=stream, flush=True)

    yield plain
