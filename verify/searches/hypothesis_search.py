"""Hypothesis search: every adversary choice drawn from the data, failures shrunk.

``hypothesis.find`` looks for an execution that breaks the claim and shrinks it (fewer
robots' worth of rounds or events, smaller indices, simpler coordinates) before it is
returned; the result is then replayed exactly like any other finding. The example
database is off: committed counterexample files are the record.

The same search does the same work everywhere: a fixed number of examples from a seeded
generator, no deadline, and none of the constants Hypothesis would otherwise collect from
the source of every local module loaded (which would make what it generates depend on what
else is imported and on how the toolkit is installed).

A conditional claim's search counts, as the random search does, the states of its
executions that met the claim's premise (``premise_states`` of ``states``,
:data:`verify.claims.premises.PREMISES`), so that a search in which none did says it was
vacuous.
"""

from __future__ import annotations

import importlib
import random
import time
from collections.abc import Iterator
from contextlib import contextmanager
from dataclasses import dataclass, field
from fractions import Fraction

from hypothesis import HealthCheck, Phase, Verbosity, find, settings
from hypothesis.errors import NoSuchExample, Unsatisfiable

from algorithms.field import exact, format_number
from verify.claims.breaks import EVENTUAL
from verify.claims.premises import PREMISES, judged
from verify.claims.properties import violations
from verify.model.execution import run_steps
from verify.model.model import Model
from verify.model.trace import Trace
from verify.searches.random_search import LASSO_CLAIMS, run_lasso
from verify.searches.strategies import async_executions, configurations, executions

__all__ = ["HypothesisOutcome", "hypothesis_model", "hypothesis_search"]

DELTA = exact(Fraction(1, 10))


@dataclass(frozen=True, slots=True)
class HypothesisOutcome:
    found: Trace | None
    stats: dict[str, object] = field(default_factory=dict)


@contextmanager
def _without_local_constants() -> Iterator[None]:
    """Switch off Hypothesis's constants taken from loaded local modules (6.13x and later:
    ``providers._get_local_constants``), and its cache of them, for one search."""
    providers = importlib.import_module("hypothesis.internal.conjecture.providers")
    original = getattr(providers, "_get_local_constants", None)
    cache = getattr(providers, "CONSTANTS_CACHE", None)
    if original is None or not hasattr(providers, "Constants"):
        yield  # an older Hypothesis: it collects none
        return
    empty = providers.Constants()
    setattr(providers, "_get_local_constants", lambda: empty)  # noqa: B010 (a private hook)
    if cache is not None:
        cache.cache.clear()
    try:
        yield
    finally:
        setattr(providers, "_get_local_constants", original)  # noqa: B010
        if cache is not None:
            cache.cache.clear()


class _OutOfTime(BaseException):
    """Raised from the test function past the deadline: not an Exception, so Hypothesis
    does not take it for a failure to shrink but lets it end the search at once."""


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
    constants: tuple[object, ...] = (),
) -> HypothesisOutcome:
    """Search with Hypothesis for an execution that breaks ``claim``; shrink what it finds.

    ``constants`` (exact numbers such as ``sqrt(2)``): start also from points with
    coordinates in their field (:func:`verify.searches.strategies.configurations`)."""
    tried = {"examples": 0}
    deadline = time.monotonic() + budget
    m = model or hypothesis_model(algorithm, 4)
    y_axis = m.agreement == "y-axis"
    if m.scheduler == "async":
        strategy = async_executions(
            algorithm, m, variant, max_events=30, initial=configurations(m.n, y_axis, constants=constants)
        )
    else:
        shapes = ("collinear",) if claim.startswith("lemma-1") else None
        initial = None
        if shapes:
            initial = configurations(m.n, y_axis, shapes, constants=constants)
        elif constants:
            initial = configurations(m.n, y_axis, constants=constants)
        strategy = executions(algorithm, m, variant, initial=initial)

    memo: dict[object, bool] = {}
    # an eventual claim is broken only by a loop: an execution that comes back to a
    # configuration similar to an earlier one of its own is made a lasso and replayed
    loops = claim in EVENTUAL or claim in LASSO_CLAIMS
    premise = PREMISES.get(claim)
    counted = {"met": 0, "seen": 0}  # what the claim judged, and how much of it met its premise

    def broken(trace: Trace) -> bool:
        run = run_steps(trace)
        if premise is not None:  # what the claim judges, as the random search counts it
            met, seen = judged(premise, trace, run, trace.model.delta)
            counted["met"] += met
            counted["seen"] += seen
        return bool(violations(trace, run, None, [claim])) or (loops and run_lasso(trace, run, claim) is not None)

    failing: list[Trace] = []  # the failing inputs so far, the last the most shrunk

    def breaks(trace: Trace) -> bool:
        # Past the budget Hypothesis is stopped at the next new input (only inputs judged
        # are counted); remembered answers keep each input's verdict stable (shrinking
        # replays inputs).
        key = (trace.initial, trace.steps, trace.events)
        if key not in memo:
            if time.monotonic() > deadline:
                raise _OutOfTime
            tried["examples"] += 1
            memo[key] = broken(trace)
            if memo[key]:
                failing.append(trace)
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
    out_of_time = False
    try:
        with _without_local_constants():
            found = find(strategy, breaks, settings=config, random=random.Random(seed))
    except (NoSuchExample, Unsatisfiable):
        found = None
    except _OutOfTime:  # the clock stopped it: the most shrunk failing input so far, if any
        found, out_of_time = (failing[-1] if failing else None), True
    if found is not None and loops:
        found = run_lasso(found, run_steps(found), claim) or found
    stats: dict[str, object] = {
        "examples": tried["examples"],
        "seed": seed,
        "budget_exhausted": out_of_time,
        "seconds": round(time.perf_counter() - t0, 2),
        **({"constants": [format_number(c) for c in constants]} if constants else {}),
        **({"premise_states": counted["met"], "states": counted["seen"]} if premise is not None else {}),
    }
    return HypothesisOutcome(found, stats)
