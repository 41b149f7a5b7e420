"""Each claim's verdict under each reading of the model (docs/model.md).

For a reading other than the paper's own model, a claim is refuted by the strongest
committed file that breaks it when replayed under this reading (a file of this reading, or
of another one whose adversary choices are also legal here: verify/verdicts/strongest.py);
otherwise it is searched again under this reading. Statements about point sets do not depend on the model.
"""

from __future__ import annotations

import dataclasses
from collections.abc import Callable, Sequence
from pathlib import Path

from algorithms.errors import NumberFormatError
from algorithms.field import exact, parse_number
from verify.claims.breaks import EVENTUAL
from verify.claims.properties import PROPERTIES
from verify.claims.readings import MODEL_VARIANTS, reading_model, require_reading
from verify.claims.registry import GENERIC_CLAIMS, Claim, claims_named
from verify.claims.verdict import CheckResult, Verdict
from verify.errors import ModelError, UsageError
from verify.model.model import Model
from verify.model.user_robograms import register_robogram
from verify.project import counterexamples_dir
from verify.verdicts.bounded import random_verdict
from verify.verdicts.check import Step, check_claim, check_plan, in_order
from verify.verdicts.clock import Clock, as_clock, cut_result, not_started, run_within
from verify.verdicts.evidence import committed
from verify.verdicts.exhaustive import explore_both
from verify.verdicts.lasso import lasso_verdict
from verify.verdicts.proved import (
    CONVEXITY_PROOFS,
    collinear_check,
    convexity_proof,
    per_cycle_proof,
    ranking_proof,
    strict_span_proof,
)

__all__ = ["check", "check_under"]


#: (claim method, reading) where a proof under the stated model covers the reading, and why.
CARRIED_OVER = {
    # Four distinct points: no robot shares the observer's point.
    ("smt:lemma-4/scalene", "own-point"): "with four distinct points no robot stands on the observer's point, so "
    "the views are those of the stated model",
    # A statement about the destinations computed in one round: how far moves go does not enter.
    ("smt:lemma-4/scalene", "rigid"): "the statement is about computed destinations, not moves",
    # Every distance-based view is a legal (4,2) view, so a proof over all (4,2) views covers
    # this reading. (An enumeration at generic positions alone would not: which positions are
    # nearest depends on the distances, not only on the order type.)
    ("smt:lemma-4/scalene", "distance"): "distance-based views are (4,2) views, so this covers them",
    ("exhaustive:collinear", "distance"): "distance-based views are (4,2) views, so this covers them",
}


class _Cut(Exception):
    """The clock ran out during a proof step of :func:`check_under`."""


def check_under(
    claim: Claim,
    variant: str | None,
    reading: str,
    budget: Clock | float | None = None,
    seed: int = 0,
    folder: Path | None = None,
) -> CheckResult:
    """The verdict on ``claim`` (under algorithm variant ``variant``) for one reading;
    ``budget``: as :func:`verify.verdicts.check.check_claim` takes it (None: every search to
    its work bound; a :class:`Clock`: the cap of the claim's whole check)."""
    clock = as_clock(budget)
    folder = folder if folder is not None else counterexamples_dir()
    if reading == "stated":
        [r] = [x for x in check_claim(claim, clock, seed, folder) if x.variant == variant]
        return r
    cmd = f"verify check {claim.id} --model {reading}"
    if claim.method == "smt:lemma-2" or claim.method == "simulation":
        r = [x for x in check_claim(claim, clock, seed, folder) if x.variant == variant][0]
        note = " (a statement about point sets: the same under every reading)" if claim.id == "lemma-2" else ""
        return dataclasses.replace(r, evidence=r.evidence + note, model=reading)
    why = CARRIED_OVER.get((claim.method, reading))
    if why is not None:
        [r] = check_claim(claim, clock, seed, folder)
        if r.verdict is Verdict.PROVED:
            return dataclasses.replace(r, model=reading, evidence=r.evidence + "; " + why)
    target = MODEL_VARIANTS[claim.algorithm or ""][reading]
    scheduler, rule, _ = target

    if clock.out():
        return not_started(claim.id, variant, cmd, clock, reading)

    def within(fn: Callable[..., CheckResult | None], *args: object) -> CheckResult | None:
        done, r = run_within(clock, fn, claim, variant, *args)
        if not done:
            raise _Cut
        return r

    try:
        if claim.id in CONVEXITY_PROOFS:
            model = reading_model(Model(scheduler, 4, (2, 2), False, exact(1) / 10, "none", rule), target)
            proof = within(convexity_proof, model, cmd)
            if proof is not None:
                return dataclasses.replace(proof, model=reading)
        found = committed(claim, variant, folder, reading)
        if found is not None:
            return dataclasses.replace(found, model=reading)
        bounded = within(per_cycle_proof, cmd, reading)  # it covers every reading of the model
        if bounded is not None:
            return bounded
        if scheduler == "fsync":
            model = reading_model(Model(scheduler, 4, (2, 2), False, exact(1) / 10, "none", rule), target)
            ranked = within(ranking_proof, model, cmd, reading)
            if ranked is not None:
                return ranked
            strict = within(strict_span_proof, model, cmd, reading)
            if strict is not None:
                return strict
        if claim.method == "exhaustive:collinear":
            model = reading_model(Model(scheduler, 4, (2, 2), False, exact(1) / 10, "none", rule), target)
            checked = within(collinear_check, model, folder, True, cmd)
            assert checked is not None
            return dataclasses.replace(checked, model=reading)
    except _Cut:  # the clock ran out during a proof: no verdict
        return cut_result(claim.id, variant, "the proof", cmd, clock.why(), reading, before="it finished")
    steps: list[Step] = []
    if claim.id in EVENTUAL:  # the exhaustive search, then a lasso solved for
        steps = [
            ("exhaustive search", lambda: explore_both(claim, variant, clock.left(), seed, folder, True, cmd, target)),
            (
                "lasso synthesis",
                lambda: lasso_verdict(claim, variant, folder, True, cmd, reading, plan=check_plan(clock)),
            ),
        ]
    elif claim.id in PROPERTIES:
        alg = claim.algorithm or ""
        steps = [
            (
                "random search",
                lambda: random_verdict(claim, alg, variant, clock.left(), seed, folder, True, None, cmd, target),
            )
        ]
    if steps:
        return dataclasses.replace(in_order(steps, clock, claim.id, variant, cmd), model=reading)
    return CheckResult(
        claim.id, variant, Verdict.UNKNOWN, "none", "no checker for this reading yet", cmd, model=reading
    )


