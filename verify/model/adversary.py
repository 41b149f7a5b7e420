"""Random adversaries: draw legal choices for a round from a seeded generator.

Used to simulate executions; the choices drawn are ordinary values, so a simulated run
is saved and replayed like any other trace.
"""

from __future__ import annotations

import random
from fractions import Fraction

from algorithms.field import QSqrt3, exact
from algorithms.geometry.similarity import Similarity
from algorithms.registry import AlgorithmSpec
from verify.model.asynchrony import AsyncState, End, Event, Look, MoveTo, apply_event, initial_state, may_end
from verify.model.gathering import stays_gathered
from verify.model.model import Model
from verify.model.semantics import ONE, Configuration, Move, Step, apply_step, compute, observe
from verify.model.trace import Trace
from verify.model.views import random_view

__all__ = ["random_event", "random_frame", "random_step", "random_y_frame", "simulate", "simulate_async"]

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


def random_step(
    config: Configuration, model: Model, alg: AlgorithmSpec, variant: str | None, rng: random.Random
) -> Step:
    """Legal random choices for one round under ``model``."""
    n = len(config)
    if model.scheduler == "fsync":
        active = list(range(n))
    else:
        active = [i for i in range(n) if rng.random() < 0.5] or [rng.randrange(n)]
    moves = []
    for i in active:
        view = random_view(config, i, model, rng)
        frame = None
        if rng.random() < 0.5:
            frame = random_y_frame(rng) if model.agreement == "y-axis" else random_frame(rng)
        _, own, others = observe(config, i, view, frame, model)
        options = alg.destinations(own, others, variant)
        choice = rng.randrange(len(options)) if len(options) > 1 else None
        probe = Move(i, view, ONE, frame, choice)
        dest = compute(config, probe, alg, variant, model)
        dx, dy = dest.x - config[i].x, dest.y - config[i].y
        stop = _random_stop(rng, dx * dx + dy * dy, model)
        moves.append(Move(i, view, stop, frame, choice))
    return Step(tuple(moves))


def simulate(
    alg: AlgorithmSpec,
    variant: str | None,
    model: Model,
    initial: Configuration,
    rounds: int,
    seed: int,
) -> Trace:
    """A random execution of ``rounds`` rounds (fewer if it gathers), states recorded."""
    rng = random.Random(seed)
    config = initial
    steps, states = [], []
    for _ in range(rounds):
        step = random_step(config, model, alg, variant, rng)
        config = apply_step(config, step, alg, variant, model).config
        steps.append(step)
        states.append(config)
        if stays_gathered(config, alg, variant):  # for good: a meeting the robots may leave goes on
            break
    return Trace(
        alg.id,
        variant,
        model,
        initial,
        tuple(steps),
        tuple(states),
        meta={"generator": "verify.model.adversary.simulate", "seed": seed},
    )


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
    i = rng.randrange(len(state.positions))
    cycle = state.cycles[i]
    if cycle is None:
        view = random_view(state.positions, i, model, rng)
        frame = None
        if rng.random() < 0.3:
            frame = random_y_frame(rng) if model.agreement == "y-axis" else random_frame(rng)
        _, own, others = observe(state.positions, i, view, frame, model)
        options = alg.destinations(own, others, variant)
        return Look(i, view, frame, rng.randrange(len(options)) if len(options) > 1 else None)
    if cycle.lam == 1 or (may_end(cycle, model) and rng.random() < 0.5):
        return End(i)
    ahead = [s for s in ASYNC_STOPS if s > cycle.lam]
    return MoveTo(i, rng.choice(ahead))


def simulate_async(
    alg: AlgorithmSpec,
    variant: str | None,
    model: Model,
    initial: Configuration,
    events: int,
    seed: int,
    record_states: bool = True,
) -> Trace:
    """A random ASYNC execution of ``events`` events, states recorded."""
    rng = random.Random(seed)
    state = initial_state(initial)
    chosen, states = [], []
    for _ in range(events):
        event = random_event(state, model, alg, variant, rng)
        state = apply_event(state, event, alg, variant, model)
        chosen.append(event)
        if record_states:
            states.append(state.positions)
    return Trace(
        alg.id,
        variant,
        model,
        initial,
        (),
        tuple(states) if record_states else None,
        meta={"generator": "verify.model.adversary.simulate_async", "seed": seed},
        events=tuple(chosen),
    )
