"""Seeded generators of exact initial configurations, biased to the degenerate cases
that break geometric algorithms (lattice points of Q(sqrt3), equilateral, isosceles and
120-degree triangles, centroids, collinear and co-located robots).

Coordinates lie in Q(sqrt3) unless ``constants`` are given (exact numbers such as
``sqrt(2)``): then free points also take coordinates a + b*c for rationals a, b and a
constant c, so a search starts in the field those constants generate too."""

from __future__ import annotations

import random
from collections.abc import Sequence
from fractions import Fraction

from algorithms.field import SQRT3, QSqrt3, exact
from algorithms.geometry import Point, Similarity
from verify.model.semantics import Configuration

__all__ = ["SHAPES", "configuration", "lattice_point"]


def lattice_point(i: int, j: int) -> Point:
    """i*(1, 0) + j*(1/2, sqrt3/2): the triangular lattice."""
    return Point(exact(i) + exact(j) / 2, SQRT3 * j / 2)


def _rat(rng: random.Random, span: int = 20, den: int = 4) -> QSqrt3:
    return exact(Fraction(rng.randint(-span * den, span * den), rng.randint(1, den)))


def _in_field(rng: random.Random, constants: Sequence[object]) -> QSqrt3:
    """A rational, or half the time a + b*c for a constant c (b nonzero)."""
    if rng.random() < 0.5:
        return _rat(rng)
    b = exact(Fraction(rng.choice((-1, 1)) * rng.randint(1, 8), rng.randint(1, 4)))
    return _rat(rng) + b * rng.choice(constants)  # type: ignore[no-any-return]


def _shape(name: str, n: int, rng: random.Random, constants: Sequence[object] = ()) -> list[Point]:
    def free() -> Point:
        if constants:
            return Point(_in_field(rng, constants), _in_field(rng, constants))
        return Point(_rat(rng), _rat(rng))

    if name == "random":
        return [free() for _ in range(n)]
    if name == "lattice":
        return [lattice_point(rng.randint(-5, 5), rng.randint(-5, 5)) for _ in range(n)]
    if name == "collinear":
        return [Point(_in_field(rng, constants) if constants else _rat(rng), exact(0)) for _ in range(n)]
    if name == "equilateral+centre":
        base = [lattice_point(0, 0), lattice_point(2, 0), lattice_point(0, 2), Point(exact(1), SQRT3 / 3)]
    elif name == "isosceles":
        base = [Point(exact(0), abs(_rat(rng)) + 1), Point(exact(-1), exact(0)), Point(exact(1), exact(0))]
    elif name == "120-degree":
        base = [Point(exact(0), exact(1)), Point(-SQRT3, exact(0)), Point(SQRT3, exact(0))]
    elif name == "co-located":
        p = free()
        base = [p, p] + [free() for _ in range(max(0, n - 2))]
    elif name == "levels":  # robots on a few horizontal lines, for the Go-line rules
        ys = [exact(rng.randint(0, 6)) for _ in range(3)]
        base = [Point(exact(rng.randint(-8, 8)), rng.choice(ys)) for _ in range(n)]
    else:
        raise KeyError(name)
    while len(base) < n:
        base.append(free() if rng.random() < 0.5 else rng.choice(base))
    return base[:n]


SHAPES = (
    "random",
    "lattice",
    "collinear",
    "equilateral+centre",
    "isosceles",
    "120-degree",
    "co-located",
    "levels",
)


def configuration(
    rng: random.Random,
    n: int,
    shapes: tuple[str, ...] = SHAPES,
    frame: bool = True,
    constants: Sequence[object] = (),
) -> Configuration:
    """A configuration of n robots: a random shape, placed by a random exact similarity;
    free points with coordinates in the field of ``constants`` too, if any are given
    (without them, the same configurations as ever for a seed)."""
    pts = _shape(rng.choice(shapes), n, rng, constants)
    if frame:
        r = Similarity.rotation(rng.randrange(12))
        s = exact(Fraction(rng.randint(1, 4), rng.randint(1, 4)))
        sim = Similarity(r.ma * s, r.mb * s, rng.random() < 0.5, _rat(rng, 5), _rat(rng, 5))
        pts = [sim.apply(p) for p in pts]
    rng.shuffle(pts)
    return tuple(pts)
