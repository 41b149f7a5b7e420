"""One execution read under another reading: another variant of the algorithm's text, or
another reading of the model (docs/model.md).

The adversary's choices (views, stops, frames, activations) stay what the file says; the
robots compute with the other variant, the model checks every choice under the other
reading, and the states are recomputed. A round-based execution is also an ASYNC one
(each round's Looks, then its moves, then its Ends); an ASYNC one is no round-based one.
Whatever the other reading forbids (a partial stop under rigid moves, a view it does not
allow) makes the replay invalid, never a refutation.
"""

from __future__ import annotations

import dataclasses

from algorithms.registry import get_algorithm
from verify.claims.readings import MODEL_VARIANTS, model_variant, reading_model
from verify.errors import UsageError, did_you_mean
from verify.model.trace import Trace, rounds_as_events

__all__ = ["as_reading", "own_reading"]


def own_reading(trace: Trace) -> tuple[str | None, str | None]:
    """(variant, model reading) the trace itself is written for."""
    return trace.variant, model_variant(trace.algorithm, trace.model)


def as_reading(trace: Trace, variant: str | None = None, reading: str | None = None) -> Trace | None:
    """The same execution under ``variant`` and/or model ``reading`` (None: keep the
    trace's own); None when the reading has no such execution (ASYNC events as rounds).

    Raises UsageError for a variant or reading the trace's algorithm does not have. The
    file's own ``expect`` is about its own reading and is dropped.
    """
    out = trace if variant is None and reading is None else dataclasses.replace(trace, expect=None)
    if variant is not None:
        names = list(get_algorithm(trace.algorithm).variants)
        if variant not in names:
            raise UsageError(
                f"{trace.algorithm} has no variant {variant!r}{did_you_mean(variant, names)} "
                f"(variants: {', '.join(names)})"
            )
        out = dataclasses.replace(out, variant=variant, states=None)
    if reading is not None:
        readings = MODEL_VARIANTS.get(trace.algorithm)
        if readings is None:
            raise UsageError(f"the readings of the model are those of the paper's algorithms, not {trace.algorithm}")
        if reading not in readings:
            raise UsageError(
                f"no reading {reading!r}{did_you_mean(reading, list(readings))} (readings: {', '.join(readings)})"
            )
        target = readings[reading]
        scheduler = target[0]
        if out.events is not None and scheduler != "async":
            return None
        if scheduler == "async" and out.events is None:
            out = rounds_as_events(out, target[1])
        out = dataclasses.replace(out, model=reading_model(out.model, target), states=None)
    return out
