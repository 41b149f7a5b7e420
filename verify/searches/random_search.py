"""Bounded random search for executions that break a claim.

Seeded random adversaries (views, stops, frames, choices, ASYNC interleavings) run from
generated configurations; every run is checked exactly, step by step, against the
claim's trace property. A violation is cut down to the shortest prefix that still shows
it. The search never proves anything: when it finds nothing it reports what it tried.
"""

from __future__ import annotations

import dataclasses
import random
import time
from dataclasses import dataclass, field
from fractions import Fraction

from algorithms.field import exact, format_number
from algorithms.geometry import Point
from algorithms.registry import get_algorithm
from verify.claims.breaks import EVENTUAL
from verify.claims.premises import PREMISES, judged
from verify.claims.properties import violations
from verify.claims.readings import reading_model
from verify.claims.records import top_line
from verify.claims.replay import breaks_claim
from verify.model.adversary import simulate, simulate_async
from verify.model.execution import Run, run_steps
from verify.model.generators import configuration, shrink_within
from verify.model.model import Model
from verify.model.trace import Loop, Trace
from verify.searches.explore import canonical_key, robot_maps

__all__ = ["EVENTS", "LASSO_CLAIMS", "ROUNDS", "RUNS", "SearchOutcome", "random_search", "run_lasso", "shapes_for"]

DELTA = exact(Fraction(1, 10))
RUNS = 200
ROUNDS = 10
EVENTS = 120
#: Claims a run can also break through a loop, besides the eventual ones (verify.claims.breaks.EVENTUAL).
LASSO_CLAIMS = {"no-cross-T"}


@dataclass(frozen=True, slots=True)
class SearchOutcome:
    """A trace that breaks the claim (or None), and what was searched."""

    found: Trace | None
    stats: dict[str, object] = field(default_factory=dict)


def shapes_for(claim: str) -> tuple[str, ...] | None:
    """The start shapes a search of the claim draws from, when they are not all of them:
    shapes that meet the claim's premise (None: every shape)."""
    if claim.startswith("lemma-1"):
        return ("collinear",)
    if claim in ("lemma-3", "lemma-4/as-stated"):
        return ("random", "lattice")
    if claim == "lemma-4/scalene":  # generic points: no two equal sides
        return ("random",)
    if claim == "lemma-6/three-longest":
        return ("three-longest",)
    if claim == "lemma-6/four-longest":
        return ("four-longest",)
    return None


def within_delta(claim: str) -> bool:
    """Whether a search of the claim starts within delta (Lemma 6's premise)."""
    return claim == "lemma-6" or claim.startswith("lemma-6/")


def _initial(claim: str, alg: str, rng: random.Random) -> tuple[Model, tuple[Point, ...]]:
    if alg == "gather42":
        model = Model("fsync", 4, (2, 2), rng.random() < 0.3, DELTA)
        shapes = shapes_for(claim)
        config = configuration(rng, 4, shapes) if shapes else configuration(rng, 4)
        if within_delta(claim):  # shrink into a delta-ball around the first robot
            config = shrink_within(config, DELTA)
        return model, config
    n = rng.randint(3, 6)
    model = Model("async", n, (1, n - 2), False, DELTA, "y-axis")
    config = configuration(rng, n, frame=False)
    if claim in WIDE_TOP and rng.random() < 0.5:
        config = _wide_top(config, rng)
    return model, config


#: Claims whose statement measures the initial top line L1(t0) (the formula's d): half of
#: their searches start with two positions or more on it (d > 0), so that a refutation
#: need not lean on d = 0.
WIDE_TOP = {"lemma-9/formula"}


def _wide_top(config: tuple[Point, ...], rng: random.Random) -> tuple[Point, ...]:
    """``config`` with a second position on its top line when it has one only: a robot
    below it moved up to that height, beside the top robot."""
    y, lo, hi = top_line(config)
    if lo != hi:
        return config
    below = [k for k, p in enumerate(config) if p.y != y]
    if not below:
        return config
    k = rng.choice(below)
    side = exact(rng.choice((-1, 1)) * Fraction(rng.randint(1, 16), rng.randint(1, 4)))
    return config[:k] + (Point(lo + side, y),) + config[k + 1 :]


def _shortest(trace: Trace, claim: str) -> Trace:
    """The shortest prefix of ``trace`` that still violates ``claim``."""
    items = trace.events if trace.events is not None else trace.steps
    for k in range(1, len(items) + 1):
        if trace.events is not None:
            cut = dataclasses.replace(trace, events=trace.events[:k], states=None)
        else:
            cut = dataclasses.replace(trace, steps=trace.steps[:k], states=None)
        if violations(cut, run_steps(cut), None, [claim]):
            return cut
    return trace


#: Robots beyond which a run is not scanned for repeated configurations (the relabellings
#: of a repeat are tried one by one).
LOOP_ROBOTS = 6


