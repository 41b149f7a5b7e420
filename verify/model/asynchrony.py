"""The ASYNC scheduler: Look, Move and End events of different robots interleave.

A robot is idle or inside a cycle. ``Look`` (idle robots only) takes a snapshot of the
current positions of the robots in its view, possibly in the middle of their moves, and
computes the destination at once (an oblivious robot's Compute depends only on that
snapshot, so when it happens does not matter). ``Move`` advances it to fraction ``to``
of the segment from where it looked to its destination, never backwards. ``End`` closes
the cycle, legal once the destination is reached or the robot has travelled at least
delta in this cycle (the non-rigid contract). Every event is a value; an execution is an
initial configuration and a list of events.
"""

from __future__ import annotations

from dataclasses import dataclass

from algorithms.field import QSqrt3, brief, exact
from algorithms.geometry.point import Point
from algorithms.geometry.similarity import Similarity
from algorithms.registry import AlgorithmSpec
from verify.errors import IllegalChoice
from verify.model.model import Model
from verify.model.semantics import ONE, Configuration, Move, compute

__all__ = ["AsyncState", "Cycle", "End", "Event", "Look", "MoveTo", "apply_event", "initial_state"]

ZERO = exact(0)


@dataclass(frozen=True, slots=True)
class Look:
    """Robot ``robot`` looks, is shown ``view``, and (if it may) picks ``choice``."""

    robot: int
    view: tuple[int, ...]
    frame: Similarity | None = None
    choice: int | None = None


@dataclass(frozen=True, slots=True)
class MoveTo:
    """Robot ``robot`` advances to fraction ``to`` of its current segment."""

    robot: int
    to: QSqrt3


@dataclass(frozen=True, slots=True)
class End:
    """Robot ``robot`` ends its cycle."""

    robot: int


Event = Look | MoveTo | End


@dataclass(frozen=True, slots=True)
class Cycle:
    """A robot between Look and End: where it looked from, its destination, its progress."""

    start: Point
    dest: Point
    lam: QSqrt3


@dataclass(frozen=True, slots=True)
class AsyncState:
    """Positions of all robots and the open cycle (or None) of each."""

    positions: Configuration
    cycles: tuple[Cycle | None, ...]


def initial_state(config: Configuration) -> AsyncState:
    return AsyncState(config, (None,) * len(config))


def _robot(state: AsyncState, r: object) -> int:
    n = len(state.positions)
    if type(r) is not int or not 0 <= r < n:
        raise IllegalChoice(f"robot {r!r} does not exist (robots are 0..{n - 1})")
    return r


def may_end(cycle: Cycle, model: Model) -> bool:
    """The non-rigid contract: destination reached, or at least delta travelled."""
    if cycle.lam == 1 or cycle.dest == cycle.start:
        return True
    if model.rigid:
        return False
    dx = cycle.dest.x - cycle.start.x
    dy = cycle.dest.y - cycle.start.y
    delta = model.delta
    assert delta is not None
    return cycle.lam * cycle.lam * (dx * dx + dy * dy) >= delta * delta


def apply_event(
    state: AsyncState, event: Event, algorithm: AlgorithmSpec, variant: str | None, model: Model
) -> AsyncState:
    """Perform one event exactly, or raise IllegalChoice naming what the model forbids."""
    i = _robot(state, event.robot)
    cycle = state.cycles[i]
    cycles = list(state.cycles)
    if isinstance(event, Look):
        if cycle is not None:
            raise IllegalChoice(f"robot {i} looks while its previous cycle has not ended")
        move = Move(i, event.view, ONE, event.frame, event.choice)
        dest = compute(state.positions, move, algorithm, variant, model)
        cycles[i] = Cycle(state.positions[i], dest, ZERO)
        return AsyncState(state.positions, tuple(cycles))
    if cycle is None:
        kind = "moves" if isinstance(event, MoveTo) else "ends a cycle"
        raise IllegalChoice(f"robot {i} {kind} without a Look")
    if isinstance(event, MoveTo):
        lam = event.to
        if lam > 1:
            raise IllegalChoice(f"robot {i} moves to {brief(lam)}, past its destination (at most 1)")
        if lam < cycle.lam:
            raise IllegalChoice(f"robot {i} moves backwards, from {brief(cycle.lam)} to {brief(lam)} of its way")
        s, d = cycle.start, cycle.dest
        pos = d if lam == 1 else Point(s.x + lam * (d.x - s.x), s.y + lam * (d.y - s.y))
        positions = list(state.positions)
        positions[i] = pos
        cycles[i] = Cycle(s, d, lam)
        return AsyncState(tuple(positions), tuple(cycles))
    if not may_end(cycle, model):
        if model.rigid:
            why = "before reaching its destination (rigid model)"
        else:
            why = f"before travelling delta = {brief(model.delta)}"  # type: ignore[arg-type]
        raise IllegalChoice(f"robot {i} ends its cycle at {brief(cycle.lam)} of its way, {why}")
    cycles[i] = None
    return AsyncState(state.positions, tuple(cycles))
