"""The trace reader field by field: every malformed field is rejected with a
TraceFormatError whose ``where`` names that field, every optional field has its documented
default, and the limits are enforced at their boundary (lowered through ``limits``)."""

from __future__ import annotations

import copy
import json
import os
from pathlib import Path
from typing import Any

import pytest

from algorithms.field import SQRT3, exact
from algorithms.geometry import Point, Similarity, point
from algorithms.registry import known_algorithms
from verify.errors import TraceFormatError
from verify.model import limits
from verify.model.asynchrony import End, Look, MoveTo
from verify.model.semantics import ONE, Move
from verify.model.trace import FLOAT_RUN_FORMAT
from verify.model.trace_reader import decode_trace, load_json, load_trace, read_at_most, read_trace

ROOT = Path(__file__).resolve().parent.parent

#: A round-based trace: one FSYNC round, a frame and a choice on two moves, a loop.
ROUNDS: dict[str, Any] = {
    "format": "defected-view-trace",
    "version": 1,
    "algorithm": {"id": "gather42", "variant": None},
    "model": {"scheduler": "fsync", "n": 4, "k": [2, 2], "rigid": False, "delta": "1/10"},
    "initial": [["2", "0"], ["-1", "sqrt(3)"], ["-1", "-sqrt(3)"], ["0", "0"]],
    "steps": [
        {
            "moves": [
                {"robot": 0, "view": [1, 3], "stop": "1", "frame": {"m": ["0", "2"], "mirror": True}},
                {"robot": 1, "view": [2, 3], "choice": 0},
                {"robot": 2, "view": [0, 3], "stop": "1/2", "frame": None, "choice": None},
                {"robot": 3, "view": [0, 1], "stop": "1"},
            ]
        }
    ],
    "states": [[["1/2", "1/2*sqrt(3)"], ["-1", "0"], ["1/2", "-1/2*sqrt(3)"], ["0", "0"]]],
    "loop": {"to": 0, "robot_map": [1, 2, 0, 3]},
    "claim": "theorem-1",
    "expect": {"never_gathers": True, "loop_valid": True, "gathered": False, "gathered_at": None},
    "meta": {"title": "t"},
}

#: An ASYNC trace: a look, a move, an end.
EVENTS: dict[str, Any] = {
    "format": "defected-view-trace",
    "version": 1,
    "algorithm": {"id": "golines", "variant": "prose"},
    "model": {
        "scheduler": "async",
        "n": 4,
        "k": [1, 2],
        "rigid": True,
        "agreement": "y-axis",
        "view_rule": "at-most",
    },
    "initial": [["0", "0"], ["10", "3"], ["11", "3"], ["5", "1"]],
    "events": [
        {"look": 0, "view": [1, 2], "choice": 0, "frame": {"m": ["1", "0"]}},
        {"move": 0, "to": "1/2"},
        {"end": 0},
    ],
    "loop": {"to": 2},
}


def edited(base: dict[str, Any], path: str, value: Any = None, delete: bool = False) -> dict[str, Any]:
    """A deep copy of ``base`` with the field at ``path`` (keys and indices joined by '/')
    replaced by ``value``, or deleted."""
    data = copy.deepcopy(base)
    *parents, last = path.split("/")
    node: Any = data
    for key in parents:
        node = node[int(key)] if isinstance(node, list) else node[key]
    key: Any = int(last) if isinstance(node, list) else last
    if delete:
        del node[key]
    else:
        node[key] = value
    return data


DROP = object()

