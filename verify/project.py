"""The user's project folder: where findings are read from and results written to.

Found as pytest finds its root: the current folder, or the nearest parent that holds the
toolkit's results (``paper_checks.json``) or a ``counterexamples/`` folder; failing that,
the current folder itself. Never the installed package's location, so an installed tool
reads and writes where its user works.
"""

from __future__ import annotations

import os
import shutil
import tempfile
from pathlib import Path

from verify.errors import FileWriteError

__all__ = [
    "bundled",
    "counterexamples_dir",
    "findings_to_read",
    "make_folder",
    "project_root",
    "relative",
    "reproduction_dir",
    "seed_counterexamples",
]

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
    """Where ``verify reproduce`` keeps the paper's Section 7 reproduced."""
    return project_root() / "reproduction"


def bundled(name: str) -> Path | None:
    """What comes with an installed toolkit (``verify/bundled/NAME``: the committed findings,
    the paper's reproduced sweep), or None when there is no such copy (a checkout)."""
    path = Path(__file__).parent / "bundled" / name
    return path if path.exists() else None


def findings_to_read(folder: Path) -> Path:
    """Where to read committed findings for ``folder``: the folder itself, or, while the
    project's own ``counterexamples/`` does not exist yet, the findings that come with the
    toolkit (new findings are still saved in ``folder``)."""
    if not folder.exists() and folder.resolve() == counterexamples_dir().resolve():
        return bundled("counterexamples") or folder
    return folder


def _umask() -> int:
    """The process's umask (read by setting it, and set back at once)."""
    mask = os.umask(0o022)
    os.umask(mask)
    return mask


def make_folder(parent: Path | None, prefix: str) -> Path:
    """A new folder of a unique name (``tempfile.mkdtemp``), with the permissions ``mkdir``
    gives (the umask's), not mkdtemp's private 0700: the folder is the user's."""
    folder = Path(tempfile.mkdtemp(prefix=prefix, dir=parent))
    os.chmod(folder, 0o777 & ~_umask())
    return folder


def seed_counterexamples() -> int:
    """Start the project's ``counterexamples/`` from the findings that come with the toolkit,
    when it has none; returns the number of files copied (0 when there was nothing to do)."""
    target = counterexamples_dir()
    source = bundled("counterexamples")
    if target.exists() or source is None:
        return 0
    # copied into a temporary folder beside it, then renamed into place: an interrupted copy
    # leaves no half-filled folder, and of two runs starting at once one seeds it
    try:
        staging = make_folder(target.parent, ".counterexamples.")
    except OSError as e:
        raise FileWriteError(target, e) from None
    files = sorted(p for p in source.glob("*.json") if not p.name.startswith("."))
    try:
        for f in files:
            shutil.copyfile(f, staging / f.name)
        os.rename(staging, target)
    except OSError as e:
        shutil.rmtree(staging, ignore_errors=True)
        if not target.is_dir():
            raise FileWriteError(target, e) from None
        return 0
    return len(files)


def relative(path: str | Path) -> str:
    """``path`` relative to the project folder when it lies inside it (as printed commands use it)."""
    p = Path(path).resolve()
    try:
        return str(p.relative_to(project_root()))
    except ValueError:
        return str(p)
