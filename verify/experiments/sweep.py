"""The experiments of the paper's simulation section, run: the configurations and the numbers.

:func:`results` runs them and returns a :class:`Results`. The (4,2) FSYNC runs are exact; the
(N,K) sweep runs in float mode (the same robogram code over floats), with exact runs of a few
(N, seed) pairs as spot checks.
"""

from __future__ import annotations

import random
import time
from collections.abc import Callable
from concurrent.futures import ProcessPoolExecutor
from dataclasses import dataclass, field
from fractions import Fraction
from typing import Any

from algorithms.field import exact
from algorithms.geometry.measurement import diameter2
from algorithms.geometry.point import point
from algorithms.registry import get_algorithm
from verify.experiments.simulation import Divergence, SimulationRun, float_divergence, hull_area, simulate_steps
from verify.model.model import Model
from verify.model.semantics import Configuration, is_gathered
from verify.processes import quiet_child


@dataclass(frozen=True, slots=True)
class Experiment:
    """The parameters of one reproduction (the paper leaves most of them open)."""

    name: str
    #: Initial positions: distinct points of the grid (1/100) Z^2 in [0, side]^2.
    side: int = 10
    delta: Fraction = Fraction(1, 10)
    threshold: Fraction = Fraction(1, 10)
    seed: int = 0
    rounds42: int = 400
    ns: tuple[int, ...] = tuple(range(5, 50, 2))
    seeds: int = 17
    #: The first ``few_seeds`` seeds give the paper's 5-run averages.
    few_seeds: int = 5
    max_steps: int = 20_000
    variants: tuple[str, ...] = ("pseudocode", "prose")
    #: (N, seed) pairs run exactly as spot checks of the float sweep, up to ``spot_steps``.
    spots: tuple[tuple[int, int], ...] = ((5, 0), (5, 1), (9, 0), (13, 0))
    spot_steps: int = 700
    movement_n: int = 25
    processes: int = 2


FULL = Experiment("full")


QUICK = Experiment(
    "quick",
    rounds42=400,
    ns=(5, 7, 9),
    seeds=3,
    few_seeds=2,
    max_steps=3_000,
    variants=("pseudocode",),
    spots=((5, 0),),
    spot_steps=120,
    movement_n=9,
    processes=1,
)


def _grid(rng: random.Random, side: int) -> tuple[int, int]:
    return rng.randint(0, 100 * side), rng.randint(0, 100 * side)


def random_start(n: int, seed: int, side: int = 10) -> Configuration:
    """N distinct points drawn uniformly from the 1/100 grid of [0, side]^2."""
    rng = random.Random(seed)
    pts: set[tuple[int, int]] = set()
    while len(pts) < n:
        pts.add(_grid(rng, side))
    order = sorted(pts, key=lambda _: rng.random())
    return tuple(point(Fraction(x, 100), Fraction(y, 100)) for x, y in order)


def collinear_start(seed: int, side: int = 10) -> Configuration:
    """Four distinct points on the x axis, abscissas uniform on the 1/100 grid of [0, side]."""
    rng = random.Random(seed)
    xs: set[int] = set()
    while len(xs) < 4:
        xs.add(rng.randint(0, 100 * side))
    return tuple(point(Fraction(x, 100), 0) for x in sorted(xs, key=lambda _: rng.random()))


def noncollinear_start(seed: int, side: int = 10) -> Configuration:
    """Four distinct points, uniform on the grid, no three on a line."""
    rng = random.Random(seed)
    while True:
        pts = tuple(point(Fraction(x, 100), Fraction(y, 100)) for x, y in (_grid(rng, side) for _ in range(4)))
        if len(set(pts)) == 4 and all(
            (b.x - a.x) * (c.y - a.y) != (b.y - a.y) * (c.x - a.x)
            for a, b, c in ((pts[0], pts[1], pts[2]), (pts[0], pts[1], pts[3]), (pts[0], pts[2], pts[3]), pts[1:])
        ):
            return pts


def model42(delta: Fraction) -> Model:
    return Model("fsync", 4, (2, 2), False, exact(delta), "none", "others")


def model_nk(n: int, delta: Fraction) -> Model:
    """(N,K) with K in [1, N-2] per activation, at most K robots including the observer."""
    return Model("ssync", n, (1, n - 2), False, exact(delta), "y-axis", "k-counts-self")


@dataclass(frozen=True, slots=True)
class SweepRow:
    variant: str
    n: int
    seed: int
    horizontal: int | None
    vertical: int | None
    steps: int
    width0: float
    height0: float
    #: The same moments counted in robot activations instead of steps.
    activations_horizontal: int | None = None
    activations_vertical: int | None = None


@dataclass(frozen=True, slots=True)
class SpotCheck:
    variant: str
    n: int
    seed: int
    steps: int
    exact_horizontal: int | None
    float_horizontal: int | None
    exact_vertical: int | None
    float_vertical: int | None
    divergence: Divergence
    #: First step at which the float run with the same seed takes another choice than the exact run.
    first_choice_difference: int | None


