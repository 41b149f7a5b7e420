"""Robograms that break the robogram contract in ways a reversed list or a repeated call
does not show (``--algorithm tests.contract_robograms:NAME``)."""

from __future__ import annotations

from collections.abc import Sequence

from algorithms import Point
from algorithms.geometry import centroid


def middle_of_three(own: Point, others: Sequence[Point], variant: str | None = None) -> tuple[Point, ...]:
    """Wrong on purpose: of three robots seen it goes to the second listed, which reversing
    the list keeps in place."""
    if len(others) == 3:
        return (others[1],)
    return (centroid(own, *others),)


_history: list[Point] = []


def remembers(own: Point, others: Sequence[Point], variant: str | None = None) -> tuple[Point, ...]:
    """Wrong on purpose: it stays where it stood on some earlier call, else goes to the
    centroid; asked the same observation twice in a row, it answers alike."""
    seen_before = own in _history[:-1]
    if not _history or _history[-1] != own:
        _history.append(own)
    return (own,) if seen_before else (centroid(own, *others),)


def to_the_centroid(own: Point, others: Sequence[Point], variant: str | None = None) -> tuple[Point, ...]:
    """Keeps the contract: the centroid of what it sees, itself included."""
    return (centroid(own, *others),)


#: Set in a test's own process only: a fresh interpreter imports the module with it False.
TIRED = False


def tired(own: Point, others: Sequence[Point], variant: str | None = None) -> tuple[Point, ...]:
    """Wrong on purpose, and only in a process that sets ``TIRED``: there it stays put,
    anywhere else it goes to the centroid (so two robots gather in one FSYNC round)."""
    return (own,) if TIRED else (centroid(own, *others),)


def stays(own: Point, others: Sequence[Point], variant: str | None = None) -> tuple[Point, ...]:
    """Never moves, in every process alike."""
    return (own,)
