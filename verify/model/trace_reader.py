"""Reading trace files: strict decoding, the exact inverse of :func:`~verify.model.trace.encode_trace`.

Everything else is rejected with a :class:`~verify.errors.TraceFormatError` naming the
offending field. Files are read without evaluating anything: numbers are strings of a strict
grammar, and the limits of :mod:`verify.model.limits` bound what a hostile file can make
replay do.
"""

from __future__ import annotations

import json
import os
from pathlib import Path
from typing import Any

from algorithms.errors import GeometryError, NumberFormatError
from algorithms.field import QSqrt3, parse_number
from algorithms.geometry.point import Point, parse_point
from algorithms.geometry.similarity import Similarity
from algorithms.registry import known_algorithms
from verify.errors import ModelError, TraceFormatError
from verify.model import limits
from verify.model.asynchrony import End, Event, Look, MoveTo
from verify.model.model import Model
from verify.model.semantics import ONE, Configuration, Move, Step
from verify.model.trace import EXPECT_KEYS, FLOAT_RUN_FORMAT, FORMAT, VERSION, Loop, Trace

_TOP_KEYS = {
    "format",
    "version",
    "algorithm",
    "model",
    "initial",
    "steps",
    "events",
    "states",
    "loop",
    "claim",
    "expect",
    "meta",
}


# -- reading -------------------------------------------------------------------------
def _reject_constant(name: str) -> Any:
    raise TraceFormatError(f'{name} is not allowed; numbers are strings such as "1/2"')


def _reject_float(text: str) -> Any:
    raise TraceFormatError(f'the JSON number {text[:40]} is not allowed; write exact numbers as strings such as "1/2"')


def _no_duplicates(pairs: list[tuple[str, Any]]) -> dict[str, Any]:
    out: dict[str, Any] = {}
    for k, v in pairs:
        if k in out:
            raise TraceFormatError(f"duplicate key {k!r} in a JSON object")
        out[k] = v
    return out


def _parse_int(text: str) -> int:
    if len(text.lstrip("-")) > 18:
        raise TraceFormatError(f"the JSON integer {text[:40]}... is too large")
    return int(text)


def load_json(path: str | os.PathLike[str]) -> Any:
    """Read a JSON file strictly: size limit, UTF-8, no duplicate keys, no NaN or floats."""
    p = Path(path)
    try:
        with p.open("rb") as fh:
            data = fh.read(limits.MAX_FILE_BYTES + 1)
    except OSError as e:
        raise TraceFormatError(f"cannot read file: {e.strerror or e}") from None
    if len(data) > limits.MAX_FILE_BYTES:
        raise TraceFormatError(f"file is larger than the limit of {limits.MAX_FILE_BYTES} bytes")
    try:
        text = data.decode("utf-8")
    except UnicodeDecodeError as e:
        raise TraceFormatError(f"file is not UTF-8 text (byte {e.start})") from None
    try:
        return json.loads(
            text,
            object_pairs_hook=_no_duplicates,
            parse_constant=_reject_constant,
            parse_float=_reject_float,
            parse_int=_parse_int,
        )
    except json.JSONDecodeError as e:
        raise TraceFormatError(f"not valid JSON: {e.msg} at line {e.lineno} column {e.colno}") from None
    except RecursionError:
        raise TraceFormatError("JSON nested too deeply") from None


def _obj(v: Any, where: str) -> dict[str, Any]:
    if not isinstance(v, dict):
        raise TraceFormatError(f"expected an object, got {_kind(v)}", where)
    return v


def _list(v: Any, where: str, limit: int | None = None) -> list[Any]:
    if not isinstance(v, list):
        raise TraceFormatError(f"expected a list, got {_kind(v)}", where)
    if limit is not None and len(v) > limit:
        raise TraceFormatError(f"list of {len(v)} items exceeds the limit of {limit}", where)
    return v


def _int(v: Any, where: str) -> int:
    if type(v) is not int:
        raise TraceFormatError(f"expected an integer, got {_kind(v)}", where)
    return v


