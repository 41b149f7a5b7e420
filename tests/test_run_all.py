"""verify all loses nothing: finished claims are kept through SIGINT and SIGTERM, --resume
finishes the same report, an unwritable folder fails before any work, one run per folder."""

from __future__ import annotations

import io
import os
import re
import shutil
import signal
import subprocess
import sys
import time
from pathlib import Path

import pytest

from verify.claims.registry import CLAIMS
from verify.claims.verdict import CheckResult, Verdict
from verify.cli import checking
from verify.cli.main import main
from verify.cli.resumable import PARTIAL, locked

ROOT = Path(__file__).resolve().parent.parent
FIG10 = ROOT / "counterexamples" / "theorem-1-8e985c382cef.json"


@pytest.fixture
def project(tmp_path):
    """A project folder with one finding, and where the report goes."""
    (tmp_path / "counterexamples").mkdir()
    shutil.copy(FIG10, tmp_path / "counterexamples")
    (tmp_path / "report").mkdir()
    return tmp_path


def _fake_checks(monkeypatch, interrupt_at=None, sig=signal.SIGINT):
    """Fast stand-ins for the checks; the call numbered ``interrupt_at`` sends ``sig`` to this process."""
    calls = {"n": 0}

    def tick():
        calls["n"] += 1
        if calls["n"] == interrupt_at:
            os.kill(os.getpid(), sig)
            time.sleep(1)  # the handler interrupts the sleep

    def fake_check(claim, budget, seed, folder, algorithm=None, model=None, bounds=None):
        tick()
        variants = claim.variants or (None,)
        return [CheckResult(claim.id, v, Verdict.NOT_REFUTED, "fake", f"seed {seed}", "cmd") for v in variants]

    def fake_under(claim, variant, reading, budget, seed, folder):
        tick()
        return CheckResult(claim.id, variant, Verdict.UNKNOWN, "fake", reading, "cmd", model=reading)

    monkeypatch.setattr(checking, "check_claim", fake_check)
    monkeypatch.setattr(checking, "check_under", fake_under)
    return calls


def _all(project, *extra):
    out, err = io.StringIO(), io.StringIO()
    argv = ["all", "--dir", str(project / "counterexamples"), "--report", str(project / "report"), *extra]
    return main(argv, out, err), out.getvalue(), err.getvalue()


def test_interrupted_runs_resume_to_the_report_of_an_uninterrupted_run(project, monkeypatch):
    _fake_checks(monkeypatch)
    assert _all(project)[0] == 0
    expected = (project / "report" / "paper_checks.md").read_text()
    (project / "report" / "paper_checks.md").unlink()
    # five interrupts at different moments, SIGINT and SIGTERM, each resumed
    moments = [(3, signal.SIGINT), (1, signal.SIGTERM), (17, signal.SIGINT), (40, signal.SIGTERM), (2, signal.SIGINT)]
    finished = []
    for i, (at, sig) in enumerate(moments):
        _fake_checks(monkeypatch, interrupt_at=at, sig=sig)
        code, _, err = _all(project, *(["--resume"] if i else []))
        assert code == 130 and "interrupted" in err and "--resume" in err
        assert (project / "report" / PARTIAL).exists() and not (project / "report" / "paper_checks.md").exists()
        [(kept, total)] = re.findall(r"(\d+) of (\d+) claims finished", err)
        assert int(total) == len(CLAIMS)
        finished.append(int(kept))
    assert finished == sorted(finished) and finished[-1] < len(CLAIMS)  # each run keeps what the last kept
    _fake_checks(monkeypatch)
    code, out, _ = _all(project, "--resume")
    assert code == 0 and "Wrote" in out
    assert (project / "report" / "paper_checks.md").read_text() == expected
    assert not (project / "report" / PARTIAL).exists()
    with locked(project / "report"):  # the run let go of its lock
        pass


def test_resume_refuses_a_results_file_of_other_options(project, monkeypatch):
    _fake_checks(monkeypatch, interrupt_at=5)
    assert _all(project)[0] == 130
    _fake_checks(monkeypatch)
    code, _, err = _all(project, "--resume", "--seed", "3")
    assert code == 2 and "other options" in err


def test_an_unwritable_report_folder_fails_before_any_check(project, monkeypatch):
    calls = _fake_checks(monkeypatch)
    out, err = io.StringIO(), io.StringIO()
    code = main(["all", "--dir", str(project / "counterexamples"), "--report", "/proc/self"], out, err)
    assert code == 2 and calls["n"] == 0 and out.getvalue() == ""
    assert err.getvalue().count("\n") == 1 and "cannot write to /proc/self" in err.getvalue()


def test_a_second_run_in_the_same_folder_is_refused(project, monkeypatch):
    calls = _fake_checks(monkeypatch)
    with locked(project / "report"):
        code, _, err = _all(project)
    assert code == 2 and "another verify all is running" in err and calls["n"] == 0


@pytest.mark.slow
def test_sigint_to_the_real_run_at_five_moments(tmp_path):
    """End to end: the real checks, interrupted from outside, resumed, the same report."""
    shutil.copytree(ROOT / "counterexamples", tmp_path / "counterexamples")
    cmd = [sys.executable, "-m", "verify", "all"]  # the default budget: every search bounded by its work
    for i, after in enumerate([8, 4, 12, 6, 20]):  # seconds into each run: replay, a search, z3, ...
        resume = ["--resume"] if i else []
        p = subprocess.Popen(cmd + resume, cwd=tmp_path, stdout=subprocess.PIPE, stderr=subprocess.PIPE)
        time.sleep(after)
        p.send_signal(signal.SIGINT)
        _, err = p.communicate(timeout=30)
        assert p.returncode == 130, err
    done = subprocess.run(cmd + ["--resume"], cwd=tmp_path, capture_output=True, text=True, timeout=600)
    assert done.returncode == 0, done.stderr
    interrupted = (tmp_path / "paper_checks.md").read_text()
    (tmp_path / "paper_checks.md").unlink()
    again = subprocess.run(cmd, cwd=tmp_path, capture_output=True, text=True, timeout=600)
    assert again.returncode == 0 and (tmp_path / "paper_checks.md").read_text() == interrupted


@pytest.mark.slow
def test_a_busy_machine_gives_the_same_report_as_an_idle_one(tmp_path):
    """Every search is bounded by its work, never by the clock: with the other core kept
    busy the report is byte for byte the idle run's, and the committed one."""
    cmd = [sys.executable, "-m", "verify", "all", "-q"]
    reports = []
    for name, busy in (("idle", False), ("busy", True)):
        folder = tmp_path / name  # a project folder as the checkout is: findings and the reproduced sweep
        shutil.copytree(ROOT / "counterexamples", folder / "counterexamples")
        shutil.copytree(ROOT / "reproduction", folder / "reproduction")
        hog = subprocess.Popen([sys.executable, "-c", "while True: pass"]) if busy else None
        try:
            done = subprocess.run(cmd, cwd=folder, capture_output=True, text=True, timeout=1800)
        finally:
            if hog is not None:
                hog.kill()
                hog.wait()
        assert done.returncode == 0, done.stderr
        reports.append(((folder / "paper_checks.md").read_text(), (folder / "paper_checks.json").read_text()))
    assert reports[0] == reports[1]
    assert reports[0][0] == (ROOT / "paper_checks.md").read_text()
    assert reports[0][1] == (ROOT / "paper_checks.json").read_text()
