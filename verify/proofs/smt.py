"""Exact proofs with z3 and cvc5 of the paper's finite combinatorial statements about 4 points.

The discrete choices (which side of each triangle is longest, which triangle each robot
is shown) are enumerated here in Python; each query is one small conjunction of
linear constraints over the six squared distances d_ij of four points, treated as free
positive reals. That is a relaxation: every real configuration of four points gives one
such assignment, so "unsat for every choice" proves the statement for all point sets.

Each query is an SMT-LIB 2 script decided by both solvers (verify/proofs/solvers.py). The
proof runs in a child process that is killed at its deadline (z3 can overrun its
own timeout), with a fresh solver per query.

Lemma 4's split is about longest sides; it is about the robogram only through the premise
that each robot goes to the midpoint of the longest side of the triangle it is shown. That
premise is decided from the robogram's own code (verify/proofs/code_premises.py), and the
verdict (verify/verdicts/proved.py, ``smt_check``) is "proved" only when both are.
"""

from __future__ import annotations

import itertools
import multiprocessing as mp
import time
from collections.abc import Callable
from dataclasses import dataclass
from typing import Any

from verify.processes import quiet_child
from verify.proofs.solvers import SOLVERS, Decision, decide, summary

__all__ = ["PROOFS", "SmtOutcome", "lemma2", "lemma4_scalene", "run_with_deadline"]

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
    #: The queries of a proof, as SMT-LIB 2 scripts (each must be unsat), and each
    #: solver's answers to them.
    queries_text: tuple[str, ...] = ()
    decisions: tuple[Decision, ...] = ()


Choice = tuple[tuple[int, int], ...]  # the longest side of each of the 4 triangles


def _name(s: tuple[int, int]) -> str:
    return f"d{s[0]}{s[1]}"


def query_text(choice: Choice, covers: str) -> str:
    """One case of the split as an SMT-LIB 2 script: the squared distances as free positive
    reals, each triangle's chosen side strictly longest and its other two sides unequal."""
    lines = [f"; {line}" for line in covers.splitlines()]
    lines += ["; expected: unsat", "(set-logic QF_LRA)"]
    lines += [f"(declare-const {_name(s)} Real)" for s in SEGMENTS]
    lines += [f"(assert (> {_name(s)} 0))" for s in SEGMENTS]
    for t, side in zip(TRIANGLES, choice, strict=True):
        a, b = [_name(s) for s in _sides(t) if s != side]
        lines.append(f"(assert (and (> {_name(side)} {a}) (> {_name(side)} {b}) (not (= {a} {b}))))")
    lines.append("(check-sat)")
    return "\n".join(lines) + "\n"


def _covers(choice: Choice, what: str, n: int, total: int) -> str:
    sides = ", ".join(f"{''.join(map(str, t))}: {_name(side)}" for t, side in zip(TRIANGLES, choice, strict=True))
    return f"{what}, case {n} of {total}\nthe longest side of each triangle (no isosceles triangle): {sides}"


def _z3_model(text: str) -> dict[str, str]:
    import z3

    solver = z3.Solver()
    solver.from_string(text)
    solver.check()
    m = solver.model()
    return {str(k): str(m[k]) for k in m.decls()}


def _solve(choices: list[Choice], what: str = "the case split") -> SmtOutcome:
    """One query per choice of the longest side of each triangle, decided by z3 and cvc5."""
    t0 = time.perf_counter()
    texts = [query_text(c, _covers(c, what, n, len(choices))) for n, c in enumerate(choices, start=1)]
    decisions = []
    for n, text in enumerate(texts, start=1):
        d = Decision({s: decide(text, s) for s in SOLVERS})
        decisions.append(d)
        answers = set(d.answers.values())
        if answers == {"sat"} or d.answers["z3"] == "sat" and "unsat" not in answers:
            return SmtOutcome("sat", n, time.perf_counter() - t0, "a choice is satisfiable", _z3_model(text))
        if "sat" in answers and "unsat" in answers:
            return SmtOutcome("unknown", n, time.perf_counter() - t0, f"the solvers disagree on query {n}: {d.answers}")
        if not d.unsat:
            return SmtOutcome("unknown", n, time.perf_counter() - t0, f"neither solver decided query {n}: {d.answers}")
    seconds = time.perf_counter() - t0
    return SmtOutcome("proved", len(choices), seconds, summary(decisions), None, tuple(texts), tuple(decisions))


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
    quiet_child()
    choices = _lemma2_choices() if kind == "lemma-2" else _lemma4_choices()
    what = "Lemma 2" if kind == "lemma-2" else "Lemma 4 under the hypothesis of Lemma 3's proof"
    queue.put(_solve(choices, what))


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

#: claim method -> (its prover, the statement proved, what the case split covers)
PROOFS: dict[str, tuple[Prover, str, str]] = {
    "smt:lemma-2": (
        lemma2,
        "four points with no isosceles or equilateral triangle have at most 3 distinct longest lines",
        "every choice of the longest side of each of the 4 triangles giving 4 distinct longest lines",
    ),
    "smt:lemma-4/scalene": (
        lemma4_scalene,
        "four points with no isosceles or equilateral triangle: whatever triangle (containing itself) each robot "
        "is shown, two robots go to the midpoint of the same longest side",
        "every choice of the longest side of each of the 4 triangles for which some assignment of shown "
        "triangles gives the 4 robots 4 different longest sides",
    ),
}
