"""Exact geometry case by case: every branch of the measurements, predicates, constructions
and similarities, with expected values worked out by hand (or by an independent
definition for the property tests)."""

from __future__ import annotations

import itertools
import math
from fractions import Fraction

import pytest
from hypothesis import given, settings
from hypothesis import strategies as st

from algorithms.errors import GeometryError, NumberFormatError
from algorithms.field import SQRT3, QSqrt3, exact
from algorithms.geometry import (
    Point,
    Similarity,
    centroid,
    convex_hull,
    cross,
    diameter2,
    dist2,
    dot,
    format_point,
    is_120_vertex,
    is_between,
    is_collinear,
    is_equilateral,
    is_in_closed_hull,
    isosceles_vertex,
    longest_side,
    midpoint,
    orientation,
    parse_point,
    point,
)
from tests.strategies import lattice_points, points, similarities

ORIGIN = point(0, 0)
HALF = Fraction(1, 2)


# -- measurements ---------------------------------------------------------------------------
def test_measurements_by_hand():
    o, p, q = point(1, 1), point(2, 3), point(4, 0)
    # p - o = (1, 2), q - o = (3, -1)
    assert dot(o, p, q) == 1 * 3 + 2 * -1
    assert cross(o, p, q) == 1 * -1 - 2 * 3
    assert dist2(p, q) == 2 * 2 + 3 * 3
    assert orientation(o, p, q) == -1 and orientation(o, q, p) == 1
    assert dot(ORIGIN, point(0, 2), point(0, 5)) == 10  # q.x == o.x
    assert dot(ORIGIN, point(2, 0), point(5, 0)) == 10  # q.y == o.y
    assert cross(ORIGIN, point(2, 0), point(0, 5)) == 10
    assert dist2(point(0, 0), Point(exact(1), SQRT3)) == 4


@given(st.lists(points(), min_size=0, max_size=6))
@settings(max_examples=60)
def test_diameter2_is_the_largest_pairwise_square_distance(pts):
    expected = max((dist2(p, q) for p, q in itertools.combinations(pts, 2)), default=0)
    assert diameter2(pts) == expected


def test_diameter2_below_one_and_of_adjacent_points():
    assert diameter2([ORIGIN, point(HALF, 0)]) == Fraction(1, 4)
    assert diameter2([ORIGIN, point(0, 3), point(0, 1)]) == 9
    assert diameter2([point(0, 1), point(0, 3), ORIGIN]) == 9
    assert diameter2([]) == 0


def _longest_by_definition(a, b, c):
    sides = [((a, b), dist2(a, b)), ((b, c), dist2(b, c)), ((c, a), dist2(c, a))]
    top = max(d for _, d in sides)
    winners = [s for s, d in sides if d == top]
    return winners[0] if len(winners) == 1 else None


@given(st.lists(lattice_points(span=3), min_size=3, max_size=3))
def test_longest_side_matches_its_definition(tri):
    assert longest_side(*tri) == _longest_by_definition(*tri)


@pytest.mark.parametrize(
    "tri",
    [
        (point(0, 0), point(4, 0), point(0, 3)),  # 16, 25, 9
        (point(-1, 0), point(1, 0), point(0, 4)),  # legs 17 tie above base 4
        (point(-3, 0), point(3, 0), point(0, 1)),  # base 36 above legs 10
        (point(0, 0), point(3, 0), point(0, 4)),
    ],
)
def test_longest_side_in_every_order(tri):
    for perm in itertools.permutations(tri):
        assert longest_side(*perm) == _longest_by_definition(*perm)


def test_longest_side_by_hand():
    a, b, c = point(0, 0), point(4, 0), point(0, 3)
    assert longest_side(a, b, c) == (b, c)  # bc = 25
    assert longest_side(b, c, a) == (b, c)
    assert longest_side(c, a, b) == (b, c)
    # ab = bc = 17 > ca = 4: a tie for the longest side
    assert longest_side(point(-1, 0), point(0, 4), point(1, 0)) is None
    assert longest_side(point(0, 4), point(1, 0), point(-1, 0)) is None
    assert longest_side(point(1, 0), point(-1, 0), point(0, 4)) is None


