"""Gathering that lasts: every robot on one point, and nothing can make one leave it.

The standard definition (a robot that meets the others and then leaves has not gathered):
a configuration is *gathered* when all robots stand on one point, no robot is in the middle
of a cycle towards somewhere else (ASYNC: it looked earlier and has not ended), and the
algorithm keeps every robot there under every legal activation. On a single point a robot
sees no other position (views show distinct positions other than its own), so the last
condition is that the robogram, shown nothing, allows no destination but the robot's own
position, in any frame. A configuration where the robots are only momentarily on one point
is a *meeting* (:func:`is_meeting`), reported apart and never counted as gathering.
"""

from __future__ import annotations

from collections.abc import Sequence

from algorithms.geometry.point import Point
from algorithms.registry import AlgorithmSpec
from verify.model.asynchrony import Cycle

__all__ = ["is_meeting", "stays_gathered"]


def is_meeting(config: Sequence[Point]) -> bool:
    """All robots on one point (for now)."""
    return all(p == config[0] for p in config)


def stays_gathered(
    config: Sequence[Point],
    algorithm: AlgorithmSpec,
    variant: str | None,
    cycles: Sequence[Cycle | None] | None = None,
) -> bool:
    """All robots on one point for good: no open cycle leads elsewhere, and the robogram,
    shown nothing, keeps a robot where it is (its only allowed destination is its own
    position; the origin of its frame, so no frame makes it move)."""
    if not is_meeting(config):
        return False
    point = config[0]
    if cycles is not None and any(c is not None and c.dest != point for c in cycles):
        return False
    # the robot's frame has its origin at the robot (any rotation or scale maps the origin to
    # itself); written as point - point so that float coordinates stay floats
    own = Point(point.x - point.x, point.y - point.y)
    return all(d == own for d in algorithm.destinations(own, (), variant))
