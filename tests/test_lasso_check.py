"""The lasso synthesis where it runs: ``verify search --method lasso``, the lasso step of
``verify check`` (after the cheap searches), findings saved, replayed exactly and again in a
fresh process, and the evidence of a search that finds nothing."""

from __future__ import annotations

import dataclasses
import io
import json
from fractions import Fraction
from pathlib import Path

import pytest

from algorithms.field import exact
from verify.claims.registry import claims_named
from verify.claims.verdict import CheckResult, Verdict
from verify.cli.main import main
from verify.model.model import Model
from verify.model.user_robograms import load_user_algorithm, register_robogram
from verify.proofs.lasso_results import lasso_sentence
from verify.verdicts import check as check_module
from verify.verdicts.lasso import CHECK_PLAN, LassoPlan, fresh_replay, lasso_model, lasso_verdict

pytest.importorskip("z3")

MIDPOINT = "tests.robograms:to_the_midpoint"  # go halfway to the robot seen


def run(*argv: str) -> tuple[int, str, str]:
    out, err = io.StringIO(), io.StringIO()
    code = main(list(argv), out, err)
    return code, out.getvalue(), err.getvalue()


def _files(folder: Path) -> list[Path]:
    return sorted(folder.glob("*.json")) if folder.exists() else []


# -- verify search --method lasso --------------------------------------------------------
def test_verify_search_lasso_finds_theorem_2s_prose_lasso_saves_it_and_replay_accepts_it(tmp_path, monkeypatch):
    monkeypatch.chdir(tmp_path)
    code, out, err = run("search", "theorem-2", "--method", "lasso", "--variant", "prose", "--dir", "found", "-q")
    assert code == 0, err
    [line] = [ln for ln in out.splitlines() if ln.startswith("theorem-2")]
    assert " prose " in line and "refuted" in line and "[found now by lasso synthesis" in line
    assert "in a fresh process" in line and "no degenerate coincidence" in line
    [path] = _files(tmp_path / "found")
    assert path.name.startswith("theorem-2-")
    data = json.loads(path.read_text())
    [s] = data["field"]["generators"]
    # the interval isolates the root s ~ 0.7549 (a field met before in the process keeps its own)
    assert s["name"] == "s" and s["minimal_polynomial"] == "x^3 + x^2 - 1"
    assert Fraction(s["interval"][0]) < Fraction(7549, 10000) < Fraction(s["interval"][1]) <= 1
    assert data["algorithm"] == {"id": "golines", "variant": "prose"} and data["loop"]["to"] == 0
    code, out, err = run("replay", str(path))
    assert code == 0, err
    assert "an infinite execution that never gathers" in out and "theorem-2" in out
    # the same search again finds the same execution: one file, not two
    assert run("search", "theorem-2", "--method", "lasso", "--variant", "prose", "--dir", "found", "-q")[0] == 0
    assert _files(tmp_path / "found") == [path]


def test_verify_search_lasso_with_no_files_re_finds_figure_10_for_theorem_1(tmp_path, monkeypatch):
    # Algorithm 1 under the paper's model: the synthesis finds the paper's Figure 10 (an
    # equilateral triangle and its centre, the centre robot waiting), saves it, and
    # verify replay accepts the file
    from tests.test_lasso_synthesis import figure_10_centre
    from verify.claims.replay import replay_file

    monkeypatch.chdir(tmp_path)
    code, out, err = run("search", "theorem-1", "--method", "lasso", "--dir", "found", "-q")
    assert code == 0, err
    [line] = [ln for ln in out.splitlines() if ln.startswith("theorem-1")]
    assert "refuted" in line and "[found now by lasso synthesis" in line and "in a fresh process" in line
    [path] = _files(tmp_path / "found")
    result = replay_file(path)
    assert result.valid and result.loop is not None and result.loop.never_gathers
    assert figure_10_centre(result.trace.initial, result.states[0]) is not None
    assert run("replay", str(path))[0] == 0


def test_verify_search_lasso_refuses_a_claim_it_does_not_apply_to_and_an_unknown_variant(tmp_path, monkeypatch):
    monkeypatch.chdir(tmp_path)
    code, out, _ = run("search", "lemma-8", "--method", "lasso", "--dir", "found", "-q")
    assert code == 0 and "no lasso search applies" in out and not _files(tmp_path / "found")
    code, _, err = run("search", "theorem-2", "--method", "lasso", "--variant", "poetry", "--dir", "found", "-q")
    assert code == 2 and "--variant poetry" in err


