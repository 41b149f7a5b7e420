"""Collinear robots gather: Lemma 1's gathering decided by a ranking argument, every step a query.

The setting: FSYNC rounds of N robots on one line; each robot's frame is any similarity
(rotated, scaled, mirrored or not) with its origin at the robot; the model's view rule;
non-rigid moves with any delta > 0 (a robot reaches its destination, or the adversary stops
it anywhere on the way after it has travelled delta). The argument (docs/proofs.md):

1. *frames*: symbolic execution of the robogram on a collinear observation in any frame
   (the robot at the origin, the points it sees at ``t_j * (c, e)``): on every path each
   branch condition is ``(c^2 + e^2)^k * q(t)`` and each destination is ``tau(t) * (c, e)``,
   with ``q`` and ``tau`` polynomials of the t's alone. So the branch taken and the
   destination in global coordinates do not depend on the frame, the destination lies on
   the line, and a round is a map of the line: robot i at x_i goes to
   ``x_i + tau(x_j - x_i, ...)`` on the path whose conditions hold.
2. *hull*: every destination lies between the outermost robots.
3. *ranking*: a round from span G > 0 ends with span at most G - min(delta, c G).
4. *endgame*: a rigid round from m >= 2 distinct positions ends on fewer.
5. *gathered stays*: on one point, every robot's destination is its own point.

Steps 2 to 5 are one z3 query each per way the robots stand on a line: which of them share
a point, and the order of the points, up to mirror image (the legal views depend only on
which robots share a point, under every view rule but the distance-based one, whose views
are among the stated ones). The positions and delta are free reals in that order, each
robot's destination any path of any legal view, each stop anywhere the model allows, and
the step's statement negated; unsat proves the step. Then: while G > delta each round takes
at least c delta off the span; once G <= delta every destination is within delta of its
robot (step 2), so every robot reaches it, the span stays <= delta (step 3) and the number
of positions falls each round (step 4) to one, which stays (step 5): gathered within
ceil((G0 - delta) / (c delta)) + N - 1 rounds, and for ever after.
"""

from __future__ import annotations

import itertools
import time
from collections.abc import Iterator
from dataclasses import dataclass, field, replace
from fractions import Fraction
from typing import Any

from algorithms.field import exact
from algorithms.geometry import Point
from algorithms.registry import get_algorithm
from verify.model.model import Model
from verify.model.views import legal_views
from verify.proofs.paths_z3 import condition_z3, constant_facts, sqrt3_facts, to_z3, z3_feasible
from verify.proofs.symbolic import Condition, Embedding, NotSymbolic, Poly, cross_check, robogram_paths

__all__ = [
    "CONSTANTS",
    "RANKED",
    "LinePath",
    "RankingProof",
    "line_paths",
    "norm_multiple",
    "partitions",
    "prove_ranking",
    "views_sharing",
]

#: Claims this argument decides: gathering from every collinear configuration.
RANKED = ("lemma-1/gathers",)
#: The fractions c tried for step 3, largest first (the first that holds is reported).
CONSTANTS = (Fraction(1, 2), Fraction(1, 3), Fraction(1, 4), Fraction(1, 6), Fraction(1, 8))
STEPS = ("frames", "hull", "ranking", "endgame", "gathered stays")


@dataclass(frozen=True, slots=True)
class LinePath:
    """A path of the robogram on a line: conditions on the t's and each destination's tau."""

    seen: int
    conditions: tuple[Condition, ...]  # polynomials in t_1..t_seen
    taus: tuple[Poly, ...]


@dataclass(frozen=True, slots=True)
class RankingProof:
    """ "proved" (every query unsat), "fails" (a step has a model: ``step``, ``detail``) or "unknown"."""

    status: str
    step: str = ""
    constant: Fraction | None = None
    queries: int = 0
    paths: dict[int, int] = field(default_factory=dict)  # observed points -> paths on a line
    partitions: int = 0
    seconds: float = 0.0
    detail: str = ""
    queries_text: tuple[str, ...] = ()
    #: How many unsat queries discharged each of steps 2 to 5 (step 1: ``paths``).
    steps: dict[str, int] = field(default_factory=dict)

    @property
    def rounds(self) -> str:
        """The bound on the rounds to gather, in words."""
        c = self.constant
        return f"ceil((G0 - delta) / ({c} delta)) + N - 1" if c is not None else ""


def _line(seen: int) -> Embedding:
    """The robot at the origin of its frame; the j-th point it sees at t_j * (c, e)."""

    def points(v: list[Poly]) -> list[Point]:
        c, e, ts = v[0], v[1], v[2:]
        zero = v[0] * 0
        return [Point(zero, zero), *(Point(t * c, t * e) for t in ts)]  # type: ignore[arg-type]

    return (2 + seen, points)


