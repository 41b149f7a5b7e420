"""The lasso synthesis: exact model values, the enumeration's reductions, and lassos found
(or shown absent) for planted robograms and for the paper's Algorithm 2."""

from __future__ import annotations

import itertools
from fractions import Fraction

import pytest

from algorithms.algebraic import Algebraic
from algorithms.field import QSqrt3, exact
from algorithms.geometry import Point, midpoint
from algorithms.registry import get_algorithm
from verify.claims.replay import replay_trace
from verify.model.model import Model
from verify.model.trace import encode_trace
from verify.model.trace_reader import decode_trace
from verify.model.user_robograms import register_robogram
from verify.proofs.lasso_patterns import (
    all_partitions,
    canonical_partitions,
    closing_classes,
    cycles,
    order_invariant,
    stabilizer,
)
from verify.proofs.lasso_solver_child import SolverChild
from verify.proofs.lasso_synthesis import LassoBudget, synthesize_lasso
from verify.proofs.lasso_values import common_presentation, nice_interval, real_root, root_in_interval

z3 = pytest.importorskip("z3")

SQRT3 = QSqrt3(0, 1)


def _halfway(own, others, variant=None):
    """Go to the midpoint of each robot seen (any of them); stay when alone."""
    return tuple(midpoint(own, p) for p in others) or (own,)


def _overshoot(own, others, variant=None):
    """Jump past the robot seen, to twice its distance on the other side."""
    return tuple(Point(3 * p.x - 2 * own.x, 3 * p.y - 2 * own.y) for p in others) or (own,)


def _halfway_or_stay(own, others, variant=None):
    """Go to the midpoint of the robot seen, or stay: the adversary picks."""
    return (own, *(midpoint(own, p) for p in others))


MIDPOINT, EITHER, OVERSHOOT = "planted:midpoint", "planted:either", "planted:overshoot"


@pytest.fixture(autouse=True)
def _planted():
    """The planted robograms, registered for each test (another test may forget every
    robogram of yours, as a new process would)."""
    register_robogram(_halfway, MIDPOINT)
    register_robogram(_halfway_or_stay, EITHER)
    register_robogram(_overshoot, OVERSHOOT)


def _replays_as_a_never_gathering_loop(trace):
    result = replay_trace(trace)
    assert result.valid, result.error
    assert result.loop is not None and result.loop.valid, result.loop
    assert result.loop.never_gathers
    again = replay_trace(decode_trace(encode_trace(trace)))  # and so does its file
    assert again.valid and again.loop is not None and again.loop.valid
    return result


# -- exact values ---------------------------------------------------------------------
def test_a_z3_root_index_names_the_root_exactly_by_sturm_counts():
    # (x^2 - 2)(x^2 - 3): roots -sqrt3 < -sqrt2 < sqrt2 < sqrt3; z3 counts from 1
    coeffs = [6, 0, -5, 0, 1]
    r = real_root(coeffs, 3)
    assert type(r) is Algebraic and r * r == 2 and r > 0
    assert real_root(coeffs, 4) == SQRT3 and real_root(coeffs, 1) == -SQRT3
    assert real_root([0, -1, 0, 1], 2) == 0  # x^3 - x: -1, 0, 1
    with pytest.raises(ValueError):
        real_root(coeffs, 5)


def test_a_z3_model_of_a_cubic_comes_back_as_that_root():
    x = z3.Real("x")
    s = z3.SolverFor("QF_NRA")
    s.add(x * x * x + x * x == 1)
    assert s.check() == z3.sat
    v = s.model()[x]
    r = real_root([int(str(c)) for c in v.poly()], v.index())
    assert r * r * r + r * r == 1 and Fraction(3, 4) < r < 1
    assert [int(c.p) for c in r.minimal_polynomial().coeffs()] == [-1, 0, 1, 1]