# (base, path, new value or DROP, expected where, fragment of the message)
REJECTED = [
    (ROUNDS, "format", FLOAT_RUN_FORMAT, "format", "float run"),
    (ROUNDS, "format", "other", "format", 'expected "format": "defected-view-trace"'),
    (ROUNDS, "version", 2, "version", "unsupported version 2 (this tool reads 1)"),
    (ROUNDS, "version", "1", "version", "unsupported version '1'"),
    (ROUNDS, "version", True, "version", "unsupported version True"),
    (ROUNDS, "extra", 1, "file", "unknown field 'extra'"),
    (ROUNDS, "algorithm", DROP, "file", "missing field 'algorithm'"),
    (ROUNDS, "model", DROP, "file", "missing field 'model'"),
    (ROUNDS, "initial", DROP, "file", "missing field 'initial'"),
    (ROUNDS, "algorithm", "gather42", "algorithm", "expected an object, got a string"),
    (ROUNDS, "algorithm/name", "x", "algorithm", "unknown field 'name'"),
    (ROUNDS, "algorithm/id", 5, "algorithm.id", "expected a string, got an integer 5"),
    (ROUNDS, "algorithm/id", "nope", "algorithm.id", "unknown algorithm 'nope'; known: "),
    (ROUNDS, "algorithm/id", "mod:fn", "algorithm.id", "pass --algorithm module:function"),
    (ROUNDS, "algorithm/variant", 1, "algorithm.variant", "expected a string"),
    (ROUNDS, "algorithm/variant", "prose", "algorithm.variant", "unknown variant 'prose' of gather42; known: pseudo"),
    (ROUNDS, "model", [], "model", "expected an object, got a list"),
    (ROUNDS, "model/seed", 1, "model", "unknown field 'seed'"),
    (ROUNDS, "model/scheduler", DROP, "model", "missing field 'scheduler'"),
    (ROUNDS, "model/n", DROP, "model", "missing field 'n'"),
    (ROUNDS, "model/k", DROP, "model", "missing field 'k'"),
    (ROUNDS, "model/rigid", DROP, "model", "missing field 'rigid'"),
    (ROUNDS, "model/n", "4", "model.n", "expected an integer"),
    (ROUNDS, "model/n", 0, "model.n", "n = 0 is outside 1..1000"),
    (ROUNDS, "model/n", 1001, "model.n", "n = 1001 is outside 1..1000"),
    (ROUNDS, "model/k", 2, "model.k", "expected a list"),
    (ROUNDS, "model/k", [2], "model.k", "expected [kmin, kmax]"),
    (ROUNDS, "model/k", [1, 2, 3], "model.k", "expected [kmin, kmax]"),
    (ROUNDS, "model/k", ["2", 2], "model.k[0]", "expected an integer"),
    (ROUNDS, "model/k", [2, "2"], "model.k[1]", "expected an integer"),
    (ROUNDS, "model/rigid", "no", "model.rigid", "expected true or false"),
    (ROUNDS, "model/rigid", 0, "model.rigid", "expected true or false, got an integer 0"),
    (ROUNDS, "model/scheduler", 1, "model.scheduler", "expected a string"),
    (ROUNDS, "model/delta", 1, "model.delta", "must be a string"),
    (ROUNDS, "model/agreement", 1, "model.agreement", "expected a string"),
    (ROUNDS, "model/view_rule", 1, "model.view_rule", "expected a string"),
    (ROUNDS, "model/agreement", "x-axis", "model", "agreement must be one of"),
    (ROUNDS, "model/k", [3, 2], "model", "k must be [kmin, kmax]"),
    (ROUNDS, "initial", {}, "initial", "expected a list, got an object"),
    (ROUNDS, "initial/3", DROP, "initial", "expected 4 positions (model.n), got 3"),
    (ROUNDS, "initial/2", ["1", "x"], "initial[2]", "not a number"),
    (ROUNDS, "initial/2", None, "initial[2]", "a point must be a pair"),
    (ROUNDS, "events", [], "file", 'a fsync trace lists "steps" (rounds), not "events"'),
    (ROUNDS, "steps", DROP, "file", 'lists "steps"'),
    (ROUNDS, "steps", {}, "steps", "expected a list"),
    (ROUNDS, "steps/0", [], "steps[0]", "expected an object"),
    (ROUNDS, "steps/0/x", 1, "steps[0]", "unknown field 'x'"),
    (ROUNDS, "steps/0/moves", DROP, "steps[0]", "missing field 'moves'"),
    (ROUNDS, "steps/0/moves", [{}] * 5, "steps[0].moves", "list of 5 items exceeds the limit of 4"),
    (ROUNDS, "steps/0/moves/1", 1, "steps[0].moves[1]", "expected an object, got an integer 1"),
    (ROUNDS, "steps/0/moves/1/speed", 1, "steps[0].moves[1]", "unknown field 'speed'"),
    (ROUNDS, "steps/0/moves/1/robot", DROP, "steps[0].moves[1]", "missing field 'robot'"),
    (ROUNDS, "steps/0/moves/1/view", DROP, "steps[0].moves[1]", "missing field 'view'"),
    (ROUNDS, "steps/0/moves/1/robot", "1", "steps[0].moves[1].robot", 'expected an integer, got a string "1"'),
    (ROUNDS, "steps/0/moves/1/robot", True, "steps[0].moves[1].robot", "got a boolean true"),
    (ROUNDS, "steps/0/moves/1/robot", 4, "steps[0].moves[1].robot", "robot 4 does not exist (robots are 0..3)"),
    (ROUNDS, "steps/0/moves/1/robot", -1, "steps[0].moves[1].robot", "robot -1 does not exist"),
    (ROUNDS, "steps/0/moves/1/view", "23", "steps[0].moves[1].view", "expected a list"),
    (ROUNDS, "steps/0/moves/1/view", [0, 2, 3, 0, 1], "steps[0].moves[1].view", "exceeds the limit of 4"),
    (ROUNDS, "steps/0/moves/1/view", [2, "3"], "steps[0].moves[1].view[1]", "expected an integer"),
    (ROUNDS, "steps/0/moves/1/stop", 1, "steps[0].moves[1].stop", "must be a string"),
    (ROUNDS, "steps/0/moves/1/choice", "0", "steps[0].moves[1].choice", "expected an integer"),
    (ROUNDS, "steps/0/moves/0/frame", "m", "steps[0].moves[0].frame", "expected an object"),
    (ROUNDS, "steps/0/moves/0/frame/t", 1, "steps[0].moves[0].frame", "unknown field 't'"),
    (ROUNDS, "steps/0/moves/0/frame/m", DROP, "steps[0].moves[0].frame", 'a frame needs "m"'),
    (ROUNDS, "steps/0/moves/0/frame/m", "1", "steps[0].moves[0].frame.m", "expected a list"),
    (ROUNDS, "steps/0/moves/0/frame/m", ["1"], "steps[0].moves[0].frame.m", "expected two numbers [re, im]"),
    (ROUNDS, "steps/0/moves/0/frame/m", ["1", "2", "3"], "steps[0].moves[0].frame.m", "expected two numbers"),
    (ROUNDS, "steps/0/moves/0/frame/m", ["x", "1"], "steps[0].moves[0].frame.m[0]", "not a number"),
    (ROUNDS, "steps/0/moves/0/frame/m", ["1", "x"], "steps[0].moves[0].frame.m[1]", "not a number"),
    (ROUNDS, "steps/0/moves/0/frame/m", ["0", "0"], "steps[0].moves[0].frame", "nonzero linear part"),
    (ROUNDS, "steps/0/moves/0/frame/mirror", 1, "steps[0].moves[0].frame.mirror", "expected true or false"),
    (ROUNDS, "states", "s", "states", "expected a list"),
    (ROUNDS, "states/0/0", DROP, "states[0]", "expected 4 positions"),
    (ROUNDS, "states/0/1", ["1", "1.5"], "states[0][1]", "not a number"),
    (ROUNDS, "loop", 0, "loop", "expected an object"),
    (ROUNDS, "loop/from", 0, "loop", "unknown field 'from'"),
    (ROUNDS, "loop/to", DROP, "loop", "missing field 'to'"),
    (ROUNDS, "loop/to", "0", "loop.to", "expected an integer"),
    (ROUNDS, "loop/to", 1, "loop.to", "must be in 0..0: a loop repeats at least one step after state 1"),
    (ROUNDS, "loop/to", -1, "loop.to", "must be in 0..0"),
    (ROUNDS, "loop/robot_map", [0, 1, 2, 2], "loop.robot_map", "must be a permutation of 0..3"),
    (ROUNDS, "loop/robot_map", [0, 1, 2], "loop.robot_map", "must be a permutation of 0..3"),
    (ROUNDS, "loop/robot_map", [0, 1, 2, 3, 4], "loop.robot_map", "exceeds the limit of 4"),
    (ROUNDS, "loop/robot_map", [0, "1", 2, 3], "loop.robot_map[1]", "expected an integer"),
    (ROUNDS, "loop/robot_map", "0123", "loop.robot_map", "expected a list"),
    (ROUNDS, "claim", 1, "claim", "expected a string"),
    (ROUNDS, "expect", [], "expect", "expected an object"),
    (ROUNDS, "expect/gathers", True, "expect", "unknown field 'gathers'"),
    (ROUNDS, "expect/gathered", "no", "expect.gathered", "expected true or false"),
    (ROUNDS, "expect/loop_valid", 1, "expect.loop_valid", "expected true or false"),
    (ROUNDS, "expect/never_gathers", None, "expect.never_gathers", "expected true or false, got null"),
    (ROUNDS, "expect/gathered_at", "3", "expect.gathered_at", "expected an integer"),
    (ROUNDS, "meta", "m", "meta", "expected an object"),
    (EVENTS, "steps", [], "file", 'an async trace lists "events", not "steps"'),
    (EVENTS, "events", DROP, "file", 'an async trace lists "events"'),
    (EVENTS, "events", {}, "events", "expected a list"),
    (EVENTS, "events/0", [], "events[0]", "expected an object"),
    (EVENTS, "events/1/end", 0, "events[1]", 'exactly one of "look", "move", "end"'),
    (EVENTS, "events/2", {"robot": 0}, "events[2]", 'exactly one of "look", "move", "end"'),
    (EVENTS, "events/0/look", "0", "events[0].look", "expected an integer"),
    (EVENTS, "events/0/look", 4, "events[0].look", "robot 4 does not exist (robots are 0..3)"),
    (EVENTS, "events/1/move", -1, "events[1].move", "robot -1 does not exist"),
    (EVENTS, "events/2/end", 7, "events[2].end", "robot 7 does not exist"),
    (EVENTS, "events/0/stop", "1", "events[0]", "unknown field 'stop'"),
    (EVENTS, "events/0/view", DROP, "events[0]", "missing field 'view'"),
    (EVENTS, "events/0/view", [1, "2"], "events[0].view[1]", "expected an integer"),
    (EVENTS, "events/0/view", [1, 2, 3, 0, 1], "events[0].view", "exceeds the limit of 4"),
    (EVENTS, "events/0/frame", {"m": ["1"]}, "events[0].frame.m", "expected two numbers"),
    (EVENTS, "events/0/choice", "0", "events[0].choice", "expected an integer"),
    (EVENTS, "events/1/view", [], "events[1]", "unknown field 'view'"),
    (EVENTS, "events/1/to", DROP, "events[1]", "missing field 'to'"),
    (EVENTS, "events/1/to", 1, "events[1].to", "must be a string"),
    (EVENTS, "events/2/to", "1", "events[2]", "unknown field 'to'"),
    (EVENTS, "loop/to", 3, "loop.to", "must be in 0..2: a loop repeats at least one event after state 3"),
]


