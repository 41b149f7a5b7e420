"""Lemma 1, first part, decided from the robogram's code: on a line, some two robots compute
the same destination.

The claim: for every configuration of the robots on one line (co-located robots allowed,
not all on one point) and every legal view assignment, in every frame, two robots compute
the same destination (every robot acts in an FSYNC round; under SSYNC, any two or more
that the scheduler activates). The argument, each step a check:

1. *Frames* (:func:`verify.proofs.ranking.line_paths`, the step 1 of the ranking argument):
   the robogram run symbolically on a collinear observation in any frame (the robot at the
   origin, the j-th point it is shown at ``t_j * (c, e)``): on every path each branch
   condition is ``(c^2 + e^2)^k * q(t)`` and each destination ``tau(t) * (c, e)``, each path
   cross-checked against the robogram on exact inputs. So the branch a robot takes and its
   destination in global coordinates do not depend on its frame: robot i at x_i shown the
   robots j_1, j_2, ... (in that order) goes to ``x_i + tau(x_j1 - x_i, ...)`` on the path
   whose conditions hold.
2. *The round*, one z3 query per way the robots stand on a line (which of them share a
   point, and the order of the points, up to mirror image: a mirrored frame is a frame, so
   the mirrored configuration gives the mirrored destinations): the positions free reals in
   that order; each robot's destination any path of any legal view, in every order in
   which the view lists its points (the order is the adversary's too); and the claim
   negated (every two robots' destinations different). Unsat for every case proves the
   claim. A preliminary query per case checks that the case has a round at all (no case is
   vacuous). A model is a round: the positions (exact, rational where z3's solutions allow),
   each robot's view in the order z3 chose, global axes for every robot, which is replayed.
"""

from __future__ import annotations

import itertools
import time
from dataclasses import dataclass, field
from typing import Any

from algorithms.field import QSqrt3, exact
from algorithms.geometry import Point
from algorithms.registry import get_algorithm
from verify.model.model import Model
from verify.model.semantics import Move, Step, apply_step
from verify.model.trace import Trace
from verify.proofs.code_premises import exact_model, z3_term
from verify.proofs.paths_z3 import condition_z3, constant_facts, sqrt3_facts, to_z3
from verify.proofs.ranking import LinePath, _needed, _orders, line_paths, views_sharing
from verify.proofs.symbolic import NotSymbolic, Poly

__all__ = ["CollinearProof", "collinear_same_destination"]

#: A deterministic resource limit for each query (the same answer on any machine).
RLIMIT = 20_000_000


@dataclass(frozen=True, slots=True)
class CollinearProof:
    """ "proved" (every case unsat), "fails" (a case has a model: ``detail``; ``found`` is
    the round it describes, when one could be built) or "unknown" (with the reason)."""

    status: str
    cases: int = 0  # ways the robots stand on a line, up to mirror image
    queries: int = 0  # one per case: the claim negated
    paths: dict[int, int] = field(default_factory=dict)  # observed points -> paths on a line
    options: int = 0  # (robot, ordered view, path, destination) choices, summed over the cases
    seconds: float = 0.0
    detail: str = ""
    found: Trace | None = None
    queries_text: tuple[str, ...] = ()


def _compositions(total: int) -> list[tuple[int, ...]]:
    """Ordered ways of splitting ``total`` robots over 2 or more distinct points of a line."""
    out = []
    for k in range(2, total + 1):
        for cuts in itertools.combinations(range(1, total), k - 1):
            bounds = (0,) + cuts + (total,)
            out.append(tuple(bounds[i + 1] - bounds[i] for i in range(k)))
    return out


