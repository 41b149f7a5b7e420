"""The premise of Lemma 4's case split, decided from the robogram's code.

The case split of :mod:`verify.proofs.smt` proves, over the six squared distances of four
points, that whatever triangles the robots are shown two of them are shown triangles with
the same longest side. It says something about the robogram only through one premise:

    (P) a robot shown two points that form with its own a triangle with no two equal
        sides goes to the midpoint of the triangle's longest side.

(P) is decided here from the robogram's own code: symbolic execution of the robogram for a
robot shown two points (its own point at the origin of its frame, as the model puts it, the
two points ``(x0, y0)`` and ``(x1, y1)`` free, so every frame and both orders of the two
points are covered), every branch outcome taken (infeasible paths included: the path set
covers every input), each path cross-checked against the robogram on exact inputs. For each
path, each destination it allows and each side of the triangle, one query: the path's
conditions, the three squared side lengths pairwise different (a degenerate triangle is
included; a collinear triple with one point midway has two equal sides, so it is not), that
side strictly the longest, and the destination not its midpoint. Each query must be unsat,
for z3 and for cvc5 (deterministic resource limits, a fresh solver in a child process each).
A similarity keeps midpoints and the order of lengths, so (P) in the robot's frame is (P)
in global coordinates.

When a query is satisfiable the premise fails, and z3's model is the observation that breaks
it. :func:`scalene_round` then looks for a whole round that breaks Lemma 4 from it: the
observer and the two points it is shown fixed at the model's (exact) numbers, a fourth
point unknown, every other robot shown any triangle in any order and taking any path, all
four triangles with no two equal sides, and the four destinations pairwise different; z3's
model of that is a round that is replayed (global axes for every robot, a legal frame).
"""

from __future__ import annotations

import itertools
import time
from collections.abc import Sequence
from dataclasses import dataclass
from fractions import Fraction
from typing import Any

from algorithms.field import QSqrt3, exact
from algorithms.geometry import Point
from algorithms.registry import get_algorithm
from verify.model.model import Model
from verify.model.semantics import Move, Step, apply_step
from verify.model.trace import Trace
from verify.proofs.paths_z3 import (
    algebraic_value,
    condition_z3,
    constant_facts,
    path_polys,
    sqrt3_facts,
    to_z3,
    z3_feasible,
)
from verify.proofs.solvers import Decision, decide_within, summary
from verify.proofs.strict_span import CVC5_RLIMIT, GUARD, Z3_RLIMIT
from verify.proofs.symbolic import Embedding, NotSymbolic, Path, Poly, cross_check, robogram_paths

__all__ = ["PremiseProof", "exact_model", "prove_scalene_premise", "scalene_round", "z3_term"]

#: The sides of a robot's triangle: the robot (0) and the two points it is shown (1, 2).
SIDES = ((0, 1), (0, 2), (1, 2))
SIDE_NAMES = {(0, 1): "own-first", (0, 2): "own-second", (1, 2): "first-second"}


@dataclass(frozen=True, slots=True)
class PremiseProof:
    """ "proved" (every query unsat for some solver and sat for none), "fails" (a query is
    sat: ``detail`` says where, ``found`` is the replayable round, if one was found) or
    "unknown" (a query undecided, or the robogram not followed)."""

    status: str
    paths: int = 0
    queries: int = 0
    seconds: float = 0.0
    detail: str = ""
    queries_text: tuple[str, ...] = ()
    decisions: tuple[Decision, ...] = ()
    found: Trace | None = None


def _shown_two() -> Embedding:
    """The robot at the origin of its frame, the two points it is shown free."""

    def points(v: list[Poly]) -> list[Point]:
        zero = v[0] * 0
        return [Point(zero, zero), Point(v[0], v[1]), Point(v[2], v[3])]  # type: ignore[arg-type]

    return (4, points)


