"""Exact predicates, measurements, constructions and similarities."""

from __future__ import annotations

from fractions import Fraction

import pytest
from hypothesis import given
from hypothesis import strategies as st

from algorithms.errors import GeometryError
from algorithms.field import SQRT3, exact
from algorithms.geometry import (
    Point,
    Similarity,
    centroid,
    convex_hull,
    diameter2,
    dist2,
    is_120_vertex,
    is_between,
    is_collinear,
    is_equilateral,
    isosceles_vertex,
    longest_side,
    midpoint,
    orientation,
    point,
)
from tests.strategies import points, similarities

ORIGIN, X, Y = point(0, 0), point(1, 0), point(0, 1)
EQ = (point(0, 0), point(2, 0), Point(exact(1), SQRT3))
ISO120 = (Point(exact(0), exact(1)), Point(-SQRT3, exact(0)), Point(SQRT3, exact(0)))


def test_orientation_and_collinearity():
    assert orientation(ORIGIN, X, Y) == 1 and orientation(ORIGIN, Y, X) == -1
    assert orientation(ORIGIN, X, point(5, 0)) == 0
    assert is_collinear(ORIGIN, point(1, 1), point(-3, -3))
    assert is_collinear(ORIGIN, ORIGIN, X)  # coincident points are collinear
    # sqrt3-slope line through the lattice
    assert is_collinear(ORIGIN, Point(exact(1), SQRT3), Point(exact(-2), -2 * SQRT3))
    assert not is_collinear(ORIGIN, Point(exact(1), SQRT3), Point(exact(2), exact(3)))


def test_between_is_strict():
    assert is_between(point(1, 1), ORIGIN, point(2, 2))
    assert not is_between(ORIGIN, ORIGIN, point(2, 2))
    assert not is_between(point(3, 3), ORIGIN, point(2, 2))
    assert not is_between(point(1, 0), ORIGIN, point(2, 2))


def test_triangle_shapes():
    assert is_equilateral(*EQ)
    assert isosceles_vertex(*EQ) is None
    assert isosceles_vertex(*ISO120) == ISO120[0]
    assert is_120_vertex(*ISO120)
    iso = (point(0, 3), point(-1, 0), point(1, 0))
    assert isosceles_vertex(*iso) == iso[0] and not is_120_vertex(*iso)
    assert isosceles_vertex(point(-1, 0), point(0, 3), point(1, 0)) == point(0, 3)
    assert isosceles_vertex(ORIGIN, point(3, 0), point(0, 4)) is None
    assert isosceles_vertex(ORIGIN, X, point(2, 0)) is None  # collinear
    assert not is_equilateral(ORIGIN, ORIGIN, ORIGIN)


def test_longest_side_and_span():
    assert longest_side(ORIGIN, point(3, 0), point(0, 4)) == (point(3, 0), point(0, 4))
    assert longest_side(*EQ) is None
    pts = [ORIGIN, point(3, 0), point(0, 4), point(1, 1)]
    assert diameter2(pts) == 25
    assert diameter2([ORIGIN]) == 0


def test_midpoint_centroid():
    assert midpoint(ORIGIN, point(1, 3)) == Point(exact(Fraction(1, 2)), exact(Fraction(3, 2)))
    assert centroid(*EQ) == Point(exact(1), SQRT3 / 3)


def test_convex_hull():
    pts = [ORIGIN, point(2, 0), point(2, 2), point(0, 2), point(1, 1), point(1, 0)]
    assert convex_hull(pts) == (ORIGIN, point(2, 0), point(2, 2), point(0, 2))
    assert convex_hull([ORIGIN, X, point(2, 0)]) == (ORIGIN, point(2, 0))
    assert convex_hull([X, X]) == (X,)


@given(similarities(), points(), points())
def test_similarity_inverse_and_compose(s, p, q):
    assert s.inverse().apply(s.apply(p)) == p
    assert s.apply(s.inverse().apply(p)) == p
    assert dist2(s.apply(p), s.apply(q)) == s.scale2() * dist2(p, q)
    t = Similarity.rotation(1)
    assert s.compose(t).apply(p) == s.apply(t.apply(p))
    assert t.compose(s).apply(q) == t.apply(s.apply(q))


@given(similarities(), st.lists(points(), min_size=2, max_size=2, unique=True))
def test_mapping_recovers_a_similarity(s, pq):
    p, q = pq
    found = Similarity.mapping(p, q, s.apply(p), s.apply(q), s.mirror)
    for r in (p, q, point(7, -3), Point(SQRT3, exact(1))):
        assert found.apply(r) == s.apply(r)


def test_rotations_by_30_degrees_are_exact():
    r = Similarity.rotation(1)
    p = X
    for _ in range(12):
        p = r.apply(p)
    assert p == X
    assert Similarity.rotation(2).apply(X) == Point(exact(1) / 2, SQRT3 / 2)
    assert Similarity.rotation(3).apply(X) == Y


def test_y_axis_preservation():
    assert Similarity.scaling(3).preserves_y_axis()
    assert Similarity.linear(-2, 0, mirror=True).preserves_y_axis()  # x mirrored
    assert not Similarity.reflection().preserves_y_axis()  # y mirrored
    assert not Similarity.rotation(1).preserves_y_axis()


def test_degenerate_similarities_are_rejected():
    with pytest.raises(GeometryError):
        Similarity.linear(0, 0)
    with pytest.raises(GeometryError):
        Similarity.mapping(ORIGIN, ORIGIN, X, Y, False)
    with pytest.raises(GeometryError):
        Similarity.scaling(-1)
