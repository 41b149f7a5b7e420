"""Claims read on a lasso's whole infinite execution (verify/model/lasso.py, claims/infinite.py)."""

from __future__ import annotations

import dataclasses
import json
from fractions import Fraction
from pathlib import Path
from types import SimpleNamespace

from hypothesis import given
from hypothesis import strategies as st

from algorithms.field import exact
from algorithms.geometry import point
from algorithms.geometry.similarity import Similarity
from verify.claims.infinite import _leaves_lines
from verify.claims.replay import replay_file, replay_trace
from verify.model.execution import Run, run_steps
from verify.model.lasso import Lasso, first_pass_above, unroll
from verify.model.semantics import Move, Step
from verify.model.trace_reader import read_trace

ROOT = Path(__file__).resolve().parent.parent
FIG10 = ROOT / "counterexamples" / "theorem-1-8e985c382cef.json"
ASYNC_LASSO = ROOT / "counterexamples" / "lemma-1-gathers-039b72892449.json"

small = st.fractions(min_value=-20, max_value=20, max_denominator=6)


@given(small, st.fractions(min_value=Fraction(1, 4), max_value=3, max_denominator=4), small, small)
def test_first_pass_above_agrees_with_iterating(g0, a, b, c):
    """The closed form against the recurrence itself, wherever iterating can decide."""
    got = first_pass_above(exact(g0), exact(a), exact(b), exact(c))
    g, first = exact(g0), None
    for r in range(400):
        if g > c:
            first = r
            break
        g = exact(a) * g + exact(b)
    if first is not None:
        assert got == first
    elif got is not None:
        assert got >= 400  # a crossing further than iterated: check it there
        g = exact(g0)
        for _ in range(got - 1):
            g = exact(a) * g + exact(b)
        assert g <= c < exact(a) * g + exact(b)


def test_first_pass_above_far_away():
    # g grows by 1/1000 a pass from 0: it passes 10^6 at pass 10^9 + 1, found without iterating
    assert first_pass_above(exact(0), exact(1), exact(Fraction(1, 1000)), exact(10**6)) == 10**9 + 1
    # tends to the fixed point 2 from below: never above 2, above 1.999 after finitely many
    assert first_pass_above(exact(0), exact(Fraction(1, 2)), exact(1), exact(2)) is None
    assert first_pass_above(exact(0), exact(Fraction(1, 2)), exact(1), exact(Fraction(1999, 1000))) == 11


def test_unroll_matches_the_rounds_replayed():
    """A pass built from the similarity equals the round the adversary repeats, replayed."""
    trace = read_trace(FIG10)
    run = run_steps(trace)
    assert trace.loop is not None
    result = replay_trace(trace)
    assert result.loop is not None and result.loop.similarity is not None
    lasso = Lasso(trace.loop.to, 1, result.loop.similarity, trace.loop.robot_map)
    long_run = unroll(run, lasso, 3)
    # The repeated round, written out: robot robot_map[i] does what robot i did, views relabelled.
    m = trace.loop.robot_map
    steps = [trace.steps[0]]
    for _ in range(2):
        prev = steps[-1]
        steps.append(Step(tuple(Move(m[mv.robot], tuple(m[j] for j in mv.view), mv.stop) for mv in prev.moves)))
    explicit = dataclasses.replace(trace, steps=tuple(steps), states=None, loop=None)
    assert run_steps(explicit).positions == long_run.positions


def test_figure_10_breaks_lemma_6_in_its_sixth_pass():
    result = replay_file(FIG10)
    lemma6 = [v for v in result.violations if v.claim == "lemma-6"]
    # side^2 = 12 shrinks by scale^2 = 1/4 a round: 12/4^k <= 1/100 first for k = 6
    assert [(v.step, v.cycle) for v in lemma6] == [(6, (6, 1))]
    assert result.coverage is not None and result.coverage.incomplete == ()


