"""Lemma 7 for every N (verify/proofs/bounded_n.py): the robogram run on an abstract observation
of any size, and the claims' readings that require movement where the paper says "moves"."""

from __future__ import annotations

import pytest

from algorithms import golines
from algorithms.field import SQRT3, exact
from algorithms.geometry import Point, point
from algorithms.registry import USER_ALGORITHMS, AlgorithmSpec, register_user_algorithm
from verify.proofs.bounded_n import abstract_paths, prove_every_n, prove_per_cycle
from verify.proofs.symbolic import NotSymbolic


def test_the_freeze_breaks_the_literal_go_lines_and_bounded_readings_which_require_movement():
    """Two points on the top line, one on the robot's vertical axis: the literal corner rule
    sends the robot to its own position, so it does not move where the lemma says it moves."""
    own, seen = point(0, 0), (point(0, 3), point(1, 3))
    assert golines.destinations(own, seen, "pseudocode") == (own,)
    assert golines.destinations(own, seen, "intended-pseudocode") == (Point(exact(1), SQRT3),)  # Nearest
    for variant in ("pseudocode", "prose"):
        for claim in ("lemma-7/go-lines", "lemma-7/bounded"):
            out = prove_per_cycle(claim, "golines", variant)
            assert out.status == "fails" and out.found is not None, (claim, variant, out)


def _every_element_hidden(own, others, variant=None):
    """A robogram whose answer depends on how many points it sees: stays when it sees five."""
    if len(others) == 5:
        return (own,)
    return golines.destinations(own, others, "intended-prose")


def test_a_robogram_the_abstraction_cannot_follow_is_refused_not_proved():
    """len() of the observation itself has no abstract description: NotSymbolic, so the
    verdict stays the bounded one (this robogram is right for every N <= 6 and wrong at 7)."""
    spec = AlgorithmSpec("tests:count", "planted", "-", {"default": ""}, "default", _every_element_hidden, {})
    register_user_algorithm(spec)
    try:
        with pytest.raises(NotSymbolic, match="length of the observation"):
            abstract_paths(spec.id, None)
    finally:
        USER_ALGORITHMS.pop(spec.id, None)


def _skip_second_top(own, others, variant=None):
    """A planted bug visible only among three points or more on the top line: with a third
    top point strictly between the corners, the robot goes to its own position."""
    out = golines.destinations(own, others, "intended-prose")
    if not any(p.y > own.y for p in others):
        return out
    top = max(p.y for p in others)
    xs = sorted(p.x for p in others if p.y == top)
    lo, hi = xs[0], xs[-1]
    if any(lo < x < hi for x in xs):
        return (own,)
    return out


@pytest.mark.slow
def test_a_bug_only_larger_observations_show_breaks_the_every_n_proof():
    """The bounded proof (observations of 1 and 2 points) cannot see it; the abstract one does."""
    spec = AlgorithmSpec("tests:middle", "planted", "-", {"default": ""}, "default", _skip_second_top, {})
    register_user_algorithm(spec)
    try:
        assert prove_per_cycle("lemma-7/go-lines", spec.id, None).status == "proved"
        out = prove_every_n("lemma-7/go-lines", spec.id, None)
        assert out.status == "fails" and "of any size" in out.detail
    finally:
        USER_ALGORITHMS.pop(spec.id, None)


@pytest.mark.slow
@pytest.mark.parametrize("variant", ["intended-pseudocode", "intended-prose"])
def test_the_intended_readings_hold_for_observations_of_any_size(variant):
    for claim in ("lemma-7/go-lines", "lemma-7/bounded", "lemma-7/progress"):
        out = prove_every_n(claim, "golines", variant)
        assert out.status == "proved" and out.queries >= 20, (claim, out)


@pytest.mark.slow
def test_the_literal_freeze_breaks_the_every_n_proof_too():
    out = prove_every_n("lemma-7/go-lines", "golines", "pseudocode")
    assert out.status == "fails" and "breaks it" in out.detail


def test_the_cross_check_observations_reach_every_case_of_case_b2():
    """The abstract paths are cross-checked on exact observations; those reach every rule of a
    robot below its top line, in every variant (so a wrong description of any is caught)."""
    from verify.proofs.bounded_n import cross_observations

    observations = cross_observations()
    sizes = {len(seen) for _, seen in observations}
    assert max(sizes) >= 4
    for variant in golines.VARIANTS:
        cases = {golines.case(own, seen, variant) for own, seen in observations}
        wanted = {"B(2.1)/axis", "B(2.1)/perpendicular", "B(2.2.a)", "B(2.2.b)", "B(2.2.c)"}
        assert wanted <= cases, (variant, cases)
    # a point exactly on a Go-line: the closed interval's boundary is exercised
    assert any(
        p.x - own.x in (h / SQRT3, -h / SQRT3)
        for own, seen in observations
        for p in seen
        if (h := p.y - own.y) > exact(0)
    )
    assert all(isinstance(p, Point) for _, seen in observations for p in seen)