def _at(poly: Poly, values: dict[int, int]) -> Poly:
    """``poly`` with some variables replaced by integers (the others kept)."""
    terms: dict[tuple[int, ...], Any] = {}
    for mono, coeff in poly.terms.items():
        factor = Fraction(1)
        for j, val in values.items():
            factor *= Fraction(val) ** mono[j]
        m = tuple(0 if j in values else e for j, e in enumerate(mono))
        terms[m] = terms.get(m, 0) + coeff * factor
    return Poly(terms, poly.nvars, None)


def _same(p: Poly, q: Poly) -> bool:
    return not (p - q).terms


def _t_only(poly: Poly) -> Poly:
    """A polynomial of (c, e, t...) without c and e, as one of t alone."""
    return Poly({m[2:]: k for m, k in poly.terms.items()}, poly.nvars - 2, None)


def norm_multiple(image: Poly, plain: Poly, either_sign: bool = False) -> bool:
    """Whether image = (c^2 + e^2)^k * plain for some k (or minus that, with
    ``either_sign``), c and e the first two variables: what a branch condition must be to
    have the same truth whatever the frame (rotation and scale (c, e))."""
    nvars = image.nvars
    norm = Poly.variable(0, nvars, None) ** 2 + Poly.variable(1, nvars, None) ** 2
    scale = Poly({(0,) * nvars: Fraction(1)}, nvars, None)
    for _ in range(max((sum(m) for m in image.terms), default=0) // 2 + 1):
        if _same(image, plain * scale) or (either_sign and _same(image, -(plain * scale))):
            return True
        scale = scale * norm
    return False


def _frame_free(poly: Poly) -> Poly | None:
    """q with poly = (c^2 + e^2)^k * q(t) for some k, or None."""
    q = _at(poly, {0: 1, 1: 0})
    return _t_only(q) if norm_multiple(poly, q) else None


_LINE_PATHS: dict[tuple[object, str | None, int], tuple[LinePath, ...]] = {}


def line_paths(algorithm: str, variant: str | None, seen: int) -> tuple[LinePath, ...]:
    """Step 1 for ``seen`` observed points: the robogram's paths on a line, in any frame.

    Raises NotSymbolic when the robogram cannot be followed or a condition or destination
    depends on the frame (then the argument does not apply)."""
    spec = get_algorithm(algorithm)
    key = (spec.robogram, variant, seen)
    if key in _LINE_PATHS:
        return _LINE_PATHS[key]
    embed = _line(seen)
    paths = robogram_paths(spec, variant, seen, feasible=z3_feasible(embed[0]), embed=embed)
    cross_check(spec, variant, paths, seen, embed=embed)
    out = []
    for path in paths:
        conds = []
        for cond in path.conditions:
            q = _frame_free(cond.poly)
            if q is None:
                raise NotSymbolic(f"the branch {cond} depends on the robot's frame, not only on the points")
            conds.append(Condition(q, cond.relation, cond.holds))
        taus = []
        for dest in path.destinations:
            tau = _at(dest.x, {0: 1, 1: 0})  # type: ignore[arg-type]
            c, e = Poly.variable(0, embed[0], None), Poly.variable(1, embed[0], None)
            if not (_same(dest.x, tau * c) and _same(dest.y, tau * e)):  # type: ignore[arg-type]
                raise NotSymbolic("a destination leaves the line of the points, or depends on the frame")
            taus.append(_t_only(tau))
        out.append(LinePath(seen, tuple(conds), tuple(taus)))
    _LINE_PATHS[key] = tuple(out)
    return _LINE_PATHS[key]


def _orders(n: int) -> Iterator[list[list[int]]]:
    """Every way the robots 0..n-1 can stand on a line, up to its direction: the points
    they share (a partition) in an order from left to right, each order or its mirror
    image (every frame may be mirrored, so a robot computes the mirror image of what it
    computes in the mirrored configuration)."""
    for part in partitions(list(range(n))):
        for order in itertools.permutations(part):
            if len(order) < 2 or order[0][0] < order[-1][0]:
                yield list(order)


def partitions(items: list[int]) -> Iterator[list[list[int]]]:
    """Every way to split ``items`` into non-empty blocks (which robots share a point)."""
    if not items:
        yield []
        return
    first, rest = items[0], items[1:]
    for part in partitions(rest):
        for i in range(len(part)):
            yield [*part[:i], [first, *part[i]], *part[i + 1 :]]
        yield [[first], *part]


def views_sharing(model: Model, blocks: list[list[int]]) -> list[list[tuple[int, ...]]]:
    """Each robot's legal views when the robots share points as ``blocks`` say (the
    distance-based rule: the stated rule's views, among which its own are)."""
    if model.view_rule == "distance":
        model = replace(model, view_rule="others")
    where = {r: b for b, block in enumerate(blocks) for r in block}
    config = [Point(exact(where[r]), exact(0)) for r in range(model.n)]
    return [list(legal_views(config, i, model)) for i in range(model.n)]


class _Round:
    """One round of one partition as z3 terms: positions x, destinations d, stops y, delta."""

    def __init__(self, z3: Any, algorithm: str, variant: str | None, model: Model, blocks: list[list[int]]) -> None:
        n = model.n
        self.z3, self.blocks = z3, blocks
        self.x = [z3.Real(f"x{i}") for i in range(n)]
        self.d = [z3.Real(f"d{i}") for i in range(n)]
        self.y = [z3.Real(f"y{i}") for i in range(n)]
        self.delta = z3.Real("delta")
        self.lo, self.hi = z3.Real("lo"), z3.Real("hi")
        r3, facts = sqrt3_facts(z3)
        x = self.x
        self.facts = [*facts, self.delta > 0]
        for block in blocks:
            self.facts += [x[r] == x[block[0]] for r in block[1:]]
        # the blocks in their order along the line (left to right)
        self.facts += [x[a[0]] < x[b[0]] for a, b in itertools.pairwise(blocks)]
        self.facts += [self.lo == x[blocks[0][0]], self.hi == x[blocks[-1][0]]]
        where = {r: b for b, block in enumerate(blocks) for r in block}
        # A path's conditions, given the order: those it implies are left out (for the
        # paper's robogram the order decides every branch, so the queries are linear).
        given = z3.SolverFor("QF_NRA")
        given.add(*self.facts)
        self.dests = []
        used: list[Poly] = []  # every polynomial the round uses: its constants need their facts
        for i, views in enumerate(views_sharing(model, blocks)):
            options = []
            for view in views:
                shown = [j for j in view if where[j] != where[i]]
                t = [x[j] - x[i] for j in shown]
                for path in line_paths(algorithm, variant, len(shown)):
                    used += [c.poly for c in path.conditions] + list(path.taus)
                    conds = _needed(z3, given, [condition_z3(c, t, r3) for c in path.conditions])
                    if conds is not None:
                        options += [z3.And(*conds, self.d[i] == x[i] + to_z3(tau, t, r3)) for tau in path.taus]
            self.dests.append(z3.Or(*options))
        if "sqrt3" not in " ".join(map(str, self.dests)):
            self.facts = self.facts[2:]  # sqrt3 and its facts are not needed (they make it nonlinear)
        self.facts += constant_facts(z3, used)
        self.stops = []
        for xi, di, yi in zip(x, self.d, self.y, strict=True):
            if model.rigid:
                self.stops.append(yi == di)
                continue
            on_way = z3.Or(z3.And(xi <= yi, yi <= di), z3.And(di <= yi, yi <= xi))
            far = z3.Or(yi == di, yi - xi >= self.delta, xi - yi >= self.delta)
            self.stops.append(z3.And(on_way, far))

    def negation(self, step: str, constant: Fraction) -> list[Any]:
        z3, x, d, y = self.z3, self.x, self.d, self.y
        if step == "hull":
            return [*self.dests, z3.Or(*[z3.Or(v < self.lo, v > self.hi) for v in d])]
        if step == "ranking":
            span, gain = self.hi - self.lo, z3.Real("gain")
            c = z3.Q(constant.numerator, constant.denominator)
            bound = [gain <= self.delta, gain <= c * span, z3.Or(gain == self.delta, gain == c * span)]
            wider = z3.Or(*[y[a] - y[b] > span - gain for a, b in itertools.permutations(range(len(x)), 2)])
            return [*self.dests, *self.stops, *bound, wider]
        if step == "endgame":
            m = len(self.blocks)
            apart = [z3.And(*[d[a] != d[b] for a, b in itertools.combinations(s, 2)]) for s in _subsets(len(x), m)]
            return [*self.dests, z3.Or(*apart)]
        return [*self.dests, z3.Or(*[di != xi for di, xi in zip(d, x, strict=True)])]  # gathered stays


def _needed(z3: Any, given: Any, conds: list[Any]) -> list[Any] | None:
    """The conditions the facts of ``given`` do not imply, or None if they exclude them all
    together (an unknown answer keeps the condition: nothing is dropped unless decided)."""
    given.push()
    given.add(*conds)
    excluded = given.check() == z3.unsat
    given.pop()
    if excluded:
        return None
    kept = []
    for c in conds:
        given.push()
        given.add(z3.Not(c))
        if given.check() != z3.unsat:
            kept.append(c)
        given.pop()
    return kept


def _subsets(n: int, m: int) -> list[tuple[int, ...]]:
    return list(itertools.combinations(range(n), m))


_PROOFS: dict[tuple[object, ...], RankingProof] = {}


def prove_ranking(algorithm: str, variant: str | None, model: Model) -> RankingProof:
    """Decide steps 1 to 5 for ``algorithm`` under ``model`` (FSYNC); "fails" names the
    first step with a model, and the partition and destinations z3 found. Once per
    robogram function and model in a run."""
    key = (get_algorithm(algorithm).robogram, variant, model.scheduler, model.n, model.k, model.rigid, model.view_rule)
    if key not in _PROOFS:
        _PROOFS[key] = _prove(algorithm, variant, model)
    return _PROOFS[key]


def _prove(algorithm: str, variant: str | None, model: Model) -> RankingProof:
    t0 = time.perf_counter()
    if model.scheduler != "fsync":
        return RankingProof("unknown", detail=f"the argument is about FSYNC rounds, not {model.scheduler}")
    try:
        sizes = {len(v) for views in views_sharing(model, [[r] for r in range(model.n)]) for v in views}
        paths = {s: len(line_paths(algorithm, variant, s)) for s in range(max(sizes) + 1)}
    except NotSymbolic as e:
        return RankingProof("fails", "frames", detail=str(e))
    import z3

    rounds = [_Round(z3, algorithm, variant, model, blocks) for blocks in _orders(model.n)]
    for rnd in rounds:  # no case is vacuous: each has a round (else the queries prove nothing)
        solver = z3.Solver()
        solver.add(*rnd.facts, *rnd.dests, *rnd.stops)
        if solver.check() != z3.sat:
            where = " | ".join(",".join(map(str, b)) for b in rnd.blocks)
            return RankingProof("unknown", "cases", detail=f"no round found for the robots standing as {where}")
    for constant in CONSTANTS:  # the largest c for which step 3 holds
        out = _attempt(rounds, constant)
        if out.status == "proved" or out.step != "ranking" or constant == CONSTANTS[-1]:
            break
    return replace(out, paths=paths, seconds=round(time.perf_counter() - t0, 1))


def _attempt(rounds: list[_Round], constant: Fraction) -> RankingProof:
    import z3

    texts: list[str] = []
    queries = 0
    steps = dict.fromkeys(STEPS[1:], 0)
    for step in STEPS[1:]:
        for rnd in rounds:
            blocks = rnd.blocks
            if (step == "gathered stays") != (len(blocks) == 1):
                continue
            solver = z3.Solver()
            solver.set("rlimit", 20_000_000)
            solver.add(*rnd.facts, *rnd.negation(step, constant))
            answer = solver.check()
            queries += 1
            if answer == z3.unsat:
                steps[step] += 1
                texts.append(_comment(step, blocks, constant) + "(set-logic QF_NRA)\n" + solver.to_smt2())
                continue
            kind = "fails" if answer == z3.sat else "unknown"
            detail = _model_text(solver, rnd) if answer == z3.sat else "z3: unknown"
            return RankingProof(kind, step, constant, queries, partitions=len(rounds), detail=detail)
    return RankingProof("proved", "", constant, queries, partitions=len(rounds), queries_text=tuple(texts), steps=steps)


def _comment(step: str, blocks: list[list[int]], constant: Fraction) -> str:
    where = " | ".join(",".join(map(str, b)) for b in blocks)
    says = {
        "hull": "a destination outside the outermost robots",
        "ranking": f"a round whose span ends above G - min(delta, {constant} G)",
        "endgame": "a rigid round that ends on as many distinct positions",
        "gathered stays": "a gathered robot that leaves",
    }[step]
    head = f"; step: {step}; the robots on each point, from left to right: {where}\n"
    return head + f"; asserted: {says}\n; expected: unsat\n"


def _model_text(solver: Any, rnd: _Round) -> str:
    m = solver.model()

    def val(v: Any) -> str:
        return str(m.evaluate(v, model_completion=True))

    xs = ", ".join(val(v) for v in rnd.x)
    ds = ", ".join(val(v) for v in rnd.d)
    ys = ", ".join(val(v) for v in rnd.y)
    return f"positions {xs}, destinations {ds}, stops {ys}, delta {val(rnd.delta)}"
