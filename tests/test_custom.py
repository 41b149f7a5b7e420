"""A user's own robogram: --algorithm module:function against the generic claims."""

from __future__ import annotations

import io
import json
import os
import subprocess
import sys
from pathlib import Path

import pytest

from algorithms.registry import USER_ALGORITHMS
from verify.cli.main import main

ROOT = Path(__file__).resolve().parent.parent


@pytest.fixture(autouse=True)
def in_repo(monkeypatch):
    monkeypatch.chdir(ROOT)  # examples/ is imported from the current folder


def run(*argv):
    out, err = io.StringIO(), io.StringIO()
    code = main(list(argv), out, err)
    return code, out.getvalue(), err.getvalue()


def test_the_centroid_robogram_converges_but_never_gathers(tmp_path):
    code, out, _ = run(
        "check",
        "generic",
        "--algorithm",
        "examples.centroid:robogram",
        "--dir",
        str(tmp_path),
        "--json",
    )
    assert code == 0
    verdicts = {json.loads(line)["claim"]: json.loads(line)["verdict"] for line in out.splitlines()}
    # the centroid is a convex combination on its only path: hull and span are proved symbolically;
    # gathering fails: a run comes back to a similar configuration, smaller, so it repeats for ever
    assert verdicts == {"generic/gathers": "refuted", "generic/span": "proved", "generic/hull": "proved"}
    [found] = list(tmp_path.iterdir())
    code, out, _ = run("replay", "--json", "--algorithm", "examples.centroid:robogram", str(found))
    obj = json.loads(out)
    assert code == 0 and obj["loop"]["valid"] and obj["loop"]["never_gathers"]
    scale2 = obj["loop"]["scale2"]
    assert "/" in scale2 and int(scale2.split("/")[0]) < int(scale2.split("/")[1])  # it shrinks: convergence


def test_a_wrong_robogram_is_refuted_and_its_files_replay_only_with_the_flag(tmp_path):
    code, out, _ = run(
        "check",
        "generic/hull",
        "--algorithm",
        "examples.centroid:overshoot",
        "--dir",
        str(tmp_path),
        "--json",
        "--strict",
    )
    assert code == 1
    obj = json.loads(out)
    assert obj["verdict"] == "refuted" and obj["counterexample"]
    [f] = tmp_path.iterdir()
    USER_ALGORITHMS.clear()  # as in a new process: a file alone never loads code
    code, _, err = run("replay", str(f))
    assert code == 2 and "pass --algorithm" in err
    code, out, _ = run("replay", "--json", "--algorithm", "examples.centroid:overshoot", str(f))
    assert code == 0 and any(v["claim"] == "generic/hull" for v in json.loads(out)["violations"])


@pytest.mark.parametrize(
    "argv, message",
    [
        (["check", "generic/hull", "--algorithm", "os.system"], "takes module:function"),
        (["check", "generic/hull", "--algorithm", "no_such_module_x:f"], "cannot import"),
        (["check", "generic/hull", "--algorithm", "examples.centroid:nope"], "has no function 'nope'"),
        (["check", "generic/hull", "--algorithm", "examples.bad:floats"], "not an exact Point"),
        (["check", "generic/hull", "--algorithm", "examples.bad:raises"], "raised ValueError: no idea"),
        (["check", "lemma-2", "--algorithm", "examples.centroid:robogram"], "only the generic claims apply"),
        (["check", "generic/hull"], "pass --algorithm"),
        (
            ["check", "generic/hull", "--algorithm", "examples.centroid:robogram", "--n", "4", "--k", "3", "9"],
            "--k KMIN KMAX: 1 <= KMIN <= KMAX <= 3",
        ),
    ],
)
def test_usage_errors(tmp_path, argv, message):
    code, _, err = run(*argv, "--dir", str(tmp_path))
    assert code == 2, err
    assert message in err and err.count("\n") == 1


def test_the_worked_example_in_the_docs_runs():
    text = (ROOT / "docs" / "your-algorithm.md").read_text()
    assert "verify check generic --algorithm examples.centroid:robogram" in text
    assert os.path.exists(ROOT / "examples" / "centroid.py")


