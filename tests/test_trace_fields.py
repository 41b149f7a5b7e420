"""Trace files in any real number field: the ``field`` key, its strict reading, replay and
loops whose similarity has an algebraic scale, and the old files unchanged byte for byte."""

from __future__ import annotations

import io
import json
import re
import time
from collections.abc import Sequence
from pathlib import Path

import pytest

from algorithms import Point
from algorithms.algebraic import Algebraic, sqrt
from algorithms.algebraic_text import declare, parse_algebraic
from algorithms.field import QSqrt3, exact
from verify.cli.main import main
from verify.errors import TraceFormatError
from verify.files import dumps
from verify.model.asynchrony import End, Look, MoveTo
from verify.model.model import Model
from verify.model.semantics import Move, Step
from verify.model.trace import MAX_RADICANDS, Loop, Trace, declaration_problem, encode_trace
from verify.model.trace_reader import decode_trace, read_trace

ROOT = Path(__file__).resolve().parent.parent
FILES = sorted((ROOT / "counterexamples").glob("*.json"))
DOC = (ROOT / "docs" / "trace-format.md").read_text()

#: The real root of x^3 + x^2 - 1, about 0.7549: a scale outside Q(sqrt3).
S_DECLARATION = ("s", "x^3 + x^2 - 1", ("3/4", "1"))
S = declare([S_DECLARATION])["s"]


@pytest.fixture(autouse=True)
def in_repo(monkeypatch):
    monkeypatch.chdir(ROOT)  # examples/ and tests/ are imported from the current folder


def run(*argv: str) -> tuple[int, str, str]:
    out, err = io.StringIO(), io.StringIO()
    code = main(list(argv), out, err)
    return code, out.getvalue(), err.getvalue()


def toward_by_s(own: Point, others: Sequence[Point], variant: str | None = None) -> tuple[Point, ...]:
    """Go (1 - s)/2 of the way to the robot seen: two robots that both do so end at the
    distance s times the one they started at, on the same line, about the same midpoint."""
    if not others:
        return (own,)
    q = others[0]
    f = (1 - S) / 2
    return (Point(own.x + f * (q.x - own.x), own.y + f * (q.y - own.y)),)


# -- (a) hand-written traces in a field of degree 6 that replay exactly ------------------
#: Two rounds of toward_by_s from (0, 0) and (1, sqrt3): the positions lie in
#: Q(sqrt3, s), of degree 6; the final configuration is the initial one scaled by s^2
#: about its midpoint, so the loop's similarity has scale^2 = s^4 = s^2 + s - 1, which is
#: not an element of Q(sqrt3). Robot 1's frame in round 2 is turned and scaled by
#: s + sqrt3 (any similarity: the robogram is the same in every frame).
S_LOOP = """{"format": "defected-view-trace", "version": 1,
 "field": {"generators": [{"name": "s", "minimal_polynomial": "x^3 + x^2 - 1", "interval": ["3/4", "1"]}]},
 "algorithm": {"id": "tests.test_trace_fields:toward_by_s", "variant": null},
 "model": {"scheduler": "fsync", "n": 2, "k": [1, 1], "rigid": true, "delta": null, "agreement": "none"},
 "initial": [["0", "0"], ["1", "sqrt(3)"]],
 "steps": [
  {"moves": [{"robot": 0, "view": [1]}, {"robot": 1, "view": [0]}]},
  {"moves": [{"robot": 0, "view": [1], "stop": "1"},
             {"robot": 1, "view": [0], "frame": {"m": ["s", "sqrt(3)"], "mirror": false}}]}],
 "states": [
  [["1/2 - s/2", "sqrt(3)/2 - s*sqrt(3)/2"], ["1/2 + s/2", "sqrt(3)/2 + s*sqrt(3)/2"]],
  [["1/2 - s^2/2", "sqrt(3)/2 - s^2*sqrt(3)/2"], ["1/2 + 1/2*s^2", "1/2*sqrt(3) + 1/2*s^2*sqrt(3)"]]],
 "loop": {"to": 0, "robot_map": [0, 1]},
 "expect": {"loop_valid": true, "never_gathers": true, "gathered": false}}
"""


