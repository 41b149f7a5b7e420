"""The span shrinks in every FSYNC round: Lemma 5's strict reading decided, every step a check.

The argument (docs/proofs.md), for a round that starts ungathered with span G (the largest
distance between two robots), under every view, frame, delta and stop of the model:

1. *convexity*: on every path of the robogram, each destination is a fixed convex
   combination of the robot's own point and the points it sees, and none is one of the
   points it sees (symbolic execution, each path cross-checked on exact inputs).
2. *geometry* (a fact about the plane): every new position lies in the hull H of the old
   ones (a stop lies on the segment to the destination); two points of H at distance G
   are both extreme points of H (the squared distance to a point is strictly convex); and
   a new position that is an extreme point of H is the robot's own old point on a path
   whose destination is its own point: a point strictly inside a segment, or a convex
   combination of two or more distinct points with positive weights, is not extreme.
   So a round ends with span G only if two robots at distance G both *stay*: each takes a
   path of the robogram whose destination is its own point.
3. *frames*: the conditions of every such path are invariant under rotation, scaling and
   mirroring of what the robot sees (each is (c^2 + e^2)^k times itself after the map
   (c, e)), so they can be stated in global coordinates.
4. *no two stay apart*: for each way the robots share points, each pair of points u, v, each
   legal view of a robot on each and each staying path of each: z3 decides unsat "u and v
   at distance G, no two robots farther apart, and both paths' conditions hold" (u and v
   put at (0, 0) and (1, 0), which step 3 allows).
"""

from __future__ import annotations

import itertools
import time
from dataclasses import dataclass, replace
from fractions import Fraction
from typing import Any

from algorithms.field import QSqrt3
from algorithms.geometry import Point
from algorithms.registry import get_algorithm
from verify.model.model import Model
from verify.model.semantics import Move, Step
from verify.model.trace import Trace
from verify.model.views import legal_views
from verify.proofs.paths_z3 import condition_z3, constant_facts, exact_value, sqrt3_facts, to_z3
from verify.proofs.ranking import norm_multiple, partitions, views_sharing
from verify.proofs.solvers import decide_within
from verify.proofs.symbolic import Condition, NotSymbolic, Poly, affine_coefficients, cross_check, robogram_paths

__all__ = ["STRICT", "StrictProof", "prove_strict", "staying_paths"]

#: Claims this argument decides: the span shrinks in every round that starts ungathered.
STRICT = ("lemma-5/strict",)


@dataclass(frozen=True, slots=True)
class StrictProof:
    """ "proved" (every query unsat), "fails" (``step``: which one, ``detail``) or "unknown"."""

    status: str
    step: str = ""
    queries: int = 0
    paths: int = 0  # paths of the robogram, every number of observed points
    staying: int = 0  # of them, paths whose destination is the robot's own point
    cases: int = 0  # ways the robots share points, with two points or more
    seconds: float = 0.0
    detail: str = ""
    queries_text: tuple[str, ...] = ()
    #: For "fails": the round z3's model describes, for whoever replays it (None when its
    #: numbers are not in Q(sqrt3)).
    found: Trace | None = None


def _substitute(poly: Poly, values: list[Poly]) -> Poly:
    out = poly.at(values)  # type: ignore[arg-type]
    return out if isinstance(out, Poly) else Poly({(0,) * values[0].nvars: out}, values[0].nvars, None)


def _invariant(poly: Poly, seen: int, relation: str) -> bool:
    """Whether ``poly`` (the robot at the origin, its observed points w_1..w_seen) becomes
    (c^2 + e^2)^k * itself when every w_j is rotated and scaled by (c, e), mirrored or not
    (or minus that, for a condition ``== 0``, whose truth a sign does not change)."""
    nvars = 2 + 2 * seen
    v = [Poly.variable(j, nvars, None) for j in range(nvars)]
    zero = v[0] * 0
    c, e, w = v[0], v[1], v[2:]
    plain = _substitute(poly, [zero, zero, *w])
    for mirror in (False, True):
        moved: list[Poly] = [zero, zero]
        for j in range(seen):
            x, y = w[2 * j], (-w[2 * j + 1] if mirror else w[2 * j + 1])
            moved += [c * x - e * y, e * x + c * y]
        if not norm_multiple(_substitute(poly, moved), plain, either_sign=relation == "=="):
            return False
    return True


_STAYING: dict[tuple[object, str | None, int], tuple[int, tuple[tuple[Condition, ...], ...]]] = {}


