"""Synthesis of non-gathering lassos: discrete choices enumerated, continuous ones solved.

A *lasso* of k rounds is a configuration C0 and k FSYNC or SSYNC rounds after which the
configuration is a similar copy S(C0) of the first, the robots relabelled (robot i's role
passes to robot ``robot_map[i]``): robots are oblivious, so the adversary repeats the k
rounds for ever and, C0 being ungathered, the robots never gather. Every cycle of an
execution is a lasso from its first configuration, so lassos closing on C0 (``loop.to``
0) are all there is to look for.

The discrete part of the adversary's choices is enumerated here, depth first
(:mod:`verify.proofs.lasso_patterns`): C0's coincidences up to relabelling, the frame-fixing
case (robot 0 at the origin, the first robot elsewhere at a normalised point), then per
round who is active, each active robot's view, frame (the common axes or their mirror
image), the path its robogram takes (its own code run on polynomial coordinates), the
destination and whether it stops short, the next configuration's coincidences, and at
last the closing similarity's robot map and mirror (for views of two positions or more
the closing comes first, and each closing lists the patterns equivariant under its robot
map before every pattern: an order, not a reduction). The continuous part (the coordinates,
the stops, S's scale, rotation and translation) is left to the solver: each pattern is one
small conjunction (:mod:`verify.proofs.lasso_encoding`), asked of a child process
(:mod:`verify.proofs.lasso_solver_child`: z3's nlsat within a resource limit, cvc5 on z3's
unknown), prefixes first so that an unsat prefix is never extended; relabelled copies of
asked patterns and unfair closings are skipped. A sat answer's values become exact numbers
and a trace (:mod:`verify.proofs.lasso_traces`), which is replayed exactly: only a valid,
never-gathering loop is a finding. ``docs/lasso-synthesis.md`` gives the encoding, the
reductions and what each result means; "none" (every pattern unsat) is evidence that no
lasso of at most k rounds with these frames and stops exists, never a proof of gathering.

>>> from verify.model.model import Model
>>> from verify.model.user_robograms import register_robogram
>>> from algorithms.geometry import midpoint
>>> def halfway(own, others, variant=None):
...     return tuple(midpoint(own, p) for p in others) or (own,)
>>> _ = register_robogram(halfway, "doc:midpoint")
>>> synthesize_lasso("doc:midpoint", None, Model("fsync", 2, (1, 1), True, None), 1).status
'none'
>>> r = synthesize_lasso("doc:midpoint", None, Model("ssync", 2, (1, 1), True, None), 1)
>>> r.status, r.replay.loop.valid, str(r.replay.loop.scale2)
('found', True, '1/4')

The module is over 400 lines: the enumeration is one depth-first search whose orders
(closing first for views of two or more positions, its equivariant patterns first; closing
last for one) and prunings share its state; the patterns, encoding, solver, values and
traces live in the lasso_* modules.
"""

from __future__ import annotations

import dataclasses
import itertools
import time
from collections import Counter
from collections.abc import Sequence
from dataclasses import dataclass
from typing import Any

from algorithms.registry import AlgorithmSpec, get_algorithm
from verify.claims.replay import ReplayResult, replay_trace
from verify.errors import ToolkitError, UsageError
from verify.model.loops import never_acting
from verify.model.model import Model
from verify.model.trace import Trace, encode_trace
from verify.model.trace_reader import decode_trace
from verify.model.views import legal_view_sizes
from verify.proofs.lasso_encoding import Constraint, Encoding, Move, Positions
from verify.proofs.lasso_patterns import (
    PrefixItem,
    all_partitions,
    canonical_partitions,
    closing_classes,
    cycles,
    has_smaller_image,
    order_invariant,
    paths_at_origin,
    pattern_key,
    stabilizer,
)
from verify.proofs.lasso_results import FRAMES, STOPS, LassoBudget, LassoCounts, LassoResult
from verify.proofs.lasso_solver_child import Answer, SolverChild
from verify.proofs.lasso_traces import describe, field_text, lasso_trace

__all__ = ["LassoBudget", "LassoCounts", "LassoResult", "synthesize_lasso"]


@dataclass(frozen=True, slots=True)
class _Start:
    """C0's coincidences and frame-fixing case: its block positions and free names, and
    the relabellings that keep the coincidences (identity first)."""

    p0: tuple[int, ...]
    pos0: Positions
    free: tuple[str, ...]
    label: str
    group: tuple[tuple[int, ...], ...]


