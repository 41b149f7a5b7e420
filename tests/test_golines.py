"""Algorithm 2 (Go-Lines): every case, both variants, exact expectations."""

from __future__ import annotations

from fractions import Fraction

import pytest
from hypothesis import given
from hypothesis import strategies as st

from algorithms.field import SQRT3, exact
from algorithms.geometry import Point, Similarity
from algorithms.golines import destinations
from tests.strategies import points, small_fractions

R3 = SQRT3
H = Fraction(1, 2)


def P(x, y):
    return Point(exact(x), exact(y))


ORIGIN = P(0, 0)
BOTH = ("pseudocode", "prose")

# (case, own, others, expected under pseudocode, expected under prose)
CASES = [
    ("A: nothing seen", ORIGIN, [], [ORIGIN], [ORIGIN]),
    ("B(1.1): a point below", ORIGIN, [P(1, -1)], [ORIGIN], [ORIGIN]),
    ("B(1.1): on the line and below", ORIGIN, [P(1, 0), P(2, -1)], [ORIGIN], [ORIGIN]),
    ("B(1.2)(i): internal", ORIGIN, [P(-1, 0), P(2, 0)], [ORIGIN], [ORIGIN]),
    ("B(1.2)(ii): external, one other", ORIGIN, [P(2, 0)], [Point(exact(1), R3)], [Point(exact(1), R3)]),
    (
        "B(1.2)(ii): external, farthest is the other external",
        ORIGIN,
        [P(1, 0), P(3, 0)],
        [Point(exact(H * 3), 3 * R3 / 2)],
        [Point(exact(H * 3), 3 * R3 / 2)],
    ),
    ("B(1.2)(ii): external to the left", ORIGIN, [P(-2, 0)], [Point(exact(-1), R3)], [Point(exact(-1), R3)]),
    ("B(2.1): on the vertical axis", ORIGIN, [P(0, 3)], [P(0, 3)], [P(0, 3)]),
    (
        "B(2.1): vertical axis, lower levels ignored",
        ORIGIN,
        [P(0, 3), P(5, -1), P(-4, 2)],
        [P(0, 3)],
        [P(0, 3)],
    ),
    ("B(2.1): inside the Go-lines", ORIGIN, [P(1, 3)], [Point(exact(1), R3)], [Point(exact(1), R3)]),
    (
        "B(2.1): inside, lower levels ignored",
        ORIGIN,
        [P(1, 3), P(7, 1), P(-9, 2)],
        [Point(exact(1), R3)],
        [Point(exact(1), R3)],
    ),
    ("B(2.1): outside right", ORIGIN, [P(5, 3)], [Point(exact(5), 5 * R3)], [Point(R3, exact(3))]),
    ("B(2.1): outside left", ORIGIN, [P(-5, 3)], [Point(exact(-5), 5 * R3)], [Point(-R3, exact(3))]),
    ("B(2.1): on a Go-line", ORIGIN, [Point(R3, exact(3))], [Point(R3, exact(3))], [Point(R3, exact(3))]),
    (
        "B(2.2.a): both intersections between",
        ORIGIN,
        [P(-3, 3), P(0, 3), P(3, 3)],
        [Point(-R3, exact(3)), Point(R3, exact(3))],
        [Point(-R3, exact(3)), Point(R3, exact(3))],
    ),
    (
        "B(2.2.a): only points outside the cone",
        ORIGIN,
        [P(-3, 3), P(3, 3)],
        [Point(-R3, exact(3)), Point(R3, exact(3))],
        [Point(-R3, exact(3)), Point(R3, exact(3))],
    ),
    (
        "B(2.2.b): one intersection between",
        ORIGIN,
        [P(0, 3), P(3, 3)],
        [Point(R3, exact(3))],
        [Point(R3, exact(3))],
    ),
    (
        "B(2.2): all to one side, outside the cone",
        ORIGIN,
        [P(2, 3), P(3, 3)],
        [Point(-R3, exact(3)), Point(R3, exact(3))],
        [Point(exact(2), 2 * R3)],
    ),
    (
        "B(2.2.c): corners inside the cone, a tie",
        ORIGIN,
        [P(-1, 3), P(1, 3)],
        [Point(exact(-1), R3), Point(exact(1), R3)],
        [Point(exact(-1), R3), Point(exact(1), R3)],
    ),
    (
        "B(2.2.c): corners inside the cone, Nearest",
        ORIGIN,
        [P(-1, 3), P(H, 3)],
        [Point(exact(H), R3 / 2)],
        [Point(exact(H), R3 / 2)],
    ),
    (
        "B(2.2.c): a corner on the vertical axis gives the robot's own point",
        ORIGIN,
        [P(0, 3), P(1, 3)],
        [ORIGIN],
        [ORIGIN],
    ),
]


@pytest.mark.parametrize("case, own, others, pseudo, prose", CASES, ids=[c[0] for c in CASES])
def test_every_case(case, own, others, pseudo, prose):
    assert destinations(own, tuple(others)) == tuple(sorted(pseudo))
    assert destinations(own, tuple(others), "pseudocode") == tuple(sorted(pseudo))
    assert destinations(own, tuple(others), "prose") == tuple(sorted(prose))


