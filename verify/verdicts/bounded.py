"""Verdicts from the bounded searches: random executions, Hypothesis, z3 synthesis.

Each search ends on its work bound; ``budget`` (seconds) is the wall clock it may take at
most, infinite in ``verify check`` without ``--budget``. A search the clock stopped says so
in its statistics (``budget_exhausted``), and verify/verdicts/clock.py marks its verdict.
"""

from __future__ import annotations

import dataclasses
from pathlib import Path

from verify.claims.breaks import EVENTUAL
from verify.claims.premises import premise_note
from verify.claims.readings import reading_model
from verify.claims.registry import Claim
from verify.claims.replay import replay_trace
from verify.claims.verdict import CheckResult, Verdict
from verify.model.model import Model
from verify.proofs.synthesis import SYNTHESIZERS, synthesize
from verify.searches.hypothesis_search import hypothesis_model, hypothesis_search
from verify.searches.random_search import EVENTS, ROUNDS, RUNS, random_search
from verify.verdicts.evidence import confirm
from verify.verdicts.proved import default_model


def random_verdict(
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
    runs: tuple[int, int, int] = (RUNS, ROUNDS, EVENTS),
) -> CheckResult:
    """``runs``: how many random executions, and their rounds (or ASYNC events) each."""
    found = random_search(claim.id, alg, variant, budget, seed, runs[0], model, reading, runs[1], runs[2])
    if found.found is not None:
        return confirm(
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
        + ("; the clock stopped it first" if s["budget_exhausted"] else "")
        + f"); {s['gathered_runs']} of them gathered"
        + (
            f"; {premise_note(claim.id, int(str(s['premise_states'])), int(str(s['states'])))}"
            if "premise_states" in s
            else ""
        )
        + (
            "; a run refutes an eventual property only through a loop, and none of them reached a "
            "configuration similar to an earlier one of the same run"
            if claim.id in EVENTUAL
            else ""
        ),
        cmd,
        None,
        s,
    )


def hypothesis_verdict(
    claim: Claim,
    variant: str | None,
    budget: float,
    seed: int,
    folder: Path,
    save: bool,
    cmd: str,
    reading: tuple[str, str, bool] | None = None,
    user: tuple[str, Model] | None = None,
) -> CheckResult:
    """``user``: a robogram of yours (its module:function) and the model it is searched under."""
    model = user[1] if user is not None else None
    alg = user[0] if user is not None else claim.algorithm or ""
    if reading is not None:
        base = hypothesis_model(claim.algorithm or "")
        model = reading_model(base, reading)
    out = hypothesis_search(claim.id, alg, variant, budget, seed, model=model)
    if out.found is not None:
        trace = dataclasses.replace(
            out.found,
            claim=claim.id,
            meta={
                "title": f"Hypothesis found (and shrank) an execution that breaks {claim.id}",
                "found_by": f"verify.searches.hypothesis_search, seed {seed}",
            },
        )
        if trace.loop is not None:
            expect: dict[str, object] = {"loop_valid": True}
        else:
            expect = {"gathered": replay_trace(trace).gathered_at is not None}
        trace = dataclasses.replace(trace, expect=expect)
        how = "Hypothesis search, shrunk, replayed"
        yours = user[0] if user is not None else None
        return confirm(claim, variant, trace, folder, save, how, out.stats, cmd, yours)
    s = out.stats
    return CheckResult(
        claim.id,
        variant,
        Verdict.NOT_REFUTED,
        "Hypothesis search (bounded)",
        f"no violation in {s['examples']} generated executions (seed {seed}"
        + ("; the clock stopped it first" if s["budget_exhausted"] else "")
        + ")"
        + (
            f"; {premise_note(claim.id, int(str(s['premise_states'])), int(str(s['states'])))}"
            if "premise_states" in s
            else ""
        ),
        cmd,
        None,
        {k: v for k, v in s.items() if k != "seconds"},
    )


def synthesis_verdict(
    claim: Claim,
    variant: str | None,
    budget: float,
    folder: Path,
    save: bool,
    cmd: str,
    reading: tuple[str, str, bool],
    user: tuple[str, Model] | None = None,
) -> CheckResult:
    """z3 asked for a one-round violation over the robogram's symbolic paths; ``user``: a
    robogram of yours and its model (FSYNC or SSYNC rounds)."""
    if reading[1] == "distance":  # views that depend on the distances, not only on coincidences
        return CheckResult(
            claim.id, variant, Verdict.UNKNOWN, "z3 synthesis", "not available for distance-based views", cmd
        )
    if user is not None and user[1].scheduler == "async":
        why = "the one-round synthesis covers FSYNC and SSYNC rounds, not ASYNC executions"
        return CheckResult(claim.id, variant, Verdict.UNKNOWN, "z3 synthesis", why, cmd)
    model = user[1] if user is not None else reading_model(default_model(), ("fsync", reading[1], reading[2]))
    out = synthesize(claim.id, user[0] if user else claim.algorithm or "", variant, model, budget)
    s = out.stats
    if out.found is not None:
        yours = user[0] if user is not None else None
        return confirm(claim, variant, out.found, folder, save, "z3 synthesis, replayed", s, cmd, yours)
    if out.status == "error":
        return CheckResult(claim.id, variant, Verdict.UNKNOWN, "z3 synthesis", str(s.get("error")), cmd, None, s)
    if out.status == "timeout":  # nothing to report: it answers all at once, at the end
        why = f"the synthesis did not finish within {budget:g} s"
        stats = {**s, "budget_exhausted": True}
        return CheckResult(claim.id, variant, Verdict.UNKNOWN, "z3 synthesis", why, cmd, None, stats)
    detail = (
        f"{s['queries']} queries over {s['families']} patterns of shared points, every view of the two robots "
        f"and every path of the robogram for each: {s['unsat']} unsat"
        + (f" ({s['cvc5_unsat']} of them decided by cvc5 where z3 gave up)" if s.get("cvc5_unsat") else "")
        + f", {s['unknown']} unknown"
        + (" to both z3 and cvc5" if "cvc5_unsat" in s and s["unknown"] else "")
        + (f", {s['skipped_irrational']} models outside Q(sqrt3) skipped" if s["skipped_irrational"] else "")
    )
    return CheckResult(
        claim.id,
        variant,
        Verdict.NOT_REFUTED,
        "z3 synthesis (bounded)",
        f"no one-round violation with rigid moves and global axes ({SYNTHESIZERS[claim.id]}): {detail}"
        + ("" if reading[0] == "fsync" or user else "; FSYNC rounds only, a part of the SSYNC adversary"),
        cmd,
        None,
        s,
    )
