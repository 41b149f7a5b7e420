"""Proofs for every N up to a bound: a property of each cycle, over every observation.

Lemma 7's claims speak of one Look-Compute-Move cycle of a robot below its topmost
observed line: where it goes (vertically or along a Go-line), and how much height it
gains. Such a claim follows from a property of the destination the robogram computes from
the observation alone, whatever the rest of the execution:

- a cycle ends on the segment from its start s to its destination d (a non-rigid move
  stops on the way, an ASYNC robot's pending move advances along it), after at least
  min(delta, |d - s|) of it, so the move is lambda * (d - s) with lambda * |d - s| >=
  min(delta, |d - s|), lambda in [0, 1];
- the robot computes d in its own frame, which differs from the global one by a
  translation, a positive scale and perhaps a mirrored x axis (agreement on the y axis),
  and each property below is invariant under those;
- a robot sees at most K <= N - 2 other positions under every reading of the view rule.

So the claim holds for every execution with N robots, under every scheduler, view rule,
stop and frame, once the destination property holds for every observation of 1 to N - 2
points with one of them above the robot: the invariant. That is decided here, for each
number of observed points up to a bound, on every path of the robogram's symbolic
execution (:mod:`verify.proofs.symbolic`, with z3 ruling out the branch outcomes no input
can take), by one z3 query per path and destination: the path's conditions, a point above,
and the negated property. Unsat for every query proves the claim for N <= bound + 2; a
model is a destination that breaks the property, and no proof.
"""

from __future__ import annotations

import itertools
import time
from collections.abc import Callable
from dataclasses import dataclass, field
from fractions import Fraction
from typing import Any

from algorithms.field import exact
from algorithms.geometry import Point
from algorithms.registry import get_algorithm
from verify.model.asynchrony import End, Look, MoveTo
from verify.model.model import Model
from verify.model.trace import Trace
from verify.proofs.paths_z3 import (
    condition_z3,
    constant_facts,
    exact_value,
    path_polys,
    sqrt3_facts,
    to_z3,
    z3_feasible,
)
from verify.proofs.solvers import Decision, decide_all
from verify.proofs.symbolic import Path, cross_check, robogram_paths, show

__all__ = ["N_BOUND", "PER_CYCLE", "CycleProof", "prove_per_cycle", "second_opinions"]

#: Robots up to which the per-cycle proofs are decided (observations of 1 to N_BOUND - 2 points).
N_BOUND = 4
#: Each query text is given to both solvers again (a fresh solver each): seconds at most.
SECOND_SOLVER_SECONDS = 10.0


def _go_lines(z3: Any, dx: Any, dy: Any) -> Any:
    return z3.And(dy >= 0, z3.Or(dx == 0, dy * dy == 3 * dx * dx))


def _bounded(z3: Any, dx: Any, dy: Any) -> Any:
    return z3.And(dy >= 0, 4 * dy * dy >= 3 * (dx * dx + dy * dy))


def _progress(z3: Any, dx: Any, dy: Any) -> Any:
    return dy > 0


#: claim -> (the destination property d - s = (dx, dy) must have, in words; as z3).
PER_CYCLE: dict[str, tuple[str, Callable[[Any, Any, Any], Any]]] = {
    "lemma-7/go-lines": (
        "d - s is vertical or along a Go-line, upwards (dy >= 0, and dx = 0 or dy^2 = 3 dx^2)",
        _go_lines,
    ),
    "lemma-7/bounded": ("the rise is at least sqrt(3)/2 of the way (dy >= 0, 4 dy^2 >= 3 |d - s|^2)", _bounded),
    "lemma-7/progress": ("the robot rises (dy > 0)", _progress),
}


@dataclass(frozen=True, slots=True)
class CycleProof:
    """The outcome: "proved" (every query unsat), "fails" (a destination breaks it) or "unknown".

    For "fails", ``found`` is the cycle z3's model describes when its numbers lie in
    Q(sqrt3): an ASYNC execution of the paper's model (robot 0 looks, moves all the way,
    ends), for whoever replays it; None otherwise."""

    status: str
    max_n: int
    queries: int = 0
    paths: dict[int, int] = field(default_factory=dict)  # observed points -> paths
    seconds: float = 0.0
    detail: str = ""
    found: Trace | None = None
    #: The queries as SMT-LIB 2 scripts (the case each covers in its comments), for a proof.
    queries_text: tuple[str, ...] = ()


def _cycle(
    model_z3: Any, values: list[Any], seen: int, choice: int, algorithm: str, variant: str | None
) -> Trace | None:
    """The one-cycle execution of a z3 model: robot 0 at the observer's point, robots 1..seen
    at the points it sees, one more robot it is not shown (K = seen <= N - 2), far below."""
    coords = [exact_value(model_z3.evaluate(v, model_completion=True)) for v in values]
    if any(c is None for c in coords):
        return None
    pts = [Point(coords[2 * j], coords[2 * j + 1]) for j in range(seen + 1)]  # type: ignore[arg-type]
    low = min(p.y for p in pts) - 1 - max(abs(p.x) for p in pts)
    config = (*pts, Point(pts[0].x, low))
    n = seen + 2
    model = Model("async", n, (1, n - 2), False, exact(Fraction(1, 10)), "y-axis")
    options = get_algorithm(algorithm).destinations(pts[0], tuple(pts[1:]), variant)
    look = Look(0, tuple(range(1, seen + 1)), None, choice if len(options) > 1 else None)
    events = (look, MoveTo(0, exact(1)), End(0))
    return Trace(algorithm, variant, model, config, (), events=events)


