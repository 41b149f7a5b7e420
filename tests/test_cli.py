"""The command line: exit codes, one-line errors on malformed files, golden output."""

from __future__ import annotations

import copy
import io
import json
import shutil
import subprocess
import sys
from pathlib import Path

import pytest

from verify.cli.main import main

ROOT = Path(__file__).resolve().parent.parent
FIG10 = ROOT / "counterexamples" / "theorem-1-8e985c382cef.json"  # the Figure 10 lasso
GOOD = json.loads(FIG10.read_text())


def run(*argv):
    out, err = io.StringIO(), io.StringIO()
    code = main(list(argv), out, err)
    return code, out.getvalue(), err.getvalue()


def mutate(fn):
    data = copy.deepcopy(GOOD)
    fn(data)
    return json.dumps(data)


def _set(path, value):
    def f(d):
        obj = d
        for k in path[:-1]:
            obj = obj[k]
        obj[path[-1]] = value

    return f


MALFORMED = {
    "bad-json": ('{"format": "defected-view-trace", ', "not valid JSON"),
    "empty": ("", "not valid JSON"),
    "not-an-object": ("[1, 2, 3]", "expected an object"),
    "wrong-format": (mutate(_set(["format"], "other")), "format"),
    "n-is-a-string": (mutate(_set(["model", "n"], "4")), "model.n: expected an integer"),
    "view-not-a-list": (mutate(_set(["steps", 0, "moves", 0, "view"], 1)), "view: expected a list"),
    "json-float-stop": (
        mutate(_set(["steps", 0, "moves", 0, "stop"], 0.5)).replace('"stop": 0.5', '"stop": 0.5'),
        "not allowed",
    ),
    "illegal-view": (
        mutate(_set(["steps", 0, "moves", 0, "view"], [1])),
        "steps[0]: robot 0 is shown 1 positions",
    ),
    "view-of-itself": (mutate(_set(["steps", 0, "moves", 0, "view"], [0, 1])), "cannot list itself"),
    "lam-zero": (mutate(_set(["steps", 0, "moves", 0, "stop"], "0")), "outside (0, 1]"),
    "lam-above-one": (mutate(_set(["steps", 0, "moves", 0, "stop"], "3/2")), "outside (0, 1]"),
    "lam-breaks-delta": (mutate(_set(["steps", 0, "moves", 0, "stop"], "1/100")), "less than delta"),
    "code-as-number": (mutate(_set(["initial", 0, 0], "__import__('os')")), "initial[0]: not a number"),
    "huge-number": (mutate(_set(["initial", 0, 0], "1" * 100_000)), "number too long"),
    "nan": (json.dumps(GOOD).replace('"version": 1', '"version": NaN'), "NaN is not allowed"),
    "infinity": (json.dumps(GOOD).replace('"version": 1', '"version": Infinity'), "Infinity is not allowed"),
    "duplicate-key": (
        json.dumps(GOOD).replace('"version": 1', '"version": 1, "version": 1'),
        "duplicate key",
    ),
    "deep-nesting": ("[" * 100_000 + "]" * 100_000, "nested too deeply"),
    "unknown-field": (mutate(_set(["model", "speed"], "1")), "unknown field 'speed'"),
    "wrong-robot-count": (mutate(lambda d: d["initial"].pop()), "expected 4 positions"),
    "unknown-algorithm": (mutate(_set(["algorithm", "id"], "nope")), "unknown algorithm"),
    "unknown-variant": (mutate(_set(["algorithm", "variant"], "nope")), "unknown variant"),
    "bad-k": (mutate(_set(["model", "k"], [0, 2])), "k must be"),
    "wrong-state": (mutate(_set(["states", 0, 3], ["1", "1"])), "states[0][3]"),
    "frame-zero": (mutate(_set(["steps", 0, "moves", 0, "frame"], {"m": ["0", "0"]})), "nonzero"),
    "huge-int": (json.dumps(GOOD).replace('"robot": 0', '"robot": ' + "9" * 5000), "too large"),
}


@pytest.mark.parametrize("name", sorted(MALFORMED))
def test_malformed_files_exit_2_with_one_line(tmp_path, name):
    text, expected = MALFORMED[name]
    f = tmp_path / f"{name}.json"
    f.write_text(text)
    code, out, err = run("replay", str(f))
    assert code == 2
    lines = err.strip().splitlines()
    assert len(lines) == 1, err
    assert expected in lines[0], lines[0]
    assert str(f) in lines[0]
    assert "Traceback" not in err + out


def test_binary_and_missing_files(tmp_path):
    f = tmp_path / "bin.json"
    f.write_bytes(b"\xff\xfe\x00garbage")
    code, _, err = run("replay", str(f))
    assert code == 2 and "not UTF-8" in err
    code, _, err = run("replay", str(tmp_path / "missing.json"))
    assert code == 2 and "cannot read file" in err


