"""Points of the plane with exact coordinates: in Q(sqrt3), or in another real number field."""

from __future__ import annotations

from typing import NamedTuple

from algorithms.errors import NumberFormatError
from algorithms.field import QSqrt3, exact, format_number, parse_number

__all__ = ["Point", "format_point", "parse_point", "point"]


class Point(NamedTuple):
    """A point (x, y). Built by :func:`point` from exact values.

    The geometry functions only use +, -, *, / by an int and comparisons, so the same
    code also runs over floats in the explicitly float modes (plots, screening); exact
    code paths build points with :func:`point`, which rejects floats. A coordinate is a
    QSqrt3 or, outside Q(sqrt3), an :class:`~algorithms.algebraic.Algebraic` value (the
    annotation names the common case; code that needs the parts of a QSqrt3 checks the type).
    """

    x: QSqrt3
    y: QSqrt3

    def __str__(self) -> str:
        return f"({format_number(self.x)}, {format_number(self.y)})"


def point(x: object, y: object) -> Point:
    """An exact point; ints, Fractions, QSqrt3 and Algebraic values are accepted, floats
    rejected (an Algebraic coordinate is kept as it is).

    >>> point(1, 0)
    Point(x=QSqrt3('1'), y=QSqrt3('0'))
    """
    return Point(exact(x), exact(y))


def parse_point(pair: object) -> Point:
    """A point from its file form, a list of two number strings ``["1/2", "sqrt(3)"]``."""
    if not isinstance(pair, (list, tuple)) or len(pair) != 2:
        raise NumberFormatError(f"a point must be a pair [x, y] of number strings, got {pair!r:.60}")
    return Point(parse_number(pair[0]), parse_number(pair[1]))


def format_point(p: Point) -> list[str]:
    """The file form of a point: two canonical number strings."""
    return [format_number(p.x), format_number(p.y)]
