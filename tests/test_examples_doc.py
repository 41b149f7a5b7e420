"""Every command of docs/examples.md runs and prints what the page says (the gallery of
textbook results), in a fresh project folder holding a copy of examples/."""

from __future__ import annotations

import re
import shutil
import subprocess
import sys
from pathlib import Path

import pytest

ROOT = Path(__file__).resolve().parent.parent
PAGE = ROOT / "docs" / "examples.md"


def _sessions() -> list[tuple[str, list[str]]]:
    """(command, the lines the page shows under it) for every ``$ verify`` line."""
    out: list[tuple[str, list[str]]] = []
    for block in re.findall(r"```console\n(.*?)```", PAGE.read_text(), flags=re.S):
        for line in block.splitlines():
            if line.startswith("$ "):
                out.append((line[2:], []))
            elif out:
                out[-1][1].append(line)
    return out


def _matches(expected: str, actual: str) -> bool:
    """A shown line matches exactly (spaces collapsed), or up to its ``...``."""
    e, a = " ".join(expected.split()), " ".join(actual.split())
    return a.startswith(e[:-3].rstrip()) if e.endswith("...") else a == e


def test_the_page_shows_four_results_each_with_its_verdict():
    sessions = _sessions()
    checks = [c for c, _ in sessions if c.startswith("verify check")]
    assert len(checks) >= 6
    verdicts = [shown[0].split()[2] for c, shown in sessions if c.startswith("verify check")]
    assert verdicts.count("refuted") >= 3 and verdicts.count("not-refuted") >= 3


@pytest.fixture(scope="module")
def project(tmp_path_factory: pytest.TempPathFactory) -> Path:
    folder = tmp_path_factory.mktemp("gallery")
    shutil.copytree(ROOT / "examples", folder / "examples")
    return folder


@pytest.mark.parametrize("index", range(len(_sessions())))
def test_each_command_prints_what_the_page_shows(project: Path, index: int):
    command, shown = _sessions()[index]
    words = command.split()
    assert words[0] == "verify"
    done = subprocess.run(
        [sys.executable, "-m", "verify", *words[1:]],
        cwd=project,
        capture_output=True,
        text=True,
        timeout=120,
    )
    assert done.returncode == 0, done.stderr
    lines = done.stdout.splitlines()
    assert len(lines) >= len(shown), done.stdout
    for expected, actual in zip(shown, lines, strict=False):
        assert _matches(expected, actual), f"{command}\nshown:   {expected}\nprinted: {actual}"
