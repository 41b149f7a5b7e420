"""Checking a claim: the method it names, an honest verdict, and the evidence for it.

Verdicts: ``proved`` (an exact decision procedure covered the whole claim), ``refuted``
(a counterexample file under ``counterexamples/`` that replays exactly and shows the
violation), ``not-refuted`` (a bounded search found nothing; the evidence says what was
searched) and ``unknown`` (a solver gave up, or the claim has no checker yet).
"""

from __future__ import annotations

import dataclasses
import enum
import functools
import random
import time
from collections.abc import Callable
from dataclasses import dataclass, field
from fractions import Fraction
from pathlib import Path
from typing import Any

from algorithms.field import QSqrt3, exact, format_number
from algorithms.registry import get_algorithm
from verify.claims import Claim
from verify.errors import UsageError
from verify.execution import run_steps
from verify.exhaustive import collinear_same_destination
from verify.explore import explore
from verify.findings import save_finding
from verify.generators import SHAPES, configuration
from verify.hypothesis_search import hypothesis_model, hypothesis_search
from verify.model import Model
from verify.properties import MODEL_VARIANTS, PROPERTIES, model_variant, reading_model, violations
from verify.replay import ReplayResult, replay_file, replay_trace
from verify.search import random_search, shapes_for
from verify.smt import lemma2, lemma4_scalene
from verify.symbolic import NotSymbolic, convex_certificate
from verify.synthesis import SYNTHESIZERS, synthesize
from verify.trace import Trace, rounds_as_events

__all__ = ["DEFAULT_BUDGET", "METHODS", "CheckResult", "Verdict", "applicable", "check_claim", "search_claim"]

DEFAULT_BUDGET = 5.0  # seconds at most per bounded search (200 seeded runs)
ROOT = Path(__file__).resolve().parent.parent
COUNTEREXAMPLES = ROOT / "counterexamples"


class Verdict(enum.Enum):
    PROVED = "proved"
    REFUTED = "refuted"
    NOT_REFUTED = "not-refuted"
    UNKNOWN = "unknown"


@dataclass(frozen=True, slots=True)
class CheckResult:
    """The verdict on one claim under one variant of its algorithm."""

    claim: str
    variant: str | None
    verdict: Verdict
    method: str
    evidence: str
    command: str
    counterexample: str | None = None
    stats: dict[str, Any] = field(default_factory=dict)
    #: The reading of the model the verdict is under (docs/model.md); "stated" = the paper's.
    model: str = "stated"

    def to_json(self) -> dict[str, Any]:
        return {
            "claim": self.claim,
            "variant": self.variant,
            "model": self.model,
            "verdict": self.verdict.value,
            "method": self.method,
            "evidence": self.evidence,
            "command": self.command,
            "counterexample": self.counterexample,
            "stats": self.stats,
        }

    @classmethod
    def from_json(cls, d: dict[str, Any]) -> CheckResult:
        return cls(
            d["claim"],
            d["variant"],
            Verdict(d["verdict"]),
            d["method"],
            d["evidence"],
            d["command"],
            d.get("counterexample"),
            d.get("stats", {}),
            d.get("model", "stated"),
        )


@functools.lru_cache(maxsize=4)
def _replayed(folder: str) -> tuple[tuple[str, ReplayResult, str | None, str, str | None, str | None], ...]:
    """Every committed counterexample, replayed once:
    (path, result, variant, algorithm, claim, model variant)."""
    from verify.trace import read_trace

    out = []
    for path in sorted(Path(folder).glob("*.json")):
        result = replay_file(path)
        if result.valid:
            trace = read_trace(path)
            out.append(
                (
                    str(path),
                    result,
                    trace.variant,
                    trace.algorithm,
                    trace.claim,
                    model_variant(trace.algorithm, trace.model),
                )
            )
    return tuple(out)


def _rel(path: str | Path) -> str:
    p = Path(path).resolve()
    try:
        return str(p.relative_to(ROOT))
    except ValueError:
        return str(p)