def test_the_ssync_midpoint_lasso_of_a_robogram_of_yours_is_found_saved_and_replayed_in_a_fresh_process(
    tmp_path, monkeypatch
):
    monkeypatch.chdir(tmp_path)
    model = ["--n", "2", "--scheduler", "ssync", "--rigid"]
    code, out, err = run(
        "search", "generic/gathers", "--method", "lasso", "--algorithm", MIDPOINT, *model, "--dir", "mine", "-q"
    )
    assert code == 0, err
    assert "refuted" in out and "lasso synthesis, replayed exactly and in a fresh process" in out
    [path] = _files(tmp_path / "mine")
    code, out, err = run("replay", "--algorithm", MIDPOINT, str(path))
    assert code == 0 and "never gathers" in out, err


# -- verify check: the lasso step after the cheap searches --------------------------------
def _no_cheap_findings(monkeypatch):
    """The cheap searches of verify check, stood in for by searches that find nothing."""

    def nothing(method: str):
        def search(claim, *args, **kwargs):
            variant = args[1] if method == "random search (bounded)" else args[0]
            return CheckResult(claim.id, variant, Verdict.NOT_REFUTED, method, "nothing (stand-in)", "-")

        return search

    monkeypatch.setattr(check_module, "random_verdict", nothing("random search (bounded)"))
    monkeypatch.setattr(check_module, "hypothesis_verdict", nothing("Hypothesis search (bounded)"))


def test_verify_check_theorem_2_with_no_files_is_refuted_by_a_synthesized_lasso(tmp_path, monkeypatch):
    _no_cheap_findings(monkeypatch)
    empty = tmp_path / "empty"
    empty.mkdir()
    code, out, err = run("check", "theorem-2", "--dir", str(empty), "--json", "-q")
    assert code == 0, err
    results = {r["variant"]: r for r in map(json.loads, out.splitlines())}
    assert {v: r["verdict"] for v, r in results.items()} == dict.fromkeys(
        ["pseudocode", "prose", "intended-pseudocode", "intended-prose", "intended-meet-top"], "refuted"
    )
    prose, intended = results["prose"], results["intended-prose"]
    assert prose["counterexample"] == intended["counterexample"]  # one lasso for both prose readings
    data = json.loads(Path(prose["counterexample"]).read_text())
    assert data["meta"]["found_by"].startswith("verify.proofs.lasso_synthesis")
    assert data["field"]["generators"][0]["minimal_polynomial"] == "x^3 + x^2 - 1"
    assert "breaks the intended reading too" in prose["evidence"]
    assert "no degenerate coincidence" in prose["evidence"]
    assert ["prose", "stated"] in prose["refutes"] and ["intended-prose", "stated"] in prose["refutes"]
    assert run("replay", prose["counterexample"])[0] == 0


@pytest.mark.slow
def test_verify_check_theorem_2_with_no_files_as_it_runs(tmp_path):
    # the real cheap searches find nothing for the prose (about a minute): the lasso refutes it
    empty = tmp_path / "empty"
    empty.mkdir()
    code, out, err = run("check", "theorem-2", "--dir", str(empty), "--json", "-q")
    assert code == 0, err
    results = {r["variant"]: r for r in map(json.loads, out.splitlines())}
    assert results["prose"]["verdict"] == results["intended-prose"]["verdict"] == "refuted"
    assert results["prose"]["counterexample"] == results["intended-prose"]["counterexample"]


def test_a_planted_gathering_robogram_gets_no_lasso_up_to_k_and_no_refutation(tmp_path, monkeypatch):
    # two FSYNC robots going to the midpoint meet in one round: every lasso pattern is unsat
    monkeypatch.chdir(tmp_path)
    model = ["--n", "2", "--scheduler", "fsync", "--rigid"]
    code, out, err = run("check", "generic/gathers", "--algorithm", MIDPOINT, *model, "--dir", "mine", "--json", "-q")
    assert code == 0, err
    [r] = map(json.loads, out.splitlines())
    assert r["verdict"] == "not-refuted" and r["counterexample"] is None
    assert "lasso synthesis" in r["method"]
    facts = r["stats"]["lasso synthesis (bounded)"]["lasso"]
    assert facts["status"] == "none" and facts["rounds"] == CHECK_PLAN.rounds == 2
    assert facts["unknown"] == 0 and facts["sat"] + facts["unsat"] == facts["queries"] > 0
    assert "no lasso of at most 2 FSYNC rounds with these choices" in r["evidence"]
    assert "not a proof of gathering" in r["evidence"]
    assert not _files(tmp_path / "mine")