def only_generic(claims: Sequence[Claim], context: str) -> None:
    """UsageError unless every claim is a generic one (the claims a user's robogram is checked against)."""
    if any(c.algorithm != "*" for c in claims):
        names = ", ".join(c.id for c in GENERIC_CLAIMS)
        raise UsageError(f"{context} only the generic claims apply: {names}")


def user_model(
    scheduler: str = "fsync",
    n: int = 4,
    k: tuple[int, int] | None = None,
    agreement: str = "none",
    rigid: bool = False,
    delta: str = "1/10",
) -> Model:
    """The model a user's robogram is checked under (default: non-rigid moves, delta = 1/10;
    K = 2 when there are at least 3 robots, else 1). Out-of-range values name their flag."""
    if n < 2:
        raise UsageError(f"--n: gathering needs at least 2 robots, got {n}")
    top = n - 1
    k = k if k is not None else ((2, 2) if n >= 3 else (1, 1))
    if not 1 <= k[0] <= k[1] <= top:
        raise UsageError(f"--k KMIN KMAX: 1 <= KMIN <= KMAX <= {top} (the other robots) for --n {n}, got {k[0]} {k[1]}")
    try:
        d = parse_number(delta)
    except NumberFormatError as e:
        raise UsageError(f"--delta: {e}") from None
    try:
        return Model(scheduler, n, k, rigid, None if rigid else d, agreement)
    except ModelError as e:
        raise UsageError(str(e)) from None


def check(
    claim: str | Claim,
    reading: str = "stated",
    budget: float | None = None,
    seed: int = 0,
    folder: Path | None = None,
    algorithm: Callable[..., object] | str | None = None,
    model: Model | None = None,
) -> list[CheckResult]:
    """The verdict on a claim, as ``verify check`` gives it: one result per variant of its
    algorithm (and per claim, for a name that stands for several).

    Committed findings under ``folder`` (default: the project's ``counterexamples/``) are
    replayed first; then the claim's proof or bounded searches run, and a new finding is
    replayed, saved there and cited. ``reading``: a reading of the model other than the
    paper's (``readings(claim)`` lists them; docs/model.md). ``algorithm`` and ``model``:
    your robogram and its model, for the generic claims (``generic/gathers``,
    ``generic/span``, ``generic/hull``); their findings go to ``findings/`` unless ``folder``.
    ``budget``: None, every search to its work bound (the same verdicts on any machine); or
    seconds of wall clock for each claim's check, whose cut-offs the verdicts say.

    >>> [r] = check("lemma-2")
    >>> r.verdict, r.method
    (<Verdict.PROVED: 'proved'>, 'z3 and cvc5, complete case split')
    >>> [r] = check("lemma-3")
    >>> r.verdict.value, r.command
    ('refuted', 'verify replay counterexamples/lemma-3-2f2d9abfb36e.json --model stated')
    """
    targets = claims_named(claim)
    if algorithm is None and model is not None:
        raise UsageError("model= is the model of a robogram of yours: pass algorithm= too")
    if algorithm is not None and reading != "stated":
        raise UsageError("a robogram of yours is checked under the model you give (model=), not a reading")
    if algorithm is not None:
        algorithm_id = register_robogram(algorithm)
        only_generic(targets, "for a robogram of yours")
        chosen = model or user_model()
        where = folder if folder is not None else Path("findings")
        return [r for c in targets for r in check_claim(c, budget, seed, where, algorithm=algorithm_id, model=chosen)]
    out = []
    for c in targets:
        require_reading(c, reading)
        if reading == "stated":
            out.extend(check_claim(c, budget, seed, folder))
        else:
            clock = Clock.start(budget)  # one cap for the claim, all its variants together
            out.extend(check_under(c, v, reading, clock, seed, folder) for v in (c.variants or (None,)))
    return out
