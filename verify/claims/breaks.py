"""Whether an execution breaks a claim: a step that violates it, or for an eventual claim a lasso."""

from __future__ import annotations

from collections.abc import Callable

from verify.claims.properties import violations
from verify.claims.replay import breaks_claim
from verify.model.execution import Run, run_steps
from verify.model.trace import Trace, rounds_as_events

EVENTUAL = {
    "lemma-1/gathers",
    "theorem-1",
    "theorem-2",
    "lemma-9",
    "lemma-6",
    "generic/gathers",
    "lemma-5/no-wait",
    "symmetry-broken",
}


def step_breaks(claim: str) -> Callable[[Trace, Run], bool] | None:
    """For a claim about each step (not an eventual one): does an execution, with its run,
    break it?"""
    if claim in EVENTUAL:
        return None

    def breaks(execution: Trace, run: Run) -> bool:
        return bool(violations(execution, run, None, [claim]))

    return breaks


#: Claims measured against the initial configuration (its extremal lines and T): the
#: exhaustive search may not identify similar configurations reached from it.
RELATIVE_TO_START = {"no-cross-T", "lemma-9", "lemma-9/formula", "lemma-9/extremal-apex"}


def lasso_breaks(claim: str, as_events: str | None = None) -> Callable[[Trace], bool]:
    """For an eventual claim: does a lasso break it (not every lasso breaks Lemma 6)?

    ``as_events``: the view rule of an ASYNC reading whose executions the search plays as
    SSYNC rounds; the lasso is then judged as the ASYNC execution it is saved as (a claim
    may read a round and its events differently)."""

    def breaks(lasso: Trace) -> bool:
        played = rounds_as_events(lasso, as_events) if as_events is not None else lasso
        return breaks_claim(played, claim)[1]

    return breaks


def step_breaks_as(claim: str, as_events: str | None) -> Callable[[Trace, Run], bool] | None:
    """:func:`step_breaks`, and under an ASYNC reading played as SSYNC rounds (its view
    rule ``as_events``), confirmed on the ASYNC execution the finding is saved as."""
    fast = step_breaks(claim)
    if fast is None or as_events is None:
        return fast
    rule = as_events

    def breaks(execution: Trace, run: Run) -> bool:
        if not fast(execution, run):
            return False
        events = rounds_as_events(execution, rule)
        return bool(violations(events, run_steps(events), None, [claim]))

    return breaks
