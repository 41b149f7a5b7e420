"""Exact proofs with z3 of the paper's finite combinatorial statements about 4 points.

The discrete choices (which side of each triangle is longest, which triangle each robot
is shown) are enumerated here in Python; each z3 query is one small conjunction of
linear constraints over the six squared distances d_ij of four points, treated as free
positive reals. That is a relaxation: every real configuration of four points gives one
such assignment, so "unsat for every choice" proves the statement for all point sets.

Each solve runs in a child process that is killed at its deadline (z3 can overrun its
own timeout), with a fresh solver per query.
"""

from __future__ import annotations

import itertools
import multiprocessing as mp
import time
from collections.abc import Callable
from dataclasses import dataclass
from typing import Any

from verify.errors import ToolkitError

__all__ = ["SmtOutcome", "lemma2", "lemma4_scalene", "run_with_deadline"]

POINTS = range(4)
SEGMENTS = [(0, 1), (0, 2), (0, 3), (1, 2), (1, 3), (2, 3)]
TRIANGLES = [(0, 1, 2), (0, 1, 3), (0, 2, 3), (1, 2, 3)]


def _sides(t: tuple[int, int, int]) -> list[tuple[int, int]]:
    a, b, c = t
    return [(a, b), (a, c), (b, c)]


@dataclass(frozen=True, slots=True)
class SmtOutcome:
    """``proved`` when every query was unsat; ``counterexample`` holds a model if one was sat."""

    status: str  # "proved", "sat", "unknown"
    queries: int
    seconds: float
    detail: str
    model: dict[str, str] | None = None


def _z3() -> Any:
    try:
        import z3
    except ImportError:  # pragma: no cover - depends on the installation
        raise ToolkitError("z3 is not installed: pip install z3-solver") from None
    return z3


Choice = tuple[tuple[int, int], ...]  # the longest side of each of the 4 triangles


def _solve(choices: list[Choice]) -> SmtOutcome:
    """One query per choice of the longest side of each triangle: is it realisable?"""
    z3 = _z3()
    t0 = time.perf_counter()
    d = {s: z3.Real(f"d{s[0]}{s[1]}") for s in SEGMENTS}
    for n, longest in enumerate(choices, start=1):
        solver = z3.Solver()
        solver.add(*[d[s] > 0 for s in SEGMENTS])
        for t, side in zip(TRIANGLES, longest, strict=True):
            others = [s for s in _sides(t) if s != side]
            solver.add(d[side] > d[others[0]], d[side] > d[others[1]])
            solver.add(d[others[0]] != d[others[1]])  # no isosceles triangle
        result = solver.check()
        if result == z3.sat:
            m = solver.model()
            return SmtOutcome(
                "sat",
                n,
                time.perf_counter() - t0,
                "a choice is satisfiable",
                {str(k): str(m[k]) for k in m.decls()},
            )
        if result != z3.unsat:
            return SmtOutcome("unknown", n, time.perf_counter() - t0, f"z3 answered {result}")
    return SmtOutcome("proved", len(choices), time.perf_counter() - t0, "every query unsat")


def _lemma2_choices() -> list[Choice]:
    """Longest-side choices of the four triangles that give four distinct longest lines."""
    out: list[Choice] = []
    for longest in itertools.product(*[_sides(t) for t in TRIANGLES]):
        if len(set(longest)) == 4:
            out.append(longest)
    return out


def _lemma4_choices() -> list[Choice]:
    """Longest-side choices for which some assignment of triangles to robots (each robot
    shown a triangle containing itself) gives the four robots four different longest
    lines, i.e. four different destinations."""
    out: list[Choice] = []
    for longest in itertools.product(*[_sides(t) for t in TRIANGLES]):
        side_of = dict(zip(TRIANGLES, longest, strict=True))
        for shown in itertools.product(*[[t for t in TRIANGLES if r in t] for r in POINTS]):
            if len({side_of[t] for t in shown}) == 4:
                out.append(longest)
                break
    return out


def _worker(kind: str, queue: Any) -> None:
    choices = _lemma2_choices() if kind == "lemma-2" else _lemma4_choices()
    queue.put(_solve(choices))


def run_with_deadline(kind: str, seconds: float) -> SmtOutcome:
    """Run a proof in a child process, killed at the deadline."""
    ctx = mp.get_context("fork")
    queue = ctx.Queue()
    proc = ctx.Process(target=_worker, args=(kind, queue), daemon=True)
    t0 = time.perf_counter()
    proc.start()
    proc.join(seconds)
    if proc.is_alive():
        proc.kill()
        proc.join()
        return SmtOutcome("unknown", 0, time.perf_counter() - t0, f"timeout after {seconds:g} s")
    try:
        return queue.get(timeout=5)  # type: ignore[no-any-return]
    except Exception:
        return SmtOutcome("unknown", 0, time.perf_counter() - t0, f"solver process exited ({proc.exitcode})")


def lemma2(seconds: float = 60) -> SmtOutcome:
    """Lemma 2: four points with no isosceles triangle have at most 3 distinct longest lines."""
    return run_with_deadline("lemma-2", seconds)


def lemma4_scalene(seconds: float = 60) -> SmtOutcome:
    """Lemma 4 with the hypothesis of Lemma 3's proof (no isosceles or equilateral triangle):
    whatever triangles the robots are shown, two of them go to the same midpoint."""
    return run_with_deadline("lemma-4/scalene", seconds)


Prover = Callable[[float], SmtOutcome]
