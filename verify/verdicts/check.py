"""Checking a claim: the method it names, an honest verdict, and the evidence for it.

``check_claim`` is what ``verify check`` and ``verify all`` run (committed findings first,
then the proofs and bounded searches the claim admits); ``search_claim`` is one fresh search
by one method (``verify search``).
"""

from __future__ import annotations

import dataclasses
from collections.abc import Sequence
from fractions import Fraction
from pathlib import Path

from algorithms.field import QSqrt3, format_number
from algorithms.registry import get_algorithm
from verify.claims.breaks import EVENTUAL
from verify.claims.properties import PROPERTIES
from verify.claims.readings import MODEL_VARIANTS, require_reading
from verify.claims.registry import Claim, claims_named
from verify.claims.verdict import CheckResult, Verdict, combined
from verify.errors import UsageError
from verify.model.model import Model
from verify.model.user_robograms import require_contract
from verify.project import counterexamples_dir
from verify.proofs.convexity import convex_certificate
from verify.proofs.symbolic import NotSymbolic
from verify.proofs.synthesis import SYNTHESIZERS
from verify.searches.random_search import EVENTS, ROUNDS, RUNS, within_delta
from verify.verdicts.bounded import (
    DEFAULT_BUDGET,
    GUARD,
    QUICK,
    SYNTHESIS_GUARD,
    hypothesis_verdict,
    random_verdict,
    synthesis_verdict,
    work_bound,
)
from verify.verdicts.bounds import DEFAULT_BOUNDS, Bounds
from verify.verdicts.evidence import Scope, committed, no_contradiction, unrefuted
from verify.verdicts.exhaustive import EXPLORE_DEPTH, explore_both, explore_verdict
from verify.verdicts.lasso import LassoPlan, lasso_verdict
from verify.verdicts.plans import search_plan, stop_fractions
from verify.verdicts.proved import (
    CONVEXITY_PROOFS,
    collinear_check,
    convexity_proof,
    default_model,
    per_cycle_proof,
    ranking_proof,
    smt_check,
    strict_span_proof,
)
from verify.verdicts.simulation_claims import check_simulation_claim


def check_claim(
    claim: Claim,
    budget: float = DEFAULT_BUDGET,
    seed: int = 0,
    folder: Path | None = None,
    save: bool = True,
    algorithm: str | None = None,
    model: Model | None = None,
    bounds: Bounds = DEFAULT_BOUNDS,
) -> list[CheckResult]:
    """Check ``claim`` under each variant it names (once if it names none).

    ``folder``: where findings are read and saved (default: the project's counterexamples/).

    ``algorithm`` and ``model``: a user's robogram, checked against a generic claim (or a
    claim of yours) under that model: its convexity proof when one applies, else random
    search, then (under rounds, or ASYNC played as SSYNC rounds) the exhaustive search
    modulo similarity, then Hypothesis, each within ``bounds``.
    """
    folder = folder if folder is not None else counterexamples_dir()
    if claim.algorithm == "*":
        if algorithm is None or model is None:
            raise UsageError(f"{claim.id} is checked for your own robogram: pass --algorithm module:function")
        require_contract(algorithm, model)  # order and state: refused before any verdict
        flags = f"{_model_flags(model)} {bounds.flags()}".rstrip()
        cmd = f"verify check {claim.id} --algorithm {algorithm} {flags} --seed {seed}"
        proof = convexity_proof(claim, None, model, cmd, algorithm) if claim.id in CONVEXITY_PROOFS else None
        if proof is not None:
            return [unrefuted(claim, proof, folder, algorithm, user_scope(claim, model))]
        note = no_proof_note(claim, algorithm, model)
        searched = _search_yours(claim, budget, seed, folder, save, algorithm, model, bounds, cmd)
        return [with_note(r, note) for r in searched]
    results = [
        _stated(claim, v, _check_variant(claim, v, budget, seed, folder, save), folder)
        for v in (claim.variants or (None,))
    ]
    no_contradiction(claim, results, folder)  # a file this run saved for one variant may break another
    return cite_strongest(claim, results, folder) if save else results


def _stated(claim: Claim, variant: str | None, result: CheckResult, folder: Path) -> CheckResult:
    """The stated model's cell: a finding saved under another reading (the exhaustive search's
    rigid moves, which the stated model allows too) is cited as the stated cell cites files,
    replayed under the stated model; ``result`` itself when that does not replay."""
    if result.model == "stated" or result.verdict is not Verdict.REFUTED:
        return result
    best = committed(claim, variant, folder, "stated")
    return dataclasses.replace(best, found_by=result.found_by or result.method) if best is not None else result


