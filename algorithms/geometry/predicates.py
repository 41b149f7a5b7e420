"""Exact predicates (``is_*``) on points; each one decides, with no tolerance."""

from __future__ import annotations

from collections.abc import Sequence

from algorithms.geometry.constructive import convex_hull
from algorithms.geometry.measurement import cross, dist2, dot
from algorithms.geometry.point import Point

__all__ = [
    "is_120_vertex",
    "is_in_closed_hull",
    "is_between",
    "is_collinear",
    "is_equilateral",
    "isosceles_vertex",
]


def is_collinear(a: Point, b: Point, c: Point) -> bool:
    """True when the three points lie on one line (coincident points included)."""
    return not cross(a, b, c)


def is_between(p: Point, a: Point, b: Point) -> bool:
    """True when p lies strictly inside the segment a b (a != b)."""
    if cross(p, a, b):
        return False
    return dot(p, a, b) < 0  # type: ignore[operator]


def is_equilateral(a: Point, b: Point, c: Point) -> bool:
    """True for a non-degenerate triangle with three equal sides."""
    ab = dist2(a, b)
    return bool(ab) and ab == dist2(b, c) and ab == dist2(c, a)


def isosceles_vertex(a: Point, b: Point, c: Point) -> Point | None:
    """The vertex of an isosceles, non-equilateral, non-degenerate triangle, else None.

    The vertex is the common endpoint of the two equal sides (the paper's Figure 2).
    """
    if is_collinear(a, b, c):
        return None
    ab, bc, ca = dist2(a, b), dist2(b, c), dist2(c, a)
    if ab == bc and bc == ca:
        return None
    if ab == ca:
        return a
    if ab == bc:
        return b
    if bc == ca:
        return c
    return None


def is_120_vertex(v: Point, b1: Point, b2: Point) -> bool:
    """True when |v b1| = |v b2| and the angle b1 v b2 is exactly 120 degrees.

    For equal legs l and base c, the law of cosines gives c^2 = 2 l^2 (1 - cos A), so
    A = 120 degrees exactly when c^2 = 3 l^2.
    """
    leg = dist2(v, b1)
    return bool(leg) and leg == dist2(v, b2) and dist2(b1, b2) == 3 * leg


def is_in_closed_hull(p: Point, points: Sequence[Point]) -> bool:
    """True when p lies in the closed convex hull of ``points`` (boundary included).

    >>> from algorithms.geometry.point import point
    >>> is_in_closed_hull(point(1, 0), [point(0, 0), point(2, 0), point(0, 2)])
    True
    """
    hull = convex_hull(points)
    if len(hull) == 1:
        return p == hull[0]
    if len(hull) == 2:
        a, b = hull
        return not cross(a, b, p) and min(a, b) <= p <= max(a, b)
    return all(cross(hull[i], hull[(i + 1) % len(hull)], p) >= 0 for i in range(len(hull)))  # type: ignore[operator]