def staying_paths(algorithm: str, variant: str | None, seen: int) -> tuple[int, tuple[tuple[Condition, ...], ...]]:
    """Steps 1 and 3 for ``seen`` observed points: the number of paths, and the conditions
    (robot at the origin) of each path whose destination is the robot's own point.

    Raises NotSymbolic when a step fails (its message says which and where)."""
    spec = get_algorithm(algorithm)
    key = (spec.robogram, variant, seen)
    if key in _STAYING:
        return _STAYING[key]
    paths = robogram_paths(spec, variant, seen)  # every outcome of every branch: a cover of every input
    cross_check(spec, variant, paths, seen)
    staying = []
    for path in paths:
        for dest in path.destinations:
            weights = affine_coefficients(dest, seen)
            when = " and ".join(map(str, path.conditions)) or "always"
            if weights is None or any(w < 0 for w in weights) or sum(weights) != 1:
                raise NotSymbolic(f"convexity: the destination {dest} is not a convex combination when {when}")
            if sum(w > 0 for w in weights) > 1:
                continue
            if weights[0] != 1:
                raise NotSymbolic(f"convexity: the destination is a point the robot sees when {when}")
            if not all(_invariant(cond.poly, seen, cond.relation) for cond in path.conditions):
                raise NotSymbolic(f"frames: a condition of the staying path when {when} depends on the frame")
            staying.append(path.conditions)
    _STAYING[key] = (len(paths), tuple(staying))
    return _STAYING[key]


_PROOFS: dict[tuple[object, ...], StrictProof] = {}


def prove_strict(algorithm: str, variant: str | None, model: Model) -> StrictProof:
    """Decide steps 1, 3 and 4 for ``algorithm`` under ``model`` (once per robogram and model)."""
    rule = "others" if model.view_rule == "distance" else model.view_rule  # see views_sharing
    key = (get_algorithm(algorithm).robogram, variant, model.scheduler, model.n, model.k, rule)
    if key not in _PROOFS:
        _PROOFS[key] = _prove(algorithm, variant, model)
    return _PROOFS[key]


def _prove(algorithm: str, variant: str | None, model: Model) -> StrictProof:
    import z3

    t0 = time.perf_counter()
    if model.scheduler != "fsync":
        return StrictProof(
            "unknown", detail=f"the argument is about FSYNC rounds (every robot acts), not {model.scheduler}"
        )
    n = model.n
    sizes = {len(v) for views in views_sharing(model, [[r] for r in range(n)]) for v in views}
    try:
        found = {s: staying_paths(algorithm, variant, s) for s in range(max(sizes) + 1)}
    except NotSymbolic as e:
        step, _, why = str(e).partition(": ")
        return StrictProof("fails", step if step in ("convexity", "frames") else "convexity", detail=why or str(e))
    paths = sum(total for total, _ in found.values())
    staying = sum(len(conds) for _, conds in found.values())
    texts: list[str] = []
    cases = 0
    done: set[tuple[object, ...]] = set()
    # the most distinct points first: where a robogram fails, it fails most often there
    for blocks in sorted(partitions(list(range(n))), key=lambda b: -len(b)):
        if len(blocks) < 2:
            continue
        cases += 1
        views = views_sharing(model, blocks)
        where = {r: b for b, block in enumerate(blocks) for r in block}
        for bu, bv in itertools.combinations(range(len(blocks)), 2):
            u, v = blocks[bu][0], blocks[bv][0]
            for view_u, view_v in itertools.product(views[u], views[v]):
                shown_u = [j for j in view_u if where[j] != where[u]]
                shown_v = [j for j in view_v if where[j] != where[v]]
                key = _shape(blocks, bu, bv, {where[j] for j in shown_u}, {where[j] for j in shown_v})
                if key in done:
                    continue  # the same case with the robots renamed, or u and v swapped
                done.add(key)
                # every order of the shown points (a renamed case may list them in another)
                orders = itertools.product(itertools.permutations(shown_u), itertools.permutations(shown_v))
                for (order_u, order_v), conds_u, conds_v in (
                    (o, cu, cv) for o in orders for cu in found[len(shown_u)][1] for cv in found[len(shown_v)][1]
                ):
                    core, extra, why, spots = _query(
                        z3, n, blocks, u, v, list(order_u), list(order_v), conds_u, conds_v
                    )
                    text, answer, relaxed = _decide(z3, core, extra)
                    second = decide_within(text, "cvc5", GUARD, CVC5_RLIMIT) if answer == "unsat" else answer
                    if answer != "unsat" or second != "unsat":
                        kind = "fails" if "sat" in (answer, second) else "unknown"
                        seconds = round(time.perf_counter() - t0, 1)
                        if kind != "fails":
                            detail = f"{why}: z3 {answer}, cvc5 {second}"
                            return StrictProof(
                                kind, "stay apart", len(texts) + 1, paths, staying, cases, seconds, detail
                            )
                        views_uv = {u: tuple(order_u), v: tuple(order_v)}
                        what, trace = _model(z3, core + extra, spots, views_uv, algorithm, variant, model)
                        detail = f"{why}: {what}"
                        return StrictProof(
                            kind, "stay apart", len(texts) + 1, paths, staying, cases, seconds, detail, found=trace
                        )
                    note = "; the disequalities left out (a weaker statement: its unsat proves the case)\n" * relaxed
                    texts.append(f"; step: no two stay apart; {why}\n{note}; expected: unsat\n" + text)
    seconds = round(time.perf_counter() - t0, 1)
    return StrictProof("proved", "", len(texts), paths, staying, cases, seconds, "", tuple(texts))


