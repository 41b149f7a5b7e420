"""Exact measurements: squared distances, orientation, span, longest side.

Lengths are compared through their squares, which stay in Q(sqrt3); no square root of
an arbitrary number is ever taken.
"""

from __future__ import annotations

from collections.abc import Sequence
from typing import Any

from algorithms.geometry.point import Point

__all__ = ["cross", "diameter2", "dist2", "dot", "longest_side", "orientation"]


def dist2(p: Point, q: Point) -> Any:
    """Squared Euclidean distance |p - q|^2."""
    dx = p.x - q.x
    dy = p.y - q.y
    return dx * dx + dy * dy


def cross(o: Point, p: Point, q: Point) -> Any:
    """The cross product (p - o) x (q - o): twice the signed area of triangle o p q."""
    return (p.x - o.x) * (q.y - o.y) - (p.y - o.y) * (q.x - o.x)


def dot(o: Point, p: Point, q: Point) -> Any:
    """The dot product (p - o) . (q - o)."""
    return (p.x - o.x) * (q.x - o.x) + (p.y - o.y) * (q.y - o.y)


def orientation(o: Point, p: Point, q: Point) -> int:
    """1 if o, p, q turn counter-clockwise, -1 if clockwise, 0 if collinear."""
    c = cross(o, p, q)
    return (c > 0) - (c < 0)


def diameter2(points: Sequence[Point]) -> Any:
    """Square of the paper's span G: the largest distance between two of the points.

    The diameter of a convex hull is attained at two of its vertices, so the maximum
    over pairs of the points is the span of their hull. Zero for fewer than two points.
    """
    best: Any = 0
    for i, p in enumerate(points):
        for q in points[i + 1 :]:
            d = dist2(p, q)
            if d > best:  # type: ignore[operator]
                best = d
    return best


def longest_side(a: Point, b: Point, c: Point) -> tuple[Point, Point] | None:
    """Endpoints of the strictly longest side of triangle a b c, or None on a tie."""
    ab, bc, ca = dist2(a, b), dist2(b, c), dist2(c, a)
    if ab > bc and ab > ca:  # type: ignore[operator]
        return (a, b)
    if bc > ab and bc > ca:  # type: ignore[operator]
        return (b, c)
    if ca > ab and ca > bc:  # type: ignore[operator]
        return (c, a)
    return None
