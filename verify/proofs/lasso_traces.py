"""A solver's model of a lasso pattern as a trace, and the pattern in words.

The lasso synthesis (:mod:`verify.proofs.lasso_synthesis`) hands over the model's values
as the child process reported them (:mod:`verify.proofs.lasso_solver_child`), the pattern
(each round's active robots and their :class:`~verify.proofs.lasso_patterns.Choice`), and
the closing robot map. Here the values become exact numbers in one field
(:mod:`verify.proofs.lasso_values`), C0 and the rounds become a
:class:`~verify.model.trace.Trace` with ``loop = Loop(0, robot_map)``, and the trace is
replayed exactly: only a valid, never-gathering loop is returned.
"""

from __future__ import annotations

import dataclasses
from collections.abc import Mapping, Sequence
from fractions import Fraction
from typing import Any

from algorithms.algebraic import Algebraic
from algorithms.field import QSqrt3, exact
from algorithms.geometry.point import Point
from algorithms.geometry.similarity import Similarity
from verify.claims.replay import ReplayResult, replay_trace
from verify.model.execution import run_steps
from verify.model.model import Model
from verify.model.semantics import Move, Step
from verify.model.trace import Loop, Trace, encode_field
from verify.proofs.lasso_patterns import Choice
from verify.proofs.lasso_values import common_presentation, real_root, root_in_interval
from verify.proofs.symbolic import Path, Poly

__all__ = ["GATHERING_CLAIMS", "describe", "exact_values", "field_text", "lasso_trace"]

#: The claim a never-gathering lasso breaks, per algorithm (users' robograms: generic/gathers).
GATHERING_CLAIMS = {"golines": "theorem-2", "gather42": "theorem-1"}
#: A mirrored frame: the robot's x axis points the other way (y kept).
MIRRORED = Similarity(exact(-1), exact(0), True, exact(0), exact(0))

Number = QSqrt3 | Algebraic


def exact_values(raw: Mapping[str, list[Any]]) -> dict[str, Number]:
    """The child's model values as exact numbers (the solver's polynomial factored, its
    root isolated by Sturm counts); ValueError for a value of another kind."""
    out: dict[str, Number] = {}
    for name, data in raw.items():
        kind = data[0]
        if kind == "q":
            out[name] = exact(Fraction(int(data[1]), int(data[2])))
        elif kind == "z3-root":
            out[name] = real_root([int(c) for c in data[1]], int(data[2]))
        elif kind == "cvc5-root":
            out[name] = root_in_interval([Fraction(c) for c in data[1]], Fraction(data[2]), Fraction(data[3]))
        else:
            raise ValueError(f"a model value the synthesis cannot read: {data!r:.80}")
    return out


def _number(term: Any, values: Mapping[str, Number]) -> Number:
    """A coordinate term of C0 (a rational constant, its negation, or a model variable)."""
    import z3

    if z3.is_rational_value(term):
        return exact(Fraction(term.numerator_as_long(), term.denominator_as_long()))
    if z3.is_app_of(term, z3.Z3_OP_UMINUS):
        return -_number(term.arg(0), values)
    return values[str(term)]


def lasso_trace(
    algorithm: str,
    variant: str | None,
    model: Model,
    p0: Sequence[int],
    pos0: Mapping[int, tuple[Any, Any]],
    rounds: Sequence[Mapping[int, Choice]],
    robot_map: Sequence[int],
    raw: Mapping[str, list[Any]],
) -> tuple[Trace, ReplayResult] | None:
    """The trace of a lasso pattern with the model's values, if it replays exactly as a
    valid loop that never gathers. ``pos0``: the z3 terms of each block of C0; the stop of
    robot r in round t is the value ``lam{t}_{r}``; the closing scale ``s`` (or ``ma``) is
    the generator the numbers are written in when it serves."""
    values = exact_values(raw)
    names = sorted(values, key=lambda nm: (nm not in ("s", "ma"), nm))
    presented = dict(zip(names, common_presentation([values[nm] for nm in names]), strict=True))
    spots = {b: Point(_number(x, presented), _number(y, presented)) for b, (x, y) in pos0.items()}  # type: ignore[arg-type]
    steps = []
    for t, chosen in enumerate(rounds):
        moves = []
        for r in sorted(chosen):
            ch = chosen[r]
            stop = presented[f"lam{t}_{r}"] if ch.short else exact(1)
            pick = ch.choice if ch.ndest > 1 else None
            moves.append(Move(r, ch.view.robots, stop, MIRRORED if ch.mirrored else None, pick))  # type: ignore[arg-type]
        steps.append(Step(tuple(moves)))
    trace = Trace(
        algorithm,
        variant,
        model,
        tuple(spots[b] for b in p0),
        tuple(steps),
        loop=Loop(0, tuple(robot_map)),
        claim=GATHERING_CLAIMS.get(algorithm, "generic/gathers"),
        expect={"never_gathers": True},
        meta={
            "title": f"z3 synthesized a lasso of {len(rounds)} round(s) that never gathers",
            "found_by": "verify.proofs.lasso_synthesis",
        },
    )
    if any(ch.short for chosen in rounds for ch in chosen.values()):
        trace = _scaled_for_delta(trace)
    result = replay_trace(trace)
    if result.valid and result.loop is not None and result.loop.valid and result.loop.never_gathers:
        return trace, result
    return None