@dataclass(frozen=True, slots=True)
class _Closing:
    """The closing similarity's discrete part, chosen before the rounds: the robot map, the
    mirror, where each robot must end (``targets[robot_map[i]] = S(C0[i])``), the
    constraint that S is a similarity, and S's unknowns."""

    robot_map: tuple[int, ...]
    mirror: bool
    targets: tuple[tuple[Any, Any], ...]
    similarity: tuple[Constraint, ...]
    names: tuple[str, ...]


@dataclass(frozen=True, slots=True)
class _Node:
    """A pattern prefix at the start of round t: the configuration's coincidences and
    positions, the conjunction so far, the prefix as data, the rounds chosen."""

    t: int
    partition: tuple[int, ...]
    pos: Positions
    cons: tuple[Constraint, ...]
    prefix: tuple[PrefixItem, ...]
    rounds: tuple[dict[int, Move], ...]


#: One active robot's option: its move and the constraints it adds to the query (the
#: move's own and, in the last round, its closing equation).
_Option = tuple[Move, tuple[Constraint, ...]]
#: The robots chosen together (one robot, or in an equivariant pass a cycle of the robot
#: map), and one option of theirs: each robot's move and the constraints it adds.
_Unit = tuple[int, ...]
_Bundle = tuple[tuple[int, Move, tuple[Constraint, ...]], ...]


def _end_text(bundle: _Bundle) -> str:
    """Where a bundle's moves end, as text: bundles of one unit with the same ends share
    their closing equations."""
    return " ".join(f"{m.end[0].sexpr()} {m.end[1].sexpr()}" for _, m, _ in bundle)


def _power(robot_map: Sequence[int], j: int) -> tuple[int, ...]:
    """The robot map applied j times."""
    out = tuple(range(len(robot_map)))
    for _ in range(j):
        out = tuple(robot_map[r] for r in out)
    return out


