"""The paper's simulator (Section 7): seeded rounds of a random adversary, exact or float.

One *step* is what the paper's ``GatheringSystem`` does at each step: a nonempty subset
of the robots is activated (every robot under FSYNC; under SSYNC each robot with
probability 1/2, or one robot at random if none was drawn); each active robot draws its
K uniformly from the model's range, is shown a random legal view of that size of the
current configuration, computes with the robogram in the global axes, picks uniformly
among several allowed destinations, and moves towards its destination by delta,
rounded up to the next 1/1024 of its way (the whole way when it is nearer than delta,
or in a rigid model). All active robots look at the same configuration, so a step is an
SSYNC (or FSYNC) round of :mod:`verify.semantics`.

Exact mode (the default) performs every step with :func:`verify.semantics.apply_step`, so
the run is a :class:`~verify.trace.Trace` that ``verify replay`` re-executes exactly.
Float mode runs the *same robogram code* over Python floats (the algorithms' float
number kind), for large sweeps and plots; it never decides a verdict and its runs are
not traces. :func:`float_divergence` replays an exact run's choices in floats and counts
the decisions the float arithmetic takes differently.
"""

from __future__ import annotations

import math
import random
from collections.abc import Callable, Sequence
from dataclasses import dataclass, field
from fractions import Fraction
from typing import Any

from algorithms.field import exact
from algorithms.geometry.constructive import convex_hull
from algorithms.geometry.point import Point
from algorithms.registry import AlgorithmSpec
from verify.errors import UsageError
from verify.model.model import Model
from verify.model.semantics import Configuration, Move, Step, apply_step, observe
from verify.model.trace import FLOAT_RUN_FORMAT, Trace
from verify.model.views import random_view, shown_candidates

__all__ = [
    "FLOAT_RUN_FORMAT",
    "MODES",
    "STOP_GRID",
    "Divergence",
    "SimulationRun",
    "float_divergence",
    "float_run_json",
    "hull_area",
    "measures",
    "simulate_steps",
    "to_float",
]

#: "exact" decides; "float" screens.
MODES = ("exact", "float")
#: A partial move stops at a multiple of 1/STOP_GRID of the robot's way.
STOP_GRID = 1024


def to_float(config: Sequence[Point]) -> tuple[Point, ...]:
    """The nearest float point of each exact point."""
    return tuple(Point(float(p.x), float(p.y)) for p in config)  # type: ignore[arg-type]


def hull_area(config: Sequence[Point]) -> Any:
    """Area of the convex hull (exact for exact points): half the shoelace sum."""
    hull = convex_hull(config)
    if len(hull) < 3:
        return 0 * config[0].x
    total = 0 * config[0].x
    for a, b in zip(hull, hull[1:] + hull[:1], strict=True):
        total = total + (a.x * b.y - a.y * b.x)
    return total / 2


def measures(config: Sequence[Point]) -> tuple[float, float]:
    """(horizontal width max x - min x, vertical span max y - min y), as floats."""
    xs = [p.x for p in config]
    ys = [p.y for p in config]
    return float(max(xs) - min(xs)), float(max(ys) - min(ys))


@dataclass(frozen=True, slots=True)
class SimulationRun:
    """A simulated execution: its choices, the measures after each step, and (exact) a trace.

    ``widths[t]`` and ``heights[t]`` are the horizontal width and vertical span after t
    steps (index 0: the initial configuration). ``choices[t]`` lists, for step t + 1, each
    active robot as (robot, view, choice, stop numerator over STOP_GRID): the adversary's
    decisions, comparable between modes.
    """

    mode: str
    algorithm: str
    variant: str | None
    model: Model
    seed: int
    initial: Configuration
    widths: tuple[float, ...]
    heights: tuple[float, ...]
    choices: tuple[tuple[tuple[int, tuple[int, ...], int | None, int], ...], ...]
    #: Configurations after each step (index 0 initial), when recorded.
    states: tuple[Configuration, ...] | None = None
    #: The replayable exact execution (exact mode only).
    trace: Trace | None = None
    meta: dict[str, Any] = field(default_factory=dict)

    @property
    def steps(self) -> int:
        return len(self.choices)

    def activations(self, steps: int | None) -> int | None:
        """Robot activations (Look-Compute-Move cycles) in the first ``steps`` steps."""
        return None if steps is None else sum(len(s) for s in self.choices[:steps])

    def first_below(self, threshold: float, which: str) -> int | None:
        """The first step count after which the measure is below ``threshold`` (None: never)."""
        series = self.widths if which == "horizontal" else self.heights
        return next((t for t, v in enumerate(series) if v < threshold), None)


