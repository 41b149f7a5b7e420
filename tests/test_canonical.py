"""The integer canonical forms and the fast relabellings the exhaustive search uses agree
with their definitions: the value form of verify.searches.explore.canonical_key, and
every permutation under which a similarity of the model's group maps one configuration
onto the other."""

from __future__ import annotations

import itertools

from hypothesis import given
from hypothesis import strategies as st

from algorithms.field import SQRT3, exact
from algorithms.geometry import Point, Similarity, point
from algorithms.geometry.canonical import similarity_key, sized_key
from algorithms.geometry.measurement import diameter2
from verify.model.loops import find_similarity
from verify.model.model import Model
from verify.searches.explore import canonical_key, robot_maps
from verify.searches.strategies import configurations, points, similarities

FREE = Model("fsync", 4, (2, 2), True, None)
UPRIGHT = Model("ssync", 4, (1, 2), True, None, "y-axis")


def _mixed(draw_from: tuple[Point, ...], picks: list[int]) -> tuple[Point, ...]:
    """A configuration on some of the given points (co-located robots, repeated shapes)."""
    return tuple(draw_from[i % len(draw_from)] for i in picks)


configs = st.one_of(
    configurations(),
    configurations(y_axis=True),
    st.builds(_mixed, st.tuples(points(), points(), points()), st.lists(st.integers(0, 2), min_size=2, max_size=5)),
)


@given(configs, configs, st.sampled_from(["none", "y-axis"]))
def test_the_integer_form_identifies_what_the_value_form_identifies(a, b, agreement):
    assert (similarity_key(a, agreement) == similarity_key(b, agreement)) == (
        canonical_key(a, agreement) == canonical_key(b, agreement)
    )


@given(configs, similarities(), st.permutations(range(5)))
def test_the_integer_form_is_invariant_under_the_group(config, s, perm):
    moved = tuple(s.apply(config[i]) for i in perm if i < len(config))
    assert similarity_key(moved) == similarity_key(config)
    assert canonical_key(moved) == canonical_key(config)


@given(configs, similarities(y_axis=True))
def test_sized_forms_tell_sizes_apart(config, s):
    moved = tuple(s.apply(p) for p in config)
    key, size = sized_key(config)
    moved_key, moved_size = sized_key(moved)
    assert key == moved_key
    assert (size == moved_size) == (diameter2(config) == diameter2(moved))
    p, q, d = size
    assert (exact(p) + exact(q) * SQRT3) / d == diameter2(config)


def test_forms_of_named_shapes():
    square = (point(0, 0), point(1, 0), point(1, 1), point(0, 1))
    kite = (point(0, 0), point(2, 0), point(1, 1), point(1, -3))
    turned = tuple(Similarity.rotation(1).apply(p) for p in square)
    assert similarity_key(square) == similarity_key(turned)
    assert similarity_key(square, "y-axis") != similarity_key(turned, "y-axis")
    assert similarity_key(square) != similarity_key(kite)
    doubled = (point(0, 0), point(0, 0), point(1, 0), point(2, 0))
    assert similarity_key(doubled) != similarity_key((point(0, 0), point(1, 0), point(1, 0), point(2, 0)))
    assert similarity_key((point(3, 3),) * 4) == similarity_key((point(-1, 5),) * 4)


def _every_map(base, final, model):
    for perm in itertools.permutations(range(len(base))):
        if find_similarity(base, final, perm, model) is not None:
            yield perm


@given(configs, similarities(), st.randoms(use_true_random=False), st.sampled_from([FREE, UPRIGHT]))
def test_relabellings_are_exactly_those_of_a_similarity(config, s, rng, model):
    config = config[:4] if len(config) >= 4 else config + config[:1] * (4 - len(config))
    final = [s.apply(p) for p in config]
    rng.shuffle(final)
    final = tuple(final)
    assert list(robot_maps(config, final, model)) == list(_every_map(config, final, model))
