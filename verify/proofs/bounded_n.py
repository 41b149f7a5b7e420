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

The module is over 400 lines: the proof for every N (an abstract observation of unknown
size, its aggregates and their facts) shares the property table, the z3 encoding and the
verdict's data with the bounded proof it extends.
"""

from __future__ import annotations

import builtins
import contextlib
import itertools
import sys
import time
from collections.abc import Callable, Iterator, Sequence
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
from verify.proofs.symbolic import (
    _RUNS,
    Condition,
    NotSymbolic,
    Path,
    Poly,
    _Decider,
    _symbolic_run,
    cross_check,
    robogram_paths,
    show,
)

__all__ = [
    "N_BOUND",
    "PER_CYCLE",
    "CycleProof",
    "abstract_paths",
    "prove_every_n",
    "prove_per_cycle",
    "second_opinions",
]

#: Robots up to which the per-cycle proofs are decided (observations of 1 to N_BOUND - 2 points).
N_BOUND = 4
#: Each query text is given to both solvers again (a fresh solver each): seconds at most.
SECOND_SOLVER_SECONDS = 10.0


def _moves(z3: Any, dx: Any, dy: Any) -> Any:
    """The robot moves: its destination is not its own point (then a cycle covers at least
    min(delta, |d - s|) > 0 of the way)."""
    return z3.Or(dx != 0, dy != 0)


def _go_lines(z3: Any, dx: Any, dy: Any) -> Any:
    return z3.And(_moves(z3, dx, dy), dy >= 0, z3.Or(dx == 0, dy * dy == 3 * dx * dx))


def _bounded(z3: Any, dx: Any, dy: Any) -> Any:
    return z3.And(_moves(z3, dx, dy), dy >= 0, 4 * dy * dy >= 3 * (dx * dx + dy * dy))


def _progress(z3: Any, dx: Any, dy: Any) -> Any:
    return dy > 0


#: claim -> (the destination property d - s = (dx, dy) must have, in words; as z3).
PER_CYCLE: dict[str, tuple[str, Callable[[Any, Any, Any], Any]]] = {
    "lemma-7/go-lines": (
        "the robot moves (d != s), vertically or along a Go-line, upwards (dy >= 0, and dx = 0 or dy^2 = 3 dx^2)",
        _go_lines,
    ),
    "lemma-7/bounded": (
        "the robot moves (d != s), and its rise is at least sqrt(3)/2 of the way (dy >= 0, 4 dy^2 >= 3 |d - s|^2)",
        _bounded,
    ),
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


# -- Every N: the observation as an abstract set ------------------------------------------
#
# The robogram's own code runs once more, on the robot's own point and an abstract
# observation S: a finite set of points of unknown size. Its coordinates are polynomials of
# z3 variables as above; what the code asks of S is answered by the aggregates of Python it
# calls (max, min, sorted, any, all, len, indexing at 0 and -1), each replaced, in the
# robogram's module and while the run lasts, by an exact description: fresh variables and
# the facts every finite set satisfies (docs/proofs.md). A generator expression over S is
# run on one generic element e = (v2, v3) of S, once per outcome of each comparison it makes
# on e, which splits S into classes (the conditions) with the value each yields. Anything
# else the code does with S (iterating it otherwise, another index, a key function, a
# generator that branches on something other than its element) stops the run: NotSymbolic.

_ELEMENT = (2, 3)  # the generic element's variables
_FRESH = 40  # fresh variables a run may take: the abstract values and the named elements
_NV = 4 + _FRESH
_MISSING = object()


@dataclass(frozen=True, slots=True)
class _Class:
    """The elements e of a collection's source set S meeting ``conds`` (over e's variables
    and the run's), each giving the value ``value`` (over the same)."""

    conds: tuple[Condition, ...]
    value: object