def _scaled_for_delta(trace: Trace) -> Trace:
    """The trace scaled up by the least power of 2 that makes every short stop travel at
    least delta (the solver worked in a normalised unit); each robot's frame is scaled
    down as much when the robogram tells the two apart, so that it sees what it saw."""
    delta = trace.model.delta
    assert delta is not None
    run = run_steps(trace)
    least = min(
        (run.positions[t][mv.robot].x - run.positions[t + 1][mv.robot].x) ** 2
        + (run.positions[t][mv.robot].y - run.positions[t + 1][mv.robot].y) ** 2
        for t, step in enumerate(trace.steps)
        for mv in step.moves
        if mv.stop != 1
    )
    f = 1
    while least * f * f < delta * delta:
        f *= 2
    if f == 1:
        return trace
    big = dataclasses.replace(trace, initial=tuple(Point(p.x * f, p.y * f) for p in trace.initial))
    result = replay_trace(big)
    if result.valid and result.loop is not None and result.loop.valid:
        return big
    inv = exact(Fraction(1, f))
    steps = []
    for step in trace.steps:
        moves = []
        for mv in step.moves:
            base = mv.frame or Similarity.identity()
            frame = Similarity(base.ma * inv, base.mb * inv, base.mirror, exact(0), exact(0))
            moves.append(dataclasses.replace(mv, frame=frame))
        steps.append(Step(tuple(moves)))
    return dataclasses.replace(big, steps=tuple(steps))


def _named(p: Poly) -> str:
    """A path's polynomial with the variables named as the robot perceives them: x1, y1
    the first position it is shown (in its frame, its own position at the origin)."""
    return str(Poly({(0, 0, *m): c for m, c in p.terms.items()}, p.nvars + 2, None))


def _relation(holds: bool, relation: str) -> str:
    return relation if holds else {"==": "!=", "<": ">=", "<=": ">"}[relation]


def describe(
    paths: Mapping[int, Sequence[Path]],
    p0: Sequence[int],
    normalisation: str,
    rounds: Sequence[Mapping[int, Choice]],
    robot_map: Sequence[int],
    mirror: bool,
) -> tuple[str, ...]:
    """The pattern in words: one line per robot and round (its view, path, branch
    conditions and destination, in its frame), then the closing."""
    n = len(p0)
    lines = [f"C0 coincidences {tuple(p0)}, frame fixed by the first robot off robot 0 at {normalisation}"]
    for t, chosen in enumerate(rounds):
        for r in range(n):
            if r not in chosen:
                lines.append(f"round {t + 1}, robot {r}: idle")
                continue
            ch = chosen[r]
            options = paths[len(ch.view.seen)]
            path = options[ch.path]
            conds = " and ".join(f"{_named(c.poly)} {_relation(c.holds, c.relation)} 0" for c in path.conditions)
            d = path.destinations[ch.choice]
            lines.append(
                f"round {t + 1}, robot {r}: sees robots {list(ch.view.robots)}"
                + (", mirrored frame" if ch.mirrored else "")
                + f"; path {ch.path} of {len(options)} ({conds or 'no branch'}); destination {ch.choice + 1} of "
                f"{ch.ndest}, ({_named(d.x)}, {_named(d.y)}) in its frame"  # type: ignore[arg-type]
                 + (", stops short" if ch.short else "")
            )
    how = "mirrored" if mirror else "not mirrored"
    lines.append(f"closing: robot i's role passes to robot_map[i] = {list(robot_map)}, {how}")
    return tuple(lines)


def field_text(trace: Trace) -> str | None:
    """The generators a file of the trace declares, in words (None: all in Q(sqrt3))."""
    declared = encode_field(trace)
    if declared is None:
        return None
    return "; ".join(
        f"{g['name']}: the root of {g['minimal_polynomial']} in [{g['interval'][0]}, {g['interval'][1]}]"
        for g in declared["generators"]
    )
