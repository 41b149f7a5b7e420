"""Verdicts from the decision procedures: z3 case splits, symbolic execution and z3 on every case."""

from __future__ import annotations

import dataclasses
from pathlib import Path

from algorithms.field import exact
from algorithms.registry import get_algorithm
from verify.claims.registry import Claim
from verify.claims.verdict import CheckResult, Verdict
from verify.model.model import Model
from verify.proofs.bounded_n import PER_CYCLE, prove_every_n, prove_per_cycle
from verify.proofs.code_premises import prove_scalene_premise
from verify.proofs.convexity import convex_certificate
from verify.proofs.enumeration import collinear_same_destination
from verify.proofs.ranking import RANKED, prove_ranking
from verify.proofs.smt import lemma2, lemma4_scalene
from verify.proofs.strict_span import STRICT, prove_strict
from verify.proofs.symbolic import NotSymbolic
from verify.verdicts.evidence import confirm


def default_model() -> Model:
    return Model("fsync", 4, (2, 2), False, exact(1) / 10)


def collinear_check(claim: Claim, variant: str | None, model: Model, folder: Path, save: bool, cmd: str) -> CheckResult:
    """Lemma 1's one-round statement under ``model``, decided from the robogram's code
    (verify/proofs/enumeration.py): proved, refuted by z3's model replayed, or unknown."""
    out = collinear_same_destination(model, variant, claim.algorithm or "gather42")
    stats: dict[str, object] = {"cases": out.cases, "queries": out.queries, "solver": "z3", "paths": out.paths}
    method = "symbolic execution and z3, every order type"
    if out.status == "proved":
        seen = ", ".join(f"{k} point{'s' * (k != 1)}: {v} path{'s' * (v != 1)}" for k, v in out.paths.items())
        views = (
            "the stated view rule's views (distance-based views are among them)"
            if model.view_rule == "distance"
            else f"every view of the {model.view_rule!r} rule"
        )
        negated = (
            f"the {model.n} destinations pairwise different"
            if model.scheduler == "fsync"
            else "two robots (which the scheduler may activate alone) with different destinations"
        )
        evidence = (
            f"decided from the robogram's code (docs/proofs.md): (1) frames: on a line, in any frame, every branch "
            f"of the robogram depends on the observed points alone and every destination lies on the line "
            f"(symbolic execution; {seen}, each cross-checked against the robogram on exact inputs), so a robot's "
            f"destination is a function of the positions alone; (2) for each of the {out.cases} ways {model.n} "
            "robots stand on a line, not all on one point (which of them share a point, the order of the points, up "
            f"to mirror image), one z3 query: the positions free reals in that order, each robot's destination any "
            f"path of {views}, listed in any order ({out.options} choices of robot, ordered view, path and "
            f"destination in all), and {negated}: {out.queries} queries, each unsat (and every case has a round: "
            f"{out.cases} more queries, each sat)"
        )
        return CheckResult(claim.id, variant, Verdict.PROVED, method, evidence, cmd, None, stats)
    if out.status == "fails" and out.found is not None:
        trace = dataclasses.replace(out.found, claim=claim.id, expect={"gathered": False})
        found = "symbolic execution and z3: a model of collinear robots with pairwise different destinations, replayed"
        return confirm(claim, variant, trace, folder, save, found, stats, cmd)
    return CheckResult(claim.id, variant, Verdict.UNKNOWN, method, f"not proved: {out.detail}", cmd, None, stats)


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