def _shape(blocks: list[list[int]], bu: int, bv: int, sees_u: set[int], sees_v: set[int]) -> tuple[object, ...]:
    """A case up to the names of the robots and the order of u and v: how many robots stand
    on each point and which points each of the two sees. Robots are anonymous and the
    conditions of a staying path do not depend on the frame (a mirror image swaps u and v),
    so two cases of one shape are the same query (each is asked for every order in which
    its robots' views list the points they show, and every staying path)."""
    others = [b for b in range(len(blocks)) if b not in (bu, bv)]
    shapes = []
    for first, second, sees_1, sees_2 in ((bu, bv, sees_u, sees_v), (bv, bu, sees_v, sees_u)):
        for order in itertools.permutations(others):
            name = {first: -2, second: -1, **{b: i for i, b in enumerate(order)}}
            sizes = tuple(len(blocks[b]) for b in (first, second, *order))
            shapes.append((sizes, tuple(sorted(name[b] for b in sees_1)), tuple(sorted(name[b] for b in sees_2))))
    return min(shapes)


def _query(
    z3: Any,
    n: int,
    blocks: list[list[int]],
    u: int,
    v: int,
    shown_u: list[int],
    shown_v: list[int],
    conds_u: tuple[Condition, ...],
    conds_v: tuple[Condition, ...],
) -> tuple[list[Any], list[Any], str, list[tuple[Any, Any]]]:
    """The case as z3 constraints: those always given, the disequalities, in words, and each
    robot's position as z3 terms.

    A similarity puts u at (0, 0) and v at (1, 0); the robots on each other point share
    its two variables. The linear consequences of the equalities (Gaussian elimination of
    their nonlinear monomials) are added as hints: consequences, so the case is the same,
    and z3 needs them to be fast here."""
    at = {r: b for b, block in enumerate(blocks) for r in block}
    others = [b for b in range(len(blocks)) if b not in (at[u], at[v])]
    nvars = 2 * len(others)
    var = [Poly.variable(j, nvars, None) for j in range(nvars)]
    zero, one = Poly({}, nvars, None), Poly({(0,) * nvars: Fraction(1)}, nvars, None)
    pos = {at[u]: (zero, zero), at[v]: (one, zero)}
    pos.update({b: (var[2 * i], var[2 * i + 1]) for i, b in enumerate(others)})
    values = [z3.Real(f"{axis}{b}") for b in others for axis in "xy"]
    r3, facts = sqrt3_facts(z3)

    def z(poly: Poly) -> Any:
        return to_z3(poly, values, r3)

    core: list[Any] = []
    extra = [z3.Or(z(pa[0] - pb[0]) != 0, z(pa[1] - pb[1]) != 0) for pa, pb in itertools.combinations(pos.values(), 2)]
    for pa, pb in itertools.combinations(pos.values(), 2):  # u and v are a farthest pair
        dx, dy = pa[0] - pb[0], pa[1] - pb[1]
        core.append(z(dx * dx + dy * dy - 1) <= 0)
    equal: list[Poly] = []
    for robot, shown, conds in ((u, shown_u, conds_u), (v, shown_v, conds_v)):
        own = pos[at[robot]]
        offsets = [zero, zero]
        for j in shown:
            offsets += [pos[at[j]][0] - own[0], pos[at[j]][1] - own[1]]
        for c in conds:
            poly = _substitute(c.poly, offsets)
            (extra if c.relation == "==" and not c.holds else core).append(
                condition_z3(replace(c, poly=poly), values, r3)
            )
            if c.relation == "==" and c.holds:
                equal.append(poly)
    core += [z(p) == 0 for p in _linear_consequences(equal)]
    if any(isinstance(k, QSqrt3) for c in (*conds_u, *conds_v) for k in c.poly.terms.values()):
        core += facts
    core += constant_facts(z3, (c.poly for c in (*conds_u, *conds_v)))  # those of other fields
    where = " | ".join(",".join(map(str, b)) for b in blocks)
    why = (
        f"robots on each point: {where}; robot {u} (shown {shown_u}) and robot {v} (shown {shown_v}) "
        "both stay, at distance G"
    )
    zero_z3 = z3.RealVal(0)
    return core, extra, why, [(zero_z3 + z(pos[at[r]][0]), zero_z3 + z(pos[at[r]][1])) for r in range(n)]