class _Search:
    """The enumeration for one k: the mutable state of one search (counts, the solver)."""

    def __init__(
        self,
        spec: AlgorithmSpec,
        variant: str | None,
        model: Model,
        k: int,
        options: tuple[str, str],
        solver: SolverChild,
        budget: LassoBudget,
        spent: tuple[int, int],
        claim: str | None = None,
        deadline: float | None = None,
    ) -> None:
        self.spec, self.variant, self.model, self.k, self.n = spec, variant, model, k, model.n
        self.solver, self.budget, self.claim, self.deadline = solver, budget, claim, deadline
        self.spent, self.spent_work = spent  # queries and z3 units of the shorter lassos searched before
        # the most other positions a view may show (own-point: one may be the robot's own)
        most = min(max(legal_view_sizes(self.n if model.view_rule == "own-point" else self.n - 1, model)), self.n - 1)
        self.paths = {s: paths_at_origin(spec, variant, s) for s in range(most + 1)}
        self.enc = Encoding(model, self.paths, *options)
        self.counts: dict[str, int] = {f.name: 0 for f in dataclasses.fields(LassoCounts)}
        self.found: tuple[Trace, ReplayResult, tuple[str, ...]] | None = None
        self.exhausted = False
        self.stopped: str | None = None  # which bound ended the search: queries, work or time
        # a view of two positions may be listed in another order by a relabelling (then
        # the same path index means another path): rounds are then not pruned, only patterns
        self.orders_matter = most > 1
        # robot maps up to conjugacy: a relabelled lasso is one of this enumeration again
        # when no robot's destinations depend on the order it perceives its positions in
        self.by_class = all(order_invariant(spec, variant, s) for s in range(2, most + 1))
        # where relabelling prunes whole rounds (views of at most one position) the rounds
        # are enumerated once and the closings last; otherwise the closing comes first and
        # each robot's closing equation joins the query of its choice
        self.closing_first = self.orders_matter
        self._moves: dict[tuple[Any, ...], list[Move]] = {}
        # the closing first: the robot map whose equivariant patterns this pass lists
        # (None: every pattern), and the complete patterns met in that pass, which the
        # closing's full pass does not ask again
        self.equivariant: tuple[int, ...] | None = None
        self._asked: set[tuple[Any, ...]] = set()

    @property
    def done(self) -> bool:
        return self.found is not None or self.exhausted

    def _out_of_budget(self) -> str | None:
        b = self.budget
        if self.spent + self.counts["patterns"] + self.counts["prefixes"] >= b.max_queries:
            return "queries"
        if b.max_work is not None and self.spent_work + self.counts["z3_work"] >= b.max_work:
            return "work"
        if self.deadline is not None and time.monotonic() > self.deadline:
            return "time"
        return None

    def ask(self, constraints: Sequence[Constraint], names: Sequence[str], kind: str) -> Answer:
        stop = self._out_of_budget()
        if stop is not None:
            self.exhausted, self.stopped = True, stop
            return Answer("unknown")
        self.counts[kind] += 1
        script, soft = self.enc.script(constraints, names)
        answer = self.solver.ask(script, soft, list(names))
        self.counts["unknown" if answer.status == "killed" else answer.status] += 1
        self.counts["killed"] += answer.status == "killed"
        self.counts["by_cvc5"] += answer.by == "cvc5"
        self.counts["z3_work"] += answer.work
        self.counts["z3_peak"] = max(self.counts["z3_peak"], answer.work)
        return answer

    def possible(self, constraints: Sequence[Constraint]) -> bool:
        """A prefix query: False only when decided unsat."""
        return self.ask(constraints, [], "prefixes").status != "unsat"

    def symmetric(self, prefix: Sequence[PrefixItem], start: _Start, complete: bool) -> bool:
        if (complete or not self.orders_matter) and has_smaller_image(prefix, self.n, start.group):
            self.counts["symmetric"] += 1
            return True
        return False

    # -- enumeration ----------------------------------------------------------------
    def run(self) -> None:
        n = self.n
        for p0 in canonical_partitions(n):
            group = tuple(stabilizer(p0))
            maps = closing_classes(n, group) if self.by_class else list(itertools.permutations(range(n)))
            for label, spot, names in self.enc.normalisations():
                if self.done:
                    return
                self.counts["starts"] += 1
                pos0, free = self.enc.start(p0, spot)
                start = _Start(p0, pos0, (*names, *free), label, group)
                base = (*self.enc.facts, *self.enc.distinct(pos0))
                if not self.closing_first:
                    self.round(_Node(0, p0, pos0, base, (), ()), start, None)
                    continue
                for robot_map in maps:
                    for mirror in (False, True):
                        apply, similarity, snames = self.enc.similarity(mirror)
                        targets: list[tuple[Any, Any]] = [(None, None)] * n
                        for i in range(n):
                            targets[robot_map[i]] = apply(pos0[p0[i]])
                        closing = _Closing(robot_map, mirror, tuple(targets), tuple(similarity), tuple(snames))
                        prefix: tuple[PrefixItem, ...] = (("close", (robot_map, mirror)),)
                        # the robot map's equivariant patterns first, then every pattern
                        # (those already met skipped): an order, not a reduction
                        self._asked = set()
                        moved = any(len(c) > 1 for c in cycles(robot_map))  # the identity: one pass
                        for equivariant in (robot_map, None) if moved else (None,):
                            self.equivariant = equivariant
                            self.round(_Node(0, p0, pos0, base, prefix, ()), start, closing)
                            if self.done:
                                return
                        self.equivariant = None

    def round(self, node: _Node, start: _Start, closing: _Closing | None) -> None:
        n = self.n
        last = closing is not None and node.t + 1 == self.k
        if self.model.scheduler == "fsync":
            actives = [tuple(range(n))]
        else:  # every nonempty set of robots, the largest first
            actives = [a for size in range(n, 0, -1) for a in itertools.combinations(range(n), size)]
        acting = {r for chosen in node.rounds for r in chosen}
        sigma = self.equivariant
        for active in actives:
            if sigma is not None and any(sigma[r] not in active for r in active):
                continue  # an equivariant pass: the active robots are a union of sigma's cycles
            cons = node.cons
            if last:
                assert closing is not None
                if never_acting(acting | set(active), closing.robot_map):
                    # some robot would never act: not a fair execution (counted once, in the full pass)
                    self.counts["unfair"] += int(sigma is None)
                    continue
                # the robots that wait land on their targets; the others' equations join their moves
                waiting = [c for r in range(n) if r not in active for c in self._lands(node, closing, r, None)]
                cons = (*cons, *closing.similarity, *waiting)
            options: dict[int, list[_Option]] = {}
            for r in active:
                moves = self._possible_moves(node, start, r, closing is not None)
                if self.done:
                    return
                options[r] = [(m, (*m.constraints, *(self._lands(node, closing, r, m) if last else ()))) for m in moves]
            units = self._units(active, options, closing is not None)
            self.assign(node, cons, start, closing, [u for u, _ in units], dict(units), {}, [])
            if self.done:
                return

    def _units(
        self, active: Sequence[int], options: dict[int, list[_Option]], ordered: bool
    ) -> list[tuple[_Unit, list[_Bundle]]]:
        """The active robots in the order they are chosen, each unit with its options.
        Every pattern: one robot at a time, with the closing first the robot with the
        fewest options first. An equivariant pass (``self.equivariant``, the robot map
        sigma): each cycle (i, sigma(i), ...) of sigma is one unit, whose robots take one
        choice mapped by sigma (robot sigma^j(i) shown the images under sigma^j of the
        robots robot i is shown, listed in the same order, the same frame, path,
        destination and stop), the longest cycles first, then the fewest options; a robot
        fixed by sigma is a unit of its own and takes every option. The active robots are
        a union of sigma's cycles (:meth:`round`)."""
        sigma = self.equivariant
        if sigma is None:
            order = list(active)
            if ordered:
                order.sort(key=lambda r: (len(options[r]), r))  # the robot with the fewest options first
            return [((r,), [((r, m, mc),) for m, mc in options[r]]) for r in order]
        units: list[tuple[_Unit, list[_Bundle]]] = []
        for cycle in cycles(sigma):
            if cycle[0] not in active:
                continue
            powers = [_power(sigma, j) for j in range(len(cycle))]
            index = [{m.choice.key(): (m, mc) for m, mc in options[r]} for r in cycle]
            bundles: list[_Bundle] = []
            for m, _ in options[cycle[0]]:
                bundle = []
                for j, r in enumerate(cycle):
                    image = index[j].get(m.choice.key(powers[j]))
                    if image is None:
                        break  # no such move: its view is listed in another order, or is not a view here
                    bundle.append((r, *image))
                else:
                    bundles.append(tuple(bundle))
            units.append((cycle, bundles))
        units.sort(key=lambda u: (-len(u[0]), len(u[1]), u[0]))
        return units

    def _possible_moves(self, node: _Node, start: _Start, r: int, ordered: bool) -> list[Move]:
        """Robot r's moves whose own constraints are not unsat with the prefix; with the
        closing first, the same for every closing (asked once, before C0's first closing
        in the first round), the paths with the fewest unknowns first."""
        key = (start.label, start.p0, node.t, r, repr(node.prefix[1:]))
        hit = self._moves.get(key) if ordered else None
        if hit is not None:
            return hit
        moves = self.enc.moves(node.t, node.partition, node.pos, r)
        if ordered:
            moves.sort(key=self._fewest_unknowns_first)
        out = []
        for m in moves:
            if ordered or self.possible([*node.cons, *m.constraints]):
                out.append(m)
            if self.done:
                return out
        if ordered:
            self._moves[key] = out
        return out

    def _fewest_unknowns_first(self, m: Move) -> int:
        """The order of one robot's moves: a path with more equalities among its branch
        conditions leaves fewer unknowns free, and is asked first (a stable sort: the
        enumeration's order is kept among equals)."""
        path = self.paths[len(m.choice.view.seen)][m.choice.path]
        return -sum(c.relation == "==" and c.holds for c in path.conditions)

    def _lands(self, node: _Node, closing: _Closing | None, r: int, m: Move | None) -> list[Constraint]:
        assert closing is not None
        end = node.pos[node.partition[r]] if m is None else m.end
        return self.enc.lands(end, closing.targets[r])

    def assign(
        self,
        node: _Node,
        cons: tuple[Constraint, ...],
        start: _Start,
        closing: _Closing | None,
        todo: list[_Unit],
        options: dict[_Unit, list[_Bundle]],
        chosen: dict[int, Move],
        extra: list[Constraint],
    ) -> None:
        """Choose the moves of the active robots one unit at a time (each prefix of two
        robots or more asked)."""
        if not todo:
            self.close_round(node, cons, start, closing, chosen, extra)
            return
        unit, rest = todo[0], todo[1:]
        relaxed: dict[str, bool] = {}  # the closing first: a destination's closing equations alone, asked once
        last = closing is not None and node.t + 1 == self.k
        asks = len(chosen) + len(unit) > 1
        ends = Counter(_end_text(b) for b in options[unit]) if last and asks else Counter()
        for bundle in options[unit]:
            more = [*extra, *(c for _, _, mc in bundle for c in mc)]
            end = _end_text(bundle)
            if ends[end] > 1:
                if end not in relaxed:
                    lands = [c for r, m, _ in bundle for c in self._lands(node, closing, r, m)]
                    relaxed[end] = self.possible([*cons, *extra, *lands])
                    if self.done:
                        return
                if not relaxed[end]:
                    continue
            if asks and rest and not self.possible([*cons, *more]):
                continue
            self.assign(node, cons, start, closing, rest, options, {**chosen, **{r: m for r, m, _ in bundle}}, more)
            if self.done:
                return

    def close_round(
        self,
        node: _Node,
        base: tuple[Constraint, ...],
        start: _Start,
        closing: _Closing | None,
        chosen: dict[int, Move],
        extra: list[Constraint],
    ) -> None:
        n = self.n
        chosen = {r: chosen[r] for r in sorted(chosen)}
        prefix = (*node.prefix, ("round", {r: m.choice for r, m in chosen.items()}))
        rounds = (*node.rounds, chosen)
        cons = (*base, *extra)
        if closing is not None and node.t + 1 == self.k:
            self.complete(cons, prefix, start, closing, rounds)
            return
        if self.symmetric(prefix, start, complete=False):
            return
        ends = [chosen[r].end if r in chosen else node.pos[node.partition[r]] for r in range(n)]
        if len(chosen) > 1 and not self.possible(cons):
            return
        if node.t + 1 == self.k:
            self.close(cons, prefix, start, rounds, ends)
            return
        for nxt in all_partitions(n):
            pos = self.enc.fresh(node.t + 1, nxt)
            eqs = [(pos[nxt[r]][i] == ends[r][i], False) for r in range(n) for i in (0, 1)]
            now = (*cons, *eqs, *self.enc.distinct(pos))
            pre = (*prefix, ("partition", nxt))
            if self.symmetric(pre, start, complete=False) or not self.possible(now):
                continue
            self.round(_Node(node.t + 1, nxt, pos, now, pre, rounds), start, closing)
            if self.done:
                return

    def complete(
        self,
        cons: tuple[Constraint, ...],
        prefix: tuple[PrefixItem, ...],
        start: _Start,
        closing: _Closing,
        rounds: tuple[dict[int, Move], ...],
    ) -> None:
        """A complete pattern of the closing-first order: one query, its closing equations
        already in it; one met in the closing's equivariant pass is not asked again."""
        key = pattern_key(prefix, self.n)
        if key in self._asked:
            return
        if self.equivariant is not None:
            self._asked.add(key)
        if self.symmetric(prefix, start, complete=True):
            return
        short = any(m.choice.short for chosen in rounds for m in chosen.values())
        lams = [nm for chosen in rounds for m in chosen.values() for nm in m.names]
        more = [self.enc.not_shrinking()] if short else []
        answer = self.ask([*cons, *more], [*closing.names, *start.free, *lams], "patterns")
        if answer.status == "sat":
            self.accept(answer, start, rounds, closing.robot_map, closing.mirror)

    def close(
        self,
        cons: tuple[Constraint, ...],
        prefix: tuple[PrefixItem, ...],
        start: _Start,
        rounds: tuple[dict[int, Move], ...],
        ends: list[tuple[Any, Any]],
    ) -> None:
        """The closing-last order: every closing similarity's discrete part, one query each."""
        n = self.n
        acting = {r for chosen in rounds for r in chosen}
        short = any(m.choice.short for chosen in rounds for m in chosen.values())
        lams = [nm for chosen in rounds for m in chosen.values() for nm in m.names]
        if len(set(start.p0)) == n and not self.possible([*cons, *self.enc.distinct(dict(enumerate(ends)))]):
            return  # S(C0) has n distinct points whatever the robot map: asked once
        for robot_map in itertools.permutations(range(n)):
            if never_acting(acting, robot_map):
                self.counts["unfair"] += 2
                continue
            for mirror in (False, True):
                if self.symmetric((*prefix, ("close", (robot_map, mirror))), start, complete=True):
                    continue
                eqs, similarity = self.enc.closing(start.p0, start.pos0, ends, robot_map, mirror, short)
                answer = self.ask([*cons, *eqs], [*similarity, *start.free, *lams], "patterns")
                if answer.status == "sat":
                    self.accept(answer, start, rounds, robot_map, mirror)
                if self.done:
                    return

    def accept(
        self,
        answer: Answer,
        start: _Start,
        rounds: tuple[dict[int, Move], ...],
        robot_map: tuple[int, ...],
        mirror: bool,
    ) -> None:
        """A model becomes a trace, kept if it replays as a valid never-gathering loop."""
        choices = [{r: m.choice for r, m in chosen.items()} for chosen in rounds]
        try:
            built = lasso_trace(
                self.spec.id, self.variant, self.model, start.p0, start.pos0, choices, robot_map, answer.values or {}
            )
        except (ToolkitError, ValueError, ZeroDivisionError):  # counted, and the search goes on
            built = None
        if built is None:
            self.counts["rejected"] += 1
            return
        trace, result = built
        if self.claim is not None:
            if self.claim not in {v.claim for v in result.violations}:
                self.counts["passed_over"] += 1  # a lasso, but not one that breaks this claim
                return
            trace = dataclasses.replace(trace, claim=self.claim)
        lines = describe(self.paths, start.p0, start.label, choices, robot_map, mirror)
        self.found = (trace, result, lines)


