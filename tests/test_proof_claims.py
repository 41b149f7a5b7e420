"""The statements the proofs rely on: their exact predicates, and the files that break them."""

from __future__ import annotations

from pathlib import Path

import pytest

from algorithms.field import SQRT3, exact
from algorithms.geometry import Point, point
from verify.claims.proof_claims import (
    PROOF_PROPERTIES,
    has_symmetry,
    longest_lines,
    permutation_order,
    top_line_apex,
)
from verify.claims.registry import CLAIMS
from verify.claims.replay import replay_file

ROOT = Path(__file__).resolve().parent.parent
FIG10 = ROOT / "counterexamples" / "theorem-1-8e985c382cef.json"


def pts(*xy):
    return tuple(point(x, y) for x, y in xy)


@pytest.mark.parametrize(
    ("config", "symmetric"),
    [
        ((point(2, 0), point(-1, 0), Point(exact(-1), -SQRT3), point(0, 0)), False),
        ((point(2, 0), Point(exact(-1), SQRT3), Point(exact(-1), -SQRT3), point(0, 0)), True),  # Figure 10
        (pts((0, 0), (1, 0), (2, 0), (3, 0)), True),  # equally spaced: the mirror through the middle
        (pts((0, 0), (1, 0), (3, 0)), False),  # only the line's own reflection, which moves nothing
        (pts((0, 0), (0, 0), (1, 0)), False),  # the swap would not keep the multiplicities
        (pts((0, 0), (0, 0), (2, 0), (2, 0)), True),
        (pts((0, 0), (3, 0), (2, 2), (0, 1)), False),
    ],
)
def test_symmetry(config, symmetric):
    assert has_symmetry(config) is symmetric


def test_longest_lines():
    # ABC collinear (AC), ABD (AD), ACD (AC), BCD ties BD = CD: four distinct longest lines
    a, b, c, d = pts((0, 0), (0, 1), (0, 3), (2, 2))
    assert longest_lines((a, b, c, d)) == {frozenset(s) for s in ((a, c), (a, d), (b, d), (c, d))}
    # Figure 10: every triangle's longest side is a side of the big triangle
    fig10 = (point(2, 0), Point(exact(-1), SQRT3), Point(exact(-1), -SQRT3), point(0, 0))
    assert len(longest_lines(fig10)) == 3


def test_permutation_order():
    assert permutation_order([1, 2, 0, 3]) == 3
    assert permutation_order([1, 0, 3, 2]) == 2
    assert permutation_order([1, 2, 0, 4, 3]) == 6
    assert permutation_order([0, 1]) == 1


def test_top_line_apex():
    # extremal points of the top line (0, 2) and (2, 2): d = 2, apex sqrt3 above their midpoint
    assert top_line_apex(pts((0, 2), (2, 2), (1, 0), (5, 1))) == Point(exact(1), 2 + SQRT3)
    # a single robot on the top line: d = 0, the apex is the robot
    assert top_line_apex(pts((0, 3), (2, 2))) == point(0, 3)


def test_figure_10_breaks_the_waiting_and_symmetry_claims():
    found = {v.claim: v for v in replay_file(FIG10).violations}
    assert "robot 3 waits at (0, 0)" in found["lemma-5/no-wait"].detail  # the centre robot, for ever
    assert found["symmetry-broken"].step == 0


# lemma-9/extremal-apex and lemma-9/formula: tests/test_alg2_checkers.py


def test_every_proof_claim_is_registered_with_its_checker():
    ids = {c.id for c in CLAIMS}
    assert set(PROOF_PROPERTIES) <= ids
    for c in CLAIMS:
        if c.id in PROOF_PROPERTIES:
            assert c.algorithm == PROOF_PROPERTIES[c.id][0], c.id