def user_scope(claim: Claim, model: Model) -> Scope:
    """What a convexity proof for a robogram of yours covers: executions of at most
    ``model.n`` robots (it follows every observation of up to n - 1 points), under the
    schedulers the claim follows from convexity for."""
    return Scope(model.n, CONVEXITY_PROOFS[claim.id])


def no_proof_note(claim: Claim, algorithm: str, model: Model) -> str | None:
    """Why no convexity proof applies to a robogram of yours when symbolic execution refused
    it (the operation it cannot follow), or None (a destination that is no convex
    combination leaves the verdict to the searches' finding)."""
    if claim.id not in CONVEXITY_PROOFS or model.scheduler not in CONVEXITY_PROOFS[claim.id]:
        return None
    try:
        convex_certificate(get_algorithm(algorithm), None, model.n - 1)
    except NotSymbolic as e:
        return f"no convexity proof: symbolic execution refused the robogram ({e})"
    return None


def with_note(result: CheckResult, note: str | None) -> CheckResult:
    return result if note is None else dataclasses.replace(result, evidence=f"{result.evidence}; {note}")


def _search_yours(
    claim: Claim,
    budget: float,
    seed: int,
    folder: Path,
    save: bool,
    algorithm: str,
    model: Model,
    bounds: Bounds,
    cmd: str,
) -> list[CheckResult]:
    """The searches of ``verify check --algorithm`` when no proof applies."""
    runs = (bounds.runs, bounds.rounds, bounds.events)
    first = random_verdict(claim, algorithm, None, work_bound(budget), seed, folder, save, model, cmd, None, runs)
    if first.verdict is not Verdict.NOT_REFUTED or budget <= QUICK:
        return [first]
    user = (algorithm, model)
    results = [first, explore_both(claim, None, budget, seed, folder, save, cmd, user=user, bounds=bounds)]
    if results[-1].verdict is Verdict.NOT_REFUTED:
        guard = max(budget, GUARD)
        results.append(hypothesis_verdict(claim, None, guard, seed, folder, save, cmd, user=user))
    if results[-1].verdict is Verdict.NOT_REFUTED and claim.id in SYNTHESIZERS and model.scheduler != "async":
        guard = max(budget, SYNTHESIS_GUARD)
        results.append(synthesis_verdict(claim, None, guard, folder, save, cmd, _STATED, user))
    if results[-1].verdict is Verdict.NOT_REFUTED and claim.id in EVENTUAL:
        results.append(lasso_verdict(claim, None, folder, save, cmd, user=user))
    return [combined(results)]


def cite_strongest(claim: Claim, results: list[CheckResult], folder: Path) -> list[CheckResult]:
    """Each searched cell of ``claim`` (a variant under the reading of its result) cites
    the strongest file of ``folder``, as a later run would (committed files come first
    there): a file this run saved for one cell may break another too, and more strongly
    (the lasso of an intended reading breaks the literal text as well, and needs no
    degenerate coincidence)."""
    if claim.method != "search" or not any(r.found_by for r in results):
        return results  # nothing was saved in this run, or the claim is decided without files
    out = []
    for r in results:
        if r.verdict in (Verdict.PROVED, Verdict.PROVED_FOR_N):
            out.append(r)
            continue
        best = committed(claim, r.variant, folder, r.model)
        if best is None or best.counterexample == r.counterexample:
            out.append(r)
        else:
            out.append(dataclasses.replace(best, model=r.model, found_by=r.found_by or "a search of this run"))
    return out


def _model_flags(m: Model) -> str:
    motion = "--rigid" if m.rigid or m.delta is None else f"--delta {format_number(m.delta)}"
    return f"--scheduler {m.scheduler} --n {m.n} --k {m.k[0]} {m.k[1]} --agreement {m.agreement} {motion}"


