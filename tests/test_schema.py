"""The JSON Schema in docs/ agrees with the decoder; mangled files never escape as tracebacks."""

from __future__ import annotations

import copy
import json
import re
from pathlib import Path

import jsonschema
import pytest
from hypothesis import given
from hypothesis import strategies as st

from algorithms.errors import NumberFormatError
from algorithms.field import exact, parse_number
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
    data = copy.deepcopy(BASE)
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