def _d2(p: tuple[Any, Any], q: tuple[Any, Any]) -> Any:
    return (p[0] - q[0]) * (p[0] - q[0]) + (p[1] - q[1]) * (p[1] - q[1])


def scalene(pts: Sequence[tuple[Any, Any]]) -> list[Any]:
    """z3 facts: the triangle of the three points has no two equal sides (squared lengths)."""
    d = [_d2(pts[a], pts[b]) for a, b in SIDES]
    return [d[0] != d[1], d[0] != d[2], d[1] != d[2]]


def _premise_query(z3: Any, path: Path, dest: Point, side: tuple[int, int]) -> tuple[Any, list[Any], list[Any]]:
    """The negated premise on one path, for one destination and one longest side: the z3
    variables (x0, y0, x1, y1), the constraints, and the pieces a model is read from."""
    v = [z3.Real(name) for name in ("x0", "y0", "x1", "y1")]
    r3, facts = sqrt3_facts(z3)
    pts = [(z3.RealVal(0), z3.RealVal(0)), (v[0], v[1]), (v[2], v[3])]
    d = {s: _d2(pts[s[0]], pts[s[1]]) for s in SIDES}
    others = [d[s] for s in SIDES if s != side]
    a, b = pts[side[0]], pts[side[1]]
    mx, my = (a[0] + b[0]) / 2, (a[1] + b[1]) / 2
    dx, dy = to_z3(dest.x, v, r3), to_z3(dest.y, v, r3)  # type: ignore[arg-type]
    constraints = [condition_z3(c, v, r3) for c in path.conditions]
    constraints += scalene(pts)
    constraints += [d[side] > o for o in others]
    constraints.append(z3.Or(dx != mx, dy != my))
    used = list(path_polys([path]))
    if any(not isinstance(k, Fraction) for p in used for k in p.terms.values()):
        constraints = [*facts, *constant_facts(z3, used), *constraints]
    return v, constraints, [dx, dy]


_PROOFS: dict[tuple[object, ...], PremiseProof] = {}


def prove_scalene_premise(algorithm: str, variant: str | None, model: Model) -> PremiseProof:
    """Decide (P) for ``algorithm``; on a model, look for a round that breaks Lemma 4 under
    ``model`` (once per robogram function, variant and model in a run)."""
    spec = get_algorithm(algorithm)
    key = (spec.robogram, variant, model)
    if key not in _PROOFS:
        _PROOFS[key] = _prove(algorithm, variant, model)
    return _PROOFS[key]


