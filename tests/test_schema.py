"""The JSON Schema in docs/ agrees with the decoder; mangled files never escape as tracebacks."""

from __future__ import annotations

import copy
import json
import re
from pathlib import Path

import jsonschema
import pytest
from hypothesis import given, settings
from hypothesis import strategies as st

from algorithms.algebraic_text import NAME, declare, parse_algebraic, parse_interval_end
from algorithms.errors import NumberFormatError
from algorithms.field import exact, parse_number
from algorithms.numberfield import parse_polynomial
from algorithms.registry import get_algorithm
from tests.strategies import configurations
from tests.test_numbers_text import test_accepted_forms, test_rejected_forms
from verify.claims.replay import replay_file
from verify.model.adversary import simulate
from verify.model.model import Model
from verify.model.trace import encode_trace

ROOT = Path(__file__).resolve().parent.parent
SCHEMA = json.loads((ROOT / "docs" / "trace.schema.json").read_text())
VALIDATOR = jsonschema.Draft202012Validator(SCHEMA)
NUMBER = re.compile(SCHEMA["$defs"]["number"]["pattern"])
FILES = sorted((ROOT / "counterexamples").glob("*.json"))
ACCEPTED = [args[0] for args in test_accepted_forms.pytestmark[0].args[1]]
REJECTED = test_rejected_forms.pytestmark[0].args[1]


def test_schema_is_valid():
    jsonschema.Draft202012Validator.check_schema(SCHEMA)


@pytest.mark.parametrize("path", FILES, ids=lambda p: p.name)
def test_committed_files_match_the_schema(path):
    VALIDATOR.validate(json.loads(path.read_text()))


@given(configurations(), st.integers(0, 1000))
def test_simulated_traces_match_the_schema(config, seed):
    model = Model("ssync", 4, (1, 2), False, exact(1) / 7)
    VALIDATOR.validate(encode_trace(simulate(get_algorithm("gather42"), None, model, config, 3, seed)[0]))


@pytest.mark.parametrize("text", ACCEPTED + REJECTED)
def test_schema_number_pattern_agrees_with_the_parser(text):
    try:
        parse_number(text)
        parsed = True
    except NumberFormatError:
        parsed = False
    # JSON Schema patterns are ECMA-262, whose $ does not match before a final newline
    matched = NUMBER.search(text) is not None and not text.endswith("\n")
    if "/0" in text.replace(" ", ""):  # zero denominators: only the parser can see them
        assert not parsed
    else:
        assert matched == parsed


json_values = st.recursive(
    st.none()
    | st.booleans()
    | st.integers(-5, 10)
    | st.text(max_size=8)
    | st.sampled_from(["1/2", "sqrt(3)", "0", "-1", "1e3", "nan"]),
    lambda inner: st.lists(inner, max_size=4) | st.dictionaries(st.text(max_size=6), inner, max_size=4),
    max_leaves=12,
)


def _paths(obj, prefix=()):
    yield prefix
    if isinstance(obj, dict):
        for k, v in obj.items():
            yield from _paths(v, prefix + (k,))
    elif isinstance(obj, list):
        for i, v in enumerate(obj):
            yield from _paths(v, prefix + (i,))


BASE = json.loads(FILES[0].read_text())
PATHS = list(_paths(BASE))


@given(st.lists(st.tuples(st.sampled_from(PATHS), json_values), min_size=1, max_size=3))
def test_mangled_files_are_rejected_cleanly(tmp_path_factory, edits):
    _mangle_and_replay(tmp_path_factory, BASE, edits)


def _mangle_and_replay(tmp_path_factory, base, edits):
    """Apply the edits to a copy of ``base``; its replay never raises, refuses whatever the
    schema refuses, and says why in one line."""
    data = copy.deepcopy(base)
    for path, value in edits:
        if not path:
            data = value
            continue
        obj = data
        try:
            for key in path[:-1]:
                obj = obj[key]
            obj[path[-1]] = value
        except (KeyError, IndexError, TypeError):
            continue
    f = tmp_path_factory.mktemp("fuzz") / "t.json"
    f.write_text(json.dumps(data))
    result = replay_file(f)  # must not raise
    if not VALIDATOR.is_valid(data):
        assert not result.valid
    if not result.valid:
        assert result.error and "\n" not in result.error