def _doc_example() -> str:
    [block] = [b for b in re.findall(r"```json\n(.*?)```", DOC, re.S) if '"format"' in b and "x^3 - 2" in b]
    return block


def _write(tmp_path: Path, text: str, name: str = "t.json") -> Path:
    f = tmp_path / name
    f.write_text(text)
    return f


def test_the_documented_degree_6_example_replays_as_the_documentation_says(tmp_path):
    f = _write(tmp_path, _doc_example(), "overshoot-c.json")
    code, out, err = run("replay", str(f), "--algorithm", "examples.centroid:overshoot")
    assert (code, err) == (0, "")
    [printed] = [line for line in DOC.splitlines() if line.startswith("overshoot-c.json: valid")]
    assert out == str(f) + printed[len("overshoot-c.json") :] + "\n"
    code, out, _ = run("replay", "--json", str(f), "--algorithm", "examples.centroid:overshoot")
    obj = json.loads(out)
    c = declare([("c", "x^3 - 2", ("1", "2"))])["c"]
    assert obj["loop"]["valid"] and obj["loop"]["never_gathers"] and obj["expect_met"]
    assert obj["loop"]["scale2"] == "c^2" and obj["loop"]["similarity"]["m"] == ["-c", "0"]
    assert parse_algebraic(obj["states"][0][0][1], {"c": c}) == (1 + c) / 2 * sqrt(3)
    # the report says what the generators its numbers name are
    assert obj["field"] == {"generators": [{"name": "c", "minimal_polynomial": "x^3 - 2", "interval": ["1", "2"]}]}


def test_the_documented_refusals_are_what_the_reader_prints(tmp_path):
    no_root, unknown = [line for line in DOC.splitlines() if line.startswith("t.json: INVALID: ")]
    field = {"generators": [_gen(interval=("2", "3"))]}
    for text, line in [
        (_with_field(field), no_root),
        (_with_field({"generators": [_gen()]}, initial=[["0", "0"], ["d", "sqrt(3)"], *BASE["initial"][2:]]), unknown),
    ]:
        code, _, err = run("replay", str(_write(tmp_path, text)))
        assert code == 2 and err == str(tmp_path / "t.json") + line[len("t.json") :] + "\n"


def test_a_hand_written_loop_with_an_algebraic_scale_replays_through_the_cli(tmp_path):
    f = _write(tmp_path, S_LOOP)
    code, out, err = run("replay", "--json", str(f), "--algorithm", "tests.test_trace_fields:toward_by_s")
    assert (code, err) == (0, "")
    obj = json.loads(out)
    assert obj["valid"] and obj["expect_met"] and obj["gathered_at"] is None
    loop = obj["loop"]
    assert loop["valid"] and loop["never_gathers"]
    names = {"s": S}
    scale2 = parse_algebraic(loop["scale2"], names)
    assert type(scale2) is Algebraic and scale2 == S**4 == S**2 + S - 1
    assert [parse_algebraic(x, names) for x in loop["similarity"]["m"]] == [S**2, 0]
    assert not any(isinstance(parse_algebraic(x, names), QSqrt3) for x in loop["similarity"]["t"][1:])
    # the recorded states were compared by value: the canonical ones read back to them
    assert [[parse_algebraic(x, names) for x in p] for p in obj["states"][1]] == [
        [(1 - S**2) / 2, (1 - S**2) / 2 * sqrt(3)],
        [(1 + S**2) / 2, (1 + S**2) / 2 * sqrt(3)],
    ]
    code, out, _ = run("replay", str(f), "--algorithm", "tests.test_trace_fields:toward_by_s")
    assert code == 0 and "loop to step 0 valid (similarity with scale^2 " in out and "-1 + s + s^2 ~ 0.324718)" in out


def test_an_algebraic_loop_under_y_axis_agreement(tmp_path):
    # the similarity s^2 * z + t keeps the y axis; a frame scaled by s does too, one turned does not
    text = S_LOOP.replace('"agreement": "none"', '"agreement": "y-axis"')
    kept = text.replace('{"m": ["s", "sqrt(3)"], "mirror": false}', '{"m": ["-s", "0"], "mirror": true}')
    code, out, err = run(
        "replay", "--json", str(_write(tmp_path, kept)), "--algorithm", "tests.test_trace_fields:toward_by_s"
    )
    obj = json.loads(out)
    assert (code, err) == (0, "") and obj["loop"]["valid"] and obj["expect_met"]
    code, _, err = run("replay", str(_write(tmp_path, text)), "--algorithm", "tests.test_trace_fields:toward_by_s")
    assert code == 2 and "breaks the 'y-axis' agreement" in err


