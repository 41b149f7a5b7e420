"""``verify search``: one fresh search by one method, within its ``--budget``.

Committed findings are not consulted; a finding is replayed exactly, then saved. A search
its wall-clock budget stopped says so in its verdict (verify/verdicts/clock.py), and one it
stopped before any execution gives none.
"""

from __future__ import annotations

import dataclasses
from collections.abc import Sequence
from fractions import Fraction
from pathlib import Path

from algorithms.field import QSqrt3, format_number
from verify.claims.breaks import EVENTUAL
from verify.claims.properties import PROPERTIES
from verify.claims.readings import MODEL_VARIANTS, require_reading
from verify.claims.registry import Claim, claims_named
from verify.claims.verdict import CheckResult, Verdict
from verify.errors import UsageError
from verify.model.model import Model
from verify.project import counterexamples_dir
from verify.proofs.synthesis import SYNTHESIZERS
from verify.searches.random_search import EVENTS, ROUNDS, RUNS
from verify.verdicts.bounded import hypothesis_verdict, random_verdict, synthesis_verdict
from verify.verdicts.bounds import Bounds
from verify.verdicts.check import STATED, check_variant, model_flags, user_scope
from verify.verdicts.clock import Clock, mark
from verify.verdicts.evidence import unrefuted
from verify.verdicts.exhaustive import EXPLORE_DEPTH, explore_verdict
from verify.verdicts.lasso import LassoPlan, lasso_verdict
from verify.verdicts.plans import search_plan, stop_fractions
from verify.verdicts.proved import CONVEXITY_PROOFS, convexity_proof

__all__ = ["METHODS", "applicable", "applicable_to_yours", "search", "search_claim", "search_yours"]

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
    out = _one_search_yours(claim, method, algorithm, model, budget, seed, folder, max_depth, stops, runs, plan)
    return mark(out, _limit(budget))


def _limit(budget: float) -> str:
    """The clock of ``verify search``, in words."""
    return f"--budget {budget:g} s"


def _one_search_yours(
    claim: Claim,
    method: str,
    algorithm: str,
    model: Model,
    budget: float,
    seed: int,
    folder: Path,
    max_depth: int,
    stops: tuple[QSqrt3, ...],
    runs: tuple[int, int, int],
    plan: LassoPlan | None,
) -> CheckResult:
    cmd = f"verify search {claim.id} --method {method} --algorithm {algorithm} {model_flags(model)} --seed {seed}"
    if method == "lasso":
        plan = plan or search_plan(budget)
        return lasso_verdict(claim, None, folder, True, f"{cmd} {plan.flags()}", user=(algorithm, model), plan=plan)
    if method == "smt":
        proof = convexity_proof(claim, None, model, cmd, algorithm) if claim.id in CONVEXITY_PROOFS else None
        if proof is not None:
            return unrefuted(claim, proof, folder, algorithm, user_scope(claim, model))
        if claim.id in SYNTHESIZERS:
            return synthesis_verdict(claim, None, budget, folder, True, cmd, STATED, (algorithm, model))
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
            r = check_variant(claim, v, Clock.start(budget), seed, folder, save)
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
        out.append(mark(dataclasses.replace(r, model=reading), _limit(budget)))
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