def test_cases_shift_with_the_robot():
    own = P(10, -4)
    moved = [(Point(q.x + 10, q.y - 4)) for q in (P(5, 3), P(1, 3))]
    assert destinations(own, (moved[0],), "prose") == (Point(10 + R3, exact(-1)),)
    assert destinations(own, (moved[1],)) == (Point(exact(11), R3 - 4),)


def y_preserving():
    scale = st.fractions(min_value=Fraction(1, 8), max_value=8, max_denominator=8)
    return st.builds(
        lambda s, mirror, t: Similarity(exact(-s if mirror else s), exact(0), mirror, t.x, t.y),
        scale,
        st.booleans(),
        points(),
    )


@st.composite
def observations(draw):
    """An observer and up to 6 other distinct points, biased to shared levels and Go-lines."""
    own = draw(points())
    ys = draw(st.lists(small_fractions, min_size=1, max_size=3))
    others = set()
    for _ in range(draw(st.integers(0, 6))):
        kind = draw(st.sampled_from(["level", "free", "goline", "vertical", "own-line"]))
        if kind == "level":
            q = Point(exact(draw(small_fractions)), own.y + draw(st.sampled_from(ys)))
        elif kind == "goline":
            t = exact(draw(small_fractions))
            q = Point(own.x + t, own.y + SQRT3 * (t if t > 0 else -t))
        elif kind == "vertical":
            q = Point(own.x, own.y + draw(st.sampled_from(ys)))
        elif kind == "own-line":
            q = Point(own.x + draw(small_fractions), own.y)
        else:
            q = draw(points())
        if q != own:
            others.add(q)
    return own, tuple(sorted(others))


@given(observations(), y_preserving(), st.sampled_from(BOTH))
def test_equivariance_under_y_preserving_similarities(obs, s, variant):
    own, others = obs
    dests = destinations(own, others, variant)
    moved = destinations(s.apply(own), tuple(s.apply(q) for q in others), variant)
    assert set(moved) == {s.apply(d) for d in dests}


@given(observations(), st.sampled_from(BOTH))
def test_robots_below_the_top_move_up_and_others_stay_on_or_above(obs, variant):
    own, others = obs
    for d in destinations(own, others, variant):
        assert d.y >= own.y
        if others and max(q.y for q in others) > own.y and d != own:
            # along a Go-line or the vertical axis: slope exactly 60, 90 or 120 degrees
            dx, dy = d.x - own.x, d.y - own.y
            assert dx == 0 or dy * dy == 3 * dx * dx


@given(observations())
def test_order_of_observed_points_does_not_matter(obs):
    own, others = obs
    for variant in BOTH:
        assert destinations(own, others, variant) == destinations(own, others[::-1], variant)


INTENDED = ("intended-pseudocode", "intended-prose")


def test_intended_a_corner_on_the_vertical_axis_is_reached_not_a_freeze():
    """The literal perpendicular rule sends the robot to itself; the intended one moves it up."""
    own = Point(exact(0), exact(0))
    others = (Point(exact(0), exact(3)), Point(exact(Fraction(1, 2)), exact(3)))  # both Go-lines meet L1 outside
    for literal in BOTH:
        assert destinations(own, others, literal) == (own,)
    # candidates: the corner on the axis, (0, 3), at distance 3, and the perpendicular from
    # (1/2, 3) on the right Go-line, (1/2, sqrt3/2), at distance 1: Nearest takes the latter
    for variant in INTENDED:
        assert destinations(own, others, variant) == (Point(exact(Fraction(1, 2)), SQRT3 / 2),)
    # h = 1: the Go-lines meet L1 at +-1/sqrt3 (about 0.577), outside the span [0, 11/20]; the
    # other corner's candidate is 2 * 11/20 = 1.1 away, the corner straight up 1: it goes up
    top = (Point(exact(0), exact(1)), Point(exact(Fraction(11, 20)), exact(1)))
    for variant in INTENDED:
        assert destinations(own, top, variant) == (Point(exact(0), exact(1)),)


def test_intended_pseudocode_uses_the_perpendicular_rule_when_the_top_line_is_on_one_side():
    own = Point(exact(0), exact(0))
    others = (Point(exact(3), exact(1)), Point(exact(5), exact(1)))  # all right of both Go-lines
    assert len(destinations(own, others, "pseudocode")) == 2  # either Go-line, one pointing away
    nearer_corner = (Point(exact(3), 3 * SQRT3),)
    assert destinations(own, others, "prose") == nearer_corner
    assert destinations(own, others, "intended-pseudocode") == nearer_corner


def test_the_intended_variants_differ_only_in_case_b21_outside_the_go_lines():
    own = Point(exact(0), exact(0))
    single_outside = (Point(exact(4), exact(1)),)
    assert destinations(own, single_outside, "intended-pseudocode") == destinations(own, single_outside, "pseudocode")
    assert destinations(own, single_outside, "intended-prose") == destinations(own, single_outside, "prose")
    both = {destinations(own, single_outside, v) for v in INTENDED}
    assert len(both) == 2


@given(observations(), st.sampled_from(INTENDED))
def test_intended_robots_below_the_top_always_move_up(obs, variant):
    """The sentence of Lemma 7's proof, as a property of the intended robogram."""
    own, others = obs
    if others and max(q.y for q in others) > own.y:
        for d in destinations(own, others, variant):
            assert d.y > own.y
            dx, dy = d.x - own.x, d.y - own.y
            assert dx == 0 or dy * dy == 3 * dx * dx