def _committed(claim: Claim, variant: str | None, folder: Path, model: str = "stated") -> CheckResult | None:
    default = variant in (None, "pseudocode")
    # files made for this claim first, then any other file that happens to break it
    files = sorted(_replayed(str(folder)), key=lambda f: f[4] != claim.id)
    for path, result, trace_variant, alg, _, mv in files:
        if alg != claim.algorithm or (trace_variant in (None, "pseudocode")) != default or mv != model:
            continue
        if not default and trace_variant != variant:
            continue
        hits = [v for v in result.violations if v.claim == claim.id]
        if hits:
            where = f"{'event' if result.unit == 'event' else 'step'} {hits[0].step}"
            return CheckResult(
                claim.id,
                variant,
                Verdict.REFUTED,
                "counterexample replayed exactly",
                f"{hits[0].detail} ({where})",
                f"verify replay {_rel(path)}",
                _rel(path),
            )
    return None


def collinear_check(claim: Claim, variant: str | None, model: Model, folder: Path, save: bool, cmd: str) -> CheckResult:
    """Lemma 1's one-round statement by exhaustive enumeration under ``model``."""
    ex = collinear_same_destination(model, variant)
    stats = {"cases": ex.cases}
    if ex.holds:
        return CheckResult(
            claim.id,
            variant,
            Verdict.PROVED,
            "exhaustive enumeration",
            ex.detail + " (the collinear branch depends only on the order of the points)",
            cmd,
            None,
            stats,
        )
    assert ex.counterexample is not None
    trace = dataclasses.replace(ex.counterexample, claim=claim.id, expect={"gathered": False})
    return _confirm(claim, variant, trace, folder, save, "exhaustive enumeration, replayed", stats, cmd)


def _default_model() -> Model:
    return Model("fsync", 4, (2, 2), False, exact(1) / 10)


def check_claim(
    claim: Claim,
    budget: float = DEFAULT_BUDGET,
    seed: int = 0,
    folder: Path = COUNTEREXAMPLES,
    save: bool = True,
    algorithm: str | None = None,
    model: Model | None = None,
) -> list[CheckResult]:
    """Check ``claim`` under each variant it names (once if it names none).

    ``algorithm`` and ``model``: a user's robogram, checked against a generic claim by
    random search under that model.
    """
    if claim.algorithm == "*":
        if algorithm is None or model is None:
            raise UsageError(f"{claim.id} is checked for your own robogram: pass --algorithm module:function")
        cmd = f"verify check {claim.id} --algorithm {algorithm} {_model_flags(model)} --seed {seed}"
        proof = convexity_proof(claim, None, model, cmd, algorithm) if claim.id in CONVEXITY_PROOFS else None
        if proof is not None:
            return [proof]
        return [_search(claim, algorithm, None, budget, seed, folder, save, model, cmd)]
    return [_check(claim, v, budget, seed, folder, save) for v in (claim.variants or (None,))]


def _model_flags(m: Model) -> str:
    return f"--scheduler {m.scheduler} --n {m.n} --k {m.k[0]} {m.k[1]} --agreement {m.agreement}"


