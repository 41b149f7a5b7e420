"""Coincidences a refutation may lean on, which a reader would call degenerate.

A refutation is strongest when it needs no coincidence the claim's hypothesis or the
paper's proofs are about. Named here, for ranking the evidence (verify/verdicts/strongest.py):

- *the freeze* (Algorithm 2): a robot below its topmost observed line is sent to its own
  position (a corner of the top line on its own vertical axis; the literal texts only);
- *tied diagonals* (Lemma 3): the two diagonals of the convex quadrilateral are equally
  long, so "the longest diagonal" is not one;
- *an outward Go-line* (Lemma 8): the move that widens the configuration goes away,
  horizontally, from every robot its robot saw.
"""

from __future__ import annotations

from collections.abc import Sequence

from algorithms.geometry import convex_hull, dist2
from verify.claims.records import MoveRecord, Violation, move_records
from verify.model.execution import Run
from verify.model.trace import Trace

__all__ = ["degeneracy"]

FREEZE = "the freeze (a robot below its top line sent to its own position)"


def _below_top(r: MoveRecord) -> bool:
    return any(q.y > r.start.y for q in r.seen)


def _freeze(records: Sequence[MoveRecord], until: int | None) -> bool:
    return any(_below_top(r) and r.dest == r.start and (until is None or r.step <= until) for r in records)


def _tied_diagonals(run: Run, step: int) -> bool:
    config = run.positions[step - 1]
    hull = convex_hull(config)
    return len(hull) == 4 and dist2(hull[0], hull[2]) == dist2(hull[1], hull[3])


def _outward(r: MoveRecord) -> bool:
    dx = r.dest.x - r.start.x
    return bool(dx) and all((q.x - r.start.x) * dx <= 0 for q in r.seen)


def _outward_at(run: Run, records: Sequence[MoveRecord], step: int) -> bool:
    """The robot that moves at ``step`` follows an outward Go-line in that cycle."""
    before, after = run.positions[step - 1], run.positions[step]
    for i, (p, q) in enumerate(zip(before, after, strict=True)):
        if p == q:
            continue
        # its cycle: the first of its completed cycles that ends at or after this step
        mine = [r for r in records if r.robot == i and r.step >= step]
        if mine and _outward(mine[0]):
            return True
    return False


def degeneracy(trace: Trace, run: Run, violation: Violation) -> str | None:
    """The coincidence the violation leans on, in words, or None."""
    records = move_records(trace, run)
    step = violation.step
    if trace.algorithm == "golines":
        eventual = violation.claim in ("theorem-2", "lemma-9")
        if _freeze(records, None if eventual else step):
            return FREEZE
    if step is None or step < 1:
        return None
    if violation.claim == "lemma-3" and _tied_diagonals(run, step):
        return "tied diagonals (no unique longest diagonal)"
    if violation.claim == "lemma-8" and step < len(run.positions) and _outward_at(run, records, step):
        return "an outward Go-line (away from every robot it saw)"
    return None
