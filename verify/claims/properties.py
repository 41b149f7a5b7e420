"""Exact checkers of the paper's claims over an executed trace.

Each property is a claim written with the claims API that claims of yours use
(:mod:`verify.claims.paper`, :mod:`verify.claims.api`), registered here under the claim's
id; its checker reads the run step by step (or event by event) and returns the places
where the claim fails, as :class:`Violation` values. Invariants (the span never grows,
destinations lie in the observed hull, ...) fail at a step; eventual properties (the
robots gather) fail on a valid lasso that never gathers.
"""

from __future__ import annotations

from collections.abc import Sequence

from verify.claims import paper
from verify.claims.api import checker
from verify.claims.proof_claims import PROOF_PROPERTIES
from verify.claims.readings import APPLIES, ROUND_CLAIMS, model_variant
from verify.claims.records import (
    Checker,
    MoveRecord,
    Violation,
    extremal_apex,
    extremal_lines,
    horizontal_width,
    move_records,
)
from verify.model.execution import Run
from verify.model.loops import LoopCheck
from verify.model.trace import Trace

__all__ = [
    "horizontal_width",
    "PROPERTIES",
    "MoveRecord",
    "Violation",
    "extremal_apex",
    "extremal_lines",
    "model_variant",
    "move_records",
    "violations",
]


#: claim id -> (algorithm it applies to, checker). Claims without a trace property (such
#: as Lemma 2, a statement about point sets) are not listed.
PROPERTIES: dict[str, tuple[str, Checker]] = {
    "lemma-1/same-midpoint": ("gather42", checker("lemma-1/same-midpoint", "step", paper.collinear_same_destination)),
    "lemma-1/gathers": ("gather42", checker("lemma-1/gathers", "execution", paper.collinear_gathers)),
    "lemma-3": ("gather42", checker("lemma-3", "step", paper.diagonal_midpoint)),
    "lemma-4/as-stated": ("gather42", checker("lemma-4/as-stated", "step", paper.hull_same_destination)),
    "lemma-4/scalene": ("gather42", checker("lemma-4/scalene", "step", paper.scalene_same_destination)),
    "lemma-5/non-increasing": ("gather42", checker("lemma-5/non-increasing", "step", paper.span_never_grows)),
    "lemma-5/strict": ("gather42", checker("lemma-5/strict", "step", paper.span_shrinks)),
    "lemma-6": ("gather42", checker("lemma-6", "execution", paper.within_delta_gathers)),
    "theorem-1": ("gather42", checker("theorem-1", "execution", paper.gathers)),
    "hull": ("gather42", checker("hull", "step", paper.inside_observed_hull)),
    "lemma-7/progress": ("golines", checker("lemma-7/progress", "step", paper.positive_progress)),
    "lemma-7/bounded": ("golines", checker("lemma-7/bounded", "step", paper.bounded_progress)),
    "lemma-7/go-lines": ("golines", checker("lemma-7/go-lines", "step", paper.along_go_lines)),
    "lemma-8": ("golines", checker("lemma-8", "step", paper.width_never_grows)),
    "lemma-9": ("golines", checker("lemma-9", "execution", paper.gathers_at_T)),
    "no-cross-T": ("golines", checker("no-cross-T", "execution", paper.inside_extremal_lines)),
    "theorem-2": ("golines", checker("theorem-2", "execution", paper.gathers)),
    # for users' own robograms ("*": any algorithm that is not one of the paper's)
    "generic/gathers": ("*", checker("generic/gathers", "execution", paper.gathers)),
    "generic/span": ("*", checker("generic/span", "step", paper.span_never_grows)),
    "generic/hull": ("*", checker("generic/hull", "step", paper.inside_observed_hull)),
    # the statements the proofs rely on
    **PROOF_PROPERTIES,
}


def checked_claims(trace: Trace, claims: Sequence[str] | None = None) -> list[str]:
    """The registered properties whose algorithm and model the trace runs (a claim about
    rounds says nothing of an ASYNC execution), and every claim of yours (any algorithm)."""
    yours = [c for c, (alg, _) in PROPERTIES.items() if alg == "**" and (claims is None or c in claims)]
    user = trace.algorithm not in APPLIES
    if not user and (not APPLIES[trace.algorithm](trace.model) or model_variant(trace.algorithm, trace.model) is None):
        return yours
    return [
        claim
        for claim, (alg, _) in PROPERTIES.items()
        if (alg == trace.algorithm or (user and alg == "*"))
        and (claims is None or claim in claims)
        and not (trace.events is not None and claim in ROUND_CLAIMS)
    ] + yours


def violations(
    trace: Trace,
    run: Run,
    loop: LoopCheck | None,
    claims: Sequence[str] | None = None,
    records: list[MoveRecord] | None = None,
) -> list[Violation]:
    """Violations of every registered property whose algorithm and model the trace runs.

    ``run`` and ``records`` may go on past the trace's recorded steps (a lasso's
    repetitions: verify/claims/infinite.py); by default they are the trace's own.
    """
    names = checked_claims(trace, claims)
    if not names:
        return []
    if records is None:
        records = move_records(trace, run)
    out: list[Violation] = []
    for claim in names:
        out.extend(PROPERTIES[claim][1](trace, run, records, loop))
    return out
