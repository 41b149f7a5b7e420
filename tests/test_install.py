"""Installed like any Python tool: a non-editable wheel in a fresh environment, run from an
empty folder, reads what comes with it and writes only where the user works."""

from __future__ import annotations

import json
import os
import re
import subprocess
import sys
import sysconfig
from pathlib import Path

import pytest

ROOT = Path(__file__).resolve().parent.parent


def _files(folder: Path) -> set[str]:
    return {str(p.relative_to(folder)) for p in folder.rglob("*") if "__pycache__" not in p.parts}


@pytest.fixture(scope="module")
def installed(tmp_path_factory):
    """A fresh venv holding the wheel built from this checkout; its other dependencies are
    this environment's (a path entry, so no editable hook of this environment is active)."""
    base = tmp_path_factory.mktemp("install")
    wheels = base / "wheels"
    build = subprocess.run(
        [sys.executable, "-m", "pip", "wheel", "-q", "--no-deps", "-w", str(wheels), str(ROOT)],
        capture_output=True,
        text=True,
        timeout=600,
    )
    if build.returncode != 0:
        pytest.skip(f"cannot build a wheel here: {build.stderr[-300:]}")
    venv = base / "venv"
    subprocess.run([sys.executable, "-m", "venv", str(venv)], check=True, timeout=300)
    python = venv / "bin" / "python"
    site = Path(
        subprocess.run(
            [str(python), "-c", "import sysconfig; print(sysconfig.get_paths()['purelib'])"],
            capture_output=True,
            text=True,
            check=True,
        ).stdout.strip()
    )
    (site / "deps-of-the-test-run.pth").write_text(sysconfig.get_paths()["purelib"] + "\n")
    [wheel] = wheels.glob("*.whl")
    subprocess.run([str(python), "-m", "pip", "install", "-q", "--no-deps", str(wheel)], check=True, timeout=300)
    return venv, site


def _run(venv: Path, cwd: Path, *args: str, timeout: int = 300) -> subprocess.CompletedProcess[str]:
    env = {k: v for k, v in os.environ.items() if k not in ("PYTHONPATH", "VIRTUAL_ENV")}
    return subprocess.run(
        [str(venv / "bin" / "verify"), *args], cwd=cwd, capture_output=True, text=True, timeout=timeout, env=env
    )


def test_the_installed_tool_is_the_wheel_not_this_checkout(installed, tmp_path):
    venv, site = installed
    where = subprocess.run(
        [str(venv / "bin" / "python"), "-c", "import verify; print(verify.__file__)"],
        cwd=tmp_path,
        capture_output=True,
        text=True,
        check=True,
    ).stdout
    assert where.startswith(str(site)) and str(ROOT) not in where
    assert (site / "verify" / "bundled" / "counterexamples").is_dir() and (site / "verify" / "py.typed").exists()


def test_from_an_empty_folder_checks_read_the_findings_that_come_with_it(installed, tmp_path):
    venv, site = installed
    before = _files(site)
    p = _run(venv, tmp_path, "check", "lemma-3", "lemma-2")
    assert p.returncode == 0, p.stderr
    assert "refuted" in p.stdout and "proved" in p.stdout
    p = _run(venv, tmp_path, "replay", str(site / "verify" / "bundled" / "counterexamples"))
    [(valid, total)] = re.findall(r"Summary: (\d+)/(\d+) valid", p.stdout)
    assert p.returncode == 0 and valid == total == str(len(list((ROOT / "counterexamples").glob("*.json"))))
    assert _files(tmp_path) == set() and _files(site) == before  # nothing written


@pytest.mark.slow
def test_verify_all_from_an_empty_folder_gives_the_checkout_totals(installed, tmp_path):
    venv, site = installed
    before = _files(site)
    p = _run(venv, tmp_path, "all", timeout=1800)
    assert p.returncode == 0, p.stderr[-2000:]
    assert "Started" in p.stdout and (tmp_path / "paper_checks.md").exists()
    stated = [r for r in json.loads((tmp_path / "paper_checks.json").read_text())["results"] if r["model"] == "stated"]
    mine = [r for r in json.loads((ROOT / "paper_checks.json").read_text())["results"] if r["model"] == "stated"]
    assert [(r["claim"], r["variant"], r["verdict"]) for r in stated] == [
        (r["claim"], r["variant"], r["verdict"]) for r in mine
    ]
    assert _files(site) == before
    # the evidence commands it prints work there
    for r in stated:
        if r["command"].startswith("verify replay "):
            q = _run(venv, tmp_path, *r["command"].split()[1:])
            assert q.returncode == 0, (r["command"], q.stderr)
