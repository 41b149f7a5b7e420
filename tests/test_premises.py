"""The premises of the conditional claims: what each checker judges, counted by the searches."""

from __future__ import annotations

import json
import random
from pathlib import Path

import pytest

from algorithms.field import exact
from algorithms.geometry import Point
from tests.test_custom import run
from verify.claims.premises import PREMISES, judged, premise_note
from verify.claims.records import move_records
from verify.claims.replay import replay_file
from verify.model.execution import run_steps
from verify.model.generators import configuration, longest_sides, shrink_within
from verify.searches.random_search import random_search, shapes_for

ROOT = Path(__file__).resolve().parent.parent
TENTH = exact(1) / 10


def _files_breaking(claim: str) -> list[tuple[Path, int | None]]:
    out = []
    for path in sorted((ROOT / "counterexamples").glob("*.json")):
        result = replay_file(path)
        out += [(path, v.step) for v in result.violations if v.claim == claim]
    return out


@pytest.mark.parametrize("claim", sorted(PREMISES))
def test_every_committed_violation_of_a_conditional_claim_meets_its_premise(claim):
    """The premise is the condition under which the checker judges a state at all: every
    violation a committed file shows happens in a state that meets it."""
    premise = PREMISES[claim]
    found = _files_breaking(claim)
    assert found, f"no committed file breaks {claim}"
    for path, step in found:
        result = replay_file(path)
        delta = result.trace.model.delta
        states = (result.trace.initial, *result.states)  # state k: after k steps
        if premise.cycle is not None:  # the cycle that breaks it is one the premise speaks of
            records = move_records(result.trace, run_steps(result.trace))
            assert any(premise.cycle(states[0], r) for r in records if r.step == step), (path, step)
        elif premise.start_only:
            assert premise.holds(states[0], delta), path
        elif step is not None and step < len(states):
            # a step claim fails in step k (from state k - 1); a state claim at state k
            judged = [states[step], states[step - 1]] if step else [states[0]]
            assert any(premise.holds(c, delta) for c in judged), (path, step)


def test_the_premise_shapes_meet_the_premise_in_any_frame():
    rng = random.Random(7)
    for claim, lines in (("lemma-6/three-longest", 3), ("lemma-6/four-longest", 4)):
        shapes = shapes_for(claim)
        assert shapes is not None
        for _ in range(20):
            config = shrink_within(configuration(rng, 4, shapes), TENTH)
            assert longest_sides(config) == lines
            assert PREMISES[claim].holds(config, TENTH)
            assert not PREMISES[claim].holds(config, None)  # no delta, no premise


def test_longest_sides_counts_ties_once_per_segment():
    square = [
        Point(exact(0), exact(0)),
        Point(exact(1), exact(0)),
        Point(exact(1), exact(1)),
        Point(exact(0), exact(1)),
    ]
    assert longest_sides(square) == 2  # the two diagonals, each the hypotenuse of two triangles
    line = [Point(exact(x), exact(0)) for x in (0, 1, 3, 7)]
    assert longest_sides(line) == 3  # 0-3 (of 0,1,3), 0-7 (twice), 1-7


def test_a_search_counts_the_states_that_met_the_premise_and_says_when_none_did():
    out = random_search("lemma-6/four-longest", "gather42", None, 60, 0, max_runs=5)
    s = out.stats
    if out.found is None:
        assert 0 < s["premise_states"] <= s["states"]
    assert premise_note("lemma-6", 0, 12).startswith("vacuous: the premise (4 single robots within delta")
    assert premise_note("lemma-1/gathers", 3, 5) == (
        "the premise (the robots start collinear, not all on one point) held in 3 of the 5 starts searched"
    )


def test_lemma_6_four_longest_is_decided_from_no_files(tmp_path, monkeypatch):
    """The premise was met by none of the states the searches drew before they aimed at it;
    with start shapes that meet it, the check refutes the claim by itself."""
    monkeypatch.chdir(tmp_path)
    code, out, _ = run("check", "lemma-6/four-longest", "--dir", "mine", "--json")
    [row] = [json.loads(line) for line in out.splitlines() if line.startswith("{") and '"claim"' in line]
    assert row["verdict"] == "refuted", row
    [path] = list((tmp_path / "mine").glob("lemma-6-four-longest-*.json"))
    replayed = replay_file(path)
    assert any(v.claim == "lemma-6/four-longest" for v in replayed.violations)
    k = next(v.step for v in replayed.violations if v.claim == "lemma-6/four-longest")
    state = (replayed.trace.initial, *replayed.states)[k]
    assert PREMISES["lemma-6/four-longest"].holds(state, replayed.trace.model.delta)


def test_a_premise_about_cycles_is_counted_in_cycles_and_never_asked_of_a_state():
    """Lemma 9's extremal-apex claim judges the cycles that compute the apex (B(1.2)(ii)) of
    a robot on exactly one extremal line: the searches count those cycles."""
    premise = PREMISES["lemma-9/extremal-apex"]
    assert premise.unit == "cycles"
    with pytest.raises(TypeError, match="speaks of cycles"):
        premise.holds((Point(exact(0), exact(0)),), None)
    [path] = [p for p in sorted((ROOT / "counterexamples").glob("lemma-9-extremal-apex-*.json"))][:1]
    trace = replay_file(path).trace
    run = run_steps(trace)
    met, seen = judged(premise, trace, run, trace.model.delta)
    records = move_records(trace, run)
    assert seen == len(records) and 0 < met < seen
    assert "of the 7 cycles searched" in premise_note("lemma-9/extremal-apex", 3, 7)
