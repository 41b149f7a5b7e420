"""verify export: one row per robot per state, exact values that read back through the number parser."""

from __future__ import annotations

import csv
import io
from pathlib import Path

from algorithms.field import parse_number
from verify.claims.replay import replay_file
from verify.cli.main import main
from verify.model.trace_reader import read_trace

ROOT = Path(__file__).resolve().parent.parent
CX = ROOT / "counterexamples"


def _run(*argv: str) -> tuple[int, str, str]:
    out, err = io.StringIO(), io.StringIO()
    code = main(list(argv), out, err)
    return code, out.getvalue(), err.getvalue()


def test_every_robot_of_every_state_round_trips_exactly(tmp_path):
    files = sorted(CX.glob("theorem-1-*.json")) + sorted(CX.glob("theorem-2-*.json"))[:1]  # rounds and ASYNC events
    out = tmp_path / "out.csv"
    code, text, _ = _run("export", *map(str, files), "--csv", str(out))
    assert code == 0 and "Wrote" in text
    rows = list(csv.DictReader(out.open()))
    assert list(rows[0]) == ["file", "step", "robot", "x", "y", "x_float", "y_float"]
    expected = 0
    for f in files:
        result = replay_file(f)
        states = (read_trace(f).initial, *result.states)
        mine = [r for r in rows if r["file"] == str(f)]
        assert len(mine) == len(states) * len(states[0])  # one row per robot per state
        expected += len(mine)
        for r in mine:
            p = states[int(r["step"])][int(r["robot"])]
            assert parse_number(r["x"]) == p.x and parse_number(r["y"]) == p.y
            assert float(r["x_float"]) == float(p.x) and float(r["y_float"]) == float(p.y)
    assert len(rows) == expected


def test_an_existing_file_is_kept_unless_forced(tmp_path):
    out = tmp_path / "mine.csv"
    out.write_text("my data\n")
    fig10 = str(CX / "theorem-1-8e985c382cef.json")
    code, _, err = _run("export", fig10, "--csv", str(out))
    assert code == 2 and "exists; pass --force" in err and out.read_text() == "my data\n"
    assert _run("export", fig10, "--csv", str(out), "--force")[0] == 0
    assert out.read_text().startswith("file,step,robot")


def test_bad_inputs_get_one_line_and_exit_2(tmp_path):
    code, _, err = _run("export", str(ROOT / "README.md"), "--csv", str(tmp_path / "x.csv"))
    assert code == 2 and err.count("\n") == 1 and not (tmp_path / "x.csv").exists()
    code, _, err = _run("export", str(CX / "theorem-1-8e985c382cef.json"), "--csv", str(tmp_path / "no" / "x.csv"))
    assert code == 2 and "no such folder" in err
