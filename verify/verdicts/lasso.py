"""Verdicts from the lasso synthesis: a never-gathering lasso solved for, saved, replayed twice.

For a claim of the "eventually" family (``verify.claims.breaks.EVENTUAL``: gathering,
Lemma 9's gathering at T, no robot waits for ever, symmetry broken, a claim of yours about
``eventually``), :func:`lasso_verdict` runs :func:`verify.proofs.lasso_synthesis.synthesize_lasso`
under a model of the cell's reading (or your robogram's model): ``verify check`` and
``verify all`` after the cheap searches, with :data:`CHECK_PLAN`; ``verify search --method
lasso`` with the options given. A lasso it finds must break the claim; it is replayed
exactly, saved like every finding (``verify.searches.findings``: canonical name, atomic
write), replayed from its file, and replayed once more by ``verify replay`` in a fresh
process before it is cited. Otherwise the evidence says what was enumerated
(:func:`verify.proofs.lasso_results.lasso_sentence` renders it from the facts): "no lasso
of at most k rounds with these choices" is evidence, never a proof of gathering.

Work bounds, not the clock: :data:`CHECK_PLAN` bounds the queries and z3's resource units
(per query and in all, both counted by z3 itself), and leaves cvc5 out, whose answers on
hard queries depend on a wall-clock guard; so a busy and an idle machine write the same
report.
"""

from __future__ import annotations

import dataclasses
import tempfile
from dataclasses import dataclass
from fractions import Fraction
from pathlib import Path

from algorithms.field import exact
from verify.claims.breaks import EVENTUAL
from verify.claims.readings import MODEL_VARIANTS, model_variant
from verify.claims.registry import USER_CLAIMS, Claim
from verify.claims.replay import replay_file, replay_trace
from verify.claims.verdict import CheckResult, Verdict
from verify.errors import ToolkitError, UsageError
from verify.model.model import Model
from verify.model.trace import Trace, rounds_as_events
from verify.project import counterexamples_dir, relative, seed_counterexamples
from verify.proofs.lasso_results import FRAMES, STOPS, LassoBudget, LassoResult, lasso_sentence
from verify.proofs.lasso_synthesis import synthesize_lasso
from verify.searches.findings import finding_name, save_finding
from verify.verdicts.evidence import committed
from verify.verdicts.fresh import fresh_replay

__all__ = ["CHECK_PLAN", "LassoPlan", "fresh_replay", "lasso_model", "lasso_verdict"]

METHOD = "lasso synthesis"


@dataclass(frozen=True, slots=True)
class LassoPlan:
    """One lasso search: at most ``rounds`` rounds, the frames and stops searched, and the
    solvers' budget."""

    rounds: int = 2
    frames: str = "common"
    stops: str = "rigid"
    budget: LassoBudget = LassoBudget()

    def __post_init__(self) -> None:
        if self.rounds < 1:
            raise UsageError(f"--lasso-rounds: a lasso has at least one round, got {self.rounds}")
        if self.frames not in FRAMES:
            raise UsageError(f"--lasso-frames: one of {', '.join(FRAMES)}, got {self.frames!r}")
        if self.stops not in STOPS:
            raise UsageError(f"--lasso-stops: one of {', '.join(STOPS)}, got {self.stops!r}")

    def flags(self) -> str:
        """The ``verify search`` options that repeat this plan."""
        b = self.budget
        out = [f"--lasso-rounds {self.rounds}"]
        if self.frames != "common":
            out.append(f"--lasso-frames {self.frames}")
        if self.stops != "rigid":
            out.append(f"--lasso-stops {self.stops}")
        out += [f"--z3-rlimit {b.z3_rlimit}", f"--cvc5-rlimit {b.cvc5_rlimit}", f"--lasso-queries {b.max_queries}"]
        if b.max_work is not None:
            out.append(f"--lasso-work {b.max_work}")
        return " ".join(out)


