"""The whole adversary in the exhaustive and Hypothesis searches: the frames the model
allows, stops at exactly delta travelled, Pythagorean and 30-60-90 start shapes, and the
premise counts of the Hypothesis search."""

from __future__ import annotations

import dataclasses
import functools
import itertools
import random
import time
from fractions import Fraction

from hypothesis import HealthCheck, Phase, find, given, settings
from hypothesis import strategies as st

from algorithms.field import QSqrt3, exact
from algorithms.geometry import Point, dist2
from algorithms.registry import get_algorithm
from verify.claims.registry import resolve
from verify.claims.replay import replay_file, replay_trace
from verify.model.generators import SHAPES, configuration
from verify.model.model import Model
from verify.model.semantics import Step, apply_step
from verify.model.trace import Trace, save_trace
from verify.model.user_robograms import load_user_algorithm
from verify.searches.choices import PROBE_FRAMES, delta_stop, frame_words, probe_frames
from verify.searches.explore import _move_options, explore
from verify.searches.hypothesis_search import hypothesis_search
from verify.searches.strategies import configurations, executions, frames

TENTH = exact(Fraction(1, 10))
STOPS = Model("fsync", 4, (2, 2), False, TENTH)
LEFT_HANDED = "tests.quality.adversary_robograms:freezes_on_left_handed_345"
TRIANGLE = (Point(exact(0), exact(0)), Point(exact(3), exact(0)), Point(exact(0), exact(4)))


def _sides(a, b, c):
    return sorted((dist2(a, b), dist2(b, c), dist2(a, c)))


def _has_triangle(config, ratios):
    """Three of the robots whose squared sides are in the ratios given (smallest first)."""
    for tri in itertools.combinations(config, 3):
        s = _sides(*tri)
        if s[0] and all(ratios[-1] * x == r * s[-1] for x, r in zip(s, ratios, strict=True)):
            return True
    return False


PYTHAGOREAN_RATIOS = [(9, 16, 25), (25, 144, 169), (64, 225, 289)]


# -- frames -----------------------------------------------------------------------------


def test_the_probe_frames_are_in_the_model_s_frame_group():
    free = Model("fsync", 4, (2, 2), True, None)
    y_axis = dataclasses.replace(free, agreement="y-axis")
    assert probe_frames(free)[0] is None and len(probe_frames(free)) == 4
    assert any(f is not None and f.mirror for f in probe_frames(free))
    assert all(f is None or y_axis.admits_frame(f) for f in probe_frames(y_axis))
    assert len(probe_frames(y_axis)) == 3 and any(f is not None and f.mirror for f in probe_frames(y_axis))
    # the rotations are not y-preserving, so the y-axis agreement has none of them
    assert not any(y_axis.admits_frame(f) for _, f in PROBE_FRAMES["none"] if not f.mirror)
    assert "the mirror image, a 90-degree rotation or the 3-4-5 rotation scaled by 5" in frame_words(free)
    assert "the mirror in x or the scale by 5" in frame_words(y_axis)
    assert frame_words(free, (None,)) == "global axes"


def test_a_frame_invariant_robogram_gets_no_more_choices_from_the_frames():
    """The paper's robograms give the same global destinations in every frame of their
    group: the probe frames add a robogram call each, and no choice."""
    rng = random.Random(3)
    for algorithm, variant, model in (
        ("gather42", None, STOPS),
        ("golines", "intended-prose", Model("ssync", 4, (1, 2), False, TENTH, "y-axis")),
    ):
        alg = get_algorithm(algorithm)
        for _ in range(6):
            config = configuration(rng, 4)
            for i in range(4):
                plain = _move_options(config, i, model, alg, variant, (exact(Fraction(1, 2)),))
                framed = _move_options(
                    config, i, model, alg, variant, (exact(Fraction(1, 2)),), frames=probe_frames(model)
                )
                assert framed == plain


def test_a_frame_that_gives_another_destination_is_a_legal_choice_ending_where_the_search_says():
    alg = load_user_algorithm(LEFT_HANDED)
    model = Model("ssync", 3, (2, 2), True, None)
    for i in range(3):
        plain = _move_options(TRIANGLE, i, model, alg, None, ())
        framed = _move_options(TRIANGLE, i, model, alg, None, (), frames=probe_frames(model))
        assert len(plain) == 1 and len(framed) == 2  # it stays in one handedness, moves in the other
        assert len({end for end, _ in framed}) == 2  # the frames that agree are one choice
        for end, move in framed:
            after = apply_step(TRIANGLE, Step((move,)), alg, None, model)
            assert after.config[i] == end


# -- stops at exactly delta -------------------------------------------------------------


