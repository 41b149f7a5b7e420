"""With --json, stdout holds only JSON objects, one a line, for every command that takes
--json (messages and notes go to stderr; a summary is a last object), so that `jq` reads it."""

from __future__ import annotations

import argparse
import io
import json
import shutil
from pathlib import Path

import pytest

from verify.cli.main import main
from verify.cli.parser import build_parser

ROOT = Path(__file__).resolve().parent.parent
FIG10 = ROOT / "counterexamples" / "theorem-1-8e985c382cef.json"


def run(*argv: str) -> tuple[int, str, str]:
    out, err = io.StringIO(), io.StringIO()
    code = main(list(argv), out, err)
    return code, out.getvalue(), err.getvalue()


def objects(out: str) -> list[dict]:
    """Every line of ``out`` parsed, each a JSON object."""
    assert out == "" or out.endswith("\n")
    parsed = [json.loads(line) for line in out.splitlines()]
    assert all(isinstance(o, dict) for o in parsed)
    return parsed


@pytest.fixture
def folder(tmp_path: Path) -> Path:
    copy = tmp_path / "counterexamples"
    shutil.copytree(ROOT / "counterexamples", copy)
    return copy


def commands_with_json() -> set[str]:
    parser = build_parser()
    [sub] = [a for a in parser._actions if isinstance(a, argparse._SubParsersAction)]
    return {name for name, p in sub.choices.items() if any("--json" in a.option_strings for a in p._actions)}


#: The commands below, each run with --json.
COVERED = {"list", "replay", "check", "all", "search"}


def test_every_command_with_json_is_covered():
    assert commands_with_json() == COVERED


def test_list():
    code, out, _ = run("list", "--json")
    assert code == 0 and all("claim" in o for o in objects(out))


def test_replay_files_and_folders(folder):
    code, out, _ = run("replay", "--json", str(FIG10))
    assert code == 0 and [o["file"] for o in objects(out)] == [str(FIG10)]
    code, out, _ = run("replay", "--json", str(folder))
    assert code == 0
    *files, last = objects(out)
    assert len(files) == len(list(folder.glob("*.json"))) and all("file" in o for o in files)
    assert last["summary"]["files"] == len(files) == last["summary"]["valid"]


def test_check_with_proof_files_and_their_recheck(folder, tmp_path):
    proofs = tmp_path / "proofs"
    code, out, err = run("check", "lemma-2", "--proof-dir", str(proofs), "--json", "--dir", str(folder))
    assert code == 0 and [o["verdict"] for o in objects(out)] == ["proved"]
    assert "queries written to" in err  # a note, on stderr
    code, out, err = run("check", "--recheck", str(proofs), "--json")
    assert code == 0 and out == "" and "re-checked" in err


def test_check_cut_short(folder):
    code, out, err = run("check", "lemma-4", "--budget", "1e-9", "--allow-clock", "--json", "--dir", str(folder))
    assert code == 0 and all(o["claim"].startswith("lemma-4") for o in objects(out))
    assert "cut short by the clock" in err


def test_search_that_applies_to_no_claim():
    code, out, err = run("search", "lemma-2", "--method", "random", "--json")
    assert code == 0 and out == "" and "no random search applies" in err


def test_search_of_a_robogram_of_yours(tmp_path):
    base = ["search", "generic/gathers", "--algorithm", "tests.robograms:stay", "--n", "3", "--k", "1", "1"]
    code, out, err = run(*base, "--method", "smt", "--dir", str(tmp_path), "--json")
    assert code == 0 and out == "" and "no smt search applies" in err
    code, out, _ = run(*base, "--method", "exhaustive", "--rigid", "--dir", str(tmp_path), "--json")
    assert code == 0 and [o["claim"] for o in objects(out)] == ["generic/gathers"]


def test_search(folder):
    code, out, _ = run("search", "lemma-3", "--method", "random", "--budget", "1", "--json", "--dir", str(folder))
    assert code in (0, 4)  # 4: a busy machine's clock stopped it before its first execution
    assert all(o["claim"] == "lemma-3" for o in objects(out))


def test_all(folder):
    code, out, _ = run("all", "--dir", str(folder), "--budget", "1e-9", "--allow-clock", "--json")
    assert code == 0
    *found, last = objects(out)
    replays = [o for o in found if "file" in o]
    assert len(replays) == len(list(folder.glob("*.json"))) and all(o["valid"] for o in replays)
    assert all("claim" in o for o in found[len(replays) :])
    summary = last["summary"]
    assert summary["replays"]["valid"] == len(replays) and summary["report"] is None
    assert sum(summary["verdicts"].values()) == len(found) - len(replays)
    assert "cut short" in summary["cut_short"]


def test_all_with_a_report(folder, tmp_path):
    report = tmp_path / "report"
    report.mkdir()
    code, out, err = run(
        "all", "--dir", str(folder), "--report", str(report), "--budget", "1e-9", "--allow-clock", "--json"
    )
    assert code == 0 and "Checking" in err and "Wrote" in err  # notes, on stderr
    assert objects(out)[-1]["summary"]["report"] == str(report / "paper_checks.md")