# -- the verdict as data, rendered in one place --------------------------------------------
def test_no_lasso_is_evidence_rendered_from_its_facts_and_the_same_on_every_run(tmp_path):
    spec = load_user_algorithm(MIDPOINT).id
    [claim] = claims_named("generic/gathers")
    model = Model("fsync", 2, (1, 1), True, None)
    first = lasso_verdict(claim, None, tmp_path, True, "cmd", user=(spec, model))
    again = lasso_verdict(claim, None, tmp_path, True, "cmd", user=(spec, model))
    assert first == again and first.verdict is Verdict.NOT_REFUTED
    facts = first.stats["lasso"]
    assert first.evidence == lasso_sentence(facts)
    assert facts["cvc5_rlimit"] == 0 and facts["max_work"] == CHECK_PLAN.budget.max_work  # work bounds only
    assert not any("second" in k for k in facts)  # no time among the facts
    # a budget too small to finish says so, and is not "none"
    tiny = LassoPlan(2, budget=dataclasses.replace(CHECK_PLAN.budget, max_queries=3))
    cut = lasso_verdict(claim, None, tmp_path, True, "cmd", user=(spec, model), plan=tiny)
    assert cut.stats["lasso"]["status"] == "incomplete" and cut.stats["lasso"]["stopped"] == "queries"
    assert "search is incomplete (the bound of 3 queries was reached" in cut.evidence
    assert "no lasso of at most" not in cut.evidence


def test_a_lasso_that_does_not_break_the_claim_is_passed_over(tmp_path):
    # the SSYNC midpoint lasso halves the pair: it never gathers, but the span never grows
    spec = load_user_algorithm(MIDPOINT).id
    model = Model("ssync", 2, (1, 1), True, None)
    from verify.proofs.lasso_synthesis import synthesize_lasso

    r = synthesize_lasso(spec, None, model, 1, claim="generic/span")
    assert r.status == "none" and r.counts.passed_over >= 1
    assert "or its lasso passed over (it does not break generic/span)" in r.evidence()
    found = synthesize_lasso(spec, None, model, 1, claim="generic/gathers")
    assert found.status == "found" and found.trace.claim == "generic/gathers"


def test_the_lasso_models_of_the_paper_s_readings():
    tenth = exact(Fraction(1, 10))
    assert lasso_model("golines", ("async", "others", False)) == Model("ssync", 3, (1, 1), False, tenth, "y-axis")
    assert lasso_model("golines", ("fsync", "others", True)).scheduler == "fsync"
    own = lasso_model("golines", ("async", "k-counts-self", False))
    assert (own.n, own.k, own.view_rule) == (4, (2, 2), "k-counts-self")  # K counts the observer
    alg1 = lasso_model("gather42", ("fsync", "distance", False))
    assert (alg1.n, alg1.k, alg1.agreement, alg1.view_rule) == (4, (2, 2), "none", "distance")


# -- the fresh process ------------------------------------------------------------------
def test_a_fresh_replay_accepts_a_finding_rejects_a_tampered_one_and_says_when_it_cannot_run(tmp_path, monkeypatch):
    monkeypatch.chdir(tmp_path)
    model = ["--n", "2", "--scheduler", "ssync", "--rigid"]
    run("search", "generic/gathers", "--method", "lasso", "--algorithm", MIDPOINT, *model, "--dir", "mine", "-q")
    [path] = _files(tmp_path / "mine")
    assert fresh_replay(path, "generic/gathers", MIDPOINT) == (True, "replayed again in a fresh process")
    ok, why = fresh_replay(path, "generic/span", MIDPOINT)  # a claim it does not break
    assert ok is False and "does not break generic/span" in why
    data = json.loads(path.read_text())
    data["loop"]["robot_map"] = [0, 1]  # the roles no longer pass: not a loop
    bad = tmp_path / "bad.json"
    bad.write_text(json.dumps(data))
    assert fresh_replay(bad, "generic/gathers", MIDPOINT)[0] is False
    here = register_robogram(lambda own, others, variant=None: (own,), "only:here")
    ok, why = fresh_replay(path, "generic/gathers", here)
    assert ok is None and "registered in this process only" in why