class _Coll:
    """S (``observation``), or the list a generator over it builds: the classes, in order."""

    def __init__(self, state: _State, classes: tuple[_Class, ...], observation: bool, full: bool = False) -> None:
        self.state, self.classes, self.observation = state, classes, observation
        #: every element of S yields a value (a generator over S with no condition): not empty
        self.full = observation or full

    def __iter__(self) -> _AbsIter:
        return _AbsIter(self)  # a generator expression takes its iterator when it is built

    def __bool__(self) -> bool:
        return self.observation or self.state.length(self) != "0"

    def __getitem__(self, i: object) -> object:
        if self.state.dec is not None and self.state.dec.generic is not None:
            raise self.state.refuse("the robogram indexed a list built from the observation inside a generator")
        if self.observation or type(i) is not int or i not in (0, -1):
            raise self.state.refuse(
                f"the robogram indexed {'the observation' if self.observation else 'a list'} built from it at {i!r:.20}"
            )
        return self.state.extremum(self, "min" if i == 0 else "max", indexed=True)

    def __len__(self) -> int:
        raise self.state.refuse("the robogram took the length of the observation outside the robogram's module")

    def __contains__(self, item: object) -> bool:
        raise self.state.refuse("the robogram used `in` on the observation")


class _AbsIter:
    """The iterator of an abstract collection: only the aggregates below read it."""

    def __init__(self, coll: _Coll) -> None:
        self.coll = coll

    def __iter__(self) -> _AbsIter:
        return self

    def __next__(self) -> object:
        raise self.coll.state.refuse(
            "the robogram iterated over the observation other than in a generator "
            "expression given to max, min, sorted, any or all"
        )


@dataclass(slots=True)
class _Named:
    """An element of S the facts speak of (a witness): its variables, and why it is there."""

    xi: int
    yi: int
    why: str