def test_a_stop_at_delta_travels_exactly_delta_and_extends_the_field_only_when_needed():
    own = Point(exact(0), exact(0))
    lam = delta_stop(own, Point(exact(3), exact(4)), STOPS)  # |move| = 5: rational
    assert type(lam) is QSqrt3 and lam == exact(Fraction(1, 50))
    lam = delta_stop(own, Point(exact(1), exact(1)), STOPS)  # |move| = sqrt 2: an extension
    assert type(lam) is not QSqrt3
    end = Point(lam * 1, lam * 1)
    assert dist2(own, end) == TENTH * TENTH
    assert delta_stop(own, Point(TENTH, exact(0)), STOPS) is None  # exactly delta away: no stop short
    assert delta_stop(own, Point(exact(1), exact(1)), dataclasses.replace(STOPS, rigid=True)) is None


def test_the_search_offers_stops_at_delta_and_they_are_legal():
    alg = get_algorithm("gather42")
    config = (
        Point(exact(0), exact(0)),
        Point(exact(4), exact(1)),
        Point(exact(1), exact(3)),
        Point(exact(3), exact(2)),
    )
    model = dataclasses.replace(STOPS, scheduler="ssync")
    half = exact(Fraction(1, 2))
    moves = _move_options(config, 0, model, alg, None, (half,), at_delta=True)
    at = [(end, m) for end, m in moves if m.stop not in (1, half)]
    assert at and len(at) == sum(1 for _, m in moves if m.stop == 1)  # one for each move longer than delta
    for end, m in at:
        assert dist2(config[0], end) == TENTH * TENTH
        assert apply_step(config, Step((m,)), alg, None, model).config[0] == end


def test_an_explored_execution_adjoins_one_square_root_at_most(tmp_path):
    """Every execution the search explores with stops at delta has at most one stop outside
    Q(sqrt3); one that has it saves to a file with a field, which replays exactly."""
    three = dataclasses.replace(STOPS, n=3)
    config = (Point(exact(0), exact(0)), Point(exact(4), exact(1)), Point(exact(1), exact(3)))
    seen: list[Trace] = []

    def record(trace, run):
        seen.append(trace)
        return False

    out = explore("gather42", None, three, config, 2, time.monotonic() + 600, "hull", record, at_delta=True)
    assert out.found is None and seen
    irrational = [sum(type(m.stop) is not QSqrt3 for s in t.steps for m in s.moves) for t in seen]
    assert max(irrational) == 1 and any(k == 1 and len(t.steps) == 2 for t, k in zip(seen, irrational, strict=True))
    one = next(t for t, k in zip(seen, irrational, strict=True) if k and len(t.steps) == 2)
    path = tmp_path / "at-delta.json"
    save_trace(dataclasses.replace(one, claim=None), path)
    assert '"field"' in path.read_text()
    replayed = replay_file(path)
    assert replayed.valid and len(replayed.states) == 2
    # without the stops at delta the same search computes fewer configurations
    with_delta = explore("gather42", None, three, config, 2, time.monotonic() + 600, at_delta=True)
    without = explore("gather42", None, three, config, 2, time.monotonic() + 600)
    assert without.computed < with_delta.computed


# -- start shapes -----------------------------------------------------------------------


def test_the_generated_starts_have_pythagorean_and_30_60_90_triangles():
    assert {"pythagorean", "30-60-90", "isosceles", "collinear"} <= set(SHAPES)
    rng = random.Random(0)
    for _ in range(30):
        config = configuration(rng, 4, ("pythagorean",))
        assert any(_has_triangle(config, r) for r in PYTHAGOREAN_RATIOS)
        assert _has_triangle(configuration(rng, 4, ("30-60-90",)), (1, 3, 4))
    starts = [configuration(rng, 3, ("pythagorean",)) for _ in range(40)]
    assert sum(_has_triangle(c, (9, 16, 25)) for c in starts) >= 10  # 3-4-5 half the time


@settings(max_examples=30, suppress_health_check=list(HealthCheck), deadline=None)
@given(configurations(n=4, shapes=("pythagorean",)), configurations(n=4, shapes=("30-60-90",)))
def test_the_configurations_strategy_draws_them_too(pyth, thirty):
    assert any(_has_triangle(pyth, r) for r in PYTHAGOREAN_RATIOS)
    assert _has_triangle(thirty, (1, 3, 4))


# -- the Hypothesis strategies ----------------------------------------------------------


@settings(max_examples=40, deadline=None)
@given(st.data())
def test_the_frames_strategy_keeps_to_the_agreement(data):
    for agreement in ("none", "y-axis"):
        model = dataclasses.replace(STOPS, agreement=agreement)
        f = data.draw(frames(model))
        assert f is None or (model.admits_frame(f) and not f.tx and not f.ty)


def test_hypothesis_draws_mirrored_frames_and_stops_at_delta_that_replay():
    # the first example found (shrinking it would replay many executions in an extended field)
    quiet = settings(
        max_examples=2000,
        database=None,
        deadline=None,
        suppress_health_check=list(HealthCheck),
        phases=[Phase.generate],
    )
    strategy = executions("gather42", STOPS, max_rounds=3)
    mirrored = find(
        strategy,
        lambda t: any(m.frame is not None and m.frame.mirror for s in t.steps for m in s.moves),
        settings=quiet,
        random=random.Random(0),
    )
    assert replay_trace(mirrored).valid
    at_delta = find(
        strategy,
        lambda t: any(type(m.stop) is not QSqrt3 for s in t.steps for m in s.moves),
        settings=quiet,
        random=random.Random(0),
    )
    replayed = replay_trace(at_delta)
    assert replayed.valid
    assert sum(type(m.stop) is not QSqrt3 for s in at_delta.steps for m in s.moves) == 1