def smt_check(
    claim: Claim, variant: str | None, budget: float, cmd: str, folder: Path | None = None, save: bool = True
) -> CheckResult:
    """Lemma 2, or Lemma 4 (scalene), by z3 and cvc5 on a complete case split
    (verify/proofs/smt.py, in a child process killed after ``budget`` seconds); for Lemma 4,
    first the split's premise, decided from the robogram's code (verify/proofs/code_premises.py).
    A failing premise gives z3's round, replayed (saved under ``folder`` when one is given and
    ``save``), or an unknown verdict."""
    lemma4 = claim.method != "smt:lemma-2"
    premise = prove_scalene_premise(claim.algorithm or "gather42", variant, default_model()) if lemma4 else None
    if premise is not None and premise.status != "proved":
        stats: dict[str, object] = {"queries": premise.queries, "paths": premise.paths}
        if premise.status == "fails" and premise.found is not None:
            trace = dataclasses.replace(premise.found, claim=claim.id, expect={"gathered": False})
            method = "symbolic execution and z3: the premise's counterexample extended to a round, replayed"
            keep = save and folder is not None
            return confirm(claim, variant, trace, folder or Path("."), keep, method, stats, cmd)
        return CheckResult(
            claim.id,
            variant,
            Verdict.UNKNOWN,
            "symbolic execution, z3 and cvc5: the premise of the case split",
            f"not proved: {premise.detail}",
            cmd,
            None,
            stats,
        )
    prover = lemma2 if claim.method == "smt:lemma-2" else lemma4_scalene
    out = prover(budget)  # a child process killed after ``budget`` seconds (its caller's guard or cap)
    stats = {"queries": out.queries}
    if out.status == "unknown" and out.detail.startswith("timeout after"):
        stats["budget_exhausted"] = True  # the clock stopped it, not the solvers
    if out.status == "proved":
        split = "choice of the longest side of each of the 4 triangles"
        if lemma4:
            split += " and of the triangle each robot is shown"
        evidence = (
            f"every {split} that would break the claim is unsat over the six squared distances taken as "
            f"free positive reals (a relaxation of every configuration of 4 points with no two equal sides "
            f"in a triangle, degenerate triangles included): {out.queries} queries, each unsat ({out.detail}; "
            f"`verify check {claim.id} --proof-dir DIR` writes them as SMT-LIB 2 files)"
        )
        method = "z3 and cvc5, complete case split"
        if premise is not None:
            method = "symbolic execution, z3 and cvc5: the premise, then a complete case split"
            evidence = (
                "(1) the premise, decided from the robogram's code (docs/proofs.md): a robot shown a triangle with no "
                "two equal sides goes to the midpoint of its longest side. Symbolic execution of the robogram for a "
                "robot at the origin of its frame shown two free points (so every frame and both orders), z3 ruling "
                f"out branch outcomes no input takes: {premise.paths} paths, each cross-checked against the robogram "
                "on exact inputs; for each path, destination and choice of the longest side one query (the path's "
                "conditions, the three sides pairwise unequal, a degenerate triangle included and a collinear triple "
                "with one point midway excluded, that side strictly longest, the destination not its midpoint): "
                f"{premise.queries} queries, each unsat ({premise.detail}); a similarity keeps midpoints and the "
                "order of lengths, so it holds in global coordinates. (2) The case split: " + evidence
            )
            stats = {"queries": out.queries + premise.queries, "premise_queries": premise.queries}
            stats["split_queries"], stats["paths"] = out.queries, premise.paths
        return CheckResult(claim.id, variant, Verdict.PROVED, method, evidence, cmd, None, stats)
    return CheckResult(
        claim.id,
        variant,
        Verdict.UNKNOWN,
        "z3 and cvc5, complete case split",
        f"z3 and cvc5: {out.detail}",
        cmd,
        None,
        stats,
    )