def test_later_passes_do_not_repeat_a_violation():
    """The freeze round repeats for ever: its two violations are listed once, in pass 1."""
    result = replay_file(ROOT / "counterexamples" / "theorem-2-61c876862c76.json")
    assert result.coverage is not None and result.coverage.passes > 2  # later passes were read
    progress = [v for v in result.violations if v.claim == "lemma-7/progress"]
    assert [(v.step, v.cycle) for v in progress] == [(1, (1, 1)), (1, (1, 1))]
    assert {v.detail.split(",")[0] for v in progress} == {"robot 0", "robot 3"}


def test_round_claims_say_nothing_of_async_executions():
    result = replay_file(ASYNC_LASSO)
    assert result.valid and not [v for v in result.violations if v.claim in ("lemma-5/strict", "lemma-6")]


def test_a_rising_lasso_leaves_the_initial_lines_in_closed_form():
    """Robots that rise by 1 a pass cross the top of the initial extremal lines in time."""
    start = (point(0, 0), point(2, 0))  # the extremal lines meet at T = (1, sqrt3)
    cycle = (point(0, 0), point(2, 0))
    run = Run((start, cycle), None, (False, False))
    lasso = Lasso(0, 1, Similarity.translation(0, Fraction(1, 2)), (0, 1))
    readable, v = _leaves_lines(SimpleNamespace(initial=start), run, lasso)
    # y - sqrt3*x <= 0 for robot 0 at (0, y): y = r/2 > 0 first at r = 1, i.e. pass 2
    assert readable and v is not None
    assert v.step == 2 and v.cycle == (2, 1) and "robot 0" in v.detail
    # a loop that shrinks towards a point inside the lines never leaves them
    inward = Lasso(0, 1, Similarity(exact(Fraction(1, 2)), exact(0), False, exact(Fraction(1, 2)), exact(0)), (0, 1))
    assert _leaves_lines(SimpleNamespace(initial=start), run, inward) == (True, None)
    # a rotation is not a similarity this closed form reads: said, not guessed
    turning = Lasso(0, 1, Similarity.rotation(1), (0, 1))
    assert _leaves_lines(SimpleNamespace(initial=start), run, turning) == (False, None)


def test_replay_json_reports_coverage(tmp_path):
    data = json.loads(FIG10.read_text())
    out = replay_file(FIG10).to_json()
    assert out["infinite"] == {"passes": out["infinite"]["passes"], "complete": True, "incomplete": []}
    assert out["infinite"]["passes"] >= 7  # the sixth pass and Lemma 6's three rounds after it
    data.pop("loop")
    f = tmp_path / "no-loop.json"
    f.write_text(json.dumps(data))
    plain = replay_file(f)
    assert plain.coverage is None and all(v.claim != "lemma-6" for v in plain.violations)


def _stay(own, others, variant=None):
    return [own]


def _to_first_seen(own, others, variant=None):
    """Halfway to the first robot seen: two FSYNC robots meet at their midpoint."""
    if not others:
        return [own]
    q = others[0]
    return [type(own)((own.x + q.x) / 2, (own.y + q.y) / 2)]


def test_random_search_turns_a_repeated_configuration_into_a_lasso():
    from algorithms.field import exact as ex
    from verify.model.model import Model
    from verify.model.user_robograms import register_robogram
    from verify.searches.random_search import random_search

    model = Model("fsync", 3, (1, 1), False, ex(Fraction(1, 10)), "none")
    found = random_search("generic/gathers", register_robogram(_stay), None, 60.0, 0, max_runs=5, model=model)
    assert found.found is not None and found.found.loop is not None
    result = replay_trace(found.found)
    assert result.loop is not None and result.loop.valid and result.loop.never_gathers
    assert [v.claim for v in result.violations] == ["generic/gathers"]
    # a robogram whose runs gather leaves nothing to find
    model2 = Model("fsync", 2, (1, 1), False, ex(Fraction(1, 10)), "none")
    none = random_search("generic/gathers", register_robogram(_to_first_seen), None, 60.0, 0, max_runs=5, model=model2)
    assert none.found is None and none.stats["gathered_runs"] == 5