def _check_variant(
    claim: Claim, variant: str | None, budget: float, seed: int, folder: Path, save: bool
) -> CheckResult:
    cmd = f"verify check {claim.id}"
    if claim.method.startswith("smt:"):
        return smt_check(claim, variant, budget, cmd, folder, save)
    if claim.method == "exhaustive:collinear":
        return collinear_check(claim, variant, default_model(), folder, save, cmd)
    if claim.method == "simulation":
        return check_simulation_claim(claim, variant, cmd)
    # Both the committed files and the proof: a proof a file refutes is a contradiction (an
    # internal error), never a verdict; with a file, the proof's own finding is not saved.
    known = committed(claim, variant, folder)
    proof = convexity_proof(claim, variant, default_model(), cmd) if claim.id in CONVEXITY_PROOFS else None
    keep = save and known is None
    if proof is None:
        proof = per_cycle_proof(claim, variant, cmd, folder=folder, save=keep)
    if proof is None:
        proof = ranking_proof(claim, variant, default_model(), cmd)
    if proof is None:
        proof = strict_span_proof(claim, variant, default_model(), cmd, folder=folder, save=keep)
    if proof is not None:
        proof = unrefuted(claim, proof, folder)
    if known is not None:
        return known  # the file (a proof for N <= B leaves a larger N open)
    if proof is not None:
        return proof
    cmd += f" --seed {seed}"
    if claim.algorithm == "gather42" and (claim.id in EVENTUAL or within_delta(claim.id)):
        first = explore_both(claim, variant, budget, seed, folder, save, cmd)
    else:
        first = random_verdict(claim, claim.algorithm or "", variant, work_bound(budget), seed, folder, save, None, cmd)
    if first.verdict is not Verdict.NOT_REFUTED or budget <= QUICK:  # a tiny budget: a quick look only
        return first
    results = [first]
    # the other bounded methods, each with its own work bound (the time is only a guard)
    results.append(hypothesis_verdict(claim, variant, max(budget, GUARD), seed, folder, save, cmd))
    if claim.id in SYNTHESIZERS and results[-1].verdict is Verdict.NOT_REFUTED:
        stated = ("fsync", "others", False)
        results.append(synthesis_verdict(claim, variant, max(budget, SYNTHESIS_GUARD), folder, save, cmd, stated))
    if claim.id in EVENTUAL and results[-1].verdict is Verdict.NOT_REFUTED:
        results.append(lasso_verdict(claim, variant, folder, save, cmd))
    return combined(results)


_STATED = ("fsync", "others", False)  # the view rule and rigidity of the stated model

#: The methods of ``verify search`` and the claims each applies to.
METHODS = ("random", "hypothesis", "exhaustive", "smt", "lasso")


def applicable(claim: Claim, method: str) -> bool:
    if method == "smt":
        return claim.method.startswith("smt:") or claim.id in SYNTHESIZERS
    if method == "lasso":
        return claim.id in EVENTUAL and claim.algorithm not in (None, "*")
    if method == "exhaustive":
        return claim.algorithm in ("gather42", "golines") and claim.id in PROPERTIES
    return claim.method == "search" and claim.algorithm not in (None, "*")  # random, hypothesis


def applicable_to_yours(claim: Claim, method: str) -> bool:
    """Whether ``method`` searches ``claim`` for a robogram of yours (the generic claims)."""
    if claim.algorithm != "*":
        return False
    if method == "smt":
        return claim.id in CONVEXITY_PROOFS or claim.id in SYNTHESIZERS
    if method == "lasso":
        return claim.id in EVENTUAL
    return method in ("random", "exhaustive", "hypothesis")


def search_yours(
    claim: Claim,
    method: str,
    algorithm: str,
    model: Model,
    budget: float,
    seed: int,
    folder: Path,
    max_depth: int = EXPLORE_DEPTH,
    stops: tuple[QSqrt3, ...] = (),
    runs: tuple[int, int, int] = (RUNS, ROUNDS, EVENTS),
    plan: LassoPlan | None = None,
) -> CheckResult:
    """A fresh search by one method for a robogram of yours (its id) under ``model``;
    ``runs``: the random search's executions, and their rounds (or ASYNC events) each;
    ``plan``: the lasso synthesis's rounds, frames, stops and budget."""
    cmd = f"verify search {claim.id} --method {method} --algorithm {algorithm} {_model_flags(model)} --seed {seed}"
    if method == "lasso":
        plan = plan or search_plan(budget)
        return lasso_verdict(claim, None, folder, True, f"{cmd} {plan.flags()}", user=(algorithm, model), plan=plan)
    if method == "smt":
        proof = convexity_proof(claim, None, model, cmd, algorithm) if claim.id in CONVEXITY_PROOFS else None
        if proof is not None:
            return unrefuted(claim, proof, folder, algorithm, user_scope(claim, model))
        if claim.id in SYNTHESIZERS:
            return synthesis_verdict(claim, None, budget, folder, True, cmd, _STATED, (algorithm, model))
        return CheckResult(
            claim.id, None, Verdict.UNKNOWN, "symbolic execution, convexity", "no convexity proof applies", cmd
        )
    if method == "exhaustive":
        cmd += f" --max-depth {max_depth}" + (f" --stops {','.join(map(format_number, stops))}" * bool(stops))
        return explore_verdict(
            claim, None, budget, seed, folder, True, cmd, max_depth, stops=stops, user=(algorithm, model)
        )
    if method == "hypothesis":
        return hypothesis_verdict(claim, None, budget, seed, folder, True, cmd, user=(algorithm, model))
    bounds = Bounds(*runs).flags()
    cmd += f" {bounds}" * bool(bounds)
    return random_verdict(claim, algorithm, None, budget, seed, folder, True, model, cmd, None, runs)


