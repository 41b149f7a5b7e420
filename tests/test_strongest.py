"""The strongest evidence per cell, and the readings a cited file refutes (re-checked by replay)."""

from __future__ import annotations

import dataclasses
import io
import json
import shutil
from pathlib import Path

import pytest

from algorithms.field import SQRT3, exact
from algorithms.geometry import Point, point
from verify.claims.degenerate import (
    ABOVE_TOP,
    CO_LOCATED,
    D_ZERO,
    EXTREMAL_TIE,
    FREEZE,
    co_located,
    d_zero,
    degeneracies,
    degeneracy,
    extremal_tie,
)
from verify.claims.records import Violation
from verify.claims.registry import claims_named
from verify.cli.main import main
from verify.model.execution import Run, run_steps
from verify.model.trace_reader import read_trace
from verify.verdicts.strongest import refuted_readings, strongest

ROOT = Path(__file__).resolve().parent.parent
CX = ROOT / "counterexamples"
FREEZE_LOOP = CX / "theorem-2-043beb5522ed.json"  # the four-robot freeze, literal pseudocode
NO_FREEZE = CX / "lemma-9-003f064ce5cd.json"  # three robots gather, not at T (intended reading)
#: NO_FREEZE needs no freeze, but a perpendicular point above a robot's top line (the third gap)


def replay_json(*argv):
    out, err = io.StringIO(), io.StringIO()
    code = main(["replay", "--json", *argv], out, err)
    return code, out.getvalue(), err.getvalue()


def _refuted_rows():
    data = json.loads((ROOT / "paper_checks.json").read_text())
    return [r for r in data["results"] if r["verdict"] == "refuted" and r["counterexample"] and r.get("refutes")]


def test_the_report_lists_the_readings_of_each_cited_file():
    rows = _refuted_rows()
    refuted = [r for r in json.loads((ROOT / "paper_checks.json").read_text())["results"] if r["verdict"] == "refuted"]
    trace_rows = [r for r in refuted if r["counterexample"]]
    assert rows and len(rows) == len(trace_rows)  # every refutation by a file says what it refutes
    for r in rows:  # the cell itself is among them
        variant = r["variant"] or "pseudocode"
        assert [variant, r["model"]] in [[v or "pseudocode", m] for v, m in r["refutes"]], r


def test_every_cited_file_refutes_every_reading_it_is_listed_under(monkeypatch):
    """Each listed (variant, reading) replayed through the command line, not assumed."""
    monkeypatch.chdir(ROOT)
    checked = set()
    for r in _refuted_rows():
        for variant, reading in r["refutes"]:
            key = (r["counterexample"], r["claim"], variant, reading)
            if key in checked:
                continue
            checked.add(key)
            args = [r["counterexample"], "--model", reading] + (["--variant", variant] if variant else [])
            code, out, err = replay_json(*args)
            obj = json.loads(out)
            assert obj["valid"], (key, obj["error"])
            assert r["claim"] in {v["claim"] for v in obj["violations"]}, key
    assert len(checked) > 100


def test_the_strongest_file_breaks_the_intended_reading_too(tmp_path):
    for f in (FREEZE_LOOP, NO_FREEZE):
        shutil.copy(f, tmp_path / f.name)
    [lemma9] = claims_named("lemma-9")
    found = strongest(lemma9, "pseudocode", "stated", tmp_path)
    assert found is not None and found.candidates == 2
    assert Path(found.path).name == NO_FREEZE.name
    assert "breaks the intended reading too" in found.reasons and f"leans on {ABOVE_TOP}" in found.reasons
    # the freeze file alone is still cited for the literal cell, and says what it leans on
    (tmp_path / NO_FREEZE.name).unlink()
    alone = strongest(lemma9, "pseudocode", "stated", tmp_path)
    assert alone is not None and "breaks no intended reading" in alone.reasons and "the freeze" in alone.reasons
    # and it refutes no intended cell: the intended reading closes the freeze
    assert all(not (v or "").startswith("intended") for v, _ in refuted_readings(alone.path, lemma9))
    assert strongest(lemma9, "intended-pseudocode", "stated", tmp_path) is None


