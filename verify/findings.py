"""Saving findings: a counterexample is replayed before it is written, then written once."""

from __future__ import annotations

import dataclasses
import hashlib
import json
import re
from pathlib import Path

from verify.errors import TraceFormatError
from verify.replay import replay_trace
from verify.trace import Trace, encode_trace, write_json_atomic

__all__ = ["finding_name", "save_finding"]


def finding_name(trace: Trace) -> str:
    """``<claim>-<hash>.json``: the hash covers the algorithm, model, initial state and steps."""
    data = encode_trace(trace)
    key = {k: data[k] for k in ("algorithm", "model", "initial", "steps", "events", "loop") if k in data}
    digest = hashlib.sha256(json.dumps(key, sort_keys=True).encode()).hexdigest()[:12]
    claim = re.sub(r"[^a-z0-9.-]+", "-", (trace.claim or "execution").lower()).strip("-")
    return f"{claim}-{digest}.json"


def save_finding(trace: Trace, folder: str | Path) -> Path:
    """Replay ``trace`` (it must be valid and meet its expectation), record its states,
    and write it under ``folder``. A file of the same name (the same execution) is kept."""
    result = replay_trace(trace)
    if not result.valid:
        raise TraceFormatError(f"refusing to save an invalid trace: {result.error}")
    if result.expect_met is False:
        raise TraceFormatError("refusing to save a trace whose expectation is not met")
    recorded = dataclasses.replace(trace, states=result.states)
    path = Path(folder) / finding_name(recorded)
    if not path.exists():
        write_json_atomic(path, encode_trace(recorded))
    return path
