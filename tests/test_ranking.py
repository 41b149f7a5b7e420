"""Lemma 1's gathering of collinear robots, decided by a ranking argument (verify/proofs/ranking.py).

docs/proofs.md states the argument's five steps; each test below checks that one of them
is discharged for the paper's robogram, and that it is not discharged for a robogram
built to break exactly that step.
"""

from __future__ import annotations

import dataclasses
import json
from fractions import Fraction

import pytest
from hypothesis import given
from hypothesis import strategies as st

from algorithms import gather42
from algorithms.field import exact
from algorithms.geometry import Point, Similarity, is_collinear
from algorithms.registry import ALGORITHMS
from verify.claims.registry import resolve
from verify.claims.verdict import Verdict
from verify.cli.main import main
from verify.model.semantics import look, to_global
from verify.proofs.ranking import STEPS, line_paths, prove_ranking
from verify.verdicts.every_reading import check_under
from verify.verdicts.proved import default_model, ranking_proof

STATED = default_model()


def _plant(monkeypatch, robogram):
    monkeypatch.setitem(ALGORITHMS, "gather42", dataclasses.replace(ALGORITHMS["gather42"], robogram=robogram))


def _collinear_extreme(own, others):
    """(a, b) when the robot sees two points on its line, both on one side of it."""
    if len(others) == 2 and is_collinear(own, *others):
        a, b = others
        if (a.x - own.x) * (b.x - own.x) + (a.y - own.y) * (b.y - own.y) > 0:
            return a, b
    return None


def _farther(own, a, b):
    return a if (a.x - own.x) ** 2 + (a.y - own.y) ** 2 > (b.x - own.x) ** 2 + (b.y - own.y) ** 2 else b


def frame_dependent(own, others, variant=None):
    """Breaks step 1: a collinear extreme robot steps one unit along its own x axis."""
    if _collinear_extreme(own, others):
        return (Point(own.x + 1, own.y),)
    return gather42.destinations(own, others, variant)


def overshoot(own, others, variant=None):
    """Breaks step 2: a collinear extreme robot jumps past the farther point it sees."""
    pair = _collinear_extreme(own, others)
    if pair:
        far = _farther(own, *pair)
        return (Point(2 * far.x - own.x, 2 * far.y - own.y),)
    return gather42.destinations(own, others, variant)


def extreme_waits(own, others, variant=None):
    """Breaks step 3 (and gathering): a collinear extreme robot waits."""
    if _collinear_extreme(own, others):
        return (own,)
    return gather42.destinations(own, others, variant)


def third_of_the_way(own, others, variant=None):
    """Breaks step 4 only: a robot that sees one point goes a third of the way to it."""
    if len(others) == 1:
        (p,) = others
        return (Point(own.x + (p.x - own.x) / 3, own.y + (p.y - own.y) / 3),)
    return gather42.destinations(own, others, variant)


def test_every_step_is_discharged_for_the_paper_robogram():
    out = prove_ranking("gather42", None, STATED)
    assert out.status == "proved" and out.constant == Fraction(1, 2)
    # step 1: the paths of the robogram on a line (nothing seen, one point, two points)
    assert out.paths == {0: 1, 1: 1, 2: 3}
    # steps 2-5: one unsat query per way the robots stand on a line (38 up to mirror image:
    # 75 weak orders of 4 robots, 1 of them symmetric), the gathered one for step 5 only
    assert out.partitions == 38
    assert out.steps == {"hull": 37, "ranking": 37, "endgame": 37, "gathered stays": 1}
    assert out.queries == sum(out.steps.values()) == len(out.queries_text)
    assert list(out.steps) == list(STEPS[1:])


@pytest.mark.parametrize(
    "robogram, step",
    [(frame_dependent, "frames"), (overshoot, "hull"), (extreme_waits, "ranking"), (third_of_the_way, "endgame")],
    ids=lambda x: getattr(x, "__name__", str(x)),
)
def test_a_robogram_that_breaks_one_step_is_not_proved_at_that_step(monkeypatch, robogram, step):
    _plant(monkeypatch, robogram)
    out = prove_ranking("gather42", None, STATED)
    assert out.status == "fails" and out.step == step, out