def test_the_freeze_is_recognised_only_where_it_happens():
    trace = read_trace(FREEZE_LOOP)
    run = run_steps(trace)
    assert degeneracy(trace, run, Violation("theorem-2", 0, "")) == FREEZE
    clean = read_trace(NO_FREEZE)
    assert degeneracy(clean, run_steps(clean), Violation("lemma-9", 87, "")) == ABOVE_TOP


@pytest.mark.parametrize(
    ("corners", "tied"),
    [
        ([(0, 0), (2, 0), (2, 1), (0, 1)], True),  # a rectangle: equal diagonals, no isosceles triangle
        ([(0, 0), (3, 0), (2, 2), (0, 1)], False),
    ],
)
def test_tied_diagonals_of_lemma_3(corners, tied):
    config = tuple(point(x, y) for x, y in corners)
    trace = read_trace(CX / "lemma-3-19f39a5f1000.json")
    run = Run((config, config), None, (False, False))
    got = degeneracy(trace, run, Violation("lemma-3", 1, ""))
    assert (got is not None and "tied diagonals" in got) == tied


# -- Algorithm 2's degeneracies, each on a hand-built exact configuration ----------------

R3 = SQRT3
GOLINES = read_trace(CX / "lemma-9-formula-ec4c93ad16ee.json")  # any Algorithm 2 trace: its kind only


def _at_start(config, claim):
    """The coincidences a violation of ``claim`` leans on in a run that is only ``config``."""
    trace = dataclasses.replace(GOLINES, initial=config, steps=(), states=None, loop=None)
    return degeneracies(trace, Run((config,), None, (False,)), Violation(claim, 0, ""))


def test_co_located_starts():
    together = (point(0, 0), point(0, 0), point(2, 0), point(1, -1))
    assert co_located(together) and not co_located(together[1:])
    for claim in ("lemma-7/progress", "lemma-8", "theorem-2"):
        assert _at_start(together, claim) == [CO_LOCATED]
        assert _at_start(together[1:], claim) == []


def test_ties_of_the_extremal_robots():
    # line 1 (y = sqrt3 x) through (0, 0) and (1, sqrt3): two extremal robots on one line
    two_on_one = (point(0, 0), Point(exact(1), R3), Point(exact(3), R3), point(2, 0))
    # (0, 0) on both lines: a robot at T from the start
    at_t = (point(0, 0), point(-1, -2), point(1, -2))
    # one robot on each line, (0, 0) and (4, 0)
    single = (point(0, 0), point(4, 0), point(2, -1))
    assert extremal_tie(two_on_one) and extremal_tie(at_t) and not extremal_tie(single)
    for claim in ("lemma-8", "lemma-9", "lemma-9/extremal-apex", "no-cross-T"):
        assert _at_start(two_on_one, claim) == [EXTREMAL_TIE]
        assert _at_start(single, claim) == []
    assert _at_start(at_t, "lemma-9/formula") == [EXTREMAL_TIE, D_ZERO]  # T alone on top: d = 0 too
    # Lemma 7 and Theorem 2 say nothing of the extremal robots
    assert _at_start(two_on_one, "lemma-7/go-lines") == _at_start(two_on_one, "theorem-2") == []


def test_d_zero_is_one_position_on_the_initial_top_line():
    one = (point(0, 3), point(2, 2), point(-1, 0))
    two = (point(0, 2), point(2, 2), point(1, 0))
    stacked = (point(0, 3), point(0, 3), point(2, 2), point(-1, 0))  # two robots, one position
    assert d_zero(one) and d_zero(stacked) and not d_zero(two)
    assert _at_start(one, "lemma-9/formula") == [D_ZERO]
    assert _at_start(two, "lemma-9/formula") == []
    assert _at_start(stacked, "lemma-9/formula") == [CO_LOCATED, D_ZERO]
    assert _at_start(one, "lemma-9") == []  # d is the formula's, not T's


def _round(tmp_path, variant, initial, views):
    """One FSYNC round of rigid moves, every robot with its view (the identity frame)."""
    doc = {
        "format": "defected-view-trace",
        "version": 1,
        "algorithm": {"id": "golines", "variant": variant},
        "model": {
            "scheduler": "fsync",
            "n": len(initial),
            "k": [1, max(len(v) for v in views)],
            "rigid": True,
            "agreement": "y-axis",
        },
        "initial": [[str(x), str(y)] for x, y in initial],
        "steps": [{"moves": [{"robot": i, "view": v} for i, v in enumerate(views)]}],
    }
    path = tmp_path / f"{variant}.json"
    path.write_text(json.dumps(doc))
    trace = read_trace(path)
    return trace, run_steps(trace)