# -- the Hypothesis search counts the premise -------------------------------------------


def test_the_hypothesis_search_counts_the_states_that_met_the_premise_and_is_seeded():
    one = hypothesis_search("lemma-1/same-midpoint", "gather42", None, 600, 0, max_examples=15)
    two = hypothesis_search("lemma-1/same-midpoint", "gather42", None, 600, 0, max_examples=15)
    assert one.found is None and 0 < one.stats["premise_states"] <= one.stats["states"]
    drop = ("seconds",)
    assert {k: v for k, v in one.stats.items() if k not in drop} == {
        k: v for k, v in two.stats.items() if k not in drop
    }
    none = hypothesis_search("hull", "gather42", None, 600, 0, max_examples=3)
    assert "premise_states" not in none.stats  # an unconditional claim has no premise


def test_a_bounded_hypothesis_verdict_says_how_many_states_met_the_premise(tmp_path, monkeypatch):
    from verify.verdicts import bounded

    monkeypatch.setattr(bounded, "hypothesis_search", functools.partial(hypothesis_search, max_examples=20))
    [claim] = resolve("lemma-1/same-midpoint")
    r = bounded.hypothesis_verdict(claim, "pseudocode", 600.0, 0, tmp_path, False, "cmd")
    assert r.verdict.value == "not-refuted", r.evidence
    s = r.stats
    assert 0 < s["premise_states"] <= s["states"]
    assert f"held in {s['premise_states']} of the {s['states']} states searched" in r.evidence


# -- the exhaustive search's evidence ---------------------------------------------------


def test_the_exhaustive_evidence_names_the_frames_and_the_stops_at_delta(monkeypatch, tmp_path):
    from verify.verdicts import exhaustive

    [claim] = resolve("theorem-2")
    rigid = exhaustive.explore_verdict(
        claim, "intended-prose", 600.0, 0, tmp_path, False, "cmd", 1, ("async", "others", True), (), starts=3
    )
    assert rigid.stats["starts"] == 3
    assert "each robot's frame the global axes or the mirror in x or the scale by 5" in rigid.evidence
    [claim] = resolve("hull")
    half = (exact(Fraction(1, 2)),)
    exactly = exhaustive.explore_verdict(
        claim, None, 600.0, 0, tmp_path, False, "cmd", 1, ("fsync", "others", False), half, None, True, 2, 400
    )
    assert exactly.verdict.value == "not-refuted", exactly.evidence
    assert "or at exactly delta travelled (by one robot of one round of an execution at most" in exactly.evidence
    assert "the mirror image, a 90-degree rotation or the 3-4-5 rotation scaled by 5" in exactly.evidence
    assert exactly.stats["starts"] == 2 and exactly.stats["configurations_computed"] <= 400


def test_the_exhaustive_search_is_reproducible():
    rng = random.Random(5)
    starts = [configuration(rng, 4) for _ in range(3)]
    runs = [
        [
            dataclasses.astuple(
                explore(
                    "gather42",
                    None,
                    STOPS,
                    c,
                    2,
                    time.monotonic() + 600,
                    "theorem-1",
                    stops=(exact(Fraction(1, 2)),),
                    max_work=300,
                )
            )
            for c in starts
        ]
        for _ in range(2)
    ]
    assert runs[0] == runs[1]


def test_hypothesis_asynchronous_robots_advance_to_exactly_delta_and_replay():
    from verify.model.asynchrony import Look, MoveTo
    from verify.searches.strategies import async_executions

    model = Model("async", 4, (1, 2), False, TENTH, "y-axis")
    quiet = settings(
        max_examples=2000,
        database=None,
        deadline=None,
        suppress_health_check=list(HealthCheck),
        phases=[Phase.generate],
    )
    strategy = async_executions("golines", model, "intended-prose", max_events=30)

    quarters = {exact(Fraction(k, 4)) for k in (1, 2, 3, 4)}

    def advances_to_delta(trace):  # the advances are quarters of the way, or exactly delta
        return any(isinstance(e, MoveTo) and e.to not in quarters for e in trace.events)

    found = find(strategy, advances_to_delta, settings=quiet, random=random.Random(0))
    replayed = replay_trace(found)
    assert replayed.valid
    positions = [found.initial, *replayed.states]  # after each event
    start: dict[int, Point] = {}
    at_delta = 0
    for e, before, after in zip(found.events, positions, positions[1:], strict=False):
        if isinstance(e, Look):
            start[e.robot] = before[e.robot]
        elif isinstance(e, MoveTo) and e.to not in quarters:  # exactly delta from where it looked
            assert dist2(start[e.robot], after[e.robot]) == TENTH * TENTH
            at_delta += 1
    assert at_delta
