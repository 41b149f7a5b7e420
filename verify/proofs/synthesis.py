"""z3 synthesis of one-round violations, over the robogram's own symbolic paths.

The discrete choices of a round are enumerated here: which robots share a point (a set
partition of the robots), each robot's view (computed by :func:`verify.views.legal_views`
on a representative configuration with the same coincidences), who is active (SSYNC),
and the path each robot takes through the robogram (:mod:`verify.symbolic`). Each
choice is one small conjunction for z3 over the coordinates of the distinct positions,
in a fixed frame (the first two positions at (0, 0) and (1, 0), which every configuration
with two distinct positions is similar to) with the always-true hint that the positions
are distinct. Moves are rigid and frames are the global axes: a model that z3 returns is
one concrete adversary, turned back into exact numbers (rational, in Q(sqrt3) or another
real number field: :func:`verify.proofs.paths_z3.algebraic_value`; otherwise the model is
skipped and counted), built into a trace and confirmed by exact
replay before anyone reports it. Unsat for every choice says only that no violation
exists with rigid moves and global axes: the search is bounded, not a proof of the claim.

The whole enumeration runs in a child process killed at its deadline (z3 can overrun its
own timeout), with a fresh solver per family of choices.
"""

from __future__ import annotations

import itertools
import multiprocessing as mp
import os
import time
from collections.abc import Iterator, Sequence
from dataclasses import dataclass, field
from typing import Any

from algorithms.errors import SettingError
from algorithms.field import exact
from algorithms.geometry import Point, point
from algorithms.registry import get_algorithm
from verify.model.model import Model
from verify.model.semantics import Move, Step
from verify.model.trace import Trace
from verify.model.views import legal_views
from verify.processes import quiet_child
from verify.proofs.paths_z3 import algebraic_value, condition_z3, constant_facts, path_polys, sqrt3_facts, to_z3
from verify.proofs.solvers import decide_within
from verify.proofs.symbolic import NotSymbolic, Path, Poly, robogram_paths

__all__ = ["SYNTHESIZERS", "SynthesisOutcome", "set_partitions", "synthesize"]

#: Claims with a one-round violation z3 can be asked for, and what the violation is.
SYNTHESIZERS = {
    "lemma-5/strict": "robots 0 and 1 end a round at least as far apart as the span it started with",
    "generic/span": "robots 0 and 1 end a round farther apart than the span it started with",
}


# z3's resource limits per query (incremental, then nlsat): counted in z3's own steps, so
# the same query gets the same answer on any machine; the child process has the deadline.
def _setting(name: str, default: int) -> int:
    """A positive whole number from the environment variable ``name`` (``default`` when it is
    unset or empty); anything else is one line naming the variable (SettingError, exit 2)."""
    raw = os.environ.get(name, "").strip()
    if not raw:
        return default
    if not raw.isdigit() or int(raw) < 1:
        raise SettingError(f"{name} must be a positive whole number, not {raw[:40]!r}")
    return int(raw)


FAST_RLIMIT = _setting("VERIFY_Z3_FAST_RLIMIT", 400_000)
QUERY_RLIMIT = _setting("VERIFY_Z3_RLIMIT", 300_000)
#: cvc5 on a query z3 leaves unknown: its resource limit (deterministic units; the queries
#: it decides here take about 0.06 s), and the seconds after which its process is killed.
CVC5_RLIMIT = _setting("VERIFY_CVC5_RLIMIT", 100_000)
CVC5_SECONDS = 1.0


@dataclass(frozen=True, slots=True)
class SynthesisOutcome:
    """A synthesized one-round trace (unconfirmed: the caller replays it), and the space covered."""

    found: Trace | None
    status: str  # "found", "exhausted" (every choice unsat), "timeout", "unknown", "error"
    stats: dict[str, Any] = field(default_factory=dict)


def set_partitions(n: int) -> Iterator[tuple[int, ...]]:
    """Each way robots 0..n-1 can share points, as the block number of each robot
    (blocks numbered in order of first appearance)."""

    def rec(prefix: list[int], blocks: int) -> Iterator[tuple[int, ...]]:
        if len(prefix) == n:
            yield tuple(prefix)
            return
        for b in range(blocks + 1):
            yield from rec([*prefix, b], max(blocks, b + 1))

    yield from rec([], 0)


def _representative(blocks: Sequence[int]) -> tuple[Point, ...]:
    """Distinct generic positions, one per block: views depend only on the coincidences."""
    spots = [Point(exact(1 + 3 * b), exact(2 * b * b + 1)) for b in range(max(blocks) + 1)]
    return tuple(spots[b] for b in blocks)


def _to_z3(poly: Poly, values: Sequence[Any]) -> Any:
    import z3

    return to_z3(poly, values, sqrt3_facts(z3)[0])


def _condition(cond: Any, values: Sequence[Any]) -> Any:
    import z3

    return condition_z3(cond, values, sqrt3_facts(z3)[0])


