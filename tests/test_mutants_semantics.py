"""One Look-Compute-Move round, choice by choice: frames and the agreement, several allowed
destinations and the choice among them, the stop contract, and each reason a round is
refused. Expected positions are worked out by hand."""

from __future__ import annotations

from fractions import Fraction

import pytest

from algorithms.field import SQRT3, exact
from algorithms.geometry import Point, Similarity, point
from algorithms.registry import get_algorithm
from verify.errors import IllegalChoice
from verify.model.model import Model
from verify.model.semantics import (
    Move,
    Step,
    apply_step,
    check_stop,
    compute,
    is_gathered,
    local_frame,
    observe,
)

G42 = get_algorithm("gather42")
GOL = get_algorithm("golines")
HALF = exact(1) / 2
SSYNC = Model("ssync", 3, (1, 2), False, exact(1) / 10)
RIGID = Model("ssync", 3, (1, 2), True, None)
YAXIS = Model("ssync", 3, (2, 2), False, exact(1) / 10, "y-axis")
#: Robot 0 below a top line holding robots 1 and 2 outside its Go-lines: under Algorithm 2
#: it may go to either intersection of a Go-line with the top line, (-sqrt3, 3) or (sqrt3, 3).
TWO_WAYS = (point(0, 0), point(-3, 3), point(3, 3))


def test_is_gathered():
    assert is_gathered((point(1, 2),))
    assert is_gathered((point(1, 2), point(1, 2), point(1, 2)))
    assert not is_gathered((point(1, 2), point(1, 2), point(1, 3)))
    assert not is_gathered((point(0, 2), point(1, 2), point(1, 2)))


def test_local_frames_put_the_robot_at_the_origin():
    own = point(3, 1)
    assert local_frame(None, own).apply(point(4, 3)) == point(1, 2)
    f = local_frame(Similarity.rotation(3), own)  # 90 degrees
    assert f.apply(own) == point(0, 0)
    assert f.apply(point(4, 3)) == point(-2, 1)  # (1, 2) turned by 90 degrees
    # the frame's own translation is ignored
    assert local_frame(Similarity(exact(1), exact(0), False, exact(5), exact(5)), own).apply(own) == point(0, 0)


def test_observe_expresses_the_view_in_the_robot_frame():
    config = (point(1, 1), point(3, 1), point(1, 4))
    local, own, others = observe(config, 0, (1, 2), Similarity.scaling(2), SSYNC)
    assert own == point(0, 0) and others == (point(4, 0), point(0, 6))
    assert local.apply(point(1, 1)) == point(0, 0)
    with pytest.raises(IllegalChoice, match="the frame of robot 0 breaks the 'y-axis' agreement"):
        observe(TWO_WAYS, 0, (1, 2), Similarity.rotation(1), YAXIS)
    observe(TWO_WAYS, 0, (1, 2), Similarity.linear(-2, 0, mirror=True), YAXIS)  # x mirrored: allowed
    with pytest.raises(IllegalChoice, match="must be shown"):
        observe(config, 0, (), None, SSYNC)


def test_observe_drops_a_twin_on_the_observer_point():
    model = Model("ssync", 3, (2, 2), False, exact(1) / 10, "none", "own-point")
    config = (point(0, 0), point(0, 0), point(4, 0))
    _, own, others = observe(config, 0, (1, 2), None, model)
    assert own == point(0, 0) and others == (point(4, 0),)


def test_choices_among_several_destinations():
    left, right = Point(-SQRT3, exact(3)), Point(SQRT3, exact(3))
    assert compute(TWO_WAYS, Move(0, (1, 2), choice=0), GOL, None, YAXIS) == left
    assert compute(TWO_WAYS, Move(0, (1, 2), choice=1), GOL, None, YAXIS) == right
    with pytest.raises(IllegalChoice, match="robot 0 may go to 2 destinations; the move needs a choice"):
        compute(TWO_WAYS, Move(0, (1, 2)), GOL, None, YAXIS)
    for bad in (2, -1):
        with pytest.raises(IllegalChoice, match=f"choice {bad} is out of range: robot 0 has 2 allowed destination"):
            compute(TWO_WAYS, Move(0, (1, 2), choice=bad), GOL, None, YAXIS)
    # one destination: choice 0 is the only one
    assert compute(TWO_WAYS, Move(1, (0, 2), choice=0), GOL, None, YAXIS) == compute(
        TWO_WAYS, Move(1, (0, 2)), GOL, None, YAXIS
    )
    with pytest.raises(IllegalChoice, match="choice 1 is out of range: robot 1 has 1 allowed"):
        compute(TWO_WAYS, Move(1, (0, 2), choice=1), GOL, None, YAXIS)


