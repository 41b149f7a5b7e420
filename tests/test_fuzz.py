"""Fuzzing the trace reader: mutations of real counterexample files (keys dropped or
replaced, wrong types, numbers outside the grammar, nesting) are rejected with a
ToolkitError or replayed; ``verify replay`` exits 0, 1 or 2 with one line, never 3."""

from __future__ import annotations

import copy
import io
import json
from pathlib import Path
from typing import Any

from hypothesis import given, settings
from hypothesis import strategies as st

from verify.claims.replay import replay_trace
from verify.cli.main import main
from verify.errors import ToolkitError
from verify.model.trace_reader import decode_trace

ROOT = Path(__file__).resolve().parent.parent
#: Small files of each kind: FSYNC rounds with a loop, ASYNC events, a frame, a stop.
SEEDS = [
    json.loads((ROOT / "counterexamples" / name).read_text())
    for name in (
        "theorem-1-8e985c382cef.json",
        "lemma-5-strict-67da2d3bb497.json",
        "lemma-3-2f2d9abfb36e.json",
        "lemma-8-ec6298839241.json",
        "lemma-6-ecb221299375.json",
    )
]

NUMBER_TEXTS = [
    "0",
    "-0",
    "1/0",
    "0/0",
    "sqrt(3)/0",
    "1e5",
    "0x10",
    "1.5",
    "NaN",
    "inf",
    "1/2 + sqrt(3)",
    "-sqrt(3)",
    "2*sqrt(3)/3",
    "sqrt(2)",
    " 1",
    "1 /2",
    "--1",
    "9" * 300,
    "1/" + "9" * 300,
    "9" * 300 + "*sqrt(3)",
    "",
    "__import__('os')",
    "\u0661",  # an Arabic-Indic digit: str.isdigit says yes, the grammar says no
    "\x00",
]
ODD_VALUES: list[Any] = [
    None,
    True,
    False,
    0,
    -1,
    1,
    2,
    3,
    4,
    99,
    -(2**40),
    10**17,
    0.5,
    "",
    "x",
    [],
    {},
    [[]],
    {"m": ["1", "0"]},
    ["0", "0"],
    [0, 1],
    [[[[[[[[[[]]]]]]]]]],
]


def _paths(node: Any, prefix: tuple = ()) -> list[tuple]:
    out = [prefix]
    if isinstance(node, dict):
        for k, v in node.items():
            out += _paths(v, (*prefix, k))
    elif isinstance(node, list):
        for i, v in enumerate(node):
            out += _paths(v, (*prefix, i))
    return out


def _get(node: Any, path: tuple) -> Any:
    for k in path:
        node = node[k]
    return node


@st.composite
def mutated_traces(draw: st.DrawFn) -> Any:
    data = copy.deepcopy(draw(st.sampled_from(SEEDS)))
    for _ in range(draw(st.integers(1, 4))):
        paths = _paths(data)
        path = draw(st.sampled_from(paths))
        kind = draw(st.sampled_from(["replace", "number", "drop", "duplicate", "wrap", "int", "key"]))
        if not path:
            data = [data] if kind == "wrap" else data
            continue
        parent, key = _get(data, path[:-1]), path[-1]
        value = parent[key]
        if kind == "replace":
            parent[key] = copy.deepcopy(draw(st.sampled_from(ODD_VALUES)))
        elif kind == "number":
            parent[key] = draw(st.sampled_from(NUMBER_TEXTS) | st.text(max_size=12))
        elif kind == "drop":
            del parent[key]
        elif kind == "duplicate" and isinstance(parent, list):
            parent.insert(key, copy.deepcopy(value))
        elif kind == "wrap":
            parent[key] = [value] if draw(st.booleans()) else {"x": value}
        elif kind == "int":
            parent[key] = draw(st.integers(-3, 6) | st.integers(-(10**18), 10**18))
        elif kind == "key" and isinstance(parent, dict):
            parent[draw(st.sampled_from(["extra", "loop", "states", "expect", "frame", "stop", "choice"]))] = (
                copy.deepcopy(value)
            )
    return data


@settings(max_examples=300)
@given(mutated_traces())
def test_decode_and_replay_raise_only_toolkit_errors(data):
    try:
        trace = decode_trace(data)
    except ToolkitError:
        return
    result = replay_trace(trace)  # never raises: an illegal choice makes the trace invalid
    assert result.valid or result.error


