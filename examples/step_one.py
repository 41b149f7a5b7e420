"""A robogram whose destinations leave Q(sqrt3): step a distance 1 toward the nearest robot.

``robogram`` moves the robot a distance 1 along the segment to the nearest robot it sees
(the lowest, then leftmost, of the nearest ones, so that the answer does not depend on the
order in which the robots are listed), or onto that robot when it is closer than 1. The
unit step divides by a distance, an exact square root (:func:`algorithms.sqrt`):
from robots at (0, 0) and (1, 1), at distance sqrt(2), the first step goes to
(sqrt(2)/2, sqrt(2)/2), a point of Q(sqrt(2)).
"""

from __future__ import annotations

from collections.abc import Sequence

from algorithms import Point, sqrt
from algorithms.geometry import dist2


def robogram(own: Point, others: Sequence[Point], variant: str | None = None) -> tuple[Point, ...]:
    """Step 1 toward the nearest robot seen, or onto it when it is closer than 1; stay
    when seeing none."""
    if not others:
        return (own,)
    nearest = min(others, key=lambda p: (dist2(own, p), p.y, p.x))
    d2 = dist2(own, nearest)
    if d2 <= 1:
        return (nearest,)
    step = 1 / sqrt(d2)
    return (Point(own.x + (nearest.x - own.x) * step, own.y + (nearest.y - own.y) * step),)
