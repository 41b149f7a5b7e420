"""Claims read on the whole infinite execution of a valid lasso, not only its recorded steps.

A valid loop repeats its cycle for ever, each pass the image of the previous one under
the loop's similarity S (verify/model/lasso.py). How many passes a claim needs:

- *similarity-invariant* claims (spans compared, hull membership, equal sides, y gain
  signs, widths compared, gathering): every later pass is a similar copy of one already
  read, so the recorded passes and one more decide them;
- claims that compare lengths with *delta* (Lemma 6: every distance within delta;
  Lemma 7's bounded gain, min(delta, |d - s|)): when S shrinks or grows the
  configuration, the passes are built until every length of the cycle is on one side of
  delta for good (computed exactly from S's scale), then the window the claim looks ahead;
- claims *measured against the start* (staying inside the initial extremal lines): the
  first pass where a robot crosses a line is found in closed form
  (:func:`~verify.model.lasso.first_pass_above`), however far it lies.

Each violation says the step where it first happens in the infinite execution and, when
that step is in the cycle, its pass and offset; a violation a later pass only repeats is
not listed again. :class:`Coverage` says which claims were read completely.
"""

from __future__ import annotations

from collections.abc import Sequence
from dataclasses import dataclass, replace

from algorithms.field import SQRT3, QSqrt3, exact
from algorithms.geometry import Point, diameter2, dist2
from algorithms.geometry.similarity import Similarity
from verify.claims.proof_claims import whole_cycle_passes
from verify.claims.properties import PROPERTIES, checked_claims
from verify.claims.records import MoveRecord, Violation, extremal_lines, move_records
from verify.model.execution import Run
from verify.model.lasso import MAX_PASSES, Lasso, first_pass_above, first_power_beyond, unroll
from verify.model.loops import LoopCheck
from verify.model.trace import Trace

__all__ = ["Coverage", "lasso_violations"]

#: Claims that compare lengths with delta.
DELTA_CLAIMS = frozenset({"lemma-6", "lemma-6/three-longest", "lemma-6/four-longest", "lemma-7/bounded"})
#: Claims about each robot for ever: read over every relabelling of the cycle.
WHOLE_CYCLE_CLAIMS = frozenset({"lemma-5/no-wait"})
#: How many states past a configuration Lemma 6 looks (gathered 3 rounds later).
LOOK_AHEAD = 3


@dataclass(frozen=True, slots=True)
class Coverage:
    """How much of a lasso's infinite execution the claims were read on."""

    passes: int  # passes of the cycle built explicitly (1 = the recorded one)
    incomplete: tuple[str, ...] = ()  # claims whose infinite part could not be read to the end

    def to_json(self) -> dict[str, object]:
        return {"passes": self.passes, "complete": not self.incomplete, "incomplete": list(self.incomplete)}


def _records_in_pass(records: Sequence[MoveRecord], lasso: Lasso, r: int) -> list[MoveRecord]:
    s, m = lasso.power(r)
    return [
        MoveRecord(
            m[x.robot],
            x.step + r * lasso.period,
            s.apply(x.start),
            tuple(s.apply(q) for q in x.seen),
            s.apply(x.dest),
            s.apply(x.end),
        )
        for x in records
        if lasso.to < x.step <= lasso.last
    ]


def _delta_passes(run: Run, records: Sequence[MoveRecord], lasso: Lasso, delta: QSqrt3) -> int | None:
    """Passes after which every length of the cycle stays on one side of delta (None: too many)."""
    scale2 = lasso.similarity.scale2()
    if scale2 == 1:
        return 0
    cycle = [x for x in records if lasso.to < x.step <= lasso.last]
    d2 = delta * delta
    if scale2 < 1:
        largest = max(
            [diameter2(run.positions[k]) for k in range(lasso.to + 1, lasso.last + 1)]
            + [dist2(x.start, x.dest) for x in cycle]
        )
        if largest <= d2:
            return 0
        r = first_power_beyond(scale2, d2 / largest, below=True)
    else:
        moves = [m for m in (dist2(x.start, x.dest) for x in cycle) if m]
        if not moves or min(moves) > d2:
            return 0
        r = first_power_beyond(scale2, d2 / min(moves), below=False)
    return r if r < MAX_PASSES else None


