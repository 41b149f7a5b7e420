"""Algorithm 2's third gap and its repair, the variant ``intended-meet-top`` (docs/algorithm2.md,
"The third gap").

Literally, the perpendicular rule from a point of the top line L1 that lies outside the
robot's Go-lines meets the Go-line above L1, often above T: Case B(2.1) of the pseudocode
(one point on L1) and Case B(2.2.c) of both texts (every point of L1 on one side). Repaired,
the robot goes where the Go-line on the points' side meets L1. Every point below is worked by
hand in Q(sqrt3) and compared exactly.
"""

from __future__ import annotations

import itertools
from fractions import Fraction

import pytest
from hypothesis import given, settings
from hypothesis import strategies as st

from algorithms import golines
from algorithms.field import SQRT3, exact
from algorithms.geometry import Point, Similarity
from algorithms.registry import get_algorithm
from verify.claims.algorithm2_claims import ALGORITHM2_CLAIMS
from verify.claims.records import extremal_apex, extremal_lines
from verify.proofs.paths_z3 import z3_feasible
from verify.proofs.symbolic import cross_check, robogram_paths

R3 = SQRT3
H = Fraction(1, 2)
MEET = golines.MEET_TOP
INTENDED = ("intended-pseudocode", "intended-prose")
LITERAL = ("pseudocode", "prose")
ORIGIN = Point(exact(0), exact(0))


def P(x, y):
    return Point(exact(x), exact(y))


def inside(p, lines):
    """In the closed region below both extremal lines y - sqrt3 x <= c1, y + sqrt3 x <= c2."""
    c1, c2 = lines
    return p.y - R3 * p.x <= c1 and p.y + R3 * p.x <= c2


# -- the worked configurations ----------------------------------------------------------
#
# C1 = (0, 0), (3, 1), (4, 1): extremal lines y - sqrt3 x <= 0 (through (0, 0)) and
# y + sqrt3 x <= 1 + 4 sqrt3 (through (4, 1)), meeting at T = (2 + sqrt3/6, 1/2 + 2 sqrt3),
# about (2.289, 3.964). The robot at (0, 0) sees (3, 1) alone (Case B(2.1)): h = 1, its
# Go-lines meet L1 at x = -+1/sqrt3 = -+sqrt3/3, so (3, 1) is outside the right one.

C1 = (P(0, 0), P(3, 1), P(4, 1))
T1 = Point(2 + R3 / 6, H + 2 * R3)


def test_c1_lines_and_t():
    assert extremal_lines(C1) == (exact(0), 1 + 4 * R3)
    assert extremal_apex(*extremal_lines(C1)) == T1


def test_b21_the_pseudocode_perpendicular_point_is_above_the_top_line_and_above_t():
    own, seen = C1[0], (C1[1],)
    literal = Point(exact(3), 3 * R3)  # x = 3 on the right Go-line y = sqrt3 x
    for v in ("pseudocode", "intended-pseudocode"):
        assert golines.case(own, seen, v) == "B(2.1)/perpendicular"
        assert golines.destinations(own, seen, v) == (literal,)
    assert literal.y - 1 == 3 * R3 - 1 and literal.y > 1  # 3 sqrt3 - 1 (about 4.196) above L1
    assert literal.y - T1.y == R3 - H and literal.y > T1.y  # sqrt3 - 1/2 above T
    c1, c2 = extremal_lines(C1)
    assert literal.y + R3 * literal.x - c2 == 2 * R3 - 1  # beyond the extremal line through (4, 1)
    assert not inside(literal, (c1, c2))


def test_b21_repaired_the_right_go_line_meets_the_top_line():
    own, seen = C1[0], (C1[1],)
    meet = Point(R3 / 3, exact(1))  # (1/sqrt3, 1): on the right Go-line, on L1
    for v in ("prose", "intended-prose", MEET):
        assert golines.case(own, seen, v) == "B(2.1)/go-line"
        assert golines.destinations(own, seen, v) == (meet,)
    assert meet.y - R3 * meet.x == 0  # on the extremal line through (0, 0): reached, not crossed
    assert inside(meet, extremal_lines(C1))


# C2 = (0, 0), (3, 1), (5, 1): lines y - sqrt3 x <= 0 and y + sqrt3 x <= 1 + 5 sqrt3, meeting at
# T = (5/2 + sqrt3/6, 1/2 + 5 sqrt3/2), about (2.789, 4.830). The robot at (0, 0) sees both
# points of L1, each right of its right Go-line: neither Go-line meets L1 between them.

C2 = (P(0, 0), P(3, 1), P(5, 1))
T2 = Point(Fraction(5, 2) + R3 / 6, H + 5 * R3 / 2)


