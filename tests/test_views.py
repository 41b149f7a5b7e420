"""The (N,K) defected view rule: exactly min(K, m) distinct other positions."""

from __future__ import annotations

import pytest

from algorithms.field import exact
from algorithms.geometry import point
from verify.errors import IllegalChoice, ModelError
from verify.model.model import Model
from verify.model.views import check_view, legal_views

M42 = Model("fsync", 4, (2, 2), False, exact(1) / 10)


def test_four_distinct_robots_have_three_views_each():
    config = (point(0, 0), point(1, 0), point(0, 1), point(5, 5))
    assert list(legal_views(config, 0, M42)) == [(1, 2), (1, 3), (2, 3)]


def test_co_located_robots_are_one_position():
    # robots 0 and 1 share a point
    config = (point(0, 0), point(0, 0), point(3, 0), point(0, 4))
    # robot 0: its twin is on its own point, so m = 2 and it sees both other points
    assert list(legal_views(config, 0, M42)) == [(2, 3)]
    # robot 2 sees the shared point once (represented by robot 0) and robot 3
    assert list(legal_views(config, 2, M42)) == [(0, 3)]
    check_view(config, 2, (1, 3), M42)  # the twin may stand for the point too
    with pytest.raises(IllegalChoice, match="share the point"):
        check_view(config, 3, (0, 1), M42)
    with pytest.raises(IllegalChoice, match="own point"):
        check_view(config, 0, (1, 2), M42)


def test_fewer_positions_than_k_are_all_shown():
    config = (point(0, 0), point(0, 0), point(0, 0), point(2, 0))
    assert list(legal_views(config, 0, M42)) == [(3,)]
    assert list(legal_views(config, 3, M42)) == [(0,)]
    with pytest.raises(IllegalChoice, match="must be shown 1"):
        check_view(config, 0, (), M42)


def test_gathered_robots_see_nothing():
    config = (point(1, 1),) * 4
    assert list(legal_views(config, 2, M42)) == [()]


def test_k_range_allows_each_size():
    m = Model("ssync", 4, (1, 3), True, None)
    config = (point(0, 0), point(1, 0), point(0, 1), point(5, 5))
    sizes = {len(v) for v in legal_views(config, 0, m)}
    assert sizes == {1, 2, 3}


@pytest.mark.parametrize(
    "view, message",
    [
        ((1,), "must be shown 2"),
        ((1, 2, 3), "must be shown 2"),
        ((0, 1), "cannot list itself"),
        ((1, 9), "does not exist"),
    ],
)
def test_illegal_views(view, message):
    config = (point(0, 0), point(1, 0), point(0, 1), point(5, 5))
    with pytest.raises(IllegalChoice, match=message):
        check_view(config, 0, view, M42)


@pytest.mark.parametrize(
    "kwargs, message",
    [
        (dict(scheduler="centralized"), "scheduler"),
        (dict(k=(0, 2)), "k must be"),
        (dict(k=(3, 2)), "k must be"),
        (dict(k=(2, 4)), "k must be"),
        (dict(delta=None), "delta"),
        (dict(delta=exact(0)), "positive"),
        (dict(agreement="x-axis"), "agreement"),
    ],
)
def test_bad_models(kwargs, message):
    args = dict(scheduler="fsync", n=4, k=(2, 2), rigid=False, delta=exact(1))
    args.update(kwargs)
    with pytest.raises(ModelError, match=message):
        Model(**args)


def test_each_view_rule_reading_gives_a_different_set_of_views():
    """Robots 0 and 1 share a point; robots 2 and 3 stand at distances 1 and 2 from it."""
    config = (point(0, 0), point(0, 0), point(1, 0), point(0, 2))

    def views(rule, k=(2, 2)):
        model = Model("fsync", 4, k, False, exact(1) / 10, "none", rule)
        return sorted(legal_views(config, 0, model))

    # Section 2: the twin on the observer's point is not another position: m = 2
    assert views("others") == [(2, 3)]
    # the twin's point is one of the positions of the other robots: K = 2 of m = 3
    assert views("own-point") == [(1, 2), (1, 3), (2, 3)]
    # "at most K": one or two of the two other positions
    assert views("at-most") == [(2,), (2, 3), (3,)]
    # K counts the observer: one other position
    assert views("k-counts-self") == [(2,), (3,)]
    # distance-based with K = 1: only the nearest other position
    assert views("distance", (1, 1)) == [(2,)]
    assert views("others", (1, 1)) == [(2,), (3,)]


def test_own_point_views_add_nothing_to_the_observation():
    from algorithms.registry import get_algorithm
    from verify.model.semantics import Move, compute

    model = Model("fsync", 4, (2, 2), False, exact(1) / 10, "none", "own-point")
    config = (point(0, 0), point(0, 0), point(4, 0), point(0, 2))
    # shown its twin and (4, 0): it perceives one other point and goes halfway there
    dest = compute(config, Move(0, (1, 2)), get_algorithm("gather42"), None, model)
    assert dest == point(2, 0)
    with pytest.raises(IllegalChoice, match="own point"):
        check_view(config, 0, (1, 2), M42)


def test_distance_rule_ties_are_the_adversarys():
    config = (point(0, 0), point(1, 0), point(0, 1), point(3, 3))
    model = Model("fsync", 4, (1, 1), False, exact(1) / 10, "none", "distance")
    assert sorted(legal_views(config, 0, model)) == [(1,), (2,)]
    with pytest.raises(IllegalChoice, match="nearest"):
        check_view(config, 0, (3,), model)
