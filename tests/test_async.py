"""The ASYNC scheduler: Look / Move / End events, mid-move observations, async traces."""

from __future__ import annotations

import io
import json
from fractions import Fraction

import pytest
from hypothesis import given
from hypothesis import strategies as st

from algorithms.field import SQRT3, exact
from algorithms.geometry import Point, Similarity, point
from algorithms.registry import get_algorithm
from verify.claims.replay import replay_file, replay_trace
from verify.cli.main import main
from verify.errors import IllegalChoice
from verify.files import write_json_atomic
from verify.model.adversary import simulate_async
from verify.model.asynchrony import End, Look, MoveTo, apply_event, initial_state
from verify.model.model import Model
from verify.model.trace import Loop, Trace, encode_trace
from verify.model.trace_reader import decode_trace

GO = get_algorithm("golines")
M = Model("async", 4, (1, 2), False, exact(1) / 10, "y-axis")
# robot 0 low on the left, robot 1 above it, robots 2 and 3 on a top line
CONFIG = (point(0, 0), point(0, 3), point(-4, 6), point(4, 6))


def run(events, config=CONFIG, model=M):
    state = initial_state(config)
    for e in events:
        state = apply_event(state, e, GO, None, model)
    return state


def test_look_then_move_in_advances_then_end():
    # robot 0 sees only robot 1, straight above it: destination (0, 3)
    s = run([Look(0, (1,)), MoveTo(0, exact(Fraction(1, 3)))])
    assert s.positions[0] == point(0, 1)
    assert s.cycles[0].dest == point(0, 3)
    s = run([Look(0, (1,)), MoveTo(0, exact(Fraction(1, 3))), MoveTo(0, exact(1)), End(0)])
    assert s.positions[0] == point(0, 3) and s.cycles[0] is None


def test_a_robot_is_seen_mid_move_at_its_exact_intermediate_point():
    # robot 1 (at (0, 3)) sees robot 3 at (4, 6): outside its Go-lines (h = 3, reach sqrt3)
    # pseudocode: perpendicular from (4, 6) meets the right Go-line at (4, 3 + 4 sqrt3).
    events = [Look(1, (3,)), MoveTo(1, exact(Fraction(1, 4)))]
    s = run(events)
    mid = Point(exact(1), 3 + SQRT3)
    assert s.positions[1] == mid
    # robot 0 now looks and sees robot 1 in the middle of its move
    s = run(events + [Look(0, (1,))])
    # from (0, 0): (1, 3 + sqrt3) is inside its Go-lines, so it goes to (1, sqrt3)
    assert s.cycles[0].dest == Point(exact(1), SQRT3)


@pytest.mark.parametrize(
    "events, message",
    [
        ([Look(0, (1,)), Look(0, (1,))], "looks while its previous cycle has not ended"),
        ([MoveTo(0, exact(Fraction(1, 2)))], "moves without a Look"),
        ([End(0)], "ends a cycle without a Look"),
        (
            [Look(0, (1,)), MoveTo(0, exact(Fraction(1, 2))), MoveTo(0, exact(Fraction(1, 4)))],
            "moves backwards",
        ),
        ([Look(0, (1,)), MoveTo(0, exact(Fraction(3, 2)))], "past its destination"),
        ([Look(0, (1,)), MoveTo(0, exact(Fraction(1, 100))), End(0)], "before travelling delta"),
        ([Look(0, (1, 2, 3))], "must be shown 1 or 2"),
        ([Look(0, (0,))], "cannot list itself"),
        ([Look(0, (1,), Similarity.rotation(1))], "breaks the 'y-axis' agreement"),
        ([Look(0, (1,), Similarity.reflection())], "breaks the 'y-axis' agreement"),
    ],
)
def test_illegal_events(events, message):
    with pytest.raises(IllegalChoice, match=message):
        run(events)


def test_y_preserving_frames_are_allowed_and_choice_indexes_local_order():
    mirror = Similarity.linear(-2, 0, mirror=True)  # x mirrored, unit halved
    # robot 0 sees robots 2 and 3 on the top line: B(2.2.a), both intersections allowed
    s0 = run([Look(0, (2, 3), None, 0)])
    s1 = run([Look(0, (2, 3), mirror, 0)])
    assert s0.cycles[0].dest == Point(-2 * SQRT3, exact(6))
    assert s1.cycles[0].dest == Point(2 * SQRT3, exact(6))  # local order is mirrored
    with pytest.raises(IllegalChoice, match="needs a choice"):
        run([Look(0, (2, 3))])
    with pytest.raises(IllegalChoice, match="out of range"):
        run([Look(0, (2, 3), None, 2)])


def test_ending_after_delta_and_waiting_robots():
    # lam = 1/20 of a way of 3 travels 3/20 > delta = 1/10
    s = run([Look(0, (1,)), MoveTo(0, exact(Fraction(1, 20))), End(0)])
    assert s.cycles[0] is None and s.positions[0] == Point(exact(0), exact(Fraction(3, 20)))
    # robot 2 on the top line sees robot 0 below: it waits, and may end at once
    s = run([Look(2, (0,)), End(2)])
    assert s.positions[2] == CONFIG[2]
    rigid = Model("async", 4, (1, 2), True, None, "y-axis")
    with pytest.raises(IllegalChoice, match="rigid"):
        run([Look(0, (1,)), MoveTo(0, exact(Fraction(1, 2))), End(0)], model=rigid)


