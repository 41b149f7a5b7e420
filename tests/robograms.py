"""Small robograms the tests plug in with ``--algorithm tests.robograms:NAME``."""

from __future__ import annotations

from collections.abc import Sequence

from algorithms import Point


def stay(own: Point, others: Sequence[Point], variant: str | None = None) -> tuple[Point, ...]:
    """Never move: robots that start apart stay apart for ever."""
    return (own,)


def to_the_other(own: Point, others: Sequence[Point], variant: str | None = None) -> tuple[Point, ...]:
    """Jump onto the robot seen: two FSYNC robots swap places for ever (a textbook failure)."""
    return (others[0],) if others else (own,)


def to_the_midpoint(own: Point, others: Sequence[Point], variant: str | None = None) -> tuple[Point, ...]:
    """Go halfway to the robot seen: under SSYNC the adversary activates one robot at a
    time, the distance halves, and the two never meet (the impossibility of rendezvous)."""
    if not others:
        return (own,)
    q = others[0]
    return (Point((own.x + q.x) / 2, (own.y + q.y) / 2),)


def first_seen(own: Point, others: Sequence[Point], variant: str | None = None) -> tuple[Point, ...]:
    """Wrong on purpose: halfway to the first robot in the list, which depends on its order."""
    return to_the_midpoint(own, others[:1]) if others else (own,)


_calls = [0]


def counting(own: Point, others: Sequence[Point], variant: str | None = None) -> tuple[Point, ...]:
    """Wrong on purpose: it keeps state (every other call it stays)."""
    _calls[0] += 1
    return (own,) if _calls[0] % 2 else to_the_midpoint(own, others)


def _d2(p: Point, q: Point):  # type: ignore[no-untyped-def]
    return (p.x - q.x) ** 2 + (p.y - q.y) ** 2


def away_when_isosceles(own: Point, others: Sequence[Point], variant: str | None = None) -> tuple[Point, ...]:
    """Wrong on purpose, in one measure-zero case: a robot equidistant from the two robots it
    sees steps away from them (past its own position, by its distance to their midpoint), so
    the span grows; otherwise it goes to the centroid of what it sees."""
    if len(others) == 2 and _d2(own, others[0]) == _d2(own, others[1]):
        mx, my = (others[0].x + others[1].x) / 2, (others[0].y + others[1].y) / 2
        return (Point(own.x + (own.x - mx), own.y + (own.y - my)),)
    n = len(others) + 1
    return (Point((own.x + sum(p.x for p in others)) / n, (own.y + sum(p.y for p in others)) / n),)