def test_a_wrong_state_in_a_field_is_found(tmp_path):
    f = _write(tmp_path, S_LOOP.replace('["1/2 - s/2", ', '["1/2 - s/3", '))
    code, _, err = run("replay", str(f), "--algorithm", "tests.test_trace_fields:toward_by_s")
    assert code == 2 and "states[0][0]: the file says (1/2 - 1/3*s, " in err and err.count("\n") == 1


def test_a_shrinking_algebraic_loop_with_a_partial_stop_is_refused(tmp_path):
    # the same rounds, robot 0 stopped at 1/2 in the second: still similar (two robots
    # always are), but smaller, so the repeated partial stop would travel less than delta
    text = S_LOOP.replace('"rigid": true, "delta": null', '"rigid": false, "delta": "1/1000"')
    text = text.replace('{"robot": 0, "view": [1], "stop": "1"}', '{"robot": 0, "view": [1], "stop": "1/2"}')
    data = json.loads(text)
    del data["states"]
    code, out, _ = run(
        "replay",
        "--json",
        str(_write(tmp_path, json.dumps(data))),
        "--algorithm",
        "tests.test_trace_fields:toward_by_s",
    )
    obj = json.loads(out)
    assert code == 1 and obj["valid"] and not obj["expect_met"]
    assert not obj["loop"]["valid"] and "shrinks" in obj["loop"]["reason"]


def test_a_paper_algorithm_replays_in_a_field(tmp_path):
    # the Figure 10 lasso scaled by the cube root of 2, with an algebraic delta and frame
    data = json.loads((ROOT / "counterexamples" / "theorem-1-8e985c382cef.json").read_text())
    data = {
        "format": data["format"],
        "version": 1,
        "field": {"generators": [{"name": "c", "minimal_polynomial": "x^3 - 2", "interval": ["1", "2"]}]},
        **data,
    }
    data["model"]["delta"] = "c/10"
    data["initial"] = [["2*c", "0"], ["-c", "c*sqrt(3)"], ["-c", "-c*sqrt(3)"], ["0", "0"]]
    data["steps"][0]["moves"][1]["frame"] = {"m": ["c", "c^2*sqrt(3)"]}
    data["states"] = [[["c/2", "c*sqrt(3)/2"], ["-c", "0"], ["c/2", "-c*sqrt(3)/2"], ["0", "0"]]]
    code, out, err = run("replay", "--json", str(_write(tmp_path, json.dumps(data))))
    obj = json.loads(out)
    assert (code, err) == (0, "") and obj["expect_met"] and obj["loop"]["scale2"] == "1/4"
    assert {v["claim"] for v in obj["violations"]} >= {"theorem-1", "lemma-6"}


def test_export_writes_the_exact_text_and_the_floats_and_names_the_generators(tmp_path):
    f = _write(tmp_path, S_LOOP)
    out_csv = tmp_path / "t.csv"
    code, out, _ = run("export", str(f), "--csv", str(out_csv), "--algorithm", "tests.test_trace_fields:toward_by_s")
    assert code == 0
    assert out.splitlines()[1] == "The exact numbers name generators: s = the root of x^3 + x^2 - 1 in [3/4, 1]"
    rows = out_csv.read_text().splitlines()
    assert len(rows) == 7 and rows[0] == "file,step,robot,x,y,x_float,y_float"
    last = rows[-1].split(",")
    x, y = parse_algebraic(last[3], {"s": S}), parse_algebraic(last[4], {"s": S})
    assert (x, y) == ((1 + S**2) / 2, (1 + S**2) / 2 * sqrt(3))
    assert abs(float(last[5]) - float(x)) < 1e-12 and abs(float(last[6]) - float(y)) < 1e-12
    code, out, _ = run("export", str(FILES[0]), "--csv", str(tmp_path / "old.csv"))
    assert code == 0 and len(out.splitlines()) == 1  # Q(sqrt3): no generators to name


