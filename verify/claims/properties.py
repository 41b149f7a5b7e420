"""Exact checkers of the paper's claims over an executed trace.

Each property reads the run step by step (or event by event) and returns the places
where the claim fails, as :class:`Violation` values. Invariants (the span never grows,
destinations lie in the observed hull, ...) fail at a step; eventual properties (the
robots gather) fail on a valid lasso that never gathers.
"""

from __future__ import annotations

from collections.abc import Sequence

from algorithms.field import SQRT3, brief
from algorithms.geometry import (
    Point,
    convex_hull,
    cross,
    diameter2,
    dist2,
    is_collinear,
    is_equilateral,
    is_in_closed_hull,
    isosceles_vertex,
    midpoint,
)
from verify.claims.proof_claims import PROOF_PROPERTIES
from verify.claims.readings import APPLIES, ROUND_CLAIMS, model_variant
from verify.claims.records import (
    Checker,
    MoveRecord,
    Violation,
    extremal_apex,
    extremal_lines,
    horizontal_width,
    move_records,
)
from verify.model.execution import Run
from verify.model.loops import LoopCheck
from verify.model.semantics import is_gathered
from verify.model.trace import Trace

__all__ = [
    "horizontal_width",
    "PROPERTIES",
    "MoveRecord",
    "Violation",
    "extremal_apex",
    "extremal_lines",
    "model_variant",
    "move_records",
    "violations",
]


def _never_gathers(loop: LoopCheck | None) -> bool:
    return loop is not None and loop.valid and loop.never_gathers


def _triangles(config: Sequence[Point]) -> list[tuple[Point, Point, Point]]:
    a, b, c, d = config
    return [(a, b, c), (a, b, d), (a, c, d), (b, c, d)]


# -- the properties ----------------------------------------------------------------------


def _span_non_increasing(claim: str) -> Checker:
    def check(trace: Trace, run: Run, records: list[MoveRecord], loop: LoopCheck | None) -> list[Violation]:
        out = []
        for k in range(1, len(run.positions)):
            before, after = diameter2(run.positions[k - 1]), diameter2(run.positions[k])
            if after > before:
                out.append(Violation(claim, k, f"span^2 grows from {brief(before)} to {brief(after)}"))
        return out

    return check


def _span_strict(trace: Trace, run: Run, records: list[MoveRecord], loop: LoopCheck | None) -> list[Violation]:
    out = []
    for k in range(1, len(run.positions)):
        prev = run.positions[k - 1]
        if not is_gathered(prev) and not diameter2(run.positions[k]) < diameter2(prev):
            out.append(Violation("lemma-5/strict", k, f"span^2 stays at {brief(diameter2(prev))}"))
    return out


def _hull(trace: Trace, run: Run, records: list[MoveRecord], loop: LoopCheck | None) -> list[Violation]:
    claim = "hull" if trace.algorithm in APPLIES else "generic/hull"
    return [
        Violation(claim, r.step, f"robot {r.robot}'s destination {r.dest} is outside the hull of what it saw")
        for r in records
        if not is_in_closed_hull(r.dest, (r.start,) + r.seen)
    ]


def _lemma1_same_midpoint(trace: Trace, run: Run, records: list[MoveRecord], loop: LoopCheck | None) -> list[Violation]:
    out = []
    for k in range(1, len(run.positions)):
        config = run.positions[k - 1]
        pts = sorted(set(config))
        if len(pts) < 2 or not all(is_collinear(pts[0], pts[1], p) for p in pts[2:]):
            continue
        dests = [r.dest for r in records if r.step == k]
        if len(dests) >= 2 and len(set(dests)) == len(dests):  # two or more computed, none agree
            out.append(
                Violation("lemma-1/same-midpoint", k, "collinear robots compute pairwise different destinations")
            )
    return out


def _convex_position_no_isosceles(config: Sequence[Point]) -> bool:
    if len(config) != 4 or len(set(config)) != 4:
        return False
    if len(convex_hull(config)) != 4:
        return False
    return not any(isosceles_vertex(*t) or is_equilateral(*t) for t in _triangles(config))


def _lemma3(trace: Trace, run: Run, records: list[MoveRecord], loop: LoopCheck | None) -> list[Violation]:
    out = []
    for k in range(1, len(run.positions)):
        config = run.positions[k - 1]
        if not _convex_position_no_isosceles(config):
            continue
        hull = convex_hull(config)
        diagonals = [(hull[0], hull[2]), (hull[1], hull[3])]
        longest = max(dist2(*d) for d in diagonals)
        targets = {midpoint(*d) for d in diagonals if dist2(*d) == longest}
        computed = [r for r in records if r.step == k]
        hits = sum(1 for r in computed if r.dest in targets)
        if len(computed) >= 2 and hits < 2:
            out.append(
                Violation(
                    "lemma-3",
                    k,
                    f"{hits} robot(s) go to the midpoint of the longest diagonal (at least 2 claimed)",
                )
            )
    return out