TEXT_EDITS = [
    ('"version": 1', '"version": NaN'),
    ('"version": 1', '"version": 1, "version": 1'),
    ('"1/', '1e400, "'),
    ('"0"', "-Infinity"),
    ("[", "[" * 5000),
    ('"', "'"),
    ("}", ""),
    (":", ": 0.1 +"),
    ('"robot": 0', '"robot": 0.0'),
    ('"robot": 0', '"robot": ' + "9" * 30),
    ("\n", "\ud800"),
]


@st.composite
def mutated_texts(draw: st.DrawFn) -> str:
    text = json.dumps(draw(mutated_traces()))
    for _ in range(draw(st.integers(0, 2))):
        old, new = draw(st.sampled_from(TEXT_EDITS))
        text = text.replace(old, new, draw(st.integers(1, 3)))
    if draw(st.booleans()):
        text = text[: draw(st.integers(0, len(text)))]
    return text


@settings(max_examples=80)
@given(mutated_texts())
def test_verify_replay_exits_0_1_or_2_with_one_line(tmp_path_factory, text):
    path = tmp_path_factory.mktemp("fuzz") / "t.json"
    path.write_text(text, encoding="utf-8", errors="surrogatepass")
    out, err = io.StringIO(), io.StringIO()
    code = main(["replay", str(path)], out, err)
    assert code in (0, 1, 2), err.getvalue()
    lines = (out.getvalue() + err.getvalue()).strip().splitlines()
    assert len(lines) == 1 and "Traceback" not in lines[0]
    if code == 2:
        assert "INVALID" in err.getvalue()


# -- the limits ---------------------------------------------------------------------------
def _replay_text(tmp_path: Path, text: str) -> tuple[int, str]:
    path = tmp_path / "t.json"
    path.write_text(text)
    out, err = io.StringIO(), io.StringIO()
    code = main(["replay", str(path)], out, err)
    assert out.getvalue() == "" and err.getvalue().count("\n") == 1
    return code, err.getvalue()


def _many_robots(n: int, steps: int) -> dict[str, Any]:
    return {
        "format": "defected-view-trace",
        "version": 1,
        "algorithm": {"id": "golines", "variant": "pseudocode"},
        "model": {"scheduler": "async", "n": n, "k": [1, 1], "rigid": True, "agreement": "y-axis"},
        "initial": [[str(i), "0"] for i in range(n)],
        "events": [{"end": 0}] * steps,
    }


def test_too_many_robots(tmp_path):
    code, err = _replay_text(tmp_path, json.dumps(_many_robots(1001, 1)))
    assert code == 2 and "model.n: n = 1001 is outside 1..1000" in err


def test_robots_times_events_is_bounded(tmp_path):
    code, err = _replay_text(tmp_path, json.dumps(_many_robots(1000, 10_001)))
    assert code == 2 and "exceed the replay limit of 10,000,000 robots x moves" in err


def test_robots_times_moves_of_rounds_is_bounded(tmp_path, monkeypatch):
    monkeypatch.setattr("verify.model.limits.MAX_WORK", 160)
    data = copy.deepcopy(SEEDS[0])  # 4 robots, 4 moves a round
    data["steps"] = data["steps"] * 11
    code, err = _replay_text(tmp_path, json.dumps(data))
    assert code == 2 and "steps[10]: 4 robots and 44 moves" in err


def test_too_many_steps(tmp_path, monkeypatch):
    monkeypatch.setattr("verify.model.limits.MAX_STEPS", 3)
    data = copy.deepcopy(SEEDS[0])
    data["steps"] = data["steps"] * 4
    code, err = _replay_text(tmp_path, json.dumps(data))
    assert code == 2 and "steps: list of 4 items exceeds the limit of 3" in err


def test_file_size_is_bounded(tmp_path, monkeypatch):
    monkeypatch.setattr("verify.model.limits.MAX_FILE_BYTES", 1000)
    code, err = _replay_text(tmp_path, json.dumps(SEEDS[0]) + " " * 1000)
    assert code == 2 and "larger than the limit of 1000 bytes" in err


def test_numbers_that_grow_past_what_a_file_can_hold_stop_the_replay(tmp_path, monkeypatch):
    monkeypatch.setattr("verify.model.execution.MAX_BITS", 8)  # the lemma-6 file's states need more
    code, err = _replay_text(tmp_path, json.dumps(SEEDS[4]))
    assert code == 2 and "steps[0]: robot" in err and "numbers of more than 8 bits" in err