def test_a_cvc5_root_in_an_interval_and_the_common_field():
    r = root_in_interval([-1, -1, 0, 1], Fraction(5, 4), Fraction(3, 2))  # the plastic number
    assert r * r * r == r + 1
    # -sqrt3 as a root of its own (z3 names it so) becomes a number of Q(sqrt3)
    minus = real_root([-3, 0, 1], 1)
    s = real_root([-1, 0, 1, 1], 1)
    y = s * s + SQRT3 * s
    out = common_presentation([s, y, minus])
    assert out[2] == -SQRT3 and type(out[2]) is QSqrt3
    assert out[0] == s and out[1] == y and out[1].field.generator_names == ("sqrt(3)", "s")
    lo, hi = nice_interval(s, s.minimal_polynomial())
    assert (lo, hi) == (0, 1)


def test_the_solver_child_answers_with_its_resource_limit_and_a_model():
    text = "(declare-fun x () Real)\n(assert (= (* x x) 2.0))\n(assert (> x 0.0))\n"
    with SolverChild(100_000, 100_000, 30.0) as child:
        answer = child.ask(text, [], ["x"])
        assert answer.status == "sat" and answer.by == "z3"
        kind, coeffs, index = answer.values["x"]
        assert kind == "z3-root" and real_root([int(c) for c in coeffs], index) ** 2 == 2
        assert child.ask(text + "(assert (< x 1.0))\n", [], []).status == "unsat"


def test_cvc5_decides_what_z3_leaves_unknown_and_its_algebraic_model_is_read_exactly():
    from verify.proofs.lasso_traces import exact_values

    text = (
        "(declare-fun x () Real)\n(declare-fun y () Real)\n"
        "(assert (= (* x x x) (+ x 1.0)))\n(assert (= y (* x x)))\n(assert (distinct x 0.0))\n"
    )
    with SolverChild(1, 100_000, 30.0) as child:  # one unit: z3 gives up at once
        answer = child.ask(text, [2], ["x", "y"])
        assert answer.status == "sat" and answer.by == "cvc5" and answer.values["x"][0] == "cvc5-root"
        v = exact_values(answer.values)
        assert v["x"] ** 3 == v["x"] + 1 and v["y"] == v["x"] ** 2
        assert child.ask(text + "(assert (< x 1.0))\n", [2], []).status == "unsat"


# -- the enumeration ------------------------------------------------------------------
@pytest.mark.parametrize("n, count", [(2, 1), (3, 2), (4, 4), (5, 6)])
def test_one_start_per_multiset_of_block_sizes_covers_every_ungathered_pattern(n, count):
    starts = canonical_partitions(n)
    assert len(starts) == count and starts[0] == tuple(range(n))  # all apart first
    sizes = {tuple(sorted((p.count(b) for b in set(p)), reverse=True)) for p in starts}
    every = {tuple(sorted((p.count(b) for b in set(p)), reverse=True)) for p in all_partitions(n) if max(p) > 0}
    assert sizes == every


@pytest.mark.parametrize("p0, count", [((0, 1, 2, 3), 5), ((0, 0, 1, 2), 10), ((0, 0, 1, 1), 8), ((0, 1, 2), 3)])
def test_robot_maps_up_to_relabelling_one_per_class_and_every_map_conjugate_to_one(p0, count):
    group = stabilizer(p0)
    reps = closing_classes(len(p0), group)
    assert len(reps) == count and reps[-1] == tuple(range(len(p0)))  # the identity last

    def conjugates(pi):
        out = set()
        for sigma in group:
            image = [0] * len(pi)
            for i, j in enumerate(pi):
                image[sigma[i]] = sigma[j]
            out.add(tuple(image))
        return out

    classes = [conjugates(pi) for pi in reps]
    assert sum(len(c) for c in classes) == len(set().union(*classes))  # no two reps conjugate
    assert set().union(*classes) == set(itertools.permutations(range(len(p0))))  # every map covered
    assert [len(c) for c in classes] == sorted((len(c) for c in classes), reverse=True)  # largest first
    assert all(pi == min(c) for pi, c in zip(reps, classes, strict=True))


