"""Proof artefacts anyone can re-check: each query of a proof as an SMT-LIB 2 file, and a manifest.

``verify check CLAIM --proof-dir DIR`` writes, for a claim proved by a case split,
``DIR/<claim>/query-NNN.smt2`` (each with the case it covers in its leading comments and
``; expected: unsat``) and ``DIR/<claim>/manifest.json`` (the claim, the statement, what the
split covers, every file with its SHA-256 and each solver's answer). ``verify check
--recheck DIR`` gives every file to every solver again and compares with the manifest; any
SMT solver can be run on the files by hand as well (``z3 query-001.smt2``).
"""

from __future__ import annotations

import hashlib
import json
from collections.abc import Callable, Sequence
from dataclasses import dataclass
from pathlib import Path
from typing import BinaryIO

from verify.errors import UsageError
from verify.files import write_atomic, write_json_atomic
from verify.proofs.solvers import SOLVERS, Decision, decide

__all__ = ["Recheck", "recheck", "write_proof"]

MANIFEST = "manifest.json"
FORMAT = "defected-view-proof"


def _sha(text: str) -> str:
    return hashlib.sha256(text.encode("utf-8")).hexdigest()


def _writer(data: bytes) -> Callable[[BinaryIO], object]:
    return lambda fh: fh.write(data)


def write_proof(
    folder: Path, claim: str, statement: str, covers: str, queries: Sequence[str], decisions: Sequence[Decision]
) -> Path:
    """Write one proof's queries and manifest under ``folder/<claim>/``; the folder made."""
    target = folder / claim.replace("/", "-")
    target.mkdir(parents=True, exist_ok=True)
    entries = []
    for n, (text, d) in enumerate(zip(queries, decisions, strict=True), start=1):
        name = f"query-{n:03d}.smt2"
        write_atomic(target / name, _writer(text.encode("utf-8")))
        entries.append({"file": name, "sha256": _sha(text), "expected": "unsat", "answers": d.answers})
    manifest = {
        "format": FORMAT,
        "claim": claim,
        "statement": statement,
        "covers": covers,
        "solvers": list(SOLVERS),
        "queries": entries,
    }
    write_json_atomic(target / MANIFEST, manifest, overwrite=True)
    return target


@dataclass(frozen=True, slots=True)
class Recheck:
    """What re-running a proof's files gave."""

    folder: Path
    claim: str
    queries: int
    problems: tuple[str, ...]  # files whose text or answers differ from the manifest
    answers: dict[str, int]  # solver -> queries it decided unsat

    @property
    def ok(self) -> bool:
        return not self.problems and all(n == self.queries for n in self.answers.values())


def _manifests(folder: Path) -> list[Path]:
    if (folder / MANIFEST).is_file():
        return [folder / MANIFEST]
    found = sorted(folder.glob(f"*/{MANIFEST}"))
    if not found:
        raise UsageError(f"no {MANIFEST} in {folder} or its subfolders (write one with --proof-dir)")
    return found


def recheck(folder: Path, seconds: float = 60.0) -> list[Recheck]:
    """Re-run every query file of every proof under ``folder`` with every solver."""
    out = []
    for path in _manifests(folder):
        try:
            manifest = json.loads(path.read_text(encoding="utf-8"))
            if manifest.get("format") != FORMAT:
                raise ValueError(f"format is not {FORMAT!r}")
            entries = list(manifest["queries"])
            claim = str(manifest["claim"])
        except (OSError, ValueError, KeyError, TypeError) as e:
            raise UsageError(f"{path}: not a proof manifest ({e})") from None
        problems = []
        counts = dict.fromkeys(SOLVERS, 0)
        for entry in entries:
            file = path.parent / str(entry["file"])
            try:
                text = file.read_text(encoding="utf-8")
            except OSError as e:
                problems.append(f"{file.name}: cannot read ({e.strerror})")
                continue
            if _sha(text) != entry.get("sha256"):
                problems.append(f"{file.name}: its text differs from the manifest's (sha256)")
            for s in SOLVERS:
                answer = decide(text, s, seconds)
                counts[s] += answer == "unsat"
                if answer != entry.get("expected", "unsat"):
                    problems.append(f"{file.name}: {s} answers {answer}, expected {entry.get('expected', 'unsat')}")
        out.append(Recheck(path.parent, claim, len(entries), tuple(problems), counts))
    return out