class _State:
    """What one run knows about S: its named elements, facts about them and the run's fresh
    variables, and facts about every element (instantiated at each named one)."""

    def __init__(self) -> None:
        self.next_var = 4
        self.named: list[_Named] = []
        self.facts: list[tuple[str, Callable[..., Any]]] = []  # (text, z3 formula of the values)
        self.every: list[tuple[str, Callable[..., Any]]] = []  # ... of the values, e substituted
        self.lengths: dict[int, str] = {}  # id of a collection -> "0", "1" or "2+"
        self.dec: _ParamDecider | None = None
        self.v: list[Poly] = []

    def refuse(self, why: str) -> NotSymbolic:
        assert self.dec is not None
        return self.dec.fail(why)

    def fresh(self) -> int:
        if self.next_var >= _NV:
            raise self.refuse(f"more than {_FRESH} abstract values on one path")
        self.next_var += 1
        return self.next_var - 1

    def element(self, why: str) -> _Named:
        n = _Named(self.fresh(), self.fresh(), why)
        self.named.append(n)
        return n

    # -- z3 views of the state -------------------------------------------------------
    @staticmethod
    def at(z: list[Any], n: _Named) -> list[Any]:
        """The values with the generic element replaced by the named element ``n``."""
        out = list(z)
        out[_ELEMENT[0]], out[_ELEMENT[1]] = z[n.xi], z[n.yi]
        return out

    def member(self, cls: _Class, z: list[Any], r3: Any) -> Any:
        import z3

        return z3.And(True, *(condition_z3(c, z, r3) for c in cls.conds))

    def formulas(self, z: list[Any], r3: Any) -> list[Any]:
        """Every fact of the run: its own, each fact about every element at each named one,
        and each named element distinct from the robot's own point."""
        import z3

        out = [f(z) for _, f in self.facts]
        for n in self.named:
            zn = self.at(z, n)
            out += [f(zn) for _, f in self.every]
            out.append(z3.Or(z[n.xi] != z[0], z[n.yi] != z[1]))
        return out

    def polys(self) -> list[Poly]:
        return []

    # -- the aggregates ----------------------------------------------------------------
    def single(self, coll: _Coll, what: str) -> _Class:
        if len(coll.classes) != 1:
            raise self.refuse(
                f"the robogram took {what} of a list built from the observation in {len(coll.classes)} ways"
            )
        return coll.classes[0]

    def length(self, coll: _Coll) -> str:
        """How many elements ``coll`` has: "0", "1" or "2+" (each outcome a branch, with its facts)."""
        import z3

        if coll.observation:
            raise self.refuse("the robogram took the length of the observation")
        key = id(coll)
        if key in self.lengths:
            return self.lengths[key]
        cls = self.single(coll, "the length")
        assert self.dec is not None
        r3 = z3.Real("sqrt3")
        outcome = "2+"
        none = ("no element in the list", lambda z: z3.Not(self.member(cls, z, r3)))
        if self.dec.choose([], [none]):
            outcome = "0"
        else:
            u = _Named(self.fresh(), self.fresh(), "the list's only element")
            one_facts = [("the list's only element is in it", lambda z, u=u: self.member(cls, self.at(z, u), r3))]
            one_every = [
                (
                    "an element in the list is its only one",
                    lambda z, u=u: z3.Implies(
                        self.member(cls, z, r3), z3.And(z[_ELEMENT[0]] == z[u.xi], z[_ELEMENT[1]] == z[u.yi])
                    ),
                )
            ]
            if self.dec.choose(one_facts, one_every, named=u):
                outcome = "1"
            else:  # two distinct elements in the list
                u, w = self.element("an element of the list"), self.element("another element of the list")

                def two(z: list[Any], u: _Named = u, w: _Named = w) -> Any:
                    zu, zw = self.at(z, u), self.at(z, w)
                    apart = z3.Or(z[u.xi] != z[w.xi], z[u.yi] != z[w.yi])
                    return z3.And(self.member(cls, zu, r3), self.member(cls, zw, r3), apart)

                self.facts.append(("two elements in the list", two))
        self.lengths[key] = outcome
        return outcome

    def extremum(self, coll: _Coll, kind: str, indexed: bool = False) -> Poly:
        """max or min of the values of ``coll`` (of a sorted list: its last or first entry):
        a fresh variable m, a named element w of the list with value m, and every element of
        the list at most (at least) m. An empty list raises in Python: that outcome stops the run."""
        import z3

        cls = self.single(coll, kind)
        if type(cls.value) is not Poly:
            raise self.refuse(f"the robogram took {kind} of {type(cls.value).__name__} values of the observation")
        if not coll.full and self.length(coll) == "0":
            raise self.refuse(f"the robogram took {kind} of a list built from the observation that may be empty")
        r3 = z3.Real("sqrt3")
        m = self.fresh()
        w = self.element(f"an element with the {kind}")
        value = cls.value

        def attained(z: list[Any], w: _Named = w) -> Any:
            zw = self.at(z, w)
            return z3.And(self.member(cls, zw, r3), to_z3(value, zw, r3) == z[m])  # type: ignore[arg-type]

        def bound(z: list[Any]) -> Any:
            v = to_z3(value, z, r3)  # type: ignore[arg-type]
            return z3.Implies(self.member(cls, z, r3), v <= z[m] if kind == "max" else v >= z[m])

        self.facts.append((f"the {kind} is attained", attained))
        self.every.append((f"no element beyond the {kind}", bound))
        return self.v[m]

    def truth(self, coll: _Coll, kind: str) -> bool:
        """any() or all() of the values of ``coll``: a branch; each outcome with its facts."""
        import z3

        r3 = z3.Real("sqrt3")
        for cls in coll.classes:
            if not isinstance(cls.value, bool):
                raise self.refuse(f"the robogram took {kind}() of {type(cls.value).__name__} values")
        want = kind == "any"  # any: some element yields True; all: some element yields False
        hits = [c for c in coll.classes if c.value is want]

        def hit(z: list[Any]) -> Any:
            return z3.Or(False, *(self.member(c, z, r3) for c in hits))

        assert self.dec is not None
        w = _Named(-1, -1, "")
        witness_facts: list[tuple[str, Callable[..., Any]]] = []
        if hits:
            w = _Named(self.fresh(), self.fresh(), f"an element deciding {kind}()")

            def decides(z: list[Any], w: _Named = w) -> Any:
                return hit(self.at(z, w))

            witness_facts = [(f"an element decides {kind}()", decides)]
        no_hit = (f"no element decides {kind}()", lambda z: z3.Not(hit(z)))
        if hits and self.dec.choose(witness_facts, [], named=w):
            return want
        self.every.append(no_hit)
        return not want

    def body(self, gen: Any, coll: _Coll) -> _Coll:
        """The classes of a generator expression over ``coll``: its code run on the generic
        element of each class of ``coll``, once per outcome of each comparison on it."""
        import types

        code, frame = gen.gi_code, gen.gi_frame
        cells = tuple(types.CellType(frame.f_locals[n]) for n in code.co_freevars)
        make = types.FunctionType(code, frame.f_globals, code.co_name, None, cells)
        assert self.dec is not None
        classes: list[_Class] = []
        for source in coll.classes:
            prefix: list[bool] = []
            while True:
                gdec = _Generic(prefix)
                self.dec.generic = gdec
                try:
                    items = list(make(iter([source.value])))
                finally:
                    self.dec.generic = None
                if len(items) > 1:
                    raise self.refuse("a generator over the observation yielded twice for one element")
                if items:
                    classes.append(_Class((*source.conds, *gdec.conditions), items[0]))
                taken = gdec.taken
                while taken and taken[-1]:
                    taken.pop()
                if not taken:
                    break
                taken[-1] = True
                prefix = taken
        full = coll.full and len(classes) == 1 and len(classes[0].conds) == len(coll.classes[0].conds)
        return _Coll(self, tuple(classes), False, full)