def _check(claim: Claim, variant: str | None, budget: float, seed: int, folder: Path, save: bool) -> CheckResult:
    cmd = f"verify check {claim.id}"
    if claim.method.startswith("smt:"):
        prover = lemma2 if claim.method == "smt:lemma-2" else lemma4_scalene
        out = prover(max(budget, 60.0))
        stats = {"queries": out.queries}
        if out.status == "proved":
            split = "choice of the longest side of each of the 4 triangles"
            if claim.method != "smt:lemma-2":
                split += " and of the triangle each robot is shown"
            return CheckResult(
                claim.id,
                variant,
                Verdict.PROVED,
                "z3, complete case split",
                f"every {split} that would break the claim is unsat over the six squared distances taken as "
                f"free positive reals (a relaxation of every configuration of 4 points with no two equal sides "
                f"in a triangle, degenerate triangles included): {out.queries} queries, each unsat",
                cmd,
                None,
                stats,
            )
        return CheckResult(
            claim.id,
            variant,
            Verdict.UNKNOWN,
            "z3, complete case split",
            f"z3: {out.detail}",
            cmd,
            None,
            stats,
        )
    if claim.method == "exhaustive:collinear":
        return collinear_check(claim, variant, _default_model(), folder, save, cmd)
    if claim.method == "simulation":
        from verify.simclaims import check_simulation_claim  # it builds on this module

        return check_simulation_claim(claim, variant, cmd)
    if claim.id in CONVEXITY_PROOFS:
        proof = convexity_proof(claim, variant, _default_model(), cmd)
        if proof is not None:
            return proof
    committed = _committed(claim, variant, folder)
    if committed is not None:
        return committed
    cmd += f" --seed {seed}"
    if claim.algorithm == "gather42" and claim.id in _EVENTUAL:
        first = explore_both(claim, variant, budget, seed, folder, save, cmd)
    else:
        first = _search(claim, claim.algorithm or "", variant, budget, seed, folder, save, None, cmd)
    if first.verdict is not Verdict.NOT_REFUTED or budget <= 0.5:  # a tiny budget: a quick look only
        return first
    results = [first]
    # the other bounded methods, each with its own work bound (the time is only a guard)
    results.append(_hypothesis(claim, variant, max(budget, GUARD), seed, folder, save, cmd))
    if claim.id in SYNTHESIZERS and results[-1].verdict is Verdict.NOT_REFUTED:
        stated = ("fsync", "others", False)
        results.append(_synthesis(claim, variant, max(budget, SYNTHESIS_GUARD), folder, save, cmd, stated))
    return _combined(results)


GUARD = 30.0  # seconds at most for a work-bounded search in verify check / verify all
SYNTHESIS_GUARD = 120.0


def _combined(results: list[CheckResult]) -> CheckResult:
    """One verdict from several bounded methods: the first refutation, else all the evidence."""
    for r in results:
        if r.verdict is not Verdict.NOT_REFUTED:
            return r
    first = results[0]
    return dataclasses.replace(
        first,
        method=" + ".join(r.method.replace(" (bounded)", "") for r in results) + " (bounded)",
        # an already combined result keeps its own labels
        evidence="; ".join(
            r.evidence if " + " in r.method else f"{r.method.replace(' (bounded)', '')}: {r.evidence}" for r in results
        ),
        stats={k: v for r in results for k, v in (r.stats if " + " in r.method else {r.method: r.stats}).items()},
    )


#: Claims that follow from "every destination is a convex combination of what the robot
#: sees", with the schedulers under which the consequence holds.
CONVEXITY_PROOFS = {
    "hull": ("fsync", "ssync", "async"),
    "generic/hull": ("fsync", "ssync", "async"),
    # A round's new positions lie in the hull of the positions it started from, so no
    # distance between them exceeds the old span. Under ASYNC a robot may act on a stale
    # snapshot, whose hull is not the current one: not covered.
    "lemma-5/non-increasing": ("fsync", "ssync"),
    "generic/span": ("fsync", "ssync"),
}


def convexity_proof(
    claim: Claim, variant: str | None, model: Model, cmd: str, algorithm: str | None = None
) -> CheckResult | None:
    """A proof by symbolic execution of the robogram (verify/symbolic.py), or None when
    it does not apply (the scheduler, or a robogram the executor cannot follow)."""
    if model.scheduler not in CONVEXITY_PROOFS[claim.id]:
        return None
    spec = get_algorithm(algorithm or claim.algorithm or "")
    try:
        holds, _, paths = convex_certificate(spec, variant, model.n - 1)
    except NotSymbolic:
        return None
    if not holds:
        return None  # the search finds and replays a concrete violation
    evidence = (
        f"symbolic execution of the robogram over polynomial coordinates, every branch outcome taken "
        f"(infeasible paths included): on each of its {paths} paths, for 0 to {model.n - 1} "
        "observed points, every destination is a fixed convex combination of the robot's own and observed "
        "positions (each path cross-checked against the robogram run on exact inputs); similarities are "
        "affine, so the same holds in global coordinates"
    )
    if claim.id in ("lemma-5/non-increasing", "generic/span"):
        evidence += (
            "; a stop lies on the segment to the destination, so every robot that moves stays in the hull of "
            f"the round's starting positions ({model.scheduler.upper()} rounds: views show current positions), "
            "and no two points of a convex hull are farther apart than the span"
        )
    return CheckResult(
        claim.id, variant, Verdict.PROVED, "symbolic execution, convexity", evidence, cmd, None, {"paths": paths}
    )