class _Case:
    """One way the robots stand on a line, as z3 terms: positions x, destinations d, the
    facts of the order, each robot's options and the claim negated."""

    def __init__(self, z3: Any, paths: dict[int, tuple[LinePath, ...]], model: Model, blocks: list[list[int]]) -> None:
        n = model.n
        self.blocks = blocks
        self.x = [z3.Real(f"x{i}") for i in range(n)]
        self.d = [z3.Real(f"d{i}") for i in range(n)]
        x, d = self.x, self.d
        r3, facts = sqrt3_facts(z3)
        self.facts: list[Any] = []
        for block in blocks:
            self.facts += [x[r] == x[block[0]] for r in block[1:]]
        self.facts += [x[a[0]] < x[b[0]] for a, b in itertools.pairwise(blocks)]
        where = {r: b for b, block in enumerate(blocks) for r in block}
        given = z3.SolverFor("QF_NRA")
        given.add(*self.facts)
        used: list[Poly] = []
        #: each robot's options: (the view in the order it lists the robots, the index of the
        #: destination among the path's, the formula)
        self.options: list[list[tuple[tuple[int, ...], int | None, Any]]] = []
        for i, views in enumerate(views_sharing(model, blocks)):
            mine: list[tuple[tuple[int, ...], int | None, Any]] = []
            for view in views:
                orders: set[tuple[int, ...]] = set()
                for perm in itertools.permutations(view):
                    shown = [j for j in perm if where[j] != where[i]]
                    points = tuple(where[j] for j in shown)
                    if points in orders:
                        continue  # the same points in the same order (a robot on the observer's point moved)
                    orders.add(points)
                    t = [x[j] - x[i] for j in shown]
                    for path in paths[len(shown)]:
                        used += [c.poly for c in path.conditions] + list(path.taus)
                        conds = _needed(z3, given, [condition_z3(c, t, r3) for c in path.conditions])
                        if conds is None:
                            continue
                        for k, tau in enumerate(path.taus):
                            choice = k if len(path.taus) > 1 else None
                            mine.append((perm, choice, z3.And(*conds, d[i] == x[i] + to_z3(tau, t, r3))))
            self.options.append(mine)
        self.dests = [z3.Or(*[f for _, _, f in mine]) for mine in self.options]
        if any(isinstance(k, QSqrt3) for p in used for k in p.terms.values()):
            self.facts = [*facts, *self.facts]
        self.facts += constant_facts(z3, used)
        pairs = [d[a] != d[b] for a, b in itertools.combinations(range(n), 2)]
        # FSYNC: every robot acts, so the claim fails when all destinations differ; SSYNC: the
        # scheduler may activate any two, so it fails when two robots' destinations differ
        self.negation = z3.And(*pairs) if model.scheduler == "fsync" else z3.Or(*pairs)

    def where(self) -> str:
        return " | ".join(",".join(map(str, b)) for b in self.blocks)


_PROOFS: dict[tuple[object, ...], CollinearProof] = {}


def collinear_same_destination(model: Model, variant: str | None = None, algorithm: str = "gather42") -> CollinearProof:
    """Decide Lemma 1's first part for ``algorithm`` under ``model`` (steps 1 and 2 of the
    module's argument), once per robogram function and model in a run."""
    spec = get_algorithm(algorithm)
    key = (spec.robogram, variant, model)
    if key not in _PROOFS:
        _PROOFS[key] = _prove(algorithm, variant, model)
    return _PROOFS[key]