class _Generic:
    """The outcomes of the comparisons on the generic element in one run of a generator body."""

    def __init__(self, prefix: list[bool]) -> None:
        self.prefix, self.taken = prefix, []  # type: ignore[var-annotated]
        self.conditions: list[Condition] = []

    def decide(self, poly: Poly, relation: str) -> bool:
        i = len(self.taken)
        outcome = self.prefix[i] if i < len(self.prefix) else False
        if i >= 40:
            raise NotSymbolic("more than 40 comparisons on one element")
        self.taken.append(outcome)
        self.conditions.append(Condition(poly, relation, outcome))
        return outcome


def _generic(poly: Poly) -> bool:
    return any(m[_ELEMENT[0]] or m[_ELEMENT[1]] for m in poly.terms)


class _ParamDecider(_Decider):
    """The outer run's branches: comparisons (conditions of the path) and the aggregates'
    outcomes (facts), each outcome z3 rules out given the facts so far forced."""

    def __init__(self, prefix: list[bool], forced: list[bool], state: _State) -> None:
        super().__init__(prefix, forced, 400, None)
        self.state = state
        self.generic: _Generic | None = None

    def decide(self, poly: Poly, relation: str) -> bool:
        if self.generic is not None:
            if not _generic(poly):
                raise self.fail("a generator over the observation compared something other than its element")
            return self.generic.decide(poly, relation)
        if _generic(poly):
            raise self.fail("an element of a generator over the observation escaped it")
        return self._branch([], [], Condition(poly, relation, True))

    def choose(
        self,
        facts: list[tuple[str, Callable[..., Any]]],
        every: list[tuple[str, Callable[..., Any]]],
        named: _Named | None = None,
    ) -> bool:
        """An outcome of an aggregate: True adds ``facts`` (and ``named``) and ``every``."""
        return self._branch(facts, every, None, named)

    def _branch(self, facts: list[Any], every: list[Any], cond: Condition | None, named: _Named | None = None) -> bool:
        if len(self.taken) >= self.limit:
            raise self.fail(f"more than {self.limit} branches on one path")
        i = len(self.taken)
        if i < len(self.prefix):
            outcome = self.prefix[i]
        else:
            no = self._feasible(False, facts, every, cond, named)
            yes = not no or self._feasible(True, facts, every, cond, named)
            outcome, forced = not no, not (no and yes)
            self.forced.append(forced)
        self.taken.append(outcome)
        if cond is not None:
            self.conditions.append(Condition(cond.poly, cond.relation, outcome))
        elif outcome:
            if named is not None:
                self.state.named.append(named)
            self.state.facts.extend(facts)
            self.state.every.extend(every)
        return outcome

    def _feasible(
        self, outcome: bool, facts: list[Any], every: list[Any], cond: Condition | None, named: _Named | None
    ) -> bool:
        """Whether the outcome may hold (False only when z3 decides it cannot). A False
        outcome of an aggregate adds nothing here (its facts come after, from the caller)."""
        import z3

        z = [z3.Real(f"v{j}") for j in range(_NV)]
        r3, base = sqrt3_facts(z3)
        solver = z3.SolverFor("QF_NRA")
        solver.set("rlimit", 2_000_000)
        solver.add(*base, *(condition_z3(c, z, r3) for c in self.conditions), *self.state.formulas(z, r3))
        if cond is not None:
            solver.add(condition_z3(Condition(cond.poly, cond.relation, outcome), z, r3))
        elif outcome:
            solver.add(*(f(z) for _, f in facts))
            for n in [*self.state.named, *([named] if named is not None else [])]:
                solver.add(*(f(self.state.at(z, n)) for _, f in every))
        return bool(solver.check() != z3.unsat)