@pytest.mark.parametrize(
    "base, path, value, where, fragment",
    REJECTED,
    ids=[
        f"{'rounds' if r[0] is ROUNDS else 'events'}:{r[1]}={'<drop>' if r[2] is DROP else repr(r[2])}"[:70]
        for r in REJECTED
    ],
)
def test_each_malformed_field_is_named(base, path, value, where, fragment):
    data = edited(base, path, delete=True) if value is DROP else edited(base, path, value)
    with pytest.raises(TraceFormatError) as e:
        decode_trace(data)
    assert e.value.where == where
    assert fragment in str(e.value)
    assert str(e.value).startswith(f"{where}: ")


def test_non_objects_are_rejected_as_the_file():
    for data, kind in (([], "a list"), (None, "null"), ("x", 'a string "x"'), (3, "an integer 3")):
        with pytest.raises(TraceFormatError) as e:
            decode_trace(data)
        assert e.value.where == "file" and str(e.value) == f"file: expected an object, got {kind}"


def test_values_of_other_kinds_are_named_in_messages():
    long_text = "x" * 100
    with pytest.raises(TraceFormatError) as e:
        decode_trace(edited(ROUNDS, "model/n", long_text))
    assert str(e.value) == "model.n: expected an integer, got a string " + json.dumps(long_text)[:40]
    with pytest.raises(TraceFormatError) as e:
        decode_trace(edited(ROUNDS, "model/n", 4.0))  # only reachable from Python, not from a file
    assert str(e.value) == "model.n: expected an integer, got float"
    with pytest.raises(TraceFormatError) as e:
        decode_trace(edited(ROUNDS, "model/k", (2, 2)))
    assert str(e.value) == "model.k: expected a list, got tuple"


