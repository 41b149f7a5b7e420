"""The claim registry, verdicts, paper_checks.md and the checking commands."""

from __future__ import annotations

import io
import json
import re
import shutil
from pathlib import Path

import pytest

from algorithms.field import exact
from algorithms.geometry import point
from verify.claims.properties import PROPERTIES
from verify.claims.registry import CLAIMS, GENERIC_CLAIMS, resolve
from verify.claims.replay import replay_file
from verify.claims.verdict import Verdict
from verify.cli.main import main
from verify.model.execution import Run
from verify.model.trace import Trace
from verify.model.trace_reader import read_trace
from verify.proofs.enumeration import _compositions
from verify.proofs.smt import TRIANGLES, _sides, _solve
from verify.verdicts.check import check_claim
from verify.verdicts.report import load_results, render

ROOT = Path(__file__).resolve().parent.parent


def run(*argv):
    out, err = io.StringIO(), io.StringIO()
    code = main(list(argv), out, err)
    return code, out.getvalue(), err.getvalue()


def test_registry_ids_are_unique_and_cover_every_numbered_statement():
    ids = [c.id for c in CLAIMS]
    assert len(ids) == len(set(ids))
    families = {i.split("/")[0] for i in ids}
    for n in range(1, 10):
        assert f"lemma-{n}" in families
    assert {"theorem-1", "theorem-2"} <= families


def test_every_trace_property_belongs_to_a_claim():
    assert set(PROPERTIES) <= {c.id for c in CLAIMS + GENERIC_CLAIMS}
    for c in CLAIMS + GENERIC_CLAIMS:
        if c.method == "search":
            assert c.id in PROPERTIES, c.id


def test_resolve_aliases_and_families():
    assert [c.id for c in resolve("lemma-5")] == ["lemma-5/non-increasing", "lemma-5/strict", "lemma-5/no-wait"]
    assert [c.id for c in resolve("lemma-2.1")] == ["lemma-7/progress", "lemma-7/bounded", "lemma-7/go-lines"]
    assert [c.id for c in resolve("lemma-2")] == ["lemma-2"]
    assert [c.id for c in resolve("lemma-5/strict")] == ["lemma-5/strict"]
    with pytest.raises(KeyError):
        resolve("lemma-99")


def test_paper_checks_md_agrees_one_to_one_with_the_registry():
    text = (ROOT / "paper_checks.md").read_text()
    main_table = text[: text.index("## Verdicts under each reading")]
    rows = re.findall(r"^\| `([^`]+)` \| ([^|]+) \|", main_table, flags=re.M)
    expected = [(c.id, v) for c in CLAIMS for v in (c.variants or ("-",))]
    assert [(cid, v.strip()) for cid, v in rows] == expected
    for c in CLAIMS:
        assert f"### `{c.id}`" in text


def test_stored_results_render_to_the_committed_report():
    results = load_results(ROOT)
    assert render(results) == (ROOT / "paper_checks.md").read_text()
    assert {(r.claim, r.variant or "-") for r in results} == {(c.id, v) for c in CLAIMS for v in (c.variants or ("-",))}


def test_every_refuted_verdict_cites_a_file_whose_command_replays_the_violation(monkeypatch):
    """The command each refuted cell shows (``verify replay FILE``, with ``--variant`` and
    ``--model`` for a file of another reading) reproduces the violation."""
    monkeypatch.chdir(ROOT)
    done = set()
    for r in load_results(ROOT):
        if r.verdict is Verdict.REFUTED:
            assert r.counterexample, r.claim
            words = r.command.split()
            assert words[:2] == ["verify", "replay"] and r.counterexample in words, r.command
            if (r.claim, r.command) in done:
                continue
            done.add((r.claim, r.command))
            code, out, _ = run(*words[1:], "--json")
            result = json.loads(out)
            assert code in (0, 1) and result["valid"], (r.claim, r.command, result["error"])
            assert any(v["claim"] == r.claim for v in result["violations"]), (r.claim, r.command)