def test_algorithm_1_gives_the_same_destination_in_whatever_order_it_sees_two_robots():
    # z3 shows it for every pair of paths: robot maps may then be taken up to conjugacy
    assert order_invariant(get_algorithm("gather42"), None, 2)
    assert order_invariant(get_algorithm("golines"), "prose", 1)  # one position: nothing to reorder


# -- planted robograms ------------------------------------------------------------------
@pytest.mark.parametrize("agreement", ["none", "y-axis"])
def test_two_fsync_robots_going_to_the_midpoint_have_no_lasso(agreement):
    model = Model("fsync", 2, (1, 1), True, None, agreement)
    r = synthesize_lasso(MIDPOINT, None, model, 2)
    assert r.status == "none" and r.trace is None
    c = r.counts
    assert c.unknown == 0 and c.sat + c.unsat == c.queries > 0 and c.unsat > 0
    assert [k.queries > 0 for k in r.per_k] == [True, True]  # one and two rounds both searched
    assert "no lasso" in r.evidence()


@pytest.mark.parametrize("agreement", ["none", "y-axis"])
def test_the_ssync_midpoint_lasso_moves_one_robot_halfway_and_halves_the_configuration(agreement):
    model = Model("ssync", 2, (1, 1), True, None, agreement)
    r = synthesize_lasso(MIDPOINT, None, model, 1)
    assert r.status == "found"
    result = _replays_as_a_never_gathering_loop(r.trace)
    [step] = r.trace.steps
    assert len(step.moves) == 1  # one robot acts
    assert result.loop.scale2 == Fraction(1, 4)
    assert r.trace.loop.robot_map == (1, 0)  # the robot that stayed plays the mover next
    s = result.loop.similarity
    if agreement == "y-axis":
        assert s.preserves_y_axis() and s.mirror  # the copy is mirrored
    else:
        assert s.ma == Fraction(-1, 2) and s.mb == 0  # turned by 180 degrees


def test_the_adversary_picks_among_allowed_destinations_and_the_trace_records_the_pick():
    # the first pick tried is the first allowed destination, staying: both robots stay for
    # ever, a lasso of scale 1 (each move needs its choice, which replay checks)
    model = Model("fsync", 2, (1, 1), True, None, "none")
    r = synthesize_lasso(EITHER, None, model, 1)
    assert r.status == "found"
    result = _replays_as_a_never_gathering_loop(r.trace)
    assert [m.choice for m in r.trace.steps[0].moves] == [0, 0]
    assert result.loop.scale2 == 1 and result.states[0] == r.trace.initial


def test_short_stops_toward_the_midpoint_shrink_the_pair_so_no_lasso_repeats_them():
    # reaching the midpoint gathers; any stop short of it shrinks the pair, and a repeated
    # short stop would travel less than delta: the synthesis asks for a similarity that
    # does not shrink, so no model is found (a shrinking one would be rejected by replay,
    # and the result would be incomplete)
    model = Model("fsync", 2, (1, 1), False, exact(Fraction(1, 10)), "none")
    rigid = synthesize_lasso(MIDPOINT, None, model, 1)
    short = synthesize_lasso(MIDPOINT, None, model, 1, stops="short")
    assert rigid.status == short.status == "none"
    assert short.counts.unknown == short.counts.rejected == 0
    assert short.counts.queries > rigid.counts.queries  # the stops were searched


def test_short_stops_and_mirrored_frames_still_find_the_rigid_overshoot_lasso():
    model = Model("ssync", 2, (1, 1), False, exact(Fraction(1, 10)), "y-axis")
    r = synthesize_lasso(OVERSHOOT, None, model, 1, stops="short", frames="mirrored")
    assert r.status == "found"
    result = _replays_as_a_never_gathering_loop(r.trace)
    # both robots act first (SSYNC rounds are tried largest first) and both jump: the
    # pair's vector is multiplied by -5, and no stop needs to fall short
    assert result.loop.scale2 == 25
    assert all(m.stop == 1 for m in r.trace.steps[0].moves) and len(r.trace.steps[0].moves) == 2


