"""One round of the Look-Compute-Move cycle under FSYNC or SSYNC, driven by data.

Every nondeterministic choice of a round is a value: who is active, whom each active
robot sees (``view``), its local frame (``frame``), which allowed destination it takes
(``choice``) and where its move stops (``stop``). :func:`apply_step` either performs the
round exactly or raises :class:`~verify.errors.IllegalChoice` naming the first choice the
model forbids.
"""

from __future__ import annotations

from collections.abc import Sequence
from dataclasses import dataclass

from algorithms.field import QSqrt3, brief, exact
from algorithms.geometry.point import Point
from algorithms.geometry.similarity import Similarity
from algorithms.registry import AlgorithmSpec
from verify.errors import IllegalChoice
from verify.model.model import Model
from verify.model.views import check_view

__all__ = [
    "Configuration",
    "Move",
    "Step",
    "StepOutcome",
    "apply_step",
    "compute",
    "is_gathered",
    "local_frame",
    "observe",
]

Configuration = tuple[Point, ...]
ONE = exact(1)


@dataclass(frozen=True, slots=True)
class Move:
    """The adversary's choices for one active robot in one round."""

    robot: int
    view: tuple[int, ...]
    stop: QSqrt3 = ONE
    #: The robot's local axes (rotation, scale, handedness; the translation is ignored:
    #: the origin is the robot's position). None = the global axes.
    frame: Similarity | None = None
    #: Index among several allowed destinations (None when there is only one).
    choice: int | None = None


@dataclass(frozen=True, slots=True)
class Step:
    """One round: the moves of the active robots."""

    moves: tuple[Move, ...]


@dataclass(frozen=True, slots=True)
class StepOutcome:
    """The configuration after a round and each active robot's global destination."""

    config: Configuration
    destinations: dict[int, Point]


def is_gathered(config: Sequence[Point]) -> bool:
    """All robots on one point."""
    return all(p == config[0] for p in config)


def local_frame(frame: Similarity | None, own: Point) -> Similarity:
    """The global-to-local map: the frame's axes, with the origin at the robot's position.

    A frame in a trace gives only the rotation, scale and handedness of the robot's axes
    (the paper puts each robot's origin at its own position); None means the global axes.
    """
    if frame is None:
        frame = Similarity.identity()
    return frame.with_origin_at(own)


def observe(
    config: Configuration, robot: int, view: tuple[int, ...], frame: Similarity | None, model: Model
) -> tuple[Similarity, Point, tuple[Point, ...]]:
    """Look: check the view and frame, and express what the robot sees in its frame."""
    check_view(config, robot, view, model)
    if frame is not None and not model.admits_frame(frame):
        raise IllegalChoice(f"the frame of robot {robot} breaks the {model.agreement!r} agreement")
    own = config[robot]
    local = local_frame(frame, own)
    # A robot on the observer's own point (shown under the "own-point" reading) adds
    # nothing to what it perceives: multiplicities are invisible.
    return local, local.apply(own), tuple(local.apply(config[j]) for j in view if config[j] != own)


def compute(
    config: Configuration,
    move: Move,
    algorithm: AlgorithmSpec,
    variant: str | None,
    model: Model,
) -> Point:
    """Look and Compute for one robot: its destination in global coordinates."""
    i = move.robot
    frame, local_own, local_others = observe(config, i, move.view, move.frame, model)
    options = algorithm.destinations(local_own, local_others, variant)
    if move.choice is None:
        if len(options) != 1:
            raise IllegalChoice(f"robot {i} may go to {len(options)} destinations; the move needs a choice")
        local_dest = options[0]
    else:
        if not 0 <= move.choice < len(options):
            raise IllegalChoice(
                f"choice {move.choice} is out of range: robot {i} has {len(options)} allowed destination(s)"
            )
        local_dest = options[move.choice]
    if move.frame is None:
        # Identity axes: the frame is a translation, undone without building an inverse.
        own = config[i]
        return Point(local_dest.x + own.x, local_dest.y + own.y)
    return frame.inverse().apply(local_dest)


def check_stop(own: Point, dest: Point, stop: QSqrt3, model: Model, robot: int) -> None:
    """The non-rigid move contract: reach the target, or travel at least delta."""
    if not (0 < stop <= 1):  # type: ignore[operator]
        raise IllegalChoice(f"stop {brief(stop)} of robot {robot} is outside (0, 1]")
    if stop == 1:
        return
    if model.rigid:
        raise IllegalChoice(f"robot {robot} stops at {brief(stop)} < 1 in a rigid model")
    dx = dest.x - own.x
    dy = dest.y - own.y
    travelled2 = stop * stop * (dx * dx + dy * dy)
    delta = model.delta
    assert delta is not None
    if travelled2 < delta * delta:
        raise IllegalChoice(
            f"robot {robot} stops at {brief(stop)} of its way, travelling less than delta = {brief(delta)} "
            f"(squared distance {brief(travelled2)} < {brief(delta * delta)})"
        )


def apply_step(
    config: Configuration,
    step: Step,
    algorithm: AlgorithmSpec,
    variant: str | None,
    model: Model,
) -> StepOutcome:
    """Perform one FSYNC/SSYNC round exactly; every robot looks at ``config``."""
    n = len(config)
    active = [m.robot for m in step.moves]
    for r in active:
        if type(r) is not int or not 0 <= r < n:
            raise IllegalChoice(f"robot {r!r} does not exist (robots are 0..{n - 1})")
    if len(set(active)) != len(active):
        raise IllegalChoice("a robot is listed twice in one round")
    if not active:
        raise IllegalChoice("a round needs at least one active robot")
    if model.scheduler == "fsync" and len(active) != n:
        missing = sorted(set(range(n)) - set(active))
        raise IllegalChoice(f"FSYNC activates every robot; robots {missing} have no move")
    new = list(config)
    dests: dict[int, Point] = {}
    for move in step.moves:
        own = config[move.robot]
        dest = compute(config, move, algorithm, variant, model)
        check_stop(own, dest, move.stop, model, move.robot)
        dests[move.robot] = dest
        if move.stop == 1:
            new[move.robot] = dest
        else:
            lam = move.stop
            new[move.robot] = Point(own.x + lam * (dest.x - own.x), own.y + lam * (dest.y - own.y))
    return StepOutcome(tuple(new), dests)
