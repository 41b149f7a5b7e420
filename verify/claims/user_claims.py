"""Claims of yours: a property of executions, checked by replay and by every search.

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

For a valid loop the states and cycles go on past the recorded ones, as many passes of the
cycle as the built-in claims are read on (verify/claims/infinite.py); a property that is
invariant under similarities is decided by them. Numbers are exact (``QSqrt3``), and the
points are those the built-in claims get (``algorithms.geometry.Point``). A claim applies
to every algorithm, the paper's and yours. ``docs/your-claims.md`` has examples.
"""

from __future__ import annotations

import re
from collections.abc import Callable, Sequence
from dataclasses import dataclass
from typing import Any, TypeVar

from algorithms.geometry.point import Point
from verify.claims.breaks import EVENTUAL
from verify.claims.claim import Claim
from verify.claims.properties import PROPERTIES
from verify.claims.records import MoveRecord, Violation
from verify.claims.registry import USER_CLAIMS
from verify.errors import UsageError
from verify.model.execution import Run
from verify.model.loops import LoopCheck
from verify.model.trace import Trace
from verify.model.user_robograms import import_function

__all__ = ["ABOUT", "USER_CLAIMS", "ExecutionInfo", "StepInfo", "claim", "load_user_claim", "register_claim"]

ABOUT = ("configuration", "step", "execution", "eventually")

_NAME = re.compile(r"[A-Za-z_][A-Za-z0-9_./-]*(:[A-Za-z_][A-Za-z0-9_./-]*)?")

F = TypeVar("F", bound=Callable[..., Any])


@dataclass(frozen=True, slots=True)
class StepInfo:
    """One step (a round) or event of an execution."""

    index: int  # counted from 1: the state after it is state ``index``
    before: tuple[Point, ...]
    after: tuple[Point, ...]
    moves: tuple[MoveRecord, ...]  # the cycles completed in it (robot, start, seen, dest, end)


@dataclass(frozen=True, slots=True)
class ExecutionInfo:
    """A whole execution: every state, every completed cycle, gathering, the loop."""

    positions: tuple[tuple[Point, ...], ...]
    moves: tuple[MoveRecord, ...]
    gathered_at: int | None  # the first state gathered for good, or None
    loop: LoopCheck | None  # a valid loop: the execution repeats for ever from ``loop.to``
    algorithm: str
    model: object  # the trace's Model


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


def _message(name: str, out: object) -> str | None:
    if out is None or out is False:
        return None
    if isinstance(out, str):
        return out or None
    raise UsageError(f"claim {name} must return a message (str) or None, got {type(out).__name__}")


def _call(name: str, fn: Callable[..., object], arg: object) -> object:
    try:
        return fn(arg)
    except UsageError:
        raise
    except Exception as e:  # the user's code: report it, do not crash the tool
        raise UsageError(f"claim {name} raised {type(e).__name__}: {e}") from None


def _checker(name: str, about: str, fn: Callable[..., object]):  # type: ignore[no-untyped-def]
    def check(trace: Trace, run: Run, records: list[MoveRecord], loop: LoopCheck | None) -> list[Violation]:
        out: list[Violation] = []
        if about == "configuration":
            for k, config in enumerate(run.positions):
                msg = _message(name, _call(name, fn, config))
                if msg:
                    out.append(Violation(name, k, msg))
        elif about == "step":
            for k in range(1, len(run.positions)):
                moves = tuple(r for r in records if r.step == k)
                step = StepInfo(k, run.positions[k - 1], run.positions[k], moves)
                msg = _message(name, _call(name, fn, step))
                if msg:
                    out.append(Violation(name, k, msg))
        elif about == "execution":
            whole = ExecutionInfo(run.positions, tuple(records), run.gathered_at(), loop, trace.algorithm, trace.model)
            msg = _message(name, _call(name, fn, whole))
            if msg:
                out.append(Violation(name, None, msg))
        elif loop is not None and loop.valid:  # eventually: a loop that never reaches the goal
            reached = [bool(_call(name, fn, config)) for config in run.positions[loop.to :]]
            if not any(reached):
                out.append(Violation(name, loop.to, "a valid loop: the execution never reaches the goal"))
        return out

    return check


def register_claim(fn: Callable[..., object] | str, about: str | None = None, name: str | None = None) -> str:
    """Make a claim of yours known to replay and to every search; returns its id.

    ``fn``: the claim function, or a ``"module:function"`` string as ``--claim`` takes;
    ``about``: what it speaks of (one of ABOUT; default: what :func:`claim` marked);
    ``name``: its id (default ``module:function``). Registering an id again replaces it.

    >>> def apart(config):
    ...     return None if len(set(config)) == len(config) else "two robots on one point"
    >>> register_claim(apart, "configuration", "mine:apart")
    'mine:apart'
    """
    if isinstance(fn, str):
        if name is not None:
            raise UsageError("a module:function claim is known by that name; leave out name")
        return load_user_claim(fn, about)
    if not callable(fn):
        raise UsageError(f"a claim is a function or a 'module:function' string, got {type(fn).__name__}")
    about = about or getattr(fn, "__verify_about__", None)
    if about not in ABOUT:
        raise UsageError(
            f"say what the claim speaks of: about= one of {', '.join(ABOUT)} (or mark it with @verify.claim)"
        )
    if name is None:
        name = f"{getattr(fn, '__module__', '') or ''}:{getattr(fn, '__name__', '')}"
    if not _NAME.fullmatch(name):
        raise UsageError(f"a claim's name is a dotted name or module:function, got {name!r}; pass name=")
    if name in PROPERTIES and name not in USER_CLAIMS:
        raise UsageError(f"{name!r} is a claim of the toolkit; give yours another name")
    doc = (getattr(fn, "__doc__", None) or "").strip().splitlines()
    words = doc[0] if doc else f"your claim {name}"
    USER_CLAIMS[name] = Claim(name, "your claim", words, words, "*", (), "the model you give", "search")
    PROPERTIES[name] = ("**", _checker(name, about, fn))
    if about in ("eventually", "execution"):
        EVENTUAL.add(name)
    else:
        EVENTUAL.discard(name)
    return name


def load_user_claim(spec: str, about: str | None = None) -> str:
    """Import ``module:function`` (from the current folder or the installed packages) and
    register it as a claim with that id."""
    fn, _ = import_function(spec, "--claim", "examples.claims:apart")
    return register_claim(fn, about, spec)


def user_claims(names: Sequence[str]) -> list[Claim]:
    """The registered claims of yours with these ids."""
    return [USER_CLAIMS[n] for n in names]
