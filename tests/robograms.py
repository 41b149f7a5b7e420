"""Small robograms the tests plug in with ``--algorithm tests.robograms:NAME``."""

from __future__ import annotations

from collections.abc import Sequence

from algorithms import Point


def stay(own: Point, others: Sequence[Point], variant: str | None = None) -> tuple[Point, ...]:
    """Never move: robots that start apart stay apart for ever."""
    return (own,)
