"""The claims API: what a claim speaks of, what it is given, and how it becomes a checker.

A claim is a function that returns a violation message, or None when the claim holds. It
says what it speaks of (``about``):

- ``"configuration"``: ``claim(config)`` for every state of the execution (the initial
  one, and the one after every step or event): a tuple of exact points, robot by robot;
- ``"step"``: ``claim(step)`` for every step or event, a :class:`StepInfo` (the states
  before and after, and the Look-Compute-Move cycles completed in it);
- ``"execution"``: ``claim(execution)`` once, an :class:`ExecutionInfo` (every state,
  every completed cycle, where the robots gathered for good, the loop if there is one);
- the temporal kinds, where ``claim(config)`` returns True for a configuration that
  reaches the goal (a truth value, not a message) and only an infinite execution, a valid
  loop, can break the claim:

  - ``"eventually"``: some state reaches the goal; broken by a valid loop of which no
    state, the prefix before the loop included, reaches it;
  - ``"infinitely-often"``: the goal is reached again and again; broken by a valid loop
    whose repeated part (from the loop's start on) never reaches it, whatever the prefix did;
  - ``"eventually-always"``: from some time on every state reaches the goal (gathering is
    of this kind: gathered, and staying gathered); broken by a valid loop whose repeated
    part has a state that does not, since the loop comes back to such a state for ever.

A claim may also return several messages (a list), and an ``"execution"`` claim may say
where it fails: a pair ``(state_index, message)``. The paper's own claims are written
with this API (:mod:`verify.claims.paper`); :mod:`verify.claims.user_claims` registers
yours.
"""

from __future__ import annotations

from collections.abc import Callable
from dataclasses import dataclass
from typing import Any, TypeVar

from algorithms.geometry.point import Point
from verify.claims.records import Checker, MoveRecord, Violation
from verify.errors import UsageError
from verify.model.execution import Run
from verify.model.loops import LoopCheck
from verify.model.trace import Trace

__all__ = ["ABOUT", "TEMPORAL", "ExecutionInfo", "StepInfo", "checker", "claim"]

#: The temporal kinds: a truth value per configuration, broken only by a valid loop.
TEMPORAL = ("eventually", "infinitely-often", "eventually-always")
ABOUT = ("configuration", "step", "execution", *TEMPORAL)

F = TypeVar("F", bound=Callable[..., Any])


@dataclass(frozen=True, slots=True)
class StepInfo:
    """One step (a round) or event of an execution."""

    index: int  # counted from 1: the state after it is state ``index``
    before: tuple[Point, ...]
    after: tuple[Point, ...]
    moves: tuple[MoveRecord, ...]  # the cycles completed in it (robot, start, seen, dest, end)
    model: Any = None  # the trace's Model (scheduler, n, k, rigid, delta, agreement)


@dataclass(frozen=True, slots=True)
class ExecutionInfo:
    """A whole execution: every state, every completed cycle, gathering, the loop."""

    positions: tuple[tuple[Point, ...], ...]
    moves: tuple[MoveRecord, ...]
    gathered_at: int | None  # the first state gathered for good, or None
    loop: LoopCheck | None  # a valid loop: the execution repeats for ever from ``loop.to``
    algorithm: str
    model: Any  # the trace's Model


def claim(about: str) -> Callable[[F], F]:
    """Mark a function as a claim about ``about`` (one of ABOUT), for ``--claim MODULE:FUNCTION``.

    >>> @claim("configuration")
    ... def two_places_at_least(config):
    ...     return None if len(set(config)) >= 2 else "every robot on one point"
    >>> two_places_at_least.__verify_about__
    'configuration'
    """
    if about not in ABOUT:
        raise UsageError(f"a claim is about one of {', '.join(ABOUT)}, not {about!r}")

    def mark(fn: F) -> F:
        fn.__verify_about__ = about  # type: ignore[attr-defined]
        return fn

    return mark


def _messages(name: str, out: object, where: int | None, placed: bool) -> list[tuple[int | None, str]]:
    """A claim's answer as (state index, message) pairs; ``placed``: pairs may say where."""
    if out is None or out is False:
        return []
    if isinstance(out, str):
        return [(where, out)] if out else []
    if placed and isinstance(out, tuple) and len(out) == 2 and isinstance(out[0], int) and isinstance(out[1], str):
        return [(out[0], out[1])]
    if isinstance(out, list):
        return [m for item in out for m in _messages(name, item, where, placed)]
    kinds = "a message (str), a list of them, (state index, message)" if placed else "a message (str), a list of them"
    raise UsageError(f"claim {name} must return {kinds} or None, got {type(out).__name__}")


def _call(name: str, fn: Callable[..., object], arg: object) -> object:
    try:
        return fn(arg)
    except UsageError:
        raise
    except Exception as e:  # the user's code: report it, do not crash the tool
        raise UsageError(f"claim {name} raised {type(e).__name__}: {e}") from None


def _temporal(
    name: str, about: str, fn: Callable[..., object], positions: tuple[tuple[Point, ...], ...], start: int
) -> list[Violation]:
    """A temporal claim on a valid loop: ``positions`` are the states of the infinite
    execution read so far (the prefix, the recorded pass of the cycle and the passes the
    claims are read on), the cycle repeating for ever from state ``start``."""

    def reaches(k: int) -> bool:
        return bool(_call(name, fn, positions[k]))

    if about == "eventually":
        if not any(reaches(k) for k in range(len(positions))):
            return [Violation(name, start, "a valid loop: no state of the execution ever reaches the goal")]
    elif about == "infinitely-often":
        if not any(reaches(k) for k in range(start, len(positions))):
            return [Violation(name, start, f"a valid loop: from state {start} on the goal is never reached again")]
    else:  # eventually-always
        missed = next((k for k in range(start, len(positions)) if not reaches(k)), None)
        if missed is not None:
            return [
                Violation(
                    name,
                    missed,
                    "a valid loop: this state misses the goal, and the loop comes back to such a state for ever",
                )
            ]
    return []


def checker(name: str, about: str, fn: Callable[..., object]) -> Checker:
    """The checker of the claim ``fn`` about ``about``, reporting violations as ``name``."""
    if about not in ABOUT:
        raise UsageError(f"a claim is about one of {', '.join(ABOUT)}, not {about!r}")

    def check(trace: Trace, run: Run, records: list[MoveRecord], loop: LoopCheck | None) -> list[Violation]:
        out: list[Violation] = []
        positions = run.positions
        if about == "configuration":
            for k, config in enumerate(positions):
                out += [Violation(name, k, m) for _, m in _messages(name, _call(name, fn, config), k, False)]
        elif about == "step":
            by_step: dict[int, list[MoveRecord]] = {}
            for r in records:
                by_step.setdefault(r.step, []).append(r)
            for k in range(1, len(positions)):
                step = StepInfo(k, positions[k - 1], positions[k], tuple(by_step.get(k, ())), trace.model)
                out += [Violation(name, k, m) for _, m in _messages(name, _call(name, fn, step), k, False)]
        elif about == "execution":
            whole = ExecutionInfo(positions, tuple(records), run.gathered_at(), loop, trace.algorithm, trace.model)
            out += [Violation(name, k, m) for k, m in _messages(name, _call(name, fn, whole), None, True)]
        elif loop is not None and loop.valid:
            out += _temporal(name, about, fn, positions, loop.to)
        return out

    check.__wrapped__ = fn  # type: ignore[attr-defined]
    return check