def _prove(algorithm: str, variant: str | None, model: Model) -> PremiseProof:
    import z3

    t0 = time.perf_counter()
    spec = get_algorithm(algorithm)
    embed = _shown_two()
    try:
        paths = robogram_paths(spec, variant, 2, embed=embed, feasible=z3_feasible(embed[0]))
        cross_check(spec, variant, paths, 2, embed=embed)
    except NotSymbolic as e:
        return PremiseProof("unknown", detail=f"the robogram is not followed symbolically: {e}")
    texts: list[str] = []
    decisions: list[Decision] = []
    failing: list[int] = []
    words, found = "", None
    cases = [(p, k, side) for p in paths for k in range(len(p.destinations)) for side in SIDES]
    for n, (path, k, side) in enumerate(cases, start=1):
        _, constraints, _ = _premise_query(z3, path, path.destinations[k], side)
        solver = z3.Solver()
        solver.add(*constraints)
        when = " and ".join(map(str, path.conditions)) or "always"
        head = (
            f"; Lemma 4's premise, case {n} of {len(cases)}: a robot at (0, 0) shown (x0, y0) then (x1, y1)\n"
            f"; path: {when}\n; destination {k + 1} of the path; longest side: {SIDE_NAMES[side]}\n"
            "; asserted: the path's conditions, no two equal sides, that side strictly longest, "
            "the destination not its midpoint\n; expected: unsat\n"
        )
        text = head + "(set-logic QF_NRA)\n" + solver.to_smt2()
        first = decide_within(text, "z3", GUARD, Z3_RLIMIT)
        if first == "sat":  # a model: the premise fails here (no second opinion needed)
            failing.append(n)
            if len(failing) <= ROUND_TRIES:  # its observation, for a whole round that breaks the lemma
                words, found = scalene_round(z3, algorithm, variant, model, paths, path, k, side)
            if found is not None:
                break
            continue
        d = Decision({"z3": first, "cvc5": decide_within(text, "cvc5", GUARD, CVC5_RLIMIT)})
        if not d.unsat:
            seconds = round(time.perf_counter() - t0, 1)
            why = (
                f"the solvers do not decide the premise's query {n} ({when}, longest side {SIDE_NAMES[side]}) "
                f"unsat: {d.answers}"
            )
            return PremiseProof("unknown", len(paths), n, seconds, why)
        texts.append(text)
        decisions.append(d)
    seconds = round(time.perf_counter() - t0, 1)
    if not failing:
        return PremiseProof(
            "proved", len(paths), len(cases), seconds, summary(decisions), tuple(texts), tuple(decisions)
        )
    path, _, side = cases[failing[0] - 1]
    when = " and ".join(map(str, path.conditions)) or "always"
    detail = (
        f"the premise fails: query {failing[0]} of {len(cases)} is satisfiable for z3 (a robot at (0, 0) shown "
        f"(x0, y0) then (x1, y1), on the path {when}, longest side {SIDE_NAMES[side]}); {words}"
    )
    return PremiseProof("fails", len(paths), len(cases), seconds, detail, found=found)


#: How many failing premise queries' observations are tried for a whole round.
ROUND_TRIES = 4


def exact_model(z3: Any, constraints: list[Any], variables: list[Any], rlimit: int = Z3_RLIMIT) -> list[Any] | None:
    """Exact values of ``variables`` satisfying ``constraints``, or None when z3 finds no
    model: a short rational near z3's value when the rest still has a model with it (an
    open set of solutions has rational points), else z3's own value (rational, quadratic or
    algebraic). Whoever uses the values replays what they build: nothing rests on them untried."""
    solver = z3.Solver()
    solver.set("rlimit", rlimit)
    solver.add(*constraints)
    if solver.check() != z3.sat:
        return None
    values: list[Any] = []
    for var in variables:
        value = solver.model().evaluate(var, model_completion=True)
        if not z3.is_rational_value(value) and z3.is_algebraic_value(value):
            near = value.approx(20).as_fraction()
            for den in (1, 2, 4, 8, 16, 64, 256, 1024, 10**6):
                guess = near.limit_denominator(den)
                solver.push()
                solver.add(var == z3.Q(guess.numerator, guess.denominator))
                if solver.check() == z3.sat:
                    value = z3.Q(guess.numerator, guess.denominator)
                    break
                solver.pop()
        solver.add(var == value)
        if solver.check() != z3.sat:
            return None
        values.append(algebraic_value(z3.simplify(value)))
    return None if any(v is None for v in values) else values


def z3_term(z3: Any, value: Any, r3: Any) -> Any:
    """A z3 term for an exact number of Q(sqrt3) (None for one of another field)."""
    if not isinstance(value, QSqrt3):
        return None
    a, b = Fraction(value.a), Fraction(value.b)
    return z3.Q(a.numerator, a.denominator) + z3.Q(b.numerator, b.denominator) * r3


