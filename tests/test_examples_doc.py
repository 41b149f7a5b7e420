"""Every command of the pages that walk a new user to a verdict (docs/examples.md, the gallery
of textbook results; docs/your-algorithm.md; docs/your-claims.md) runs and prints what the
page says, in a fresh project folder per page holding a copy of examples/ and
counterexamples/ and the files the page itself writes (a ```python NAME block)."""

from __future__ import annotations

import glob
import re
import shlex
import shutil
import subprocess
import sys
from pathlib import Path

import pytest

ROOT = Path(__file__).resolve().parent.parent
PAGE = ROOT / "docs" / "examples.md"
PAGES = ("examples.md", "your-algorithm.md", "your-claims.md")


def _sessions(page: str = "examples.md") -> list[tuple[str, list[str]]]:
    """(command, the lines the page shows under it) for every ``$ verify`` line."""
    out: list[tuple[str, list[str]]] = []
    for block in re.findall(r"```console\n(.*?)```", (ROOT / "docs" / page).read_text(), flags=re.S):
        for line in block.splitlines():
            if line.startswith("$ "):
                out.append((line[2:], []))
            elif out:
                out[-1][1].append(line)
    return out


def _matches(expected: str, actual: str) -> bool:
    """A shown line matches exactly (spaces collapsed), where each ``...`` stands for any text."""
    e, a = " ".join(expected.split()), " ".join(actual.split())
    pattern = ".*".join(re.escape(part.strip()) + r"\s*" * bool(part.strip()) for part in e.split("..."))
    return re.fullmatch(pattern.replace(r"\s*.*", ".*"), a) is not None


def test_the_page_shows_four_results_each_with_its_verdict():
    sessions = _sessions()
    checks = [c for c, _ in sessions if c.startswith("verify check")]
    assert len(checks) >= 6
    verdicts = [shown[0].split()[2] for c, shown in sessions if c.startswith("verify check")]
    assert verdicts.count("refuted") >= 3 and verdicts.count("not-refuted") >= 3


def _files(page: str) -> dict[str, str]:
    """The files a page has the reader write: ```python NAME blocks."""
    text = (ROOT / "docs" / page).read_text()
    return dict(re.findall(r"```python ([\w./-]+\.py)\n(.*?)```", text, flags=re.S))


_FOLDERS: dict[str, Path] = {}


@pytest.fixture
def project(tmp_path_factory: pytest.TempPathFactory, request: pytest.FixtureRequest) -> Path:
    """One folder per page, shared by its commands in page order (a command may read what an
    earlier one wrote)."""
    page = request.node.callspec.params["page"]
    if page not in _FOLDERS:
        folder = tmp_path_factory.mktemp(page.replace(".", "-"))
        shutil.copytree(ROOT / "examples", folder / "examples")
        shutil.copytree(ROOT / "counterexamples", folder / "counterexamples")
        for name, text in _files(page).items():
            (folder / name).write_text(text)
        _FOLDERS[page] = folder
    return _FOLDERS[page]


def test_the_walkthroughs_start_from_a_file_of_the_reader_and_end_at_verdicts():
    assert "mine.py" in _files("your-algorithm.md") and "my_claims.py" in _files("your-claims.md")
    for page in PAGES[1:]:
        commands = [c for c, _ in _sessions(page)]
        assert any(c.startswith("verify check") for c in commands), page
        assert all(c.startswith("verify ") for c in commands)


# a page's commands share one folder and run in page order: one worker runs them all
@pytest.mark.xdist_group("doc-pages")
@pytest.mark.parametrize(("page", "index"), [(page, i) for page in PAGES for i in range(len(_sessions(page)))])
def test_each_command_prints_what_the_page_shows(project: Path, page: str, index: int):
    command, shown = _sessions(page)[index]
    words = shlex.split(command)  # as a shell splits it: quoted arguments stay whole
    assert words[0] == "verify"
    args: list[str] = []
    for w in words[1:]:  # a file pattern, as a shell would expand it
        args += sorted(glob.glob(w, root_dir=project)) or [w] if "*" in w else [w]
    done = subprocess.run(
        [sys.executable, "-m", "verify", *args],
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
