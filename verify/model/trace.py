"""Trace files: an execution as values (initial state, adversary choices, states).

The format is documented in ``docs/trace-format.md`` with a JSON Schema in
``docs/trace.schema.json``. :func:`encode_trace` writes a trace as JSON data;
:func:`~verify.model.trace_reader.decode_trace` is its exact inverse on valid data and
rejects everything else.
"""

from __future__ import annotations

import dataclasses
import math
import os
from collections.abc import Callable, Iterable, Iterator, Mapping, Sequence
from dataclasses import dataclass, field
from typing import Any

from algorithms.algebraic import Algebraic, element
from algorithms.algebraic_text import declaration_of, declare
from algorithms.errors import FieldError, NumberFormatError
from algorithms.field import MAX_NUMBER_CHARS, QSqrt3, format_number
from algorithms.geometry.point import Point
from algorithms.geometry.similarity import Similarity
from algorithms.numberfield import MAX_DEGREE, NumberField, compositum, parse_polynomial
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


#: Most generators a trace's ``field`` may declare.
MAX_GENERATORS = 16


#: Most distinct radicands n of ``sqrt(n)`` the numbers of one trace with a ``field`` may
#: use (each is a field of its own to build and combine, so this bounds a file's work).
MAX_RADICANDS = 16


#: Most terms of one number of a trace with a ``field``, and most generator factors
#: (powers counted) of one term: each factor is a multiplication in a field of degree up
#: to 64, so these bound what reading one number costs. The canonical form has at most
#: 64 terms of at most 63 factors.
MAX_TERMS = 128
MAX_FACTORS = 64


#: The keys of one declared generator of a trace's ``field``.
GENERATOR_KEYS = ("name", "minimal_polynomial", "interval")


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
#: How a writer prints one number (:func:`_fmt` after :func:`one_field`'s lifting).
Formatter = Callable[[Any], str]


def _encode_frame(f: Similarity, fmt: Formatter) -> dict[str, Any]:
    return {"m": [fmt(f.ma), fmt(f.mb)], "mirror": f.mirror}


def _encode_move(m: Move, fmt: Formatter) -> dict[str, Any]:
    out: dict[str, Any] = {"robot": m.robot, "view": list(m.view), "stop": fmt(m.stop)}
    if m.frame is not None:
        out["frame"] = _encode_frame(m.frame, fmt)
    if m.choice is not None:
        out["choice"] = m.choice
    return out


def _encode_event(e: Event, fmt: Formatter) -> dict[str, Any]:
    if isinstance(e, Look):
        out: dict[str, Any] = {"look": e.robot, "view": list(e.view)}
        if e.frame is not None:
            out["frame"] = _encode_frame(e.frame, fmt)
        if e.choice is not None:
            out["choice"] = e.choice
        return out
    if isinstance(e, MoveTo):
        return {"move": e.robot, "to": fmt(e.to)}
    return {"end": e.robot}


def _fmt(x: QSqrt3 | Algebraic) -> str:
    """A number's canonical text, refused if too long to be read back (never write a file
    that replay would reject)."""
    text = format_number(x)
    if len(text) > MAX_NUMBER_CHARS:
        raise TraceFormatError(
            f"a number of this execution has {len(text)} characters, more than the "
            f"{MAX_NUMBER_CHARS} a trace file may hold"
        )
    return text


def encode_config(c: Sequence[Point], fmt: Formatter = _fmt) -> list[list[str]]:
    return [[fmt(p.x), fmt(p.y)] for p in c]


def trace_numbers(t: Trace) -> Iterator[object]:
    """Every number a trace file of ``t`` holds: delta, positions, stops, frames."""
    if t.model.delta is not None:
        yield t.model.delta
    for config in (t.initial, *(t.states or ())):
        for p in config:
            yield p.x
            yield p.y
    frames: list[Similarity | None] = []
    for step in t.steps:
        for mv in step.moves:
            yield mv.stop
            frames.append(mv.frame)
    for e in t.events or ():
        if isinstance(e, MoveTo):
            yield e.to
        elif isinstance(e, Look):
            frames.append(e.frame)
    for f in frames:
        if f is not None:
            yield f.ma
            yield f.mb


def one_field(numbers: Iterable[object]) -> Callable[[Any], Any]:
    """A map taking each of these numbers to the same value in one field, the compositum
    of all their fields (QSqrt3 values and rationals are left as they are).

    One file has one set of generator names: two values computed apart may each have
    adjoined a square root under the same fresh name (``r1``), which their compositum
    tells apart (``r1``, ``r2``); printed in it, every number names its generators as the
    file's ``field`` declares them. FieldError when the fields are too large to combine."""
    fields: list[NumberField] = []  # each distinct field object once, in order
    for x in numbers:
        if type(x) is Algebraic and not any(x.field is f for f in fields):
            fields.append(x.field)
    if len(fields) <= 1:
        return lambda x: x
    big = fields[0]
    into: list[Callable[[Any], Any]] = [lambda p: p]  # polynomials of fields[i] in big's theta
    for f in fields[1:]:
        big, old, new = compositum(big, f)
        into = [lambda p, old=old, e=e: old(e(p)) for e in into] + [new]
    images = {id(f): e for f, e in zip(fields, into, strict=True)}
    target = big

    def lift(x: Any) -> Any:
        image = images.get(id(x.field)) if type(x) is Algebraic else None
        return element(target, image(x.poly)) if image is not None else x

    return lift