#: Exhaustive exploration: initial configurations per claim, and the depth bound.
EXPLORE_STARTS = 40
EXPLORE_DEPTH = 4
EXPLORE_ROUNDS = 8000  # rounds applied at most per claim (the time budget is only a guard)
#: Where a non-rigid move may stop short of its destination, besides reaching it.
EXPLORE_STOPS: tuple[QSqrt3, ...] = (exact(Fraction(1, 2)),)
EXPLORE_STOPS_DEPTH = 2  # the stops multiply the choices of a round: a shallower search


def explore_both(
    claim: Claim,
    variant: str | None,
    budget: float,
    seed: int,
    folder: Path,
    save: bool,
    cmd: str,
    reading: tuple[str, str, bool] = ("fsync", "others", False),
) -> CheckResult:
    """The exhaustive search of ``verify check``: rigid moves to EXPLORE_DEPTH rounds, then
    moves that may also stop at EXPLORE_STOPS to EXPLORE_STOPS_DEPTH rounds."""
    guard = max(budget, GUARD)  # the rounds bound, not the clock, ends these searches
    rigid = _explore(claim, variant, guard, seed, folder, save, cmd, EXPLORE_DEPTH, reading, ())
    if rigid.verdict is not Verdict.NOT_REFUTED or reading[2]:  # a rigid reading has no stops
        return rigid
    stops = _explore(claim, variant, guard, seed, folder, save, cmd, EXPLORE_STOPS_DEPTH, reading, EXPLORE_STOPS)
    if stops.verdict is not Verdict.NOT_REFUTED:
        return stops
    fractions = ", ".join(map(format_number, EXPLORE_STOPS))
    return _combined(
        [
            dataclasses.replace(rigid, method="exhaustive search, rigid moves (bounded)"),
            dataclasses.replace(stops, method=f"exhaustive search, stops at {fractions} (bounded)"),
        ]
    )


def explore_model(algorithm: str, reading: tuple[str, str, bool], stops: tuple[QSqrt3, ...]) -> Model:
    """The model the exhaustive search plays: the algorithm's own (4 robots), with rigid
    moves when no stop fractions are given; under ASYNC, SSYNC rounds (each is an ASYNC
    execution), rewritten as events when a finding is saved."""
    scheduler = "ssync" if reading[0] == "async" else reading[0]
    rigid = not stops or reading[2]
    delta = exact(Fraction(1, 10))  # rigid moves do not need it; claims speak of it (Lemma 6)
    if algorithm == "golines":
        return Model(scheduler, 4, (1, 2), rigid, delta, "y-axis", reading[1])
    return Model(scheduler, 4, (2, 2), rigid, delta, "none", reading[1])


