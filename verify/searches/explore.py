"""Exhaustive search of round-based executions, modulo the model's frame group.

From an initial configuration, every legal adversary choice of a round is explored depth
first up to a depth bound: each robot's view, which allowed destination it takes when
there are several, under SSYNC the set of active robots, and where each move stops (at
the destination, or, under a non-rigid model, at each fraction of a given finite set
that travels at least delta). Frames are the global axes. Configurations are identified
by an exact canonical form modulo the frame group (agreement ``none``: rotations,
reflections, scalings and translations; ``y-axis``: those keeping the y direction) and
robot relabelling. Robots are oblivious and anonymous, so when a round leads back to a
configuration on the current path, the steps since then repeat for ever: the search
emits the execution as a trace with a ``loop``, and replay validates it (the similarity,
fairness, and the delta rule under repetition).
"""

from __future__ import annotations

import itertools
import time
from collections.abc import Callable, Iterator, Sequence
from dataclasses import dataclass

from algorithms.field import QSqrt3, exact
from algorithms.geometry import Point, diameter2, dist2
from algorithms.registry import AlgorithmSpec, get_algorithm
from verify.claims.replay import replay_trace
from verify.model.gathering import stays_gathered
from verify.model.loops import find_similarity
from verify.model.model import Model
from verify.model.semantics import Configuration, Move, Step, apply_step, observe
from verify.model.trace import Loop, Trace
from verify.model.views import legal_views

__all__ = ["ExploreOutcome", "canonical_key", "explore", "robot_maps"]

Key = tuple[tuple[QSqrt3, QSqrt3, int], ...]
ONE = exact(1)
ZERO = exact(0)


def _normalised(config: Sequence[Point], p: Point, q: Point, mirror: bool) -> Key:
    """The points under the similarity sending p to (0, 0) and q to (1, 0), with counts."""
    ux, uy = q.x - p.x, q.y - p.y
    n = ux * ux + uy * uy
    counts: dict[tuple[QSqrt3, QSqrt3], int] = {}
    for r in config:
        vx, vy = r.x - p.x, r.y - p.y
        # (v / u) as complex numbers: v * conj(u) / |u|^2
        x = (vx * ux + vy * uy) / n
        y = (vy * ux - vx * uy) / n
        if mirror:
            y = -y
        counts[(x, y)] = counts.get((x, y), 0) + 1
    return tuple(sorted((x, y, c) for (x, y), c in counts.items()))


def _normalised_y(config: Sequence[Point], mirror: bool) -> Key:
    """Translate the lowest-leftmost point to the origin and scale the bounding box."""
    pts = [Point(-p.x, p.y) for p in config] if mirror else list(config)
    o = min(pts, key=lambda p: (p.y, p.x))
    height = max(p.y for p in pts) - min(p.y for p in pts)
    width = max(p.x for p in pts) - min(p.x for p in pts)
    scale = height if height else width
    counts: dict[tuple[QSqrt3, QSqrt3], int] = {}
    for r in pts:
        key = ((r.x - o.x) / scale, (r.y - o.y) / scale) if scale else (r.x - o.x, r.y - o.y)
        counts[key] = counts.get(key, 0) + 1
    return tuple(sorted((x, y, c) for (x, y), c in counts.items()))


def canonical_key(config: Sequence[Point], agreement: str = "none") -> Key:
    """An exact canonical form of a configuration modulo the frame group and relabelling.

    For agreement ``none`` the candidates normalise every pair of points at the largest
    distance to (0, 0), (1, 0), in both handednesses; the least candidate is the form, so
    two configurations get the same key exactly when a similarity maps one onto the other
    with multiplicities.
    """
    distinct = sorted(set(config))
    if len(distinct) == 1:
        return ((distinct[0].x * 0, distinct[0].y * 0, len(config)),)
    if agreement == "y-axis":
        return min(_normalised_y(config, m) for m in (False, True))
    best = max(dist2(a, b) for a, b in itertools.combinations(distinct, 2))
    pairs = [(a, b) for a, b in itertools.permutations(distinct, 2) if dist2(a, b) == best]
    return min(_normalised(config, a, b, m) for a, b in pairs for m in (False, True))


@dataclass(frozen=True, slots=True)
class ExploreOutcome:
    """A lasso that never gathers, or an execution breaking the claim, or None; and what
    was explored."""

    found: Trace | None
    states: int  # rounds applied
    distinct: int  # canonical configurations seen
    depth: int  # deepest level reached
    complete: bool  # the whole space up to the depth bound was explored


def _move_options(
    config: Configuration, i: int, model: Model, alg: AlgorithmSpec, variant: str | None, stops: Sequence[QSqrt3]
) -> list[Move]:
    """Every choice of the adversary for robot i in a round: its view, which allowed
    destination (when several), and where the move stops: at the destination, or at a
    fraction of the way from ``stops`` when the model is non-rigid and that fraction
    travels at least delta. Frames are the global axes."""
    out = []
    for view in legal_views(config, i, model):
        _, local_own, local_others = observe(config, i, view, None, model)
        options = alg.destinations(local_own, local_others, variant)
        for c, d in enumerate(options):
            choice = None if len(options) == 1 else c
            out.append(Move(i, view, ONE, None, choice))
            dx, dy = d.x - local_own.x, d.y - local_own.y  # global axes: local and global lengths agree
            travel2 = dx * dx + dy * dy
            if model.rigid or not travel2:
                continue
            delta2 = model.delta * model.delta if model.delta is not None else ZERO
            for f in stops:
                if ZERO < f < ONE and f * f * travel2 >= delta2:  # type: ignore[operator]
                    out.append(Move(i, view, f, None, choice))
    return out