class _Length:
    """len() of a list built from the observation: compared with 0, 1 or 2 (each a branch)."""

    def __init__(self, state: _State, coll: _Coll) -> None:
        self.state, self.coll = state, coll

    def _cmp(self, c: object, op: Callable[[int, int], bool]) -> bool:
        if type(c) is not int or c > 2:
            raise self.state.refuse(f"the robogram compared a length with {c!r:.20}")
        atom = self.state.length(self.coll)
        answers = {op(n, c) for n in {"0": (0,), "1": (1,), "2+": (2, 3)}[atom]}
        if len(answers) != 1:
            raise self.state.refuse(f"the robogram compared a length of 2 or more with {c}")
        return answers.pop()

    def __eq__(self, c: object) -> bool:  # type: ignore[override]
        return self._cmp(c, lambda a, b: a == b)

    def __ne__(self, c: object) -> bool:  # type: ignore[override]
        return self._cmp(c, lambda a, b: a != b)

    def __lt__(self, c: object) -> bool:
        return self._cmp(c, lambda a, b: a < b)

    def __le__(self, c: object) -> bool:
        return self._cmp(c, lambda a, b: a <= b)

    def __gt__(self, c: object) -> bool:
        return self._cmp(c, lambda a, b: a > b)

    def __ge__(self, c: object) -> bool:
        return self._cmp(c, lambda a, b: a >= b)

    def __bool__(self) -> bool:
        return self.state.length(self.coll) != "0"

    def __hash__(self) -> int:
        raise self.state.refuse("the robogram hashed a length")

    def __index__(self) -> int:
        raise self.state.refuse("the robogram used a length as a number")


def _current() -> _State | None:
    run = _RUNS[-1] if _RUNS else None
    return run.state if isinstance(run, _ParamDecider) else None


def _abstract(state: _State, arg: object) -> _Coll | None:
    """The abstract collection ``arg`` is (a generator over one: its classes), or None."""
    import types

    if isinstance(arg, _Coll):
        return arg
    if isinstance(arg, types.GeneratorType) and arg.gi_frame is not None:
        source = arg.gi_frame.f_locals.get(".0")
        if isinstance(source, _AbsIter):
            assert state.dec is not None
            if state.dec.generic is not None:
                raise state.refuse("a generator over the observation inside another")
            return state.body(arg, source.coll)
    return None


def _replacement(name: str, real: Callable[..., Any]) -> Callable[..., Any]:
    """The builtin ``name`` as the robogram's module sees it during a run: on an abstract
    collection, its exact description; on anything else, the builtin itself."""

    def aggregate(*args: Any, **kwargs: Any) -> Any:
        state = _current()
        coll = _abstract(state, args[0]) if state is not None and len(args) == 1 else None
        if state is None or coll is None:
            if state is not None and any(isinstance(a, (_Coll, _AbsIter)) for a in args):
                raise state.refuse(f"the robogram called {name}() on the observation with other arguments")
            return real(*args, **kwargs)
        if kwargs:
            raise state.refuse(f"the robogram called {name}() on the observation with {', '.join(kwargs)}")
        if state.dec is not None and state.dec.generic is not None:
            raise state.refuse(f"the robogram called {name}() on the observation inside a generator over it")
        if name == "len":
            if coll.observation:
                raise state.refuse("the robogram took the length of the observation")
            return _Length(state, coll)
        if name in ("max", "min"):
            return state.extremum(coll, name)
        if name in ("any", "all"):
            return state.truth(coll, name)
        return _Coll(state, coll.classes, False, coll.full)  # sorted: its first and last entries are min and max

    aggregate.__name__ = name
    return aggregate


