"""The (N,K) view rules in every reading: candidates, sizes, the nearest-positions test,
each reason a view is illegal, and random views (always legal, every size reachable)."""

from __future__ import annotations

import random

import pytest
from hypothesis import given, settings
from hypothesis import strategies as st

from algorithms.geometry import point
from verify.errors import IllegalChoice
from verify.model.model import VIEW_RULES, Model
from verify.model.views import (
    check_view,
    legal_view_sizes,
    legal_views,
    positions_seen_by,
    random_view,
    shown_candidates,
)


def model(rule: str = "others", k: tuple[int, int] = (2, 2), n: int = 5) -> Model:
    return Model("ssync", n, k, True, None, "none", rule)


#: Robots 0 and 1 share the origin; 2 and 4 share (3, 0); robot 3 stands at (0, 1).
SHARED = (point(0, 0), point(0, 0), point(3, 0), point(0, 1), point(3, 0))


def test_positions_seen_and_the_own_point_candidate():
    assert positions_seen_by(SHARED, 0) == {point(3, 0): [2, 4], point(0, 1): [3]}
    assert positions_seen_by(SHARED, 2) == {point(0, 0): [0, 1], point(0, 1): [3]}
    assert shown_candidates(SHARED, 0, model()) == positions_seen_by(SHARED, 0)
    assert shown_candidates(SHARED, 0, model("own-point")) == {
        point(3, 0): [2, 4],
        point(0, 1): [3],
        point(0, 0): [1],
    }
    # robot 3 has no twin: the own-point reading adds nothing
    assert shown_candidates(SHARED, 3, model("own-point")) == positions_seen_by(SHARED, 3)


@pytest.mark.parametrize(
    "rule, k, m, sizes",
    [
        ("others", (2, 2), 5, {2}),
        ("others", (2, 2), 1, {1}),
        ("others", (1, 3), 2, {1, 2}),
        ("others", (2, 3), 0, {0}),
        ("own-point", (2, 4), 3, {2, 3}),
        ("distance", (3, 3), 4, {3}),
        ("k-counts-self", (2, 2), 5, {1}),
        ("k-counts-self", (2, 4), 5, {1, 2, 3}),
        ("k-counts-self", (3, 4), 1, {1}),
        ("k-counts-self", (1, 1), 3, {0}),
        ("at-most", (2, 2), 5, {1, 2}),
        ("at-most", (1, 3), 2, {1, 2}),
        ("at-most", (2, 4), 4, {1, 2, 3, 4}),
        ("at-most", (2, 2), 0, {0}),
        ("at-most", (2, 2), 1, {1}),
    ],
)
def test_legal_view_sizes(rule, k, m, sizes):
    assert legal_view_sizes(m, model(rule, k)) == sizes


def test_each_illegal_view_is_named():
    m = model()
    config = (point(0, 0), point(1, 0), point(0, 1), point(5, 5), point(0, 0))
    cases = [
        ((1, "2"), "robot '2' does not exist (robots are 0..4)"),
        ((1, True), "robot True does not exist"),
        ((1, 5), "robot 5 does not exist"),
        ((-1, 1), "robot -1 does not exist"),
        ((0, 1), "robot 0 cannot list itself in its own view"),
        ((1, 4), "robot 4 stands on robot 0's own point (0, 0), which is not another position"),
        ((1,), "robot 0 is shown 1 positions; with 3 other positions and K in [2, 2] it must be shown 2"),
        ((1, 2, 3), "is shown 3 positions"),
    ]
    for view, message in cases:
        with pytest.raises(IllegalChoice) as e:
            check_view(config, 0, view, m)
        assert message in str(e.value)
    twins = (point(0, 0), point(1, 0), point(1, 0), point(2, 0), point(3, 0))
    with pytest.raises(IllegalChoice, match=r"robots 1 and 2 share the point \(1, 0\); a view shows a point once"):
        check_view(twins, 0, (1, 2), m)
    with pytest.raises(IllegalChoice, match="must be shown 1 or 2 or 3"):
        check_view(twins, 0, (), model(k=(1, 3)))
    check_view(twins, 0, (2, 3), m)  # either twin stands for the point
    check_view(twins, 0, (4,), model(k=(1, 3)))