def test_the_query_budget_makes_the_result_incomplete_not_none():
    model = Model("fsync", 2, (1, 1), True, None, "y-axis")
    r = synthesize_lasso(MIDPOINT, None, model, 2, LassoBudget(max_queries=3))
    assert r.status == "incomplete" and r.counts.queries == 3


# -- the paper's Algorithm 2 ---------------------------------------------------------
THREE_K1 = Model("fsync", 3, (1, 1), True, None, "y-axis")


@pytest.mark.parametrize("variant", ["prose", pytest.param("intended-prose", marks=pytest.mark.slow)])
def test_theorem_2_fails_for_the_prose_a_mirrored_copy_scaled_by_a_root_of_a_cubic(variant):
    r = synthesize_lasso("golines", variant, THREE_K1, 1)
    assert r.status == "found"
    result = _replays_as_a_never_gathering_loop(r.trace)
    assert "theorem-2" in {v.claim for v in result.violations}
    s = result.loop.similarity
    assert s.mirror and s.preserves_y_axis()
    scale = -s.ma  # mirrored: x -> -s x
    assert type(scale) is Algebraic and scale * scale * scale + scale * scale == 1  # s^3 + s^2 = 1
    assert [int(c.p) for c in scale.minimal_polynomial().coeffs()] == [-1, 0, 1, 1]
    # s named by an interval that isolates it ([0, 1]; a field met before in the process keeps its own)
    assert r.field_text.startswith("s: the root of x^3 + x^2 - 1 in [")
    # the configuration: (0, 0), (1, 0) and (1 + s + s^2/2, sqrt3/2 s^2); one round later
    # (1/2, sqrt3/2), (1 + s^2/2, sqrt3/2 s^2) and the third robot where it was
    a, b, c = r.trace.initial
    assert (a, b) == (Point(exact(0), exact(0)), Point(exact(1), exact(0)))
    assert c == Point(1 + scale + scale * scale / 2, SQRT3 * scale * scale / 2)
    after = result.states[0]
    assert after == (Point(exact(1) / 2, SQRT3 / 2), Point(1 + scale * scale / 2, SQRT3 * scale * scale / 2), c)


@pytest.mark.parametrize("variant", ["pseudocode", pytest.param("intended-pseudocode", marks=pytest.mark.slow)])
def test_theorem_2_fails_for_the_pseudocode_with_three_robots_and_one_round(variant):
    r = synthesize_lasso("golines", variant, THREE_K1, 1)
    assert r.status == "found"
    result = _replays_as_a_never_gathering_loop(r.trace)
    assert "theorem-2" in {v.claim for v in result.violations}
    assert result.loop.scale2 == 1  # a congruent copy, the roles turning among the three


def test_three_fsync_robots_going_halfway_round_a_triangle_converge_without_meeting():
    # each robot sees the next and goes to the midpoint of their edge: the medial
    # triangle is the triangle turned by 180 degrees and halved
    model = Model("fsync", 3, (1, 1), True, None, "none")
    r = synthesize_lasso(MIDPOINT, None, model, 1)
    assert r.status == "found"
    result = _replays_as_a_never_gathering_loop(r.trace)
    assert result.loop.scale2 == Fraction(1, 4)
    assert len(set(r.trace.initial)) == 3


