"""The user's project folder: where findings are read from and results written to.

Found as pytest finds its root: the current folder, or the nearest parent that holds the
toolkit's results (``paper_checks.json``) or a ``counterexamples/`` folder; failing that,
the current folder itself. Never the installed package's location, so an installed tool
reads and writes where its user works.
"""

from __future__ import annotations

from pathlib import Path

__all__ = ["counterexamples_dir", "project_root", "relative", "reproduction_dir"]

#: A folder holding one of these is a project folder.
MARKERS = ("paper_checks.json", "counterexamples")


def project_root(start: Path | None = None) -> Path:
    """The project folder for ``start`` (default: the current folder)."""
    here = (start or Path.cwd()).resolve()
    for folder in (here, *here.parents):
        if any((folder / m).exists() for m in MARKERS):
            return folder
    return here


def counterexamples_dir() -> Path:
    """The committed findings of the project: ``counterexamples/`` in the project folder."""
    return project_root() / "counterexamples"


def reproduction_dir() -> Path:
    """Where ``verify reproduce`` keeps the paper's Section 6 reproduced."""
    return project_root() / "reproduction"


def relative(path: str | Path) -> str:
    """``path`` relative to the project folder when it lies inside it (as printed commands use it)."""
    p = Path(path).resolve()
    try:
        return str(p.relative_to(project_root()))
    except ValueError:
        return str(p)