#: The lasso search of ``verify check`` and ``verify all``: lassos of one and two rounds,
#: rigid moves in the common frames, z3 alone (1,000,000 units a query), at most 5,000
#: queries and 3,000,000 z3 units in all (Theorem 2's prose lasso takes 368 queries and
#: 351,689 units; Algorithm 1's, the paper's Figure 10, 22 queries and 1,328,435 units
#: under every reading but the distance rule's, 22 and 2,284,657 there). The guard per
#: query (600 s) only protects: z3 keeps to its limit well within it.
CHECK_PLAN = LassoPlan(
    2,
    "common",
    "rigid",
    LassoBudget(z3_rlimit=1_000_000, cvc5_rlimit=0, max_queries=5_000, max_work=3_000_000, guard_seconds=600.0),
)


def lasso_model(algorithm: str, reading: tuple[str, str, bool]) -> Model:
    """The model a lasso of the paper's algorithm is synthesized in, for a reading
    (scheduler, view rule, rigid): its rounds (ASYNC: SSYNC rounds, which are ASYNC
    executions; their largest set of active robots, everyone, is tried first), the fewest
    robots of the paper's model (Algorithm 2: 3 robots, each shown one other position;
    Algorithm 1: 4 robots, (4,2) views), and the reading's view rule and motion (a
    non-rigid reading with moves that reach their destination, always legal)."""
    scheduler, rule, rigid = reading
    rounds = "fsync" if scheduler == "fsync" else "ssync"
    delta = None if rigid else exact(Fraction(1, 10))
    if algorithm == "golines":
        own = int(rule == "k-counts-self")  # K counts the observer: one more robot and K, one other shown
        return Model(rounds, 3 + own, (1 + own, 1 + own), rigid, delta, "y-axis", rule)
    return Model(rounds, 4, (2, 2), rigid, delta, "none", rule)


def _users_model(given: Model) -> Model:
    """A robogram of yours: its own model, ASYNC played as SSYNC rounds (saved as events)."""
    return dataclasses.replace(given, scheduler="ssync") if given.scheduler == "async" else given


def lasso_verdict(
    claim: Claim,
    variant: str | None,
    folder: Path,
    save: bool,
    cmd: str,
    reading: str = "stated",
    user: tuple[str, Model] | None = None,
    plan: LassoPlan = CHECK_PLAN,
) -> CheckResult:
    """The lasso synthesis for ``claim`` under (variant, reading) of the paper's
    algorithm, or for your robogram ``user`` (its id and model): a refutation citing the
    saved file (for the paper's claims the strongest file of ``folder``, as a later run
    would), or what was searched."""
    if claim.id not in EVENTUAL:
        why = "the lasso synthesis refutes claims of the eventually family only"
        return CheckResult(claim.id, variant, Verdict.UNKNOWN, METHOD, why, cmd, model=reading)
    if user is not None:
        algorithm, given = user
        model = _users_model(given)
        engine_variant = None
    else:
        algorithm = claim.algorithm or ""
        model = lasso_model(algorithm, MODEL_VARIANTS[algorithm][reading])
        engine_variant = variant
    if plan.stops == "short" and model.rigid:
        raise UsageError("--lasso-stops short needs a non-rigid model (rigid: every move reaches its destination)")
    try:
        result = synthesize_lasso(
            algorithm,
            engine_variant,
            model,
            plan.rounds,
            plan.budget,
            frames=plan.frames,
            stops=plan.stops,
            claim=claim.id,
        )
    except UsageError:
        raise
    except ToolkitError as e:  # e.g. a robogram the symbolic executor cannot follow
        return CheckResult(claim.id, variant, Verdict.UNKNOWN, METHOD, f"not available: {e}", cmd, model=reading)
    facts = result.facts()
    if result.status != "found" or result.trace is None:
        scheduler = user[1].scheduler if user is not None else MODEL_VARIANTS[algorithm][reading][0]
        note = " (SSYNC rounds, which are ASYNC executions)" if scheduler == "async" else ""
        return CheckResult(
            claim.id,
            variant,
            Verdict.NOT_REFUTED,
            f"{METHOD} (bounded)",
            lasso_sentence(facts) + note,
            cmd,
            None,
            {"lasso": facts},
            model=reading,
        )
    return _confirm(claim, variant, result, folder, save, cmd, reading, user)