def test_the_user_robogram_hint_only_for_module_names():
    # the registry also holds the users' robograms other tests have loaded
    known = ", ".join(sorted(known_algorithms()))
    assert "gather42, golines" in known
    with pytest.raises(TraceFormatError) as e:
        decode_trace(edited(ROUNDS, "algorithm/id", "nope"))
    assert str(e.value) == f"algorithm.id: unknown algorithm 'nope'; known: {known}"
    with pytest.raises(TraceFormatError) as e:
        decode_trace(edited(ROUNDS, "algorithm/id", "mod:fn"))
    assert str(e.value) == (
        f"algorithm.id: unknown algorithm 'mod:fn'; known: {known}"
        " (a user robogram: pass --algorithm module:function to load it)"
    )


def test_a_round_trace_decodes_to_its_values():
    t = decode_trace(copy.deepcopy(ROUNDS))
    assert (t.algorithm, t.variant, t.claim) == ("gather42", None, "theorem-1")
    m = t.model
    assert (m.scheduler, m.n, m.k, m.rigid, m.delta) == ("fsync", 4, (2, 2), False, exact(1) / 10)
    assert (m.agreement, m.view_rule) == ("none", "others")  # the defaults
    assert t.initial == (point(2, 0), Point(exact(-1), SQRT3), Point(exact(-1), -SQRT3), point(0, 0))
    moves = t.steps[0].moves
    assert moves[0] == Move(0, (1, 3), ONE, Similarity.linear(0, 2, True), None)
    assert moves[1] == Move(1, (2, 3), ONE, None, 0)  # no stop: 1
    assert moves[2] == Move(2, (0, 3), exact(1) / 2, None, None)
    assert t.states is not None and t.states[0][0] == Point(exact(1) / 2, SQRT3 / 2)
    assert t.loop is not None and (t.loop.to, t.loop.robot_map) == (0, (1, 2, 0, 3))
    assert t.expect == ROUNDS["expect"] and t.meta == {"title": "t"} and t.events is None
    assert decode_trace(edited(ROUNDS, "expect/gathered_at", 3)).expect == {**ROUNDS["expect"], "gathered_at": 3}