def _span_search(algorithm: str, variant: str | None, model: Model, claim: str, queue: Any) -> None:
    """Robots 0 and 1 (any two robots, up to relabelling) ending a round at least as far apart
    (``generic/span``: farther apart) as every pair of the round's start. Robot 0 acts; under
    SSYNC robot 1 may also stay where it is (any one robot's move, up to relabelling)."""
    import z3

    grows = claim == "generic/span"
    spec = get_algorithm(algorithm)
    n = model.n
    paths = {s: robogram_paths(spec, variant, s) for s in range(n)}
    # the robogram's constants outside Q(sqrt3), named by their minimal polynomials
    constants = constant_facts(z3, path_polys(p for ps in paths.values() for p in ps))
    stats = {"families": 0, "queries": 0, "unsat": 0, "cvc5_unsat": 0, "unknown": 0, "skipped_irrational": 0}
    zero = z3.RealVal(0)
    # the generic family (all points distinct) first: most violations live there
    for blocks in sorted(set_partitions(n), key=lambda b: -max(b)):
        m = max(blocks) + 1
        if m < 2:
            continue  # gathered: the claim asks nothing
        stats["families"] += 1
        xs = [zero, z3.RealVal(1)] + [z3.Real(f"x{b}") for b in range(2, m)]
        ys = [zero, zero] + [z3.Real(f"y{b}") for b in range(2, m)]
        distinct = (
            [  # always true: the blocks are distinct points (and sqrt3 is sqrt3, and so on)
                z3.Or(xs[a] != xs[b], ys[a] != ys[b]) for a, b in itertools.combinations(range(m), 2)
            ]
            + sqrt3_facts(z3)[1]
            + constants
        )
        fast = z3.Solver()
        fast.set("rlimit", FAST_RLIMIT)
        fast.add(*distinct)
        span = [(xs[a] - xs[b]) ** 2 + (ys[a] - ys[b]) ** 2 for a, b in itertools.combinations(range(m), 2)]
        rep = _representative(blocks)
        # each robot's paths that its own conditions leave feasible, per view
        feasible = {
            (r, view): [o for o in _moves(r, view, blocks, xs, ys, paths) if _possible(z3, fast, o[0], stats)]
            for r in (0, 1)
            for view in legal_views(rep, r, model)
        }
        idle: list[tuple[list[Any], tuple[Any, Any], Path | None]] = [([], (xs[blocks[1]], ys[blocks[1]]), None)]
        views1: list[tuple[int, ...] | None] = list(legal_views(rep, 1, model))
        if model.scheduler == "ssync":
            views1.append(None)
        for v0, v1 in itertools.product(legal_views(rep, 0, model), views1):
            for (c0, d0, _), (c1, d1, _) in itertools.product(
                feasible[(0, v0)], feasible[(1, v1)] if v1 is not None else idle
            ):
                stats["queries"] += 1
                dx, dy = d0[0] - d1[0], d0[1] - d1[1]
                far = [dx * dx + dy * dy > s if grows else dx * dx + dy * dy >= s for s in span]
                query = [*c0, *c1, *far]
                fast.push()
                fast.add(*query)
                answer = fast.check()
                solver = fast
                if answer == z3.unknown:
                    solver, answer = _relaxed(z3, distinct + query)
                if answer == z3.unknown and _cvc5_unsat(z3, distinct + query):
                    stats["unsat"] += 1
                    stats["cvc5_unsat"] += 1
                    fast.pop()
                    continue
                if answer == z3.sat:
                    trace = _trace(solver.model(), blocks, xs, ys, (v0, v1), algorithm, variant, model, claim)
                    if trace is not None:
                        queue.put(SynthesisOutcome(trace, "found", stats))
                        return
                    stats["skipped_irrational"] += 1
                elif answer == z3.unsat:
                    stats["unsat"] += 1
                else:
                    stats["unknown"] += 1
                fast.pop()
    status = "exhausted" if not stats["unknown"] and not stats["skipped_irrational"] else "unknown"
    queue.put(SynthesisOutcome(None, status, stats))


def _possible(z3: Any, solver: Any, conditions: list[Any], stats: dict[str, int]) -> bool:
    """Whether one robot's path conditions may hold (unknown counts as possible)."""
    stats["queries"] += 1
    solver.push()
    solver.add(*conditions)
    answer = solver.check()
    solver.pop()
    if answer == z3.unsat:
        stats["unsat"] += 1
    return bool(answer != z3.unsat)


def _cvc5_unsat(z3: Any, query: list[Any]) -> bool:
    """Whether cvc5 (its complete nonlinear procedure, ``nl-cov``) decides unsat a query
    z3 left unknown: a fresh solver on the query as SMT-LIB 2 text, within its
    deterministic resource limit, in a child killed after CVC5_SECONDS (cvc5 can run past
    its resource limit on a hard query; such a query stays unknown)."""
    solver = z3.Solver()
    solver.add(*query)
    text = "(set-logic QF_NRA)\n" + solver.to_smt2()
    return decide_within(text, "cvc5", CVC5_SECONDS, CVC5_RLIMIT) == "unsat"