def per_cycle_proof(
    claim: Claim,
    variant: str | None,
    cmd: str,
    reading: str = "stated",
    folder: Path | None = None,
    save: bool = True,
) -> CheckResult | None:
    """Lemma 7's claims for every N up to N_BOUND, then for every N (verify/proofs/bounded_n.py):
    proved when the abstract observation's queries are all unsat too, proved for N <= N_BOUND
    when only the bounded ones are. When a destination breaks the property, the cycle z3 found
    is replayed and (with ``folder``) saved as the refutation; None when the proof does not
    apply or z3 gives up (the searches then look for an execution)."""
    if claim.id not in PER_CYCLE:
        return None
    try:
        out = prove_per_cycle(claim.id, claim.algorithm or "", variant)
    except NotSymbolic:
        return None
    if out.status == "fails" and out.found is not None and folder is not None and reading == "stated":
        trace = dataclasses.replace(
            out.found,
            claim=claim.id,
            expect={"gathered": False},
            meta={"title": f"z3 found a cycle that breaks {claim.id}", "found_by": "verify.proofs.bounded_n"},
        )
        stats = {"queries": out.queries, "paths": out.paths}
        method = "symbolic execution and z3, per-cycle: a model of the negated property, replayed"
        return confirm(claim, variant, trace, folder, save, method, stats, cmd)
    if out.status != "proved":
        return None
    try:  # the same property for observations of any size: every N (docs/proofs.md)
        every = prove_every_n(claim.id, claim.algorithm or "", variant)
    except NotSymbolic as exc:
        every = None
        why = f"; not for every N: {exc}"
    if every is not None and every.status == "proved":
        evidence = (
            "for every N, under every scheduler, view rule, stop, frame and ASYNC interleaving (pending moves "
            "included). The invariant: every cycle of a robot below its topmost observed line moves from its start "
            f"s along the segment to its destination d, by at least min(delta, |d - s|) (or all of it), and "
            f"{every.detail}; the frames (translation, positive scale, mirrored x) keep it. Decided for every "
            "observation, of any number of points, with one above the robot: the robogram's own code run on an "
            "abstract observation S of unknown size, each aggregate it calls on S (max, min, sorted, any, all, len, "
            "the first and last entries of a sorted list) described exactly by fresh values and the facts every "
            "finite set satisfies, each comparison a branch z3 rules out when no input takes it "
            f"({every.paths[0]} paths, cross-checked against the robogram on exact observations of 1 to 6 points), "
            f"then one z3 query per path and destination, {every.queries} in all, each unsat (z3); observations of "
            f"1 to {out.max_n - 2} points also by the bounded proof ({out.queries} queries, each unsat; `verify "
            f"check {claim.id} --proof-dir DIR` writes those as SMT-LIB 2 files, which z3 and cvc5 decide again)"
        )
        stats = {"every_n": True, "max_n": out.max_n, "queries": every.queries, "unsat": every.queries}
        stats |= {"solver": "z3", "paths": every.paths[0], "bounded_queries": out.queries}
        method = "symbolic execution over an abstract observation and z3, per-cycle invariant"
        return CheckResult(claim.id, variant, Verdict.PROVED, method, evidence, cmd, None, stats, reading)
    if every is not None:
        why = f"; not for every N: {every.detail}"
    seen = ", ".join(f"{k} point{'s' * (k > 1)}: {v} paths" for k, v in out.paths.items())
    evidence = (
        f"for every N <= {out.max_n}, under every scheduler, view rule, stop, frame and ASYNC interleaving "
        f"(pending moves included). The invariant: every cycle of a robot below its topmost observed line "
        f"moves from its start s along the segment to its destination d, by at least min(delta, |d - s|) "
        f"(or all of it), and {out.detail}; the frames (translation, positive scale, mirrored x) keep it. "
        f"Decided for every observation of 1 to {out.max_n - 2} points with one above the robot (K <= N - 2 "
        f"under every reading): symbolic execution of the robogram with z3 ruling out impossible branch "
        f"outcomes ({seen}, each path cross-checked against the robogram on exact inputs), then one z3 "
        f"query per path and destination, {out.queries} in all, each unsat (z3; `verify check {claim.id} "
        "--proof-dir DIR` writes them as SMT-LIB 2 files, which z3 and cvc5 decide again)" + why
    )
    stats = {"max_n": out.max_n, "queries": out.queries, "unsat": out.queries, "solver": "z3", "paths": out.paths}
    method = "symbolic execution and z3, per-cycle invariant"
    return CheckResult(claim.id, variant, Verdict.PROVED_FOR_N, method, evidence, cmd, None, stats, reading)


