"""The wall clock of a check: ``--budget``'s cap on one claim, the hang guards, and what they cut short.

``verify check`` and ``verify all`` bound every search by its work (random runs, Hypothesis
examples, configurations computed, z3 queries and resource units), so without ``--budget``
no clock decides anything (every search's time limit is infinite) and a check gives the
same verdicts on any machine, busy or idle; only child processes have a guard against a
hang (:data:`HANG_GUARD`). ``--budget S`` caps the whole
check of one claim (every variant, and with ``verify all`` every reading) at S seconds of
wall clock, :class:`Clock`: each search is given the time left as its limit, a child process
(the z3 case split, the synthesis, the lasso synthesis's solver) is given it as its timeout
and killed when it runs out, a proof step and the contract check are interrupted then too
(:func:`run_within`), and the steps not yet started when it has run out are not run. The
replays that decide what a cell cites (committed files, a finding being confirmed) run to
their end. A verdict that a clock cut short says so (:func:`mark`,
``CheckResult.cut_short_by``), and ``verify check`` and ``verify all`` then exit with
``EXIT_CLOCK`` unless ``--allow-clock``.
"""

from __future__ import annotations

import dataclasses
import math
import os
import re
import signal
import threading
import time
from collections.abc import Callable, Mapping
from dataclasses import dataclass, field
from types import FrameType
from typing import Any, TypeVar

from verify.claims.verdict import CheckResult, Verdict

__all__ = [
    "HANG_GUARD",
    "Clock",
    "as_clock",
    "clock_fired",
    "cut_result",
    "mark",
    "not_started",
    "run_within",
    "work_done",
]

T = TypeVar("T")

#: Seconds a child process of a check (the z3 case split, the one-round synthesis) may take
#: before it is taken for hung and killed: generous, so that a slow or busy machine never
#: reaches it (the steps take seconds on an idle one); when it fires the verdict says so.
HANG_GUARD = 600.0


@dataclass(frozen=True, slots=True)
class Clock:
    """The wall-clock cap on checking one claim: ``seconds`` from ``started`` as ``now``
    tells the time (injectable, for tests); ``seconds`` None: no cap, and the clock is
    never read."""

    seconds: float | None = None
    started: float = 0.0
    now: Callable[[], float] = field(default=time.monotonic, compare=False, repr=False)

    @classmethod
    def start(cls, seconds: float | None, now: Callable[[], float] = time.monotonic) -> Clock:
        """A cap of ``seconds`` from now (None: no cap)."""
        return cls(seconds, now() if seconds is not None else 0.0, now)

    @property
    def capped(self) -> bool:
        return self.seconds is not None

    def left(self) -> float:
        """Seconds left (infinite without a cap)."""
        if self.seconds is None:
            return math.inf
        return max(0.0, self.started + self.seconds - self.now())

    def out(self) -> bool:
        """Whether the cap has run out (never without one)."""
        return self.seconds is not None and self.left() <= 0.0

    def within(self, guard: float) -> float:
        """The timeout of a child process: its hang guard, or the time left if less."""
        return min(guard, self.left())

    def why(self) -> str:
        """Which clock stopped a step that was stopped: the cap once it has run out, else a
        hang guard (a child process that overran its own guard)."""
        if self.out():
            assert self.seconds is not None
            return f"--budget {self.seconds:g} s"
        return "a hang guard"


def as_clock(budget: Clock | float | None) -> Clock:
    """The clock of a check given its budget: a Clock as it is, seconds as a cap from now,
    None as no cap."""
    return budget if isinstance(budget, Clock) else Clock.start(budget)


class _OutOfTime(BaseException):
    """Raised in this process when a cap runs out during a step: not an Exception, so that
    no ``except Exception`` on the way takes it for an error of the step."""


#: The folders of the toolkit's own code, where a step may be interrupted (and this module,
#: where it may not).
_HERE = os.path.abspath(__file__)
_OURS = tuple(
    os.path.join(os.path.dirname(os.path.dirname(os.path.dirname(_HERE))), package) + os.sep
    for package in ("algorithms", "verify")
)
#: Seconds before the timer tries again when it fired outside the toolkit's own code.
RETRY = 0.01


def _interruptible(frame: FrameType | None) -> bool:
    """Whether an exception raised in ``frame`` would be raised at a line of the toolkit's
    own Python code: not in a solver's bindings (where a ctypes call or a ``__del__`` would
    swallow or garble it), the standard library, a robogram of yours or this module."""
    if frame is None:
        return False
    name = os.path.abspath(frame.f_code.co_filename)
    return name.startswith(_OURS) and name != _HERE