# -- (b) encode -> decode, exactly -------------------------------------------------------
C = declare([("c", "x^3 - 2", ("1", "2"))])["c"]


def _field_trace() -> Trace:
    model = Model("ssync", 3, (1, 2), False, C / 10)
    frame_m = (C, sqrt(3) * C**2)
    from algorithms.geometry.similarity import Similarity

    frame = Similarity.linear(*frame_m, True)
    initial = (Point(exact(0), exact(0)), Point(C, exact(1)), Point(exact(1) / 2, sqrt(3) * C))
    steps = (
        Step((Move(0, (1, 2), (1 + C) / 3, frame), Move(2, (0,), exact(1)))),  # type: ignore[arg-type]
        Step((Move(1, (0, 2), exact(1) / 2, None, 0),)),
    )
    states = ((Point(C**2, -C), Point(C, exact(1)), initial[2]),)  # recorded values, legal or not
    return Trace(
        "gather42",
        None,
        model,
        initial,
        steps,
        states,
        Loop(0, (0, 1, 2)),
        "lemma-6",
        {"loop_valid": False},
        {"title": "round trip"},
    )


def test_an_algebraic_trace_round_trips_exactly_and_its_text_is_stable():
    t = _field_trace()
    data = encode_trace(t)
    assert list(data)[:3] == ["format", "version", "field"]
    assert data["field"] == {"generators": [{"name": "c", "minimal_polynomial": "x^3 - 2", "interval": ["1", "2"]}]}
    assert data["steps"][0]["moves"][0]["frame"]["m"] == ["c", "c^2*sqrt(3)"]
    text = dumps(data)
    back = decode_trace(json.loads(text))
    assert back == t
    assert type(back.model.delta) is Algebraic and type(back.initial[2].y) is Algebraic
    assert dumps(encode_trace(back)) == text


def test_an_async_algebraic_trace_round_trips():
    model = Model("async", 2, (1, 1), False, exact(1) / 10)
    initial = (Point(exact(0), exact(0)), Point(S, sqrt(2)))
    events = (Look(0, (1,), None, None), MoveTo(0, S / 2), MoveTo(0, S), End(0))  # type: ignore[arg-type]
    t = Trace("golines", None, model, initial, (), events=events)
    data = encode_trace(t)
    assert data["field"]["generators"] == [
        {"name": "s", "minimal_polynomial": "x^3 + x^2 - 1", "interval": ["3/4", "1"]}
    ]
    assert data["events"][1] == {"move": 0, "to": "1/2*s"}
    assert decode_trace(json.loads(json.dumps(data))) == t


def test_square_roots_need_no_declaration_and_q_sqrt3_needs_no_field():
    model = Model("fsync", 2, (1, 1), True, None)
    root2 = Trace("gather42", None, model, (Point(exact(0), exact(0)), Point(sqrt(2), exact(1))), ())
    data = encode_trace(root2)
    assert data["field"] == {"generators": []} and data["initial"][1] == ["sqrt(2)", "1"]
    assert decode_trace(data) == root2
    plain = Trace("gather42", None, model, (Point(exact(0), exact(0)), Point(sqrt(3), exact(1))), ())
    assert "field" not in encode_trace(plain)


def test_two_roots_computed_apart_under_one_name_are_told_apart():
    # the kernel names each fresh square root r1 in its own field: one file names them r1, r2
    a, b = sqrt(1 + sqrt(2)), sqrt(2 + sqrt(2))
    assert a.field.generator_names == b.field.generator_names == ("sqrt(2)", "r1")
    model = Model("fsync", 2, (1, 1), True, None)
    t = Trace("gather42", None, model, (Point(a, exact(0)), Point(b, exact(1))), ())
    data = encode_trace(t)
    assert [g["name"] for g in data["field"]["generators"]] == ["r1", "r2"]
    assert data["initial"] == [["r1", "0"], ["r2", "1"]]
    back = decode_trace(json.loads(json.dumps(data)))
    assert back == t and back.initial[0].x * back.initial[0].x == 1 + sqrt(2)