def _bool(v: Any, where: str) -> bool:
    if type(v) is not bool:
        raise TraceFormatError(f"expected true or false, got {_kind(v)}", where)
    return v


def _str(v: Any, where: str) -> str:
    if not isinstance(v, str):
        raise TraceFormatError(f"expected a string, got {_kind(v)}", where)
    return v


def _kind(v: Any) -> str:
    names = {dict: "an object", list: "a list", str: "a string", bool: "a boolean", int: "an integer"}
    if v is None:
        return "null"
    text = json.dumps(v)[:40] if isinstance(v, (str, int, bool)) else ""
    return f"{names.get(type(v), type(v).__name__)} {text}".rstrip()


def _number(v: Any, where: str) -> QSqrt3:
    try:
        return parse_number(v)
    except NumberFormatError as e:
        raise TraceFormatError(str(e), where) from None


def _point(v: Any, where: str) -> Point:
    try:
        return parse_point(v)
    except NumberFormatError as e:
        raise TraceFormatError(str(e), where) from None


def _config(v: Any, where: str, n: int | None = None) -> Configuration:
    items = _list(v, where, limits.MAX_ROBOTS)
    if n is not None and len(items) != n:
        raise TraceFormatError(f"expected {n} positions (model.n), got {len(items)}", where)
    return tuple(_point(p, f"{where}[{i}]") for i, p in enumerate(items))


def _keys(obj: dict[str, Any], allowed: set[str], where: str) -> None:
    extra = sorted(set(obj) - allowed)
    if extra:
        raise TraceFormatError(f"unknown field {extra[0]!r}", where)


def _frame(v: Any, where: str) -> Similarity:
    obj = _obj(v, where)
    _keys(obj, {"m", "mirror"}, where)
    if "m" not in obj:
        raise TraceFormatError('a frame needs "m": [re, im], its rotation and scale', where)
    m = _list(obj["m"], f"{where}.m")
    if len(m) != 2:
        raise TraceFormatError("expected two numbers [re, im]", f"{where}.m")
    ma, mb = _number(m[0], f"{where}.m[0]"), _number(m[1], f"{where}.m[1]")
    mirror = _bool(obj.get("mirror", False), f"{where}.mirror")
    try:
        return Similarity.linear(ma, mb, mirror)
    except GeometryError as e:
        raise TraceFormatError(str(e), where) from None


def _move(v: Any, where: str, n: int) -> Move:
    obj = _obj(v, where)
    _keys(obj, {"robot", "view", "stop", "frame", "choice"}, where)
    for key in ("robot", "view"):
        if key not in obj:
            raise TraceFormatError(f"missing field {key!r}", where)
    robot = _int(obj["robot"], f"{where}.robot")
    if not 0 <= robot < n:
        raise TraceFormatError(f"robot {robot} does not exist (robots are 0..{n - 1})", f"{where}.robot")
    view = tuple(_int(j, f"{where}.view[{x}]") for x, j in enumerate(_list(obj["view"], f"{where}.view", n)))
    stop = _number(obj["stop"], f"{where}.stop") if "stop" in obj else ONE
    frame = _frame(obj["frame"], f"{where}.frame") if obj.get("frame") is not None else None
    choice = _int(obj["choice"], f"{where}.choice") if obj.get("choice") is not None else None
    return Move(robot, view, stop, frame, choice)


def _event(v: Any, where: str, n: int) -> Event:
    obj = _obj(v, where)
    kinds = [k for k in ("look", "move", "end") if k in obj]
    if len(kinds) != 1:
        raise TraceFormatError('an event has exactly one of "look", "move", "end"', where)
    kind = kinds[0]
    robot = _int(obj[kind], f"{where}.{kind}")
    if not 0 <= robot < n:
        raise TraceFormatError(f"robot {robot} does not exist (robots are 0..{n - 1})", f"{where}.{kind}")
    if kind == "look":
        _keys(obj, {"look", "view", "frame", "choice"}, where)
        if "view" not in obj:
            raise TraceFormatError("missing field 'view'", where)
        view = tuple(_int(j, f"{where}.view[{x}]") for x, j in enumerate(_list(obj["view"], f"{where}.view", n)))
        frame = _frame(obj["frame"], f"{where}.frame") if obj.get("frame") is not None else None
        choice = _int(obj["choice"], f"{where}.choice") if obj.get("choice") is not None else None
        return Look(robot, view, frame, choice)
    if kind == "move":
        _keys(obj, {"move", "to"}, where)
        if "to" not in obj:
            raise TraceFormatError("missing field 'to'", where)
        return MoveTo(robot, _number(obj["to"], f"{where}.to"))
    _keys(obj, {"end"}, where)
    return End(robot)


