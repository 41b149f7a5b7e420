"""Gathering that lasts: robots that meet and split again, or meet while one of them is still
on its way elsewhere, have not gathered; a meeting is reported apart (met_at)."""

from __future__ import annotations

import io
import json

import pytest

from algorithms.field import exact
from algorithms.geometry import centroid
from algorithms.geometry.point import Point, point
from algorithms.geometry.similarity import Similarity
from verify import register_robogram, replay, save_trace
from verify.cli.main import main
from verify.model.asynchrony import End, Look, MoveTo
from verify.model.gathering import is_meeting, stays_gathered
from verify.model.model import Model
from verify.model.semantics import Move, Step
from verify.model.trace import Trace
from verify.model.user_robograms import register_robogram as _register


def leave_when_alone(own, others, variant=None):
    """To the centroid of what it sees; shown nothing, one unit along its own x axis."""
    if not others:
        return (Point(own.x + 1, own.y),)
    return (centroid(own, *others),)


def stay_when_alone(own, others, variant=None):
    return (centroid(own, *others),)


def go_to_first(own, others, variant=None):
    return (others[0],) if others else (own,)


LEAVE, STAY, FIRST = "tests:leave_when_alone", "tests:stay_when_alone", "tests:go_to_first"


@pytest.fixture(autouse=True)
def robograms():
    """Registered for each test (other tests reset the registry of users' robograms)."""
    for fn, name in ((leave_when_alone, LEAVE), (stay_when_alone, STAY), (go_to_first, FIRST)):
        assert register_robogram(fn, name) == name


LINE = (point(0, 0), point(2, 0), point(1, 0))
HALF_TURN = Similarity.rotation(6)  # 180 degrees


def _meet_then_round(algorithm: str) -> Trace:
    """FSYNC: all three meet at (1, 0); then each, shown nothing, acts in its own frame."""
    model = Model("fsync", 3, (2, 2), True, None)
    meet = Step((Move(0, (1, 2)), Move(1, (0, 2)), Move(2, (0, 1))))
    alone = Step((Move(0, ()), Move(1, (), frame=HALF_TURN), Move(2, ())))
    return Trace(algorithm, None, model, LINE, (meet, alone))


def test_robots_that_meet_and_split_again_have_not_gathered(tmp_path):
    r = replay(_meet_then_round(LEAVE))
    assert r.valid and r.met_at == 1 and r.gathered_at is None
    assert not is_meeting(r.states[-1])  # one went right, one left
    # the same run with a robogram that stays when alone has gathered, for good
    s = replay(_meet_then_round(STAY))
    assert s.valid and s.met_at == 1 and s.gathered_at == 1
    # the command line says so too, and --json reports both
    save_trace(_meet_then_round(LEAVE), tmp_path / "split.json")
    out = io.StringIO()
    assert main(["replay", str(tmp_path / "split.json")], out, io.StringIO()) == 0  # registered above
    assert "not gathered (the robots meet after step 1 but do not stay together)" in out.getvalue()
    out = io.StringIO()
    main(["replay", "--json", str(tmp_path / "split.json")], out, io.StringIO())
    data = json.loads(out.getvalue())
    assert data["met_at"] == 1 and data["gathered_at"] is None


def test_a_meeting_while_a_robot_is_still_moving_away_is_not_gathering():
    """ASYNC: robot 0 looks and heads for (2, 0); the others join it at (0, 0) before it moves."""
    model = Model("async", 3, (1, 1), True, None)
    events = (
        Look(0, (1,)),  # robot 0 sees robot 1 at (2, 0): destination (2, 0)
        Look(1, (0,)),
        MoveTo(1, exact(1)),
        End(1),  # robot 1 goes to (0, 0)
        Look(2, (0,)),
        MoveTo(2, exact(1)),
        End(2),  # robot 2 goes to (0, 0): all three meet
        MoveTo(0, exact(1)),
        End(0),  # robot 0 leaves for (2, 0)
    )
    trace = Trace(FIRST, None, model, (point(0, 0), point(2, 0), point(4, 0)), (), events=events)
    r = replay(trace)
    assert r.valid and r.unit == "event"
    assert r.met_at == 6 and is_meeting(r.states[5])  # after the 6th event all stand on (0, 0)
    assert r.gathered_at is None
    assert r.states[-1][0] == point(2, 0)


def test_only_a_fixed_point_of_the_robogram_is_gathered():
    spec_leave = _spec(LEAVE)
    spec_stay = _spec(STAY)
    here = (point(1, 1),) * 3
    assert is_meeting(here) and not stays_gathered(here, spec_leave, None) and stays_gathered(here, spec_stay, None)
    assert not stays_gathered(LINE, spec_stay, None)


def _spec(name):
    from algorithms.registry import get_algorithm

    return get_algorithm(name)


def test_registering_again_replaces(tmp_path):
    assert _register(stay_when_alone, "tests:stay_when_alone") == STAY