def test_the_writer_refuses_a_field_no_file_may_hold():
    primes = [2, 5, 7, 11, 13, 17, 19, 23, 29, 31, 37, 41, 43, 47, 53, 59, 61]
    assert len(primes) > MAX_RADICANDS - 1
    model = Model("fsync", len(primes), (1, 1), True, None)
    config = tuple(Point(sqrt(p), exact(i)) for i, p in enumerate(primes))
    with pytest.raises(TraceFormatError, match="the numbers of this execution lie in fields too large to combine"):
        encode_trace(Trace("gather42", None, model, config, ()))
    assert declaration_problem([8, 8]) is None
    assert "multiply to 96" in (declaration_problem([32, 3]) or "")
    assert "17 generators" in (declaration_problem([1] * 17) or "")


# -- (c) refusals: one line, fast --------------------------------------------------------
BASE = json.loads((ROOT / "counterexamples" / "theorem-1-8e985c382cef.json").read_text())


def _with_field(field: object, **changes: object) -> str:
    data = {"format": BASE["format"], "version": 1, "field": field}
    data.update({k: v for k, v in BASE.items() if k not in data})
    data.update(changes)
    return json.dumps(data)


def _gen(name: object = "c", poly: object = "x^3 - 2", interval: object = ("1", "2"), **extra: object) -> dict:
    g = {
        "name": name,
        "minimal_polynomial": poly,
        "interval": list(interval) if isinstance(interval, tuple) else interval,
    }
    g.update(extra)
    return g