def search_claim(
    claim: Claim,
    method: str,
    budget: float,
    seed: int,
    folder: Path | None = None,
    max_depth: int = EXPLORE_DEPTH,
    save: bool = True,
    reading: str = "stated",
    stops: tuple[QSqrt3, ...] = (),
    plan: LassoPlan | None = None,
    variants: Sequence[str] | None = None,
) -> list[CheckResult]:
    """A fresh search by one method (committed findings are not consulted), under the
    paper's model or another ``reading`` of it (docs/model.md); ``plan``: the lasso
    synthesis's rounds, frames, stops and budget; ``variants``: only these variants of the
    algorithm's text (default: every one the claim names)."""
    folder = folder if folder is not None else counterexamples_dir()
    out = []
    sched_rule = MODEL_VARIANTS.get(claim.algorithm or "", {}).get(reading) if reading != "stated" else None
    for v in claim.variants or (None,):
        if variants is not None and v not in variants:
            continue
        cmd = f"verify search {claim.id} --method {method} --seed {seed}" + (
            f" --model {reading}" if reading != "stated" else ""
        )
        if variants is not None and v is not None:
            cmd += f" --variant {v}"
        if method == "lasso":
            lasso_plan = plan or search_plan(budget)
            r = lasso_verdict(claim, v, folder, save, f"{cmd} {lasso_plan.flags()}", reading, plan=lasso_plan)
        elif method == "smt" and claim.id in SYNTHESIZERS:
            r = synthesis_verdict(claim, v, budget, folder, save, cmd, sched_rule or ("fsync", "others", False))
        elif method == "smt" and reading != "stated":
            r = CheckResult(
                claim.id,
                v,
                Verdict.UNKNOWN,
                "z3 and cvc5, complete case split",
                "the case split is a proof under the paper's stated model only; the verdict under this reading "
                f"is `verify check {claim.id} --model {reading}`",
                cmd,
            )
        elif method == "smt":
            r = _check_variant(claim, v, budget, seed, folder, save)
        elif method == "hypothesis":
            r = hypothesis_verdict(claim, v, budget, seed, folder, save, cmd, sched_rule)
        elif method == "exhaustive":
            r = explore_verdict(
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
            r = random_verdict(claim, claim.algorithm or "", v, budget, seed, folder, save, None, cmd, sched_rule)
        out.append(dataclasses.replace(r, model=reading))
    return out


def search(
    claim: str | Claim,
    method: str = "random",
    budget: float = 10.0,
    seed: int = 0,
    reading: str = "stated",
    max_depth: int = EXPLORE_DEPTH,
    stops: Sequence[str | int | Fraction | QSqrt3] = (),
    folder: Path | None = None,
    save: bool = True,
) -> list[CheckResult]:
    """A fresh search for executions that break a claim, as ``verify search`` runs it.

    ``method``: ``random``, ``hypothesis``, ``exhaustive`` (every adversary choice of each
    round, modulo similarity, to ``max_depth`` rounds; with ``stops``, fractions such as
    ``"1/2"`` where a non-rigid move may also stop), ``smt`` or ``lasso`` (a never-gathering
    lasso of at most 2 rounds solved for, eventual claims only). Committed findings are not consulted; a
    finding is replayed exactly, then saved under ``folder`` (default: the project's
    ``counterexamples/``) unless ``save`` is false. ``budget``: seconds at most.

    >>> [r] = search("lemma-3", method="exhaustive", max_depth=1, save=False)
    >>> r.verdict.value, r.method
    ('refuted', 'exhaustive search, counterexample replayed')
    """
    if method not in METHODS:
        raise UsageError(f"unknown method {method!r}; methods: {', '.join(METHODS)}")
    fractions = stop_fractions(stops)
    out = []
    for c in claims_named(claim):
        require_reading(c, reading)
        if not applicable(c, method):
            raise UsageError(f"no {method} search applies to {c.id} ({c.method})")
        out.extend(search_claim(c, method, budget, seed, folder, max_depth, save, reading, fractions))
    return out
