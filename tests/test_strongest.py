"""The strongest evidence per cell, and the readings a cited file refutes (re-checked by replay)."""

from __future__ import annotations

import io
import json
import shutil
from pathlib import Path

import pytest

from algorithms.geometry import point
from verify.claims.degenerate import FREEZE, degeneracy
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
    assert "breaks the intended reading too" in found.reasons and "no degenerate coincidence" in found.reasons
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
    assert degeneracy(clean, run_steps(clean), Violation("lemma-9", 87, "")) is None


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
