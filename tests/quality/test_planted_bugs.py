"""Hard examples are really found: bugs planted in copies of the algorithms and of the
view rule are caught by every applicable search method within a stated budget."""

from __future__ import annotations

import dataclasses

import pytest

from algorithms import gather42, golines
from algorithms.field import SQRT3
from algorithms.geometry import Point, centroid, cross, dist2, is_collinear, is_equilateral, midpoint
from algorithms.registry import ALGORITHMS
from verify.claims.registry import resolve
from verify.claims.verdict import Verdict
from verify.errors import IllegalChoice
from verify.model import views
from verify.verdicts.search import search_claim

BUDGET = 60.0  # seconds per method (a guard: each bug below is found far sooner)


def internal_robot_stays(own, others, variant=None):
    """Planted: a collinear robot strictly between the two others waits."""
    if len(others) == 2 and is_collinear(own, *others):
        (a, b) = others
        if (a.x - own.x) * (b.x - own.x) + (a.y - own.y) * (b.y - own.y) < 0:
            return (own,)
    return gather42.destinations(own, others, variant)


def equilateral_overshoot(own, others, variant=None):
    """Planted: on an equilateral triangle, jump to the reflection of itself in the centroid."""
    if len(others) == 2 and is_equilateral(own, *others):
        g = centroid(own, *others)
        return (Point(2 * g.x - own.x, 2 * g.y - own.y),)
    return gather42.destinations(own, others, variant)


def isosceles_vertex_stays(own, others, variant=None):
    """Planted: the 120-degree rule applied to every isosceles apex (the robot waits)."""
    if len(others) == 2 and not is_collinear(own, *others):
        a, b = others
        if dist2(own, a) == dist2(own, b) != dist2(a, b):
            return (own,)
    return gather42.destinations(own, others, variant)


def go_lines_at_45_degrees(own, others, variant=None):
    """Planted: Go-lines at 45 degrees (every sqrt3 slope replaced by 1)."""
    out = []
    for d in golines.destinations(own, others, variant):
        dx, dy = d.x - own.x, d.y - own.y
        if dx and dy == SQRT3 * (dx if dx > 0 else -dx):  # moved along a 60-degree Go-line
            out.append(Point(own.x + dx * SQRT3 / 3 * SQRT3, own.y + (dx if dx > 0 else -dx)))
        else:
            out.append(d)
    return tuple(out)


def collinear_two_to_one(own, others, variant=None):
    """Planted: on a line, when both points seen lie on one side and the farther is exactly
    twice as far as the nearer (a 2:1 ratio), go halfway to the nearer one instead."""
    if len(others) == 2 and cross(own, *others) == 0:
        a, b = others
        da, db = dist2(own, a), dist2(own, b)
        same_side = (a.x - own.x) * (b.x - own.x) + (a.y - own.y) * (b.y - own.y) > 0
        if same_side and (db == 4 * da or da == 4 * db):
            return (midpoint(own, a if da < db else b),)
    return gather42.destinations(own, others, variant)


def scalene_shortest_side(own, others, variant=None):
    """Planted: in a scalene triangle whose first shown point is the nearer, go to the
    midpoint of the shortest side instead of the longest."""
    if len(others) == 2 and cross(own, *others) != 0:
        a, b = others
        da, db, dab = dist2(own, a), dist2(own, b), dist2(a, b)
        if da != db and da != dab and db != dab and da < db:
            return (midpoint(own, a) if da < dab else midpoint(a, b),)
    return gather42.destinations(own, others, variant)


def _plant(monkeypatch, algorithm, robogram):
    monkeypatch.setitem(ALGORITHMS, algorithm, dataclasses.replace(ALGORITHMS[algorithm], robogram=robogram))
    # a fresh process loads the real algorithm, not the one planted here: like a robogram
    # registered in this process only, the planted one cannot be replayed there
    def here_only(*args: object, **kwargs: object) -> tuple[None, str]:
        return None, "the planted robogram lives in this process only"

    for where in ("verify.verdicts.evidence", "verify.verdicts.lasso", "verify.scale.split_search"):
        monkeypatch.setattr(f"{where}.fresh_replay", here_only)