# -- files with a ``field``: generators and the polynomial number grammar ---------------
FIELD_NUMBER = re.compile(SCHEMA["$defs"]["field_number"]["pattern"])
GENERATOR = SCHEMA["$defs"]["generator"]["properties"]
POLYNOMIAL = re.compile(GENERATOR["minimal_polynomial"]["pattern"])
NAME_PATTERN = re.compile(GENERATOR["name"]["pattern"])
RATIONAL = re.compile(SCHEMA["$defs"]["rational"]["pattern"])
FIELD_NAMES = {
    **declare([("c", "x^3 - 2", ("1", "2"))]),
    **declare([("s", "x^3 + x^2 - 1", ("3/4", "1"))]),
    **declare([("a_1", "x^2 - 5", ("2", "3"))]),
}
FIELD_TEXTS = [
    *("c", "c^2", "-c", "1/2 + 3*c^2 - c*sqrt(3)/4", "sqrt(2)", "sqrt( 5 )", "2*c*s", "c/2", "c^0", "c^064", "c^00"),
    *("  c + 1 ", "s^2*c^2/3 - 1/7", "1/2*sqrt(3)", "sqrt(3)^3", "a_1 + a_1^2", "0*c", "c*2", "sqrt(12)", "1/01"),
    *("sqrt(007)", "1/2/3", "c\n", "\u00a0c", "-\tc", "1 / 2 * c"),
    *("", " ", "c^", "c^-1", "c^65", "c^0065", "2^2", "c**2", "2c", "c(2)", "(c)", "c/0", "c/c", "c/00"),
    *("c/sqrt(2)", "sqrt(0)", "sqrt(-2)", "sqrt(2.0)", "sqrt(c)", "sqrt 2", "--c", "+c", "c + -1", "1.5"),
    *("c;1", "c^2^2", "sqrt(3", "c - ", "1 2", "c c", "sqrt(" + "1" * 32 + ")", "sqrt(" + "0" * 31 + "1)"),
    *("\uff43", "c^ 2", "d", "nan", "sqrt(3)*d"),
]


@pytest.mark.parametrize("text", ACCEPTED + REJECTED + FIELD_TEXTS)
def test_schema_field_number_pattern_agrees_with_the_parser(text):
    # which names are declared only the reader knows: every identifier here is one
    names = {**{name: 2 for name in re.findall(r"[A-Za-z_][A-Za-z0-9_]*", text)}, **FIELD_NAMES}
    try:
        parse_algebraic(text, names)
        parsed, error = True, ""
    except NumberFormatError as e:
        parsed, error = False, str(e)
    assert (FIELD_NUMBER.search(text) is not None) == parsed, error


@pytest.mark.parametrize(
    "text",
    [
        *("x^3 - 2", "x^3 + x^2 - 1", "2*x^2 - 1/3", " x ", "x", "-x + 1", "+x - 2", "x^2 + x^2 - 2", "3", "0"),
        *("x^000064 - 2", "x ^ 2 - 2", "2 * x", "x^0", "\tx - 1\n", "1 / 2*x", "- x", "1/2*x - 3"),
        *("", "y - 1", "2x", "x^", "x^65", "x^-1", "x^2 + -1", "x**2", "1/0*x", "x - 1/0", "(x - 1)", "x^1.5"),
        *("x^2 - 2; import os", "1.5*x", "x^0000001", "x\t- 1", "x^2 2", "*x", "2*", "x x", "1/00*x", "x - - 1"),
        *("1" * 201 + "*x", "x - 1/" + "1" * 201, "x^2 - " + "9" * 200),
    ],
)
def test_schema_polynomial_pattern_agrees_with_the_parser(text):
    try:
        parse_polynomial(text)
        parsed = True
    except NumberFormatError:
        parsed = False
    assert (POLYNOMIAL.search(text) is not None) == parsed


