"""Exact constructions: midpoint, centroid, convex hull."""

from __future__ import annotations

from collections.abc import Iterable

from algorithms.geometry.measurement import cross
from algorithms.geometry.point import Point

__all__ = ["centroid", "convex_hull", "midpoint"]


def midpoint(p: Point, q: Point) -> Point:
    """The midpoint of segment p q."""
    return Point((p.x + q.x) / 2, (p.y + q.y) / 2)


def centroid(*points: Point) -> Point:
    """The centroid (mean) of one or more points."""
    n = len(points)
    if not n:
        raise ValueError("centroid of no points")
    sx = points[0].x
    sy = points[0].y
    for p in points[1:]:
        sx = sx + p.x
        sy = sy + p.y
    return Point(sx / n, sy / n)


def convex_hull(points: Iterable[Point]) -> tuple[Point, ...]:
    """Vertices of the convex hull, counter-clockwise, without collinear boundary points.

    Andrew's monotone chain with exact orientation tests. One point gives itself; a
    collinear set gives its two extreme points.
    """
    pts = sorted(set(points))
    if len(pts) <= 2:
        return tuple(pts)

    def half(seq: list[Point]) -> list[Point]:
        chain: list[Point] = []
        for p in seq:
            while len(chain) >= 2 and cross(chain[-2], chain[-1], p) <= 0:  # type: ignore[operator]
                chain.pop()
            chain.append(p)
        return chain

    lower = half(pts)
    upper = half(pts[::-1])
    return tuple(lower[:-1] + upper[:-1])
