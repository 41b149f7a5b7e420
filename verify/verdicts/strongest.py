"""The strongest committed evidence for a cell, and every reading its file refutes.

A cell is (claim, variant of the algorithm's text, reading of the model). Every committed
file of the claim's algorithm is replayed under the cell's reading (the same adversary
choices, verify/claims/reinterpret.py); the files that break the claim there are ranked:

1. one that also breaks the claim under the intended reading of the algorithm (when the
   claim is checked under one), then one that breaks it under the most readings;
2. one that needs no degenerate coincidence (verify/claims/degenerate.py);
3. the shortest; then a file written for that very reading (no flags to replay it);
   then the file name, so the choice never depends on the order files are found in.

The readings a file refutes are each re-checked by replay, never assumed.
"""

from __future__ import annotations

import functools
import os
from dataclasses import dataclass
from pathlib import Path

from verify.claims.degenerate import degeneracy
from verify.claims.readings import readings
from verify.claims.registry import Claim
from verify.claims.reinterpret import as_reading, own_reading
from verify.claims.replay import replay_trace
from verify.errors import ToolkitError
from verify.files import trace_files
from verify.model.execution import run_steps
from verify.model.trace import Trace
from verify.model.trace_reader import read_trace
from verify.project import relative

__all__ = [
    "Cell",
    "Reread",
    "Strongest",
    "cached_trace",
    "read_cached",
    "reread",
    "refuted_readings",
    "strongest",
    "replay_command",
]

#: (variant of the algorithm's text, reading of the model)
Cell = tuple[str | None, str]


@dataclass(frozen=True, slots=True)
class Reread:
    """A file replayed under one reading: each claim it breaks, with where and how."""

    length: int  # steps or events recorded
    unit: str
    #: claim -> (step, detail, the coincidence it leans on or None)
    broken: dict[str, tuple[int | None, str, str | None]]


def _variant(claim: Claim, variant: str | None) -> str | None:
    return variant if variant is not None else (claim.variants[0] if claim.variants else None)


def cells(claim: Claim) -> list[Cell]:
    """Every (variant, reading) the claim is checked under."""
    return [(v, r) for v in (claim.variants or (None,)) for r in readings(claim)]


def reread(path: str, variant: str | None, reading: str) -> Reread | None:
    """``path`` replayed under (variant, reading); None if it is no legal execution there."""
    st = os.stat(path)
    return _reread(path, st.st_size, st.st_mtime_ns, variant, reading)


@functools.lru_cache(maxsize=8192)
def _reread(path: str, size: int, mtime_ns: int, variant: str | None, reading: str) -> Reread | None:
    own = read_cached(path, size, mtime_ns)
    if own is None:
        return None
    try:
        trace = as_reading(own, variant, reading)
    except ToolkitError:
        return None
    if trace is None:
        return None
    result = replay_trace(trace)
    if not result.valid:
        return None
    run = run_steps(trace)
    broken: dict[str, tuple[int | None, str, str | None]] = {}
    for v in result.violations:
        if v.claim not in broken:
            broken[v.claim] = (v.step, v.detail, degeneracy(trace, run, v))
    return Reread(result.steps, result.unit, broken)


def cached_trace(path: str) -> Trace | None:
    """The file's trace (read once while the file is unchanged), or None if it is none."""
    st = os.stat(path)
    return read_cached(path, st.st_size, st.st_mtime_ns)


@functools.lru_cache(maxsize=4096)
def read_cached(path: str, size: int, mtime_ns: int) -> Trace | None:
    try:
        return read_trace(path)
    except ToolkitError:
        return None


def refuted_readings(path: str, claim: Claim) -> list[Cell]:
    """Every cell of the claim that the file breaks, each re-checked by replay."""
    out = []
    for v, r in cells(claim):
        got = reread(path, _variant(claim, v), r)
        if got is not None and claim.id in got.broken:
            out.append((v, r))
    return out


@dataclass(frozen=True, slots=True)
class Strongest:
    """The evidence cited for a cell: the file, its replay there, and why it was chosen."""

    path: str
    cell: Cell
    step: int | None
    unit: str
    detail: str
    refutes: tuple[Cell, ...]
    reasons: str
    own: bool  # the file is written for this very cell (replays without flags)
    candidates: int


def _is_own(trace: Trace, claim: Claim, cell: Cell) -> bool:
    variant, reading = own_reading(trace)
    return (_variant(claim, variant), reading) == (_variant(claim, cell[0]), cell[1])


def strongest(claim: Claim, variant: str | None, reading: str, folder: Path) -> Strongest | None:
    """The strongest file of ``folder`` refuting the cell (claim, variant, reading), or None."""
    cell: Cell = (variant, reading)
    intended = any(v.startswith("intended") for v in claim.variants)
    ranked = []
    for p in trace_files(folder):
        path = str(p)
        trace = cached_trace(path)
        if trace is None or trace.algorithm != claim.algorithm:
            continue
        here = reread(path, _variant(claim, variant), reading)
        if here is None or claim.id not in here.broken:
            continue
        refutes = tuple(refuted_readings(path, claim))
        breaks_intended = any((v or "").startswith("intended") for v, _ in refutes)
        step, detail, coincidence = here.broken[claim.id]
        own = _is_own(trace, claim, cell)
        key = (intended and not breaks_intended, coincidence is not None, -len(refutes), here.length, not own, p.name)
        ranked.append((key, path, here, step, detail, coincidence, refutes, own, breaks_intended))
    if not ranked:
        return None
    ranked.sort(key=lambda x: x[0])
    _, path, here, step, detail, coincidence, refutes, own, breaks_intended = ranked[0]
    why = []
    if intended:
        why.append("breaks the intended reading too" if breaks_intended else "breaks no intended reading")
    why.append(f"refutes {len(refutes)} of {len(cells(claim))} readings")
    why.append(f"leans on {coincidence}" if coincidence else "no degenerate coincidence")
    why.append(f"{here.length} {here.unit}{'s' if here.length != 1 else ''}")
    reasons = f"strongest of {len(ranked)} file(s): " + ", ".join(why)
    return Strongest(path, cell, step, here.unit, detail, refutes, reasons, own, len(ranked))


def replay_command(claim: Claim, found: Strongest) -> str:
    """The command that replays the cited file under the cell's reading."""
    relative_path = relative(found.path)
    if found.own:
        return f"verify replay {relative_path}"
    trace = cached_trace(found.path)
    flags = ""
    if trace is not None:
        variant, reading = found.cell
        own_variant, own_model = own_reading(trace)
        if _variant(claim, variant) != _variant(claim, own_variant):
            flags += f" --variant {_variant(claim, variant)}"
        if reading != own_model:
            flags += f" --model {reading}"
    return f"verify replay {relative_path}{flags}"