def _relaxed(z3: Any, query: list[Any]) -> tuple[Any, Any]:
    """Decide ``query`` with a fresh non-incremental solver (z3 then uses nlsat, its
    complete procedure for nonlinear real arithmetic, which incremental mode does not),
    first without its disequalities, which nlsat finds hard: a weaker query that is unsat
    settles it; a model of the weaker one counts only if it meets them all."""
    diseq = [c for c in query if z3.is_distinct(c) or z3.is_or(c) or z3.is_not(c)]
    rest = [c for c in query if not any(c is d for d in diseq)]
    solver = z3.SolverFor("QF_NRA")
    solver.set("rlimit", QUERY_RLIMIT)
    solver.add(*rest)
    answer = solver.check()
    if answer == z3.sat:
        m = solver.model()
        if all(z3.is_true(m.evaluate(c, model_completion=True)) for c in diseq):
            return solver, answer
        solver = z3.SolverFor("QF_NRA")
        solver.set("rlimit", QUERY_RLIMIT)
        solver.add(*query)
        answer = solver.check()
    return solver, answer


def _moves(
    robot: int,
    view: Sequence[int],
    blocks: Sequence[int],
    xs: Sequence[Any],
    ys: Sequence[Any],
    paths: dict[int, list[Path]],
) -> Iterator[tuple[list[Any], tuple[Any, Any], Path]]:
    """For each path of the robogram: its conditions and the robot's destination (rigid
    move, global axes: the robot's frame is the global one translated to its position)."""
    own = blocks[robot]
    seen: list[int] = []
    for j in view:  # in view order, as the robot perceives them (verify.semantics.observe)
        if blocks[j] != own:
            seen.append(blocks[j])
    values = [xs[own] * 0, ys[own] * 0]
    for b in seen:
        values += [xs[b] - xs[own], ys[b] - ys[own]]
    for path in paths[len(seen)]:
        conds = [_condition(c, values) for c in path.conditions]
        for dest in path.destinations:
            yield conds, (xs[own] + _to_z3(dest.x, values), ys[own] + _to_z3(dest.y, values)), path  # type: ignore[arg-type]


def _trace(
    z3model: Any,
    blocks: Sequence[int],
    xs: Sequence[Any],
    ys: Sequence[Any],
    views: tuple[tuple[int, ...], tuple[int, ...] | None],
    algorithm: str,
    variant: str | None,
    model: Model,
    claim: str,
) -> Trace | None:
    spots = []
    for x, y in zip(xs, ys, strict=True):
        ex = algebraic_value(z3model.evaluate(x, model_completion=True))
        ey = algebraic_value(z3model.evaluate(y, model_completion=True))
        if ex is None or ey is None:
            return None
        spots.append(point(ex, ey))
    config = tuple(spots[b] for b in blocks)
    moves = []
    for r in range(model.n):
        if r == 1 and views[1] is None:
            continue  # not activated in this SSYNC round
        view = views[r] if r < 2 else next(iter(legal_views(config, r, model)))
        moves.append(Move(r, tuple(view)))  # type: ignore[arg-type]
    meta = {"title": f"z3 synthesized a round that breaks {claim}", "found_by": "verify.proofs.synthesis"}
    return Trace(algorithm, variant, model, config, (Step(tuple(moves)),), claim=claim, meta=meta)


def _child(algorithm: str, variant: str | None, model: Model, claim: str, queue: Any) -> None:
    quiet_child()
    try:
        _span_search(algorithm, variant, model, claim, queue)
    except NotSymbolic as e:  # a square root of a coordinate, say: nothing for z3 to search
        why = f"not applicable: the robogram cannot be followed over polynomial coordinates ({e})"
        queue.put(SynthesisOutcome(None, "error", {"error": why}))
    except Exception as e:  # reported, not waited for until the deadline
        queue.put(SynthesisOutcome(None, "error", {"error": f"the synthesis failed: {type(e).__name__}: {e}"}))


def synthesize(claim: str, algorithm: str, variant: str | None, model: Model, seconds: float) -> SynthesisOutcome:
    """Ask z3 for a one-round violation of ``claim`` (see SYNTHESIZERS), in a child
    process killed after ``seconds``."""
    if claim not in SYNTHESIZERS:
        raise KeyError(claim)
    ctx = mp.get_context("fork")
    queue = ctx.Queue()
    proc = ctx.Process(target=_child, args=(algorithm, variant, model, claim, queue), daemon=True)
    t0 = time.perf_counter()
    proc.start()
    try:
        out: SynthesisOutcome = queue.get(timeout=seconds)
    except Exception:
        out = SynthesisOutcome(None, "timeout", {"seconds": round(time.perf_counter() - t0, 1)})
    finally:
        if proc.is_alive():
            proc.kill()
        proc.join()
    return out