def test_search_takes_your_robogram_and_its_model(tmp_path, monkeypatch):
    monkeypatch.chdir(ROOT)
    args = ["search", "generic/gathers", "--algorithm", "tests.robograms:stay", "--n", "3", "--k", "1", "1"]
    code, out, _ = run(*args, "--method", "exhaustive", "--rigid", "--dir", str(tmp_path), "--json")
    [line] = out.splitlines()
    r = json.loads(line)
    assert code == 0 and r["verdict"] == "refuted"
    assert r["method"] == "exhaustive search, counterexample replayed and in a fresh process"
    assert "--algorithm tests.robograms:stay" in r["command"]
    [found] = list(tmp_path.iterdir())
    trace = json.loads(found.read_text())
    assert trace["model"]["n"] == 3 and trace["model"]["k"] == [1, 1] and trace["loop"] is not None
    # every option is in the model of the finding, or in the command that repeats the search
    more = tmp_path / "more"
    code, out, _ = run(*args, "--method", "random", "--delta", "1/4", "--dir", str(more), "--json")
    assert json.loads(out)["verdict"] == "refuted"
    [found] = list(more.iterdir())
    assert json.loads(found.read_text())["model"]["delta"] == "1/4"
    hull = ["search", "generic/hull", *args[2:], "--method", "random", "--delta", "1/4", "--dir", str(more), "--json"]
    r = json.loads(run(*hull)[1])
    assert r["verdict"] == "not-refuted" and "--n 3 --k 1 1 --agreement none --delta 1/4" in r["command"]
    # Hypothesis takes your robogram too, and turns a run that repeats itself into a lasso
    hyp = tmp_path / "hyp"
    code, out, _ = run(*args, "--method", "hypothesis", "--rigid", "--dir", str(hyp), "--json")
    r = json.loads(out)
    assert r["verdict"] == "refuted" and r["method"] == "Hypothesis search, shrunk, replayed and in a fresh process"
    [found] = list(hyp.iterdir())
    assert json.loads(found.read_text())["loop"] is not None
    code, out, _ = run("replay", "--algorithm", "tests.robograms:stay", str(found))
    assert code == 0 and "loop to step" in out and "breaks generic/gathers" in out
    # a method that has no search for a robogram of yours says so
    code, out, _ = run(*args, "--method", "smt", "--dir", str(tmp_path))
    assert code == 0 and "no smt search applies" in out
    # a bad delta is one line, exit 2
    code, _, err = run(*args, "--method", "random", "--delta", "0.1", "--dir", str(tmp_path))
    assert code == 2 and err.startswith("verify: error: --delta") and err.count("\n") == 1


def test_simulate_runs_your_robogram_exactly(tmp_path, monkeypatch):
    monkeypatch.chdir(ROOT)
    out_file = tmp_path / "run.json"
    base = ["simulate", "--algorithm", "tests.robograms:stay", "--n", "3", "--k", "1", "1", "--steps", "3"]
    code, out, _ = run(*base, "--out", str(out_file))
    assert code == 0 and f"verify replay --algorithm tests.robograms:stay {out_file}" in out
    code, out, _ = run("replay", "--algorithm", "tests.robograms:stay", str(out_file))
    assert code == 0 and "valid; 3 steps; not gathered" in out
    code, _, err = run(*base, "--float")
    assert code == 2 and "runs exactly" in err


@pytest.mark.parametrize(
    ("robogram", "scheduler"),
    [("to_the_other", "fsync"), ("to_the_midpoint", "ssync"), ("to_the_midpoint", "async")],
)
def test_textbook_robograms_that_do_not_gather_are_refuted_with_a_loop(robogram, scheduler, tmp_path):
    """Two robots: jumping onto each other swaps them for ever under FSYNC; going halfway
    never meets under SSYNC or ASYNC (one robot moved at a time), the distance halving."""
    spec = f"tests.robograms:{robogram}"
    code, out, _ = run(
        "check", "generic/gathers", "--algorithm", spec, "--n", "2", "--rigid", "--scheduler", scheduler,
        "--dir", str(tmp_path), "--json",
    )  # fmt: skip
    r = json.loads(out)
    assert code == 0 and r["verdict"] == "refuted", r
    [found] = list(tmp_path.iterdir())
    code, out, _ = run("replay", "--json", "--algorithm", spec, str(found))
    obj = json.loads(out)
    assert obj["loop"]["valid"] and obj["loop"]["never_gathers"]
    # and the midpoint rule does gather two FSYNC robots: nothing to refute there
    if robogram == "to_the_midpoint":
        code, out, _ = run("check", "generic/gathers", "--algorithm", spec, "--n", "2", "--rigid", "--json",
                           "--dir", str(tmp_path / "fsync"))  # fmt: skip
        assert json.loads(out)["verdict"] == "not-refuted"


def test_model_options_name_their_flag():
    code, _, err = run("check", "generic", "--algorithm", "tests.robograms:stay", "--n", "2", "--k", "2", "2")
    assert code == 2 and err.strip() == (
        "verify: error: --k KMIN KMAX: 1 <= KMIN <= KMAX <= 1 (the other robots) for --n 2, got 2 2"
    )
    code, _, err = run("check", "generic", "--algorithm", "tests.robograms:stay", "--n", "1")
    assert code == 2 and err.startswith("verify: error: --n:")