def test_the_halving_constant_is_the_largest_that_holds():
    """Step 3 with c = 1/2 is tight: the constant list starts there, and 3/4 has a model."""
    from verify.proofs import ranking

    [rnd] = [
        ranking._Round(__import__("z3"), "gather42", None, STATED, b)
        for b in ranking._orders(4)
        if b == [[0], [1], [2], [3]]
    ]
    solver = __import__("z3").Solver()
    solver.add(*rnd.facts, *rnd.negation("ranking", Fraction(3, 4)))
    assert str(solver.check()) == "sat"


@pytest.mark.parametrize(
    "reading, proved, step",
    [("distance", True, ""), ("rigid", True, ""), ("own-point", False, "endgame"), ("at-most", False, "ranking")],
)
def test_the_argument_holds_exactly_under_the_readings_no_file_refutes(reading, proved, step):
    """Under "own-point" three robots on one point may see only each other and wait, and
    under "at-most" a robot may be shown one point only: committed files refute both."""
    from verify.claims.readings import MODEL_VARIANTS, reading_model

    model = reading_model(STATED, MODEL_VARIANTS["gather42"][reading])
    out = prove_ranking("gather42", None, model)
    assert (out.status == "proved") is proved and out.step == step, out


@given(
    xs=st.lists(st.integers(-6, 6), min_size=3, max_size=3),
    k30=st.integers(0, 11),
    scale=st.sampled_from([Fraction(1), Fraction(1, 3), Fraction(5, 2)]),
    mirror=st.booleans(),
    direction=st.sampled_from([(1, 0), (0, 1), (1, 2), (-3, 1)]),
)
def test_the_map_of_the_line_is_what_the_robogram_computes_in_any_frame(xs, k30, scale, mirror, direction):
    """Step 1's conclusion, checked on exact inputs: a robot at x0 on a line that sees x1, x2
    goes to x0 + tau(x1 - x0, x2 - x0) of the one path whose conditions hold, whatever
    its frame (rotation, scale, mirror) and the line's direction."""
    ux, uy = direction
    config = tuple(Point(exact(x * ux), exact(x * uy)) for x in xs)
    others: list[int] = []  # the robots a view shows: one per position other than the observer's
    for j in (1, 2):
        if config[j] != config[0] and all(config[j] != config[k] for k in others):
            others.append(j)
    base = Similarity.rotation(k30)
    frame = Similarity.linear(base.ma * scale, base.mb * scale, mirror)
    seen = look(config, 0, tuple(others), frame)
    [local] = gather42.destinations(Point(exact(0), exact(0)), seen)
    dest = to_global(config[0], local, frame)
    t = [Fraction(xs[j] - xs[0]) for j in others]
    [path] = [p for p in line_paths("gather42", None, len(others)) if all(c.met(t) for c in p.conditions)]
    tau = path.taus[0].at(t)
    assert dest == Point(exact((xs[0] + tau) * ux), exact((xs[0] + tau) * uy))


def test_lemma_1_gathering_is_proved_under_the_stated_model(capsys):
    [claim] = resolve("lemma-1/gathers")
    r = ranking_proof(claim, "pseudocode", STATED, "verify check lemma-1/gathers")
    assert r is not None and r.verdict is Verdict.PROVED and r.stats["unsat"] == r.stats["queries"] == 112
    assert "G - min(delta, 1/2 G)" in r.evidence and "ceil((G0 - delta) / (1/2 delta)) + N - 1" in r.evidence
    assert main(["check", "lemma-1/gathers", "--json"]) == 0
    [row] = [json.loads(line) for line in capsys.readouterr().out.splitlines()]
    assert row["verdict"] == "proved" and row["method"].startswith("ranking argument")
    rigid = check_under(claim, "pseudocode", "rigid")
    assert rigid.verdict is Verdict.PROVED and "rigid moves" in rigid.evidence


def test_the_ranking_proof_is_written_as_smt_files_that_both_solvers_recheck(tmp_path, capsys):
    assert main(["check", "lemma-1/gathers", "--proof-dir", str(tmp_path)]) == 0
    out = capsys.readouterr().out
    assert "112 queries written to" in out and "cvc5 112 of 112 unsat" in out
    folder = tmp_path / "lemma-1-gathers-pseudocode"
    manifest = json.loads((folder / "manifest.json").read_text())
    assert len(manifest["queries"]) == 112 and "gather within" in manifest["statement"]
    text = (folder / "query-040.smt2").read_text()
    assert text.startswith("; step: ") and "; expected: unsat" in text
    assert main(["check", "--recheck", str(folder)]) == 0
    assert "z3 112 of 112 unsat, cvc5 112 of 112 unsat: re-checked" in capsys.readouterr().out