def encode_field(t: Trace) -> dict[str, Any] | None:
    """The ``field`` of a trace file of ``t``: the generators its numbers use (their
    minimal polynomials and isolating intervals), or None when every number lies in
    Q(sqrt3), whose files keep the original form (no ``field``, the Q(sqrt3) grammar).

    The declaration is checked as the reader checks it, so a trace whose field a file
    could not hold is refused here (TraceFormatError) rather than written. The numbers
    must be printed in one field (:func:`one_field`), as :func:`encode_trace` does."""
    return _encoding(t)[0]


def _encoding(t: Trace) -> tuple[dict[str, Any] | None, Formatter]:
    """The ``field`` of a trace file of ``t`` and how to print its numbers (in one field)."""
    numbers = list(trace_numbers(t))
    try:
        lift = one_field(numbers)
    except FieldError as e:
        raise TraceFormatError(f"the numbers of this execution lie in fields too large to combine: {e}") from None
    return encode_field_of(map(lift, numbers)), lambda x: _fmt(lift(x))


def encode_field_of(numbers: Iterable[object], checked: bool = True) -> dict[str, Any] | None:
    """The ``field`` object declaring the generators of these numbers, lying in one field
    (:func:`one_field`), or None when they all lie in Q(sqrt3); ``checked``: refuse one
    that a trace file may not hold (a report of a replay need not be one)."""
    values = [x for x in numbers if type(x) is Algebraic]
    if not values:
        return None
    declaration = declaration_of(values)
    if not checked:
        return _field_object(declaration)
    problem = declaration_problem([parse_polynomial(poly).degree() for _, poly, _ in declaration])
    # the sqrt(n) a number may be printed with are among its field's generator names
    radicands = {name for v in values for name in v.field.generator_names if name.startswith("sqrt(")}
    radicands.add("sqrt(3)")
    if problem is None and len(radicands) > MAX_RADICANDS:
        problem = f"square roots of {len(radicands)} integers, more than the {MAX_RADICANDS} a trace may use"
    if problem is None:
        try:
            declare(declaration)
        except (NumberFormatError, FieldError) as e:
            problem = str(e)
    if problem is not None:
        raise TraceFormatError(f"the numbers of this execution need a field no trace file may declare: {problem}")
    return _field_object(declaration)


def _field_object(declaration: Sequence[tuple[str, str, tuple[str, str]]]) -> dict[str, Any]:
    return {
        "generators": [
            {"name": name, "minimal_polynomial": poly, "interval": [lo, hi]} for name, poly, (lo, hi) in declaration
        ]
    }


def declaration_problem(degrees: Sequence[int]) -> str | None:
    """Why a trace may not declare generators of these degrees, or None: too many, or
    a field too large (the product of the degrees bounds the field's degree, and so
    the linear algebra that building it costs)."""
    if len(degrees) > MAX_GENERATORS:
        return f"{len(degrees)} generators are more than the {MAX_GENERATORS} a trace may declare"
    if math.prod(degrees) > MAX_DEGREE:
        return (
            f"the degrees of the minimal polynomials ({' x '.join(map(str, degrees))}) multiply to "
            f"{math.prod(degrees)}, above the limit {MAX_DEGREE}"
        )
    return None


def encode_trace(t: Trace) -> dict[str, Any]:
    """The JSON form of a trace (all numbers as canonical strings; a ``field`` declaring
    the generators of any number outside Q(sqrt3), every such number printed in it)."""
    declared, fmt = _encoding(t)
    m = t.model
    model: dict[str, Any] = {
        "scheduler": m.scheduler,
        "n": m.n,
        "k": list(m.k),
        "rigid": m.rigid,
        "delta": fmt(m.delta) if m.delta is not None else None,
        "agreement": m.agreement,
    }
    if m.view_rule != "others":
        model["view_rule"] = m.view_rule
    out: dict[str, Any] = {"format": FORMAT, "version": VERSION}
    if declared is not None:
        out["field"] = declared
    out["algorithm"] = {"id": t.algorithm, "variant": t.variant}
    out["model"] = model
    out["initial"] = encode_config(t.initial, fmt)
    if t.events is not None:
        out["events"] = [_encode_event(e, fmt) for e in t.events]
    else:
        out["steps"] = [{"moves": [_encode_move(mv, fmt) for mv in s.moves]} for s in t.steps]
    if t.states is not None:
        out["states"] = [encode_config(c, fmt) for c in t.states]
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
    (FileExistsError) unless ``overwrite``. A write the system refuses (a full disk, a
    read-only folder) is a :class:`~verify.errors.FileWriteError` naming ``path``; a file
    already there is left as it was.

    >>> import tempfile, pathlib
    >>> from verify.model.trace_reader import load_trace
    >>> trace = load_trace("counterexamples/theorem-1-8e985c382cef.json")
    >>> with tempfile.TemporaryDirectory() as folder:
    ...     save_trace(trace, pathlib.Path(folder) / "copy.json")
    ...     load_trace(pathlib.Path(folder) / "copy.json") == trace
    True
    """
    write_json_atomic(path, encode_trace(trace), overwrite)