def _rounds(k: int) -> str:
    return "1 round" if k == 1 else f"{k} rounds"


def _confirm(
    claim: Claim,
    variant: str | None,
    result: LassoResult,
    folder: Path,
    save: bool,
    cmd: str,
    reading: str,
    user: tuple[str, Model] | None,
) -> CheckResult:
    """The found lasso replayed exactly, saved, replayed from its file and in a fresh
    process, then cited."""
    assert result.trace is not None
    trace: Trace = dataclasses.replace(
        result.trace,
        meta={
            "title": f"the lasso synthesis found a lasso of {_rounds(len(result.trace.steps))} that breaks {claim.id}",
            "found_by": f"verify.proofs.lasso_synthesis, at most {_rounds(result.rounds)}, {result.frames} frames, "
            f"{result.stops} moves",
        },
    )
    if user is not None and user[1].scheduler == "async":
        trace = rounds_as_events(trace, user[1].view_rule)  # the ASYNC execution it is, as your model says
    facts = {"lasso": result.facts()}

    def unknown(why: str) -> CheckResult:
        return CheckResult(claim.id, variant, Verdict.UNKNOWN, METHOD, why, cmd, None, facts, model=reading)

    if claim.id not in {v.claim for v in replay_trace(trace).violations}:
        return unknown("the synthesized lasso does not break the claim when replayed exactly")
    algorithm = user[0] if user is not None else None
    with tempfile.TemporaryDirectory(prefix="verify-lasso-") as scratch:
        where = folder if save else Path(scratch)
        if save and not folder.exists() and folder.resolve() == counterexamples_dir().resolve():
            seed_counterexamples()  # the findings that come with the toolkit first: saving one must not hide them
        where.mkdir(parents=True, exist_ok=True)
        new = not (where / finding_name(trace)).exists()
        path = save_finding(trace, where)
        again = [v for v in replay_file(path).violations if v.claim == claim.id]
        fresh, fresh_detail = fresh_replay(path, claim.id, algorithm)
        if not again or fresh is False:
            if new and save:
                path.unlink()  # not a finding after all: do not leave it to be cited
            why = "does not replay the violation" if not again else f"fails a fresh replay: {fresh_detail}"
            return unknown(f"the synthesized file {relative(path)} {why}")
        if not save:
            return CheckResult(
                claim.id,
                variant,
                Verdict.REFUTED,
                f"{METHOD}, replayed",
                again[0].detail + " (not saved)",
                cmd,
                None,
                facts,
                model=reading,
            )
    how = f"{METHOD}, replayed exactly" + (" and in a fresh process" if fresh else "")
    if user is None:
        # cited as the committed files are: the strongest of them all, the new one included
        best = committed(claim, variant, folder, reading)
        if best is not None:
            return dataclasses.replace(best, found_by=how)
    own = model_variant(trace.algorithm, trace.model) if user is None else None
    flag = f"--algorithm {algorithm} " if algorithm else ""
    if claim.id in USER_CLAIMS:
        flag += f"--claim {claim.id} "
    if own is not None and own != reading:
        flag += f"--model {reading} "
    unit = "event" if trace.events is not None else "step"
    detail = f"{again[0].detail} ({unit} {again[0].step})"
    if fresh is None:
        detail += f"; not replayed in a fresh process: {fresh_detail}"
    return CheckResult(
        claim.id,
        variant,
        Verdict.REFUTED,
        how,
        detail,
        f"verify replay {flag}{relative(path)}",
        relative(path),
        facts,
        model=reading,
    )
