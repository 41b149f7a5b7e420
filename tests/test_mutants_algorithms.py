"""Both robograms at the edges the case tables leave out: unknown variants, the float
screening mode of Algorithm 2 against its exact mode, and the number kinds."""

from __future__ import annotations

import math

import pytest

from algorithms import gather42, golines
from algorithms.field import SQRT3, exact
from algorithms.geometry import Point, point
from algorithms.numbers import EXACT, FLOAT

R3 = math.sqrt(3)


def fpoint(x: float, y: float) -> Point:
    return Point(x, y)  # type: ignore[arg-type]


def close(ps, qs) -> bool:
    if len(ps) != len(qs):
        return False
    return all(
        math.isclose(p.x, x, abs_tol=1e-12) and math.isclose(p.y, y, abs_tol=1e-12)
        for p, (x, y) in zip(ps, qs, strict=True)
    )


def test_number_kinds():
    assert EXACT.is_exact and not FLOAT.is_exact
    assert EXACT.sqrt3 == SQRT3 and EXACT.inv_sqrt3 * SQRT3 == 1
    assert FLOAT.sqrt3 == R3 and math.isclose(FLOAT.inv_sqrt3 * R3, 1.0)


def test_unknown_variants_are_refused():
    with pytest.raises(KeyError):
        gather42.destinations(point(0, 0), (point(1, 0),), "prose")
    with pytest.raises(KeyError):
        golines.destinations(point(0, 0), (point(1, 0),), "pseudo")
    with pytest.raises(KeyError):
        golines.float_destinations(fpoint(0.0, 0.0), (fpoint(1.0, 0.0),), "literal")
    assert gather42.destinations(point(0, 0), (point(4, 2),), "pseudocode") == (point(2, 1),)
    assert gather42.destinations(point(0, 0), (point(4, 2),)) == (point(2, 1),)


@pytest.mark.parametrize(
    "own, others, variant, expected",
    [
        # B(2.2.a): both Go-lines meet the top line between its corners: two choices
        ((0.0, 0.0), [(-3.0, 3.0), (3.0, 3.0)], None, [(-R3, 3.0), (R3, 3.0)]),
        # B(2.1) outside the Go-lines: the pseudocode's perpendicular, the prose's intersection
        ((0.0, 0.0), [(5.0, 3.0)], "pseudocode", [(5.0, 5 * R3)]),
        ((0.0, 0.0), [(5.0, 3.0)], "prose", [(R3, 3.0)]),
        # B(1.2)(ii): external on the top line: the apex of the equilateral triangle
        ((0.0, 0.0), [(2.0, 0.0)], None, [(1.0, R3)]),
        # straight up the vertical axis
        ((1.0, 1.0), [(1.0, 4.0)], "intended-prose", [(1.0, 4.0)]),
    ],
)
def test_float_screening_follows_the_exact_robogram(own, others, variant, expected):
    got = golines.float_destinations(fpoint(*own), tuple(fpoint(*q) for q in others), variant)
    assert close(got, expected)
    exact_got = golines.destinations(point(*map(int, own)), tuple(point(*map(int, q)) for q in others), variant)
    assert close([fpoint(float(p.x), float(p.y)) for p in exact_got], expected)


def test_the_exact_mode_is_the_default():
    # B(2.2.c): corners inside the Go-lines, equally near: both perpendicular feet
    own, others = point(0, 0), (point(-1, 3), point(1, 3))
    expected = (Point(exact(-1), SQRT3), Point(exact(1), SQRT3))
    assert golines.destinations(own, others) == golines.destinations(own, others, None, EXACT) == expected


# -- every case of the tables, moved away from the origin ---------------------------------
SHIFTS = [(exact(10), exact(-4)), (exact(-7) / 2, exact(5) / 3 + SQRT3)]


def shifted(p: Point, t) -> Point:
    return Point(p.x + t[0], p.y + t[1])


@pytest.mark.parametrize("t", SHIFTS)
def test_golines_cases_hold_wherever_the_robot_stands(t):
    from tests.test_golines import CASES

    for _case, own, others, pseudo, prose in CASES:
        moved = tuple(shifted(q, t) for q in others)
        assert golines.destinations(shifted(own, t), moved) == tuple(sorted(shifted(d, t) for d in pseudo))
        assert golines.destinations(shifted(own, t), moved, "prose") == tuple(sorted(shifted(d, t) for d in prose))


@pytest.mark.parametrize("t", SHIFTS)
def test_gather42_cases_hold_wherever_the_robot_stands(t):
    from tests.test_gather42 import CASES

    for _case, own, others, expected in CASES:
        moved = tuple(shifted(q, t) for q in others)
        assert gather42.compute_destination(shifted(own, t), moved) == shifted(expected, t)


# -- corners of the top line exactly on a Go-line ---------------------------------------
# A robot at the origin below the line y = 3: the Go-lines meet it at x = -sqrt3 and sqrt3.
LEFT, RIGHT = Point(-SQRT3, exact(3)), Point(SQRT3, exact(3))


@pytest.mark.parametrize(
    "tops, pseudo, prose",
    [
        # a corner on the left Go-line, the other beyond the right one: both meet L1 between
        ([-SQRT3, exact(5)], [LEFT, RIGHT], [LEFT, RIGHT]),
        ([exact(-5), SQRT3], [LEFT, RIGHT], [LEFT, RIGHT]),
        # a corner on a Go-line, the other outside on the same side: only that Go-line meets
        # L1 between them, and the corner on it is not outside the Go-lines
        ([exact(-5), -SQRT3], [LEFT], [LEFT]),
        ([SQRT3, exact(5)], [RIGHT], [RIGHT]),
        # only the left Go-line between the corners (the mirror of B(2.2.b))
        ([exact(-5), exact(0)], [LEFT], [LEFT]),
        ([exact(-5), exact(-4), exact(1)], [LEFT], [LEFT]),
    ],
)
def test_corners_on_the_go_lines(tops, pseudo, prose):
    own = point(0, 0)
    others = tuple(Point(x, exact(3)) for x in tops)
    assert golines.destinations(own, others, "pseudocode") == tuple(pseudo)
    assert golines.destinations(own, others, "prose") == tuple(prose)
    for variant in ("intended-pseudocode", "intended-prose"):
        assert golines.destinations(own, others, variant) == tuple(prose)