BIG = "1" + "0" * 198  # 199 digits
PRIMES = [2, 3, 5, 7, 11, 13, 17, 19, 23, 29, 31, 37, 41, 43, 47, 53, 59]
#: 17 distinct square roots in the 8 coordinates of four robots
ROOTS = [" + ".join(f"sqrt({p})" for p in PRIMES[i::8]) for i in range(8)]
REFUSED = {
    "reducible": (
        _with_field({"generators": [_gen(poly="x^2 - 4", interval=("1", "3"))]}),
        "field.generators[0]: generator 'c': x^2 - 4 is reducible over Q",
    ),
    "no-root": (
        _with_field({"generators": [_gen(interval=("2", "3"))]}),
        "field.generators[0]: generator 'c': the interval [2, 3] holds no real root of x^3 - 2",
    ),
    "two-roots": (
        _with_field({"generators": [_gen(poly="x^2 - 2", interval=("-2", "2"))]}),
        "holds 2 real roots of x^2 - 2, not exactly one",
    ),
    "empty-interval": (_with_field({"generators": [_gen(interval=("2", "1"))]}), "is empty"),
    "constant": (_with_field({"generators": [_gen(poly="3")]}), "is constant"),
    "not-a-polynomial": (
        _with_field({"generators": [_gen(poly="y^2 - 2")]}),
        "field.generators[0].minimal_polynomial: not a minimal polynomial of c in x",
    ),
    "eval-attempt": (
        _with_field({"generators": [_gen(poly="__import__('os').system('true')")]}),
        "field.generators[0].minimal_polynomial: not a minimal polynomial",
    ),
    "unknown-key-field": (_with_field({"generators": [], "degree": 6}), "field: unknown field 'degree'"),
    "unknown-key-generator": (
        _with_field({"generators": [_gen(degree=3)]}),
        "field.generators[0]: unknown field 'degree'",
    ),
    "missing-generators": (_with_field({}), "field: missing field 'generators'"),
    "missing-interval": (
        _with_field({"generators": [{"name": "c", "minimal_polynomial": "x^3 - 2"}]}),
        "field.generators[0]: missing field 'interval'",
    ),
    "field-not-object": (_with_field([]), "field: expected an object, got a list"),
    "generators-not-list": (_with_field({"generators": "c"}), "field.generators: expected a list"),
    "name-not-string": (_with_field({"generators": [_gen(name=3)]}), "field.generators[0].name: expected a string"),
    "poly-not-string": (
        _with_field({"generators": [_gen(poly=["x^3", "-2"])]}),
        "field.generators[0].minimal_polynomial: expected a string, got a list",
    ),
    "interval-ints": (
        _with_field({"generators": [_gen(interval=[1, 2])]}),
        "field.generators[0].interval[0]: expected a string, got an integer 1",
    ),
    "interval-three": (
        _with_field({"generators": [_gen(interval=["1", "2", "3"])]}),
        "field.generators[0].interval: expected two rationals [lo, hi]",
    ),
    "interval-float-text": (_with_field({"generators": [_gen(interval=("1e0", "2"))]}), "must be a rational such as"),
    "name-digit": (_with_field({"generators": [_gen(name="2c")]}), "field.generators[0].name: a generator's name is"),
    "name-operator": (_with_field({"generators": [_gen(name="c-d")]}), "a generator's name is an identifier"),
    "name-long": (_with_field({"generators": [_gen(name="c" * 33)]}), "a generator's name is an identifier"),
    "name-sqrt-zero": (_with_field({"generators": [_gen(name="sqrt(0)")]}), "a generator's name is an identifier"),
    "name-sqrt-wrong": (
        _with_field({"generators": [_gen(name="sqrt(5)", poly="x^2 - 3", interval=("1", "2"))]}),
        "the generator sqrt(5) must be the positive root of x^2 - 5",
    ),
    "duplicate-name": (
        _with_field({"generators": [_gen(), _gen(poly="x^2 - 2")]}),
        "field.generators[1].name: the generator 'c' is declared twice",
    ),
    "degree-33": (
        _with_field({"generators": [_gen(poly="x^33 - 2")]}),
        "field.generators[0].minimal_polynomial: degree 33 is above the limit 32",
    ),
    "degree-65": (_with_field({"generators": [_gen(poly="x^65 - 2")]}), "degree above 64"),
    "coefficient-201-digits": (_with_field({"generators": [_gen(poly=f"x^3 - 2{BIG}00")]}), "has more than 200 digits"),
    "interval-201-digits": (
        _with_field({"generators": [_gen(interval=("1", "2" + "0" * 200))]}),
        "field.generators[0]: the interval's upper end for c has a part of more than 200 digits",
    ),
    "degrees-multiply-past-64": (
        _with_field({"generators": [_gen("a", "x^32 - 2"), _gen("b", "x^3 - 5")]}),
        "field.generators: the degrees of the minimal polynomials (32 x 3) multiply to 96, above the limit 64",
    ),
    "too-many-generators": (
        _with_field({"generators": [_gen(f"g{i}", f"x - {i}", (str(i), str(i))) for i in range(17)]}),
        "field.generators: list of 17 items exceeds the limit of 16",
    ),
    "unknown-generator": (
        _with_field({"generators": [_gen()]}, initial=[["d", "0"], *BASE["initial"][1:]]),
        "initial[0][0]: unknown generator 'd' in number 'd' (generators: c, sqrt(3))",
    ),
    "undeclared-without-field": (json.dumps({**BASE, "initial": [["c", "0"], *BASE["initial"][1:]]}), "initial[0]: "),
    "bad-number": (
        _with_field({"generators": [_gen()]}, initial=[["c^^2", "0"], *BASE["initial"][1:]]),
        "initial[0][0]: ",
    ),
    "power-four-digits": (
        _with_field({"generators": [_gen()]}, initial=[["c^0001", "0"], *BASE["initial"][1:]]),
        "a power is written name^k with 0 <= k <= 64",
    ),
    "too-many-factors": (
        _with_field({"generators": [_gen()]}, initial=[["c^40*sqrt(3)^20*c^5", "0"], *BASE["initial"][1:]]),
        "initial[0][0]: a term with more than 64 generator factors (powers counted) is not allowed",
    ),
    "too-many-terms": (
        _with_field({"generators": [_gen()]}, initial=[[" - ".join(["c"] * 130), "0"], *BASE["initial"][1:]]),
        "initial[0][0]: a number of more than 128 terms is not allowed",
    ),
    "compositum-past-64": (
        _with_field(
            {"generators": [_gen("a", "x^8 - 2"), _gen("b", "x^8 - 3")]},
            initial=[["a*b*sqrt(5)", "0"], *BASE["initial"][1:]],
        ),
        "field: the numbers of this file need a field too large to build: ",
    ),
    "too-many-square-roots": (
        _with_field(
            {"generators": []},
            initial=[[ROOTS[0], ROOTS[1]], [ROOTS[2], ROOTS[3]], [ROOTS[4], ROOTS[5]], [ROOTS[6], ROOTS[7]]],
            states=None,
        ),
        "the numbers of this file take sqrt(n) for more than 16 distinct n, the limit",
    ),
}


