"""A search's finding is cited only once a fresh process replays it too (verify/verdicts/fresh.py)."""

from __future__ import annotations

from verify.claims.registry import resolve
from verify.claims.verdict import Verdict
from verify.model.model import Model
from verify.model.user_robograms import load_user_algorithm
from verify.searches.random_search import random_search
from verify.verdicts.evidence import confirm

TIRED = "tests.contract_robograms:tired"
STAYS = "tests.contract_robograms:stays"
TWO = Model("fsync", 2, (1, 1), True, None, "none")


def _finding(spec: str):  # type: ignore[no-untyped-def]
    load_user_algorithm(spec)
    out = random_search("generic/gathers", spec, None, 1e9, 0, max_runs=3, model=TWO)
    assert out.found is not None  # in this process the robots never move: a lasso
    return out.found


def test_a_finding_only_this_process_believes_is_not_cited_nor_kept(tmp_path, monkeypatch):
    import tests.contract_robograms as planted

    monkeypatch.setattr(planted, "TIRED", True)
    trace = _finding(TIRED)
    [claim] = resolve("generic/gathers")
    result = confirm(claim, None, trace, tmp_path, True, "random search", {}, "cmd", TIRED)
    assert result.verdict is Verdict.UNKNOWN
    assert "fails a fresh replay (invalid in a fresh process: states" in result.evidence
    assert not list(tmp_path.iterdir())  # the file that only this process believes is removed


def test_a_finding_every_process_replays_is_cited_as_replayed_in_a_fresh_process(tmp_path):
    trace = _finding(STAYS)
    [claim] = resolve("generic/gathers")
    result = confirm(claim, None, trace, tmp_path, True, "random search", {}, "cmd", STAYS)
    assert result.verdict is Verdict.REFUTED
    assert result.method == "random search, replayed in a fresh process"
    assert [p.name for p in tmp_path.iterdir()] == [result.counterexample.split("/")[-1]]
