"""Algorithm 1 (ComputeDestination): every case of the pseudocode, exact expectations."""

from __future__ import annotations

from fractions import Fraction

import pytest
from hypothesis import given
from hypothesis import strategies as st

from algorithms.field import SQRT3, exact
from algorithms.gather42 import compute_destination, destinations
from algorithms.geometry import Point, is_in_closed_hull
from tests.strategies import configurations, similarities, triangle_with_shape

H = Fraction(1, 2)
R3 = SQRT3


def P(x, y):
    return Point(exact(x), exact(y))


CASES = [
    # (case, own, others, expected destination)
    ("1: |O|=1, nothing else seen: stay", P(5, 7), [], P(5, 7)),
    ("2: |O|=2, midpoint", P(0, 0), [P(4, 2)], P(2, 1)),
    ("2: |O|=2, sqrt3 coordinates", P(0, 0), [Point(exact(1), R3)], Point(exact(H), R3 / 2)),
    ("3.1 collinear, internal: midpoint of the extremes", P(1, 0), [P(0, 0), P(3, 0)], P(H * 3, 0)),
    ("3.1 collinear, internal off-centre", P(0, 0), [P(-1, -1), P(3, 3)], P(1, 1)),
    ("3.1 collinear, external, far point second", P(0, 0), [P(1, 0), P(3, 0)], P(H * 3, 0)),
    ("3.1 collinear, external, far point first", P(0, 0), [P(0, -4), P(0, -1)], P(0, -2)),
    ("3.1 collinear, other extreme", P(3, 0), [P(0, 0), P(1, 0)], P(H * 3, 0)),
    (
        "3.1 collinear on a 60-degree line",
        P(0, 0),
        [Point(exact(1), R3), Point(exact(2), 2 * R3)],
        Point(exact(1), R3),
    ),
    ("3.2.1 equilateral: centroid", P(0, 0), [P(2, 0), Point(exact(1), R3)], Point(exact(1), R3 / 3)),
    ("3.2.2 isosceles, at the vertex, not 120: midpoint of base", P(0, 3), [P(-1, 0), P(1, 0)], P(0, 0)),
    ("3.2.2 isosceles right angle at own vertex", P(0, 0), [P(1, 0), P(0, 1)], P(H, H)),
    (
        "3.2.2 isosceles, at the 120-degree vertex: wait",
        P(0, 1),
        [Point(-R3, exact(0)), Point(R3, exact(0))],
        P(0, 1),
    ),
    ("3.2.2 isosceles, at a base vertex", P(-1, 0), [P(0, 3), P(1, 0)], P(0, 0)),
    (
        "3.2.2 isosceles, base vertex of a 120-degree triangle",
        Point(-R3, exact(0)),
        [P(0, 1), Point(R3, exact(0))],
        P(0, 0),
    ),
    ("3.2.2 isosceles, obtuse but not 120", P(0, 1), [P(-2, 0), P(2, 0)], P(0, 0)),
    ("3.2.3 scalene, own off the longest side", P(0, 0), [P(3, 0), P(0, 4)], P(H * 3, 2)),
    ("3.2.3 scalene, own on the longest side", P(3, 0), [P(0, 0), P(0, 4)], P(H * 3, 2)),
    ("3.2.3 scalene, longest side from own to second", P(0, 0), [P(1, 1), P(5, 0)], P(H * 5, 0)),
    (
        "|O|>3 (only with K >= 3): the pseudocode's last Else waits",
        P(0, 0),
        [P(1, 0), P(0, 1), P(1, 1)],
        P(0, 0),
    ),
]


@pytest.mark.parametrize("case, own, others, expected", CASES, ids=[c[0] for c in CASES])
def test_every_case(case, own, others, expected):
    assert compute_destination(own, tuple(others)) == expected
    assert destinations(own, tuple(others)) == (expected,)
    assert destinations(own, tuple(others), "pseudocode") == (expected,)


def test_120_degree_wait_applies_only_to_the_vertex_robot():
    # The Figure 10 configuration: three vertices and the centre.
    v1, v2, c = P(2, 0), Point(exact(-1), R3), P(0, 0)
    assert compute_destination(c, (v1, v2)) == c
    assert compute_destination(v1, (v2, c)) == Point(exact(H), R3 / 2)


def test_unknown_variant_is_rejected():
    with pytest.raises(KeyError):
        destinations(P(0, 0), (P(1, 0),), "no-such-variant")


@given(triangle_with_shape(), similarities())
def test_equivariance_under_exact_similarities(tri, s):
    """The destination computed in a transformed frame is the transform of the destination."""
    for i in range(3):
        own, others = tri[i], tuple(tri[j] for j in range(3) if j != i)
        if len(set(tri)) < 3:
            continue
        d = compute_destination(own, others)
        d_local = compute_destination(s.apply(own), tuple(s.apply(q) for q in others))
        assert d_local == s.apply(d)
        assert s.inverse().apply(d_local) == d


@given(triangle_with_shape())
def test_order_of_observed_points_does_not_matter(tri):
    if len(set(tri)) == 3:
        a, b, c = tri
        assert compute_destination(a, (b, c)) == compute_destination(a, (c, b))


@given(triangle_with_shape(), st.integers(1, 2))
def test_destination_lies_in_hull_of_observed_points(tri, k):
    if len(set(tri)) == 3:
        obs = tri[: k + 1]
        d = compute_destination(obs[0], tuple(obs[1:]))
        assert is_in_closed_hull(d, list(obs))


@given(configurations(), similarities())
def test_equivariance_on_four_robot_configurations(config, s):
    for own in config:
        others = tuple(sorted({q for q in config if q != own}))[:2]
        d = compute_destination(own, others)
        assert compute_destination(s.apply(own), tuple(s.apply(q) for q in others)) == s.apply(d)
