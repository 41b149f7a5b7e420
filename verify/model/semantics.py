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
    "choose",
    "local_frame",
    "look",
    "observe",
    "to_global",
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
    _check_look(config, robot, view, frame, model)
    own = config[robot]
    local = local_frame(frame, own)
    return local, local.apply(own), look(config, robot, view, frame)


def _check_look(
    config: Configuration, robot: int, view: tuple[int, ...], frame: Similarity | None, model: Model
) -> None:
    check_view(config, robot, view, model)
    if frame is not None and not model.admits_frame(frame):
        raise IllegalChoice(f"the frame of robot {robot} breaks the {model.agreement!r} agreement")


def look(config: Configuration, robot: int, view: tuple[int, ...], frame: Similarity | None) -> tuple[Point, ...]:
    """What the robot sees, in its frame (origin at its own position), for a view and a
    frame already known to be legal (:func:`observe` checks them first).

    A robot on the observer's own point (shown under the "own-point" reading) adds nothing
    to what it perceives: multiplicities are invisible."""
    own = config[robot]
    ox, oy = own.x, own.y
    offsets = [(q.x - ox, q.y - oy) for q in (config[j] for j in view) if q != own]
    if frame is None:
        return tuple(Point(x, y) for x, y in offsets)
    ma, mb = frame.ma, frame.mb
    if frame.mirror:
        return tuple(Point(ma * x + mb * y, mb * x - ma * y) for x, y in offsets)
    return tuple(Point(ma * x - mb * y, mb * x + ma * y) for x, y in offsets)


def to_global(own: Point, local: Point, frame: Similarity | None) -> Point:
    """A point of the robot's frame (origin at ``own``) in global coordinates."""
    if frame is None:
        return Point(local.x + own.x, local.y + own.y)
    # w = m * z (z conjugated when mirrored), so z = w * conj(m) / |m|^2, conjugated back
    ma, mb = frame.ma, frame.mb
    n = ma * ma + mb * mb
    x = (local.x * ma + local.y * mb) / n
    y = (local.y * ma - local.x * mb) / n
    if frame.mirror:
        y = -y
    return Point(x + own.x, y + own.y)


ORIGIN = Point(exact(0), exact(0))


def choose(options: Sequence[Point], move: Move) -> Point:
    """The allowed destination the move's ``choice`` names."""
    if move.choice is None:
        if len(options) != 1:
            raise IllegalChoice(f"robot {move.robot} may go to {len(options)} destinations; the move needs a choice")
        return options[0]
    if not 0 <= move.choice < len(options):
        raise IllegalChoice(
            f"choice {move.choice} is out of range: robot {move.robot} has {len(options)} allowed destination(s)"
        )
    return options[move.choice]


def compute(
    config: Configuration,
    move: Move,
    algorithm: AlgorithmSpec,
    variant: str | None,
    model: Model,
) -> Point:
    """Look and Compute for one robot: its destination in global coordinates."""
    _check_look(config, move.robot, move.view, move.frame, model)
    seen = look(config, move.robot, move.view, move.frame)
    local_dest = choose(algorithm.destinations(ORIGIN, seen, variant), move)
    return to_global(config[move.robot], local_dest, move.frame)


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