_PATHS: dict[tuple[object, str | None, int], tuple[Path, ...]] = {}


def _paths(algorithm: str, variant: str | None, seen: int) -> tuple[Path, ...]:
    """The robogram's feasible paths (cross-checked), once per robogram function in a run:
    the claims and readings that a proof serves share them."""
    spec = get_algorithm(algorithm)
    key = (spec.robogram, variant, seen)
    if key not in _PATHS:
        paths = robogram_paths(spec, variant, seen, feasible=z3_feasible(2 * (seen + 1)))
        cross_check(spec, variant, paths, seen)
        _PATHS[key] = tuple(paths)
    return _PATHS[key]


_PROOFS: dict[tuple[str, object, str | None, int], CycleProof] = {}


def prove_per_cycle(claim: str, algorithm: str, variant: str | None, max_n: int = N_BOUND) -> CycleProof:
    """Decide ``claim``'s destination property for every observation of 1 to max_n - 2 points
    with one above the robot (raises NotSymbolic when the robogram cannot be followed); once
    per robogram function in a run (every reading of the model asks for the same proof)."""
    key = (claim, get_algorithm(algorithm).robogram, variant, max_n)
    if key not in _PROOFS:
        _PROOFS[key] = _prove(claim, algorithm, variant, max_n)
    return _PROOFS[key]


def _prove(claim: str, algorithm: str, variant: str | None, max_n: int) -> CycleProof:
    import z3

    words, prop = PER_CYCLE[claim]
    t0 = time.perf_counter()
    queries, counts = 0, {}
    texts: list[str] = []
    for seen in range(1, max_n - 1):
        paths = _paths(algorithm, variant, seen)
        counts[seen] = len(paths)
        values = [z3.Real(f"v{j}") for j in range(2 * (seen + 1))]
        r3, facts = sqrt3_facts(z3)
        x0, y0 = values[0], values[1]
        above = z3.Or(*[values[2 * j + 1] > y0 for j in range(1, seen + 1)])
        distinct = [  # an observation shows distinct points
            z3.Or(values[2 * a] != values[2 * b], values[2 * a + 1] != values[2 * b + 1])
            for a, b in itertools.combinations(range(seen + 1), 2)
        ]
        for number, path in enumerate(paths, start=1):
            conds = [condition_z3(c, values, r3) for c in path.conditions]
            for choice, dest in enumerate(path.destinations):
                queries += 1
                dx = to_z3(dest.x, values, r3) - x0  # type: ignore[arg-type]
                dy = to_z3(dest.y, values, r3) - y0  # type: ignore[arg-type]
                solver = z3.SolverFor("QF_NRA")
                solver.set("rlimit", 5_000_000)
                solver.add(*facts, *constant_facts(z3, path_polys([path])), *distinct, *conds, above)
                solver.add(z3.Not(prop(z3, dx, dy)))
                case = (
                    f"; {claim}, {algorithm} {variant or ''}: the observer (v0, v1) and {seen} observed points; "
                    f"path {number} of {len(paths)}, destination {choice + 1}: {show(dest)}\n"
                    f"; path conditions: {' and '.join(map(str, path.conditions)) or 'none'}\n"
                    f"; asserted: a point above the observer, and not: {words}\n; expected: unsat\n"
                )
                texts.append(case + "(set-logic QF_NRA)\n" + solver.to_smt2())
                answer = solver.check()
                if answer == z3.unsat:
                    continue
                when = " and ".join(map(str, path.conditions)) or "always"
                kind = "fails" if answer == z3.sat else "unknown"
                what = "breaks" if answer == z3.sat else "may break (z3: unknown)"
                detail = f"the destination {show(dest)}, seeing {seen} points, {what} it when {when}"
                found = _cycle(solver.model(), values, seen, choice, algorithm, variant) if kind == "fails" else None
                seconds = round(time.perf_counter() - t0, 1)
                return CycleProof(kind, max_n, queries, counts, seconds, detail, found)
    seconds = round(time.perf_counter() - t0, 1)
    return CycleProof("proved", max_n, queries, counts, seconds, words, None, tuple(texts))


def second_opinions(proof: CycleProof) -> tuple[Decision, ...]:
    """Each query of a proof decided again, from its SMT-LIB 2 text, by z3 and by cvc5 (a
    fresh solver each; for the proof files, ``verify check --proof-dir``)."""
    return tuple(decide_all(proof.queries_text, SECOND_SOLVER_SECONDS))
