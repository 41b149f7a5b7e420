"""Whether an execution breaks a claim: a step that violates it, or for an eventual claim a lasso."""

from __future__ import annotations

from collections.abc import Callable

from verify.claims.properties import violations
from verify.claims.replay import replay_trace
from verify.model.execution import Run
from verify.model.trace import Trace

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


def lasso_breaks(claim: str) -> Callable[[Trace], bool]:
    """For an eventual claim: does a lasso break it (not every lasso breaks Lemma 6)?"""

    def breaks(lasso: Trace) -> bool:
        return any(v.claim == claim for v in replay_trace(lasso).violations)

    return breaks
