"""Replay a trace exactly: check every choice, recompute every state, check claims."""

from __future__ import annotations

import os
from collections.abc import Callable, Iterator, Mapping
from dataclasses import dataclass, field
from typing import Any

from algorithms.errors import FieldError
from algorithms.field import format_number
from verify.claims.infinite import DELTA_CLAIMS, Coverage, lasso_violations
from verify.claims.properties import Violation, violations
from verify.claims.registry import claims_named
from verify.errors import ToolkitError, TraceFormatError, UsageError
from verify.model.execution import Run, first_mismatch, loop_check, run_steps
from verify.model.loops import LoopCheck
from verify.model.semantics import Configuration
from verify.model.trace import Trace, encode_config, encode_field_of, one_field
from verify.model.trace_reader import read_trace
from verify.model.user_robograms import register_robogram

__all__ = ["ReplayResult", "Run", "read_for_replay", "replay", "replay_file", "replay_trace", "run_steps"]


@dataclass(frozen=True, slots=True)
class ReplayResult:
    """What replaying one file showed."""

    file: str
    valid: bool
    error: str | None = None
    steps: int = 0
    states: tuple[Configuration, ...] = ()
    gathered_at: int | None = None
    loop: LoopCheck | None = None
    expect_met: bool | None = None
    #: What one of ``steps`` is: a round ("step") or an ASYNC "event".
    unit: str = "step"
    #: Claims of the paper this execution breaks (those whose model admits it).
    violations: tuple[Violation, ...] = ()
    #: The trace replayed (None when the file could not be read as one).
    trace: Trace | None = field(default=None, compare=False, repr=False)
    #: The first state with every robot on one point, whether or not they stay there
    #: (``gathered_at`` counts only gathering for good: verify/model/gathering.py).
    met_at: int | None = None
    #: For a valid loop: how much of its infinite execution the claims were read on.
    coverage: Coverage | None = None

    def to_json(self) -> dict[str, Any]:
        fmt, declared = self._printing()
        loop: dict[str, Any] | None = None
        if self.loop is not None:
            loop = {"valid": self.loop.valid, "to": self.loop.to}
            if self.loop.valid:
                s = self.loop.similarity
                assert s is not None
                loop["never_gathers"] = self.loop.never_gathers
                loop["scale2"] = fmt(s.scale2())
                loop["similarity"] = {
                    "m": [fmt(s.ma), fmt(s.mb)],
                    "mirror": s.mirror,
                    "t": [fmt(s.tx), fmt(s.ty)],
                }
            else:
                loop["reason"] = self.loop.reason
        out = {
            "file": self.file,
            "valid": self.valid,
            "error": self.error,
            "steps": self.steps,
            "states": [encode_config(c, fmt) for c in self.states],
            "gathered_at": self.gathered_at,
            "met_at": self.met_at,
            "loop": loop,
            "expect_met": self.expect_met,
            "violations": [v.to_json() for v in self.violations],
            "infinite": self.coverage.to_json() if self.coverage is not None else None,
        }
        if declared is not None:  # the states or the loop name generators: say what they are
            out["field"] = declared
        return out

    def _printing(self) -> tuple[Callable[[Any], str], dict[str, Any] | None]:
        """How :meth:`to_json` prints numbers, in one field as a trace file does, and the
        ``field`` declaring their generators (None when all lie in Q(sqrt3)); when their
        fields are too large to combine, each is printed in its own, with no ``field``."""
        numbers = list(self._numbers())
        try:
            lift = one_field(numbers)
        except ToolkitError:
            return format_number, None
        return (lambda x: format_number(lift(x))), encode_field_of(map(lift, numbers), checked=False)

    def _numbers(self) -> Iterator[object]:
        """The numbers :meth:`to_json` writes: the states and the loop's similarity."""
        for config in self.states:
            for p in config:
                yield p.x
                yield p.y
        s = self.loop.similarity if self.loop is not None and self.loop.valid else None
        if s is not None:
            yield from (s.ma, s.mb, s.tx, s.ty, s.scale2())


def _expectations(expect: Mapping[str, Any], gathered_at: int | None, loop: LoopCheck | None) -> bool:
    actual = {
        "gathered": gathered_at is not None,
        "gathered_at": gathered_at,
        "loop_valid": loop is not None and loop.valid,
        "never_gathers": loop is not None and loop.valid and loop.never_gathers,
    }
    return all(actual[k] == v for k, v in expect.items())