def _lemma4(trace: Trace, run: Run, records: list[MoveRecord], loop: LoopCheck | None) -> list[Violation]:
    out = []
    for k in range(1, len(run.positions)):
        config = run.positions[k - 1]
        if len(config) != 4 or len(set(config)) != 4 or len(convex_hull(config)) < 3:
            continue
        hull = convex_hull(config)
        edges = [(hull[i], hull[(i + 1) % len(hull)]) for i in range(len(hull))]
        if not all(any(not cross(a, b, p) for a, b in edges) for p in config):
            continue  # some robot is strictly inside the hull
        dests = [r.dest for r in records if r.step == k]
        if len(dests) >= 2 and len(set(dests)) == len(dests):
            out.append(Violation("lemma-4/as-stated", k, "robots on the hull compute pairwise different destinations"))
    return out


def _two_equal_sides(a: Point, b: Point, c: Point) -> bool:
    ab, bc, ca = dist2(a, b), dist2(b, c), dist2(c, a)
    return ab == bc or bc == ca or ca == ab


def _lemma4_scalene(trace: Trace, run: Run, records: list[MoveRecord], loop: LoopCheck | None) -> list[Violation]:
    out = []
    for k in range(1, len(run.positions)):
        config = run.positions[k - 1]
        if len(config) != 4 or len(set(config)) != 4:
            continue
        if any(_two_equal_sides(*t) for t in _triangles(config)):
            continue  # an isosceles triangle, degenerate ones (a midpoint) included
        dests = [r.dest for r in records if r.step == k]
        if len(dests) >= 2 and len(set(dests)) == len(dests):
            out.append(Violation("lemma-4/scalene", k, "no two robots compute the same destination"))
    return out


def _lemma6(trace: Trace, run: Run, records: list[MoveRecord], loop: LoopCheck | None) -> list[Violation]:
    delta = trace.model.delta
    if delta is None:
        return []
    for k, config in enumerate(run.positions):
        if len(set(config)) == len(config) and diameter2(config) <= delta * delta:
            later = run.positions[k : k + 4]
            if _never_gathers(loop):
                return [Violation("lemma-6", k, "all robots single and within delta, and the execution never gathers")]
            if len(later) == 4 and not any(run.gathered[k : k + 4]):
                return [Violation("lemma-6", k, "all robots single and within delta, not gathered 3 rounds later")]
    return []


def _gathers(claim: str, collinear_start: bool = False) -> Checker:
    def check(trace: Trace, run: Run, records: list[MoveRecord], loop: LoopCheck | None) -> list[Violation]:
        if collinear_start:
            pts = sorted(set(trace.initial))
            if len(pts) > 2 and not all(is_collinear(pts[0], pts[1], p) for p in pts[2:]):
                return []
        if _never_gathers(loop):
            assert loop is not None
            return [Violation(claim, loop.to, "a valid loop: the execution repeats for ever and never gathers")]
        return []

    return check


def _y_gain(claim: str, bounded: bool) -> Checker:
    """Vertical progress of completed cycles of robots below their topmost observed line.

    ``bounded``: the gain is at least sin(60 degrees) times the guaranteed travel
    min(delta, |d - s|); otherwise: the gain is positive.
    """

    def check(trace: Trace, run: Run, records: list[MoveRecord], loop: LoopCheck | None) -> list[Violation]:
        delta = trace.model.delta
        out = []
        for r in records:
            if not any(q.y > r.start.y for q in r.seen):
                continue  # on its topmost observed line
            gain = r.end.y - r.start.y
            if bounded:
                way = dist2(r.start, r.dest)
                travel2 = way if delta is None or way < delta * delta else delta * delta
                bad = gain < 0 or 4 * gain * gain < 3 * travel2
                need = "at least sqrt(3)/2 * min(delta, |d - s|)"
            else:
                bad = not gain > 0
                need = "a positive gain"
            if bad:
                out.append(
                    Violation(
                        claim,
                        r.step,
                        f"robot {r.robot}, below its top line, gains {brief(gain)} in y ({need} claimed)",
                    )
                )
        return out

    return check


def _along_go_lines(trace: Trace, run: Run, records: list[MoveRecord], loop: LoopCheck | None) -> list[Violation]:
    """Robots below their top line move vertically or along a 60/120-degree Go-line."""
    out = []
    for r in records:
        if not any(q.y > r.start.y for q in r.seen):
            continue
        dx, dy = r.end.x - r.start.x, r.end.y - r.start.y
        if dy < 0 or (dx and dy * dy != 3 * dx * dx):
            out.append(
                Violation(
                    "lemma-7/go-lines",
                    r.step,
                    f"robot {r.robot} moves by ({brief(dx)}, {brief(dy)}), not vertically or along a Go-line",
                )
            )
    return out