def test_replay_json_output():
    code, out, _ = run("replay", "--json", str(FIG10))
    assert code == 0
    obj = json.loads(out)
    assert set(obj) == {
        "file",
        "valid",
        "error",
        "steps",
        "states",
        "gathered_at",
        "met_at",
        "loop",
        "expect_met",
        "violations",
        "infinite",
    }
    # Lemma 6 breaks in the infinite execution, beyond the one recorded round: the
    # triangle's side^2 12 shrinks by 1/4 a round and is within delta^2 = 1/100 after 6.
    listed = {v["claim"]: v for v in obj["violations"]}
    assert listed["lemma-6"] == {
        "claim": "lemma-6",
        "step": 6,
        "detail": "all robots single and within delta, and the execution never gathers",
        "cycle": {"pass": 6, "offset": 1},
    }
    assert listed["theorem-1"] == {
        "claim": "theorem-1",
        "step": 0,
        "detail": "a valid loop: the execution repeats for ever and never gathers",
    }
    # the centre robot waits for ever, and the configuration stays symmetric; the centre of an
    # equilateral triangle is Lemma 6's third case, not its three-longest-lines case
    assert set(listed) == {"lemma-6", "theorem-1", "lemma-5/no-wait", "symmetry-broken"}
    assert obj["infinite"]["complete"] is True
    assert obj["valid"] and obj["gathered_at"] is None and obj["expect_met"] is True
    assert obj["loop"]["valid"] and obj["loop"]["never_gathers"]
    assert obj["states"] == [[["1/2", "1/2*sqrt(3)"], ["-1", "0"], ["1/2", "-1/2*sqrt(3)"], ["0", "0"]]]


def test_unmet_expectation_exits_1(tmp_path):
    f = tmp_path / "x.json"
    f.write_text(mutate(_set(["expect"], {"gathered": True})))
    code, out, _ = run("replay", str(f))
    assert code == 1 and "EXPECTATION NOT MET" in out


def test_all_replay_summary_matches_golden_output(tmp_path):
    folder = tmp_path / "counterexamples"
    shutil.copytree(ROOT / "counterexamples", folder)
    code, out, _ = run("all", "--dir", str(folder), "--budget", "0.1", "--allow-clock")
    assert code == 0
    summary = out[: out.index("Checking ")].replace(str(folder), "counterexamples")
    golden = (ROOT / "tests" / "golden" / "verify_all.txt").read_text()
    assert summary == golden


def test_usage_errors_exit_2():
    assert run()[0] == 2
    assert run("replay")[0] == 2
    assert run("no-such-command")[0] == 2
    code, _, err = run("all", "--dir", "/no/such/folder")
    assert code == 2 and "no such folder" in err


def test_help_documents_exit_codes():
    code, out, _ = run("--help")
    assert code == 0
    for line in ("0  success", "1  a valid file", "2  usage or input error"):
        assert line in out


def test_console_script_runs():
    proc = subprocess.run(
        [sys.executable, "-m", "verify", "replay", str(FIG10)], capture_output=True, text=True, cwd=ROOT
    )
    assert proc.returncode == 0, proc.stderr
    assert "never gathers" in proc.stdout


STRUCTURAL = {
    "version-true": (json.dumps(GOOD).replace('"version": 1', '"version": true'), "unsupported version"),
    "loop-to-negative": (mutate(_set(["loop", "to"], -1)), "loop.to: must be in 0..0"),
    "loop-to-past-end": (mutate(_set(["loop", "to"], 1)), "loop.to: must be in 0..0"),
    "loop-map-not-permutation": (mutate(_set(["loop", "robot_map"], [0, 0, 0, 0])), "permutation"),
    "loop-map-negative": (mutate(_set(["loop", "robot_map"], [-1, 0, 1, 2])), "permutation"),
    "loop-similarity-field": (mutate(_set(["loop", "similarity"], "garbage")), "unknown field 'similarity'"),
    "rigid-negative-delta": (
        mutate(lambda d: d["model"].update(rigid=True, delta="-1")),
        "delta must be positive",
    ),
}


@pytest.mark.parametrize("name", sorted(STRUCTURAL))
def test_structurally_invalid_files_exit_2(tmp_path, name):
    text, expected = STRUCTURAL[name]
    f = tmp_path / f"{name}.json"
    f.write_text(text)
    code, _, err = run("replay", str(f))
    assert code == 2 and expected in err, err


def test_a_loop_that_does_not_hold_is_an_unmet_expectation(tmp_path):
    def wrong_map(d):
        d["loop"]["robot_map"] = [3, 1, 2, 0]
        del d["expect"]

    f = tmp_path / "x.json"
    f.write_text(mutate(wrong_map))
    code, out, _ = run("replay", str(f))
    assert code == 1 and "loop INVALID" in out and "EXPECTATION NOT MET" in out