def test_an_event_trace_decodes_to_its_values():
    t = decode_trace(copy.deepcopy(EVENTS))
    assert (t.algorithm, t.variant, t.steps, t.states, t.claim, t.expect) == ("golines", "prose", (), None, None, None)
    m = t.model
    assert (m.scheduler, m.rigid, m.delta, m.agreement, m.view_rule) == ("async", True, None, "y-axis", "at-most")
    assert t.events == (Look(0, (1, 2), Similarity.linear(1, 0), 0), MoveTo(0, exact(1) / 2), End(0))
    assert t.loop is not None and t.loop.robot_map == (0, 1, 2, 3)  # identity by default
    assert t.meta == {}


def test_optional_fields_may_be_null():
    data = copy.deepcopy(ROUNDS)
    for key in ("states", "loop", "claim", "expect"):
        data[key] = None
    data["model"]["delta"] = None
    data["model"]["rigid"] = True
    t = decode_trace(data)
    assert (t.states, t.loop, t.claim, t.expect, t.model.delta) == (None, None, None, None, None)


def test_the_smallest_and_largest_robot_counts(monkeypatch):
    one = edited(ROUNDS, "model", {"scheduler": "ssync", "n": 1, "k": [1, 1], "rigid": True})
    one["initial"] = [["0", "0"]]
    one["steps"] = [{"moves": [{"robot": 0, "view": []}]}]
    for key in ("states", "loop", "expect"):
        del one[key]
    assert decode_trace(one).model.n == 1
    monkeypatch.setattr(limits, "MAX_ROBOTS", 4)
    assert decode_trace(copy.deepcopy(ROUNDS)).model.n == 4
    monkeypatch.setattr(limits, "MAX_ROBOTS", 3)
    with pytest.raises(TraceFormatError) as e:
        decode_trace(copy.deepcopy(ROUNDS))
    assert e.value.where == "model.n" and "outside 1..3" in str(e.value)


