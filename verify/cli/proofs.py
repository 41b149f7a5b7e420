"""``verify check --proof-dir DIR`` and ``verify check --recheck DIR``: proof artefacts."""

from __future__ import annotations

from collections.abc import Sequence
from pathlib import Path
from typing import TextIO

from verify.claims.registry import Claim
from verify.claims.verdict import CheckResult, Verdict
from verify.cli.exit_codes import EXIT_FOUND, EXIT_OK
from verify.project import relative
from verify.proofs.artefacts import recheck, write_proof
from verify.proofs.smt import PROOFS

__all__ = ["recheck_proofs", "write_proofs"]


def write_proofs(claims: Sequence[Claim], results: Sequence[CheckResult], folder: Path, stdout: TextIO) -> None:
    """The SMT-LIB 2 queries and manifest of every claim proved by a case split."""
    for c in claims:
        proved = any(r.claim == c.id and r.verdict is Verdict.PROVED for r in results)
        if c.method not in PROOFS or not proved:
            why = "not proved" if not proved else f"proved by {c.method}, which has no SMT queries"
            print(f"{c.id}: no proof files ({why})", file=stdout)
            continue
        prover, statement, covers = PROOFS[c.method]
        out = prover(60.0)
        if out.status != "proved":
            print(f"{c.id}: no proof files (the solvers did not decide it this time: {out.detail})", file=stdout)
            continue
        target = write_proof(folder, c.id, statement, covers, out.queries_text, out.decisions)
        print(f"{c.id}: {out.queries} queries written to {relative(target)} ({out.detail})", file=stdout)


def recheck_proofs(folder: Path, stdout: TextIO) -> int:
    """Re-run every proof file under ``folder``; exit 1 when any differs from its manifest."""
    results = recheck(folder)
    for r in results:
        solved = ", ".join(f"{s} {n} of {r.queries} unsat" for s, n in r.answers.items())
        state = "re-checked" if r.ok else "DOES NOT RE-CHECK"
        print(f"{r.claim}: {r.queries} queries in {relative(r.folder)}: {solved}: {state}", file=stdout)
        for p in r.problems:
            print(f"  {p}", file=stdout)
    return EXIT_OK if all(r.ok for r in results) else EXIT_FOUND