def ranking_proof(
    claim: Claim, variant: str | None, model: Model, cmd: str, reading: str = "stated"
) -> CheckResult | None:
    """Lemma 1's gathering of collinear robots by the ranking argument of
    verify/proofs/ranking.py, or None when it does not apply or a step is not decided
    (the searches then look for an execution that does not gather)."""
    if claim.id not in RANKED:
        return None
    out = prove_ranking(claim.algorithm or "", variant, model)
    if out.status != "proved":
        return None
    seen = ", ".join(f"{k} point{'s' * (k != 1)}: {v} path{'s' * (v != 1)}" for k, v in out.paths.items())
    c = out.constant
    views = (
        "the stated view rule's views (distance-based views are among them)"
        if model.view_rule == "distance"
        else (f"every view of the {model.view_rule!r} rule")
    )
    moves = "rigid moves" if model.rigid else "every stop after delta, for every delta > 0"
    evidence = (
        f"a ranking argument, each step decided (docs/proofs.md): (1) frames: on a line, in any frame, every "
        f"branch of the robogram depends on the observed points alone and every destination lies on the line "
        f"(symbolic execution; {seen}, each cross-checked against the robogram on exact inputs), so a round is "
        f"a map of the line; (2) every destination lies between the outermost robots; (3) a round from span "
        f"G > 0 ends with span at most G - min(delta, {c} G); (4) a rigid round from m >= 2 distinct positions "
        f"ends on fewer; (5) gathered robots stay. Steps 2-5 by z3, one query for each of the {out.partitions} "
        f"ways {model.n} robots stand on a line (up to mirror image) and each step, over {views}, {moves}: "
        f"{out.queries} queries, each unsat. So an execution from span G0 gathers within "
        f"{out.rounds} rounds and stays gathered (`verify check {claim.id} --proof-dir DIR` writes the "
        "queries as SMT-LIB 2 files, which z3 and cvc5 decide again)"
    )
    stats = {
        "queries": out.queries,
        "unsat": out.queries,
        "solver": "z3",
        "cases": out.partitions,
        "paths": out.paths,
        "constant": str(c),
    }
    method = "ranking argument: symbolic execution and z3"
    return CheckResult(claim.id, variant, Verdict.PROVED, method, evidence, cmd, None, stats, reading)


def strict_span_proof(
    claim: Claim,
    variant: str | None,
    model: Model,
    cmd: str,
    reading: str = "stated",
    folder: Path | None = None,
    save: bool = True,
) -> CheckResult | None:
    """Lemma 5's strict reading by the argument of verify/proofs/strict_span.py. When z3
    finds two robots at distance G that both stay, the round it describes is replayed and
    (with ``folder``) saved as the refutation; None when the argument does not apply or a
    query is not decided (the searches then look for a round)."""
    if claim.id not in STRICT:
        return None
    out = prove_strict(claim.algorithm or "", variant, model)
    if out.status == "fails" and out.found is not None and folder is not None:
        trace = dataclasses.replace(out.found, claim=claim.id, expect={"gathered": False})
        found = {"queries": out.queries}
        method = "symbolic execution and z3: a model of two robots at distance G that both stay, replayed"
        return confirm(claim, variant, trace, folder, save, method, found, cmd)
    if out.status != "proved":
        return None
    views = (
        "the stated view rule's views (distance-based views are among them)"
        if model.view_rule == "distance"
        else (f"every view of the {model.view_rule!r} rule")
    )
    evidence = (
        f"every FSYNC round that starts ungathered ends with a smaller span, for every frame, delta and stop "
        f"(docs/proofs.md): (1) on each of the robogram's {out.paths} paths (symbolic execution, every branch "
        "outcome, each path cross-checked on exact inputs) every destination is a fixed convex combination of "
        "the robot's own point and the points it sees, and none is a point it sees; (2) so every new position "
        "lies in the old hull, a pair at distance G is a pair of the hull's vertices, and a robot ends on a "
        f"vertex only by staying: a path whose destination is its own point ({out.staying} such paths); (3) the "
        "conditions of those paths do not change under rotation, scaling and mirroring; (4) no two robots at "
        f"distance G both stay: for each way the robots share points ({out.cases}), each pair of points, "
        f"{views} of each of the two robots, each order in which it lists them and each staying path, one "
        f"query with the pair at (0, 0) and (1, 0) and no two robots farther apart: {out.queries} cases, up to "
        "renaming the robots, each unsat for z3 and for cvc5 (deterministic resource limits; "
        f"`verify check {claim.id} --proof-dir DIR` writes them as SMT-LIB 2 files)"
    )
    stats: dict[str, object] = {
        "queries": out.queries,
        "unsat": out.queries,
        "solver": "z3 and cvc5",
        "paths": out.paths,
    }
    method = "symbolic execution, z3 and cvc5: no two robots at distance G stay"
    return CheckResult(claim.id, variant, Verdict.PROVED, method, evidence, cmd, None, stats, reading)
