"""Executing a trace: every choice checked, the state after every step or event kept."""

from __future__ import annotations

from collections.abc import Iterable
from dataclasses import dataclass

from algorithms.field import MAX_NUMBER_CHARS, QSqrt3, format_number
from algorithms.registry import get_algorithm
from verify.errors import IllegalChoice
from verify.model.asynchrony import Cycle, End, apply_event, initial_state
from verify.model.gathering import is_meeting, stays_gathered
from verify.model.loops import LoopCheck, check_loop
from verify.model.semantics import Configuration, apply_step
from verify.model.trace import Trace

__all__ = ["Run", "first_mismatch", "loop_check", "run_steps"]


@dataclass(frozen=True, slots=True)
class Run:
    """An executed trace: the state after every step or event (index 0 = initial)."""

    positions: tuple[Configuration, ...]
    #: ASYNC only: the open cycle of each robot after every event.
    cycles: tuple[tuple[Cycle | None, ...], ...] | None = None
    #: Whether each state is gathered for good (verify/model/gathering.py), not only a meeting;
    #: empty when not computed (then :meth:`gathered_at` finds none).
    gathered: tuple[bool, ...] = ()

    def gathered_at(self) -> int | None:
        """The first state gathered for good (the robots never leave it), or None."""
        return next((k for k, g in enumerate(self.gathered) if g), None)

    def met_at(self) -> int | None:
        """The first state with every robot on one point, gathered or not."""
        return next((k for k, c in enumerate(self.positions) if is_meeting(c)), None)


#: A computed coordinate whose rational parts need more bits than this could not be
#: written to a trace file (numbers there have at most MAX_NUMBER_CHARS characters), so a
#: replay stops there: a hostile file cannot make its numbers grow without bound.
MAX_BITS = 4 * MAX_NUMBER_CHARS


def _too_big(x: object) -> bool:
    """Whether no trace file could hold the coordinate: a QSqrt3 whose parts need more than
    MAX_BITS bits; a value of another field whose coefficients (in powers of the field's
    theta, :meth:`~algorithms.algebraic.Algebraic.bits`) do and whose printed form, in the
    field's generators, is longer than MAX_NUMBER_CHARS (printed only then: it is rare)."""
    if x.bits() <= MAX_BITS:  # type: ignore[attr-defined]
        return False
    return type(x) is QSqrt3 or len(format_number(x)) > MAX_NUMBER_CHARS  # type: ignore[arg-type]


def _bounded(points: Configuration, robots: Iterable[int]) -> None:
    for i in robots:
        p = points[i]
        if _too_big(p.x) or _too_big(p.y):
            raise IllegalChoice(
                f"robot {i}'s position needs numbers of more than {MAX_BITS} bits; "
                "no trace file can record such an execution"
            )


def run_steps(trace: Trace) -> Run:
    """Execute the trace's steps or events, checking every choice against the model.

    Raises IllegalChoice, naming the step or event, at the first choice the model forbids.
    """
    alg = get_algorithm(trace.algorithm)
    if trace.events is not None:
        state = initial_state(trace.initial)
        positions, cycles = [state.positions], [state.cycles]
        for x, event in enumerate(trace.events):
            try:
                state = apply_event(state, event, alg, trace.variant, trace.model)
                _bounded(state.positions, (event.robot,))
            except IllegalChoice as e:
                raise IllegalChoice(str(e), f"events[{x}]") from None
            positions.append(state.positions)
            cycles.append(state.cycles)
        lasting = tuple(stays_gathered(p, alg, trace.variant, c) for p, c in zip(positions, cycles, strict=True))
        return Run(tuple(positions), tuple(cycles), lasting)
    config = trace.initial
    states = [config]
    for x, step in enumerate(trace.steps):
        try:
            config = apply_step(config, step, alg, trace.variant, trace.model).config
            _bounded(config, (m.robot for m in step.moves))
        except IllegalChoice as e:
            raise IllegalChoice(str(e), f"steps[{x}]") from None
        states.append(config)
    return Run(tuple(states), None, tuple(stays_gathered(c, alg, trace.variant) for c in states))


def first_mismatch(recorded: tuple[Configuration, ...], computed: tuple[Configuration, ...]) -> str | None:
    """Where recorded states differ from the computed ones (one line), or None."""
    if len(recorded) != len(computed):
        return f"states: the file lists {len(recorded)} states, the replay makes {len(computed)}"
    for k, (a, b) in enumerate(zip(recorded, computed, strict=True)):
        for i, (p, q) in enumerate(zip(a, b, strict=True)):
            if p != q:
                return f"states[{k}][{i}]: the file says {p}, the replay computes {q}"
    return None


def loop_check(trace: Trace, run: Run) -> LoopCheck:
    """Validate the trace's loop against its run."""
    assert trace.loop is not None
    to, robot_map = trace.loop.to, trace.loop.robot_map
    if run.cycles is None:
        repeated = trace.steps[to:]
        acting = {m.robot for st in repeated for m in st.moves}
        partial = any(m.stop != 1 for st in repeated for m in st.moves)
    else:
        assert trace.events is not None
        acting, partial = set(), False
        for x in range(to, len(trace.events)):
            event = trace.events[x]
            if isinstance(event, End):
                acting.add(event.robot)
                c = run.cycles[x][event.robot]
                partial = partial or (c is not None and c.lam != 1 and c.dest != c.start)
    return check_loop(
        run.positions,
        to,
        robot_map,
        trace.model,
        acting=acting,
        partial=partial,
        cycles=run.cycles,
        gathered=run.gathered,
    )
