"""Claims of yours: each kind checked by replay and found by the searches, like the built-in ones."""

from __future__ import annotations

import json
import subprocess
import sys
from pathlib import Path

import pytest

import verify
from tests.test_custom import in_repo, run  # noqa: F401 (the fixture runs here too)
from verify.claims.user_claims import ExecutionInfo, StepInfo
from verify.errors import UsageError

ROOT = Path(__file__).resolve().parent.parent
FIG10 = ROOT / "counterexamples" / "theorem-1-8e985c382cef.json"
LEMMA8 = ROOT / "counterexamples" / "lemma-8-2daa95412b71.json"


def test_each_kind_is_read_where_it_speaks():
    seen: dict[str, list[object]] = {"configuration": [], "step": [], "execution": []}

    def configs(config):
        seen["configuration"].append(config)

    def steps(step):
        assert isinstance(step, StepInfo) and len(step.before) == len(step.after) == 6
        seen["step"].append(step.index)

    def whole(execution):
        assert isinstance(execution, ExecutionInfo)
        seen["execution"].append(execution)
        return "the whole execution, once"

    verify.register_claim(configs, "configuration", "t:configs")
    verify.register_claim(steps, "step", "t:steps")
    verify.register_claim(whole, "execution", "t:whole")
    result = verify.replay(LEMMA8)  # 9 ASYNC events, no loop
    assert len(seen["configuration"]) == 10 and seen["step"] == list(range(1, 10))
    [execution] = seen["execution"]
    assert len(execution.positions) == 10 and execution.loop is None and execution.algorithm == "golines"
    assert [(v.claim, v.step) for v in result.violations if v.claim.startswith("t:")] == [("t:whole", None)]


def test_an_eventual_claim_is_broken_by_a_loop_that_never_reaches_the_goal():
    verify.register_claim(lambda config: len(set(config)) <= 2, "eventually", "t:two-places")
    verify.register_claim(lambda config: len(set(config)) <= 4, "eventually", "t:four-places")
    found = {v.claim: v for v in verify.replay(FIG10).violations}
    assert found["t:two-places"].step == 0  # four distinct points in every state, for ever
    assert "t:four-places" not in found  # reached at once


#: A lasso with a prefix: 15 rounds before the loop's start, a cycle of 9 rounds after it.
PREFIXED = ROOT / "counterexamples" / "lemma-1-gathers-039b72892449.json"


def test_the_temporal_kinds_mean_their_names():
    from verify.claims.proof_claims import has_symmetry
    from verify.model.trace_reader import load_trace

    initial = load_trace(PREFIXED).initial
    goals = {
        "start": lambda config: tuple(config) == tuple(initial),  # reached at state 0 only
        "symmetric": has_symmetry,  # reached in the cycle (state 20), missed elsewhere in it
        "anything": lambda config: True,
    }
    kinds = ("eventually", "infinitely-often", "eventually-always")
    for goal, fn in goals.items():
        for kind in kinds:
            verify.register_claim(fn, kind, f"t:{goal}.{kind}")
    found = {v.claim: v.step for v in verify.replay(PREFIXED).violations if v.claim.startswith("t:")}
    assert found == {
        # the start reaches the goal: eventually holds; never again in the loop: the others fail
        "t:start.infinitely-often": 15,
        "t:start.eventually-always": 15,
        # reached again and again, but missed again and again too
        "t:symmetric.eventually-always": 15,
    }


def test_an_unknown_kind_is_one_clear_error():
    with pytest.raises(UsageError, match="eventually-always"):
        verify.register_claim(lambda config: True, "always-eventually", "t:bad")


def test_replay_json_reports_your_claims_like_the_built_in_ones():
    code, out, _ = run("replay", "--json", str(FIG10), "--claim", "examples.claims:two_places_or_fewer")
    listed = {v["claim"] for v in json.loads(out)["violations"]}
    assert code == 0 and {"theorem-1", "examples.claims:two_places_or_fewer"} <= listed


