"""Command-line conventions: --version, did-you-mean, the subcommand's usage on a bad option,
replay of a folder, a closed pipe, colour only on a terminal (golden outputs in tests/golden/)."""

from __future__ import annotations

import io
import os
import re
import subprocess
import sys
from pathlib import Path

import pytest

import verify
from algorithms.field import KERNEL, KERNEL_REASON
from verify.claims.verdict import CheckResult, Verdict
from verify.cli.checking import result_line
from verify.cli.main import main
from verify.cli.progress import colour_on

ROOT = Path(__file__).resolve().parent.parent
GOLDEN = ROOT / "tests" / "golden"


def run(*argv):
    out, err = io.StringIO(), io.StringIO()
    code = main(list(argv), out, err)
    return code, out.getvalue(), err.getvalue()


def golden(name: str, text: str) -> None:
    assert text == (GOLDEN / name).read_text()


def test_version():
    code, out, _ = run("--version")
    kernel = {"c": "compiled", "python": f"pure Python: {KERNEL_REASON}"}[KERNEL]  # and why not the compiled one
    assert code == 0 and out == f"verify {verify.__version__} (Q(sqrt3) kernel: {kernel})\n"
    assert verify.__version__[0].isdigit()


def test_a_misspelled_command_gets_a_suggestion():
    code, out, err = run("chek", "lemma-2")
    assert code == 2 and out == ""
    golden("verify_chek.txt", err)


def test_a_misspelled_claim_gets_a_suggestion_and_ids_are_case_insensitive():
    code, out, err = run("check", "lema-2")
    assert code == 2 and out == ""
    golden("verify_check_lema-2.txt", err)
    code, out, _ = run("check", "LEMMA-2")
    assert code == 0 and out.startswith("lemma-2 ") and "proved" in out


def test_a_misspelled_reading_gets_a_suggestion():
    code, _, err = run("check", "lemma-3", "--model", "Own-Point")
    assert code == 2 and "did you mean 'own-point'?" in err


def test_a_bad_option_prints_the_usage_of_its_subcommand():
    code, _, err = run("check", "lemma-2", "--bogus")
    assert code == 2 and err.startswith("usage: verify check ") and "unrecognized arguments: --bogus" in err


def test_replay_of_a_folder_replays_every_trace_with_a_summary(monkeypatch):
    monkeypatch.chdir(ROOT)
    code, out, _ = run("replay", "counterexamples/")
    assert code == 0
    golden("verify_replay_folder.txt", out)


def test_every_subcommand_has_a_description():
    parser_help = run("--help")[1]
    listing = parser_help.split("COMMAND\n", 1)[1].split("\n\n")[0]
    commands = re.findall(r"^    (\S+)", listing, flags=re.M)
    assert len(commands) >= 10
    for name in commands:
        code, out, _ = run(name, "--help")
        usage, _, rest = out.partition("\n\n")
        assert code == 0 and rest.strip() and not rest.startswith("positional") and not rest.startswith("options")


def test_a_closed_pipe_ends_quietly():
    p = subprocess.run(
        f"{sys.executable} -m verify list --json | head -1 && "
        f"{sys.executable} -m verify replay counterexamples/*.json | head -1",
        shell=True,
        cwd=ROOT,
        capture_output=True,
        text=True,
        timeout=120,
    )
    assert p.returncode == 0 and p.stdout.count("\n") == 2
    assert "Error" not in p.stderr and "internal error" not in p.stderr and "Traceback" not in p.stderr


def test_colour_only_on_a_terminal_and_never_with_no_color(monkeypatch):
    r = CheckResult("lemma-3", None, Verdict.REFUTED, "m", "e", "c")
    assert "\033[" not in result_line(r) and "\033[31mrefuted\033[0m" in result_line(r, colour=True)
    assert len(result_line(r, colour=True)) - len(result_line(r)) == len("\033[31m\033[0m")  # columns kept

    class Tty(io.StringIO):
        def isatty(self):
            return True

    monkeypatch.delenv("NO_COLOR", raising=False)
    monkeypatch.setenv("TERM", "xterm")
    assert colour_on(Tty()) and not colour_on(io.StringIO())
    monkeypatch.setenv("NO_COLOR", "1")
    assert not colour_on(Tty())


@pytest.mark.parametrize("old,new", [("--time-budget", "--budget")])
def test_the_former_option_names_still_work(old, new):
    from verify.cli.parser import build_parser

    value = "5" if "budget" in old else "tcp://127.0.0.1:1"
    parser = build_parser()
    a = parser.parse_args(["search", "lemma-3", old, value])
    b = parser.parse_args(["search", "lemma-3", new, value])
    assert vars(a) == vars(b)
    assert old not in run("search", "--help")[1]  # documented under its one name only


def test_the_hypothesis_database_is_never_written_where_the_user_stands(tmp_path):
    env = {**os.environ, "PYTHONPATH": str(ROOT)}
    p = subprocess.run(
        [sys.executable, "-m", "verify", "search", "lemma-5/strict", "--method", "hypothesis", "--budget", "2"]
        + ["--dir", "f"],
        cwd=tmp_path,
        capture_output=True,
        text=True,
        timeout=120,
        env=env,
    )
    assert p.returncode in (0, 4), p.stderr  # 4: the two seconds ran out before the first execution
    assert not (tmp_path / ".hypothesis").exists()