def test_with_views_of_two_positions_the_closing_comes_first_and_prunes_the_choices():
    # three robots each shown both others may go halfway to either, the closing chosen
    # first: robots 1 and 2 swap roles (the class of the transpositions, the largest,
    # first). Its equivariant patterns come first, robots 1 and 2 going halfway to the
    # images of each other's choice: both unsat (2 prefixes, 2 patterns; two robots would
    # meet). Then every pattern: the third query finds three robots on a line, 0, 1 and 2,
    # going to 1/2, 3/2 and 1: the line halved and shifted by 1/2
    model = Model("fsync", 3, (2, 2), True, None, "none")
    r = synthesize_lasso(MIDPOINT, None, model, 1)
    assert r.status == "found"
    result = _replays_as_a_never_gathering_loop(r.trace)
    assert result.loop.scale2 == Fraction(1, 4) and len(set(r.trace.initial)) == 3
    assert r.trace.loop.robot_map == (0, 2, 1)
    assert (r.counts.patterns, r.counts.prefixes, r.counts.unsat) == (3, 4, 4)


def test_a_robot_map_s_cycles_each_from_its_least_robot():
    assert cycles((0, 2, 3, 1)) == [(0,), (1, 2, 3)]
    assert cycles((1, 0, 3, 2)) == [(0, 1), (2, 3)]
    assert cycles((1, 2, 3, 0)) == [(0, 1, 2, 3)] and cycles((0, 1)) == [(0,), (1,)]


def test_the_equivariant_pass_orders_the_search_and_leaves_out_no_pattern(monkeypatch):
    # three robots each shown both others, going halfway to either, and a claim no lasso
    # of theirs breaks (the span never grows): every pattern is asked. The closings that
    # move a robot list their equivariant patterns first, then every pattern, each asked
    # once (those met in the first pass are not asked again): every pattern of the search
    # without the first pass is asked, and a few more its prefixes had cut off
    from verify.proofs import lasso_synthesis
    from verify.proofs.lasso_patterns import pattern_key

    asked: list[tuple[str, tuple]] = []
    complete = lasso_synthesis._Search.complete

    def recording(self, cons, prefix, start, closing, rounds):
        before = self.counts["patterns"]
        complete(self, cons, prefix, start, closing, rounds)
        if self.counts["patterns"] > before:
            asked.append((start.label, pattern_key(prefix, self.n)))

    monkeypatch.setattr(lasso_synthesis._Search, "complete", recording)
    model = Model("fsync", 3, (2, 2), True, None, "y-axis")
    r = synthesize_lasso(MIDPOINT, None, model, 1, claim="generic/span")
    assert r.status == "none" and r.counts.unknown == 0 and r.counts.passed_over == 14
    assert (r.counts.patterns, r.counts.prefixes, r.counts.z3_work) == (152, 152, 357_804)
    ordered = list(asked)
    assert len(set(ordered)) == len(ordered) == r.counts.patterns  # none asked twice
    asked.clear()  # the same search with every robot map's cycles hidden: one pass, every pattern
    monkeypatch.setattr(lasso_synthesis, "cycles", lambda robot_map: [(i,) for i in range(len(robot_map))])
    plain = synthesize_lasso(MIDPOINT, None, model, 1, claim="generic/span")
    assert plain.status == "none" and (plain.counts.patterns, plain.counts.prefixes) == (148, 128)
    assert set(asked) <= set(ordered)


# -- the paper's Algorithm 1 ---------------------------------------------------------
def figure_10_centre(initial, after):
    """The robot on the centre if ``initial`` is an equilateral triangle with a robot on
    its centre (three robots pairwise at one distance, the fourth at one distance from
    them; decided exactly) and ``after`` keeps that robot where it was while each vertex
    robot goes to the midpoint of an edge of its own; None otherwise."""

    def d2(p, q):
        return (p.x - q.x) ** 2 + (p.y - q.y) ** 2

    for centre in range(4):
        vertices = [i for i in range(4) if i != centre]
        if len({d2(initial[i], initial[j]) for i, j in itertools.combinations(vertices, 2)}) != 1:
            continue
        if len({d2(initial[centre], initial[i]) for i in vertices}) != 1:
            continue
        edges = {(i, j): midpoint(initial[i], initial[j]) for i, j in itertools.permutations(vertices, 2)}
        if after[centre] == initial[centre] and all(
            any(after[i] == m for (a, _), m in edges.items() if a == i) for i in vertices
        ):
            return centre
    return None