def _pure_scaling(s: Similarity) -> Similarity | None:
    """S, or S^2 when S mirrors, if its linear part is a positive scaling (y-axis frames)."""
    for t in (s, s.compose(s)):
        if not t.mirror and not t.mb and t.ma > 0:
            return t
    return None


def _leaves_lines(trace: Trace, run: Run, lasso: Lasso) -> tuple[bool, Violation | None]:
    """The first state where a robot leaves the initial extremal lines, however far
    (None: never), and whether this closed form reads the loop's similarity at all."""
    t = _pure_scaling(lasso.similarity)
    if t is None:
        return False, None
    step = 1 if t == lasso.similarity else 2
    c1, c2 = extremal_lines(trace.initial)
    lines = ((lambda z: z.y - SQRT3 * z.x, c1), (lambda z: z.y + SQRT3 * z.x, c2))
    origin = t.apply(Point(exact(0), exact(0)))  # f(T(p)) = s f(p) + f(T(0)) for each line's f
    shifts = [f(origin) for f, _ in lines]
    best: tuple[int, int, int] | None = None  # (state index, robot in the recorded pass, pass)
    for j in range(1, lasso.period + 1):
        for q in range(step):  # the passes q+1, q+1+step, ... read one affine recurrence
            s_q, _ = lasso.power(q)
            for i, p in enumerate(run.positions[lasso.to + j]):
                image = s_q.apply(p)
                for (f, c), b in zip(lines, shifts, strict=True):
                    r = first_pass_above(f(image), t.ma, b, c)
                    if r is None:
                        continue
                    pass_no = 1 + q + step * r
                    k = lasso.state_index(pass_no, j)
                    if best is None or k < best[0]:
                        best = (k, i, pass_no)
    if best is None:
        return True, None
    k, i, pass_no = best
    who = f"the robot in robot {i}'s role of pass 1"
    if pass_no <= MAX_PASSES:
        who = f"robot {lasso.power(pass_no - 1)[1][i]}"
    detail = f"{who} leaves the initial extremal lines in pass {pass_no} of the cycle"
    return True, Violation("no-cross-T", k, detail, lasso.place(k))


def lasso_violations(
    trace: Trace, run: Run, loop: LoopCheck, claims: Sequence[str] | None = None
) -> tuple[list[Violation], Coverage]:
    """The violations of the infinite execution a valid loop describes."""
    assert trace.loop is not None and loop.valid and loop.similarity is not None
    names = checked_claims(trace, claims)
    lasso = Lasso(loop.to, len(run.positions) - 1, loop.similarity, trace.loop.robot_map)
    records = move_records(trace, run)
    incomplete: list[str] = []
    extra = 1 + -(-LOOK_AHEAD // lasso.period)  # one more pass, and Lemma 6's look-ahead
    delta = trace.model.delta
    if delta is not None and DELTA_CLAIMS.intersection(names):
        r = _delta_passes(run, records, lasso, delta)
        if r is None:
            incomplete.extend(sorted(DELTA_CLAIMS.intersection(names)))
            r = MAX_PASSES
        extra += r
    passes = 1 + extra
    if WHOLE_CYCLE_CLAIMS.intersection(names):
        whole = whole_cycle_passes(lasso.robot_map)
        if whole > MAX_PASSES:
            incomplete.extend(sorted(WHOLE_CYCLE_CLAIMS.intersection(names)))
        passes = max(passes, min(whole, MAX_PASSES))
    long_run = unroll(run, lasso, passes)
    long_records = list(records)
    for r in range(1, passes):
        long_records.extend(_records_in_pass(records, lasso, r))
    out: list[Violation] = []
    for claim in names:
        first_pass: dict[int, int] = {}  # offset in the cycle -> the first pass breaking it there
        found = PROPERTIES[claim][1](trace, long_run, long_records, loop)
        if claim == "no-cross-T" and not found:
            readable, beyond = _leaves_lines(trace, run, lasso)
            if not readable:
                incomplete.append(claim)
            elif beyond is not None:
                found = [beyond]
        for v in found:
            place = lasso.place(v.step) if v.step is not None else None
            if place is not None:
                pass_no, offset = place
                if first_pass.setdefault(offset, pass_no) < pass_no:
                    continue  # a later pass repeating a violation already listed
            out.append(replace(v, cycle=place))
    return out, Coverage(passes, tuple(incomplete))
