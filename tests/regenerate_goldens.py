"""Rewrite the golden outputs that depend on the committed findings (run from the checkout).

    python tests/regenerate_goldens.py

Run it after adding or removing a file under counterexamples/, then read the diff.
"""

from __future__ import annotations

import io
import os
import shutil
import tempfile
from pathlib import Path

from verify.cli.main import main

ROOT = Path(__file__).resolve().parent.parent
GOLDEN = ROOT / "tests" / "golden"


def _run(*argv: str) -> str:
    out, err = io.StringIO(), io.StringIO()
    main(list(argv), out, err)
    return out.getvalue()


def regenerate() -> None:
    os.chdir(ROOT)
    (GOLDEN / "verify_replay_folder.txt").write_text(_run("replay", "counterexamples/"))
    (GOLDEN / "verify_check.txt").write_text(_run("check", "lemma-2", "lemma-3", "theorem-1", "lemma-4/scalene"))
    with tempfile.TemporaryDirectory() as tmp:
        folder = Path(tmp) / "counterexamples"
        shutil.copytree(ROOT / "counterexamples", folder)
        out = _run("all", "--dir", str(folder), "--budget", "0.1", "--allow-clock")
        summary = out[: out.index("Checking ")].replace(str(folder), "counterexamples")
    (GOLDEN / "verify_all.txt").write_text(summary)


if __name__ == "__main__":
    regenerate()