def scalene_round(
    z3: Any,
    algorithm: str,
    variant: str | None,
    model: Model,
    paths: list[Path],
    path: Path,
    k: int,
    side: tuple[int, int],
) -> tuple[str, Trace | None]:
    """A round breaking Lemma 4 built on a model of the failing premise query: in words,
    and as a trace (None when z3 finds none)."""
    v, constraints, _ = _premise_query(z3, path, path.destinations[k], side)
    seen = exact_model(z3, constraints, v)
    if seen is None:
        return "z3 gives no exact model of the failing query", None
    a, b = Point(seen[0], seen[1]), Point(seen[2], seen[3])
    origin = Point(exact(0), exact(0))
    spec = get_algorithm(algorithm)
    wrong = spec.destinations(origin, (a, b), variant)[k]
    words = f"a robot at (0, 0) shown {a} then {b} goes to {wrong}"
    r3, facts = sqrt3_facts(z3)
    fixed = [(z3_term(z3, p.x, r3), z3_term(z3, p.y, r3)) for p in (origin, a, b, wrong)]
    if any(t is None for xy in fixed for t in xy):
        return words + " (numbers outside Q(sqrt3): no round is built from them)", None
    u, w = z3.Real("u"), z3.Real("w")
    pos = [*fixed[:3], (u, w)]
    where = [*facts, *constraints_of_four(z3, pos)]
    dest: list[tuple[Any, Any]] = [fixed[3]]
    options: list[list[tuple[tuple[int, ...], int, int, Any]]] = [[]]
    used = list(path_polys(paths))
    for robot in (1, 2, 3):
        dx, dy = z3.Real(f"dx{robot}"), z3.Real(f"dy{robot}")
        dest.append((dx, dy))
        mine: list[tuple[tuple[int, ...], int, int, Any]] = []
        for view in itertools.permutations([r for r in range(4) if r != robot], 2):
            offsets = [pos[j][axis] - pos[robot][axis] for j in view for axis in (0, 1)]
            for n, p in enumerate(paths):
                conds = [condition_z3(c, offsets, r3) for c in p.conditions]
                for m, d in enumerate(p.destinations):
                    gx = pos[robot][0] + to_z3(d.x, offsets, r3)  # type: ignore[arg-type]
                    gy = pos[robot][1] + to_z3(d.y, offsets, r3)  # type: ignore[arg-type]
                    mine.append((view, n, m, z3.And(*conds, dx == gx, dy == gy)))
        options.append(mine)
        where.append(z3.Or(*[o[3] for o in mine]))
    where += [z3.Or(p[0] != q[0], p[1] != q[1]) for p, q in itertools.combinations(dest, 2)]
    where += constant_facts(z3, used)
    values = exact_model(z3, where, [u, w])
    if values is None:
        return words + "; z3 finds no fourth point and views that give four different destinations", None
    q = (z3_term(z3, values[0], r3), z3_term(z3, values[1], r3))
    if q[0] is None or q[1] is None:
        return words + "; the fourth point z3 found is outside Q(sqrt3)", None
    solver = z3.Solver()
    solver.set("rlimit", Z3_RLIMIT)
    solver.add(*where, u == q[0], w == q[1])
    if solver.check() != z3.sat:
        return words + "; the fourth point does not keep a model", None
    m = solver.model()
    config = (origin, a, b, Point(values[0], values[1]))
    moves = [Move(0, (1, 2), choice=k if len(path.destinations) > 1 else None)]
    for robot in (1, 2, 3):
        order, n, choice, _ = next(o for o in options[robot] if z3.is_true(m.evaluate(o[3], model_completion=True)))
        moves.append(Move(robot, order, choice=choice if len(paths[n].destinations) > 1 else None))
    meta = {"title": "z3 found a round in which no two robots go to the same midpoint", "found_by": __name__}
    trace = Trace(algorithm, variant, model, config, (Step(tuple(moves)),), meta=meta)
    try:
        apply_step(config, trace.steps[0], spec, variant, model)
    except Exception as e:  # an illegal view under this model, say: nothing is claimed from it
        return words + f"; the round z3 found is not legal here ({e})", None
    return words, trace


def constraints_of_four(z3: Any, pos: Sequence[tuple[Any, Any]]) -> list[Any]:
    """Every one of the four triangles with no two equal sides (so the points are distinct)."""
    out = []
    for tri in itertools.combinations(range(4), 3):
        out += scalene([pos[i] for i in tri])
    return out