def _view(config: Configuration, i: int, model: Model, rng: random.Random) -> tuple[int, ...]:
    """K drawn uniformly from the model's range, then a random view of that size."""
    if model.view_rule not in ("others", "k-counts-self", "own-point"):
        return random_view(config, i, model, rng)
    where = shown_candidates(config, i, model)
    k = rng.randint(*model.k)
    size = min(k - 1 if model.view_rule == "k-counts-self" else k, len(where))
    chosen = rng.sample(sorted(where), size)
    return tuple(sorted(rng.choice(where[p]) for p in chosen))


def _stop_units(d2: Any, model: Model, is_exact: bool) -> int:
    """Where a move stops, in 1/STOP_GRID of the way: delta travelled, rounded up."""
    if model.rigid or not d2:
        return STOP_GRID
    delta = model.delta
    assert delta is not None
    if d2 <= delta * delta if is_exact else float(d2) <= float(delta) ** 2:
        return STOP_GRID
    units = min(STOP_GRID, math.ceil(float(delta) / math.sqrt(float(d2)) * STOP_GRID))
    if is_exact:  # the float estimate may be short of delta by a rounding: fix it exactly
        while units < STOP_GRID and exact(Fraction(units, STOP_GRID)) ** 2 * d2 < delta * delta:
            units += 1
    return units


def _active(n: int, model: Model, rng: random.Random) -> list[int]:
    if model.scheduler == "fsync":
        return list(range(n))
    return [i for i in range(n) if rng.random() < 0.5] or [rng.randrange(n)]


def _local(config: Configuration, i: int, view: tuple[int, ...]) -> tuple[Point, tuple[Point, ...]]:
    """What robot i sees in the global axes with its origin at itself (float mode)."""
    own = config[i]
    ox, oy = own.x, own.y
    return Point(0.0, 0.0), tuple(  # type: ignore[arg-type]
        Point(config[j].x - ox, config[j].y - oy) for j in view if config[j] != own
    )


def simulate_steps(
    alg: AlgorithmSpec,
    variant: str | None,
    model: Model,
    initial: Configuration,
    steps: int,
    seed: int,
    mode: str = "exact",
    stop_when: Callable[[Configuration], bool] | None = None,
    record_states: bool = False,
    on_step: Callable[[int], None] | None = None,
) -> SimulationRun:
    """Run up to ``steps`` steps of the paper's simulator (fewer if ``stop_when`` holds).

    ``initial`` is exact; in float mode it is converted once. The model's scheduler must
    be "fsync" or "ssync" (a step is a round).
    """
    if mode not in MODES:
        raise UsageError(f"mode must be one of {', '.join(MODES)}, got {mode!r}")
    if model.scheduler not in ("fsync", "ssync"):
        raise UsageError(f"the paper's simulator runs rounds (fsync, ssync), not {model.scheduler!r}")
    if len(initial) != model.n:
        raise UsageError(f"the model has n = {model.n} robots, the initial configuration {len(initial)}")
    is_exact = mode == "exact"
    robogram = alg.robogram if is_exact else alg.float_robogram
    if robogram is None:
        raise UsageError(f"algorithm {alg.id!r} has no float mode")
    rng = random.Random(seed)
    config: Configuration = initial if is_exact else to_float(initial)
    n = len(config)
    w0, h0 = measures(config)
    widths, heights = [w0], [h0]
    states = [config]
    choices: list[tuple[tuple[int, tuple[int, ...], int | None, int], ...]] = []
    moves_done: list[Step] = []
    for t in range(steps):
        if stop_when is not None and stop_when(config):
            break
        picked = []
        moves = []
        new = list(config)
        for i in _active(n, model, rng):
            view = _view(config, i, model, rng)
            if is_exact:
                _, own_l, others = observe(config, i, view, None, model)
            else:
                own_l, others = _local(config, i, view)
            options = robogram(own_l, others, variant)
            choice = rng.randrange(len(options)) if len(options) > 1 else None
            d = options[choice or 0]
            dx, dy = d.x - own_l.x, d.y - own_l.y
            units = _stop_units(dx * dx + dy * dy, model, is_exact)
            picked.append((i, view, choice, units))
            if is_exact:
                moves.append(Move(i, view, exact(Fraction(units, STOP_GRID)), None, choice))
            else:
                lam = units / STOP_GRID
                own = config[i]
                new[i] = Point(own.x + lam * dx, own.y + lam * dy)
        if is_exact:
            step = Step(tuple(moves))
            config = apply_step(config, step, alg, variant, model).config
            moves_done.append(step)
        else:
            config = tuple(new)
        choices.append(tuple(picked))
        w, h = measures(config)
        widths.append(w)
        heights.append(h)
        if record_states or is_exact:
            states.append(config)
        if on_step is not None:
            on_step(t + 1)
    trace = None
    meta = {
        "generator": "verify.experiments.simulation.simulate_steps",
        "seed": seed,
        "mode": mode,
        "stop_grid": STOP_GRID,
    }
    if is_exact:
        trace = Trace(alg.id, variant, model, initial, tuple(moves_done), tuple(states[1:]), meta=dict(meta))
    return SimulationRun(
        mode,
        alg.id,
        variant,
        model,
        seed,
        initial,
        tuple(widths),
        tuple(heights),
        tuple(choices),
        tuple(states) if (record_states or is_exact) else None,
        trace,
        meta,
    )


