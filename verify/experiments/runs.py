"""One run of the paper's simulator, set up from plain options: what ``verify simulate`` and
:func:`simulate` share.

A run starts from random points of the 1/100 grid of [0, side]^2 (or four collinear ones,
or points given exactly, in any real number field: ``"0,0; 1,sqrt(2)"``) and plays a
random adversary: rounds under FSYNC and SSYNC, Look/Move/End events under
ASYNC. Exact runs give a trace that replays; float runs are screening only.
"""

from __future__ import annotations

from collections.abc import Callable, Sequence
from dataclasses import dataclass

from algorithms.algebraic_text import parse_algebraic
from algorithms.errors import NumberFormatError, ToolkitError
from algorithms.field import parse_number
from algorithms.geometry import Point, point
from algorithms.registry import AlgorithmSpec, get_algorithm
from verify.errors import ModelError, UsageError
from verify.experiments.simulation import SimulationRun, simulate_steps
from verify.experiments.sweep import collinear_start, random_start
from verify.model.adversary import simulate_async
from verify.model.gathering import stays_gathered
from verify.model.model import Model
from verify.model.semantics import Configuration
from verify.model.trace import Trace

__all__ = ["Setup", "parse_start", "simulate", "simulation_setup"]


@dataclass(frozen=True, slots=True)
class Setup:
    """What a run plays: the algorithm, its variant, the model and the initial configuration."""

    algorithm: AlgorithmSpec
    variant: str | None
    model: Model
    initial: Configuration


def parse_start(text: str) -> Configuration:
    """Robots' positions written ``x,y; x,y; ...``, each number in the trace files' syntax
    or a polynomial in ``sqrt(n)`` (``1/2 + sqrt(2)/2``); UsageError in one line otherwise."""
    config = []
    for k, item in enumerate(text.split(";")):
        parts = item.split(",")
        if len(parts) != 2:
            raise UsageError(f"--start: robot {k} is {item.strip()!r}, not x,y (points are separated by ';')")
        try:
            config.append(point(parse_algebraic(parts[0].strip()), parse_algebraic(parts[1].strip())))
        except ToolkitError as e:
            raise UsageError(f"--start: robot {k}: {e}") from None
    return tuple(config)


def simulation_setup(
    algorithm: str,
    variant: str | None = None,
    n: int | None = None,
    k: tuple[int, int] | None = None,
    scheduler: str = "fsync",
    rigid: bool = False,
    delta: str = "1/10",
    agreement: str | None = None,
    view_rule: str = "others",
    start: str | Sequence[Point] = "random",
    side: int = 10,
    seed: int = 0,
) -> Setup:
    """Check the options and build the run's model and start (UsageError naming the option).

    Defaults follow the algorithm: 4 robots and K = 2 for ``gather42``, 9 robots and K in
    [1, N-2] for ``golines``; the algorithm's own agreement. ``start`` is ``random``,
    ``collinear``, or the robots' positions: exact points, or their text (:func:`parse_start`),
    which then also give the number of robots.
    """
    given: Configuration | None = None
    if not isinstance(start, str):
        try:
            given = tuple(point(p[0], p[1]) for p in start)
        except ToolkitError as e:
            raise UsageError(f"start: {e}") from None
    elif start not in ("random", "collinear"):
        given = parse_start(start)
    if given is not None:
        if n is not None and n != len(given):
            raise UsageError(f"--n {n} robots, but --start places {len(given)}")
        n = len(given)
    try:
        alg = get_algorithm(algorithm)
    except KeyError as e:
        raise UsageError(str(e.args[0])) from None
    if variant is not None and variant not in alg.variants:
        raise UsageError(f"{alg.id} has no variant {variant!r}; variants: {', '.join(alg.variants)}")
    n = n if n is not None else (4 if alg.id == "gather42" else 9)
    k = k if k else ((2, 2) if alg.id == "gather42" else (1, max(1, n - 2)))
    agreement = agreement or str(alg.assumes.get("agreement", "none"))
    try:
        step = None if rigid else parse_number(delta)
        model = Model(scheduler, n, tuple(k), rigid, step, agreement, view_rule)  # type: ignore[arg-type]
    except (ModelError, NumberFormatError) as e:
        raise UsageError(str(e)) from None
    if side < 1:
        raise UsageError(f"--side must be at least 1, got {side}")
    if model.n > (100 * side + 1) ** 2:  # distinct points of the 1/100 grid of [0, side]^2
        raise UsageError(f"--n {model.n} robots do not fit on distinct points of the grid of [0, {side}]^2")
    if given is not None:
        return Setup(alg, variant, model, given)
    if start == "collinear":
        initial = collinear_start(seed, side) if model.n == 4 else None
        if initial is None:
            raise UsageError("--start collinear places four robots (--n 4)")
    else:
        initial = random_start(model.n, seed, side)
    return Setup(alg, variant, model, initial)


def run_rounds(
    setup: Setup, steps: int, seed: int, mode: str = "exact", on_step: Callable[[int], None] | None = None
) -> SimulationRun:
    """Rounds of the simulator until the robots gather or ``steps`` rounds have run."""
    if steps < 0:
        raise UsageError(f"--steps must be at least 0, got {steps}")
    return simulate_steps(
        setup.algorithm,
        setup.variant,
        setup.model,
        setup.initial,
        steps,
        seed,
        mode,
        stop_when=lambda config: stays_gathered(config, setup.algorithm, setup.variant),
        record_states=True,
        on_step=on_step,
    )


def run_events(setup: Setup, events: int, seed: int) -> Trace:
    """ASYNC events of the random adversary (exact)."""
    if events < 0:
        raise UsageError(f"--steps must be at least 0, got {events}")
    return simulate_async(setup.algorithm, setup.variant, setup.model, setup.initial, events, seed)[0]


def simulate(
    algorithm: str = "gather42",
    steps: int = 200,
    seed: int = 0,
    scheduler: str = "fsync",
    n: int | None = None,
    k: tuple[int, int] | None = None,
    rigid: bool = False,
    delta: str = "1/10",
    variant: str | None = None,
    agreement: str | None = None,
    view_rule: str = "others",
    start: str | Sequence[Point] = "random",
    side: int = 10,
) -> Trace:
    """One exact random execution of the paper's simulator, as a trace (``verify simulate``).

    Rounds under ``fsync`` and ``ssync`` (until the robots gather or ``steps`` rounds), or
    ``steps`` Look/Move/End events under ``async``. ``algorithm``: ``gather42``, ``golines``
    or the id of a robogram you registered. ``start``: ``random``, ``collinear``, or the
    robots' exact positions (points, or text such as ``"0,0; 1,1"``). Every choice of the adversary is in the trace, so
    it replays exactly and can be saved, drawn or exported.

    >>> trace = simulate("golines", steps=30, seed=1, n=5, scheduler="async")
    >>> trace.model.n, trace.model.k, len(trace.events)
    (5, (1, 3), 30)
    >>> from verify.claims.replay import replay
    >>> replay(trace).valid
    True
    """
    setup = simulation_setup(algorithm, variant, n, k, scheduler, rigid, delta, agreement, view_rule, start, side, seed)
    if setup.model.scheduler == "async":
        return run_events(setup, steps, seed)
    run = run_rounds(setup, steps, seed)
    assert run.trace is not None  # exact runs are traces
    return run.trace
