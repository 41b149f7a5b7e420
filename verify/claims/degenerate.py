"""Coincidences a refutation may lean on, which a reader would call degenerate.

A refutation is strongest when it needs no coincidence the claim's hypothesis or the
paper's proofs are about. Named here, for ranking the evidence (verify/verdicts/strongest.py),
each checked exactly, and each only for the claims it is a coincidence of:

Algorithm 2, in the cycles up to the violation (every cycle, for a claim about the whole
execution: theorem-2, lemma-9):

- *the freeze*: a robot below its topmost observed line is sent to its own position (a
  corner of the top line on its own vertical axis; the literal texts only);
- *a destination above the top line*: a robot below its topmost observed line is sent
  strictly above that line (the perpendicular point of Case B(2.1) or B(2.2.c) from a
  point of L1 outside its Go-lines; the undeclared gap of docs/algorithm2.md);
- *an outward Go-line* (Lemma 8 only, the cycle of the moving robot): the move that widens
  the configuration goes away, horizontally, from every robot its robot saw;

Algorithm 2, in the initial configuration:

- *co-located starts* (every claim): two robots start on one point;
- *ties of the extremal robots* (the claims about extremal robots: lemma-8, lemma-9 and
  its formula and proof, no-cross-T): an extremal line of the initial configuration passes
  through two positions or more, or one position is on both (a robot starts at T);
- *d = 0* (Lemma 9's formula): the initial top line L1(t0) holds one position, so its
  extremal points coincide and the formula's triangle is a point;

Algorithm 1:

- *tied diagonals* (Lemma 3): the two diagonals of the convex quadrilateral are equally
  long, so "the longest diagonal" is not one.

:func:`degeneracy` returns None, "no degenerate coincidence", only after every kind that
applies to the claim was checked; otherwise every coincidence found, in the order above.
"""

from __future__ import annotations

from collections.abc import Sequence

from algorithms.geometry import Point, convex_hull, dist2
from verify.claims.records import MoveRecord, Violation, extremal_lines, move_records, on_extremal_lines, top_line
from verify.model.asynchrony import End, Look
from verify.model.execution import Run
from verify.model.trace import Trace

__all__ = [
    "ABOVE_TOP",
    "CO_LOCATED",
    "D_ZERO",
    "EXTREMAL_TIE",
    "FREEZE",
    "OUTWARD",
    "TIED_DIAGONALS",
    "degeneracies",
    "degeneracy",
]

FREEZE = "the freeze (a robot below its top line sent to its own position)"
ABOVE_TOP = "a destination above the top line (a robot below its top line sent beyond it)"
OUTWARD = "an outward Go-line (away from every robot it saw)"
CO_LOCATED = "co-located starts (two robots start on one point)"
EXTREMAL_TIE = "a tie of the extremal robots (an initial extremal line through two positions, or one on both)"
D_ZERO = "d = 0 (one position on the initial top line L1(t0))"
TIED_DIAGONALS = "tied diagonals (no unique longest diagonal)"

#: Claims about the whole execution: every cycle may be what they lean on.
_EVENTUAL = frozenset({"theorem-2", "lemma-9"})
#: Claims whose statement or proof speaks of the extremal robots.
_EXTREMAL_CLAIMS = frozenset({"lemma-8", "lemma-9", "lemma-9/formula", "lemma-9/extremal-apex", "no-cross-T"})
#: Claims with Lemma 9's d in their statement.
_D_CLAIMS = frozenset({"lemma-9/formula"})


def _below_top(r: MoveRecord) -> bool:
    return any(q.y > r.start.y for q in r.seen)


def _until(records: Sequence[MoveRecord], until: int | None) -> list[MoveRecord]:
    return [r for r in records if until is None or r.step <= until]


def _pending(trace: Trace, run: Run, until: int | None) -> list[MoveRecord]:
    """The ASYNC cycles looked at before state ``until`` (None: the end) and not ended by
    then: their destinations are computed, and a violation may lean on one on its way."""
    if trace.events is None or run.cycles is None:
        return []
    limit = len(trace.events) if until is None else min(until, len(trace.events))
    looked: dict[int, tuple[int, Point, tuple[Point, ...]]] = {}
    for x, e in enumerate(trace.events[:limit]):
        if isinstance(e, Look):
            config = run.positions[x]
            looked[e.robot] = (x, config[e.robot], tuple(config[j] for j in e.view))
        elif isinstance(e, End):
            looked.pop(e.robot, None)
    out = []
    for robot, (x, start, seen) in sorted(looked.items()):
        cycle = run.cycles[x + 1][robot]
        if cycle is not None:
            out.append(MoveRecord(robot, x + 1, start, seen, cycle.dest, run.positions[limit][robot]))
    return out


def _freeze(records: Sequence[MoveRecord]) -> bool:
    return any(_below_top(r) and r.dest == r.start for r in records)


def _above_top(records: Sequence[MoveRecord]) -> bool:
    """A robot below its topmost observed line whose destination is strictly above it."""
    return any(_below_top(r) and r.dest.y > max(q.y for q in r.seen) for r in records)


def co_located(config: Sequence[Point]) -> bool:
    """Two robots on one point."""
    return len(set(config)) < len(config)


def extremal_tie(config: Sequence[Point]) -> bool:
    """An extremal line through two positions or more, or one position on both lines."""
    lines = extremal_lines(config)
    sides = [on_extremal_lines(p, lines) for p in set(config)]
    return any(len(s) == 2 for s in sides) or any(sum(1 for s in sides if n in s) >= 2 for n in (1, 2))


def d_zero(config: Sequence[Point]) -> bool:
    """The top line holds one position: its extremal points coincide (d = 0)."""
    _, lo, hi = top_line(config)
    return lo == hi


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


def degeneracies(trace: Trace, run: Run, violation: Violation) -> list[str]:
    """Every coincidence the violation may lean on, in words (empty: none, each kind checked)."""
    step = violation.step
    claim = violation.claim
    out: list[str] = []
    if trace.algorithm == "golines":
        records = move_records(trace, run)
        until = None if claim in _EVENTUAL else step
        before = _until(records, until) + _pending(trace, run, until)
        if _freeze(before):
            out.append(FREEZE)
        if _above_top(before):
            out.append(ABOVE_TOP)
        widens = claim == "lemma-8" and step is not None and 1 <= step < len(run.positions)
        if widens and step is not None and _outward_at(run, records, step):
            out.append(OUTWARD)
        initial = run.positions[0]
        if co_located(initial):
            out.append(CO_LOCATED)
        if claim in _EXTREMAL_CLAIMS and extremal_tie(initial):
            out.append(EXTREMAL_TIE)
        if claim in _D_CLAIMS and d_zero(initial):
            out.append(D_ZERO)
    elif claim == "lemma-3" and step is not None and step >= 1 and _tied_diagonals(run, step):
        out.append(TIED_DIAGONALS)
    return out


def degeneracy(trace: Trace, run: Run, violation: Violation) -> str | None:
    """The coincidences the violation leans on, in words (joined by "; "), or None when it
    needs none of the kinds this module knows."""
    found = degeneracies(trace, run, violation)
    return "; ".join(found) if found else None