# -- constructions ----------------------------------------------------------------------------
def test_midpoint_and_centroid_by_hand():
    assert midpoint(point(1, 3), point(5, -1)) == point(3, 1)
    assert midpoint(point(1, 2), point(2, 5)) == point(Fraction(3, 2), Fraction(7, 2))
    assert centroid(point(3, 6)) == point(3, 6)
    assert centroid(point(1, 2), point(3, 8)) == point(2, 5)
    assert centroid(point(0, 0), point(4, 0), point(4, 4), point(0, 4)) == point(2, 2)
    assert centroid(point(1, 0), point(2, 0), point(6, 3)) == point(3, 1)
    with pytest.raises(ValueError, match="centroid of no points"):
        centroid()


def test_convex_hull_by_hand():
    square = [point(0, 0), point(2, 0), point(2, 2), point(0, 2)]
    inner = [point(1, 1), point(1, 0), point(2, 1), point(1, 2), point(0, 1)]
    assert convex_hull(square + inner + square) == tuple(square)
    assert convex_hull(reversed(inner + square)) == tuple(square)
    tri = [point(0, 0), point(4, 0), point(0, 4)]
    assert convex_hull([point(1, 1), *tri, point(2, 2)]) == tuple(tri)  # (2, 2) on the edge
    assert convex_hull([point(3, 3)]) == (point(3, 3),)
    assert convex_hull([]) == ()
    assert convex_hull([point(2, 1), point(0, 0)]) == (point(0, 0), point(2, 1))
    assert convex_hull([point(0, 0), point(1, 1), point(2, 2), point(3, 3)]) == (point(0, 0), point(3, 3))
    hexagon = [Similarity.rotation(2 * k).apply(point(1, 0)) for k in range(6)]
    hull = convex_hull(hexagon + [ORIGIN])
    assert set(hull) == set(hexagon) and len(hull) == 6
    assert all(orientation(hull[i], hull[(i + 1) % 6], hull[(i + 2) % 6]) == 1 for i in range(6))


# -- predicates ------------------------------------------------------------------------------
def test_is_between_by_hand():
    assert is_between(point(0, 1), point(0, 0), point(0, 3))
    assert is_between(point(2, 1), point(0, 0), point(4, 2))
    assert not is_between(point(4, 2), point(0, 0), point(4, 2))  # an endpoint
    assert not is_between(point(6, 3), point(0, 0), point(4, 2))  # on the line, beyond
    assert not is_between(point(2, 2), point(0, 0), point(4, 2))  # off the line
    assert not is_between(point(1, 1), point(0, 0), point(4, 2))  # off the line, dot < 0 side


def test_is_collinear_by_hand():
    assert is_collinear(point(0, 0), point(1, 2), point(2, 4))
    assert not is_collinear(point(0, 0), point(1, 2), point(2, 5))


def test_triangle_predicates_by_hand():
    eq = (point(0, 0), point(2, 0), Point(exact(1), SQRT3))
    assert is_equilateral(*eq)
    assert not is_equilateral(point(-1, 0), point(1, 0), point(0, 3))  # ca = ab only
    assert not is_equilateral(point(0, 3), point(-1, 0), point(1, 0))  # ab = ca only
    assert not is_equilateral(point(-1, 0), point(0, 3), point(1, 0))  # ab = bc only
    assert not is_equilateral(ORIGIN, ORIGIN, ORIGIN)
    apex, left, right = point(0, 3), point(-1, 0), point(1, 0)
    assert isosceles_vertex(apex, left, right) == apex
    assert isosceles_vertex(left, apex, right) == apex
    assert isosceles_vertex(left, right, apex) == apex
    assert isosceles_vertex(*eq) is None
    assert isosceles_vertex(ORIGIN, point(1, 0), point(5, 0)) is None
    assert isosceles_vertex(ORIGIN, point(3, 0), point(0, 4)) is None


def test_is_120_vertex_by_hand():
    v, b1, b2 = point(0, 1), Point(-SQRT3, exact(0)), Point(SQRT3, exact(0))
    assert is_120_vertex(v, b1, b2) and is_120_vertex(v, b2, b1)
    assert not is_120_vertex(b1, v, b2)
    assert not is_120_vertex(ORIGIN, ORIGIN, ORIGIN)
    # |b1 b2|^2 = 3 = 3 |v b1|^2, but |v b2|^2 = 4: the legs differ
    assert not is_120_vertex(ORIGIN, point(1, 0), Point(exact(1), SQRT3))
    # equal legs at 90 degrees: base^2 = 2 leg^2
    assert not is_120_vertex(ORIGIN, point(1, 0), point(0, 1))
    # equal legs, angle 60 degrees
    assert not is_120_vertex(ORIGIN, point(2, 0), Point(exact(1), SQRT3))