def _explore(
    claim: Claim,
    variant: str | None,
    budget: float,
    seed: int,
    folder: Path,
    save: bool,
    cmd: str,
    depth: int = EXPLORE_DEPTH,
    reading: tuple[str, str, bool] = ("fsync", "others", False),
    stops: tuple[QSqrt3, ...] = EXPLORE_STOPS,
) -> CheckResult:
    """Every legal adversary choice of each round (views, destinations, stops at the given
    fractions, global axes), depth first up to ``depth`` rounds from EXPLORE_STARTS
    generated configurations: for an eventual claim a lasso that never gathers, for any
    other claim a round that breaks it. ``reading``: the (scheduler, view rule) played."""
    rng = random.Random(f"{claim.id}/{seed}")
    algorithm = claim.algorithm or ""
    as_events = reading[0] == "async"
    model = explore_model(algorithm, reading, stops)
    shapes = shapes_for(claim.id) or SHAPES
    t_end = time.monotonic() + budget
    states = distinct = starts = 0
    complete = True
    for _ in range(EXPLORE_STARTS):
        if time.monotonic() > t_end or states >= EXPLORE_ROUNDS:
            complete = False
            break
        start = configuration(rng, 4, shapes)
        out = explore(
            algorithm,
            variant,
            model,
            start,
            depth,
            t_end,
            claim.id,
            _breaks(claim.id),
            max_states=EXPLORE_ROUNDS - states,
            stops=stops,
            accept=_breaks_loop(claim.id),
            prune=claim.id not in RELATIVE_TO_START,
        )
        starts += 1
        states += out.states
        distinct += out.distinct
        complete = complete and out.complete
        if out.found is not None:
            found_trace = rounds_as_events(out.found, reading[1]) if as_events else out.found
            if found_trace.loop is not None:
                expect: dict[str, bool] = {"never_gathers": True}
            else:
                expect = {"gathered": replay_trace(found_trace).gathered_at is not None}
            trace = dataclasses.replace(
                found_trace,
                expect=expect,
                meta={
                    "title": f"exhaustive search found an execution that breaks {claim.id}",
                    "found_by": f"verify.explore, seed {seed}, depth {depth}",
                },
            )
            return _confirm(
                claim,
                variant,
                trace,
                folder,
                save,
                "exhaustive search, counterexample replayed",
                {"starts": starts, "rounds_applied": states},
                cmd,
            )
    stats = {"starts": starts, "rounds_applied": states, "canonical_states": distinct, "depth": depth}
    moves = "rigid moves" if model.rigid else "moves that reach their destination or stop at " + ", ".join(
        format_number(f) for f in stops
    ) + " of the way (when that travels at least delta = 1/10)"
    return CheckResult(
        claim.id,
        variant,
        Verdict.NOT_REFUTED,
        "exhaustive search (bounded)",
        ("no explored round breaks the claim " if claim.id not in _EVENTUAL else "no lasso that breaks the claim ")
        + f"within {depth} rounds of {starts} generated configurations: "
        f"every view assignment and destination, {moves}, global axes; configurations identified modulo "
        f"{'y-preserving similarities' if model.agreement == 'y-axis' else 'similarity'} and relabelling "
        f"({states} rounds applied, {distinct} distinct configurations"
        + ("" if complete else "; cut short by the bound on rounds or time")
        + ")"
        + (" (SSYNC rounds, which are ASYNC executions)" if as_events else ""),
        cmd,
        None,
        stats,
    )


def _confirm(
    claim: Claim,
    variant: str | None,
    trace: Trace,
    folder: Path,
    save: bool,
    method: str,
    stats: dict[str, Any],
    cmd: str,
    user_algorithm: str | None = None,
) -> CheckResult:
    """Replay a finding exactly; save it (unless ``save`` is false) and replay the file."""
    hits = [v for v in replay_trace(trace).violations if v.claim == claim.id]
    if not hits:
        return CheckResult(
            claim.id,
            variant,
            Verdict.UNKNOWN,
            method,
            "the search reported a violation that exact replay does not confirm",
            cmd,
            None,
            stats,
        )
    if not save:
        return CheckResult(
            claim.id, variant, Verdict.REFUTED, method, hits[0].detail + " (not saved)", cmd, None, stats
        )
    folder.mkdir(parents=True, exist_ok=True)
    path = save_finding(trace, folder)
    _replayed.cache_clear()
    again = [v for v in replay_file(path).violations if v.claim == claim.id]
    if not again:
        return CheckResult(
            claim.id,
            variant,
            Verdict.UNKNOWN,
            method,
            f"the saved file {_rel(path)} does not replay the violation",
            cmd,
            None,
            stats,
        )
    flag = f"--algorithm {user_algorithm} " if user_algorithm else ""
    where = f" ({'event' if trace.events is not None else 'step'} {again[0].step})"
    return CheckResult(
        claim.id,
        variant,
        Verdict.REFUTED,
        method,
        again[0].detail + where,
        f"verify replay {flag}{_rel(path)}",
        _rel(path),
        stats,
    )


