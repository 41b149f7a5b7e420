"""Proof artefacts: every query of a case-split proof as SMT-LIB 2, re-checked by two solvers."""

from __future__ import annotations

import io
import json
import shutil
from pathlib import Path

from verify.cli.main import main
from verify.proofs.artefacts import recheck
from verify.proofs.solvers import SOLVERS, decide, decide_within

ROOT = Path(__file__).resolve().parent.parent
PROOFS = ROOT / "proofs"


def run(*argv):
    out, err = io.StringIO(), io.StringIO()
    code = main(list(argv), out, err)
    return code, out.getvalue(), err.getvalue()


def test_the_committed_proofs_recheck_with_both_solvers():
    results = recheck(PROOFS)
    assert {r.claim for r in results} == {"lemma-2", "lemma-4/scalene"}
    for r in results:
        assert r.ok and r.queries == 30 and r.answers == {"z3": 30, "cvc5": 30}, r


def test_the_committed_proofs_are_what_the_toolkit_writes(tmp_path):
    code, out, _ = run("check", "lemma-2", "lemma-4/scalene", "--proof-dir", str(tmp_path))
    assert code == 0 and "30 queries written" in out
    for folder in ("lemma-2", "lemma-4-scalene"):
        written = sorted(p.name for p in (tmp_path / folder).iterdir())
        assert written == sorted(p.name for p in (PROOFS / folder).iterdir())
        for name in written:
            assert (tmp_path / folder / name).read_text() == (PROOFS / folder / name).read_text(), name


def test_each_query_says_what_it_covers_and_is_plain_smtlib():
    text = (PROOFS / "lemma-2" / "query-001.smt2").read_text()
    assert text.startswith("; Lemma 2, case 1 of 30\n; the longest side of each triangle")
    assert "(set-logic QF_LRA)" in text and text.rstrip().endswith("(check-sat)")
    manifest = json.loads((PROOFS / "lemma-2" / "manifest.json").read_text())
    assert [q["file"] for q in manifest["queries"]] == [f"query-{n:03d}.smt2" for n in range(1, 31)]
    assert all(q["answers"] == {"z3": "unsat", "cvc5": "unsat"} for q in manifest["queries"])


def test_a_changed_or_wrong_file_does_not_recheck(tmp_path):
    shutil.copytree(PROOFS / "lemma-2", tmp_path / "lemma-2")
    query = tmp_path / "lemma-2" / "query-007.smt2"
    # drop one triangle's constraint: the case becomes satisfiable
    text = query.read_text()
    weaker = "\n".join(line for line in text.splitlines() if "(assert (and" not in line) + "\n"
    assert decide(weaker, "z3") == "sat" and decide(weaker, "cvc5") == "sat"
    query.write_text(weaker)
    [r] = recheck(tmp_path / "lemma-2")
    assert not r.ok
    assert any("differs from the manifest" in p for p in r.problems)
    assert any("z3 answers sat" in p for p in r.problems) and any("cvc5 answers sat" in p for p in r.problems)
    code, out, _ = run("check", "--recheck", str(tmp_path))
    assert code == 1 and "DOES NOT RE-CHECK" in out


def test_recheck_usage():
    assert run("check", "lemma-2", "--recheck", str(PROOFS))[0] == 2
    code, _, err = run("check")
    assert code == 2 and "--recheck DIR" in err
    code, _, err = run("check", "--recheck", str(ROOT / "docs"))
    assert code == 2 and "no manifest.json" in err


NONLINEAR_UNSAT = "(set-logic QF_NRA)\n(declare-fun x () Real)\n(assert (< (* x x) 0.0))\n(check-sat)\n"
NONLINEAR_SAT = "(set-logic QF_NRA)\n(declare-fun x () Real)\n(assert (= (* x x) 2.0))\n(check-sat)\n"


def test_a_solver_in_a_child_answers_or_is_killed_at_its_deadline():
    for solver in SOLVERS:
        assert decide_within(NONLINEAR_UNSAT, solver, 30.0, 100_000) == "unsat"
        assert decide_within(NONLINEAR_SAT, solver, 30.0) == "sat"
        # no answer can come within a microsecond: the child is killed, the answer is unknown
        assert decide_within(NONLINEAR_UNSAT, solver, 1e-6) == "unknown"
