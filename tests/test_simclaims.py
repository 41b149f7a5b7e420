"""The simulation statements: exact (4,2) runs decide round by round; float sweeps never decide."""

from __future__ import annotations

import pytest

from verify.claims.registry import resolve
from verify.claims.verdict import Verdict
from verify.verdicts import simulation_claims
from verify.verdicts.check import check_claim


def _check(claim_id):
    [claim] = resolve(claim_id)
    return check_claim(claim)


@pytest.mark.parametrize("claim_id", ["sim-42-collinear", "sim-42-area"])
def test_the_exact_4_2_runs_decide_every_round(claim_id, monkeypatch):
    monkeypatch.setattr(simulation_claims, "RUNS_42", 3)
    [r] = _check(claim_id)
    assert r.verdict is Verdict.NOT_REFUTED
    assert r.stats["runs"] == 3 and r.stats["not_falling"] == 0
    assert r.stats["falls"] + r.stats["flat_at_zero"] == r.stats["rounds"] > 0


def test_a_measure_that_does_not_fall_is_reported(monkeypatch):
    monkeypatch.setattr(simulation_claims, "RUNS_42", 2)
    monkeypatch.setattr(simulation_claims, "hull_area", lambda config: 1)  # a constant "area"
    [r] = _check("sim-42-area")
    assert r.verdict is Verdict.UNKNOWN and r.stats["falls"] == 0 and "not the paper's runs" in r.evidence


def test_the_sweep_statements_stay_unknown_and_show_the_numbers():
    for r in _check("sim-nk-horizontal") + _check("sim-nk-vertical"):
        assert r.verdict is Verdict.UNKNOWN
        assert "float-mode sweep" in r.evidence and "steps" in r.evidence


def test_without_a_sweep_the_evidence_says_how_to_run_it(monkeypatch, tmp_path):
    monkeypatch.setattr(simulation_claims, "reproduction_dir", lambda: tmp_path)
    [r, _] = _check("sim-nk-vertical")
    assert r.verdict is Verdict.UNKNOWN and "verify reproduce" in r.evidence