def test_choices_index_the_robot_own_ordering():
    # in a frame with x mirrored the robot lists the destinations the other way round
    mirrored = Similarity.linear(-1, 0, mirror=True)
    left, right = Point(-SQRT3, exact(3)), Point(SQRT3, exact(3))
    assert compute(TWO_WAYS, Move(0, (1, 2), frame=mirrored, choice=0), GOL, None, YAXIS) == right
    assert compute(TWO_WAYS, Move(0, (1, 2), frame=mirrored, choice=1), GOL, None, YAXIS) == left
    # scaled and translated robot: the destination is mapped back to global coordinates
    scaled = Similarity.scaling(3)
    assert compute(TWO_WAYS, Move(0, (1, 2), frame=scaled, choice=1), GOL, None, YAXIS) == right


def test_destination_in_global_coordinates_under_any_frame():
    config = (point(2, 2), point(6, 2), point(9, 9))
    for frame in (None, Similarity.rotation(5), Similarity.linear(3, 4, mirror=True), Similarity.scaling(HALF)):
        assert compute(config, Move(0, (1,), frame=frame), G42, None, SSYNC) == point(4, 2)


def test_check_stop_contract():
    own, dest = point(0, 0), point(3, 4)  # a move of length 5
    for bad in (exact(0), exact(-1), exact(3) / 2, 1 + SQRT3 / 100):
        with pytest.raises(IllegalChoice, match=r"outside \(0, 1\]"):
            check_stop(own, dest, bad, SSYNC, 0)
    check_stop(own, dest, exact(1), SSYNC, 0)
    check_stop(own, dest, exact(1), RIGID, 0)  # a full move is rigid
    check_stop(own, own, exact(1), SSYNC, 0)  # and needs no length
    with pytest.raises(IllegalChoice, match=r"robot 2 stops at 1/2 < 1 in a rigid model"):
        check_stop(own, dest, HALF, RIGID, 2)
    check_stop(own, dest, exact(1) / 50, SSYNC, 0)  # travels 1/10 = delta exactly
    with pytest.raises(IllegalChoice) as e:
        check_stop(own, dest, exact(1) / 51, SSYNC, 1)
    assert str(e.value) == (
        "robot 1 stops at 1/51 of its way, travelling less than delta = 1/10 (squared distance 25/2601 < 1/100)"
    )
    # only the length counts, not the direction
    check_stop(point(1, 1), point(-2, -3), exact(1) / 50, SSYNC, 0)
    with pytest.raises(IllegalChoice, match="less than delta"):
        check_stop(point(1, 1), point(-2, -3), exact(1) / 51, SSYNC, 0)


def test_each_refused_round_is_named():
    cases = [
        (Step((Move(3, (0,)),)), "robot 3 does not exist (robots are 0..2)"),
        (Step((Move(-1, (0,)),)), "robot -1 does not exist"),
        (Step((Move("0", (1,)),)), "robot '0' does not exist"),  # type: ignore[arg-type]
        (Step((Move(0, (1,)), Move(0, (2,)))), "a robot is listed twice in one round"),
        (Step(()), "a round needs at least one active robot"),
    ]
    config = (point(0, 0), point(4, 0), point(0, 4))
    for step, message in cases:
        with pytest.raises(IllegalChoice) as e:
            apply_step(config, step, G42, None, SSYNC)
        assert message in str(e.value)
    fsync = Model("fsync", 3, (1, 2), False, exact(1) / 10)
    with pytest.raises(IllegalChoice, match=r"FSYNC activates every robot; robots \[0, 2\] have no move"):
        apply_step(config, Step((Move(1, (0,)),)), G42, None, fsync)
    out = apply_step(config, Step(tuple(Move(i, ((i + 1) % 3,)) for i in range(3))), G42, None, fsync)
    assert out.config == (point(2, 0), point(2, 2), point(0, 2))


def test_a_refused_stop_names_its_robot():
    config = (point(0, 0), point(4, 0), point(0, 8))
    with pytest.raises(IllegalChoice, match=r"^robot 1 stops at 1/100 of its way, travelling less than delta"):
        apply_step(config, Step((Move(0, (1,)), Move(1, (0,), exact(1) / 100))), G42, None, SSYNC)


def test_a_round_moves_each_active_robot_from_the_same_snapshot():
    config = (point(0, 0), point(4, 0), point(0, 8))
    # robots 0 and 1 look at each other at once: each goes halfway to where the other was
    step = Step((Move(0, (1,)), Move(1, (0,), HALF)))
    out = apply_step(config, step, G42, None, SSYNC)
    assert out.config == (point(2, 0), point(3, 0), point(0, 8))
    assert out.destinations == {0: point(2, 0), 1: point(2, 0)}  # the target, not the stop
    # a partial stop lands at own + lam (dest - own), also off the axes
    config2 = (point(1, 1), point(5, 9), point(0, 8))
    out2 = apply_step(config2, Step((Move(0, (1,), exact(1) / 4),)), G42, None, SSYNC)
    # destination (3, 5); a quarter of the way from (1, 1)
    assert out2.config[0] == point(Fraction(3, 2), 2) and out2.destinations == {0: point(3, 5)}
    assert out2.config[1:] == config2[1:]
