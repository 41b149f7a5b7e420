"""Random adversaries: draw legal choices for a round from a seeded generator.

Used to simulate executions; the choices drawn are ordinary values, so a simulated run
is saved and replayed like any other trace.
"""

from __future__ import annotations

import random
from collections.abc import Sequence
from fractions import Fraction

from algorithms.field import QSqrt3, exact
from algorithms.geometry.point import Point
from algorithms.geometry.similarity import Similarity
from algorithms.registry import AlgorithmSpec
from verify.model.asynchrony import (
    ZERO,
    AsyncState,
    Cycle,
    End,
    Event,
    Look,
    MoveTo,
    apply_event,
    initial_state,
    may_end,
)
from verify.model.execution import Run
from verify.model.gathering import stays_gathered
from verify.model.model import Model
from verify.model.semantics import ONE, ORIGIN, Configuration, Move, Step, look, to_global
from verify.model.trace import Trace
from verify.model.views import aligned_view, random_view

__all__ = [
    "coincidence_stops",
    "random_event",
    "random_frame",
    "random_round",
    "random_step",
    "random_y_frame",
    "simulate",
    "simulate_async",
]

_PYTHAGOREAN = [(3, 4, 5), (5, 12, 13), (8, 15, 17), (7, 24, 25)]


def random_frame(rng: random.Random) -> Similarity:
    """An exact similarity: a 30-degree rotation or a Pythagorean one, maybe mirrored, scaled."""
    if rng.random() < 0.5:
        base = Similarity.rotation(rng.randrange(12))
        ma, mb = base.ma, base.mb
    else:
        a, b, c = rng.choice(_PYTHAGOREAN)
        ma, mb = exact(Fraction(a, c)), exact(Fraction(b, c))
    scale = exact(Fraction(rng.randint(1, 8), rng.randint(1, 8)))
    return Similarity.linear(ma * scale, mb * scale, rng.random() < 0.5)


def _random_stop(rng: random.Random, travel2: QSqrt3, model: Model) -> QSqrt3:
    """A stop in (0, 1]: 1 half the time, else a fraction that keeps the delta rule."""
    if model.rigid or rng.random() < 0.5 or not travel2:
        return ONE
    delta = model.delta
    assert delta is not None
    for _ in range(4):
        lam = exact(Fraction(rng.randint(1, 9), 10))
        if lam * lam * travel2 >= delta * delta:
            return lam
    return ONE


#: How often a random Look is shown positions on one line through the robot
#: (:func:`~verify.model.views.aligned_view`), and how often a move stops at a coincidence.
ALIGNED = 0.2
COINCIDENT = 0.25


def coincidence_stops(
    others: Sequence[Point], start: Point, dest: Point, model: Model, after: QSqrt3 = ZERO
) -> list[QSqrt3]:
    """The fractions lam in (after, 1) of the way from ``start`` to ``dest`` where the mover
    meets a coincidence with the positions ``others``: on the line through two of them, and
    under the y-axis agreement at the height or on the vertical axis of one. The adversary
    may stop a move there (the delta rule permitting); the paper's case analysis turns on
    such coincidences (a robot on another's horizontal line, or on its Go-line)."""
    vx, vy = dest.x - start.x, dest.y - start.y
    found: set[QSqrt3] = set()
    pts = sorted(set(others) - {start})
    for k, a in enumerate(pts):
        if model.agreement == "y-axis":
            if vy:
                found.add((a.y - start.y) / vy)
            if vx:
                found.add((a.x - start.x) / vx)
        for b in pts[k + 1 :]:
            ux, uy = b.x - a.x, b.y - a.y
            den = vx * uy - vy * ux
            if den:
                found.add(((a.x - start.x) * uy - (a.y - start.y) * ux) / den)
    return sorted(lam for lam in found if after < lam < ONE)


def _coincident_stop(
    rng: random.Random, others: Sequence[Point], start: Point, dest: Point, model: Model
) -> QSqrt3 | None:
    """A stop at a coincidence (:func:`coincidence_stops`) that keeps the delta rule, or None."""
    if model.rigid or rng.random() >= COINCIDENT:
        return None
    delta = model.delta
    assert delta is not None
    dx, dy = dest.x - start.x, dest.y - start.y
    travel2 = dx * dx + dy * dy
    fits = [lam for lam in coincidence_stops(others, start, dest, model) if lam * lam * travel2 >= delta * delta]
    return rng.choice(fits) if fits else None


def _view(config: Configuration, i: int, model: Model, rng: random.Random) -> tuple[int, ...]:
    """A random legal view; now and then one of positions on a line through the robot."""
    aligned = aligned_view(config, i, model, rng) if rng.random() < ALIGNED else None
    return aligned if aligned is not None else random_view(config, i, model, rng)


def random_round(
    config: Configuration, model: Model, alg: AlgorithmSpec, variant: str | None, rng: random.Random
) -> tuple[Step, Configuration]:
    """Legal random choices for one round under ``model``, and the configuration they lead
    to. The choices are legal by construction (views drawn from the legal ones, frames of
    the model's group, stops that keep the delta rule), so each robot's robogram runs once;
    replay checks every choice again."""
    n = len(config)
    if model.scheduler == "fsync":
        active = list(range(n))
    else:
        active = [i for i in range(n) if rng.random() < 0.5] or [rng.randrange(n)]
    moves = []
    new = list(config)
    still = [config[j] for j in range(n) if j not in active]
    for i in active:
        view = _view(config, i, model, rng)
        frame = None
        if rng.random() < 0.5:
            frame = random_y_frame(rng) if model.agreement == "y-axis" else random_frame(rng)
        options = alg.destinations(ORIGIN, look(config, i, view, frame), variant)
        choice = rng.randrange(len(options)) if len(options) > 1 else None
        own = config[i]
        dest = to_global(own, options[choice or 0], frame)
        dx, dy = dest.x - own.x, dest.y - own.y
        stop = _coincident_stop(rng, still, own, dest, model) or _random_stop(rng, dx * dx + dy * dy, model)
        moves.append(Move(i, view, stop, frame, choice))
        new[i] = dest if stop == 1 else Point(own.x + stop * dx, own.y + stop * dy)
    return Step(tuple(moves)), tuple(new)