@dataclass(frozen=True, slots=True)
class Divergence:
    """Float against exact, on the same adversary choices."""

    decisions: int
    #: Decisions whose float options differ from the exact ones: another number of
    #: allowed destinations (another branch), or a destination off by more than the tolerance.
    differing: int
    #: The first step (1-based) with a differing decision, if any.
    first_step: int | None
    #: Largest distance between a robot's float and exact positions over the run.
    max_drift: float
    #: Steps after which the float and exact configurations have different numbers of
    #: distinct positions (robots that meet exactly may stay 1e-15 apart in floats, which
    #: changes what a view may show and what a robot perceives).
    coincidences: int = 0


def float_divergence(alg: AlgorithmSpec, run: SimulationRun, tolerance: float = 1e-6) -> Divergence:
    """Replay an exact run's choices in floats; count the decisions that come out differently.

    Each decision is the robogram's answer for one active robot in one step: the float
    and exact lists of allowed destinations must have the same length and agree within
    ``tolerance`` times (1 + the configuration's width). The float run follows its own
    positions (errors accumulate, as in a float simulation) but takes the exact run's views,
    choices and stops.
    """
    if run.mode != "exact" or run.states is None:
        raise UsageError("float_divergence needs an exact run")
    robogram = alg.float_robogram
    if robogram is None:
        raise UsageError(f"algorithm {alg.id!r} has no float mode")
    fconfig = to_float(run.initial)
    decisions = differing = 0
    first: int | None = None
    drift = 0.0
    coincidences = 0
    for t, step in enumerate(run.choices):
        econfig = run.states[t]
        scale = 1.0 + max(run.widths[t], run.heights[t])
        new = list(fconfig)
        for i, view, choice, units in step:
            _, eown, eothers = observe(econfig, i, view, None, run.model)
            eopts = alg.robogram(eown, eothers, run.variant)
            fown, fothers = _local(fconfig, i, view)
            fopts = robogram(fown, fothers, run.variant)
            decisions += 1
            same = len(eopts) == len(fopts) and all(
                abs(float(e.x) - f.x) <= tolerance * scale and abs(float(e.y) - f.y) <= tolerance * scale
                for e, f in zip(eopts, fopts, strict=True)
            )
            if not same:
                differing += 1
                first = t + 1 if first is None else first
            c = choice if choice is not None and choice < len(fopts) else 0
            d = fopts[c]
            lam = units / STOP_GRID
            own = fconfig[i]
            new[i] = Point(own.x + lam * d.x, own.y + lam * d.y)
        fconfig = tuple(new)
        for p, q in zip(fconfig, run.states[t + 1], strict=True):
            drift = max(drift, math.hypot(p.x - float(q.x), p.y - float(q.y)))
        coincidences += len(set(fconfig)) != len(set(run.states[t + 1]))
    return Divergence(decisions, differing, first, drift, coincidences)


def float_run_json(run: SimulationRun) -> dict[str, Any]:
    """A float run's file form: labelled float, not a trace (``verify replay`` refuses it)."""
    return {
        "format": FLOAT_RUN_FORMAT,
        "mode": "float",
        "note": "float arithmetic, for screening only: not exact, not replayable, never a verdict",
        "algorithm": {"id": run.algorithm, "variant": run.variant},
        "model": {
            "scheduler": run.model.scheduler,
            "n": run.model.n,
            "k": list(run.model.k),
            "rigid": run.model.rigid,
            "delta": str(run.model.delta) if run.model.delta is not None else None,
            "agreement": run.model.agreement,
            "view_rule": run.model.view_rule,
        },
        "seed": run.seed,
        "initial": [[str(p.x), str(p.y)] for p in run.initial],  # exact grid points
        "choices": [[[i, list(v), c, u] for i, v, c, u in step] for step in run.choices],
        # Floats as text: a float run has no exact numbers to offer.
        "widths": [repr(v) for v in run.widths],
        "heights": [repr(v) for v in run.heights],
        "meta": run.meta,
    }
