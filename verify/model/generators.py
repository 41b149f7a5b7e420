"""Seeded generators of exact initial configurations, biased to the degenerate cases
that break geometric algorithms (lattice points of Q(sqrt3), equilateral, isosceles,
120-degree, 30-60-90 and Pythagorean right triangles, rectangles, centroids, collinear
and co-located robots).

Coordinates lie in Q(sqrt3) unless ``constants`` are given (exact numbers such as
``sqrt(2)``): then free points also take coordinates a + b*c for rationals a, b and a
constant c, so a search starts in the field those constants generate too."""

from __future__ import annotations

import itertools
import random
from collections.abc import Sequence
from fractions import Fraction

from algorithms.field import SQRT3, QSqrt3, exact
from algorithms.geometry import Point, Similarity, cross, dist2, is_equilateral, isosceles_vertex
from verify.model.semantics import Configuration

__all__ = [
    "LONGEST_SHAPES",
    "PYTHAGOREAN",
    "SHAPES",
    "configuration",
    "inside_isosceles",
    "lattice_point",
    "longest_lines",
    "longest_sides",
    "shrink_within",
]


def lattice_point(i: int, j: int) -> Point:
    """i*(1, 0) + j*(1/2, sqrt3/2): the triangular lattice."""
    return Point(exact(i) + exact(j) / 2, SQRT3 * j / 2)


def longest_lines(config: Sequence[Point]) -> set[frozenset[Point]]:
    """The longest sides (all of them, when tied) of the triangles of three of the points:
    the case split of Lemma 6's proof."""
    found: set[frozenset[Point]] = set()
    for tri in itertools.combinations(config, 3):
        sides = [(tri[0], tri[1]), (tri[1], tri[2]), (tri[0], tri[2])]
        top = max(dist2(*side) for side in sides)
        found.update(frozenset(side) for side in sides if dist2(*side) == top)
    return found


def longest_sides(config: Sequence[Point]) -> int:
    """How many distinct segments are a longest side of one of the triangles."""
    return len(longest_lines(config))


def inside_isosceles(config: Sequence[Point]) -> bool:
    """Lemma 6's third case: one robot strictly inside the triangle of the other three, an
    isosceles or equilateral one."""
    for i, p in enumerate(config):
        a, b, c = (q for j, q in enumerate(config) if j != i)
        if not (isosceles_vertex(a, b, c) is not None or is_equilateral(a, b, c)):
            continue
        sides = [cross(a, b, p), cross(b, c, p), cross(c, a, p)]
        if all(s > 0 for s in sides) or all(s < 0 for s in sides):
            return True
    return False


#: Four distinct points with exactly this many longest sides and no robot inside an isosceles
#: or equilateral triangle of the others (the first two cases of Lemma 6's proof).
LONGEST_SHAPES = {"three-longest": 3, "four-longest": 4}
#: The points they are drawn from: the triangular lattice and the square grid near the origin.
_NEAR = tuple(
    dict.fromkeys(
        [lattice_point(i, j) for i in range(-2, 3) for j in range(-2, 3)]
        + [Point(exact(i), exact(j)) for i in range(-2, 3) for j in range(-2, 3)]
    )
)


def _with_longest_sides(rng: random.Random, lines: int) -> list[Point]:
    """Four distinct points with exactly ``lines`` longest sides, drawn until they have."""
    while True:  # about one draw in five has three longest sides, one in thirty four
        pts = rng.sample(_NEAR, 4)
        if longest_sides(pts) == lines and not inside_isosceles(pts):
            return pts


def shrink_within(config: Sequence[Point], delta: QSqrt3) -> tuple[Point, ...]:
    """The configuration scaled about its first robot by a power of 1/2 (times 1/20) until
    every distance between robots is at most delta (Lemma 6's premise)."""
    d2 = max(((a.x - b.x) ** 2 + (a.y - b.y) ** 2 for a in config for b in config), default=exact(0))
    if not d2:
        return tuple(config)
    k = exact(Fraction(1, 20))
    while k * k * d2 > delta * delta:
        k = k / 2
    o = config[0]
    return tuple(Point(o.x + k * (p.x - o.x), o.y + k * (p.y - o.y)) for p in config)


def _rat(rng: random.Random, span: int = 20, den: int = 4) -> QSqrt3:
    return exact(Fraction(rng.randint(-span * den, span * den), rng.randint(1, den)))


def _in_field(rng: random.Random, constants: Sequence[object]) -> QSqrt3:
    """A rational, or half the time a + b*c for a constant c (b nonzero)."""
    if rng.random() < 0.5:
        return _rat(rng)
    b = exact(Fraction(rng.choice((-1, 1)) * rng.randint(1, 8), rng.randint(1, 4)))
    return _rat(rng) + b * rng.choice(constants)  # type: ignore[no-any-return]


#: Pythagorean triples the "pythagorean" shape draws its right triangle from (3-4-5 half the time).
PYTHAGOREAN = ((3, 4, 5), (3, 4, 5), (5, 12, 13), (8, 15, 17))


def _right_triangle(rng: random.Random, a: QSqrt3, b: QSqrt3) -> list[Point]:
    """A right triangle with legs a and b (right angle at the origin), scaled by a random
    rational, and a fourth point that makes it a rectangle (every three of whose corners
    are such a triangle) half the time, or, for legs 1 and sqrt3, the mirror image of the
    apex (the triangle's double, an equilateral triangle) a quarter of the time."""
    k = exact(Fraction(rng.randint(1, 12), rng.randint(1, 4)))
    base = [Point(exact(0), exact(0)), Point(a * k, exact(0)), Point(exact(0), b * k)]
    r = rng.random()
    if r < 0.5:
        base.append(Point(a * k, b * k))
    elif r < 0.75 and a == SQRT3 and b == 1:
        base.append(Point(exact(0), -k))
    return base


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
    elif name == "pythagorean":  # a 3-4-5 (or 5-12-13, 8-15-17) right triangle, maybe a rectangle
        a, b, _ = rng.choice(PYTHAGOREAN)
        base = _right_triangle(rng, exact(a), exact(b))
    elif name == "30-60-90":  # legs 1 and sqrt3, hypotenuse 2; maybe a rectangle, or doubled
        base = _right_triangle(rng, SQRT3, exact(1))
    elif name == "co-located":
        p = free()
        base = [p, p] + [free() for _ in range(max(0, n - 2))]
    elif name in LONGEST_SHAPES:
        base = _with_longest_sides(rng, LONGEST_SHAPES[name])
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
    "pythagorean",
    "30-60-90",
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
