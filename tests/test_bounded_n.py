"""Proofs for every N up to a bound (verify/proofs/bounded_n.py): Lemma 7's per-cycle claims."""

from __future__ import annotations

import dataclasses
import json

import pytest

from algorithms import golines
from algorithms.geometry import Point
from algorithms.registry import USER_ALGORITHMS, AlgorithmSpec, get_algorithm, register_user_algorithm
from verify.claims.registry import claims_named
from verify.claims.verdict import Verdict
from verify.cli.main import main
from verify.proofs.bounded_n import prove_per_cycle
from verify.proofs.paths_z3 import z3_feasible
from verify.proofs.symbolic import cross_check, robogram_paths
from verify.verdicts.proved import per_cycle_proof


def test_algorithm_2_is_followed_symbolically_with_z3_ruling_out_impossible_branches():
    spec = get_algorithm("golines")
    every = robogram_paths(spec, None, 1)
    feasible = robogram_paths(spec, None, 1, feasible=z3_feasible(4))
    assert len(feasible) < len(every)
    cross_check(spec, None, feasible, 1)  # each exact input takes exactly one of them, to the same places
    # the paths that remain are those some input takes: each one's conditions are satisfiable
    assert all(p.conditions or len(feasible) == 1 for p in feasible)


@pytest.mark.parametrize("variant", ["intended-pseudocode", "intended-prose"])
def test_go_lines_and_bounded_progress_hold_per_cycle_for_the_intended_readings(variant):
    for claim in ("lemma-7/go-lines", "lemma-7/bounded"):
        out = prove_per_cycle(claim, "golines", variant)
        assert out.status == "proved" and out.max_n == 4 and out.queries >= 60, (claim, out)


def test_every_claim_fails_per_cycle_for_the_literal_texts_by_the_freeze():
    """The literal readings send a robot below its top line to its own position: no rise, and
    no move where the lemma says it moves (go-lines and bounded require d != s); the proof
    finds that destination, a one-cycle execution that replays."""
    for variant in ("pseudocode", "prose"):
        for claim in ("lemma-7/progress", "lemma-7/go-lines", "lemma-7/bounded"):
            out = prove_per_cycle(claim, "golines", variant)
            assert out.status == "fails" and "breaks it when" in out.detail and out.found is not None
    for variant in ("intended-pseudocode", "intended-prose"):
        assert prove_per_cycle("lemma-7/progress", "golines", variant).status == "proved"


def _off_the_go_line(own, others, variant=None):
    """A planted bug: Algorithm 2 (intended prose), but a Go-line target moved right by 1."""
    out = golines.destinations(own, others, "intended-prose")
    if others and any(p.y > own.y for p in others):
        return tuple(Point(d.x + 1, d.y) if d.x != own.x else d for d in out)
    return out


def test_a_planted_bug_breaks_the_per_cycle_proof():
    spec = AlgorithmSpec("tests:off-the-go-line", "planted bug", "-", {"default": ""}, "default", _off_the_go_line, {})
    register_user_algorithm(spec)
    try:
        out = prove_per_cycle("lemma-7/go-lines", spec.id, None)
        assert out.status == "fails" and "destination (" in out.detail
        assert prove_per_cycle("lemma-7/bounded", spec.id, None).status == "fails"
    finally:
        USER_ALGORITHMS.pop(spec.id, None)


def test_the_verdict_says_proved_for_n_up_to_the_bound_when_only_the_bounded_proof_holds():
    """A robogram the abstract observation cannot follow (it counts what it sees) keeps the
    bounded verdict, "proved for N <= 4", never plain proved."""

    def counting(own, others, variant=None):
        return (own,) if len(others) == 7 else golines.destinations(own, others, "intended-prose")

    spec = AlgorithmSpec("tests:counting", "planted", "-", {"default": ""}, "default", counting, {})
    register_user_algorithm(spec)
    try:
        [claim] = claims_named("lemma-7/go-lines")
        claim = dataclasses.replace(claim, algorithm=spec.id)
        r = per_cycle_proof(claim, None, "verify check lemma-7/go-lines")
        assert r is not None and r.verdict is Verdict.PROVED_FOR_N and r.verdict_text == "proved for N <= 4"
        assert "The invariant: every cycle of a robot below its topmost observed line" in r.evidence
        assert "not for every N: the robogram took the length of the observation" in r.evidence
    finally:
        USER_ALGORITHMS.pop(spec.id, None)


@pytest.mark.slow
def test_the_intended_rows_read_proved_for_every_n_and_the_literal_ones_refuted(capsys, tmp_path):
    code = main(["check", "lemma-7/go-lines", "--json", "--dir", str(tmp_path)])
    rows = {row["variant"]: row for row in map(json.loads, capsys.readouterr().out.splitlines())}
    assert code == 0
    assert {v: rows[v]["verdict"] for v in rows} == {
        "pseudocode": "refuted",
        "prose": "refuted",
        "intended-pseudocode": "proved",
        "intended-prose": "proved",
    }
    assert all(rows[v]["stats"]["every_n"] for v in ("intended-pseudocode", "intended-prose"))


@pytest.mark.slow
def test_the_per_cycle_proofs_are_written_as_smt_files_that_both_solvers_recheck(tmp_path, capsys):
    code = main(["check", "lemma-7/go-lines", "--proof-dir", str(tmp_path / "p"), "--dir", str(tmp_path / "c")])
    out = capsys.readouterr().out
    assert code == 0 and out.count("queries written to") == 2, out
    folder = tmp_path / "p" / "lemma-7-go-lines-intended-prose"
    manifest = json.loads((folder / "manifest.json").read_text())
    n = len(manifest["queries"])
    assert manifest["claim"] == "lemma-7/go-lines/intended-prose" and n >= 60
    assert f"cvc5 {n} of {n} unsat" in out
    first = (folder / "query-001.smt2").read_text()
    assert "; expected: unsat" in first and "(declare-fun sqrt3 () Real)" in first and "(check-sat)" in first
    assert main(["check", "--recheck", str(folder)]) == 0
    assert f"z3 {n} of {n} unsat, cvc5 {n} of {n} unsat: re-checked" in capsys.readouterr().out
    # a query changed by hand no longer re-checks
    (folder / "query-001.smt2").write_text(first.replace("(check-sat)", "(assert false)\n(check-sat)"))
    assert main(["check", "--recheck", str(folder)]) == 1