def run_lasso(trace: Trace, run: Run, claim: str) -> Trace | None:
    """A loop in the run itself: a state similar to an earlier one (ASYNC: with every robot
    idle in both), made a lasso and kept if replay finds it valid and breaking the claim."""
    if trace.model.n > LOOP_ROBOTS:
        return None
    first: dict[object, int] = {}
    for j, config in enumerate(run.positions):
        if run.cycles is not None and any(c is not None for c in run.cycles[j]):
            continue
        key = canonical_key(config, trace.model.agreement)
        i = first.setdefault(key, j)
        if i == j:
            continue
        for rmap in robot_maps(run.positions[i], config, trace.model):
            if trace.events is not None:
                cut = dataclasses.replace(trace, events=trace.events[:j], states=None, loop=Loop(i, rmap))
            else:
                cut = dataclasses.replace(trace, steps=trace.steps[:j], states=None, loop=Loop(i, rmap))
            loop, broken = breaks_claim(cut, claim)
            if loop is not None and loop.valid and broken:
                return cut
    return None


def random_search(
    claim: str,
    alg_id: str,
    variant: str | None,
    budget: float,
    seed: int,
    max_runs: int = RUNS,
    model: Model | None = None,
    reading: tuple[str, str, bool] | None = None,
    rounds_per_run: int = ROUNDS,
    events_per_run: int = EVENTS,
    constants: tuple[object, ...] = (),
) -> SearchOutcome:
    """``max_runs`` random executions (of ``rounds_per_run`` rounds, or ``events_per_run``
    ASYNC events), or fewer if ``budget`` seconds run out first.

    ``model`` replaces the generated model and configurations (a user's robogram);
    ``reading`` keeps them but plays by another (scheduler, view rule, rigid) of docs/model.md.
    ``constants`` (exact numbers such as ``sqrt(2)``): a user's model also starts from points
    with coordinates a + b*c in their field (:func:`verify.model.generators.configuration`).

    The runs are fixed by the seed, so a search that completes its runs is reproducible on
    any machine; the budget only guards against slow ones (the stats then say so).
    """
    alg = get_algorithm(alg_id)
    rng = random.Random(f"{claim}/{variant}/{seed}")
    t0 = time.perf_counter()
    runs = steps = gathered = met = seen = 0
    premise = PREMISES.get(claim)
    while runs < max_runs and time.perf_counter() - t0 < budget:
        if model is None:
            run_model, config = _initial(claim, alg_id, rng)
            if reading is not None:  # another reading of the model: (scheduler, view rule, rigid)
                run_model = reading_model(run_model, reading)
        else:
            run_model = model
            config = configuration(rng, model.n, frame=model.agreement == "none", constants=constants)
        run_seed = rng.randrange(2**32)
        rounds = run_model.scheduler != "async"
        if rounds:
            model_used = run_model
            if model_used.rigid and model is None:
                model_used = dataclasses.replace(model_used, delta=None)
            trace, run = simulate(alg, variant, model_used, config, rounds_per_run, run_seed)
            steps += len(trace.steps)
        else:
            trace, run = simulate_async(alg, variant, run_model, config, events_per_run, run_seed)
            steps += len(trace.events or ())
        runs += 1
        if premise is not None:  # what the claim judges: cycles, or each step's first state (or the start)
            met_here, seen_here = judged(premise, trace, run, model_used.delta if rounds else run_model.delta)
            met, seen = met + met_here, seen + seen_here
        if run.gathered_at() is not None:  # for good, not a meeting the robots leave
            gathered += 1
        lasso = run_lasso(trace, run, claim) if claim in EVENTUAL or claim in LASSO_CLAIMS else None
        if lasso is not None:
            found, expect, how = lasso, {"loop_valid": True}, f"lasso that breaks {claim}"
        elif violations(trace, run, None, [claim]):
            found = _shortest(trace, claim)
            expect, how = {"gathered": run_steps(found).gathered_at() is not None}, f"violation of {claim}"
        else:
            continue
        meta = {
            "title": f"random search found a {how}",
            "found_by": f"verify.searches.random_search, seed {seed}, run {runs}",
        }
        return SearchOutcome(dataclasses.replace(found, claim=claim, expect=expect, meta=meta), {"runs": runs})
    if model is not None:
        rounds = model.scheduler != "async"
    elif reading is not None:
        rounds = reading[0] != "async"
    else:
        rounds = alg_id == "gather42"
    unit = "rounds" if rounds else "events"
    return SearchOutcome(
        None,
        {
            "runs": runs,
            unit: steps,
            "gathered_runs": gathered,
            "budget_exhausted": runs < max_runs,
            "seed": seed,
            "per_run": (f"{rounds_per_run} rounds" if rounds else f"{events_per_run} events")
            + ("" if model is not None or alg_id == "gather42" else ", N in 3..6"),
            **({"constants": [format_number(c) for c in constants]} if constants else {}),
            **({"premise_states": met, "states": seen} if premise is not None else {}),
        },
    )
