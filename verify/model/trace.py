"""Trace files: an execution as values (initial state, adversary choices, states).

The format is documented in ``docs/trace-format.md`` with a JSON Schema in
``docs/trace.schema.json``. :func:`encode_trace` writes a trace as JSON data;
:func:`~verify.model.trace_reader.decode_trace` is its exact inverse on valid data and
rejects everything else.
"""

from __future__ import annotations

import dataclasses
import os
from collections.abc import Mapping, Sequence
from dataclasses import dataclass, field
from typing import Any

from algorithms.field import MAX_NUMBER_CHARS, QSqrt3, format_number
from algorithms.geometry.point import Point
from algorithms.geometry.similarity import Similarity
from verify.errors import TraceFormatError
from verify.files import write_json_atomic
from verify.model.asynchrony import End, Event, Look, MoveTo
from verify.model.model import Model
from verify.model.semantics import Configuration, Move, Step

FORMAT = "defected-view-trace"


#: The ``format`` of a float run written by ``verify simulate --float``: never a trace.
FLOAT_RUN_FORMAT = "defected-view-float-run"


VERSION = 1


#: Expectations a trace may state about its own replay.
EXPECT_KEYS = ("gathered", "gathered_at", "loop_valid", "never_gathers")


@dataclass(frozen=True, slots=True)
class Loop:
    """The final configuration repeats the one after step ``to`` up to a similarity.

    ``robot_map[i] = j``: robot i after step ``to`` plays the role of robot j at the end,
    i.e. ``final[j] = S(state_to[i])`` for one similarity S of the frame group.
    """

    to: int
    robot_map: tuple[int, ...]


@dataclass(frozen=True, slots=True)
class Trace:
    """An execution: what was run, under which model, and every adversary choice."""

    algorithm: str
    variant: str | None
    model: Model
    initial: Configuration
    steps: tuple[Step, ...]
    states: tuple[Configuration, ...] | None = None
    loop: Loop | None = None
    claim: str | None = None
    expect: Mapping[str, Any] | None = None
    meta: Mapping[str, Any] = field(default_factory=dict)
    #: ASYNC traces: the events (``steps`` is then empty).
    events: tuple[Event, ...] | None = None


# -- rewriting ---------------------------------------------------------------------
def rounds_as_events(trace: Trace, view_rule: str) -> Trace:
    """A round-based execution as ASYNC events: each round's Looks, then its moves, then
    its Ends. Every robot of a round looks at the same configuration, so this is the same
    execution; a loop keeps its meaning (all cycles are closed between rounds)."""
    events: list[Event] = []
    marks = [0]
    for step in trace.steps:
        events += [Look(m.robot, m.view, m.frame, m.choice) for m in step.moves]
        events += [MoveTo(m.robot, m.stop) for m in step.moves]
        events += [End(m.robot) for m in step.moves]
        marks.append(len(events))
    loop = dataclasses.replace(trace.loop, to=marks[trace.loop.to]) if trace.loop is not None else None
    model = dataclasses.replace(trace.model, scheduler="async", view_rule=view_rule)
    return dataclasses.replace(trace, model=model, steps=(), events=tuple(events), states=None, loop=loop)


# -- writing -------------------------------------------------------------------------
def _encode_frame(f: Similarity) -> dict[str, Any]:
    return {"m": [_fmt(f.ma), _fmt(f.mb)], "mirror": f.mirror}


def _encode_move(m: Move) -> dict[str, Any]:
    out: dict[str, Any] = {"robot": m.robot, "view": list(m.view), "stop": _fmt(m.stop)}
    if m.frame is not None:
        out["frame"] = _encode_frame(m.frame)
    if m.choice is not None:
        out["choice"] = m.choice
    return out


def _encode_event(e: Event) -> dict[str, Any]:
    if isinstance(e, Look):
        out: dict[str, Any] = {"look": e.robot, "view": list(e.view)}
        if e.frame is not None:
            out["frame"] = _encode_frame(e.frame)
        if e.choice is not None:
            out["choice"] = e.choice
        return out
    if isinstance(e, MoveTo):
        return {"move": e.robot, "to": _fmt(e.to)}
    return {"end": e.robot}


def _fmt(x: QSqrt3) -> str:
    """A number's canonical text, refused if too long to be read back (never write a file
    that replay would reject)."""
    text = format_number(x)
    if len(text) > MAX_NUMBER_CHARS:
        raise TraceFormatError(
            f"a number of this execution has {len(text)} characters, more than the "
            f"{MAX_NUMBER_CHARS} a trace file may hold"
        )
    return text


def encode_config(c: Sequence[Point]) -> list[list[str]]:
    return [[_fmt(p.x), _fmt(p.y)] for p in c]


def encode_trace(t: Trace) -> dict[str, Any]:
    """The JSON form of a trace (all numbers as canonical strings)."""
    m = t.model
    model: dict[str, Any] = {
        "scheduler": m.scheduler,
        "n": m.n,
        "k": list(m.k),
        "rigid": m.rigid,
        "delta": _fmt(m.delta) if m.delta is not None else None,
        "agreement": m.agreement,
    }
    if m.view_rule != "others":
        model["view_rule"] = m.view_rule
    out: dict[str, Any] = {
        "format": FORMAT,
        "version": VERSION,
        "algorithm": {"id": t.algorithm, "variant": t.variant},
        "model": model,
        "initial": encode_config(t.initial),
    }
    if t.events is not None:
        out["events"] = [_encode_event(e) for e in t.events]
    else:
        out["steps"] = [{"moves": [_encode_move(mv) for mv in s.moves]} for s in t.steps]
    if t.states is not None:
        out["states"] = [encode_config(c) for c in t.states]
    if t.loop is not None:
        out["loop"] = {"to": t.loop.to, "robot_map": list(t.loop.robot_map)}
    if t.claim is not None:
        out["claim"] = t.claim
    if t.expect is not None:
        out["expect"] = dict(t.expect)
    if t.meta:
        out["meta"] = dict(t.meta)
    return out


def save_trace(trace: Trace, path: str | os.PathLike[str], overwrite: bool = False) -> None:
    """Write ``trace`` to ``path`` as a trace file, atomically; an existing file is kept
    (FileExistsError) unless ``overwrite``.

    >>> import tempfile, pathlib
    >>> from verify.model.trace_reader import load_trace
    >>> trace = load_trace("counterexamples/theorem-1-8e985c382cef.json")
    >>> with tempfile.TemporaryDirectory() as folder:
    ...     save_trace(trace, pathlib.Path(folder) / "copy.json")
    ...     load_trace(pathlib.Path(folder) / "copy.json") == trace
    True
    """
    write_json_atomic(path, encode_trace(trace), overwrite)
