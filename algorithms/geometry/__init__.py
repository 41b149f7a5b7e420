"""Exact plane geometry over Q(sqrt3), or any real number field (coordinates that are
:class:`~algorithms.algebraic.Algebraic` values): points, measurements, predicates,
constructions. Every function uses only field operations and exact comparisons."""

from algorithms.geometry.constructive import centroid, convex_hull, midpoint
from algorithms.geometry.measurement import (
    cross,
    diameter2,
    dist2,
    dot,
    longest_side,
    orientation,
)
from algorithms.geometry.point import Point, format_point, parse_point, point
from algorithms.geometry.predicates import (
    is_120_vertex,
    is_between,
    is_collinear,
    is_equilateral,
    is_in_closed_hull,
    isosceles_vertex,
)
from algorithms.geometry.similarity import Similarity

__all__ = [
    "Point",
    "Similarity",
    "centroid",
    "convex_hull",
    "cross",
    "diameter2",
    "dist2",
    "dot",
    "format_point",
    "is_120_vertex",
    "is_in_closed_hull",
    "is_between",
    "is_collinear",
    "is_equilateral",
    "isosceles_vertex",
    "longest_side",
    "midpoint",
    "orientation",
    "parse_point",
    "point",
]