def random_step(
    config: Configuration, model: Model, alg: AlgorithmSpec, variant: str | None, rng: random.Random
) -> Step:
    """Legal random choices for one round under ``model``."""
    return random_round(config, model, alg, variant, rng)[0]


def simulate(
    alg: AlgorithmSpec,
    variant: str | None,
    model: Model,
    initial: Configuration,
    rounds: int,
    seed: int,
) -> tuple[Trace, Run]:
    """A random execution of ``rounds`` rounds (fewer if it gathers), states recorded; and
    its run (what replaying it gives: the choices are legal by construction, and replay
    checks them again)."""
    rng = random.Random(seed)
    config = initial
    steps, states = [], []
    lasting = [stays_gathered(initial, alg, variant)]
    for _ in range(rounds):
        step, config = random_round(config, model, alg, variant, rng)
        steps.append(step)
        states.append(config)
        lasting.append(stays_gathered(config, alg, variant))
        if lasting[-1]:  # for good: a meeting the robots may leave goes on
            break
    trace = Trace(
        alg.id,
        variant,
        model,
        initial,
        tuple(steps),
        tuple(states),
        meta={"generator": "verify.model.adversary.simulate", "seed": seed},
    )
    return trace, Run((initial, *states), None, tuple(lasting))


#: Stop fractions the random ASYNC adversary advances to: a small set keeps the size of
#: the exact coordinates in check over long runs.
ASYNC_STOPS = tuple(exact(Fraction(k, 4)) for k in (1, 2, 3, 4))


def random_y_frame(rng: random.Random) -> Similarity:
    """A frame that keeps the y direction: positive scale, maybe mirrored in x."""
    scale = exact(Fraction(rng.randint(1, 6), rng.randint(1, 6)))
    mirror = rng.random() < 0.5
    return Similarity.linear(-scale if mirror else scale, 0, mirror)


def random_event(state: AsyncState, model: Model, alg: AlgorithmSpec, variant: str | None, rng: random.Random) -> Event:
    """One legal ASYNC event: a random robot looks, advances, or ends its cycle."""
    return _random_event(state, model, alg, variant, rng)[0]


def _random_event(
    state: AsyncState, model: Model, alg: AlgorithmSpec, variant: str | None, rng: random.Random
) -> tuple[Event, Point | None]:
    """A random legal event, and for a Look the destination it computes (global)."""
    i = rng.randrange(len(state.positions))
    cycle = state.cycles[i]
    if cycle is None:
        view = _view(state.positions, i, model, rng)
        frame = None
        if rng.random() < 0.3:
            frame = random_y_frame(rng) if model.agreement == "y-axis" else random_frame(rng)
        options = alg.destinations(ORIGIN, look(state.positions, i, view, frame), variant)
        choice = rng.randrange(len(options)) if len(options) > 1 else None
        return Look(i, view, frame, choice), to_global(state.positions[i], options[choice or 0], frame)
    if cycle.lam == 1 or (may_end(cycle, model) and rng.random() < 0.5):
        return End(i), None
    if rng.random() < COINCIDENT:
        others = [p for j, p in enumerate(state.positions) if j != i]
        met = coincidence_stops(others, cycle.start, cycle.dest, model, cycle.lam)
        if met:
            return MoveTo(i, rng.choice(met)), None
    ahead = [s for s in ASYNC_STOPS if s > cycle.lam]
    return MoveTo(i, rng.choice(ahead)), None


def simulate_async(
    alg: AlgorithmSpec,
    variant: str | None,
    model: Model,
    initial: Configuration,
    events: int,
    seed: int,
    record_states: bool = True,
) -> tuple[Trace, Run]:
    """A random ASYNC execution of ``events`` events, states recorded; and its run (what
    replaying it gives). A Look's robogram runs once: its choices are legal by
    construction, and replay checks them again."""
    rng = random.Random(seed)
    state = initial_state(initial)
    chosen, states = [], []
    positions, cycles = [state.positions], [state.cycles]
    for _ in range(events):
        event, dest = _random_event(state, model, alg, variant, rng)
        if dest is not None:
            opened = list(state.cycles)
            opened[event.robot] = Cycle(state.positions[event.robot], dest, ZERO)
            state = AsyncState(state.positions, tuple(opened))
        else:
            state = apply_event(state, event, alg, variant, model)
        chosen.append(event)
        if record_states:
            states.append(state.positions)
        positions.append(state.positions)
        cycles.append(state.cycles)
    trace = Trace(
        alg.id,
        variant,
        model,
        initial,
        (),
        tuple(states) if record_states else None,
        meta={"generator": "verify.model.adversary.simulate_async", "seed": seed},
        events=tuple(chosen),
    )
    lasting = tuple(stays_gathered(p, alg, variant, c) for p, c in zip(positions, cycles, strict=True))
    return trace, Run(tuple(positions), tuple(cycles), lasting)