def replay_trace(trace: Trace, file: str = "<trace>") -> ReplayResult:
    """Replay a decoded trace; an illegal choice or a wrong state makes it invalid."""
    try:
        run = run_steps(trace)
    except ToolkitError as e:
        return ReplayResult(file, False, str(e), trace=trace)
    try:
        return _checked_run(trace, file, run)
    except FieldError as e:  # comparing values whose fields are too large to combine
        return ReplayResult(file, False, f"the replay cannot compare its numbers exactly: {e}", trace=trace)


def _checked_run(trace: Trace, file: str, run: Run) -> ReplayResult:
    """The recorded states, the loop and the claims, checked on an execution."""
    computed = run.positions
    after = computed[1:]
    count = len(after)
    if trace.states is not None:
        bad = first_mismatch(trace.states, after)
        if bad is not None:
            return ReplayResult(file, False, bad, count, trace=trace)
    gathered_at = run.gathered_at()
    loop = loop_check(trace, run) if trace.loop is not None else None
    # A loop is itself a claim of the file: an invalid one is an unmet expectation.
    expect = dict(trace.expect or {})
    if trace.loop is not None:
        expect.setdefault("loop_valid", True)
    met = _expectations(expect, gathered_at, loop) if expect else None
    unit = "event" if trace.events is not None else "step"
    coverage = None
    if loop is not None and loop.valid:
        listed, coverage = lasso_violations(trace, run, loop)
        found = tuple(listed)
    else:
        found = tuple(violations(trace, run, loop))
    return ReplayResult(
        file, True, None, count, after, gathered_at, loop, met, unit, found, trace, run.met_at(), coverage
    )


def breaks_claim(trace: Trace, claim: str) -> tuple[LoopCheck | None, bool]:
    """What :func:`replay_trace` says of one claim, the others left out (the searches ask
    it of every lasso they close): the loop's check, and whether the claim is broken. A
    lasso is read on the passes replay reads (the claims that set how many are kept). The
    trace must record no states (the searches' traces do not)."""
    assert trace.states is None
    try:
        run = run_steps(trace)
    except ToolkitError:
        return None, False
    loop = loop_check(trace, run) if trace.loop is not None else None
    if loop is not None and loop.valid:
        found, _ = lasso_violations(trace, run, loop, [claim, *DELTA_CLAIMS])
    else:
        found = violations(trace, run, loop, [claim])
    return loop, any(v.claim == claim for v in found)


def read_for_replay(path: str | os.PathLike[str]) -> Trace:
    """Read a trace file to replay it: :func:`~verify.model.trace_reader.read_trace`, and
    the claim it names known (a TraceFormatError naming the nearest claims otherwise). A
    claim of yours, ``module:function``, passes unloaded: a file never makes the tool import
    code, and ``--claim`` (:func:`~verify.claims.user_claims.register_claim`) checks it."""
    trace = read_trace(path)
    if trace.claim is not None and ":" not in trace.claim:
        if len(trace.claim) > 100:
            raise TraceFormatError(f"unknown claim {trace.claim[:40]!r}... ({len(trace.claim):,} characters)", "claim")
        try:
            claims_named(trace.claim)
        except UsageError as e:
            raise TraceFormatError(str(e), "claim") from None
    return trace


def replay_file(path: str | os.PathLike[str]) -> ReplayResult:
    """Read, validate and replay one file; never raises for a bad file."""
    name = os.fspath(path)
    try:
        trace = read_for_replay(path)
    except ToolkitError as e:
        return ReplayResult(name, False, str(e))
    return replay_trace(trace, name)


def replay(
    source: Trace | str | os.PathLike[str], algorithm: Callable[..., object] | str | None = None
) -> ReplayResult:
    """Replay a trace (a :class:`~verify.model.trace.Trace` or a file) exactly.

    Every view, stop and frame is checked against the model, every state recomputed and
    compared with the recorded ones, a loop validated up to similarity, and every claim
    whose model admits the execution checked on it. A bad file gives an invalid result
    (``valid`` false, ``error`` says why), never an exception. ``algorithm``: your
    robogram (a function or ``"module:function"``), for traces that name it.

    >>> result = replay("counterexamples/theorem-1-8e985c382cef.json")
    >>> result.valid, result.gathered_at, result.loop.never_gathers
    (True, None, True)
    >>> [(v.claim, v.step, v.cycle) for v in result.violations if v.claim in ("lemma-6", "theorem-1")]
    [('lemma-6', 6, (6, 1)), ('theorem-1', 0, None)]
    >>> bad = replay("no-such-file.json")
    >>> bad.valid, bad.error
    (False, 'cannot read file: No such file or directory')
    """
    if algorithm is not None:
        register_robogram(algorithm)
    if isinstance(source, Trace):
        return replay_trace(source)
    return replay_file(source)
