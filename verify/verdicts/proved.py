"""Verdicts from the decision procedures: z3 case splits, exhaustive enumeration, symbolic execution."""

from __future__ import annotations

import dataclasses
from pathlib import Path

from algorithms.field import exact
from algorithms.registry import get_algorithm
from verify.claims.registry import Claim
from verify.claims.verdict import CheckResult, Verdict
from verify.model.model import Model
from verify.proofs.bounded_n import PER_CYCLE, prove_per_cycle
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
    return confirm(claim, variant, trace, folder, save, "exhaustive enumeration, replayed", stats, cmd)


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


def smt_check(claim: Claim, variant: str | None, budget: float, cmd: str) -> CheckResult:
    """Lemma 2 or Lemma 4 (scalene) by z3 and cvc5 on a complete case split (verify/proofs/smt.py)."""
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
            "z3 and cvc5, complete case split",
            f"every {split} that would break the claim is unsat over the six squared distances taken as "
            f"free positive reals (a relaxation of every configuration of 4 points with no two equal sides "
            f"in a triangle, degenerate triangles included): {out.queries} queries, each unsat ({out.detail}; "
            f"`verify check {claim.id} --proof-dir DIR` writes them as SMT-LIB 2 files)",
            cmd,
            None,
            stats,
        )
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
    """Lemma 7's claims for every N up to N_BOUND (verify/proofs/bounded_n.py). When a
    destination breaks the property, the cycle z3 found is replayed and (with ``folder``)
    saved as the refutation; None when the proof does not apply or z3 gives up (the
    searches then look for an execution)."""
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
        "--proof-dir DIR` writes them as SMT-LIB 2 files, which z3 and cvc5 decide again)"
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
