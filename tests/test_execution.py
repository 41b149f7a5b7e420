"""Rounds, the non-rigid move contract, simulation, traces, replay and loops."""

from __future__ import annotations

import json
from fractions import Fraction
from pathlib import Path

import pytest
from hypothesis import given
from hypothesis import strategies as st

from algorithms.field import SQRT3, exact
from algorithms.geometry import Point, Similarity, point
from algorithms.registry import get_algorithm
from tests.strategies import configurations
from verify.claims.replay import replay_file, replay_trace
from verify.errors import IllegalChoice
from verify.files import write_json_atomic
from verify.model.adversary import simulate
from verify.model.model import Model
from verify.model.semantics import Move, Step, apply_step
from verify.model.trace import Loop, Trace, encode_trace
from verify.model.trace_reader import decode_trace

ALG = get_algorithm("gather42")
M42 = Model("fsync", 4, (2, 2), False, exact(1) / 10)
SQUARE = (point(0, 0), point(4, 0), point(4, 4), point(0, 4))
ROOT = Path(__file__).resolve().parent.parent


def test_fsync_round_exact_positions():
    # Each robot sees its two neighbours: isosceles right triangle, vertex = itself.
    step = Step(tuple(Move(i, ((i + 1) % 4, (i + 3) % 4)) for i in range(4)))
    out = apply_step(SQUARE, step, ALG, None, M42)
    assert out.config == (point(2, 2),) * 4


def test_partial_stop_and_delta_rule():
    step = Step(
        (Move(0, (1, 3), exact(Fraction(1, 2))),) + tuple(Move(i, ((i + 1) % 4, (i + 3) % 4)) for i in range(1, 4))
    )
    out = apply_step(SQUARE, step, ALG, None, M42)
    assert out.config[0] == point(1, 1)
    tiny = Step((Move(0, (1, 3), exact(Fraction(1, 100))),) + step.moves[1:])
    with pytest.raises(IllegalChoice, match="less than delta"):
        apply_step(SQUARE, tiny, ALG, None, M42)
    zero = Step((Move(0, (1, 3), exact(0)),) + step.moves[1:])
    with pytest.raises(IllegalChoice, match=r"outside \(0, 1\]"):
        apply_step(SQUARE, zero, ALG, None, M42)


def test_delta_rule_exact_boundary():
    # travel exactly delta: allowed (lam^2 |d-p|^2 = delta^2)
    model = Model("ssync", 4, (2, 2), False, exact(1))
    config = (point(0, 0), point(4, 0), point(0, 0), point(0, 0))
    # robot 0 sees only (4, 0): destination (2, 0), distance 2; lam = 1/2 travels 1 = delta
    ok = Step((Move(0, (1,), exact(Fraction(1, 2))),))
    assert apply_step(config, ok, ALG, None, model).config[0] == point(1, 0)
    bad = Step((Move(0, (1,), exact(Fraction(49, 100))),))
    with pytest.raises(IllegalChoice):
        apply_step(config, bad, ALG, None, model)


def test_rigid_model_forbids_partial_stops():
    model = Model("fsync", 4, (2, 2), True, None)
    step = Step(tuple(Move(i, ((i + 1) % 4, (i + 3) % 4), exact(Fraction(1, 2))) for i in range(4)))
    with pytest.raises(IllegalChoice, match="rigid"):
        apply_step(SQUARE, step, ALG, None, model)


def test_fsync_needs_every_robot_and_ssync_a_subset():
    step = Step((Move(0, (1, 3)),))
    with pytest.raises(IllegalChoice, match="FSYNC"):
        apply_step(SQUARE, step, ALG, None, M42)
    ssync = Model("ssync", 4, (2, 2), False, exact(1) / 10)
    out = apply_step(SQUARE, step, ALG, None, ssync)
    assert out.config == (point(2, 2),) + SQUARE[1:]
    with pytest.raises(IllegalChoice, match="twice"):
        apply_step(SQUARE, Step((Move(0, (1, 3)), Move(0, (1, 3)))), ALG, None, ssync)


