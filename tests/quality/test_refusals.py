"""No verdict the code did not earn: symbolic execution refuses what it cannot follow, and a
proof that a file refutes is an internal error, never a verdict.

Each robogram below goes to the centroid of what it sees, except when a test that a
polynomial coordinate cannot answer faithfully (its text, its hash, its float value...)
sends it four times as far, out of the convex hull. An executor that followed the test would
see only the centroid branch on its polynomials and prove the hull and span claims; the
searches find the other branch at once on exact numbers.
"""

from __future__ import annotations

import io
import json
import math
from collections.abc import Callable, Sequence
from pathlib import Path

import pytest

from algorithms import Point
from algorithms.registry import get_algorithm
from verify.claims.registry import Claim, resolve
from verify.claims.verdict import CheckResult, Verdict
from verify.cli.main import main
from verify.model.user_robograms import load_user_algorithm
from verify.proofs.convexity import convex_certificate
from verify.verdicts.check import user_scope
from verify.verdicts.every_reading import user_model
from verify.verdicts.evidence import Contradiction, unrefuted

MODULE = "tests.quality.test_refusals"


def _robogram(wrong: Callable[[object], bool]) -> Callable[..., tuple[Point, ...]]:
    def robogram(own: Point, others: Sequence[Point], variant: str | None = None) -> tuple[Point, ...]:
        if not others:
            return (own,)
        n = len(others) + 1
        gx, gy = (own.x + sum(q.x for q in others)) / n, (own.y + sum(q.y for q in others)) / n
        try:
            past = any(wrong(q.x) for q in others)
        except Exception:  # what a careless robogram does: the executor must not be fooled by it
            past = False
        if past:  # four times as far as the centroid: out of the hull
            return (Point(own.x + 4 * (gx - own.x), own.y + 4 * (gy - own.y)),)
        return (Point(gx, gy),)

    return robogram


# On a polynomial x1, x2, ... the test fails (or raises, caught); on most exact numbers it holds.
by_str = _robogram(lambda x: len(str(x)) > 2)
by_repr = _robogram(lambda x: repr(x).startswith("Q"))
by_fstring = _robogram(lambda x: len(f"{x}") > 2)
by_format = _robogram(lambda x: len(format(x, "")) > 2)
by_percent = _robogram(lambda x: len("%s" % x) > 2)  # noqa: UP031
by_hash = _robogram(lambda x: hash(x) % 2 == 1)
by_float = _robogram(lambda x: float(x) != 0.5)
by_floor = _robogram(lambda x: math.floor(x) != 7)
by_internals = _robogram(lambda x: getattr(x, "terms", None) is None)
by_truth = _robogram(lambda x: bool(x))  # a comparison with 0: followed, both ways

#: (robogram, what the refusal names)
REFUSED = {
    "by_str": "converted a coordinate to text (str())",
    "by_repr": "converted a coordinate to text (repr())",
    "by_fstring": "converted a coordinate to text (format(), or an f-string)",
    "by_format": "converted a coordinate to text (format(), or an f-string)",
    "by_percent": "converted a coordinate to text (str())",
    "by_hash": "called hash() on a coordinate",
    "by_float": "converted a coordinate to float",
    "by_floor": "took math.floor() of a coordinate",
    "by_internals": "read 'terms', an internal of the symbolic executor",
}


def run(*argv: str) -> tuple[int, str, str]:
    out, err = io.StringIO(), io.StringIO()
    code = main(list(argv), out, err)
    return code, out.getvalue(), err.getvalue()


@pytest.mark.parametrize("name", sorted(REFUSED))
def test_a_robogram_that_decides_on_what_a_polynomial_cannot_follow_is_refuted_not_proved(name, tmp_path):
    code, out, _ = run("check", "generic/hull", "--algorithm", f"{MODULE}:{name}", "--dir", str(tmp_path), "--json")
    assert code == 0, out
    result = json.loads(out)
    assert result["verdict"] == "refuted", result
    assert f"symbolic execution refused the robogram (the robogram {REFUSED[name]}" in result["evidence"], result
    assert result["counterexample"], result  # the searches decided, and saved their finding


def test_truthiness_is_a_comparison_and_both_of_its_branches_are_followed(tmp_path):
    """``if x:`` is x != 0 for a number: a branch, not a refusal; the proof sees the path out
    of the hull and proves nothing, the searches refute the claim."""
    load_user_algorithm(f"{MODULE}:by_truth")
    holds, detail, _ = convex_certificate(get_algorithm(f"{MODULE}:by_truth"), None, 1)
    assert not holds and "destination (-x0 + 2*x1, -y0 + 2*y1)" in detail and "x1 != 0" in detail, detail
    code, out, _ = run("check", "generic/hull", "--algorithm", f"{MODULE}:by_truth", "--dir", str(tmp_path), "--json")
    result = json.loads(out)
    assert code == 0 and result["verdict"] == "refuted" and "refused" not in result["evidence"], result


