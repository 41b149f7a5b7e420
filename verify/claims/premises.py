"""The premises of the paper's conditional claims, as predicates on one configuration.

A conditional claim ("if the robots are collinear, ...", "four single robots within delta
whose triangles have four longest lines ...") says nothing about an execution that never
meets its premise. A bounded search that finds no violation therefore counts the states
that met the premise: a search in which none did is *vacuous*, evidence of nothing, and the
verdict says so (:func:`premise_note`). The searches also aim at the premises: their start
shapes meet them (:func:`verify.searches.random_search.shapes_for`, the Lemma 6 family
starts within delta).

Each predicate is the condition under which the claim's checker (verify/claims/paper.py,
verify/claims/proof_claims.py) judges a state at all, on the state a step starts from (or,
for an execution claim about where the robots start, on the initial state only).
"""

from __future__ import annotations

from collections.abc import Callable, Sequence
from dataclasses import dataclass

from algorithms import golines
from algorithms.geometry import Point, convex_hull, cross, diameter2
from verify.claims.paper import all_collinear, convex_position_no_isosceles, triangles_of, two_equal_sides
from verify.claims.records import MoveRecord, extremal_lines, move_records, on_extremal_lines
from verify.model.execution import Run
from verify.model.generators import inside_isosceles, longest_sides
from verify.model.trace import Trace

__all__ = ["PREMISES", "Premise", "judged", "premise_note"]


def _about_cycles() -> bool:
    raise TypeError("this premise speaks of cycles, not states: count it with judged()")


@dataclass(frozen=True, slots=True)
class Premise:
    """``holds(config, delta)``: whether a state meets the premise; ``start_only``: the
    claim speaks of the initial state only (an execution claim); ``cycle(initial, record)``:
    for a claim about cycles, whether a completed cycle meets it (then ``holds`` is None and
    the searches count cycles, not states: ``holds`` refuses to be asked)."""

    words: str
    holds: Callable[[Sequence[Point], object], bool] = lambda config, delta: _about_cycles()
    start_only: bool = False
    cycle: Callable[[Sequence[Point], MoveRecord], bool] | None = None

    @property
    def unit(self) -> str:
        """What the searches count: cycles, starts or states."""
        return "cycles" if self.cycle is not None else "starts" if self.start_only else "states"


def judged(premise: Premise, trace: Trace, run: Run, delta: object) -> tuple[int, int]:
    """(met, seen): of what ``premise`` speaks about in a run (its completed cycles; its
    start; or each step's first state, as the claim's checker judges them), how many met it."""
    if premise.cycle is not None:
        records = move_records(trace, run)
        return sum(1 for r in records if premise.cycle(run.positions[0], r)), len(records)
    states = run.positions[:1] if premise.start_only else run.positions[:-1] or run.positions
    return sum(1 for c in states if premise.holds(c, delta)), len(states)


def _singles(config: Sequence[Point]) -> bool:
    return len(config) == 4 and len(set(config)) == 4


def _collinear_apart(config: Sequence[Point], delta: object) -> bool:
    return len(set(config)) >= 2 and all_collinear(config)


def _on_hull(config: Sequence[Point], delta: object) -> bool:
    if not _singles(config) or len(convex_hull(config)) < 3:
        return False
    hull = convex_hull(config)
    edges = [(hull[i], hull[(i + 1) % len(hull)]) for i in range(len(hull))]
    return all(any(not cross(a, b, p) for a, b in edges) for p in config)


def _scalene(config: Sequence[Point], delta: object) -> bool:
    return _singles(config) and not any(two_equal_sides(*t) for t in triangles_of(config))


def _within_delta(config: Sequence[Point], delta: object) -> bool:
    return delta is not None and _singles(config) and diameter2(config) <= delta * delta  # type: ignore[operator]


def _longest(lines: int) -> Callable[[Sequence[Point], object], bool]:
    def holds(config: Sequence[Point], delta: object) -> bool:
        return _within_delta(config, delta) and longest_sides(config) == lines and not inside_isosceles(config)

    return holds


def _apex_cycle(initial: Sequence[Point], record: MoveRecord) -> bool:
    """A cycle Lemma 9's proof speaks of: a robot on exactly one extremal line of the start
    computes the equilateral triangle (case B(1.2)(ii)), as its checker judges it."""
    on = on_extremal_lines(record.start, extremal_lines(initial))
    others = [q for q in record.seen if q != record.start]
    return len(on) == 1 and golines.case(record.start, others) == golines.APEX


PREMISES: dict[str, Premise] = {
    "lemma-1/same-midpoint": Premise("4 collinear robots, not all on one point", _collinear_apart),
    "lemma-1/gathers": Premise("the robots start collinear, not all on one point", _collinear_apart, True),
    "lemma-3": Premise(
        "4 single robots in convex position, no triangle isosceles or equilateral",
        lambda c, d: convex_position_no_isosceles(c),
    ),
    "lemma-4/as-stated": Premise("4 single robots, all on the boundary of their convex hull", _on_hull),
    "lemma-4/scalene": Premise("4 single robots, no triangle with two equal sides", _scalene),
    "lemma-6": Premise("4 single robots within delta of each other", _within_delta),
    "lemma-6/three-longest": Premise(
        "4 single robots within delta, with exactly 3 longest sides, none inside an isosceles or equilateral "
        "triangle of the others",
        _longest(3),
    ),
    "lemma-6/four-longest": Premise(
        "4 single robots within delta, with exactly 4 longest sides, none inside an isosceles or equilateral "
        "triangle of the others",
        _longest(4),
    ),
    "lemma-9/extremal-apex": Premise(
        "a robot on exactly one extremal line of the start computes the equilateral triangle, case B(1.2)(ii)",
        cycle=_apex_cycle,
    ),
}


def premise_note(claim: str, met: int, seen: int, unit: str | None = None) -> str:
    """The premise count of a search that found no violation: how many of the ``seen``
    states (``unit``; by default states, or starts for a claim about the start) met the
    claim's premise (none: the search was vacuous, and says so)."""
    words = PREMISES[claim].words
    unit = unit or PREMISES[claim].unit
    if not met:
        return f"vacuous: the premise ({words}) held in none of the {seen} {unit} searched"
    return f"the premise ({words}) held in {met} of the {seen} {unit} searched"