def test_is_in_closed_hull_by_hand():
    assert is_in_closed_hull(point(1, 1), [point(1, 1)])
    assert not is_in_closed_hull(point(1, 0), [point(1, 1), point(1, 1)])
    seg = [point(0, 0), point(0, 2)]
    assert is_in_closed_hull(point(0, 1), seg) and is_in_closed_hull(point(0, 2), seg)
    assert is_in_closed_hull(point(0, 0), seg) and is_in_closed_hull(point(0, 0), seg[::-1])
    assert not is_in_closed_hull(point(0, 3), seg) and not is_in_closed_hull(point(0, -1), seg)
    assert not is_in_closed_hull(point(1, 1), seg)
    diag = [point(2, 2), point(0, 0)]
    assert is_in_closed_hull(point(1, 1), diag) and not is_in_closed_hull(point(3, 3), diag)
    tri = [point(0, 0), point(4, 0), point(0, 4)]
    assert is_in_closed_hull(point(1, 1), tri)
    assert is_in_closed_hull(point(2, 2), tri)  # on the closing edge
    assert is_in_closed_hull(point(4, 0), tri)  # a vertex
    assert not is_in_closed_hull(point(3, 3), tri)  # outside only the closing edge
    assert not is_in_closed_hull(point(-1, 1), tri)
    assert not is_in_closed_hull(point(1, -1), tri)


# -- points ---------------------------------------------------------------------------------
def test_points_text_forms():
    p = Point(exact(HALF), SQRT3)
    assert str(p) == "(1/2, sqrt(3))"
    assert format_point(p) == ["1/2", "sqrt(3)"]
    assert parse_point(["1/2", "sqrt(3)"]) == p and parse_point(("0", "-1")) == point(0, -1)
    for bad in ("1/2", ["1"], ["1", "2", "3"], None, {"x": "1"}):
        with pytest.raises(NumberFormatError, match="a point must be a pair"):
            parse_point(bad)
    assert type(point(1, HALF).x) is QSqrt3 and point(1, HALF).y == HALF


# -- similarities ------------------------------------------------------------------------------
@pytest.mark.parametrize("k", range(-1, 14))
def test_rotations_match_cos_and_sin(k):
    rot = Similarity.rotation(k)
    img = rot.apply(point(1, 0))
    assert dist2(ORIGIN, img) == 1 and not rot.mirror
    up = rot.apply(point(0, 1))  # a quarter turn further
    assert math.isclose(float(up.x), -math.sin(math.radians(30 * k)), abs_tol=1e-12)
    assert math.isclose(float(up.y), math.cos(math.radians(30 * k)), abs_tol=1e-12)
    assert math.isclose(float(img.x), math.cos(math.radians(30 * k)), abs_tol=1e-12)
    assert math.isclose(float(img.y), math.sin(math.radians(30 * k)), abs_tol=1e-12)


def test_constructors_by_hand():
    p = point(3, -2)
    assert Similarity.identity().apply(p) == p
    assert Similarity.translation(1, HALF).apply(p) == point(4, Fraction(-3, 2))
    assert Similarity.scaling(2).apply(p) == point(6, -4)
    assert Similarity.scaling(HALF).apply(p) == point(Fraction(3, 2), -1)
    assert Similarity.reflection().apply(p) == point(3, 2)
    assert Similarity.reflection().apply(point(1, 0)) == point(1, 0)
    # m = 1 + 2i: (3 - 2i)(1 + 2i) = 3 + 4 + (6 - 2) i
    assert Similarity.linear(1, 2).apply(p) == point(7, 4)
    # mirrored: conj(z) = 3 + 2i, times (1 + 2i) = 3 - 4 + (6 + 2) i
    assert Similarity.linear(1, 2, mirror=True).apply(p) == point(-1, 8)
    # the constructors build plain (unmirrored) maps, which compose as such
    assert Similarity.translation(1, 2) == Similarity(exact(1), exact(0), False, exact(1), exact(2))
    assert Similarity.scaling(3) == Similarity(exact(3), exact(0), False, exact(0), exact(0))
    assert Similarity.reflection() == Similarity(exact(1), exact(0), True, exact(0), exact(0))
    for s in (Similarity.translation(1, 2), Similarity.scaling(3), Similarity.identity(), Similarity.rotation(1)):
        assert s.mirror is False
        assert s.compose(Similarity.identity()).mirror is False
        assert s.compose(Similarity.reflection()).mirror is True
    s = Similarity(1, 0, False, 5, 7)  # plain ints are taken as exact
    assert type(s.tx) is QSqrt3 and s.apply(ORIGIN) == point(5, 7)
    for bad in (0, -1, Fraction(-1, 2)):
        with pytest.raises(GeometryError, match="positive"):
            Similarity.scaling(bad)
    with pytest.raises(GeometryError, match="nonzero linear part"):
        Similarity(0, 0, False, 1, 1)


