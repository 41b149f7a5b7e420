"""What a picture of an execution shows, computed exactly from a trace.

A trace is validated and re-executed exactly as ``verify replay`` does
(:func:`verify.claims.replay.replay_trace`); then each state of the execution becomes a
:class:`Frame`: the positions, and the Looks taken in that state by the step or event
that follows it (whom each robot saw, the destination it computed, where its move
stops). For Algorithm 2 a frame also carries what the robots compute from their views:
the topmost observed line, the two Go-lines up to it, and the apex T of
Case B(1.2)(ii); the scene carries the horizontal levels and the two extremal lines of
the initial configuration, which meet at the point T of the paper's Lemma 9.

Everything here is exact (Q(sqrt3)); the renderers (``verify.pictures.drawing`` for PNG, SVG and
GIF, ``verify.pictures.html_view`` for HTML) convert to float only to place things on the page,
and print the exact numbers (:func:`algorithms.field.format_number`) in labels and tooltips.
"""

from __future__ import annotations

import os
from collections.abc import Sequence
from dataclasses import dataclass
from pathlib import Path

from algorithms.field import SQRT3, QSqrt3, format_number
from algorithms.geometry.point import Point
from algorithms.geometry.similarity import Similarity
from algorithms.registry import get_algorithm
from verify.claims.properties import extremal_apex, extremal_lines
from verify.claims.replay import replay_trace
from verify.errors import TraceFormatError
from verify.model.asynchrony import Cycle, End, Look, MoveTo
from verify.model.execution import run_steps
from verify.model.loops import LoopCheck
from verify.model.semantics import Configuration, apply_step, local_frame
from verify.model.trace import Trace
from verify.model.trace_reader import read_trace

#: Animated outputs (GIF, HTML) hold one frame per state; longer executions are refused.
MAX_FRAMES = 5000


_INV_SQRT3 = SQRT3 / 3


@dataclass(frozen=True, slots=True)
class Segment:
    """A straight segment from ``a`` to ``b`` (exact)."""

    a: Point
    b: Point


@dataclass(frozen=True, slots=True)
class LookInfo:
    """One Look taken in a frame's state: who looked, whom it saw, what it computed."""

    robot: int
    own: Point
    seen: tuple[int, ...]
    dest: Point
    #: Where the move of this round stops (rounds; equal to ``dest`` for a full move).
    stop_at: Point
    #: Algorithm 2 only, computed in the robot's frame and drawn in the global one: its
    #: topmost observed line y = top (None when nothing seen is above it), its two
    #: Go-lines up to that line, and the apex T it goes to in Case B(1.2)(ii) (None in
    #: the other cases).
    top: QSqrt3 | None = None
    go_lines: tuple[Segment, ...] = ()
    apex: Point | None = None


@dataclass(frozen=True, slots=True)
class Frame:
    """State ``index`` of the execution (0 = initial) and what happens next."""

    index: int
    positions: Configuration
    #: What the next step or event does, in words ("" after the last one).
    action: str
    #: The Looks of the next round (all active robots) or the next event (one robot).
    looks: tuple[LookInfo, ...]
    #: ASYNC: robots inside a cycle in this state, with their (start, destination).
    cycles: tuple[tuple[int, Segment], ...]
    #: Whether the next step belongs to the repeated part of the trace's loop.
    repeated: bool


@dataclass(frozen=True, slots=True)
class Execution:
    """A validated, re-executed trace, ready to be drawn."""

    file: str
    trace: Trace
    frames: tuple[Frame, ...]
    #: "step" (rounds) or "event" (ASYNC).
    unit: str
    loop: LoopCheck | None
    title: str
    #: Algorithm 2 overlays of the initial configuration: the two extremal lines
    #: (as segments from the lowest robot's level up to T) and their meeting point T.
    extremal: tuple[Segment, ...] = ()
    extremal_t: Point | None = None
    #: (xmin, xmax, ymin, ymax) of everything drawn, square, with a margin (floats: for plots only).
    bounds: tuple[float, float, float, float] = (-1.0, 1.0, -1.0, 1.0)

    @property
    def n(self) -> int:
        return self.trace.model.n

    @property
    def golines(self) -> bool:
        return self.trace.algorithm == "golines"

    def levels(self, index: int) -> tuple[QSqrt3, ...]:
        """The distinct horizontal levels (y) of the robots in state ``index``, bottom to top."""
        return tuple(sorted({p.y for p in self.frames[index].positions}))