def _search(
    claim: Claim,
    alg: str,
    variant: str | None,
    budget: float,
    seed: int,
    folder: Path,
    save: bool,
    model: Model | None,
    cmd: str,
    reading: tuple[str, str, bool] | None = None,
) -> CheckResult:
    found = random_search(claim.id, alg, variant, budget, seed, model=model, reading=reading)
    if found.found is not None:
        return _confirm(
            claim,
            variant,
            found.found,
            folder,
            save,
            "random search, counterexample replayed",
            found.stats,
            cmd,
            alg if model is not None else None,
        )
    s = found.stats
    unit = "rounds" if "rounds" in s else "events"
    return CheckResult(
        claim.id,
        variant,
        Verdict.NOT_REFUTED,
        "random search (bounded)",
        f"no violation in {s['runs']} random executions ({s[unit]} {unit}, {s['per_run']} each, seed {seed}"
        + ("; the time budget ran out first" if s["budget_exhausted"] else "")
        + f"); {s['gathered_runs']} of them gathered"
        + (
            ". A random run refutes an eventual property only through a loop, which it does not look for"
            if claim.id in _EVENTUAL
            else ""
        ),
        cmd,
        None,
        s,
    )


_EVENTUAL = {"lemma-1/gathers", "theorem-1", "theorem-2", "lemma-9", "lemma-6", "generic/gathers"}


def _breaks(claim: str) -> Callable[[Trace], bool] | None:
    """For a claim about each step (not an eventual one): does an execution break it?"""
    if claim in _EVENTUAL:
        return None

    def breaks(execution: Trace) -> bool:
        return bool(violations(execution, run_steps(execution), None, [claim]))

    return breaks


#: Claims measured against the initial configuration (its extremal lines and T): the
#: exhaustive search may not identify similar configurations reached from it.
RELATIVE_TO_START = {"no-cross-T", "lemma-9"}


def _breaks_loop(claim: str) -> Callable[[Trace], bool]:
    """For an eventual claim: does a lasso break it (not every lasso breaks Lemma 6)?"""

    def breaks(lasso: Trace) -> bool:
        return any(v.claim == claim for v in replay_trace(lasso).violations)

    return breaks


#: The methods of ``verify search`` and the claims each applies to.
METHODS = ("random", "hypothesis", "exhaustive", "smt")


def applicable(claim: Claim, method: str) -> bool:
    if method == "smt":
        return claim.method.startswith("smt:") or claim.id in SYNTHESIZERS
    if method == "exhaustive":
        return claim.algorithm in ("gather42", "golines") and claim.id in PROPERTIES
    return claim.method == "search" and claim.algorithm not in (None, "*")  # random, hypothesis


def _hypothesis(
    claim: Claim,
    variant: str | None,
    budget: float,
    seed: int,
    folder: Path,
    save: bool,
    cmd: str,
    reading: tuple[str, str, bool] | None = None,
) -> CheckResult:
    model = None
    if reading is not None:
        base = hypothesis_model(claim.algorithm or "")
        model = reading_model(base, reading)
    out = hypothesis_search(claim.id, claim.algorithm or "", variant, budget, seed, model=model)
    if out.found is not None:
        trace = dataclasses.replace(
            out.found,
            claim=claim.id,
            meta={
                "title": f"Hypothesis found (and shrank) an execution that breaks {claim.id}",
                "found_by": f"verify.hypothesis_search, seed {seed}",
            },
        )
        ever = replay_trace(trace).gathered_at is not None
        trace = dataclasses.replace(trace, expect={"gathered": ever})
        return _confirm(claim, variant, trace, folder, save, "Hypothesis search, shrunk, replayed", out.stats, cmd)
    s = out.stats
    return CheckResult(
        claim.id,
        variant,
        Verdict.NOT_REFUTED,
        "Hypothesis search (bounded)",
        f"no violation in {s['examples']} generated executions (seed {seed}"
        + ("; the time budget ran out first" if s["budget_exhausted"] else "")
        + ")",
        cmd,
        None,
        {k: v for k, v in s.items() if k != "seconds"},
    )