_AGGREGATES = ("max", "min", "sorted", "any", "all", "len")


@contextlib.contextmanager
def _aggregates(module: object) -> Iterator[None]:
    """The robogram's module sees the aggregates' abstract versions while a run lasts."""
    # the robogram's module and the algorithms' (whose helpers a robogram may call)
    names = [n for n in sys.modules if n == "algorithms" or n.startswith("algorithms.")]
    modules = {id(m): m for m in [module, *(sys.modules[n] for n in names)] if m is not None}
    saved = {(k, n): m.__dict__.get(n, _MISSING) for k, m in modules.items() for n in _AGGREGATES}
    for m in modules.values():
        for n in _AGGREGATES:
            setattr(m, n, _replacement(n, getattr(builtins, n)))
    try:
        yield
    finally:
        for (k, n), v in saved.items():
            if v is _MISSING:
                delattr(modules[k], n)
            else:
                setattr(modules[k], n, v)


@dataclass(frozen=True, slots=True)
class _AbstractPath:
    conditions: tuple[Condition, ...]
    state: _State
    destinations: tuple[Point, ...]


def abstract_paths(algorithm: str, variant: str | None, max_paths: int = 2000) -> list[_AbstractPath]:
    """Every path of the robogram for a robot that sees a point above it, among any number of
    observed points (raises NotSymbolic when the code does what the abstraction does not follow)."""
    spec = get_algorithm(algorithm)
    module = sys.modules[spec.robogram.__module__]
    out: list[_AbstractPath] = []
    prefix: list[bool] = []
    forced: list[bool] = []
    while True:
        state = _State()
        dec = _ParamDecider(prefix, forced, state)
        state.dec = dec
        raised: Exception | None = None
        result: object = None
        with _symbolic_run(dec), _aggregates(module):
            state.v = [Poly.variable(j, _NV, dec) for j in range(_NV)]
            above = state.element("a point above the robot")

            def high(z: list[Any], a: _Named = above) -> Any:
                return z[a.yi] > z[1]

            state.facts.append(("a point above the robot", high))
            observation = _Coll(state, (_Class((), Point(state.v[2], state.v[3])),), True)  # type: ignore[arg-type]
            try:
                result = spec.destinations(Point(state.v[0], state.v[1]), observation, variant)  # type: ignore[arg-type]
            except Exception as exc:
                raised = exc
        if dec.failure is not None:
            raise NotSymbolic(dec.failure) from raised
        if raised is not None:
            raise NotSymbolic(f"the robogram raised {type(raised).__name__}: {raised}") from raised
        if not isinstance(result, tuple) or not all(
            isinstance(p, Point) and type(p.x) is Poly and type(p.y) is Poly for p in result
        ):
            raise NotSymbolic(f"the robogram returned {type(result).__name__}, not a tuple of points")
        if any(_generic(c) for p in result for c in (p.x, p.y)):  # type: ignore[arg-type]
            raise NotSymbolic("a destination depends on an element of a generator over the observation")
        out.append(_AbstractPath(tuple(dec.conditions), state, result))
        if len(out) > max_paths:
            raise NotSymbolic(f"more than {max_paths} paths")
        taken, forced = dec.taken, dec.forced
        while taken and (taken[-1] or forced[-1]):
            taken.pop()
            forced.pop()
        if not taken:
            return out
        taken[-1] = True
        prefix = taken


_ABSTRACT: dict[tuple[object, str | None], tuple[_AbstractPath, ...]] = {}


def _abstract_paths(algorithm: str, variant: str | None) -> tuple[_AbstractPath, ...]:
    """The abstract paths, cross-checked, once per robogram function in a run."""
    spec = get_algorithm(algorithm)
    key = (spec.robogram, variant)
    if key not in _ABSTRACT:
        paths = abstract_paths(algorithm, variant)
        _cross_check_abstract(algorithm, variant, paths)
        _ABSTRACT[key] = tuple(paths)
    return _ABSTRACT[key]


