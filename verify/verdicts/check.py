"""Checking a claim: the method it names, an honest verdict, and the evidence for it.

``check_claim`` is what ``verify check`` and ``verify all`` run (committed findings first,
then the proofs and bounded searches the claim admits, each to its work bound, within the
claim's wall-clock cap when ``--budget`` sets one: verify/verdicts/clock.py); one fresh search
by one method (``verify search``) is verify/verdicts/search.py.
"""

from __future__ import annotations

import dataclasses
from collections.abc import Callable, Sequence
from pathlib import Path

from algorithms.field import format_number
from algorithms.registry import get_algorithm
from verify.claims.breaks import EVENTUAL
from verify.claims.registry import Claim
from verify.claims.verdict import CheckResult, Verdict, combined
from verify.errors import UsageError
from verify.model.model import Model
from verify.model.user_robograms import require_contract
from verify.project import counterexamples_dir
from verify.proofs.convexity import convex_certificate
from verify.proofs.symbolic import NotSymbolic
from verify.proofs.synthesis import SYNTHESIZERS
from verify.searches.random_search import within_delta
from verify.verdicts.bounded import hypothesis_verdict, random_verdict, synthesis_verdict
from verify.verdicts.bounds import DEFAULT_BOUNDS, Bounds
from verify.verdicts.clock import (
    HANG_GUARD,
    Clock,
    as_clock,
    cut_result,
    mark,
    not_started,
    run_within,
    work_done,
)
from verify.verdicts.evidence import Scope, committed, no_contradiction, unrefuted
from verify.verdicts.exhaustive import explore_both
from verify.verdicts.lasso import CHECK_PLAN, LassoPlan, lasso_verdict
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
    budget: Clock | float | None = None,
    seed: int = 0,
    folder: Path | None = None,
    save: bool = True,
    algorithm: str | None = None,
    model: Model | None = None,
    bounds: Bounds = DEFAULT_BOUNDS,
) -> list[CheckResult]:
    """Check ``claim`` under each variant it names (once if it names none).

    ``budget``: None (the default) runs every search to its work bound, the same on any
    machine; seconds cap the whole check of the claim on the wall clock (a :class:`Clock`:
    the cap of a check that goes on, as ``verify all`` shares it with the claim's readings),
    and a verdict the cap cut short says so (``cut_short_by``; verify/verdicts/clock.py).

    ``folder``: where findings are read and saved (default: the project's counterexamples/).

    ``algorithm`` and ``model``: a user's robogram, checked against a generic claim (or a
    claim of yours) under that model: its convexity proof when one applies, else random
    search, then (under rounds, or ASYNC played as SSYNC rounds) the exhaustive search
    modulo similarity, then Hypothesis, each within ``bounds``.
    """
    clock = as_clock(budget)
    folder = folder if folder is not None else counterexamples_dir()
    if claim.algorithm == "*":
        if algorithm is None or model is None:
            raise UsageError(f"{claim.id} is checked for your own robogram: pass --algorithm module:function")
        flags = f"{model_flags(model)} {bounds.flags()}".rstrip()
        cmd = f"verify check {claim.id} --algorithm {algorithm} {flags} --seed {seed}"
        # order and state: refused before any verdict
        if not run_within(clock, require_contract, algorithm, model)[0]:
            return [cut_result(claim.id, None, "the robogram contract check", cmd, clock.why(), before="it finished")]
        proof = None
        if claim.id in CONVEXITY_PROOFS:
            done, proof = run_within(clock, convexity_proof, claim, None, model, cmd, algorithm)
            if not done:
                return [cut_result(claim.id, None, "the convexity proof", cmd, clock.why(), before="it finished")]
        if proof is not None:
            return [unrefuted(claim, proof, folder, algorithm, user_scope(claim, model))]
        note = no_proof_note(claim, algorithm, model)
        searched = _search_yours(claim, clock, seed, folder, save, algorithm, model, bounds, cmd)
        return [with_note(r, note) for r in searched]
    results = [
        _stated(claim, v, check_variant(claim, v, clock, seed, folder, save), folder)
        for v in (claim.variants or (None,))
    ]
    no_contradiction(claim, results, folder)  # a file this run saved for one variant may break another
    return cite_strongest(claim, results, folder) if save else results