def test_b22c_the_perpendicular_from_the_nearer_corner_is_above_t():
    assert extremal_apex(*extremal_lines(C2)) == T2
    own, seen = C2[0], C2[1:]
    literal = Point(exact(3), 3 * R3)  # from the corner (3, 1); the corner (5, 1) gives (5, 5 sqrt3), farther
    for v in ("prose", *INTENDED):
        assert golines.case(own, seen, v) == "B(2.2.c)"
        assert golines.destinations(own, seen, v) == (literal,)
    assert literal.y - T2.y == H * R3 - H and literal.y > T2.y  # (sqrt3 - 1)/2 above T
    c1, c2 = extremal_lines(C2)
    assert literal.y + R3 * literal.x - c2 == R3 - 1 and not inside(literal, (c1, c2))
    # the pseudocode's first branch: either Go-line, the left one pointing away from both points
    assert golines.destinations(own, seen, "pseudocode") == (Point(-R3 / 3, exact(1)), Point(R3 / 3, exact(1)))


def test_b22_repaired_the_go_line_on_the_points_side_meets_the_top_line():
    own, seen = C2[0], C2[1:]
    meet = Point(R3 / 3, exact(1))
    assert golines.case(own, seen, MEET) == "B(2.2)/outside"
    assert golines.destinations(own, seen, MEET) == (meet,)
    assert inside(meet, extremal_lines(C2))
    # mirrored: both points on the left, the left Go-line
    left = (P(-3, 1), P(-5, 1))
    assert golines.destinations(own, left, MEET) == (Point(-R3 / 3, exact(1)),)
    assert golines.destinations(own, left, "intended-prose") == (Point(exact(-3), 3 * R3),)


def test_repaired_keeps_the_other_rules_of_the_intended_reading():
    own = ORIGIN
    # B(2.2.c), the corners inside the cone (h = 3: Go-lines meet L1 at -+sqrt3): perpendicular
    # points below L1, Nearest; a tie
    assert golines.destinations(own, (P(-1, 3), P(H, 3)), MEET) == (Point(exact(H), R3 / 2),)
    assert golines.destinations(own, (P(-1, 3), P(1, 3)), MEET) == (Point(exact(-1), R3), Point(exact(1), R3))
    # the first gap stays closed: a corner on the vertical axis is reached up the axis
    assert golines.destinations(own, (P(0, 1), P(Fraction(11, 20), 1)), MEET) == (P(0, 1),)
    # B(2.2.a), B(2.2.b), B(2.1) inside and on the axis, B(1.2)(ii)
    assert golines.destinations(own, (P(-3, 3), P(3, 3)), MEET) == (Point(-R3, exact(3)), Point(R3, exact(3)))
    assert golines.destinations(own, (P(0, 3), P(3, 3)), MEET) == (Point(R3, exact(3)),)
    assert golines.destinations(own, (P(1, 3),), MEET) == (Point(exact(1), R3),)
    assert golines.destinations(own, (P(0, 3),), MEET) == (P(0, 3),)
    assert golines.destinations(own, (P(2, 0),), MEET) == (Point(exact(1), R3),)


# -- everywhere on a grid of sights -----------------------------------------------------

_SIGHTS = (
    P(-3, 0),
    P(2, 0),
    P(0, -1),
    P(1, -1),
    P(0, 2),
    P(1, 2),
    P(-2, 2),
    P(3, 2),
    P(5, 2),
    P(-4, 2),
    Point(2 * R3 / 3, exact(2)),  # on the right Go-line's meeting point with y = 2
    P(H, 1),
    P(-1, 1),
    P(4, 1),
)


def _grid():
    for k in (1, 2, 3):
        yield from itertools.combinations(_SIGHTS, k)


def _clamp(own, others, d):
    """d moved back along the ray from own to it until it is no higher than the top line."""
    top = max(p.y for p in others)
    if not top > own.y or d.y <= top:
        return d
    f = (top - own.y) / (d.y - own.y)
    return Point(own.x + f * (d.x - own.x), top)


def test_repaired_is_the_intended_reading_clamped_to_the_top_line_along_its_go_line():
    """Clamping the perpendicular point along its Go-line is the same repair: from either
    intended text, every destination above L1 becomes its Go-line's meeting point with L1,
    and nothing else changes."""
    changed = set()
    for others in _grid():
        got = golines.destinations(ORIGIN, others, MEET)
        for v in INTENDED:
            want = golines.destinations(ORIGIN, others, v)
            assert set(got) == {_clamp(ORIGIN, others, d) for d in want}, (others, v)
            if set(got) != set(want):
                changed.add(golines.case(ORIGIN, others, MEET))
    assert changed == {"B(2.1)/go-line", "B(2.2)/outside"}  # only where the points lie outside