def cross_observations() -> list[tuple[Point, tuple[Point, ...]]]:
    """Exact observations of 1 to 6 points with one above the robot (deterministic): small
    integers and Q(sqrt3) values, points on the robot's vertical axis and on its Go-lines,
    several points on the top line, points below it."""
    import random

    from algorithms.field import SQRT3

    rng = random.Random("abstract cross-check")
    o, r = Point(exact(0), exact(0)), SQRT3
    fixed = (  # the robot at the origin, the top line at y = 3, its Go-lines meeting it at -sqrt3 and sqrt3
        (exact(0), exact(1)),  # B(2.2.c), a corner on the vertical axis (the freeze)
        (exact(1), exact(3) / 2),  # B(2.2.c), both corners inside the Go-lines
        (exact(5), exact(6)),  # every point outside, on one side (pseudocode's first branch)
        (exact(5),),  # B(2.1) outside the Go-lines
        (exact(0),),  # B(2.1) on the axis
        (r, exact(4)),  # a corner on a Go-line
        (-r, exact(0), r),  # both Go-lines through corners
        (exact(-5), exact(0), exact(5)),  # B(2.2.a)
        (exact(-1), exact(1), exact(4)),  # B(2.2.b)
    )
    out: list[tuple[Point, tuple[Point, ...]]] = [
        (o, (*(Point(x, exact(3)) for x in xs), Point(exact(2), exact(1)), Point(exact(-1), exact(-2)))) for xs in fixed
    ]
    out += [(o, tuple(Point(x, exact(3)) for x in xs)) for xs in fixed]
    while len(out) < 30:
        own = Point(exact(rng.randint(-2, 2)), exact(rng.randint(-2, 1)))
        top = own.y + rng.choice([1, 2, 3])
        h = top - own.y
        xs = [
            own.x,
            own.x + h / SQRT3,
            own.x - h / SQRT3,
            own.x + rng.randint(-4, 4),
            own.x + exact(rng.randint(-6, 6)) / 5,
        ]
        pts: set[Point] = set()
        for _ in range(rng.randint(1, 6)):
            if rng.random() < 0.6:
                pts.add(Point(exact(rng.choice(xs)), exact(top)))
            else:
                pts.add(
                    Point(exact(rng.randint(-4, 4)), exact(rng.randint(-3, 3)) + (SQRT3 if rng.random() < 0.2 else 0))
                )
        pts.discard(own)
        if any(p.y > own.y for p in pts):
            out.append((own, tuple(sorted(pts))))
    return out


def _num(z3: Any, c: Any, r3: Any) -> Any:
    q = exact(c)
    return z3.Q(q.a.numerator, q.a.denominator) + z3.Q(q.b.numerator, q.b.denominator) * r3


def _cross_check_abstract(algorithm: str, variant: str | None, paths: Sequence[_AbstractPath]) -> None:
    """Each exact observation of :func:`cross_observations` is one model of some path's
    facts and conditions (its points the elements of S: every fact about every element at
    each of them, every named element one of them), and on every such path the destinations
    are the robogram's own on those numbers: an abstraction that describes an aggregate
    wrongly is caught here, and no proof rests on it."""
    import z3

    spec = get_algorithm(algorithm)
    z = [z3.Real(f"v{j}") for j in range(_NV)]
    r3, base = sqrt3_facts(z3)
    element = (z[_ELEMENT[0]], z[_ELEMENT[1]])
    # each path's terms once: its conditions and facts, its facts about every element (at the
    # generic element, substituted by each observed point below), its destinations
    terms = [
        (
            [condition_z3(c, z, r3) for c in path.conditions] + list(path.state.formulas(z, r3)),
            [f(z) for _, f in path.state.every],
            [(to_z3(d.x, z, r3), to_z3(d.y, z, r3)) for d in path.destinations],  # type: ignore[arg-type]
        )
        for path in paths
    ]
    for own, seen in cross_observations():
        real = tuple(spec.destinations(own, seen, variant))
        hits = 0
        concrete = [(_num(z3, p.x, r3), _num(z3, p.y, r3)) for p in seen]
        for path, (facts, every, dests) in zip(paths, terms, strict=True):
            solver = z3.SolverFor("QF_NRA")
            solver.set("rlimit", 5_000_000)
            solver.add(*base, z[0] == _num(z3, own.x, r3), z[1] == _num(z3, own.y, r3), *facts)
            for n in path.state.named:
                solver.add(z3.Or(*(z3.And(z[n.xi] == x, z[n.yi] == y) for x, y in concrete)))
            for x, y in concrete:
                solver.add(*(z3.substitute(t, (element[0], x), (element[1], y)) for t in every))
            answer = solver.check()
            if answer == z3.unsat:
                continue
            if answer != z3.sat or len(dests) != len(real):
                raise NotSymbolic(f"the abstract paths do not describe the robogram on {own}, {seen}: {answer}")
            solver.add(
                z3.Or(
                    *(
                        z3.Or(dx != _num(z3, q.x, r3), dy != _num(z3, q.y, r3))
                        for (dx, dy), q in zip(dests, real, strict=True)
                    )
                )
            )
            if solver.check() != z3.unsat:
                raise NotSymbolic(f"an abstract path gives other destinations than the robogram on {own}, {seen}")
            hits += 1
        if not hits:
            raise NotSymbolic(f"no abstract path holds for the exact observation {own}, {seen}")