Step = tuple[str, Callable[[], CheckResult]]


def in_order(steps: Sequence[Step], clock: Clock, claim: str, variant: str | None, cmd: str) -> CheckResult:
    """The bounded searches of one cell, each ``(name, run)``, in order until one gives
    another verdict than not-refuted, then one verdict from them all (the first refutation,
    else all the evidence). Each runs to its work bound unless ``clock`` runs out: a search
    it stops says so (:func:`mark`), those it leaves unstarted are not run, and the
    verdict says that it was cut short and the evidence what was not run."""
    results: list[CheckResult] = []
    skipped: list[str] = []
    why = None
    for k, (name, run) in enumerate(steps):
        if results and results[-1].verdict is not Verdict.NOT_REFUTED:
            break
        if clock.out():
            skipped += [n for n, _ in steps[k:]]
            why = clock.why()
            break
        r = mark(run(), clock)
        if r.cut_short_by is not None and not work_done(r.stats):  # stopped before it searched anything
            skipped.append(name)
            why = r.cut_short_by
            continue
        results.append(r)
    if not results:
        assert why is not None
        return cut_result(claim, variant, steps[0][0], cmd, why)
    out = results[0] if len(results) == 1 else combined(results)
    if skipped and why is not None and out.verdict is Verdict.NOT_REFUTED:
        out = dataclasses.replace(
            out,
            evidence=f"{out.evidence}; the clock ({why}) left these without a result: {', '.join(skipped)}",
            cut_short_by=out.cut_short_by or why,
        )
    return out


def check_plan(clock: Clock) -> LassoPlan:
    """The lasso synthesis of ``verify check``: CHECK_PLAN, within the time left of a cap
    (the whole search, and each query's guard)."""
    if not clock.capped:
        return CHECK_PLAN
    left = clock.left()
    b = CHECK_PLAN.budget
    return dataclasses.replace(
        CHECK_PLAN, budget=dataclasses.replace(b, seconds=left, guard_seconds=min(b.guard_seconds, left))
    )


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
    clock: Clock,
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
    user = (algorithm, model)
    steps: list[Step] = [
        (
            "random search",
            lambda: random_verdict(claim, algorithm, None, clock.left(), seed, folder, save, model, cmd, None, runs),
        ),
        (
            "exhaustive search",
            lambda: explore_both(claim, None, clock.left(), seed, folder, save, cmd, user=user, bounds=bounds),
        ),
        (
            "Hypothesis search",
            lambda: hypothesis_verdict(claim, None, clock.left(), seed, folder, save, cmd, user=user),
        ),
    ]
    if claim.id in SYNTHESIZERS and model.scheduler != "async":
        steps.append(
            (
                "z3 synthesis",
                lambda: synthesis_verdict(claim, None, clock.within(HANG_GUARD), folder, save, cmd, STATED, user),
            )
        )
    if claim.id in EVENTUAL:
        steps.append(
            (
                "lasso synthesis",
                lambda: lasso_verdict(claim, None, folder, save, cmd, user=user, plan=check_plan(clock)),
            )
        )
    return [in_order(steps, clock, claim.id, None, cmd)]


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


def model_flags(m: Model) -> str:
    motion = "--rigid" if m.rigid or m.delta is None else f"--delta {format_number(m.delta)}"
    return f"--scheduler {m.scheduler} --n {m.n} --k {m.k[0]} {m.k[1]} --agreement {m.agreement} {motion}"