def _width_non_increasing(trace: Trace, run: Run, records: list[MoveRecord], loop: LoopCheck | None) -> list[Violation]:
    out = []
    for k in range(1, len(run.positions)):
        before, after = horizontal_width(run.positions[k - 1]), horizontal_width(run.positions[k])
        if after > before:
            out.append(Violation("lemma-8", k, f"horizontal width grows from {brief(before)} to {brief(after)}"))
    return out


def _inside_extremal_lines(
    trace: Trace, run: Run, records: list[MoveRecord], loop: LoopCheck | None
) -> list[Violation]:
    c1, c2 = extremal_lines(trace.initial)
    for k, config in enumerate(run.positions):
        for i, p in enumerate(config):
            if p.y - SQRT3 * p.x > c1 or p.y + SQRT3 * p.x > c2:
                return [Violation("no-cross-T", k, f"robot {i} at {p} is outside the initial extremal lines")]
    return []


def _at_T(trace: Trace, run: Run, records: list[MoveRecord], loop: LoopCheck | None) -> list[Violation]:
    t = extremal_apex(*extremal_lines(trace.initial))
    if _never_gathers(loop):
        assert loop is not None
        return [Violation("lemma-9", loop.to, f"a valid loop that never gathers (T = {t})")]
    k = run.gathered_at()
    if k is not None and run.positions[k][0] != t:
        return [Violation("lemma-9", k, f"gathered at {run.positions[k][0]}, not at T = {t}")]
    return []


#: claim id -> (algorithm it applies to, checker). Claims without a trace property (such
#: as Lemma 2, a statement about point sets) are not listed.
PROPERTIES: dict[str, tuple[str, Checker]] = {
    "lemma-1/same-midpoint": ("gather42", _lemma1_same_midpoint),
    "lemma-1/gathers": ("gather42", _gathers("lemma-1/gathers", collinear_start=True)),
    "lemma-3": ("gather42", _lemma3),
    "lemma-4/as-stated": ("gather42", _lemma4),
    "lemma-4/scalene": ("gather42", _lemma4_scalene),
    "lemma-5/non-increasing": ("gather42", _span_non_increasing("lemma-5/non-increasing")),
    "lemma-5/strict": ("gather42", _span_strict),
    "lemma-6": ("gather42", _lemma6),
    "theorem-1": ("gather42", _gathers("theorem-1")),
    "hull": ("gather42", _hull),
    "lemma-7/progress": ("golines", _y_gain("lemma-7/progress", bounded=False)),
    "lemma-7/bounded": ("golines", _y_gain("lemma-7/bounded", bounded=True)),
    "lemma-7/go-lines": ("golines", _along_go_lines),
    "lemma-8": ("golines", _width_non_increasing),
    "lemma-9": ("golines", _at_T),
    "no-cross-T": ("golines", _inside_extremal_lines),
    "theorem-2": ("golines", _gathers("theorem-2")),
    # for users' own robograms ("*": any algorithm that is not one of the paper's)
    "generic/gathers": ("*", _gathers("generic/gathers")),
    "generic/span": ("*", _span_non_increasing("generic/span")),
    "generic/hull": ("*", _hull),
    # the statements the proofs rely on
    **PROOF_PROPERTIES,
}


def checked_claims(trace: Trace, claims: Sequence[str] | None = None) -> list[str]:
    """The registered properties whose algorithm and model the trace runs (a claim about
    rounds says nothing of an ASYNC execution), and every claim of yours (any algorithm)."""
    yours = [c for c, (alg, _) in PROPERTIES.items() if alg == "**" and (claims is None or c in claims)]
    user = trace.algorithm not in APPLIES
    if not user and (not APPLIES[trace.algorithm](trace.model) or model_variant(trace.algorithm, trace.model) is None):
        return yours
    return [
        claim
        for claim, (alg, _) in PROPERTIES.items()
        if (alg == trace.algorithm or (user and alg == "*"))
        and (claims is None or claim in claims)
        and not (trace.events is not None and claim in ROUND_CLAIMS)
    ] + yours


def violations(
    trace: Trace,
    run: Run,
    loop: LoopCheck | None,
    claims: Sequence[str] | None = None,
    records: list[MoveRecord] | None = None,
) -> list[Violation]:
    """Violations of every registered property whose algorithm and model the trace runs.

    ``run`` and ``records`` may go on past the trace's recorded steps (a lasso's
    repetitions: verify/claims/infinite.py); by default they are the trace's own.
    """
    names = checked_claims(trace, claims)
    if not names:
        return []
    if records is None:
        records = move_records(trace, run)
    out: list[Violation] = []
    for claim in names:
        out.extend(PROPERTIES[claim][1](trace, run, records, loop))
    return out