def _prove(algorithm: str, variant: str | None, model: Model) -> CollinearProof:
    t0 = time.perf_counter()
    if model.scheduler not in ("fsync", "ssync"):
        return CollinearProof("unknown", detail=f"a statement about rounds, and {model.scheduler} has none")
    n = model.n
    try:
        sizes = {len(v) for views in views_sharing(model, [[r] for r in range(n)]) for v in views}
        paths = {s: line_paths(algorithm, variant, s) for s in range(max(sizes) + 1)}
    except NotSymbolic as e:
        return CollinearProof("unknown", detail=f"step 1 (frames) is not established: {e}")
    counts = {s: len(p) for s, p in paths.items()}
    import z3

    cases = [blocks for blocks in _orders(n) if len(blocks) >= 2]
    texts: list[str] = []
    options = 0
    for number, blocks in enumerate(cases, start=1):
        case = _Case(z3, paths, model, blocks)
        options += sum(len(o) for o in case.options)
        solver = z3.Solver()
        solver.set("rlimit", RLIMIT)
        solver.add(*case.facts, *case.dests)
        if solver.check() != z3.sat:  # no case is vacuous: each has a round
            why = f"no round found for the robots standing as {case.where()}"
            return CollinearProof("unknown", len(cases), number - 1, counts, options, detail=why)
        solver = z3.Solver()
        solver.set("rlimit", RLIMIT)
        solver.add(*case.facts, *case.dests, case.negation)
        answer = solver.check()
        seconds = round(time.perf_counter() - t0, 1)
        if answer == z3.unsat:
            texts.append(_comment(case, number, len(cases), model) + "(set-logic QF_NRA)\n" + solver.to_smt2())
            continue
        if answer != z3.sat:
            why = f"z3 does not decide the case {case.where()} ({solver.reason_unknown()})"
            return CollinearProof("unknown", len(cases), number, counts, options, seconds, why)
        words, trace = _round(z3, case, algorithm, variant, model)
        detail = f"the robots standing as {case.where()} (left to right): {words}"
        return CollinearProof("fails", len(cases), number, counts, options, seconds, detail, trace)
    seconds = round(time.perf_counter() - t0, 1)
    return CollinearProof("proved", len(cases), len(cases), counts, options, seconds, queries_text=tuple(texts))


def _comment(case: _Case, number: int, total: int, model: Model) -> str:
    negated = "all destinations pairwise different" if model.scheduler == "fsync" else "two destinations different"
    return (
        f"; Lemma 1 (two robots compute the same destination), case {number} of {total}\n"
        f"; the robots on each point, from left to right: {case.where()}\n"
        f"; asserted: each robot's destination by a path of a legal view, in any order; {negated}\n"
        "; expected: unsat\n"
    )


def _round(z3: Any, case: _Case, algorithm: str, variant: str | None, model: Model) -> tuple[str, Trace | None]:
    """The model of a failing case, in words and as the round it describes (None when its
    numbers are not exact in Q(sqrt3), or the round is not legal under ``model``)."""
    constraints = [*case.facts, *case.dests, case.negation]
    values = exact_model(z3, constraints, case.x, RLIMIT)
    if values is None or not all(isinstance(v, QSqrt3) for v in values):
        return "z3 finds a model, but not one in exact numbers of Q(sqrt3)", None
    r3, facts = sqrt3_facts(z3)
    solver = z3.Solver()
    solver.set("rlimit", RLIMIT)
    solver.add(*constraints, *facts)
    solver.add(*[x == z3_term(z3, v, r3) for x, v in zip(case.x, values, strict=True)])
    if solver.check() != z3.sat:
        return "z3's exact positions keep no model", None
    m = solver.model()

    def holds(f: Any) -> bool:
        return bool(z3.is_true(m.evaluate(f, model_completion=True)))

    dest = [m.evaluate(d, model_completion=True) for d in case.d]
    active = list(range(model.n))
    if model.scheduler != "fsync":  # two robots with different destinations
        active = list(next((a, b) for a, b in itertools.combinations(active, 2) if not holds(dest[a] == dest[b])))
    moves = []
    for i in active:
        view, choice, _ = next(o for o in case.options[i] if holds(o[2]))
        moves.append(Move(i, view, choice=choice))
    config = tuple(Point(v, exact(0)) for v in values)
    words = ", ".join(f"robot {i} at {v}" for i, v in enumerate(values))
    words += "; destinations " + ", ".join(f"{i}: {dest[i]}" for i in active)
    meta = {"title": "z3 found collinear robots that compute pairwise different destinations", "found_by": __name__}
    trace = Trace(algorithm, variant, model, config, (Step(tuple(moves)),), meta=meta)
    try:
        apply_step(config, trace.steps[0], get_algorithm(algorithm), variant, model)
    except Exception as e:  # a view the model does not allow (the distance rule's), say
        return words + f"; the round is not legal under this model ({e})", None
    return words, trace