def test_repaired_robots_below_the_top_line_rise_along_a_go_line_or_the_axis_up_to_it():
    for others in _grid():
        top = max(p.y for p in others)
        if not top > 0:
            continue
        for d in golines.destinations(ORIGIN, others, MEET):
            assert 0 < d.y <= top, others
            assert d.x == 0 or d.y * d.y == 3 * d.x * d.x, others


def test_repaired_destinations_stay_in_the_extremal_region_of_what_the_robot_saw():
    """The inductive step of no-cross-T: a destination of intended-meet-top lies below both
    60-degree lines through the extreme points of the robot and what it saw (so, with every
    robot inside the initial region, inside it too); the intended texts leave it."""
    for others in _grid():
        lines = extremal_lines((ORIGIN, *others))
        for d in golines.destinations(ORIGIN, others, MEET):
            assert inside(d, lines), others
    c2 = C2[1:]
    assert not inside(golines.destinations(ORIGIN, c2, "intended-prose")[0], extremal_lines(C2))
    assert inside(golines.destinations(ORIGIN, c2, MEET)[0], extremal_lines(C2))


def test_case_names_the_repaired_branch():
    for others in _grid():
        name = golines.case(ORIGIN, others, MEET)
        got = golines.destinations(ORIGIN, others, MEET)
        top = max(p.y for p in others)
        tops = sorted(p.x for p in others if p.y == top)
        if name in ("B(2.1)/go-line", "B(2.2)/outside"):
            # every point of L1 on one side outside the Go-lines: that side's meeting point
            side = 1 if tops[0] > 0 else -1
            assert got == (Point(side * top / R3, top),), others
            assert all(side * x > top / R3 for x in tops), others
        else:
            assert golines.destinations(ORIGIN, others, "intended-prose") == got, others
            assert golines.case(ORIGIN, others, "intended-prose") == name, others


# -- frames of the y-axis agreement -----------------------------------------------------

_FRAMES = (
    Similarity.identity(),
    Similarity(exact(-1), exact(0), True, exact(0), exact(0)),  # x mirrored
    Similarity(exact(2), exact(0), False, exact(3), exact(-1)),
    Similarity(exact(Fraction(-1, 3)), exact(0), True, R3, exact(2)),  # mirrored, scaled, moved
    Similarity(1 + R3, exact(0), False, exact(-5), R3),
)


def test_every_frame_of_the_y_axis_agreement_sees_the_same_move():
    for s, others in itertools.product(_FRAMES, _grid()):
        own, seen = s.apply(ORIGIN), tuple(s.apply(q) for q in others)
        want = {s.apply(d) for d in golines.destinations(ORIGIN, others, MEET)}
        assert set(golines.destinations(own, seen, MEET)) == want
        assert golines.case(own, seen, MEET) == golines.case(ORIGIN, others, MEET)


def _y_preserving():
    scale = st.fractions(min_value=Fraction(1, 8), max_value=8, max_denominator=8)
    return st.builds(
        lambda s, mirror, tx, ty: Similarity(exact(-s if mirror else s), exact(0), mirror, exact(tx), exact(ty)),
        scale,
        st.booleans(),
        st.fractions(min_value=-10, max_value=10, max_denominator=6),
        st.fractions(min_value=-10, max_value=10, max_denominator=6),
    )


@settings(max_examples=60, deadline=None)
@given(st.lists(st.sampled_from(_SIGHTS), min_size=1, max_size=4, unique=True), _y_preserving())
def test_equivariance_under_y_preserving_similarities(others, s):
    own, seen = s.apply(ORIGIN), tuple(s.apply(q) for q in others)
    want = {s.apply(d) for d in golines.destinations(ORIGIN, tuple(others), MEET)}
    assert set(golines.destinations(own, seen, MEET)) == want


# -- the toolkit knows the variant ------------------------------------------------------


def test_the_variant_is_registered_and_every_algorithm_2_claim_is_checked_under_it():
    assert MEET in get_algorithm("golines").variants
    for claim in ALGORITHM2_CLAIMS:
        assert claim.variants[-1] == MEET and set(INTENDED) | set(LITERAL) <= set(claim.variants), claim.id


@pytest.mark.parametrize("seen", [1, pytest.param(2, marks=pytest.mark.slow)])  # 2: z3, about 10 s
def test_the_symbolic_executor_follows_the_repaired_variant(seen):
    spec = get_algorithm("golines")
    paths = robogram_paths(spec, MEET, seen, feasible=z3_feasible(2 * (seen + 1)))
    cross_check(spec, MEET, paths, seen)  # each exact input takes exactly one path, to the same places
    assert len(paths) == {1: 9, 2: 74}[seen]
