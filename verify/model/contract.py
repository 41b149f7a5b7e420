"""The robogram contract, checked before any verdict: anonymous robots, oblivious robots.

A robogram is a function of one observation: the robot's own point and the points it sees.
Robots are anonymous, so the answer may not depend on the order in which the others are
listed; robots are oblivious, so it may not depend on anything kept from an earlier call.
A robogram of yours that breaks either would make verdicts that mean nothing (a finding
that does not replay, a proof of a function other than the one searched), so it is refused
in one line before any check:

- **order**: every permutation of the observed points for up to four of them (a seeded
  sample of permutations beyond), on a fixed sample of observations
  (:data:`SAMPLE_SHAPES`: collinear ones with a 2:1 ratio, isosceles, equilateral and
  30-60-90 triangles, a 3-4-5 triangle, co-located points, coordinates in Q(sqrt3) and
  rationals with large numerators and denominators);
- **state**: the same sample answered by a fresh interpreter (``robogram_child.py``, which
  imports the robogram and the number kernel only), asked in the reverse order, and
  compared answer by answer with this process's answers; a robogram registered from Python
  that no fresh interpreter can import (``fn.__module__`` is ``__main__``, or not
  importable) gets the order check and a repeated call only, and the check says so.

Every call of a robogram of yours during a search still checks its own observation in
reverse and once again (verify/model/user_robograms.py).
"""

from __future__ import annotations

import importlib.util
import itertools
import json
import random
import subprocess
import sys
from collections.abc import Callable, Sequence
from fractions import Fraction
from pathlib import Path

from algorithms.algebraic_text import canonical_text
from algorithms.field import SQRT3, QSqrt3, exact, format_number
from algorithms.geometry.point import Point
from verify.errors import UsageError
from verify.processes import fresh_environment

__all__ = ["SAMPLE_SHAPES", "check_contract", "importable", "sample_observations"]

Answer = object  # a sorted list of destinations as text pairs, or ("raised", name)
Robogram = Callable[[Point, tuple[Point, ...], str | None], object]

CHILD = Path(__file__).with_name("robogram_child.py")
#: Seconds a fresh interpreter may take for the whole sample (a guard, not a bound of work).
CHILD_GUARD = 120.0


def _p(x: object, y: object) -> Point:
    return Point(exact(x) if not isinstance(x, QSqrt3) else x, exact(y) if not isinstance(y, QSqrt3) else y)


def _big(rng: random.Random) -> QSqrt3:
    return exact(Fraction(rng.randint(-(10**12), 10**12), rng.randint(1, 10**9)))


def _shapes() -> dict[str, list[Point]]:
    rng = random.Random("robogram contract")
    half = Fraction(1, 2)
    return {
        "collinear 2:1": [_p(0, 0), _p(2, 0), _p(3, 0), _p(-1, 0), _p(6, 0)],
        "isosceles": [_p(0, 0), _p(-1, 0), _p(1, 0), _p(0, 3), _p(0, -3)],
        "equilateral": [_p(0, 0), _p(2, 0), Point(exact(1), SQRT3), Point(exact(1), SQRT3 / 3), _p(1, -1)],
        "30-60-90": [_p(0, 0), _p(1, 0), Point(exact(0), SQRT3), Point(exact(half), SQRT3 / 2), _p(2, 2)],
        "3-4-5": [_p(0, 0), _p(3, 0), _p(0, 4), _p(3, 4), _p(-3, -4)],
        "co-located": [_p(1, 1), _p(1, 1), _p(0, 0), _p(0, 0), _p(2, 5)],
        "large numbers": [Point(_big(rng), _big(rng)) for _ in range(5)],
        "Q(sqrt3)": [Point(exact(rng.randint(-9, 9)) + SQRT3 * rng.randint(-9, 9) / 7, SQRT3 * k) for k in range(5)],
    }


#: The names of the shapes the sample is built from.
SAMPLE_SHAPES = tuple(_shapes())


def sample_observations(sizes: Sequence[int] = (1, 2, 3, 4)) -> list[tuple[Point, tuple[Point, ...]]]:
    """The fixed sample: from each shape, each of three points as the robot, shown each
    number in ``sizes`` (at most 4) of the others."""
    out: list[tuple[Point, tuple[Point, ...]]] = []
    for pts in _shapes().values():
        for i, own in enumerate(pts[:3]):
            rest = tuple(p for j, p in enumerate(pts) if j != i)
            out.extend((own, rest[:m]) for m in sorted(set(sizes)) if 1 <= m <= len(rest))
    return out


def _answer(fn: Robogram, own: Point, others: tuple[Point, ...]) -> Answer:
    try:
        got = fn(own, others, None)
    except Exception as e:  # the robogram's own failure is an answer like any other
        return ["raised", type(e).__name__]
    got = (got,) if isinstance(got, Point) else tuple(got)  # type: ignore[arg-type]
    try:
        return [list(pair) for pair in sorted({(canonical_text(p.x), canonical_text(p.y)) for p in got})]
    except Exception:  # not exact points: the per-call check refuses them with its own message
        return ["raised", "not exact points"]