CASES = [
    ("gather42", internal_robot_stays, "lemma-1/same-midpoint", ("random", "hypothesis", "exhaustive")),
    ("gather42", equilateral_overshoot, "hull", ("random", "hypothesis", "exhaustive")),
    ("gather42", isosceles_vertex_stays, "lemma-5/strict", ("smt",)),
    ("golines", go_lines_at_45_degrees, "lemma-7/go-lines", ("random", "hypothesis", "exhaustive")),
]


@pytest.mark.parametrize(
    "algorithm, robogram, claim, method",
    [(a, r, c, m) for a, r, c, methods in CASES for m in methods],
    ids=lambda x: getattr(x, "__name__", str(x)),
)
def test_a_planted_bug_is_found(monkeypatch, tmp_path, algorithm, robogram, claim, method):
    _plant(monkeypatch, algorithm, robogram)
    [target] = resolve(claim)
    # the first variant is enough: the planted bug is in what every variant shares
    target = dataclasses.replace(target, variants=target.variants[:1])
    results = search_claim(target, method, BUDGET, seed=0, folder=tmp_path, save=False)
    assert results and results[0].verdict is Verdict.REFUTED, results[0].evidence


@pytest.mark.parametrize("claim, method", [("hull", "random"), ("lemma-5/strict", "exhaustive")])
def test_the_correct_algorithm_is_not_refuted_where_the_planted_one_is(tmp_path, claim, method):
    [target] = resolve(claim)
    [r] = search_claim(target, method, 3.0, seed=0, folder=tmp_path, save=False)
    assert r.verdict is Verdict.NOT_REFUTED


def test_a_view_rule_off_by_one_is_caught_by_the_independent_check(monkeypatch, tmp_path):
    real = views.legal_view_sizes

    def one_more(m, model):
        return {s + 1 for s in real(m, model)}

    # the adversary's enumeration is wrong; the model's own check of every view is not
    monkeypatch.setattr(
        "verify.searches.explore.legal_views", lambda config, i, model: _wrong_views(config, i, model, one_more)
    )
    [target] = resolve("theorem-1")
    with pytest.raises(IllegalChoice, match="must be shown"):
        search_claim(target, "exhaustive", 5.0, seed=0, folder=tmp_path, save=False)


def _wrong_views(config, i, model, sizes):
    from itertools import combinations

    where = views.positions_seen_by(config, i)
    reps = sorted(min(r) for r in where.values())
    for size in sorted(sizes(len(reps), model)):
        yield from combinations(reps, min(size, len(reps) + 1))


def test_a_planted_bug_turns_the_per_cycle_proof_into_a_replaying_refutation(monkeypatch, tmp_path):
    """Lemma 7's Go-line claim holds per cycle for Algorithm 2's intended texts (for every N:
    tests/test_lemma7_every_n.py; here the bounded proof, the first step of it); with Go-lines
    at 45 degrees the proof's z3 query has a model, which becomes an execution that replays."""
    from verify.claims.replay import replay_file
    from verify.proofs.bounded_n import prove_per_cycle
    from verify.verdicts.check import check_claim

    [target] = resolve("lemma-7/go-lines")
    assert prove_per_cycle(target.id, "golines", "intended-pseudocode").status == "proved"
    _plant(monkeypatch, "golines", go_lines_at_45_degrees)
    results = check_claim(target, folder=tmp_path)
    assert all(r.verdict is Verdict.REFUTED for r in results), [r.evidence for r in results]
    assert (results[0].found_by or "").startswith("symbolic execution and z3, per-cycle")
    replayed = replay_file(tmp_path / results[0].counterexample.split("/")[-1])
    assert replayed.valid and any(v.claim == "lemma-7/go-lines" for v in replayed.violations)


def test_a_planted_bug_turns_the_ranking_proof_into_a_replaying_refutation(monkeypatch, tmp_path):
    """Collinear robots gather (Lemma 1) is proved by the ranking argument; when an extreme
    robot of a collinear view waits, step 3 has a model, and the search that runs instead
    finds an execution that never gathers, which replays."""
    from tests.test_ranking import extreme_waits
    from verify.claims.replay import replay_file
    from verify.verdicts.check import check_claim

    [target] = resolve("lemma-1/gathers")
    [proved] = check_claim(target, folder=tmp_path, save=False)
    assert proved.verdict is Verdict.PROVED and proved.method.startswith("ranking argument")
    _plant(monkeypatch, "gather42", extreme_waits)
    [refuted] = check_claim(target, folder=tmp_path)
    assert refuted.verdict is Verdict.REFUTED and refuted.counterexample, refuted.evidence
    replayed = replay_file(tmp_path / refuted.counterexample.split("/")[-1])
    assert replayed.valid and any(v.claim == "lemma-1/gathers" for v in replayed.violations)