def test_distance_rule_in_full():
    m1 = model("distance", (1, 1))
    m2 = model("distance", (2, 2))
    # distances from robot 0: robot 1 at 1, robots 2 and 3 at 2 (a tie), robot 4 at 3
    config = (point(0, 0), point(1, 0), point(0, 2), point(-2, 0), point(0, 3))
    check_view(config, 0, (1,), m1)
    for far in (2, 3, 4):
        with pytest.raises(IllegalChoice, match="robot 0 is not shown its nearest positions"):
            check_view(config, 0, (far,), m1)
    check_view(config, 0, (1, 2), m2)
    check_view(config, 0, (1, 3), m2)  # the tie is the adversary's
    with pytest.raises(IllegalChoice, match="nearest"):
        check_view(config, 0, (2, 3), m2)
    with pytest.raises(IllegalChoice, match="nearest"):
        check_view(config, 0, (1, 4), m2)
    assert sorted(legal_views(config, 0, m2)) == [(1, 2), (1, 3)]
    assert sorted(legal_views(config, 0, model("distance", (4, 4)))) == [(1, 2, 3, 4)]
    # everyone on the observer's point: the empty view is the nearest one
    gathered = (point(1, 1),) * 5
    assert list(legal_views(gathered, 2, m2)) == [()]
    check_view(gathered, 2, (), m2)


def test_legal_views_list_each_position_once_by_its_lowest_robot():
    assert sorted(legal_views(SHARED, 3, model())) == [(0, 2)]
    assert sorted(legal_views(SHARED, 0, model(k=(1, 2)))) == [(2,), (2, 3), (3,)]
    assert sorted(legal_views(SHARED, 0, model("own-point", (1, 1)))) == [(1,), (2,), (3,)]
    assert sorted(legal_views(SHARED, 0, model("at-most", (2, 2)))) == [(2,), (2, 3), (3,)]


configs = st.lists(
    st.builds(point, st.integers(-2, 2), st.integers(-2, 2)),
    min_size=5,
    max_size=5,
)


@settings(max_examples=60)
@given(
    configs,
    st.integers(0, 4),
    st.sampled_from(VIEW_RULES),
    st.sampled_from([(1, 1), (2, 2), (1, 3), (2, 4)]),
    st.integers(0, 2**32),
)
def test_random_views_are_legal(config, i, rule, k, seed):
    m = model(rule, k)
    rng = random.Random(seed)
    for _ in range(3):
        view = random_view(config, i, m, rng)
        assert list(view) == sorted(view)
        check_view(config, i, view, m)
        where = shown_candidates(config, i, m)
        reps = tuple(sorted(min(where[config[j]]) for j in view))
        assert reps in set(legal_views(config, i, m))


def test_random_views_reach_every_size_and_every_robot_of_a_point():
    rng = random.Random(1)
    config = (point(0, 0), point(1, 0), point(2, 0), point(3, 0), point(3, 0))
    m = model("at-most", (1, 3))
    sizes = {len(random_view(config, 0, m, rng)) for _ in range(200)}
    assert sizes == {1, 2, 3}
    robots = {j for _ in range(200) for j in random_view(config, 0, model(k=(3, 3)), rng)}
    assert robots == {1, 2, 3, 4}  # robots 3 and 4 both stand for (3, 0)


def test_random_distance_views_are_the_nearest_with_random_ties():
    config = (point(0, 0), point(1, 0), point(0, 2), point(-2, 0), point(0, 3))
    m = model("distance", (2, 2))
    seen = {random_view(config, 0, m, random.Random(seed)) for seed in range(40)}
    assert seen == {(1, 2), (1, 3)}
    far_first = (point(0, 0), point(0, 3), point(0, 2), point(0, 1), point(0, 4))
    assert {random_view(far_first, 0, model("distance", (1, 1)), random.Random(s)) for s in range(20)} == {(3,)}


def test_random_view_of_a_gathered_configuration_is_empty():
    assert random_view((point(2, 2),) * 5, 0, model(), random.Random(0)) == ()
    assert random_view((point(2, 2),) * 5, 0, model("distance"), random.Random(0)) == ()