def _orders(n: int, rng: random.Random) -> list[tuple[int, ...]]:
    if n <= 4:
        return list(itertools.permutations(range(n)))[1:]
    perms = {tuple(range(n))[::-1], tuple(range(1, n)) + (0,)}
    while len(perms) < 8:
        order = list(range(n))
        rng.shuffle(order)
        perms.add(tuple(order))
    return sorted(perms - {tuple(range(n))})


def _show(own: Point, others: Sequence[Point]) -> str:
    return f"at {own} shown [{', '.join(str(p) for p in others)}]"


def _text(obs: tuple[Point, tuple[Point, ...]]) -> list[object]:
    own, others = obs
    return [[format_number(own.x), format_number(own.y)], [[format_number(p.x), format_number(p.y)] for p in others]]


def importable(spec: str) -> bool:
    """Whether a fresh interpreter (started here, with this import path) finds the module of
    ``module:function``."""
    module = spec.split(":", 1)[0]
    if module == "__main__":
        return False
    try:
        return importlib.util.find_spec(module) is not None
    except (ImportError, ValueError):
        return False


def _fresh_answers(spec: str, sample: list[tuple[Point, tuple[Point, ...]]]) -> list[Answer]:
    """The answers of a fresh interpreter, asked in the reverse order."""
    env = fresh_environment()
    data = json.dumps([_text(o) for o in reversed(sample)])
    try:
        done = subprocess.run(
            [sys.executable, str(CHILD), spec, str(Path.cwd())],
            input=data,
            capture_output=True,
            text=True,
            env=env,
            timeout=CHILD_GUARD,
        )
    except subprocess.TimeoutExpired:
        raise UsageError(
            f"{spec}: a fresh interpreter did not answer the contract's sample within {CHILD_GUARD:g} s"
        ) from None
    if done.returncode != 0:
        last = (done.stderr.strip().splitlines() or ["no message"])[-1]
        raise UsageError(f"{spec}: a fresh interpreter could not run it for the contract check: {last}")
    answers = json.loads(done.stdout)
    return list(reversed(answers))


#: (id, the function itself: held, so that no other function takes its id, sizes) -> words.
_CHECKED: dict[tuple[str, object, tuple[int, ...]], str] = {}


def check_contract(spec: str, fn: Robogram, sizes: Sequence[int], importable_as: str | None = None) -> str:
    """Refuse (UsageError, one line) a robogram whose answers depend on the order of the
    points it sees or on earlier calls, on observations of the ``sizes`` its model can
    show; return what was checked, in words. ``importable_as``: the module:function a fresh
    interpreter imports it by (None: it cannot be, and is asked again here instead)."""
    key = (spec, fn, tuple(sorted(set(sizes))))
    if key in _CHECKED:
        return _CHECKED[key]
    rng = random.Random(f"contract/{spec}")
    sample = sample_observations(sizes)
    here = []
    for own, others in sample:
        first = _answer(fn, own, others)
        here.append(first)
        repeat = _answer(fn, own, others)  # asked twice in a row: an oblivious robot answers alike
        if repeat != first:
            raise UsageError(
                f"{spec} answers one observation twice differently (robots are oblivious: no state): "
                f"{_show(own, others)} it answers {first}, then {repeat}"
            )
        for order in _orders(len(others), rng):
            shown = tuple(others[i] for i in order)
            other = _answer(fn, own, shown)
            if other != first:
                again = _answer(fn, own, others)  # the same order again: state, not order, if it differs
                if again != first:
                    raise UsageError(
                        f"{spec} answers one observation twice differently (robots are oblivious: no state): "
                        f"{_show(own, others)} it answers {first}, then {again}"
                    )
                raise UsageError(
                    f"{spec} depends on the order of the robots it sees (they are anonymous): {_show(own, others)} "
                    f"it answers {first}, {_show(own, shown)} {other}"
                )
    fresh = importable_as is not None and importable(importable_as)
    if fresh:
        assert importable_as is not None
        there = _fresh_answers(importable_as, sample)
        why, where = "keeps state between calls (robots are oblivious)", "here and {b} in a fresh interpreter"
        how = "the same answers from a fresh interpreter"
    else:  # asked again here, in the reverse order
        there = [_answer(fn, own, others) for own, others in reversed(sample)][::-1]
        why, where = "answers one observation twice differently (robots are oblivious: no state)", "then {b}"
        how = "the same answers asked again (registered in this process only: no fresh interpreter can import it)"
    for (own, others), a, b in zip(sample, here, there, strict=True):
        if a != b:
            raise UsageError(f"{spec} {why}: {_show(own, others)} it answers {a} " + where.format(b=b))
    words = f"the contract checked on {len(sample)} observations: every order of the points seen, and {how}"
    _CHECKED[key] = words
    return words
