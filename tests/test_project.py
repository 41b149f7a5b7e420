"""The project folder follows the user, and an installed toolkit's findings start it."""

from __future__ import annotations

import io
import json
import os
import shutil
from pathlib import Path

from verify import project
from verify.claims.registry import claims_named
from verify.cli.main import main
from verify.model.trace_reader import read_trace
from verify.verdicts.evidence import confirm

ROOT = Path(__file__).resolve().parent.parent
FIG10 = ROOT / "counterexamples" / "theorem-1-8e985c382cef.json"
LEMMA3 = ROOT / "counterexamples" / "lemma-3-19f39a5f1000.json"


def test_the_project_root_is_found_like_pytest_finds_its_root(tmp_path, monkeypatch):
    (tmp_path / "paper_checks.json").write_text("{}")
    deep = tmp_path / "a" / "b"
    deep.mkdir(parents=True)
    monkeypatch.chdir(deep)
    assert project.project_root() == tmp_path.resolve()
    assert project.counterexamples_dir() == tmp_path.resolve() / "counterexamples"
    lone = tmp_path.parent / (tmp_path.name + "-lone")
    lone.mkdir()
    monkeypatch.chdir(lone)
    assert project.project_root() == lone.resolve()  # nothing above: the folder itself


def _bundle(tmp_path, monkeypatch) -> Path:
    bundle = tmp_path / "bundled" / "counterexamples"
    bundle.mkdir(parents=True)
    shutil.copy(LEMMA3, bundle)
    monkeypatch.setattr(project, "bundled", lambda name: bundle if name == "counterexamples" else None)
    work = tmp_path / "work"
    work.mkdir()
    monkeypatch.chdir(work)
    return work


def test_an_empty_folder_reads_the_bundled_findings_and_writes_nothing(tmp_path, monkeypatch):
    work = _bundle(tmp_path, monkeypatch)
    out = io.StringIO()
    assert main(["check", "lemma-3", "--json"], out, io.StringIO()) == 0
    r = json.loads(out.getvalue())
    assert r["verdict"] == "refuted" and "bundled" in r["counterexample"] and r["command"].startswith("verify replay /")
    assert list(work.iterdir()) == []


def test_the_first_saved_finding_does_not_hide_the_bundled_ones(tmp_path, monkeypatch):
    work = _bundle(tmp_path, monkeypatch)
    [theorem1] = claims_named("theorem-1")
    trace = read_trace(FIG10)
    r = confirm(theorem1, "pseudocode", trace, project.counterexamples_dir(), True, "m", {}, "cmd")
    assert r.verdict.value == "refuted"
    names = sorted(p.name for p in (work / "counterexamples").iterdir())
    assert LEMMA3.name in names and len(names) == 2  # seeded first, then the new finding
    assert project.seed_counterexamples() == 0  # seeded once


def test_seeding_copies_every_bundled_finding_once(tmp_path, monkeypatch):
    work = _bundle(tmp_path, monkeypatch)
    assert project.seed_counterexamples() == 1
    assert [p.name for p in (work / "counterexamples").iterdir()] == [LEMMA3.name]
    assert not [p for p in work.iterdir() if p.name.startswith(".counterexamples.")]  # no staging left


def test_another_distribution_with_our_import_names_is_named(monkeypatch, tmp_path):
    from verify.installation import name_clashes

    ours = {"verify": ["defected-view-verify"], "algorithms": ["defected_view_verify"], "numpy": ["numpy"]}
    assert name_clashes(lambda: ours) == []
    clash = {"verify": ["defected-view-verify", "verify"], "algorithms": ["defected-view-verify"]}
    [line] = name_clashes(lambda: clash)
    assert "'verify' is also provided by verify" in line and "own virtual environment" in line
    assert name_clashes() == []  # this checkout's environment has no clash
    # verify all says so in one line before it works
    import io

    from verify.cli import checking
    from verify.cli.main import main
    from verify.errors import UsageError

    def stop(*_, **__):
        raise UsageError("stopped here")

    monkeypatch.setattr(checking, "name_clashes", lambda: [line])
    monkeypatch.setattr(checking, "replay_summary", stop)
    out, err = io.StringIO(), io.StringIO()
    assert main(["all", "--dir", str(LEMMA3.parent), "--report", str(tmp_path)], out, err) == 2
    assert err.getvalue().splitlines()[0] == f"verify: warning: {line}"


def test_the_seeded_folder_follows_the_umask(tmp_path, monkeypatch):
    work = _bundle(tmp_path, monkeypatch)
    old = os.umask(0o027)
    try:
        assert project.seed_counterexamples() == 1
    finally:
        os.umask(old)
    assert (work / "counterexamples").stat().st_mode & 0o777 == 0o750  # not mkdtemp's 0700