def check_variant(claim: Claim, variant: str | None, clock: Clock, seed: int, folder: Path, save: bool) -> CheckResult:
    cmd = f"verify check {claim.id}"
    if claim.method.startswith("smt:"):
        guard = clock.within(HANG_GUARD)
        return _decided(clock, "the z3 case split", cmd, claim, variant, smt_check, guard, cmd, folder, save)
    if claim.method == "exhaustive:collinear":
        model = default_model()
        return _decided(
            clock, "the collinear case split", cmd, claim, variant, collinear_check, model, folder, save, cmd
        )
    if claim.method == "simulation":
        return _decided(clock, "the simulation", cmd, claim, variant, check_simulation_claim, cmd)
    # Both the committed files and the proof: a proof a file refutes is a contradiction (an
    # internal error), never a verdict; with a file, the proof's own finding is not saved.
    known = committed(claim, variant, folder)
    if known is None and clock.out():
        return not_started(claim.id, variant, cmd, clock)
    keep = save and known is None
    done, proof = _proof(claim, variant, clock, cmd, folder, keep)
    if proof is not None:
        proof = unrefuted(claim, proof, folder)
    if known is not None:
        return known  # the file (a proof for N <= B leaves a larger N open)
    if proof is not None:
        return proof
    if not done:
        return cut_result(claim.id, variant, "the proof", cmd, clock.why(), before="it finished")
    cmd += f" --seed {seed}"
    first: Step
    if claim.algorithm == "gather42" and (claim.id in EVENTUAL or within_delta(claim.id)):
        first = ("exhaustive search", lambda: explore_both(claim, variant, clock.left(), seed, folder, save, cmd))
    else:
        alg = claim.algorithm or ""
        first = (
            "random search",
            lambda: random_verdict(claim, alg, variant, clock.left(), seed, folder, save, None, cmd),
        )
    # the other bounded methods, each with its own work bound (without a cap no clock is read)
    steps: list[Step] = [
        first,
        ("Hypothesis search", lambda: hypothesis_verdict(claim, variant, clock.left(), seed, folder, save, cmd)),
    ]
    if claim.id in SYNTHESIZERS:
        steps.append(
            (
                "z3 synthesis",
                lambda: synthesis_verdict(claim, variant, clock.within(HANG_GUARD), folder, save, cmd, STATED),
            )
        )
    if claim.id in EVENTUAL:
        steps.append(
            ("lasso synthesis", lambda: lasso_verdict(claim, variant, folder, save, cmd, plan=check_plan(clock)))
        )
    return in_order(steps, clock, claim.id, variant, cmd)


def _decided(
    clock: Clock,
    what: str,
    cmd: str,
    claim: Claim,
    variant: str | None,
    fn: Callable[..., CheckResult],
    *args: object,
) -> CheckResult:
    """The verdict of ``fn(claim, variant, *args)``, a decision procedure (``what``), within
    ``clock``: no verdict when the clock runs out first."""
    if clock.out():
        return not_started(claim.id, variant, cmd, clock)
    done, r = run_within(clock, fn, claim, variant, *args)
    if not done or r is None:
        return cut_result(claim.id, variant, what, cmd, clock.why(), before="it finished")
    return mark(r, clock)


def _proof(
    claim: Claim, variant: str | None, clock: Clock, cmd: str, folder: Path, save: bool
) -> tuple[bool, CheckResult | None]:
    """The claim's exact proof, the first that applies (convexity, per cycle, ranking,
    strict span), each within ``clock``: ``(True, None)`` when none applies, ``(False,
    None)`` when the clock ran out before one finished."""
    steps: list[Callable[[], CheckResult | None]] = []
    if claim.id in CONVEXITY_PROOFS:
        steps.append(lambda: convexity_proof(claim, variant, default_model(), cmd))
    steps += [
        lambda: per_cycle_proof(claim, variant, cmd, folder=folder, save=save),
        lambda: ranking_proof(claim, variant, default_model(), cmd),
        lambda: strict_span_proof(claim, variant, default_model(), cmd, folder=folder, save=save),
    ]
    for step in steps:
        done, proof = run_within(clock, step)
        if not done:
            return False, None
        if proof is not None:
            return True, proof
    return True, None


STATED = ("fsync", "others", False)  # the view rule and rigidity of the stated model