def _synthesis(
    claim: Claim,
    variant: str | None,
    budget: float,
    folder: Path,
    save: bool,
    cmd: str,
    reading: tuple[str, str, bool],
) -> CheckResult:
    """z3 asked for a one-round violation over the robogram's symbolic paths."""
    if reading[1] == "distance":  # views that depend on the distances, not only on coincidences
        return CheckResult(
            claim.id, variant, Verdict.UNKNOWN, "z3 synthesis", "not available for distance-based views", cmd
        )
    model = reading_model(_default_model(), ("fsync", reading[1], reading[2]))
    out = synthesize(claim.id, claim.algorithm or "", variant, model, budget)
    s = out.stats
    if out.found is not None:
        return _confirm(claim, variant, out.found, folder, save, "z3 synthesis, replayed", s, cmd)
    if out.status == "error":
        return CheckResult(claim.id, variant, Verdict.UNKNOWN, "z3 synthesis", str(s.get("error")), cmd, None, s)
    if out.status == "timeout":
        detail = f"the synthesis did not finish within {budget:g} s"
    else:
        detail = (
            f"{s['queries']} queries over {s['families']} patterns of shared points, every view of the two robots "
            f"and every path of the robogram for each: {s['unsat']} unsat, {s['unknown']} unknown"
            + (f", {s['skipped_irrational']} models outside Q(sqrt3) skipped" if s["skipped_irrational"] else "")
        )
    return CheckResult(
        claim.id,
        variant,
        Verdict.NOT_REFUTED,
        "z3 synthesis (bounded)",
        f"no one-round violation with rigid moves and global axes ({SYNTHESIZERS[claim.id]}): {detail}"
        + ("" if reading[0] == "fsync" else "; FSYNC rounds only, a part of the SSYNC adversary"),
        cmd,
        None,
        s,
    )


def search_claim(
    claim: Claim,
    method: str,
    budget: float,
    seed: int,
    folder: Path = COUNTEREXAMPLES,
    max_depth: int = EXPLORE_DEPTH,
    save: bool = True,
    reading: str = "stated",
    stops: tuple[QSqrt3, ...] = (),
) -> list[CheckResult]:
    """A fresh search by one method (committed findings are not consulted), under the
    paper's model or another ``reading`` of it (docs/model.md)."""
    out = []
    sched_rule = MODEL_VARIANTS.get(claim.algorithm or "", {}).get(reading) if reading != "stated" else None
    for v in claim.variants or (None,):
        cmd = f"verify search {claim.id} --method {method} --seed {seed}" + (
            f" --model {reading}" if reading != "stated" else ""
        )
        if method == "smt" and claim.id in SYNTHESIZERS:
            r = _synthesis(claim, v, budget, folder, save, cmd, sched_rule or ("fsync", "others", False))
        elif method == "smt" and reading != "stated":
            r = CheckResult(
                claim.id,
                v,
                Verdict.UNKNOWN,
                "z3, complete case split",
                "the case split is a proof under the paper's stated model only; the verdict under this reading "
                f"is `verify check {claim.id} --model {reading}`",
                cmd,
            )
        elif method == "smt":
            r = _check(claim, v, budget, seed, folder, save)
        elif method == "hypothesis":
            r = _hypothesis(claim, v, budget, seed, folder, save, cmd, sched_rule)
        elif method == "exhaustive":
            r = _explore(
                claim,
                v,
                budget,
                seed,
                folder,
                save,
                cmd + f" --max-depth {max_depth}" + (f" --stops {','.join(map(format_number, stops))}" * bool(stops)),
                max_depth,
                sched_rule or ("fsync", "others", False),
                stops,
            )
        else:
            r = _search(claim, claim.algorithm or "", v, budget, seed, folder, save, None, cmd, sched_rule)
        out.append(dataclasses.replace(r, model=reading))
    return out
