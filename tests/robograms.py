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
