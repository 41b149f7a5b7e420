"""Two small robograms to check with ``verify check generic/... --algorithm``.

A robogram takes what a robot sees, in its own frame (its position ``own`` and the
distinct other positions ``others``), and returns the tuple of destinations it may take
(one, for a deterministic rule), in the same frame. Use exact numbers only.
"""

from __future__ import annotations

from collections.abc import Sequence

from algorithms import Point
from algorithms.geometry import centroid, dist2, midpoint


def robogram(own: Point, others: Sequence[Point], variant: str | None = None) -> tuple[Point, ...]:
    """Go to the centroid of everything seen (the robot's own position included)."""
    return (centroid(own, *others),)


def overshoot(own: Point, others: Sequence[Point], variant: str | None = None) -> tuple[Point, ...]:
    """A deliberately wrong rule: jump past the midpoint of the nearest point seen (the
    lowest, then leftmost, of the nearest: a function of what is seen, not of its order)."""
    if not others:
        return (own,)
    nearest = min(others, key=lambda p: (dist2(own, p), p.y, p.x))
    m = midpoint(own, nearest)
    return (Point(3 * m.x - 2 * own.x, 3 * m.y - 2 * own.y),)