def test_frames_do_not_change_the_global_destination():
    frame = Similarity.linear(SQRT3 / 2, exact(1) / 2 * 3, mirror=True)
    plain = Step(tuple(Move(i, ((i + 1) % 4, (i + 2) % 4)) for i in range(4)))
    framed = Step(tuple(Move(i, ((i + 1) % 4, (i + 2) % 4), frame=frame) for i in range(4)))
    assert apply_step(SQUARE, plain, ALG, None, M42).config == apply_step(SQUARE, framed, ALG, None, M42).config


@given(configurations(), st.integers(0, 10**6), st.sampled_from(["fsync", "ssync"]))
def test_simulation_replays_to_identical_states(tmp_path_factory, config, seed, scheduler):
    model = Model(scheduler, 4, (2, 2), False, exact(1) / 10)
    trace, _ = simulate(ALG, None, model, config, rounds=6, seed=seed)
    path = tmp_path_factory.mktemp("sim") / "run.json"
    write_json_atomic(path, encode_trace(trace))
    result = replay_file(path)
    assert result.valid, result.error
    assert result.states == trace.states
    assert decode_trace(json.loads(path.read_text())) == trace


def test_replay_names_the_first_state_mismatch(tmp_path):
    trace, _ = simulate(ALG, None, M42, SQUARE, rounds=2, seed=1)
    data = encode_trace(trace)
    data["states"][0][2] = ["99", "0"]
    path = tmp_path / "bad.json"
    path.write_text(json.dumps(data))
    r = replay_file(path)
    assert not r.valid and r.error.startswith("states[0][2]: the file says (99, 0)")


def _figure10_trace(**kw):
    v1, v2, v3, c = point(2, 0), Point(exact(-1), SQRT3), Point(exact(-1), -SQRT3), point(0, 0)
    step = Step((Move(0, (1, 3)), Move(1, (2, 3)), Move(2, (0, 3)), Move(3, (0, 1))))
    args = dict(loop=Loop(0, (1, 2, 0, 3)))
    args.update(kw)
    return Trace("gather42", None, M42, (v1, v2, v3, c), (step,), **args)


def test_figure10_lasso_is_a_valid_non_gathering_execution():
    r = replay_trace(_figure10_trace())
    assert r.valid and r.gathered_at is None
    assert r.loop.valid and r.loop.never_gathers
    assert r.loop.scale2 == Fraction(1, 4)
    assert r.loop.similarity.apply(point(2, 0)) == point(-1, 0)


def test_loop_with_a_wrong_robot_map_is_rejected():
    # The identity map works too (a rotation by 60 degrees: the triangle is symmetric) ...
    r = replay_trace(_figure10_trace(loop=Loop(0, (0, 1, 2, 3))))
    assert r.loop.valid and r.loop.similarity.mb != 0
    # ... but sending the centre robot to a vertex does not.
    r = replay_trace(_figure10_trace(loop=Loop(0, (3, 1, 2, 0))))
    assert r.valid and not r.loop.valid and "not a similar copy" in r.loop.reason
    r = replay_trace(_figure10_trace(loop=Loop(0, (0, 0, 1, 2))))
    assert not r.loop.valid and "permutation" in r.loop.reason
    r = replay_trace(_figure10_trace(loop=Loop(1, (1, 2, 0, 3))))
    assert not r.loop.valid and "loop.to" in r.loop.reason


def test_shrinking_loop_with_partial_stops_is_rejected():
    # The same round with one vertex robot stopping short is not similar to the start,
    # so build a shrinking loop by hand: two robots on a segment approach each other.
    model = Model("fsync", 2, (1, 1), False, exact(1) / 10)
    trace = Trace(
        "gather42",
        None,
        model,
        (point(0, 0), point(8, 0)),
        (Step((Move(0, (1,), exact(Fraction(1, 2))), Move(1, (0,), exact(Fraction(1, 2))))),),
        loop=Loop(0, (0, 1)),
    )
    r = replay_trace(trace)
    assert r.valid and r.states[0] == (point(2, 0), point(6, 0))
    assert not r.loop.valid and "delta" in r.loop.reason