def prove_every_n(claim: str, algorithm: str, variant: str | None) -> CycleProof:
    """Decide ``claim``'s destination property for every observation, of any number of
    points, with one above the robot: the abstract paths (raises NotSymbolic when the
    robogram cannot be followed that way), one z3 query per path and destination."""
    key = (claim, get_algorithm(algorithm).robogram, variant, 0)
    if key not in _PROOFS:
        _PROOFS[key] = _prove_every_n(claim, algorithm, variant)
    return _PROOFS[key]


def _prove_every_n(claim: str, algorithm: str, variant: str | None) -> CycleProof:
    import z3

    words, prop = PER_CYCLE[claim]
    t0 = time.perf_counter()
    paths = _abstract_paths(algorithm, variant)
    z = [z3.Real(f"v{j}") for j in range(_NV)]
    r3, base = sqrt3_facts(z3)
    texts: list[str] = []
    queries = 0
    for number, path in enumerate(paths, start=1):
        for choice, dest in enumerate(path.destinations):
            queries += 1
            solver = z3.SolverFor("QF_NRA")
            solver.set("rlimit", 5_000_000)
            polys = path_polys([Path(0, path.conditions, path.destinations)])
            solver.add(*base, *constant_facts(z3, polys))
            solver.add(*(condition_z3(c, z, r3) for c in path.conditions), *path.state.formulas(z, r3))
            dx = to_z3(dest.x, z, r3) - z[0]  # type: ignore[arg-type]
            dy = to_z3(dest.y, z, r3) - z[1]  # type: ignore[arg-type]
            solver.add(z3.Not(prop(z3, dx, dy)))
            named = ", ".join(f"(v{n.xi}, v{n.yi}) {n.why}" for n in path.state.named)
            case = (
                f"; {claim}, {algorithm} {variant or ''}: the observer (v0, v1) and an observation S of any size; "
                f"path {number} of {len(paths)}, destination {choice + 1}: {show(dest)}\n"
                f"; named elements of S: {named}\n"
                f"; facts: {'; '.join(t for t, _ in path.state.facts)}; for every element: "
                f"{'; '.join(t for t, _ in path.state.every) or 'none'}\n"
                f"; path conditions: {' and '.join(map(str, path.conditions)) or 'none'}\n"
                f"; asserted: not: {words}\n; expected: unsat\n"
            )
            texts.append(case + "(set-logic QF_NRA)\n" + solver.to_smt2())
            answer = solver.check()
            if answer == z3.unsat:
                continue
            what = "breaks" if answer == z3.sat else "may break (z3: unknown)"
            when = " and ".join(map(str, path.conditions)) or "always"
            detail = f"the destination {show(dest)}, of an observation of any size, {what} it when {when}"
            kind = "fails" if answer == z3.sat else "unknown"
            return CycleProof(kind, 0, queries, {0: len(paths)}, round(time.perf_counter() - t0, 1), detail)
    seconds = round(time.perf_counter() - t0, 1)
    return CycleProof("proved", 0, queries, {0: len(paths)}, seconds, words, None, tuple(texts))