def _refuting_file(folder: Path, n: int = 3) -> Path:
    """A file that breaks generic/hull for ``by_repr`` (FSYNC, ``n`` robots), found by the
    check (the proof is refused, the random search refutes it)."""
    code, out, _ = run(
        "check", "generic/hull", "--algorithm", f"{MODULE}:by_repr", "--n", str(n), "--dir", str(folder), "--json"
    )
    assert code == 0 and json.loads(out)["verdict"] == "refuted", out
    [found] = list(folder.iterdir())
    return found


def _claim(name: str) -> Claim:
    [claim] = resolve(name)
    return claim


def _fooled(
    claim: str, variant: str | None = None, verdict: Verdict = Verdict.PROVED, model: str = "stated", **stats: object
) -> CheckResult:
    """What a proof that was fooled would return."""
    cmd = f"verify check {claim}"
    return CheckResult(claim, variant, verdict, "a fooled proof", "every path checked", cmd, None, stats, model)


def test_a_proof_that_a_file_refutes_is_a_contradiction_naming_both(tmp_path):
    found = _refuting_file(tmp_path)
    claim, model = _claim("generic/hull"), user_model("fsync", 3)
    with pytest.raises(Contradiction) as e:
        unrefuted(claim, _fooled("generic/hull"), tmp_path, f"{MODULE}:by_repr", user_scope(claim, model))
    message = str(e.value)
    assert "generic/hull (-, stated) is proved by a fooled proof (`verify check generic/hull`)" in message
    assert f"the file {found} refutes it" in message and "outside the hull" in message
    # a proof for fewer robots than the file's says nothing about it
    fewer = user_model("fsync", 2)
    proof = _fooled("generic/hull")
    assert unrefuted(claim, proof, tmp_path, f"{MODULE}:by_repr", user_scope(claim, fewer)) is proof
    # nor does a file of another robogram
    assert unrefuted(claim, proof, tmp_path, f"{MODULE}:by_str", user_scope(claim, model)) is proof


def test_a_committed_refutation_of_a_fooled_proof_stops_the_check_as_an_internal_error(tmp_path, monkeypatch):
    """``verify check --algorithm --dir``: the proof is computed, and so are the files of the folder."""
    found = _refuting_file(tmp_path)
    monkeypatch.setattr("verify.verdicts.check.convexity_proof", lambda claim, *a, **k: _fooled(claim.id))
    code, out, err = run(
        "check", "generic/hull", "--algorithm", f"{MODULE}:by_repr", "--n", "3", "--dir", str(tmp_path)
    )
    assert code == 3 and out == "", (code, out, err)
    assert err.startswith("verify: internal error: Contradiction: generic/hull (-, stated) is proved by a fooled proof")
    assert f"the file {found} refutes it" in err and f"verify replay --algorithm {MODULE}:by_repr {found}" in err


def test_a_fooled_proof_of_a_paper_claim_with_a_refuting_file_is_an_internal_error(tmp_path, monkeypatch):
    """A claim a committed file refutes (lemma-3), proved by a planted proof: both are computed."""
    monkeypatch.setattr(
        "verify.verdicts.check.ranking_proof", lambda claim, variant, *a, **k: _fooled(claim.id, variant)
    )
    code, out, err = run("check", "lemma-3", "--dir", str(tmp_path))  # no file: the planted proof stands
    assert code == 0 and "lemma-3" in out and "proved" in out, (code, out, err)
    source = Path(__file__).resolve().parents[2] / "counterexamples" / "lemma-3-04969aab6aee.json"
    (tmp_path / source.name).write_text(source.read_text())
    code, out, err = run("check", "lemma-3", "--dir", str(tmp_path))
    assert code == 3 and out == "", (code, out, err)
    assert "internal error: Contradiction: lemma-3 (pseudocode, stated) is proved by a fooled proof" in err
    assert source.name in err


def test_a_proof_for_n_up_to_a_bound_is_not_contradicted_by_a_file_of_more_robots(tmp_path):
    claim = _claim("lemma-7/progress")
    root = Path(__file__).resolve().parents[2] / "counterexamples"
    source = root / "lemma-7-progress-e7be2ebf2559.json"  # 6 robots, the prose text, ASYNC, K counts the robot
    (tmp_path / source.name).write_text(source.read_text())
    beyond = _fooled("lemma-7/progress", "prose", Verdict.PROVED_FOR_N, "k-counts-self", max_n=5)
    assert unrefuted(claim, beyond, tmp_path) is beyond
    within = _fooled("lemma-7/progress", "prose", Verdict.PROVED_FOR_N, "k-counts-self", max_n=6)
    with pytest.raises(Contradiction, match=source.name):
        unrefuted(claim, within, tmp_path)
    stated = _fooled("lemma-7/progress", "prose", Verdict.PROVED_FOR_N, max_n=6)  # a cell the file does not break
    assert unrefuted(claim, stated, tmp_path) is stated
