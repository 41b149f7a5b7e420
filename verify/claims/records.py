"""What the claims read from an executed trace: each completed cycle, and the violations.

Also the shapes Algorithm 2's claims measure (horizontal width, extremal lines, T).
"""

from __future__ import annotations

from collections.abc import Callable, Sequence
from dataclasses import dataclass

from algorithms.field import SQRT3, QSqrt3
from algorithms.geometry import Point
from verify.model.asynchrony import End, Look
from verify.model.execution import Run
from verify.model.loops import LoopCheck
from verify.model.trace import Trace

__all__ = [
    "Checker",
    "MoveRecord",
    "Violation",
    "extremal_apex",
    "extremal_lines",
    "horizontal_width",
    "move_records",
    "on_extremal_lines",
    "top_line",
]


@dataclass(frozen=True, slots=True)
class Violation:
    """Where a claim fails in a trace: a step (round or event index) and what happened."""

    claim: str
    step: int | None
    detail: str
    #: In a lasso's infinite execution, (pass, offset) of the step in the repeated cycle
    #: (pass 1 is the recorded one: verify/model/lasso.py); None in the prefix or without a loop.
    cycle: tuple[int, int] | None = None

    def to_json(self) -> dict[str, object]:
        out: dict[str, object] = {"claim": self.claim, "step": self.step, "detail": self.detail}
        if self.cycle is not None:
            out["cycle"] = {"pass": self.cycle[0], "offset": self.cycle[1]}
        return out


@dataclass(frozen=True, slots=True)
class MoveRecord:
    """One completed Look-Compute-Move cycle of one robot."""

    robot: int
    step: int  # the step (round) or the event index of its End, counted from 1
    start: Point
    seen: tuple[Point, ...]  # the other positions it observed (global coordinates)
    dest: Point
    end: Point


def move_records(trace: Trace, run: Run) -> list[MoveRecord]:
    """Every completed cycle of the run, with what the robot saw and where it went."""
    out: list[MoveRecord] = []
    if trace.events is None:
        for k, step in enumerate(trace.steps):
            config = run.positions[k]
            for m in step.moves:
                start, end = config[m.robot], run.positions[k + 1][m.robot]
                if m.stop == 1:
                    dest = end
                else:  # the move stopped at m.stop of its way: end = start + stop * (dest - start)
                    dest = Point(start.x + (end.x - start.x) / m.stop, start.y + (end.y - start.y) / m.stop)
                seen = tuple(config[j] for j in m.view)
                out.append(MoveRecord(m.robot, k + 1, start, seen, dest, end))
        return out
    assert run.cycles is not None
    looked: dict[int, tuple[Point, tuple[Point, ...]]] = {}
    for x, e in enumerate(trace.events):
        if isinstance(e, Look):
            config = run.positions[x]
            looked[e.robot] = (config[e.robot], tuple(config[j] for j in e.view))
        elif isinstance(e, End):
            start, seen = looked.pop(e.robot)
            cycle = run.cycles[x][e.robot]
            assert cycle is not None
            out.append(MoveRecord(e.robot, x + 1, start, seen, cycle.dest, run.positions[x + 1][e.robot]))
    return out


def horizontal_width(config: Sequence[Point]) -> QSqrt3:
    """The largest difference of two robots' x coordinates."""
    xs = [p.x for p in config]
    return max(xs) - min(xs)


def extremal_lines(config: Sequence[Point]) -> tuple[QSqrt3, QSqrt3]:
    """The extremal lines of a configuration: y - sqrt3 x <= c1 and y + sqrt3 x <= c2."""
    return max(p.y - SQRT3 * p.x for p in config), max(p.y + SQRT3 * p.x for p in config)


def extremal_apex(c1: QSqrt3, c2: QSqrt3) -> Point:
    """T, where the extremal lines y - sqrt3 x = c1 and y + sqrt3 x = c2 meet."""
    return Point((c2 - c1) / (2 * SQRT3), (c1 + c2) / 2)


def on_extremal_lines(p: Point, lines: tuple[QSqrt3, QSqrt3]) -> frozenset[int]:
    """Which of the extremal lines (1: y - sqrt3 x = c1, 2: y + sqrt3 x = c2) pass through p."""
    c1, c2 = lines
    return frozenset(n for n, on in ((1, p.y - SQRT3 * p.x == c1), (2, p.y + SQRT3 * p.x == c2)) if on)


def top_line(config: Sequence[Point]) -> tuple[QSqrt3, QSqrt3, QSqrt3]:
    """The topmost line L1 of a configuration: its height Y_max and the abscissae of its
    extremal points (its leftmost and rightmost positions), d = their difference."""
    y_max = max(p.y for p in config)
    xs = [p.x for p in config if p.y == y_max]
    return y_max, min(xs), max(xs)


#: A claim's checker: the trace, its run, its completed cycles and its loop (if valid) ->
#: where the claim fails.
Checker = Callable[[Trace, Run, list[MoveRecord], LoopCheck | None], list[Violation]]