def test_work_and_length_limits_at_their_boundary(monkeypatch):
    # four robots and four moves: work 16
    monkeypatch.setattr(limits, "MAX_WORK", 16)
    decode_trace(copy.deepcopy(ROUNDS))
    monkeypatch.setattr(limits, "MAX_WORK", 15)
    with pytest.raises(TraceFormatError) as e:
        decode_trace(copy.deepcopy(ROUNDS))
    assert e.value.where == "steps[0]"
    assert "4 robots and 4 moves or events exceed the replay limit of 15" in str(e.value)
    # the moves of all rounds count together
    two = edited(ROUNDS, "steps", ROUNDS["steps"] * 2)
    two["loop"] = None
    monkeypatch.setattr(limits, "MAX_WORK", 31)
    with pytest.raises(TraceFormatError) as e:
        decode_trace(two)
    assert e.value.where == "steps[1]" and "4 robots and 8 moves" in str(e.value)
    monkeypatch.setattr(limits, "MAX_WORK", 12)  # four robots, three events
    decode_trace(copy.deepcopy(EVENTS))
    monkeypatch.setattr(limits, "MAX_WORK", 11)
    with pytest.raises(TraceFormatError) as e:
        decode_trace(copy.deepcopy(EVENTS))
    assert e.value.where == "events" and "3 moves or events" in str(e.value)
    monkeypatch.setattr(limits, "MAX_WORK", 10_000_000)
    monkeypatch.setattr(limits, "MAX_STEPS", 2)
    with pytest.raises(TraceFormatError) as e:
        decode_trace(copy.deepcopy(EVENTS))
    assert e.value.where == "events" and "list of 3 items exceeds the limit of 2" in str(e.value)
    with pytest.raises(TraceFormatError) as e:
        decode_trace(edited(ROUNDS, "steps", ROUNDS["steps"] * 3))
    assert e.value.where == "steps"
    with pytest.raises(TraceFormatError) as e:
        decode_trace(edited(ROUNDS, "states", ROUNDS["states"] * 3))
    assert e.value.where == "states"