def test_mapping_by_hand():
    p1, p2, q1, q2 = point(0, 0), point(1, 0), point(2, 3), point(2, 5)
    s = Similarity.mapping(p1, p2, q1, q2, False)  # rotate 90 degrees, scale 2, shift (2, 3)
    assert s.apply(p1) == q1 and s.apply(p2) == q2 and s.apply(point(0, 1)) == point(0, 3)
    m = Similarity.mapping(p1, p2, q1, q2, True)
    assert m.mirror and m.apply(p1) == q1 and m.apply(p2) == q2 and m.apply(point(0, 1)) == point(4, 3)
    with pytest.raises(GeometryError, match="onto one point"):
        Similarity.mapping(p1, p2, q1, q1, False)
    with pytest.raises(GeometryError, match="two distinct source points"):
        Similarity.mapping(p1, p1, q1, q2, True)


@given(similarities(), similarities(), points())
@settings(max_examples=60)
def test_compose_and_inverse_with_mirrors(s, t, p):
    assert s.compose(t).apply(p) == s.apply(t.apply(p))
    assert s.compose(t).mirror == (s.mirror != t.mirror)
    inv = s.inverse()
    assert inv.mirror == s.mirror
    assert inv.apply(s.apply(p)) == p and s.compose(inv).apply(p) == p
    assert inv.scale2() * s.scale2() == 1


def test_scale2_inverse_and_compose_by_hand():
    s = Similarity(exact(3), exact(4), True, exact(1), exact(2))
    assert s.scale2() == 25
    # s(x, y) = (3x + 4y + 1, 4x - 3y + 2)
    assert s.apply(point(1, 1)) == point(8, 3)
    assert s.inverse().apply(point(8, 3)) == point(1, 1)
    t = Similarity.translation(1, 0)
    assert s.compose(t).apply(ORIGIN) == s.apply(point(1, 0)) == point(4, 6)
    assert t.compose(s).apply(ORIGIN) == point(2, 2)


def test_y_axis_preservation_in_every_case():
    assert Similarity.linear(2, 0).preserves_y_axis()
    assert not Similarity.linear(-2, 0).preserves_y_axis()  # rotation by 180 degrees
    assert not Similarity.linear(2, 1).preserves_y_axis()
    assert Similarity.linear(-1, 0, mirror=True).preserves_y_axis()  # x -> -x
    assert not Similarity.linear(1, 0, mirror=True).preserves_y_axis()  # y -> -y
    assert not Similarity.linear(HALF, 0, mirror=True).preserves_y_axis()
    assert Similarity.linear(-HALF, 0, mirror=True).preserves_y_axis()
    assert Similarity.linear(HALF, 0).preserves_y_axis()
    assert not Similarity.linear(-1, 1, mirror=True).preserves_y_axis()
    assert not Similarity.linear(0, 1, mirror=True).preserves_y_axis()


@given(similarities(), points(), points())
@settings(max_examples=60)
def test_with_origin_at(s, p, q):
    moved = s.with_origin_at(p)
    assert moved.apply(p) == point(0, 0)
    assert (moved.ma, moved.mb, moved.mirror) == (s.ma, s.mb, s.mirror)
    a, b = moved.apply(q), s.apply(q)
    c = s.apply(p)
    assert (a.x, a.y) == (b.x - c.x, b.y - c.y)