def _bounds(frames: Sequence[Frame], extremal: Sequence[Segment]) -> tuple[float, float, float, float]:
    points: list[Point] = []
    for f in frames:
        points.extend(f.positions)
        for look in f.looks:
            points.extend((look.dest, look.stop_at))
            points.extend(s.b for s in look.go_lines)
        points.extend(s.b for _, s in f.cycles)
    for s in extremal:
        points.extend((s.a, s.b))
    xs = [float(p.x) for p in points]
    ys = [float(p.y) for p in points]
    x0, x1, y0, y1 = min(xs), max(xs), min(ys), max(ys)
    span = max(x1 - x0, y1 - y0) or 1.0
    half = span / 2 + 0.08 * span
    cx, cy = (x0 + x1) / 2, (y0 + y1) / 2
    return cx - half, cx + half, cy - half, cy + half


def _go_lines(own: Point, seen: Sequence[Point]) -> tuple[QSqrt3 | None, tuple[Segment, ...]]:
    """The topmost observed line and the Go-lines up to it (docs/algorithm2.md).

    ``own`` and ``seen`` are in the robot's own frame, where it computes them.
    """
    above = [p.y for p in seen if p.y > own.y]
    if not above:
        return None, ()
    top = max(above)
    h = top - own.y
    return top, (
        Segment(own, Point(own.x - h * _INV_SQRT3, top)),
        Segment(own, Point(own.x + h * _INV_SQRT3, top)),
    )


def _extremal(config: Configuration) -> tuple[tuple[Segment, ...], Point]:
    """The extremal lines of a configuration (the ones the claims are checked against,
    :func:`verify.properties.extremal_lines`) as segments from the lowest level up to T."""
    c1, c2 = extremal_lines(config)  # y - sqrt3 x <= c1 and y + sqrt3 x <= c2
    t = extremal_apex(c1, c2)
    low = min(p.y for p in config)
    return (
        Segment(Point((low - c1) * _INV_SQRT3, low), t),
        Segment(Point((c2 - low) * _INV_SQRT3, low), t),
    ), t


def _look(
    trace: Trace,
    config: Configuration,
    robot: int,
    view: Sequence[int],
    frame: Similarity | None,
    dest: Point,
    stop_at: Point,
) -> LookInfo:
    own = config[robot]
    seen = tuple(j for j in view if config[j] != own)
    if trace.algorithm != "golines":
        return LookInfo(robot, own, seen, dest, stop_at)
    # What the robot computed, in its own frame, taken back to the global one.
    local = local_frame(frame, own)
    back = local.inverse()
    top, lines = _go_lines(local.apply(own), [local.apply(config[j]) for j in seen])
    go = tuple(Segment(back.apply(s.a), back.apply(s.b)) for s in lines)
    # The topmost line is horizontal in the global frame too when the frame keeps the y axis.
    top_y = go[0].b.y if go and go[0].b.y == go[1].b.y else None
    # Case B(1.2)(ii): nothing seen above, and the robot leaves its line upwards: the apex T.
    apex = dest if top is None and local.apply(dest).y > 0 else None
    return LookInfo(robot, own, seen, dest, stop_at, top_y, go, apex)