@pytest.mark.parametrize(
    ("robogram", "says"),
    [("first_seen", "depends on the order of the robots it sees"), ("counting", "answers one observation twice")],
)
def test_an_order_dependent_or_stateful_robogram_is_one_line_with_the_observation(robogram, says, tmp_path):
    code, _, err = run(
        "check", "generic/hull", "--algorithm", f"tests.robograms:{robogram}", "--n", "3", "--dir", str(tmp_path)
    )
    assert code == 2 and says in err and " shown [" in err and err.count("\n") == 1, err


def test_the_bounds_of_a_check_of_yours_are_options_and_show_in_its_evidence(tmp_path, monkeypatch):
    monkeypatch.chdir(ROOT)
    base = ["check", "generic/gathers", "--algorithm", "tests.robograms:to_the_midpoint", "--n", "2", "--k", "1", "1"]
    bounds = ["--runs", "7", "--rounds", "3", "--max-depth", "2", "--stops", "none"]
    code, out, _ = run(*base, *bounds, "--dir", str(tmp_path), "--json")
    r = json.loads(out)
    assert code == 0 and r["verdict"] == "not-refuted", r
    assert "no violation in 7 random executions (" in r["evidence"] and ", 3 rounds each" in r["evidence"]
    assert "within 2 rounds" in r["evidence"] and "stops at" not in r["evidence"]
    assert "Hypothesis" in r["method"]
    assert "--runs 7 --rounds 3 --max-depth 2 --stops none" in r["command"]
    # the defaults: 200 runs of 10 rounds, 6 rigid rounds, then stops at 1/2
    r = json.loads(run(*base, "--dir", str(tmp_path), "--json")[1])
    assert "200 random executions" in r["evidence"] and "stops at 1/2" in r["method"]
    # the same robogram under SSYNC: one robot moves at a time and the pair never meets
    r = json.loads(run(*base, "--scheduler", "ssync", "--rigid", "--dir", str(tmp_path), "--json")[1])
    assert r["verdict"] == "refuted" and r["counterexample"]


@pytest.mark.parametrize(
    "argv",
    [
        ["check", "lemma-3", "--n", "5"],
        ["check", "lemma-3", "--runs", "5"],
        ["check", "theorem-2", "--max-depth", "3"],
        ["search", "lemma-3", "--scheduler", "ssync"],
        ["search", "lemma-3", "--rounds", "4"],
    ],
)
def test_model_options_without_a_robogram_of_yours_are_refused(argv):
    code, _, err = run(*argv)
    assert code == 2 and err.count("\n") == 1
    assert f"{argv[2]} sets the model or the bounds for a robogram of yours" in err


def test_z3_synthesizes_a_round_that_breaks_the_span_of_a_robogram_of_yours(tmp_path, monkeypatch):
    """The span grows only when a robot is equidistant from the two it sees: z3 finds such a
    round over the robogram's symbolic paths (FSYNC, and SSYNC with one robot idle)."""
    monkeypatch.chdir(ROOT)
    for scheduler in ("fsync", "ssync"):
        folder = tmp_path / scheduler
        args = ["search", "generic/span", "--method", "smt", "--algorithm", "tests.robograms:away_when_isosceles"]
        code, out, _ = run(*args, "--n", "3", "--k", "1", "2", "--scheduler", scheduler, "--dir", str(folder), "--json")
        r = json.loads(out)
        assert code == 0 and r["verdict"] == "refuted", r
        assert r["method"] == "z3 synthesis, replayed and in a fresh process", r
        [found] = list(folder.iterdir())
        code, out, _ = run("replay", "--algorithm", "tests.robograms:away_when_isosceles", str(found))
        assert code == 0 and "breaks generic/span at step 1" in out
    # under ASYNC there is no round to synthesize: said, not guessed
    code, out, _ = run(*args, "--n", "3", "--k", "1", "1", "--scheduler", "async", "--dir", str(tmp_path), "--json")
    r = json.loads(out)
    assert r["verdict"] == "unknown" and "not ASYNC" in r["evidence"]


def test_show_draws_a_trace_of_your_robogram(tmp_path, monkeypatch):
    monkeypatch.chdir(ROOT)
    trace = tmp_path / "run.json"
    args = ["--algorithm", "tests.robograms:to_the_midpoint", "--n", "3", "--k", "1", "1", "--steps", "4"]
    code, _, err = run("simulate", *args, "--out", str(trace))
    assert code == 0, err
    picture = tmp_path / "run.svg"
    code, out, err = run("show", "--algorithm", "tests.robograms:to_the_midpoint", str(trace), "--out", str(picture))
    assert code == 0, err
    assert picture.read_text().lstrip().startswith(("<?xml", "<svg")) and "<path" in picture.read_text()
    # without the robogram the trace cannot be re-executed: one line, exit 2, nothing written
    other = tmp_path / "other.svg"
    done = subprocess.run(
        [sys.executable, "-m", "verify", "show", str(trace), "--out", str(other)], capture_output=True, text=True
    )
    err = done.stderr
    assert done.returncode == 2 and err.count("\n") == 1 and "--algorithm" in err and not other.exists()