def synthesize_lasso(
    robogram_id: str,
    variant: str | None,
    model: Model,
    k: int,
    budget: LassoBudget | None = None,
    *,
    frames: str = "common",
    stops: str = "rigid",
    claim: str | None = None,
) -> LassoResult:
    """Look for a lasso of at most ``k`` rounds (shortest first) of the robogram
    ``robogram_id`` (a built-in algorithm or a registered one) under ``model`` (FSYNC or
    SSYNC rounds), with the given frames and stops (module text); the first found is
    replayed exactly and returned. ``claim``: the lasso must also break this claim (an
    eventual one: Lemma 5's "no robot waits for ever" needs a robot that never moves
    again), and the trace names it; lassos that do not are passed over (and counted)."""
    if model.scheduler not in ("fsync", "ssync"):
        raise UsageError(f"the lasso synthesis runs FSYNC and SSYNC rounds, not {model.scheduler!r}")
    if frames not in FRAMES or stops not in STOPS:
        raise UsageError(f"frames must be one of {', '.join(FRAMES)} and stops one of {', '.join(STOPS)}")
    if stops == "short" and model.rigid:
        raise UsageError("short stops need a non-rigid model (rigid: every move reaches its destination)")
    if k < 1:
        raise UsageError(f"a lasso has at least one round, got k = {k}")
    budget = budget or LassoBudget()
    spec = get_algorithm(robogram_id)
    if variant is None and spec.id in ("golines", "gather42"):
        variant = spec.default_variant
    t0 = time.perf_counter()
    deadline = time.monotonic() + budget.seconds if budget.seconds is not None else None
    per_k: list[LassoCounts] = []
    found = None
    exhausted = False
    stopped = None
    spent = work = 0
    with SolverChild(budget.z3_rlimit, budget.cvc5_rlimit, budget.guard_seconds, budget.cvc5_guard_seconds) as solver:
        for rounds in range(1, k + 1):
            search = _Search(
                spec, variant, model, rounds, (frames, stops), solver, budget, (spent, work), claim, deadline
            )
            search.run()
            counts = LassoCounts(**search.counts)
            per_k.append(counts)
            spent += counts.queries
            work += counts.z3_work
            if search.found is not None:
                found = search.found
                break
            if search.exhausted:
                exhausted, stopped = True, search.stopped
                break
    total = LassoCounts(
        **{
            f.name: (max if f.name == "z3_peak" else sum)(getattr(c, f.name) for c in per_k)  # type: ignore[operator]
            for f in dataclasses.fields(LassoCounts)
        }
    )
    common = {
        "counts": total,
        "rounds": k,
        "algorithm": spec.id,
        "variant": variant,
        "model": model,
        "frames": frames,
        "stops": stops,
        "per_k": tuple(per_k),
        "claim": claim,
        "budget": budget,
    }
    if found is not None:
        trace, result, lines = found
        json_replay, json_error = None, None
        try:
            json_replay = replay_trace(decode_trace(encode_trace(trace)))
        except ToolkitError as e:
            json_error = str(e)
        return LassoResult(
            "found",
            trace,
            replay=result,
            json_replay=json_replay,
            json_error=json_error,
            pattern=lines,
            field_text=field_text(trace),
            seconds=time.perf_counter() - t0,
            **common,  # type: ignore[arg-type]
        )
    complete = not exhausted and total.unknown == 0 and total.rejected == 0
    return LassoResult(
        "none" if complete else "incomplete",
        None,
        stopped=stopped,
        seconds=time.perf_counter() - t0,
        **common,  # type: ignore[arg-type]
    )
