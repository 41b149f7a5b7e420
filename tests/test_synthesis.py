"""z3 synthesis: exact model values, the enumeration of coincidences, the verdict's honesty."""

from __future__ import annotations

import pytest

from algorithms.field import QSqrt3, exact
from verify.claims.registry import resolve
from verify.claims.verdict import Verdict
from verify.proofs.paths_z3 import exact_value
from verify.proofs.synthesis import set_partitions
from verify.verdicts.search import search_claim

z3 = pytest.importorskip("z3")


def _value(*constraints):
    x = z3.Real("x")
    s = z3.Solver()
    s.add(*[c(x) for c in constraints])
    assert s.check() == z3.sat
    return s.model()[x]


def test_set_partitions_are_the_bell_numbers_and_label_blocks_in_order():
    assert [len(list(set_partitions(n))) for n in range(1, 6)] == [1, 2, 5, 15, 52]
    for p in set_partitions(4):
        assert p[0] == 0 and all(b <= max(p[:i], default=-1) + 1 for i, b in enumerate(p))


@pytest.mark.parametrize(
    "constraints, expected",
    [
        ((lambda x: 3 * x == 2,), exact(2) / 3),
        ((lambda x: 4 * x * x == 3, lambda x: x < 0), -QSqrt3(0, 1) / 2),
        ((lambda x: x * x - 2 * x - 2 == 0, lambda x: x > 0), 1 + QSqrt3(0, 1)),
    ],
)
def test_model_values_come_back_exact(constraints, expected):
    assert exact_value(_value(*constraints)) == expected


@pytest.mark.parametrize(
    "constraints", [(lambda x: x * x == 2,), (lambda x: x * x * x == 3,), (lambda x: x * x == 6, lambda x: x > 0)]
)
def test_values_outside_q_sqrt3_are_refused_not_rounded(constraints):
    assert exact_value(_value(*constraints)) is None


def test_a_timeout_gives_no_verdict_and_says_so(tmp_path):
    # a nanosecond: the synthesis, which answers only when it is done, cannot finish
    [claim] = resolve("lemma-5/strict")
    [r] = search_claim(claim, "smt", 1e-9, seed=0, folder=tmp_path, save=False)
    assert r.verdict is Verdict.UNKNOWN and r.cut_short_by == "--budget 1e-09 s"
    assert "the clock (--budget 1e-09 s) stopped z3 synthesis before it did any work" in r.evidence


@pytest.mark.slow
def test_algorithm_1_has_no_rigid_one_round_span_violation(tmp_path):
    [claim] = resolve("lemma-5/strict")
    [r] = search_claim(claim, "smt", 300, seed=0, folder=tmp_path, save=False)
    assert r.verdict is Verdict.NOT_REFUTED and r.stats["families"] == 14, r.evidence