def test_a_planted_bug_turns_the_strict_span_proof_into_a_replaying_refutation(monkeypatch, tmp_path):
    """Lemma 5's strict reading is proved (no two robots at distance G both stay); when every
    isosceles apex waits, z3 finds two such robots, and its model is a round that replays."""
    from verify.claims.replay import replay_file
    from verify.verdicts.check import check_claim

    [target] = resolve("lemma-5/strict")
    [proved] = check_claim(target, folder=tmp_path, save=False)
    assert proved.verdict is Verdict.PROVED and "unsat for z3 and for cvc5" in proved.evidence
    _plant(monkeypatch, "gather42", isosceles_vertex_stays)
    [refuted] = check_claim(target, folder=tmp_path)
    assert refuted.verdict is Verdict.REFUTED and (refuted.found_by or "").startswith("symbolic execution and z3")
    replayed = replay_file(tmp_path / refuted.counterexample.split("/")[-1])
    assert replayed.valid and any(v.claim == "lemma-5/strict" for v in replayed.violations)


def test_a_planted_2_to_1_branch_turns_the_collinear_proof_into_a_replaying_refutation(monkeypatch, tmp_path):
    """Lemma 1's first part is decided from the robogram's code, not at fixed positions: a
    collinear branch that changes at a 2:1 distance ratio (which the positions 0, 1, 4, 13 do
    not have) gives z3 a model, four robots with four destinations, which replays."""
    from verify.claims.replay import replay_file
    from verify.verdicts.check import check_claim

    [target] = resolve("lemma-1/same-midpoint")
    [proved] = check_claim(target, folder=tmp_path, save=False)
    assert proved.verdict is Verdict.PROVED and proved.method.startswith("symbolic execution and z3")
    assert "37 queries, each unsat" in proved.evidence
    _plant(monkeypatch, "gather42", collinear_two_to_one)
    [refuted] = check_claim(target, folder=tmp_path)
    assert refuted.verdict is Verdict.REFUTED and refuted.counterexample, refuted.evidence
    assert (refuted.found_by or refuted.method).startswith("symbolic execution and z3")
    replayed = replay_file(tmp_path / refuted.counterexample.split("/")[-1])
    [hit] = [v for v in replayed.violations if v.claim == "lemma-1/same-midpoint"]
    assert replayed.valid and hit.detail == "collinear robots compute pairwise different destinations"


def test_lemma_4_rests_on_its_premise_decided_from_the_code():
    from verify.verdicts.check import check_claim

    [target] = resolve("lemma-4/scalene")
    [proved] = check_claim(target, save=False)
    assert proved.verdict is Verdict.PROVED, proved.evidence
    assert "(1) the premise, decided from the robogram's code" in proved.evidence
    assert proved.stats["premise_queries"] == 36 and proved.stats["split_queries"] == 30


def test_a_planted_scalene_bug_turns_lemma_4_into_a_replaying_refutation(monkeypatch, tmp_path):
    """A scalene branch that goes to the midpoint of the shortest side for one order of the
    points shown breaks the premise of Lemma 4's case split; z3's model of the broken premise,
    extended by a fourth point, is a round with four different destinations, which replays."""
    from verify.claims.replay import replay_file
    from verify.verdicts.check import check_claim
    from verify.verdicts.proved import smt_check

    [target] = resolve("lemma-4/scalene")
    _plant(monkeypatch, "gather42", scalene_shortest_side)
    [checked] = check_claim(target, folder=tmp_path, save=False)
    assert checked.verdict is Verdict.REFUTED, checked.evidence
    saved = smt_check(target, "pseudocode", 60.0, "verify check lemma-4/scalene", tmp_path, True)
    assert saved.verdict is Verdict.REFUTED and saved.counterexample, saved.evidence
    replayed = replay_file(tmp_path / saved.counterexample.split("/")[-1])
    [hit] = [v for v in replayed.violations if v.claim == "lemma-4/scalene"]
    assert replayed.valid and hit.detail == "no two robots compute the same destination"