def test_search_finds_what_breaks_your_claim(tmp_path):
    base = ["--claim", "examples.claims:span_halves", "--algorithm", "examples.centroid:robogram"]
    code, out, _ = run("search", *base, "--method", "random", "--dir", str(tmp_path), "--json")
    r = json.loads(out)
    assert code == 0 and r["claim"] == "examples.claims:span_halves" and r["verdict"] == "refuted"
    [found] = list(tmp_path.iterdir())
    # the file shows the violation when replayed with the same --claim, and only then (a new process)
    spec = [sys.executable, "-m", "verify", "replay", "--algorithm", "examples.centroid:robogram"]
    plain = subprocess.run([*spec, str(found)], cwd=ROOT, capture_output=True, text=True).stdout
    with_claim = subprocess.run(
        [*spec, "--claim", "examples.claims:span_halves", str(found)], cwd=ROOT, capture_output=True, text=True
    ).stdout
    assert "valid" in plain and "span_halves" not in plain and "breaks examples.claims:span_halves" in with_claim


def test_bad_claims_are_one_line_errors():
    with pytest.raises(UsageError, match="say what the claim speaks of"):
        verify.register_claim(lambda c: None)
    with pytest.raises(UsageError, match="a claim of the toolkit"):
        verify.register_claim(lambda c: None, "configuration", "lemma-3")
    verify.register_claim(lambda c: 42, "configuration", "t:bad")
    with pytest.raises(UsageError, match="must return a message"):
        verify.replay(LEMMA8)


def test_a_claim_that_raises_is_one_line_exit_2(tmp_path):
    (tmp_path / "raising.py").write_text(
        "from verify import claim\n\n@claim('configuration')\ndef boom(config):\n    raise ValueError('no')\n"
    )
    import os

    os.chdir(tmp_path)
    code, _, err = run("replay", str(LEMMA8), "--claim", "raising:boom")
    assert code == 2 and err.strip() == "verify: error: claim raising:boom raised ValueError: no"
    code, _, err = run("replay", str(LEMMA8), "--claim", "no-colon")
    assert code == 2 and "--claim takes module:function" in err


def test_the_paper_claims_are_claims_of_the_api_and_import_like_yours():
    """Every built-in trace claim is a function of verify.claims.paper written with the claims
    API; imported the way a user would (``--claim verify.claims.paper:NAME``), each reports
    the very violations (where and what) of the built-in claim on every committed file."""
    from verify.claims import paper
    from verify.claims.proof_claims import PROOF_PROPERTIES
    from verify.claims.properties import PROPERTIES, checked_claims
    from verify.claims.user_claims import load_user_claim

    built_in: dict[str, str] = {}  # claim id -> the id of the same function loaded as yours
    for cid, (alg, check) in list(PROPERTIES.items()):
        fn = getattr(check, "__wrapped__", None)
        if alg in ("gather42", "golines", "*") and cid not in PROOF_PROPERTIES:  # every claim of the paper
            assert fn is not None and getattr(paper, fn.__name__) is fn, cid
        if fn is not None and fn.__module__ == "verify.claims.paper":
            built_in[cid] = load_user_claim(f"verify.claims.paper:{fn.__name__}")
    assert {"lemma-8", "theorem-1", "theorem-2", "lemma-5/strict", "hull", "generic/gathers"} <= set(built_in)
    compared = set()
    for path in sorted((ROOT / "counterexamples").glob("*.json")):
        result = verify.replay(path)
        if result.trace is None:
            continue
        for cid in checked_claims(result.trace):
            if cid not in built_in:
                continue
            theirs = [(v.step, v.detail, v.cycle) for v in result.violations if v.claim == cid]
            yours = [(v.step, v.detail, v.cycle) for v in result.violations if v.claim == built_in[cid]]
            assert yours == theirs, (path.name, cid)
            if theirs:
                compared.add(cid)
    assert len(compared) >= 10, compared