def test_the_freeze_and_a_destination_above_the_top_line(tmp_path):
    # (0, 0) sees (0, 3) and (1, 3): the literal corner rule sends it to its own point
    robots = [(0, 0), (0, 3), (1, 3), (0, -5)]
    views = [[1, 2], [3], [3], [1, 2]]
    trace, run = _round(tmp_path, "pseudocode", robots, views)
    assert run.positions[1][0] == point(0, 0)
    assert degeneracy(trace, run, Violation("lemma-7/progress", 1, "")) == FREEZE
    trace, run = _round(tmp_path, "intended-pseudocode", robots, views)  # up the axis, or Nearest
    assert run.positions[1][0] == Point(exact(1), R3)
    assert degeneracy(trace, run, Violation("lemma-7/progress", 1, "")) is None
    # (0, 0) sees only (3, 1): the pseudocode's perpendicular lands at (3, 3 sqrt3), above y = 1
    robots = [(0, 0), (3, 1), (0, -1)]
    views = [[1], [2], [0]]
    trace, run = _round(tmp_path, "pseudocode", robots, views)
    assert run.positions[1][0] == Point(exact(3), 3 * R3)
    assert degeneracy(trace, run, Violation("no-cross-T", 1, "")) == ABOVE_TOP
    assert degeneracy(trace, run, Violation("no-cross-T", 0, "")) is None  # not before its cycle
    assert degeneracy(trace, run, Violation("theorem-2", 0, "")) == ABOVE_TOP  # the whole execution
    # the prose goes to the Go-line's meeting point with y = 1 instead, (sqrt3/3, 1)
    trace, run = _round(tmp_path, "prose", robots, views)
    assert run.positions[1][0] == Point(R3 / 3, exact(1))
    assert degeneracy(trace, run, Violation("no-cross-T", 1, "")) is None


def test_replay_under_another_reading_and_variant(monkeypatch):
    monkeypatch.chdir(ROOT)
    # the Figure 10 round, replayed as ASYNC events: still a loop that never gathers
    code, out, _ = replay_json("counterexamples/theorem-1-8e985c382cef.json", "--model", "async")
    obj = json.loads(out)
    assert code == 0 and obj["valid"] and obj["loop"]["never_gathers"] and obj["steps"] == 12
    # an ASYNC execution is no round-based one: invalid there, one line, exit 2
    code, out, _ = replay_json("counterexamples/lemma-8-2daa95412b71.json", "--model", "fsync")
    assert code == 2 and "cannot be replayed as fsync" in json.loads(out)["error"]
    # an unknown reading or variant: one line with a suggestion, exit 2
    code, _, err = replay_json("counterexamples/lemma-8-2daa95412b71.json", "--model", "fsyn")
    assert code == 2 and "did you mean 'fsync'?" in err
    code, _, err = replay_json("counterexamples/lemma-8-2daa95412b71.json", "--variant", "intended")
    assert code == 2 and "golines has no variant 'intended'" in err


def test_a_destination_above_the_top_line_counts_while_its_cycle_is_still_running(tmp_path):
    """ASYNC: robot 0 looks, is sent above its top line, and has not ended its cycle when the
    violation happens; the violation may lean on that destination all the same."""
    doc = {
        "format": "defected-view-trace",
        "version": 1,
        "algorithm": {"id": "golines", "variant": "pseudocode"},
        "model": {"scheduler": "async", "n": 3, "k": [1, 1], "rigid": False, "delta": "1/10", "agreement": "y-axis"},
        "initial": [["0", "0"], ["3", "1"], ["0", "-1"]],
        "events": [{"look": 0, "view": [1]}, {"move": 0, "to": "1/2"}],
    }
    path = tmp_path / "pending.json"
    path.write_text(json.dumps(doc))
    trace = read_trace(path)
    run = run_steps(trace)
    assert run.positions[2][0] == Point(exact(3) / 2, 3 * R3 / 2)  # halfway to (3, 3 sqrt3)
    assert degeneracy(trace, run, Violation("no-cross-T", 2, "")) == ABOVE_TOP
    assert degeneracy(trace, run, Violation("no-cross-T", 0, "")) is None  # before it looked