def _round_frames(trace: Trace, positions: Sequence[Configuration], repeated_from: int | None) -> list[Frame]:
    alg = get_algorithm(trace.algorithm)
    frames: list[Frame] = []
    for k, config in enumerate(positions):
        looks: tuple[LookInfo, ...] = ()
        action = ""
        if k < len(trace.steps):
            step = trace.steps[k]
            # The trace was validated by replay_trace, so the round is legal: this only
            # recovers each robot's computed destination (apply_step returns them).
            outcome = apply_step(config, step, alg, trace.variant, trace.model)
            nxt = positions[k + 1]
            looks = tuple(
                _look(trace, config, m.robot, m.view, m.frame, outcome.destinations[m.robot], nxt[m.robot])
                for m in step.moves
            )
            active = ", ".join(str(m.robot) for m in step.moves)
            action = f"round {k + 1}: robot{'s' if len(step.moves) > 1 else ''} {active} look and move"
        repeated = repeated_from is not None and k >= repeated_from and k < len(trace.steps)
        frames.append(Frame(k, config, action, looks, (), repeated))
    return frames


def _event_frames(
    trace: Trace,
    positions: Sequence[Configuration],
    cycles: Sequence[Sequence[Cycle | None]],
    repeated_from: int | None,
) -> list[Frame]:
    assert trace.events is not None
    frames: list[Frame] = []
    for k, config in enumerate(positions):
        looks: tuple[LookInfo, ...] = ()
        action = ""
        if k < len(trace.events):
            event = trace.events[k]
            r = event.robot
            if isinstance(event, Look):
                c = cycles[k + 1][r]
                assert c is not None
                dest = c.dest
                looks = (_look(trace, config, r, event.view, event.frame, dest, dest),)
                seen = ", ".join(str(j) for j in looks[0].seen) or "nobody"
                action = f"event {k + 1}: robot {r} looks, sees {seen}"
            elif isinstance(event, MoveTo):
                action = f"event {k + 1}: robot {r} moves to {format_number(event.to)} of its way"
            else:
                assert isinstance(event, End)
                action = f"event {k + 1}: robot {r} ends its cycle"
        open_cycles = tuple((i, Segment(c.start, c.dest)) for i, c in enumerate(cycles[k]) if c is not None)
        repeated = repeated_from is not None and k >= repeated_from and k < len(trace.events)
        frames.append(Frame(k, config, action, looks, open_cycles, repeated))
    return frames


def build_execution(trace: Trace, file: str = "<trace>") -> Execution:
    """Validate and re-execute ``trace`` exactly, then describe every state for drawing.

    Raises TraceFormatError (the replay's message) when the trace is not legal.
    """
    result = replay_trace(trace, file)
    if not result.valid:
        raise TraceFormatError(str(result.error))
    run = run_steps(trace)
    repeated_from = result.loop.to if result.loop is not None and result.loop.valid else None
    if run.cycles is None:
        frames = _round_frames(trace, run.positions, repeated_from)
        unit = "step"
    else:
        frames = _event_frames(trace, run.positions, run.cycles, repeated_from)
        unit = "event"
    title = str(trace.meta.get("title") or Path(file).name)
    extremal: tuple[Segment, ...] = ()
    extremal_t = None
    if trace.algorithm == "golines":
        extremal, extremal_t = _extremal(trace.initial)
    bounds = _bounds(frames, extremal)
    return Execution(file, trace, tuple(frames), unit, result.loop, title, extremal, extremal_t, bounds)


def caption(execution: Execution, index: int) -> str:
    """What state ``index`` is and what happens next, in words (two lines when looping)."""
    frame = execution.frames[index]
    last = len(execution.frames) - 1
    unit = execution.unit
    text = f"state {index} of {last} (after {unit} {index})" if index else f"state 0 of {last} (initial)"
    if frame.action:
        text += f"; next, {frame.action}"
    loop = execution.loop
    if loop is not None and loop.valid:
        part = f"{unit} {last}" if loop.to + 1 == last else f"{unit}s {loop.to + 1}..{last}"
        text += f"\nloop: {part} repeat for ever, up to a similarity"
        scale2 = loop.scale2
        if scale2 is not None:
            text += f" (scale^2 = {format_number(scale2)})"
        if frame.repeated:
            text += "; this state is in the repeated part"
        elif index == last:
            text += f"; this state is a similar copy of state {loop.to}"
    return text


def load_execution(path: str | os.PathLike[str]) -> Execution:
    """Read a trace file and build its :class:`Execution` (TraceFormatError if invalid)."""
    return build_execution(read_trace(path), os.fspath(path))