def test_expectations_are_checked():
    r = replay_trace(_figure10_trace(expect={"never_gathers": True, "gathered": False}))
    assert r.expect_met is True
    r = replay_trace(_figure10_trace(expect={"gathered": True}))
    assert r.expect_met is False


def test_every_committed_counterexample_replays():
    files = sorted((ROOT / "counterexamples").glob("*.json"))
    assert files, "counterexamples/ should hold at least one finding"
    for f in files:
        r = replay_file(f)
        assert r.valid, (f, r.error)
        assert r.expect_met is True, f


def test_co_located_robots_round():
    # robots 0 and 1 share (0, 0); each sees both other points, an isosceles right triangle
    config = (point(0, 0), point(0, 0), point(4, 0), point(0, 4))
    step = Step((Move(0, (2, 3)), Move(1, (2, 3)), Move(2, (1, 3)), Move(3, (0, 2))))
    out = apply_step(config, step, ALG, None, M42)
    assert out.config == (point(2, 2),) * 4
    assert out.destinations == {i: point(2, 2) for i in range(4)}


def test_three_co_located_robots_see_one_point():
    config = (point(0, 0), point(0, 0), point(0, 0), point(6, 0))
    step = Step((Move(0, (3,)), Move(1, (3,)), Move(2, (3,)), Move(3, (1,))))
    trace = Trace("gather42", None, M42, config, (step,))
    r = replay_trace(trace)
    assert r.valid and r.states == ((point(3, 0),) * 4,) and r.gathered_at == 1


def test_initially_gathered_is_step_zero():
    config = (point(1, 1),) * 4
    step = Step(tuple(Move(i, ()) for i in range(4)))
    r = replay_trace(Trace("gather42", None, M42, config, (step,)))
    assert r.valid and r.gathered_at == 0 and r.states == (config,)


def test_ssync_loop_must_be_fair():
    # Robot 3 alone is activated and waits (it sees two vertices, a 120-degree vertex):
    # the configuration repeats, but an execution where robots 0-2 never act is unfair.
    ssync = Model("ssync", 4, (2, 2), False, exact(1) / 10)
    fig10 = _figure10_trace()
    t = Trace("gather42", None, ssync, fig10.initial, (Step((Move(3, (0, 1)),)),), loop=Loop(0, (0, 1, 2, 3)))
    r = replay_trace(t)
    assert r.valid and not r.loop.valid and "never act" in r.loop.reason
    # with the relabelling 0->1->2->0 robots 0-2 still never act: their cycle holds no active robot
    t = Trace("gather42", None, ssync, fig10.initial, (Step((Move(3, (0, 1)),)),), loop=Loop(0, (1, 2, 0, 3)))
    r = replay_trace(t)
    assert not r.loop.valid and "[0, 1, 2]" in r.loop.reason


def test_findings_are_never_written_unreadable(tmp_path):
    from verify.errors import TraceFormatError
    from verify.searches.findings import save_finding

    # a stop fraction of 1/3^9000 is exact but longer than a trace file may hold
    model = Model("fsync", 2, (1, 1), True, None)
    lam_model = Model("fsync", 2, (1, 1), False, exact(Fraction(1, 3**22000)))
    lam = exact(Fraction(2, 3**22000))  # travels exactly delta along a segment of 1/2
    trace = Trace(
        "gather42",
        None,
        lam_model,
        (point(0, 0), point(1, 0)),
        (Step((Move(0, (1,), lam), Move(1, (0,), lam))),),
        claim="demo",
    )
    assert replay_trace(trace).valid
    with pytest.raises(TraceFormatError, match="more than the 10000"):
        save_finding(trace, tmp_path)
    assert list(tmp_path.iterdir()) == []
    # any string survives a round trip, even a lone surrogate
    odd = Trace(
        "gather42",
        None,
        model,
        (point(0, 0), point(1, 0)),
        (Step((Move(0, (1,)), Move(1, (0,)))),),
        claim="mine:x\ud800y",  # a claim of yours (module:function) replays unloaded
        meta={"note": "\u00e9\ud800"},
    )
    path = save_finding(odd, tmp_path)
    assert replay_file(path).valid
