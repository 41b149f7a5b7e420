"""Hypothesis search: every adversary choice drawn from the data, failures shrunk.

``hypothesis.find`` looks for an execution that breaks the claim and shrinks it (fewer
robots' worth of rounds or events, smaller indices, simpler coordinates) before it is
returned; the result is then replayed exactly like any other finding. The example
database is off: committed counterexample files are the record.
"""

from __future__ import annotations

import random
import time
from dataclasses import dataclass, field
from fractions import Fraction

from hypothesis import HealthCheck, Phase, Verbosity, find, settings
from hypothesis.errors import NoSuchExample, Unsatisfiable

from algorithms.field import exact
from verify.claims.properties import violations
from verify.model.execution import run_steps
from verify.model.model import Model
from verify.model.trace import Trace
from verify.search.strategies import async_executions, configurations, executions

__all__ = ["HypothesisOutcome", "hypothesis_model", "hypothesis_search"]

DELTA = exact(Fraction(1, 10))


@dataclass(frozen=True, slots=True)
class HypothesisOutcome:
    found: Trace | None
    stats: dict[str, object] = field(default_factory=dict)


def hypothesis_model(algorithm: str, n: int = 4) -> Model:
    """The paper's model for the algorithm, as the Hypothesis search plays it."""
    if algorithm == "gather42":
        return Model("fsync", 4, (2, 2), False, DELTA)
    return Model("async", n, (1, n - 2), False, DELTA, "y-axis")


def hypothesis_search(
    claim: str,
    algorithm: str,
    variant: str | None,
    budget: float,
    seed: int,
    max_examples: int = 300,
    model: Model | None = None,
) -> HypothesisOutcome:
    """Search with Hypothesis for an execution that breaks ``claim``; shrink what it finds."""
    tried = {"examples": 0}
    deadline = time.monotonic() + budget
    m = model or hypothesis_model(algorithm, 4)
    if m.scheduler == "async":
        strategy = async_executions(
            algorithm, m, variant, max_events=30, initial=configurations(m.n, m.agreement == "y-axis")
        )
    else:
        shapes = ("collinear",) if claim.startswith("lemma-1") else None
        initial = configurations(m.n, m.agreement == "y-axis", shapes) if shapes else None
        strategy = executions(algorithm, m, variant, initial=initial)

    memo: dict[object, bool] = {}

    def breaks(trace: Trace) -> bool:
        # Past the budget new inputs count as passing, and Hypothesis stops soon after;
        # remembered answers keep each input's verdict stable (shrinking replays inputs).
        key = (trace.initial, trace.steps, trace.events)
        if key not in memo:
            tried["examples"] += 1
            memo[key] = time.monotonic() <= deadline and bool(violations(trace, run_steps(trace), None, [claim]))
        return memo[key]

    config = settings(
        max_examples=max_examples,
        database=None,
        deadline=None,
        derandomize=False,
        suppress_health_check=list(HealthCheck),
        verbosity=Verbosity.quiet,
        phases=[Phase.generate, Phase.shrink],
    )
    t0 = time.perf_counter()
    try:
        found = find(strategy, breaks, settings=config, random=random.Random(seed))
    except (NoSuchExample, Unsatisfiable):
        found = None
    stats: dict[str, object] = {
        "examples": tried["examples"],
        "seed": seed,
        "budget_exhausted": time.monotonic() > deadline,
        "seconds": round(time.perf_counter() - t0, 2),
    }
    return HypothesisOutcome(found, stats)