def run_within(clock: Clock, fn: Callable[..., T], *args: Any, **kwargs: Any) -> tuple[bool, T | None]:
    """``(True, fn(*args, **kwargs))``, or ``(False, None)`` when ``clock`` ran out first.

    Without a cap, ``fn`` just runs. With one, it runs in this process (so that what it
    caches, such as a proof every reading asks for again, is kept) under a real-time timer
    set to the time left. When the timer fires the step is interrupted at the next line of
    the toolkit's own code it runs (a solver call in progress ends first, and a child
    process being waited for is killed by the code that waits for it); elsewhere (in the
    solver's bindings, the standard library, a robogram of yours) the timer tries again
    every RETRY seconds. The memo tables the step would have filled stay as they were. Where
    no timer can interrupt it (not in the main thread, or no SIGALRM), the step runs to its
    end and only the steps after it are cut.
    """
    if not clock.capped:
        return True, fn(*args, **kwargs)
    left = clock.left()
    if left <= 0:
        return False, None
    usable = (
        hasattr(signal, "SIGALRM")
        and threading.current_thread() is threading.main_thread()
        and signal.getitimer(signal.ITIMER_REAL)[0] == 0  # no timer of someone else's running
    )
    if not usable:
        return True, fn(*args, **kwargs)
    armed = [True]

    def interrupt(signum: int, frame: FrameType | None) -> None:
        if not armed[0]:
            return
        if _interruptible(frame):
            armed[0] = False
            raise _OutOfTime
        signal.setitimer(signal.ITIMER_REAL, RETRY)

    previous = signal.signal(signal.SIGALRM, interrupt)
    try:
        signal.setitimer(signal.ITIMER_REAL, left)
        try:
            value = fn(*args, **kwargs)
        finally:
            armed[0] = False
            signal.setitimer(signal.ITIMER_REAL, 0)
        return True, value
    except _OutOfTime:
        return False, None
    finally:
        signal.signal(signal.SIGALRM, previous)


#: The counters of work done a search's statistics may hold (random runs, Hypothesis
#: examples, configurations computed, solver queries, split tasks finished).
WORK = ("runs", "examples", "configurations_computed", "queries", "tasks_done")


def clock_fired(stats: Mapping[str, Any]) -> bool:
    """Whether a clock stopped the search these statistics describe (or one of those
    combined in them): ``budget_exhausted``, a lasso synthesis stopped by time or with a
    query killed by its guard, a split search with tasks left undone."""
    if stats.get("budget_exhausted") is True:
        return True
    if stats.get("stopped") == "time" or (isinstance(stats.get("killed"), int) and stats["killed"] > 0):
        return True
    tasks, done = stats.get("tasks"), stats.get("tasks_done")
    if isinstance(tasks, int) and isinstance(done, int) and done < tasks:
        return True
    return any(clock_fired(v) for v in stats.values() if isinstance(v, Mapping))


def work_done(stats: Mapping[str, Any]) -> bool:
    """Whether the search these statistics describe did any work at all."""
    for k, v in stats.items():
        if isinstance(v, Mapping):
            if work_done(v):
                return True
        elif k in WORK and isinstance(v, int) and not isinstance(v, bool) and v > 0:
            return True
    return False


def mark(result: CheckResult, clock: Clock | str) -> CheckResult:
    """``result``, saying so when a clock stopped its search before its work bound
    (``clock``: the check's clock, or the words for the one that stopped it): a refutation
    or a proof stands as it is; a search that did no work at all gives no verdict (unknown,
    never "not refuted in 0 executions"); otherwise ``cut_short_by`` says which clock."""
    if result.cut_short_by is not None or not clock_fired(result.stats):
        return result
    if result.verdict in (Verdict.REFUTED, Verdict.PROVED, Verdict.PROVED_FOR_N):
        return result
    why = clock if isinstance(clock, str) else clock.why()
    if not work_done(result.stats):
        return cut_result(result.claim, result.variant, result.method, result.command, why, result.model, result.stats)
    return dataclasses.replace(result, cut_short_by=why)


def cut_result(
    claim: str,
    variant: str | None,
    method: str,
    cmd: str,
    why: str,
    model: str = "stated",
    stats: Mapping[str, Any] | None = None,
    before: str = "it did any work",
) -> CheckResult:
    """No verdict: the clock (``why``) stopped ``method`` before ``before``."""
    method = re.sub(r" \(bounded[^)]*\)", "", method)  # no verdict: not a bounded search's either
    evidence = f"the clock ({why}) stopped {method} before {before}"
    facts = {**(stats or {}), "budget_exhausted": True}
    return CheckResult(claim, variant, Verdict.UNKNOWN, method, evidence, cmd, None, facts, model, cut_short_by=why)


def not_started(claim: str, variant: str | None, cmd: str, clock: Clock, model: str = "stated") -> CheckResult:
    """No verdict: the cap ran out before this cell's checks began."""
    why = clock.why()
    evidence = f"the clock ({why}) ran out before this cell was checked"
    return CheckResult(
        claim,
        variant,
        Verdict.UNKNOWN,
        "none",
        evidence,
        cmd,
        None,
        {"budget_exhausted": True},
        model,
        cut_short_by=why,
    )
