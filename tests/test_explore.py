"""Exhaustive search modulo similarity: canonical forms, lasso detection, verify search."""

from __future__ import annotations

import dataclasses
import io
import json
import time

from hypothesis import given
from hypothesis import strategies as st

from algorithms.field import SQRT3, exact
from algorithms.geometry import Point, Similarity, point
from tests.strategies import configurations, points, similarities
from verify.claims.replay import replay_trace
from verify.cli.main import main
from verify.model.model import Model
from verify.model.semantics import Step, apply_step
from verify.searches.explore import canonical_key, explore

RIGID = Model("fsync", 4, (2, 2), True, None)
FIG10 = (point(2, 0), Point(exact(-1), SQRT3), Point(exact(-1), -SQRT3), point(0, 0))


@given(configurations(), similarities(), st.permutations(range(4)))
def test_canonical_key_is_invariant_under_similarity_and_relabelling(config, s, perm):
    moved = tuple(s.apply(config[i]) for i in perm)
    assert canonical_key(moved) == canonical_key(config)


@given(
    configurations(),
    st.fractions(min_value=1, max_value=9, max_denominator=5),
    st.booleans(),
    points(),
    st.permutations(range(4)),
)
def test_y_axis_key_is_invariant_under_y_preserving_maps(config, scale, mirror, t, perm):
    s = Similarity(exact(-scale if mirror else scale), exact(0), mirror, t.x, t.y)
    moved = tuple(s.apply(config[i]) for i in perm)
    assert canonical_key(moved, "y-axis") == canonical_key(config, "y-axis")


def test_canonical_key_separates_shapes():
    square = (point(0, 0), point(1, 0), point(1, 1), point(0, 1))
    kite = (point(0, 0), point(2, 0), point(1, 1), point(1, -3))
    assert canonical_key(square) != canonical_key(kite)
    # a rotation is not y-preserving: the keys under y-axis agreement differ
    turned = tuple(Similarity.rotation(1).apply(p) for p in kite)
    assert canonical_key(turned) == canonical_key(kite)
    assert canonical_key(turned, "y-axis") != canonical_key(kite, "y-axis")
    # multiplicities count
    assert canonical_key((point(0, 0), point(0, 0), point(1, 0), point(2, 0))) != canonical_key(
        (point(0, 0), point(1, 0), point(1, 0), point(2, 0))
    )


def test_exhaustive_search_finds_the_figure_10_lasso():
    out = explore("gather42", None, RIGID, FIG10, 3, time.monotonic() + 30, "theorem-1")
    assert out.found is not None and out.found.loop is not None
    r = replay_trace(out.found)
    assert r.valid and r.loop.valid and r.loop.never_gathers
    assert any(v.claim == "theorem-1" for v in r.violations)


def test_exhaustive_search_reports_what_it_explored():
    # from a square every view gives an isosceles right triangle: all robots go to the centre
    square = (point(0, 0), point(4, 0), point(4, 4), point(0, 4))
    out = explore("gather42", None, RIGID, square, 2, time.monotonic() + 30)
    assert out.found is None and out.complete and out.states == 81 and out.distinct == 1
    quad = (point(0, 0), point(7, 1), point(3, 5), point(2, 2))
    out = explore("gather42", None, RIGID, quad, 2, time.monotonic() + 30)
    assert out.found is None and out.complete and out.states > 81 and out.distinct > 2 and out.depth == 1


def test_search_command(tmp_path):
    out, err = io.StringIO(), io.StringIO()
    code = main(
        ["search", "lemma-3", "--method", "exhaustive", "--budget", "600", "--dir", str(tmp_path), "--json"],
        out,
        err,
    )
    assert code == 0
    [obj] = [json.loads(line) for line in out.getvalue().splitlines()]
    assert obj["verdict"] == "refuted" and obj["counterexample"]
    out = io.StringIO()
    assert main(["search", "lemma-2", "--method", "random"], out, io.StringIO()) == 0
    assert "no random search applies" in out.getvalue()


def test_search_under_another_reading_of_the_model(tmp_path):
    out = io.StringIO()
    code = main(
        [
            "search",
            "lemma-1/gathers",
            "--model",
            "at-most",
            "--method",
            "exhaustive",
            "--budget",
            "600",
            "--dir",
            str(tmp_path),
            "--json",
        ],
        out,
        io.StringIO(),
    )
    assert code == 0
    [obj] = [json.loads(line) for line in out.getvalue().splitlines()]
    assert obj["model"] == "at-most" and obj["verdict"] == "refuted"
    err = io.StringIO()
    assert main(["search", "hull", "--model", "nope"], io.StringIO(), err) == 2
    assert "no reading 'nope'" in err.getvalue()


