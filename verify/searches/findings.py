"""Saving findings: a counterexample is replayed before it is written, then written once."""

from __future__ import annotations

import contextlib
import dataclasses
import hashlib
import json
import re
from collections.abc import Sequence
from pathlib import Path

from algorithms.algebraic_text import canonical_text
from verify.claims.replay import replay_trace
from verify.errors import TraceFormatError
from verify.files import write_json_atomic
from verify.model.semantics import Configuration
from verify.model.trace import Trace, encode_trace
from verify.searches.explore import canonical_key

__all__ = ["canonical_form", "finding_name", "save_finding"]


def canonical_form(trace: Trace, states: Sequence[Configuration]) -> dict[str, object]:
    """What two equivalent findings share: the algorithm, its variant, the model, the
    claim, and the execution as the sequence of its configurations, each in the exact
    canonical form modulo the model's frame group and robot relabelling
    (:func:`verify.explore.canonical_key`; a number outside Q(sqrt3) written by its minimal
    polynomial and root, which no field presentation changes), with the loop's target. The same execution
    in another frame, scale or labelling has the same form."""
    data = encode_trace(trace)
    shapes = [
        [[canonical_text(x), canonical_text(y), c] for x, y, c in canonical_key(config, trace.model.agreement)]
        for config in (trace.initial, *states)
    ]
    return {
        "algorithm": data["algorithm"],
        "variant": data.get("variant"),
        "model": data["model"],
        "claim": trace.claim,
        "unit": "event" if trace.events is not None else "step",
        "shapes": shapes,
        "loop_to": trace.loop.to if trace.loop is not None else None,
    }


def finding_name(trace: Trace, states: Sequence[Configuration] | None = None) -> str:
    """``<claim>-<hash>.json``: the hash is of the execution's canonical form, so an
    equivalent finding gets the same name and is not saved twice."""
    if states is None:
        states = replay_trace(trace).states
    form = canonical_form(trace, states)
    digest = hashlib.sha256(json.dumps(form, sort_keys=True).encode()).hexdigest()[:12]
    claim = re.sub(r"[^a-z0-9.-]+", "-", (trace.claim or "execution").lower()).strip("-")
    return f"{claim}-{digest}.json"


def save_finding(trace: Trace, folder: str | Path) -> Path:
    """Replay ``trace`` (it must be valid and meet its expectation), record its states,
    and write it under ``folder``. A file of the same name (an equivalent execution) is
    kept as it is. A folder the system refuses to write is a
    :class:`~verify.errors.FileWriteError` naming the file."""
    result = replay_trace(trace)
    if not result.valid:
        raise TraceFormatError(f"refusing to save an invalid trace: {result.error}")
    if result.expect_met is False:
        raise TraceFormatError("refusing to save a trace whose expectation is not met")
    recorded = dataclasses.replace(trace, states=result.states)
    path = Path(folder) / finding_name(recorded, result.states)
    if not path.exists():
        with contextlib.suppress(FileExistsError):  # saved meanwhile by another run: the same execution
            write_json_atomic(path, encode_trace(recorded))
    return path