@pytest.mark.parametrize(
    "reading, counts",
    [
        pytest.param(("fsync", "others", False), (5, 17, 1, 1_328_435), id="stated"),  # moves reaching their end
        pytest.param(("fsync", "others", True), (5, 17, 1, 1_328_435), id="rigid"),
        pytest.param(("ssync", "others", False), (5, 17, 1, 1_328_435), id="ssync"),  # everyone active first
        pytest.param(("fsync", "own-point", False), (5, 17, 1, 1_328_435), id="own-point"),
        pytest.param(("fsync", "at-most", False), (5, 17, 1, 1_328_435), id="at-most"),
        # the views' "nearest" conditions make z3's work harder (about 20 s)
        pytest.param(("fsync", "distance", False), (5, 17, 2, 2_284_657), id="distance", marks=pytest.mark.slow),
    ],
)
def test_theorem_1_fails_by_figure_10s_own_lasso_within_the_check_plan(reading, counts):
    # Algorithm 1, 4 robots, (4,2) views, no agreement, verify check's budget, no file:
    # the first closing (robot 0 fixed, 1 -> 2 -> 3 -> 1) lists its equivariant patterns
    # first, and the fifth pattern is the paper's Figure 10: an equilateral triangle and
    # its centre, the centre robot waiting, each vertex robot shown the next vertex and the
    # centre going to the midpoint of its edge; turned by 180 degrees and halved
    from verify.verdicts.lasso import CHECK_PLAN, lasso_model

    model = lasso_model("gather42", reading)
    r = synthesize_lasso("gather42", None, model, CHECK_PLAN.rounds, CHECK_PLAN.budget, claim="theorem-1")
    assert r.status == "found" and r.trace.claim == "theorem-1"
    result = _replays_as_a_never_gathering_loop(r.trace)
    assert "theorem-1" in {v.claim for v in result.violations}
    assert figure_10_centre(r.trace.initial, result.states[0]) == 0
    s = result.loop.similarity
    assert not s.mirror and (s.ma, s.mb) == (Fraction(-1, 2), 0)
    assert r.trace.loop.robot_map == (0, 2, 3, 1) and len(r.trace.steps) == 1
    c = r.counts
    # the one unknown is a prefix (each vertex robot going halfway to the centre), kept as
    # possible and then closed by unsat patterns
    assert (c.patterns, c.prefixes, c.unknown, c.z3_work) == counts
    assert c.queries <= CHECK_PLAN.budget.max_queries and c.z3_work <= CHECK_PLAN.budget.max_work


def test_the_committed_figure_10_files_are_what_the_test_calls_figure_10():
    from pathlib import Path

    from verify.claims.replay import replay_file

    folder = Path(__file__).resolve().parent.parent / "counterexamples"
    for name in ("theorem-1-8e985c382cef.json", "theorem-1-25b6cc81546f.json"):
        result = replay_file(folder / name)
        assert figure_10_centre(result.trace.initial, result.states[0]) is not None
    # and a lasso of the same kind that is not Figure 10 is told apart (robot 0 goes to a centroid)
    initial = (Point(exact(0), exact(0)), Point(exact(1), exact(0)), Point(exact(1) / 2, -SQRT3 / 2))
    initial += (Point(-exact(1) / 2, SQRT3 / 6),)
    assert figure_10_centre(initial, initial) is None


@pytest.mark.parametrize(
    "name", ["verify.proofs.lasso_values", "verify.proofs.lasso_patterns", "verify.proofs.lasso_synthesis"]
)
def test_module_examples(name):
    import doctest
    import importlib

    results = doctest.testmod(importlib.import_module(name), optionflags=doctest.ELLIPSIS)
    assert results.attempted > 0 and results.failed == 0