def test_stop_fractions_are_offered_only_where_they_travel_at_least_delta():
    from fractions import Fraction

    from algorithms.registry import get_algorithm
    from verify.searches.explore import _move_options

    model = Model("fsync", 4, (2, 2), False, exact(Fraction(1, 10)))
    half = exact(Fraction(1, 2))
    big = (point(0, 0), point(4, 0), point(1, 3), point(3, 2))
    small = tuple(point(p.x / 100, p.y / 100) for p in big)
    alg = get_algorithm("gather42")
    for config, expect_partial in ((big, True), (small, False)):
        moves = _move_options(config, 0, model, alg, None, (half,))
        partial = [(end, m) for end, m in moves if m.stop != 1]
        assert bool(partial) is expect_partial
        for end, m in moves:  # each is a legal move of the model: the round applies, and ends there
            after = apply_step(config, Step((m,)), alg, None, dataclasses.replace(model, scheduler="ssync"))
            assert after.config[0] == end and after.config[1:] == config[1:]
    rigid = dataclasses.replace(model, rigid=True, delta=None)
    assert all(m.stop == 1 for _, m in _move_options(big, 0, rigid, alg, None, (half,)))


def _deepening(monkeypatch, tmp_path, work, starts=12):
    """explore_verdict on theorem-2 (intended prose, rigid SSYNC rounds) with small bounds."""
    from verify.claims.registry import resolve
    from verify.verdicts import exhaustive

    monkeypatch.setattr(exhaustive, "EXPLORE_WORK", work)
    monkeypatch.setattr(exhaustive, "EXPLORE_STARTS", starts)
    [claim] = resolve("theorem-2")
    return exhaustive.explore_verdict(
        claim, "intended-prose", 600.0, 0, tmp_path, False, "cmd", 6, ("async", "others", True), ()
    )


def test_the_work_bound_leaves_every_start_searched_to_the_same_depth(monkeypatch, tmp_path):
    # Deepening a round at a time over all the starts: with little work, every start is
    # searched to one round or more, and at most the starts of the last pass a round deeper.
    tiny = _deepening(monkeypatch, tmp_path, 100, starts=6)
    assert tiny.stats["depth_of_every_start"] == 0
    assert f"{tiny.stats['starts_one_round_deeper']} of them to 1 round, the others not at all" in tiny.evidence
    small = _deepening(monkeypatch, tmp_path, 1500, starts=6)
    large = _deepening(monkeypatch, tmp_path, 30000, starts=6)
    for result, work in ((small, 1500), (large, 30000)):
        s = result.stats
        assert result.verdict.value == "not-refuted" and s["starts"] == 6
        assert s["configurations_computed"] <= work and s["depth_of_every_start"] >= 1
        assert 0 <= s["starts_one_round_deeper"] < 6
        assert f"every one to {s['depth_of_every_start']} round" in result.evidence
    assert large.stats["depth_of_every_start"] > small.stats["depth_of_every_start"]
    assert large.stats["canonical_states"] > small.stats["canonical_states"]


def test_every_start_is_searched_as_deep_as_the_evidence_says(monkeypatch, tmp_path):
    # Each start searched alone to the depth the evidence gives finishes within the work
    # the whole search spent (so the search did reach it from every start).
    from verify.claims.registry import resolve
    from verify.model.generators import SHAPES, configuration
    from verify.searches.random_search import shapes_for
    from verify.verdicts.exhaustive import explore_model

    result = _deepening(monkeypatch, tmp_path, 1500, starts=6)
    full = result.stats["depth_of_every_start"]
    [claim] = resolve("theorem-2")
    rng = __import__("random").Random("theorem-2/0")
    model = explore_model("golines", ("async", "others", True), ())
    total = 0
    for _ in range(6):
        start = configuration(rng, 4, shapes_for("theorem-2") or SHAPES)
        out = explore("golines", "intended-prose", model, start, full, time.monotonic() + 600, claim.id)
        total += out.computed
    assert total <= result.stats["configurations_computed"]