def _work(n: int, moves: int, where: str) -> None:
    if n * moves > limits.MAX_WORK:
        raise TraceFormatError(
            f"{n} robots and {moves} moves or events exceed the replay limit of {limits.MAX_WORK:,} robots x moves",
            where,
        )


def _model(v: Any) -> Model:
    obj = _obj(v, "model")
    _keys(obj, {"scheduler", "n", "k", "rigid", "delta", "agreement", "view_rule"}, "model")
    for key in ("scheduler", "n", "k", "rigid"):
        if key not in obj:
            raise TraceFormatError(f"missing field {key!r}", "model")
    n = _int(obj["n"], "model.n")
    if not 1 <= n <= limits.MAX_ROBOTS:
        raise TraceFormatError(f"n = {n} is outside 1..{limits.MAX_ROBOTS}", "model.n")
    k = _list(obj["k"], "model.k")
    if len(k) != 2:
        raise TraceFormatError("expected [kmin, kmax]", "model.k")
    kk = (_int(k[0], "model.k[0]"), _int(k[1], "model.k[1]"))
    delta = obj.get("delta")
    try:
        return Model(
            scheduler=_str(obj["scheduler"], "model.scheduler"),
            n=n,
            k=kk,
            rigid=_bool(obj["rigid"], "model.rigid"),
            delta=_number(delta, "model.delta") if delta is not None else None,
            agreement=_str(obj.get("agreement", "none"), "model.agreement"),
            view_rule=_str(obj.get("view_rule", "others"), "model.view_rule"),
        )
    except ModelError as e:
        raise TraceFormatError(str(e), "model") from None