def _steps(
    config: Configuration, model: Model, alg: AlgorithmSpec, variant: str | None, stops: Sequence[QSqrt3]
) -> Iterator[Step]:
    n = len(config)
    options = [_move_options(config, i, model, alg, variant, stops) for i in range(n)]
    if model.scheduler == "fsync":
        actives: list[tuple[int, ...]] = [tuple(range(n))]
    else:
        actives = [s for k in range(1, n + 1) for s in itertools.combinations(range(n), k)]
    for active in actives:
        for choice in itertools.product(*(options[i] for i in active)):
            yield Step(tuple(choice))


def robot_maps(base: Configuration, final: Configuration, model: Model) -> Iterator[tuple[int, ...]]:
    """Relabellings under which ``final`` is a similar copy of ``base``."""
    for perm in itertools.permutations(range(len(base))):
        if find_similarity(base, final, perm, model) is not None:
            yield perm


def explore(
    algorithm: str,
    variant: str | None,
    model: Model,
    initial: Configuration,
    depth: int,
    deadline: float,
    claim: str | None = None,
    breaks: Callable[[Trace], bool] | None = None,
    max_states: int | None = None,
    stops: Sequence[QSqrt3] = (),
    accept: Callable[[Trace], bool] | None = None,
    prune: bool = True,
) -> ExploreOutcome:
    """Depth-first search for a reachable cycle of configurations that avoids gathering.

    ``breaks``, if given, is asked about every explored round (as the execution from
    ``initial`` through that round) instead: the first round it accepts ends the search,
    and that execution is returned. ``stops``: fractions of the way where a non-rigid
    model's moves may also stop (each checked against delta). ``accept``, if given, is asked
    about each valid lasso: one it refuses (one that does not break the claim searched for)
    does not end the search. ``prune=False`` explores a configuration again each time it is
    reached (for claims measured against the initial configuration, where two similar
    configurations are not alike).

    Under a non-rigid model the rounds a configuration allows depend on its size (a stop
    short of the destination must travel at least delta), so a configuration's subtree
    counts as explored only for its own size; a cycle is still looked for modulo the
    whole frame group, and replay decides whether it is a real execution.
    """
    alg = get_algorithm(algorithm)
    sized = not model.rigid and any(ZERO < f < ONE for f in stops)

    def done_key(config: Configuration, key: Key) -> object:
        return (key, diameter2(config)) if sized else key

    # configurations whose subtree was explored, with the number of rounds it was explored to:
    # one reached again with more rounds left is explored again
    done: dict[object, int] = {}
    path_keys: list[Key] = [canonical_key(initial, model.agreement)]
    path_configs: list[Configuration] = [initial]
    path_steps: list[Step] = []
    stats = {"states": 0, "depth": 0, "complete": True}
    seen: set[object] = {done_key(initial, path_keys[0])}

    def dfs() -> Trace | None:
        config = path_configs[-1]
        if len(path_steps) >= depth:
            stats["complete"] = False
            return None
        for step in _steps(config, model, alg, variant, stops):
            if time.monotonic() > deadline or (max_states is not None and stats["states"] >= max_states):
                stats["complete"] = False
                return None
            nxt = apply_step(config, step, alg, variant, model).config
            stats["states"] += 1
            if breaks is not None:
                execution = Trace(algorithm, variant, model, initial, tuple(path_steps) + (step,), claim=claim)
                if breaks(execution):
                    return execution
            if stays_gathered(nxt, alg, variant):  # a meeting the robots may leave is explored on
                continue
            key = canonical_key(nxt, model.agreement)
            full = done_key(nxt, key)
            seen.add(full)
            if key in path_keys and breaks is None:  # looking for lassos
                to = path_keys.index(key)
                for rmap in robot_maps(path_configs[to], nxt, model):
                    lasso = Trace(
                        algorithm,
                        variant,
                        model,
                        initial,
                        tuple(path_steps) + (step,),
                        loop=Loop(to, rmap),
                        claim=claim,
                    )
                    check = replay_trace(lasso).loop  # fairness and the delta rule, exactly
                    if check is not None and check.valid and (accept is None or accept(lasso)):
                        return lasso
            left = depth - len(path_steps) - 1
            if done.get(full, -1) >= left or key in path_keys:
                continue
            path_keys.append(key)
            path_configs.append(nxt)
            path_steps.append(step)
            stats["depth"] = max(stats["depth"], len(path_steps))
            found = dfs()
            path_keys.pop()
            path_configs.pop()
            path_steps.pop()
            if found is not None:
                return found
            if prune:
                done[full] = max(done.get(full, -1), left)
        return None

    found = dfs()
    return ExploreOutcome(found, int(stats["states"]), len(seen), int(stats["depth"]), bool(stats["complete"]))