def test_every_committed_counterexample_breaks_the_claim_it_names():
    for path in sorted((ROOT / "counterexamples").glob("*.json")):
        trace = read_trace(path)
        result = replay_file(path)
        assert trace.claim and any(v.claim == trace.claim for v in result.violations), path.name


def test_lemma_2_is_proved_quickly_with_an_exact_method():
    code, out, _ = run("check", "lemma-2", "--json")
    assert code == 0
    obj = json.loads(out)
    assert obj["verdict"] == "proved" and obj["method"].startswith("z3")
    assert set(obj) >= {"claim", "verdict", "method", "evidence", "counterexample", "stats"}


def test_the_z3_case_split_can_find_a_satisfiable_choice():
    # Choosing the same longest side (0, 1) in both triangles that contain it is satisfiable.
    longest = tuple((0, 1) if (0, 1) in _sides(t) else _sides(t)[0] for t in TRIANGLES)
    assert _solve([longest]).status == "sat"
    # triangle 012 has longest side 01 but triangle 013 has 03: then d01 > d03 > d01 ... unsat
    assert _solve([((0, 1), (0, 3), (0, 2), (1, 2))]).status == "proved"


def test_lemma_1_same_midpoint_is_decided_on_every_order_type():
    """One z3 query per way 4 robots stand on a line, not all on one point: the 74 ordered
    partitions of the 4 robots into 2 to 4 points, 37 up to mirror image."""
    assert len(_compositions(4)) == 7
    [r] = check_claim(resolve("lemma-1/same-midpoint")[0], save=False)
    assert r.verdict is Verdict.PROVED and r.stats["cases"] == 37


def test_check_command_golden_output():
    code, out, _ = run("check", "lemma-2", "lemma-3", "theorem-1", "lemma-4/scalene")
    assert code == 0
    golden = (ROOT / "tests" / "golden" / "verify_check.txt").read_text()
    assert out == golden
    assert run("check", "theorem-1", "--strict")[0] == 1


def test_unknown_claims_are_usage_errors():
    code, _, err = run("check", "lemma-99")
    assert code == 2 and "unknown claim 'lemma-99'" in err and err.count("\n") == 1


def test_list_shows_every_claim():
    code, out, _ = run("list", "--json")
    assert code == 0
    assert [json.loads(line)["claim"] for line in out.splitlines()] == [c.id for c in CLAIMS]


def _synthetic(positions, algorithm="gather42"):
    from verify.model.model import Model
    from verify.model.semantics import Move, Step

    model = Model("fsync", 4, (2, 2), True, None)
    steps = tuple(Step(tuple(Move(i, ()) for i in range(4))) for _ in positions[1:])
    return Trace(algorithm, None, model, positions[0], steps), Run(tuple(positions))


def test_span_and_width_checkers_report_growth():
    small = (point(0, 0), point(1, 0), point(0, 1), point(1, 1))
    big = (point(0, 0), point(3, 0), point(0, 1), point(1, 1))
    names = ["lemma-5/non-increasing", "lemma-5/strict", "lemma-8"]

    def found(positions):
        trace, run_ = _synthetic(positions)
        return [v.claim for name in names for v in PROPERTIES[name][1](trace, run_, [], None)]

    assert found([small, big]) == names
    assert found([big, small]) == []
    assert found([small, small]) == ["lemma-5/strict"]


def test_verify_all_on_a_copy(tmp_path):
    folder = tmp_path / "cx"
    shutil.copytree(ROOT / "counterexamples", folder)
    # a nanosecond a claim: every cell not decided by a committed file is cut short, says so,
    # and the run exits 4 (--allow-clock would accept it)
    code, out, _ = run("all", "--dir", str(folder), "--budget", "1e-9")
    assert code == 4 and "Cut short:" in out and "cut short by the clock (--budget 1e-09 s)" in out
    assert "Summary:" in out and f"Checking {len(CLAIMS)} claims" in out and "Verdicts: proved" in out
    assert exact(1) == 1  # the exact kernel is what the checks ran on
