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
from verify.proofs.bounded_n import PER_CYCLE, SECOND_SOLVER_SECONDS, prove_per_cycle, second_opinions
from verify.proofs.ranking import RANKED, prove_ranking
from verify.proofs.smt import PROOFS
from verify.proofs.solvers import decide_all, summary
from verify.proofs.strict_span import STRICT, prove_strict
from verify.verdicts.proved import default_model

__all__ = ["recheck_proofs", "write_proofs"]


def write_proofs(claims: Sequence[Claim], results: Sequence[CheckResult], folder: Path, stdout: TextIO) -> None:
    """The SMT-LIB 2 queries and manifest of every claim proved by a case split, and of each
    reading proved for N <= B by its per-cycle invariant (one folder per variant)."""
    for c in claims:
        per_cycle = (Verdict.PROVED_FOR_N, Verdict.PROVED)  # PROVED: every N; the files are the N <= 4 queries
        bounded = [r for r in results if r.claim == c.id and r.verdict in per_cycle and r.model == "stated"]
        if c.id in PER_CYCLE and bounded:
            for r in bounded:
                _write_per_cycle(c, r.variant, folder, stdout)
            continue
        ranked = [r for r in results if r.claim == c.id and r.verdict is Verdict.PROVED and r.model == "stated"]
        if (c.id in RANKED or c.id in STRICT) and ranked:
            for r in ranked:
                _write_argument(c, r.variant, folder, stdout)
            continue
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


def _write_per_cycle(c: Claim, variant: str | None, folder: Path, stdout: TextIO) -> None:
    out = prove_per_cycle(c.id, c.algorithm or "", variant)
    if out.status != "proved":
        print(f"{c.id} ({variant}): no proof files ({out.detail})", file=stdout)
        return
    name = f"{c.id}/{variant}" if variant else c.id
    statement = f"{c.id} ({variant}), for every N <= {out.max_n}: {out.detail}"
    covers = (
        f"every path of the robogram's symbolic execution for 1 to {out.max_n - 2} observed points, each "
        "destination: its conditions, a point above the observer, and the negated property"
    )
    decisions = second_opinions(out)
    if not all(d.unsat for d in decisions):
        again = f"the solvers did not decide it again: {summary(decisions)}"
        print(f"{c.id} ({variant}): no proof files ({again})", file=stdout)
        return
    target = write_proof(folder, name, statement, covers, out.queries_text, decisions)
    written = f"{out.queries} queries written to {relative(target)}"
    print(f"{c.id} ({variant}): {written} ({summary(decisions)})", file=stdout)


def _write_argument(c: Claim, variant: str | None, folder: Path, stdout: TextIO) -> None:
    """The queries of Lemma 1's ranking argument or of Lemma 5's strict-span argument."""
    out = (prove_ranking if c.id in RANKED else prove_strict)(c.algorithm or "", variant, default_model())
    label = f"{c.id} ({variant})" if variant else c.id
    if out.status != "proved":
        print(f"{label}: no proof files ({out.step}: {out.detail})", file=stdout)
        return
    if c.id in RANKED:
        statement = (
            f"{label}: collinear robots gather within {out.rounds} rounds (steps 2-5 of the ranking argument, "  # type: ignore[union-attr]
            "docs/proofs.md; step 1, the frames, is the symbolic execution these queries are built from)"
        )
        covers = (
            "each way the robots stand on a line (up to mirror image), each step: the positions and delta "
            "free, every legal view and path, every stop, and the step's statement negated"
        )
    else:
        statement = (
            f"{label}: no two robots at distance G (the span) both stay in an FSYNC round (step 4 of the "
            "argument, docs/proofs.md; steps 1-3 are the symbolic execution these queries are built from)"
        )
        covers = (
            "each way the robots share points, each pair of points, each legal view of a robot on each, each "
            "order of the points shown and each staying path, up to renaming the robots: the pair at (0, 0) and (1, 0)"
        )
    _write_decided(c, variant, statement, covers, out.queries_text, folder, stdout)


def _write_decided(
    c: Claim, variant: str | None, statement: str, covers: str, texts: Sequence[str], folder: Path, stdout: TextIO
) -> None:
    """Both solvers decide each query again; the files are written when both say unsat."""
    label = f"{c.id} ({variant})" if variant else c.id
    decisions = decide_all(texts, SECOND_SOLVER_SECONDS)
    if not all(d.unsat for d in decisions):
        print(f"{label}: no proof files (the solvers did not decide it again: {summary(decisions)})", file=stdout)
        return
    name = f"{c.id}/{variant}" if variant else c.id
    target = write_proof(folder, name, statement, covers, texts, decisions)
    print(f"{label}: {len(texts)} queries written to {relative(target)} ({summary(decisions)})", file=stdout)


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