@dataclass(frozen=True)
class Results:
    """Every number behind the figures."""

    experiment: Experiment
    collinear: SimulationRun
    noncollinear: SimulationRun
    #: Exact hull area and span (largest distance) after each round of the non-collinear run.
    areas: tuple[float, ...]
    spans: tuple[float, ...]
    sweep: tuple[SweepRow, ...]
    spots: tuple[SpotCheck, ...]
    movement: SimulationRun
    seconds: dict[str, float] = field(default_factory=dict)

    def gathered_at(self, run: SimulationRun) -> int | None:
        assert run.states is not None
        return next((t for t, c in enumerate(run.states) if is_gathered(c)), None)

    def average(self, variant: str, n: int, which: str, seeds: int, unit: str = "steps") -> tuple[float | None, int]:
        """Mean steps (or activations) to convergence over the first ``seeds`` seeds, and how many converged."""
        rows = [r for r in self.sweep if r.variant == variant and r.n == n and r.seed < seeds]
        if unit == "steps":
            values = [r.horizontal if which == "horizontal" else r.vertical for r in rows]
        else:
            values = [r.activations_horizontal if which == "horizontal" else r.activations_vertical for r in rows]
        got = [v for v in values if v is not None]
        return (sum(got) / len(got) if got else None), len(got)


def _converged(threshold: Fraction) -> Callable[[Configuration], bool]:
    """Both spans below the threshold (decided exactly on exact points)."""
    as_float = float(threshold)

    def done(c: Configuration) -> bool:
        thr: Any = as_float if type(c[0].x) is float else threshold
        xs = [p.x for p in c]
        ys = [p.y for p in c]
        return bool(max(xs) - min(xs) < thr and max(ys) - min(ys) < thr)

    return done


def _sweep_one(args: tuple[Experiment, str, int, int]) -> SweepRow:
    ex, variant, n, seed = args
    alg = get_algorithm("golines")
    run = simulate_steps(
        alg,
        variant,
        model_nk(n, ex.delta),
        random_start(n, seed, ex.side),
        ex.max_steps,
        seed,
        "float",
        stop_when=_converged(ex.threshold),
    )
    h = run.first_below(float(ex.threshold), "horizontal")
    v = run.first_below(float(ex.threshold), "vertical")
    return SweepRow(
        variant, n, seed, h, v, run.steps, run.widths[0], run.heights[0], run.activations(h), run.activations(v)
    )


def _spot(ex: Experiment, variant: str, n: int, seed: int) -> SpotCheck:
    alg = get_algorithm("golines")
    model = model_nk(n, ex.delta)
    start = random_start(n, seed, ex.side)
    done = _converged(ex.threshold)
    e = simulate_steps(alg, variant, model, start, ex.spot_steps, seed, "exact", stop_when=done)
    f = simulate_steps(alg, variant, model, start, ex.spot_steps, seed, "float", stop_when=done)
    first = next((t + 1 for t, (a, b) in enumerate(zip(e.choices, f.choices, strict=False)) if a != b), None)
    if first is None and e.steps != f.steps:
        first = min(e.steps, f.steps) + 1
    return SpotCheck(
        variant,
        n,
        seed,
        e.steps,
        e.first_below(float(ex.threshold), "horizontal"),
        f.first_below(float(ex.threshold), "horizontal"),
        e.first_below(float(ex.threshold), "vertical"),
        f.first_below(float(ex.threshold), "vertical"),
        float_divergence(alg, e),
        first,
    )


Progress = Callable[[str, int, int], None]


def results(ex: Experiment = FULL, progress: Progress | None = None) -> Results:
    """Run every experiment of the reproduction and return the numbers."""
    seconds: dict[str, float] = {}
    tell: Progress = progress or (lambda what, done, total: None)
    t0 = time.perf_counter()
    gather = get_algorithm("gather42")
    m42 = model42(ex.delta)
    tell("(4,2) FSYNC, exact", 0, 2)
    col = simulate_steps(
        gather, None, m42, collinear_start(ex.seed, ex.side), ex.rounds42, ex.seed, "exact", stop_when=is_gathered
    )
    tell("(4,2) FSYNC, exact", 1, 2)
    non = simulate_steps(
        gather, None, m42, noncollinear_start(ex.seed, ex.side), ex.rounds42, ex.seed, "exact", stop_when=is_gathered
    )
    tell("(4,2) FSYNC, exact", 2, 2)
    assert non.states is not None
    areas = tuple(float(hull_area(c)) for c in non.states)
    spans = tuple(float(diameter2(c)) ** 0.5 for c in non.states)
    seconds["fsync42"] = time.perf_counter() - t0

    t0 = time.perf_counter()
    tasks = [(ex, v, n, s) for v in ex.variants for n in ex.ns for s in range(ex.seeds)]
    rows: list[SweepRow] = []
    if ex.processes > 1:
        with ProcessPoolExecutor(ex.processes, initializer=quiet_child) as pool:  # Ctrl-C: no tracebacks
            for row in pool.map(_sweep_one, tasks, chunksize=4):
                rows.append(row)
                tell("(N,K) sweep, float", len(rows), len(tasks))
    else:
        for task in tasks:
            rows.append(_sweep_one(task))
            tell("(N,K) sweep, float", len(rows), len(tasks))
    seconds["sweep"] = time.perf_counter() - t0

    t0 = time.perf_counter()
    spots = []
    pairs = [(v, n, s) for v in ex.variants for n, s in ex.spots]
    for k, (v, n, s) in enumerate(pairs):
        spots.append(_spot(ex, v, n, s))
        tell("spot checks, exact", k + 1, len(pairs))
    seconds["spot_checks"] = time.perf_counter() - t0

    t0 = time.perf_counter()
    n = ex.movement_n
    movement = simulate_steps(
        get_algorithm("golines"),
        ex.variants[0],
        model_nk(n, ex.delta),
        random_start(n, ex.seed, ex.side),
        ex.max_steps,
        ex.seed,
        "float",
        stop_when=_converged(ex.threshold),
        record_states=True,
    )
    seconds["movement"] = time.perf_counter() - t0
    return Results(ex, col, non, areas, spans, tuple(rows), tuple(spots), movement, seconds)