def decode_trace(data: Any) -> Trace:
    """Build a Trace from parsed JSON, checking its shape (not yet its legality)."""
    obj = _obj(data, "file")
    if obj.get("format") == FLOAT_RUN_FORMAT:
        raise TraceFormatError(
            "a float run (screening only, not exact) cannot be replayed; "
            "`verify simulate --exact` writes a replayable trace",
            "format",
        )
    if obj.get("format") != FORMAT:
        raise TraceFormatError(f'expected "format": "{FORMAT}"', "format")
    if type(obj.get("version")) is not int or obj.get("version") != VERSION:
        raise TraceFormatError(f"unsupported version {obj.get('version')!r} (this tool reads {VERSION})", "version")
    _keys(obj, _TOP_KEYS, "file")
    for key in ("algorithm", "model", "initial"):
        if key not in obj:
            raise TraceFormatError(f"missing field {key!r}", "file")
    alg = _obj(obj["algorithm"], "algorithm")
    _keys(alg, {"id", "variant"}, "algorithm")
    alg_id = _str(alg.get("id"), "algorithm.id")
    algorithms = known_algorithms()
    if alg_id not in algorithms:
        hint = " (a user robogram: pass --algorithm module:function to load it)" if ":" in alg_id else ""
        raise TraceFormatError(
            f"unknown algorithm {alg_id!r}; known: {', '.join(sorted(algorithms))}{hint}", "algorithm.id"
        )
    variant = alg.get("variant")
    if variant is not None:
        variant = _str(variant, "algorithm.variant")
        if variant not in algorithms[alg_id].variants:
            raise TraceFormatError(
                f"unknown variant {variant!r} of {alg_id}; known: " + ", ".join(algorithms[alg_id].variants),
                "algorithm.variant",
            )
    model = _model(obj["model"])
    initial = _config(obj["initial"], "initial", model.n)
    steps: list[Step] = []
    events: list[Event] | None = None
    if model.scheduler == "async":
        if "steps" in obj or "events" not in obj:
            raise TraceFormatError('an async trace lists "events", not "steps"', "file")
        raw_events = _list(obj["events"], "events", limits.MAX_STEPS)
        _work(model.n, len(raw_events), "events")
        events = [_event(e, f"events[{x}]", model.n) for x, e in enumerate(raw_events)]
    else:
        if "events" in obj or "steps" not in obj:
            raise TraceFormatError(f'a {model.scheduler} trace lists "steps" (rounds), not "events"', "file")
        total_moves = 0
        for x, st in enumerate(_list(obj["steps"], "steps", limits.MAX_STEPS)):
            sobj = _obj(st, f"steps[{x}]")
            _keys(sobj, {"moves"}, f"steps[{x}]")
            if "moves" not in sobj:
                raise TraceFormatError("missing field 'moves'", f"steps[{x}]")
            moves = _list(sobj["moves"], f"steps[{x}].moves", model.n)
            total_moves += len(moves)
            _work(model.n, total_moves, f"steps[{x}]")
            steps.append(Step(tuple(_move(m, f"steps[{x}].moves[{y}]", model.n) for y, m in enumerate(moves))))
    states = None
    if obj.get("states") is not None:
        raw = _list(obj["states"], "states", limits.MAX_STEPS)
        states = tuple(_config(c, f"states[{i}]", model.n) for i, c in enumerate(raw))
    loop = None
    if obj.get("loop") is not None:
        lobj = _obj(obj["loop"], "loop")
        _keys(lobj, {"to", "robot_map"}, "loop")
        if "to" not in lobj:
            raise TraceFormatError("missing field 'to'", "loop")
        to = _int(lobj["to"], "loop.to")
        count = len(events) if events is not None else len(steps)
        if not 0 <= to < count:
            unit = "event" if events is not None else "step"
            raise TraceFormatError(
                f"must be in 0..{count - 1}: a loop repeats at least one {unit} after state {to}",
                "loop.to",
            )
        rmap = lobj.get("robot_map", list(range(model.n)))
        robot_map = tuple(_int(j, f"loop.robot_map[{i}]") for i, j in enumerate(_list(rmap, "loop.robot_map", model.n)))
        if sorted(robot_map) != list(range(model.n)):
            raise TraceFormatError(f"must be a permutation of 0..{model.n - 1}", "loop.robot_map")
        loop = Loop(to, robot_map)
    claim = _str(obj["claim"], "claim") if obj.get("claim") is not None else None
    expect = None
    if obj.get("expect") is not None:
        expect = _obj(obj["expect"], "expect")
        _keys(expect, set(EXPECT_KEYS), "expect")
        for key in ("gathered", "loop_valid", "never_gathers"):
            if key in expect:
                _bool(expect[key], f"expect.{key}")
        if expect.get("gathered_at") is not None:
            _int(expect["gathered_at"], "expect.gathered_at")
    meta = _obj(obj.get("meta", {}), "meta")
    return Trace(
        alg_id,
        variant,
        model,
        initial,
        tuple(steps),
        states,
        loop,
        claim,
        expect,
        meta,
        tuple(events) if events is not None else None,
    )


def read_trace(path: str | os.PathLike[str]) -> Trace:
    """Load and decode a trace file."""
    return decode_trace(load_json(path))


def load_trace(path: str | os.PathLike[str]) -> Trace:
    """Read a trace file: the execution as values, every number exact.

    A file that is not a valid trace raises :class:`~verify.errors.TraceFormatError`,
    naming the offending field; nothing in the file is evaluated.

    >>> trace = load_trace("counterexamples/theorem-1-8e985c382cef.json")
    >>> trace.algorithm, trace.model.scheduler, trace.model.n, trace.loop.to
    ('gather42', 'fsync', 4, 0)
    >>> trace.initial[1]
    Point(x=QSqrt3('-1'), y=QSqrt3('sqrt(3)'))
    """
    return read_trace(path)