def _linear_consequences(polys: list[Poly]) -> list[Poly]:
    """Polynomials of degree <= 1 in the span of ``polys`` (each = 0 where all of them are):
    row reduction with the monomials of higher degree eliminated first."""
    rows = [dict(p.terms) for p in polys if p.terms]
    if not rows:
        return []
    nvars = polys[0].nvars
    monos = sorted({m for r in rows for m in r}, key=lambda m: (-sum(m), m))
    out: list[dict[Any, Any]] = []
    for mono in monos:
        if sum(mono) <= 1:
            break
        pivot = next((r for r in rows if r.get(mono)), None)
        if pivot is None:
            continue
        rows.remove(pivot)
        for r in rows:
            if r.get(mono):
                factor = r[mono] / pivot[mono]
                for m, k in pivot.items():
                    r[m] = r.get(m, 0) - factor * k
                for m in [m for m, k in r.items() if not k]:
                    del r[m]
        out.append(pivot)
    linear = [r for r in rows if r and all(sum(m) <= 1 for m in r)]
    return [Poly(r, nvars, None) for r in linear]


#: Deterministic resource limits (the same answers on any machine), and a guard in seconds
#: on each child process (a solver can run past its own limits).
Z3_RLIMIT, CVC5_RLIMIT, GUARD = 20_000_000, 5_000_000, 60.0


def _decide(z3: Any, core: list[Any], extra: list[Any]) -> tuple[str, str, bool]:
    """The query's text, z3's answer, and whether the disequalities were left out: without
    them first (nonlinear disequalities slow z3 down by orders of magnitude, and a weaker
    statement that is unsat proves the case), then, if that is not unsat, all of it. Each
    solve is a fresh z3 in a child process (z3's state across many queries in one process
    can make a query that takes milliseconds alone run for minutes)."""
    for relaxed in (True, False):
        solver = z3.Solver()
        solver.add(*core, *([] if relaxed else extra))
        text = "(set-logic QF_NRA)\n" + solver.to_smt2()
        answer = decide_within(text, "z3", GUARD, Z3_RLIMIT)
        if answer == "unsat" or not extra:
            return text, answer, relaxed and bool(extra)
    return text, answer, False


def _model(
    z3: Any,
    constraints: list[Any],
    spots: list[tuple[Any, Any]],
    views: dict[int, tuple[int, ...]],
    algorithm: str,
    variant: str | None,
    model: Model,
) -> tuple[str, Trace | None]:
    """z3's model in words, and as the one FSYNC round it describes (the two robots shown
    what the case says, the others any legal view, global axes, every move to its end) when
    its numbers lie in Q(sqrt3)."""
    solver = z3.Solver()
    solver.set("rlimit", Z3_RLIMIT)
    solver.add(*constraints)
    if solver.check() != z3.sat:
        return "z3 finds the case satisfiable only without its disequalities", None
    m = solver.model()
    text = [tuple(str(m.evaluate(c, model_completion=True)) for c in xy) for xy in spots]
    words = ", ".join(f"robot {r} at ({x}, {y})" for r, (x, y) in enumerate(text))
    coords = [tuple(exact_value(m.evaluate(c, model_completion=True)) for c in xy) for xy in spots]
    if any(c is None for xy in coords for c in xy):
        return words, None
    config = tuple(Point(x, y) for x, y in coords)  # type: ignore[arg-type]
    moves = tuple(Move(r, views.get(r) or next(iter(legal_views(config, r, model)))) for r in range(model.n))
    meta = {"title": "z3 found a round in which the span does not shrink", "found_by": "verify.proofs.strict_span"}
    return words, Trace(algorithm, variant, model, config, (Step(moves),), meta=meta)