def test_k_counts_self_view_rule():
    m = Model("async", 4, (1, 2), False, exact(1) / 10, "y-axis", "k-counts-self")
    s = run([Look(0, ())], model=m)  # K = 1: the robot sees only itself
    assert s.cycles[0].dest == CONFIG[0]
    s = run([Look(0, (3,))], model=m)  # K = 2: one other robot
    with pytest.raises(IllegalChoice):
        run([Look(0, (1, 2))], model=m)  # K = 3 is outside k = [1, 2]
    assert s.cycles[0] is not None


def _initial(draw_points):
    return tuple(point(x, y) for x, y in draw_points)


@given(
    st.lists(st.tuples(st.integers(-20, 20), st.integers(-20, 20)), min_size=3, max_size=7, unique=True),
    st.integers(0, 10**6),
    st.sampled_from(["pseudocode", "prose"]),
)
def test_async_simulation_replays_exactly(tmp_path_factory, pts, seed, variant):
    n = len(pts)
    model = Model("async", n, (1, n - 2), False, exact(1) / 4, "y-axis")
    trace, _ = simulate_async(GO, variant, model, _initial(pts), events=60, seed=seed)
    path = tmp_path_factory.mktemp("async") / "run.json"
    write_json_atomic(path, encode_trace(trace))
    r = replay_file(path)
    assert r.valid, r.error
    assert r.states == trace.states and r.steps == 60
    assert decode_trace(json.loads(path.read_text())) == trace


def test_async_replay_cli_json_and_errors(tmp_path):
    trace = Trace(
        "golines",
        None,
        M,
        CONFIG,
        (),
        events=(Look(0, (1,)), MoveTo(0, exact(1)), End(0)),
        expect={"gathered": False},
    )
    good = tmp_path / "good.json"
    write_json_atomic(good, encode_trace(trace))
    out, err = io.StringIO(), io.StringIO()
    assert main(["replay", "--json", str(good)], out, err) == 0
    obj = json.loads(out.getvalue())
    assert obj["valid"] and obj["steps"] == 3 and obj["expect_met"] is True
    assert obj["states"][0][0] == ["0", "0"] and obj["states"][1][0] == ["0", "3"]
    bad = json.loads(good.read_text())
    bad["events"][2] = {"look": 0, "view": [1]}
    f = tmp_path / "bad.json"
    f.write_text(json.dumps(bad))
    out, err = io.StringIO(), io.StringIO()
    assert main(["replay", str(f)], out, err) == 2
    assert err.getvalue().count("\n") == 1
    assert "events[2]: robot 0 looks while its previous cycle has not ended" in err.getvalue()
    for broken, message in [
        ({"look": 0, "move": 0}, "exactly one of"),
        ({"move": 0}, "missing field 'to'"),
        ({"end": 0, "to": "1"}, "unknown field 'to'"),
        ({"move": 0, "to": 0.5}, "not allowed"),
    ]:
        bad["events"][2] = broken
        f.write_text(json.dumps(bad))
        out, err = io.StringIO(), io.StringIO()
        assert main(["replay", str(f)], out, err) == 2, broken
        assert message in err.getvalue()


def test_async_steps_and_events_are_not_mixed(tmp_path):
    data = encode_trace(Trace("golines", None, M, CONFIG, (), events=(Look(0, (1,)),)))
    data["steps"] = []
    f = tmp_path / "x.json"
    f.write_text(json.dumps(data))
    r = replay_file(f)
    assert not r.valid and 'lists "events", not "steps"' in r.error


def test_async_loop_with_open_cycles():
    # Two robots on a horizontal line see each other: each builds the equilateral apex,
    # and a lasso needs the same open-cycle pattern at both ends.
    model = Model("async", 3, (1, 1), False, exact(1) / 10, "y-axis")
    config = (point(0, 0), point(2, 0), point(1, -5))
    events = (Look(0, (1,)), MoveTo(0, exact(1)), End(0))
    r = replay_trace(Trace("golines", None, model, config, (), events=events, loop=Loop(0, (0, 1, 2))))
    assert r.valid and not r.loop.valid  # the configuration changed shape
    # a waiting robot repeating forever while others never act is unfair
    waits = (Look(0, (2,)), End(0))  # robot 0 sees robot 2 below it: it waits
    r = replay_trace(Trace("golines", None, model, config, (), events=waits, loop=Loop(0, (0, 1, 2))))
    assert r.valid and not r.loop.valid and "never act" in r.loop.reason


@pytest.mark.parametrize(
    "events, message",
    [
        (
            [{"look": 0, "view": [1]}, {"move": 0, "to": "1/100"}, {"end": 0}],
            "events[2]: robot 0 ends its cycle at 1/100",
        ),
        (
            [{"look": 0, "view": [1]}, {"move": 0, "to": "1/2"}, {"move": 0, "to": "1/3"}],
            "events[2]: robot 0 moves backwards",
        ),
        ([{"look": 0, "view": [1]}, {"look": 0, "view": [1]}], "events[1]: robot 0 looks while"),
        ([{"look": 0, "view": [1, 2, 3]}], "events[0]: robot 0 is shown 3 positions"),
        ([{"look": 0, "view": [1], "frame": {"m": ["0", "1"]}}], "breaks the 'y-axis' agreement"),
    ],
)
def test_illegal_async_files_exit_2_with_one_line(tmp_path, events, message):
    data = encode_trace(Trace("golines", None, M, CONFIG, (), events=()))
    data["events"] = events
    f = tmp_path / "bad.json"
    f.write_text(json.dumps(data))
    out, err = io.StringIO(), io.StringIO()
    assert main(["replay", str(f)], out, err) == 2
    assert err.getvalue().count("\n") == 1 and message in err.getvalue(), err.getvalue()
