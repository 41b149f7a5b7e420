"""Exact number kernel, plane geometry, and the paper's gathering algorithms.

This package is pure: it knows nothing of schedulers, adversaries, search or files.
"""

from algorithms.algebraic import Algebraic, sqrt
from algorithms.errors import ExactnessError, FieldError, GeometryError, NumberFormatError, ToolkitError
from algorithms.field import SQRT3, QSqrt3, exact, format_number, parse_number
from algorithms.geometry import Point, Similarity, point
from algorithms.registry import ALGORITHMS, AlgorithmSpec, get_algorithm

__all__ = [
    "ALGORITHMS",
    "Algebraic",
    "SQRT3",
    "AlgorithmSpec",
    "ExactnessError",
    "FieldError",
    "GeometryError",
    "NumberFormatError",
    "Point",
    "QSqrt3",
    "Similarity",
    "ToolkitError",
    "exact",
    "format_number",
    "get_algorithm",
    "parse_number",
    "point",
    "sqrt",
]
