"""Robograms with bugs only the whole adversary reaches: a start shape with a Pythagorean
coincidence, and a robot's mirrored frame (``--algorithm tests.quality.adversary_robograms:NAME``).

Each goes to the centroid of what it sees, itself included: three FSYNC robots that see
each other all compute the same point and gather in one round.
"""

from __future__ import annotations

from collections.abc import Sequence
from itertools import combinations
from typing import Any

from algorithms import Point
from algorithms.geometry import centroid, cross


def _d2(p: Point, q: Point) -> Any:
    return (p.x - q.x) ** 2 + (p.y - q.y) ** 2


def is_345(a: Point, b: Point, c: Point) -> bool:
    """The squared sides are 9 : 16 : 25: a 3-4-5 right triangle, in any frame."""
    s = sorted((_d2(a, b), _d2(b, c), _d2(a, c)))
    return bool(s[0]) and 25 * s[0] == 9 * s[2] and 25 * s[1] == 16 * s[2]


def freezes_on_345(own: Point, others: Sequence[Point], variant: str | None = None) -> tuple[Point, ...]:
    """Wrong on purpose: it stays where it is when it and two of the robots it sees form a
    3-4-5 triangle (robots on one never move again); otherwise the centroid."""
    if any(is_345(own, a, b) for a, b in combinations(others, 2)):
        return (own,)
    return (centroid(own, *others),)


def freezes_on_left_handed_345(own: Point, others: Sequence[Point], variant: str | None = None) -> tuple[Point, ...]:
    """Wrong on purpose, in one handedness only: it stays where it is when it and the two
    robots it sees form a 3-4-5 triangle and the turn from the nearer of them to the farther
    is clockwise in its own frame; otherwise the centroid.

    In any one frame the three robots of a scalene triangle see it with the handednesses
    (+, -, +) (the robot between the shortest and the longest side sees the other), so under
    the global axes one or two of them stay, the others go to the centroid, and the robots
    gather a round later; only a mirrored frame for some robot lets all three stay for ever."""
    if len(others) == 2 and is_345(own, *others):
        a, b = others
        near, far = (a, b) if _d2(own, a) < _d2(own, b) else (b, a)
        if cross(own, near, far) < 0:
            return (own,)
    return (centroid(own, *others),)