def test_positions_are_bounded_by_the_robot_limit(monkeypatch):
    monkeypatch.setattr(limits, "MAX_ROBOTS", 3)
    data = edited(ROUNDS, "model/n", 3)
    with pytest.raises(TraceFormatError) as e:
        decode_trace(data)
    assert e.value.where == "initial" and "list of 4 items exceeds the limit of 3" in str(e.value)


# -- the JSON layer ---------------------------------------------------------------------------
def write(tmp_path: Path, text: str | bytes) -> Path:
    p = tmp_path / "t.json"
    if isinstance(text, bytes):
        p.write_bytes(text)
    else:
        p.write_text(text, encoding="utf-8")
    return p


@pytest.mark.parametrize(
    "text, fragment",
    [
        ('{"a": 1, "a": 2}', "duplicate key 'a' in a JSON object"),
        ('{"a": NaN}', 'NaN is not allowed; numbers are strings such as "1/2"'),
        ('{"a": -Infinity}', "-Infinity is not allowed"),
        ('{"a": 0.5}', 'the JSON number 0.5 is not allowed; write exact numbers as strings such as "1/2"'),
        ('{"a": 1e3}', "the JSON number 1e3 is not allowed"),
        ('{"a": 1234567890123456789}', "the JSON integer 1234567890123456789... is too large"),
        ('{"a": -1234567890123456789}', "the JSON integer -1234567890123456789... is too large"),
        ('{"a": }', "not valid JSON: Expecting value at line 1 column 7"),
        ('{\n"a" 1}', "not valid JSON: Expecting ':' delimiter at line 2 column 5"),
        ("[" * 100_000 + "]" * 100_000, "JSON nested too deeply"),
    ],
)
def test_json_is_read_strictly(tmp_path, text, fragment):
    with pytest.raises(TraceFormatError) as e:
        load_json(write(tmp_path, text))
    assert fragment in str(e.value)


def test_json_values_that_are_accepted(tmp_path):
    assert load_json(write(tmp_path, '{"a": [123456789012345678, -123456789012345678], "b": {"c": true}}')) == {
        "a": [123456789012345678, -123456789012345678],
        "b": {"c": True},
    }
    assert load_json(write(tmp_path, '"\u00e9"'.encode())) == "\u00e9"


def test_file_level_failures(tmp_path, monkeypatch):
    with pytest.raises(TraceFormatError, match="cannot read file: No such file or directory"):
        load_json(tmp_path / "missing.json")
    with pytest.raises(TraceFormatError, match=r"file is not UTF-8 text \(byte 1\)"):
        load_json(write(tmp_path, b'"\xff"'))
    p = write(tmp_path, '"0123456789"')  # twelve bytes
    monkeypatch.setattr(limits, "MAX_FILE_BYTES", 12)
    assert load_json(p) == "0123456789"
    monkeypatch.setattr(limits, "MAX_FILE_BYTES", 11)
    with pytest.raises(TraceFormatError, match="file is larger than the limit of 11 bytes"):
        load_json(p)


def test_an_endless_file_is_read_only_up_to_the_limit():
    """A file larger than the limit costs the limit plus one byte to refuse, however long it
    is: a pipe whose writer never stops (and never closes) gives exactly what was asked."""
    r, w = os.pipe()
    try:
        os.write(w, b"0" * 300)
        assert read_at_most(r, 101) == b"0" * 101
        assert os.read(r, 1000) == b"0" * 199  # the rest was never read
        os.write(w, b"12")
        os.close(w)
        w = -1
        assert read_at_most(r, 101) == b"12"  # up to the end, when it comes first
    finally:
        os.close(r)
        if w >= 0:
            os.close(w)


def test_read_and_load_trace_agree(tmp_path):
    p = write(tmp_path, json.dumps(EVENTS))
    assert read_trace(p) == load_trace(p) == decode_trace(copy.deepcopy(EVENTS))
    t = load_trace(ROOT / "counterexamples" / "theorem-1-8e985c382cef.json")
    assert t.claim == "theorem-1" and t.loop is not None and t.loop.robot_map == (1, 2, 0, 3)
