"""The claims API: what a claim speaks of, what it is given, and how it becomes a checker.

A claim is a function that returns a violation message, or None when the claim holds. It
says what it speaks of (``about``):

- ``"configuration"``: ``claim(config)`` for every state of the execution (the initial
  one, and the one after every step or event): a tuple of exact points, robot by robot;
- ``"step"``: ``claim(step)`` for every step or event, a :class:`StepInfo` (the states
  before and after, and the Look-Compute-Move cycles completed in it);
- ``"execution"``: ``claim(execution)`` once, an :class:`ExecutionInfo` (every state,
  every completed cycle, where the robots gathered for good, the loop if there is one);
- ``"eventually"``: ``claim(config)`` returns True for a configuration that reaches the
  goal (for this kind a truth value, not a message); broken by a valid loop in which no
  state from the loop's start on reaches it: an infinite execution that never does.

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

__all__ = ["ABOUT", "ExecutionInfo", "StepInfo", "checker", "claim"]

ABOUT = ("configuration", "step", "execution", "eventually")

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
        elif (
            loop is not None and loop.valid and not any(bool(_call(name, fn, c)) for c in positions[loop.to :])
        ):  # eventually: a valid loop that never reaches the goal
            out.append(Violation(name, loop.to, "a valid loop: the execution never reaches the goal"))
        return out

    check.__wrapped__ = fn  # type: ignore[attr-defined]
    return check
