"""Lemma 5's strict reading decided (verify/proofs/strict_span.py): the span shrinks in every
FSYNC round that starts ungathered.

docs/proofs.md states the argument's steps; the tests check that each is discharged for the
paper's robogram and that a robogram built to break one is caught at that step.
"""

from __future__ import annotations

import dataclasses
import json
from fractions import Fraction

import pytest

from algorithms import gather42
from algorithms.registry import ALGORITHMS
from tests.test_ranking import _collinear_extreme, _farther
from verify.claims.readings import MODEL_VARIANTS, reading_model
from verify.claims.registry import resolve
from verify.claims.verdict import Verdict
from verify.cli.main import main
from verify.proofs.strict_span import _linear_consequences, prove_strict, staying_paths
from verify.proofs.symbolic import Poly
from verify.verdicts.proved import default_model, strict_span_proof

STATED = default_model()


def _plant(monkeypatch, robogram):
    monkeypatch.setitem(ALGORITHMS, "gather42", dataclasses.replace(ALGORITHMS["gather42"], robogram=robogram))


def onto_the_farther_point(own, others, variant=None):
    """Breaks step 1: a collinear extreme robot jumps onto the farther point it sees."""
    pair = _collinear_extreme(own, others)
    if pair:
        return (_farther(own, *pair),)
    return gather42.destinations(own, others, variant)


def waits_if_first_point_is_to_its_right(own, others, variant=None):
    """Breaks step 3: whether it waits depends on its own x axis."""
    if len(others) == 2 and others[0].x > own.x:
        return (own,)
    return gather42.destinations(own, others, variant)


# Step 4 failing (every isosceles apex waits: z3's model is a round that replays) is
# tests/quality/test_planted_bugs.py::test_a_planted_bug_turns_the_strict_span_proof_into_a_replaying_refutation.


def test_every_step_is_discharged_for_the_paper_robogram(tmp_path, capsys):
    out = prove_strict("gather42", None, STATED)
    assert out.status == "proved", out
    # steps 1-3: every path for 0, 1 and 2 observed points; the staying ones are "nothing
    # else seen" and the 120-degree apex (twice: the pseudocode's two isosceles orders)
    assert out.paths == 18 and out.staying == 3
    assert [len(staying_paths("gather42", None, s)[1]) for s in (0, 1, 2)] == [1, 0, 2]
    # step 4: each of the 14 ways 4 robots share two or more points
    assert out.cases == 14 and out.queries == len(out.queries_text) == 96
    assert main(["check", "lemma-5/strict", "--proof-dir", str(tmp_path)]) == 0
    assert "96 queries written to" in capsys.readouterr().out
    folder = tmp_path / "lemma-5-strict-pseudocode"
    assert len(json.loads((folder / "manifest.json").read_text())["queries"]) == 96
    assert main(["check", "--recheck", str(folder)]) == 0
    assert "z3 96 of 96 unsat, cvc5 96 of 96 unsat: re-checked" in capsys.readouterr().out


@pytest.mark.parametrize(
    "robogram, step",
    [(onto_the_farther_point, "convexity"), (waits_if_first_point_is_to_its_right, "frames")],
    ids=lambda x: getattr(x, "__name__", str(x)),
)
def test_a_robogram_that_breaks_a_step_is_not_proved_at_that_step(monkeypatch, robogram, step):
    _plant(monkeypatch, robogram)
    out = prove_strict("gather42", None, STATED)
    assert out.status == "fails" and out.step == step, out


@pytest.mark.parametrize("reading", ["own-point", "at-most", "distance", "rigid"])
def test_the_argument_covers_every_fsync_reading(reading):
    model = reading_model(STATED, MODEL_VARIANTS["gather42"][reading])
    assert prove_strict("gather42", None, model).status == "proved"


def test_ssync_is_outside_the_argument_and_refuted_by_a_file():
    """Under SSYNC two robots at distance G may both be left idle: a committed file."""
    model = reading_model(STATED, MODEL_VARIANTS["gather42"]["ssync"])
    assert prove_strict("gather42", None, model).status == "unknown"
    from verify.verdicts.every_reading import check_under

    [claim] = resolve("lemma-5/strict")
    assert check_under(claim, "pseudocode", "ssync").verdict is Verdict.REFUTED


def test_the_verdict_says_both_solvers_decided_every_query():
    [claim] = resolve("lemma-5/strict")
    r = strict_span_proof(claim, "pseudocode", STATED, "verify check lemma-5/strict")
    assert r is not None and r.verdict is Verdict.PROVED
    assert r.stats["unsat"] == r.stats["queries"] == 96 and "unsat for z3 and for cvc5" in r.evidence


def test_linear_consequences_eliminate_the_squares():
    """The hints: |a|^2 = |b|^2 and |a - v|^2 = |b - v|^2 (v = (1, 0)) give a_x = b_x."""
    v = [Poly.variable(j, 4, None) for j in range(4)]
    ax, ay, bx, by = v
    first = ax * ax + ay * ay - bx * bx - by * by
    second = (ax - 1) * (ax - 1) + ay * ay - (bx - 1) * (bx - 1) - by * by
    [linear] = _linear_consequences([first, second])
    assert set(linear.terms) == {(1, 0, 0, 0), (0, 0, 1, 0)}
    k = linear.terms[(1, 0, 0, 0)]
    assert linear.terms[(0, 0, 1, 0)] == -k and k != Fraction(0)
    assert _linear_consequences([first]) == []