@pytest.mark.parametrize(
    "name",
    ["c", "_", "a_1", "A9", "c" * 32, "sqrt(3)", "sqrt(12)", "c" * 33, "2c", "sqrt(0)", "sqrt(03)", "é", "c-d", ""],
)
def test_schema_generator_name_pattern_agrees_with_the_reader(name):
    assert (NAME_PATTERN.search(name) is not None) == (NAME.fullmatch(name) is not None)


@pytest.mark.parametrize(
    "text", ["1", "-0.75", "3/4", "-3/4", "0", "1e3", "+1", "1/", ".5", "1.", " 1", "1/2/3", "0x1"]
)
def test_schema_interval_end_pattern_agrees_with_the_reader(text):
    try:
        parse_interval_end(text, "an end")
        parsed = True
    except NumberFormatError:
        parsed = False
    assert (RATIONAL.search(text) is not None) == parsed


FIG10 = ROOT / "counterexamples" / "theorem-1-8e985c382cef.json"


def _field_example() -> dict:
    """The Figure 10 lasso scaled by the cube root of 2 (Algorithm 1, a field of degree 6)."""
    data = copy.deepcopy(json.loads(FIG10.read_text()))
    field = {"generators": [{"name": "c", "minimal_polynomial": "x^3 - 2", "interval": ["1", "2"]}]}
    data = {"format": data["format"], "version": 1, "field": field, **data}
    data["model"]["delta"] = "c/10"
    data["initial"] = [["2*c", "0"], ["-c", "c*sqrt(3)"], ["-c", "-c*sqrt(3)"], ["0", "0"]]
    data["steps"][0]["moves"][1]["frame"] = {"m": ["c", "c^2*sqrt(3)"]}
    data["states"] = [[["c/2", "c*sqrt(3)/2"], ["-c", "0"], ["c/2", "-c*sqrt(3)/2"], ["0", "0"]]]
    return data


FIELD_BASE = _field_example()
FIELD_PATHS = list(_paths(FIELD_BASE))


def test_files_with_a_field_match_the_schema_and_need_it(tmp_path):
    from tests.test_trace_fields import S_LOOP, _doc_example, _field_trace

    for data in (FIELD_BASE, json.loads(_doc_example()), json.loads(S_LOOP), encode_trace(_field_trace())):
        VALIDATOR.validate(data)
        without = {k: v for k, v in data.items() if k != "field"}
        assert not VALIDATOR.is_valid(without)  # the numbers name generators: only a field allows them
    f = tmp_path / "t.json"
    f.write_text(json.dumps({k: v for k, v in FIELD_BASE.items() if k != "field"}))
    assert not replay_file(f).valid
    f.write_text(json.dumps(FIELD_BASE))
    assert replay_file(f).valid
    # every number of a Q(sqrt3) file is checked in the Q(sqrt3) grammar, wherever it is
    paths = [("model", "delta"), ("initial", 0, 0), ("states", 0, 1, 1), ("steps", 0, "moves", 0, "stop")]
    paths += [("steps", 0, "moves", 1, "frame", "m", 1)]
    for path in paths:
        data = {k: v for k, v in copy.deepcopy(FIELD_BASE).items() if k != "field"}
        data["initial"] = json.loads(FIG10.read_text())["initial"]
        data["model"]["delta"] = "1/10"
        data["states"] = json.loads(FIG10.read_text())["states"]
        data["steps"][0]["moves"][1]["frame"] = {"m": ["1", "sqrt(3)"]}
        assert VALIDATOR.is_valid(data)
        obj = data
        for key in path[:-1]:
            obj = obj[key]
        obj[path[-1]] = "sqrt(2)"
        assert not VALIDATOR.is_valid(data), path
        assert VALIDATOR.is_valid({"format": data["format"], "version": 1, "field": {"generators": []}, **data})


@settings(max_examples=60)
@given(st.lists(st.tuples(st.sampled_from(FIELD_PATHS), json_values), min_size=1, max_size=3))
def test_mangled_field_files_are_rejected_cleanly(tmp_path_factory, edits):
    _mangle_and_replay(tmp_path_factory, FIELD_BASE, edits)