@pytest.mark.parametrize("text, message", REFUSED.values(), ids=list(REFUSED))
def test_a_bad_field_is_refused_in_one_line_and_fast(tmp_path, text, message):
    f = _write(tmp_path, text)
    start = time.perf_counter()
    code, out, err = run("replay", str(f))
    elapsed = time.perf_counter() - start
    assert code == 2 and out == ""
    assert err.count("\n") == 1 and err.startswith(f"{f}: INVALID: "), err
    assert message in err, err
    assert elapsed < 5, f"{elapsed:.1f} s to refuse"


def test_the_largest_generator_allowed_is_read_in_bounded_time(tmp_path):
    # degree 32 with a 200-digit coefficient (irreducible by Eisenstein at 2), and its root
    # near -1/(10 * BIG) isolated by an interval whose ends have 200 digits in all
    poly = f"x^32 + 2{BIG[1:]}0*x + 2"
    assert len(poly.split("*")[0].split("+ ")[1]) == 200
    initial = [["g", "0"], ["-1", "g^31"], ["-1", "-g^31"], ["0", "0"]]  # in Q(g), of degree 32
    text = _with_field({"generators": [_gen("g", poly, (f"-1/{BIG}", "0"))]}, initial=initial, states=None)
    start = time.perf_counter()
    trace = read_trace(_write(tmp_path, text))
    assert time.perf_counter() - start < 5
    g = trace.initial[0].x
    assert type(g) is Algebraic and g < 0 and g * int(BIG) > -2


def test_the_most_terms_and_factors_allowed_are_read():
    c = "c^40*sqrt(3)^20*c^4"  # 64 factors
    initial = [[" + ".join([c] * 128), "-" + " - ".join(["c"] * 128)], *BASE["initial"][1:]]
    trace = decode_trace(json.loads(_with_field({"generators": [_gen()]}, initial=initial, states=None)))
    assert trace.initial[0] == Point(128 * C**44 * 3**10, -128 * C)


def test_square_roots_are_read_in_one_field_with_the_generators():
    # sqrt(12) is 2*sqrt(3); a declared sqrt(5) is used as declared; c + c*sqrt(3) in a
    # field of degree 18 combines no two fields
    gens = [_gen(), _gen("s", "x^3 + x^2 - 1", ("3/4", "1")), _gen("sqrt(5)", "x^2 - 5", ("2", "3"))]
    initial = [["sqrt(12)", "sqrt(0004)"], ["c + c*sqrt(3)", "sqrt(5)*sqrt(4)"], ["s", "0"], ["0", "0"]]
    trace = decode_trace(json.loads(_with_field({"generators": gens}, initial=initial, states=None)))
    (x0, y0), (x1, y1), (x2, _), _ = trace.initial
    assert x0 == 2 * sqrt(3) and y0 == 2 and y1 * y1 == 20 and y1 > 0
    assert abs(float(x1) - 2 ** (1 / 3) * (1 + 3**0.5)) < 1e-12
    assert type(x1) is Algebraic and x1.field.degree == 36 and x1.field is x2.field  # Q(c, s, sqrt(5), sqrt(3))
    # without the one field, c + c*sqrt(3) would combine Q(c, s, sqrt(5)) with a field of degree 36


def test_a_field_with_no_generators_reads_old_numbers_to_the_same_values():
    for f in FILES[:10]:
        data = json.loads(f.read_text())
        with_field = {"format": data["format"], "version": 1, "field": {"generators": []}, **data}
        assert decode_trace(with_field) == decode_trace(data)


# -- (d) the committed files: unchanged ---------------------------------------------------
@pytest.mark.parametrize("path", FILES, ids=lambda p: p.name)
def test_committed_files_read_and_re_encode_byte_for_byte(path):
    original = json.loads(path.read_text())
    data = encode_trace(read_trace(path))
    # a field is declared exactly by the files whose numbers leave Q(sqrt3)
    assert ("field" in data) == ("field" in original)
    assert dumps(data) + "\n" == path.read_text()
