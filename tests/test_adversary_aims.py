"""The random adversary's aimed choices: views on one line through the robot, and stops
at coincidences (verify/model/adversary.py, verify/model/views.py)."""

from __future__ import annotations

import random
from fractions import Fraction

from hypothesis import given
from hypothesis import strategies as st

from algorithms.field import exact
from algorithms.geometry import Point
from verify.model.adversary import coincidence_stops
from verify.model.model import Model
from verify.model.views import aligned_view, check_view

Y_AXIS = Model("async", 5, (1, 3), False, exact(Fraction(1, 10)), "y-axis")
NONE = Model("fsync", 5, (1, 3), False, exact(Fraction(1, 10)), "none")


def P(x: object, y: object) -> Point:
    return Point(exact(x), exact(y))


def _collinear(a: Point, b: Point, c: Point) -> bool:
    return (b.x - a.x) * (c.y - a.y) == (b.y - a.y) * (c.x - a.x)


def test_the_stops_of_a_worked_example():
    start, dest = P(0, 0), P(4, 4)
    others = [P(0, 2), P(2, 0), P(9, 9)]
    # the way is y = x, lam = x/4: heights 2, 0, 9 and abscissae 0, 2, 9 give lam = 1/2
    # (twice), 0 and 9/4 (outside (0, 1)); the line through (0, 2) and (2, 0) meets it at
    # lam = 1/4, the lines to (9, 9) at lam = 9/4
    assert coincidence_stops(others, start, dest, Y_AXIS) == [exact(Fraction(1, 4)), exact(Fraction(1, 2))]
    assert coincidence_stops(others, start, dest, NONE) == [exact(Fraction(1, 4))]  # no heights without the axis
    assert coincidence_stops(others, start, dest, Y_AXIS, exact(Fraction(1, 4))) == [exact(Fraction(1, 2))]


coordinate = st.builds(lambda a: exact(Fraction(a, 4)), st.integers(-12, 12))
point = st.builds(Point, coordinate, coordinate)


@given(st.lists(point, min_size=2, max_size=5), point, point)
def test_every_stop_meets_a_coincidence_strictly_inside_the_way(others, start, dest):
    for lam in coincidence_stops(others, start, dest, Y_AXIS):
        assert 0 < lam < 1
        p = Point(start.x + lam * (dest.x - start.x), start.y + lam * (dest.y - start.y))
        pts = [q for q in others if q != start]
        level = any(q.y == p.y or q.x == p.x for q in pts)
        line = any(_collinear(a, b, p) for i, a in enumerate(pts) for b in pts[i + 1 :] if a != b)
        assert level or line


@given(st.lists(point, min_size=3, max_size=6, unique=True), st.integers(0, 2**32))
def test_an_aligned_view_is_legal_and_on_one_line_through_the_robot(config, seed):
    model = Model("async", len(config), (1, len(config) - 2), False, exact(Fraction(1, 10)), "y-axis")
    view = aligned_view(config, 0, model, random.Random(seed))
    if view is None:
        return
    check_view(config, 0, view, model)  # raises if illegal
    shown = [config[j] for j in view]
    assert all(_collinear(config[0], shown[0], q) for q in shown)


def test_the_horizontal_line_is_offered_and_the_distance_rule_gets_none():
    config = (P(0, 0), P(1, 0), P(2, 0), P(0, 5), P(3, 7))
    views = {aligned_view(config, 0, Y_AXIS, random.Random(s)) for s in range(40)}
    assert (1,) in views or (2,) in views or (1, 2) in views
    distance = Model("async", 5, (1, 3), False, exact(Fraction(1, 10)), "y-axis", "distance")
    assert aligned_view(config, 0, distance, random.Random(0)) is None


def test_the_formula_s_search_starts_with_a_wide_top_line_half_the_time():
    from verify.claims.records import top_line
    from verify.searches.random_search import _initial, _wide_top

    rng = random.Random(0)
    widths = [top_line(_initial("lemma-9/formula", "golines", rng)[1]) for _ in range(60)]
    wide = sum(1 for _, lo, hi in widths if lo != hi)
    assert 20 <= wide < 60  # d > 0 often, d = 0 still searched
    one_top = (P(0, 5), P(1, 0), P(-2, 3))
    y, lo, hi = top_line(_wide_top(one_top, random.Random(1)))
    assert y == 5 and lo != hi
    others = [top_line(_initial("lemma-9", "golines", random.Random(s))[1]) for s in range(60)]
    assert sum(1 for _, lo, hi in others if lo != hi) < wide  # other claims draw as before
