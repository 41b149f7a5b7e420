"""Exhaustive search of round-based executions, modulo the model's frame group.

From an initial configuration, every legal adversary choice of a round is explored depth
first up to a depth bound: each robot's view, which allowed destination it takes when
there are several, under SSYNC the set of active robots, and where each move stops (at
the destination, or, under a non-rigid model, at each fraction of a given finite set
that travels at least delta, and, if asked, at exactly delta travelled). Each robot's
frame is the global axes or one of a few probe frames of the model's frame group
(:data:`verify.searches.choices.PROBE_FRAMES`: a mirror, a 90-degree rotation, the 3-4-5
rotation scaled by 5; under ``y-axis`` agreement the mirror in x and a scale), each kept
only where it gives a destination the others do not. Configurations are identified by an exact canonical form
modulo the frame group (agreement ``none``: rotations, reflections, scalings and
translations; ``y-axis``: those keeping the y direction) and robot relabelling. Robots
are oblivious and anonymous, so when a round leads back to a configuration on the current
path, the steps since then repeat for ever: the search emits the execution as a trace with
a ``loop``, and replay validates it (the similarity, fairness, and the delta rule under
repetition).

The module is over 400 lines: a robot's choices in a round, the rounds they make and the
depth-first search over them, with its lasso check on the path, are one search and read
together (the frames and the stop at delta it offers are in verify/searches/choices.py).
"""

from __future__ import annotations

import itertools
import time
from collections.abc import Callable, Iterator, Sequence
from dataclasses import dataclass
from typing import Any

from algorithms.errors import GeometryError
from algorithms.field import QSqrt3, exact
from algorithms.geometry import Point, Similarity, dist2
from algorithms.geometry.canonical import SimilarityKey, similarity_key, sized_key
from algorithms.registry import AlgorithmSpec, get_algorithm
from verify.errors import ModelError
from verify.model.execution import Run, loop_check
from verify.model.gathering import stays_gathered
from verify.model.loops import never_acting
from verify.model.model import Model
from verify.model.semantics import Configuration, Move, Step, look
from verify.model.trace import Loop, Trace
from verify.model.views import check_view, legal_views
from verify.searches.choices import (
    FrameChoice,
    adjoins,
    delta_stop,
    frame_choices,
    in_q_sqrt3,
    memoised,
    probe_frames,
)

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
    computed: int = 0  # configurations computed (one per set of rounds leading to the same one)


def _move_options(
    config: Configuration,
    i: int,
    model: Model,
    alg: AlgorithmSpec,
    variant: str | None,
    stops: Sequence[QSqrt3],
    check: bool = False,
    frames: Sequence[Similarity | None] = (None,),
    at_delta: bool = False,
    choices: Callable[[tuple[Point, ...]], tuple[FrameChoice, ...]] | None = None,
) -> list[tuple[Point, Move]]:
    """Every choice of the adversary for robot i in a round, with the point where the
    robot ends: its view, its frame, which allowed destination (when several), and where
    the move stops: at the destination, or, when the model is non-rigid, at a fraction of
    the way from ``stops`` that travels at least delta, and with ``at_delta`` at exactly
    delta travelled (from a configuration in Q(sqrt3) only: the stop's coordinates may lie
    in an extension by a square root, which :func:`explore` adjoins once to a path at most,
    and a round to one robot at most: fields of several would be too large to compute in).

    ``frames``: the robot's frames tried, in order (None: the global axes); one gives a
    choice only where its destination (global) differs from those of the frames before
    it for the same view (:func:`~verify.searches.choices.frame_choices`), so a robogram
    that the frame group leaves invariant costs a robogram call per frame and no more
    branching. ``choices``: those choices of an observation (offsets from the robot, global
    axes), remembered (default: computed afresh). The views are the model's own; ``check``
    has the model's independent check (:func:`~verify.model.views.check_view`) confirm each."""
    out = []
    own = config[i]
    ox, oy = own.x, own.y
    delta2 = model.delta * model.delta if model.delta is not None else ZERO
    fractions = [f for f in stops if ZERO < f < ONE] if not model.rigid else []
    exactly = at_delta and not model.rigid and in_q_sqrt3(config)
    of = choices or (lambda seen: frame_choices(seen, frames, alg, variant))
    for view in legal_views(config, i, model):
        if check:
            check_view(config, i, view, model)
        for frame, choice, d in of(look(config, i, view, None)):
            dx, dy = d.x, d.y
            end = Point(ox + dx, oy + dy)
            out.append((end, Move(i, view, ONE, frame, choice)))
            travel2 = dx * dx + dy * dy
            if not travel2 or not (fractions or exactly):
                continue
            lams = [f for f in fractions if f * f * travel2 >= delta2]  # type: ignore[operator]
            lam = delta_stop(own, end, model) if exactly else None
            if lam is not None and lam not in lams:
                lams.append(lam)
            for f in lams:
                out.append((Point(ox + f * dx, oy + f * dy), Move(i, view, f, frame, choice)))
    return out


def _actives(n: int, model: Model) -> list[tuple[int, ...]]:
    if model.scheduler == "fsync":
        return [tuple(range(n))]
    return [s for k in range(1, n + 1) for s in itertools.combinations(range(n), k)]


def _options(
    config: Configuration,
    model: Model,
    alg: AlgorithmSpec,
    variant: str | None,
    stops: Sequence[QSqrt3],
    check: bool = False,
    frames: Sequence[Similarity | None] = (None,),
    at_delta: bool = False,
    choices: Callable[[tuple[Point, ...]], tuple[FrameChoice, ...]] | None = None,
) -> list[list[tuple[Point, Move]]]:
    return [
        _move_options(config, i, model, alg, variant, stops, check, frames, at_delta, choices)
        for i in range(len(config))
    ]


def _steps(
    config: Configuration, options: list[list[tuple[Point, Move]]], model: Model
) -> Iterator[tuple[Configuration, Iterator[Step], int]]:
    """The rounds from ``config`` in the adversary's order, as (next configuration, the
    rounds that lead there, how many they are). Rounds of one set of active robots that end
    every robot at the same point lead to the same configuration: they come once, with
    their alternatives (in the adversary's order) and their number. At most one robot of a
    round stops outside Q(sqrt3) (at exactly delta: one square root adjoined per round,
    where several would make fields too large to compute in)."""
    grouped: list[list[tuple[Point, list[Move], bool]]] = []
    for opts in options:
        ends: dict[Point, list[Move]] = {}
        for end, move in opts:
            ends.setdefault(end, []).append(move)
        grouped.append([(end, moves, any(adjoins(m.stop) for m in moves)) for end, moves in ends.items()])
    extending = any(x for ends in grouped for _, _, x in ends)
    for active in _actives(len(config), model):
        for choice in itertools.product(*(grouped[i] for i in active)):
            if extending and sum(x for _, _, x in choice) > 1:
                continue
            new = list(config)
            count = 1
            for i, (end, moves, _) in zip(active, choice, strict=True):
                new[i] = end
                count *= len(moves)
            alternatives = (Step(ms) for ms in itertools.product(*(moves for _, moves, _ in choice)))
            yield tuple(new), alternatives, count


def _every_step(
    config: Configuration, options: list[list[tuple[Point, Move]]], model: Model
) -> Iterator[tuple[Configuration, Step]]:
    """Every round from ``config`` in the adversary's order, with the configuration it leads
    to (at most one robot stopping outside Q(sqrt3), as in :func:`_steps`)."""
    extending = any(adjoins(m.stop) for opts in options for _, m in opts)
    for active in _actives(len(config), model):
        for choice in itertools.product(*(options[i] for i in active)):
            if extending and sum(adjoins(m.stop) for _, m in choice) > 1:
                continue
            new = list(config)
            for i, (end, _) in zip(active, choice, strict=True):
                new[i] = end
            yield tuple(new), Step(tuple(move for _, move in choice))


def robot_maps(base: Configuration, final: Configuration, model: Model) -> Iterator[tuple[int, ...]]:
    """Relabellings under which ``final`` is a similar copy of ``base``, in lexicographic
    order: final[perm[i]] = S(base[i]) for a similarity S of the model's frame group.

    S sends a pair of base points at the largest distance to such a pair of ``final``, so
    only those pairs (and both handednesses) are tried; each S that maps the points onto
    ``final`` gives every relabelling that matches them, multiplicities included."""
    n = len(base)
    if n != len(final):
        return
    if all(p == base[0] for p in base):
        if all(q == final[0] for q in final):
            yield from itertools.permutations(range(n))
        return
    a, b = _farthest(base)[0]
    found: set[tuple[int, ...]] = set()
    for c, d in _farthest(final):
        for mirror in (False, True):
            try:
                s = Similarity.mapping(base[a], base[b], final[c], final[d], mirror)
            except GeometryError:
                continue
            if not model.admits_frame(s):
                continue
            images = [s.apply(p) for p in base]
            where = [[j for j in range(n) if final[j] == q] for q in images]
            for perm in itertools.product(*where):
                if len(set(perm)) == n:
                    found.add(perm)
    yield from sorted(found)


def _farthest(config: Configuration) -> list[tuple[int, int]]:
    """The ordered pairs of robots at the largest distance."""
    pairs = list(itertools.permutations(range(len(config)), 2))
    d2 = {(i, j): dist2(config[i], config[j]) for i, j in pairs if i < j}
    best = max(d2.values())
    return [(i, j) for i, j in pairs if d2[min(i, j), max(i, j)] == best]


def explore(
    algorithm: str,
    variant: str | None,
    model: Model,
    initial: Configuration,
    depth: int,
    deadline: float,
    claim: str | None = None,
    breaks: Callable[[Trace, Run], bool] | None = None,
    max_states: int | None = None,
    stops: Sequence[QSqrt3] = (),
    accept: Callable[[Trace], bool] | None = None,
    prune: bool = True,
    visit: Callable[[Configuration], None] | None = None,
    max_work: int | None = None,
    classes: set[Any] | None = None,
    frames: Sequence[Similarity | None] | None = None,
    at_delta: bool = False,
) -> ExploreOutcome:
    """Depth-first search for a reachable cycle of configurations that avoids gathering.

    ``breaks``, if given, is asked about every explored round (as the execution from
    ``initial`` through that round, with its run) instead: the first round it accepts ends the search,
    and that execution is returned. ``stops``: fractions of the way where a non-rigid
    model's moves may also stop (each checked against delta). ``accept``, if given, is asked
    about each valid lasso: one it refuses (one that does not break the claim searched for)
    does not end the search. ``max_states`` bounds the rounds applied, ``max_work`` the
    configurations computed. ``prune=False`` explores a configuration again when it is reached
    in another form, similar but not equal (for claims measured against the initial
    configuration, where two similar configurations are not alike), and the very same
    configuration again only with more rounds left. ``visit``, if given, is called with the first
    configuration of each class it reaches (the initial one first); ``classes``, if given,
    gets the key of every class reached (to count classes over several searches).
    ``frames``: the frames a robot may be given (None: the global axes), by default the
    global axes and the model's probe frames (:func:`verify.searches.choices.probe_frames`);
    a frame that gives no new destination adds no choice. ``at_delta``: a non-rigid move may also stop at exactly
    delta travelled (from a configuration in Q(sqrt3), one robot of one round of a path at
    most when that adjoins a square root: see :func:`_move_options`).

    The search builds each round itself, from the model's own views, frames and stops:
    the views of the initial configuration are confirmed by the model's independent check,
    and replay checks every choice of an execution the search returns.

    When no claim is asked about each round, the rounds of one set of active robots that
    lead to the same configuration are explored once (they count as rounds applied all
    the same): their subtrees are the same, and a lasso closing there is tried with each
    of them in turn.

    Under a non-rigid model the rounds a configuration allows depend on its size (a stop
    short of the destination must travel at least delta), so a configuration's subtree
    counts as explored only for its own size; a cycle is still looked for modulo the
    whole frame group, and replay decides whether it is a real execution.
    """
    alg = get_algorithm(algorithm)
    sized = not model.rigid and (at_delta or any(ZERO < f < ONE for f in stops))
    frames = probe_frames(model) if frames is None else tuple(frames)
    for f in frames:
        if f is not None and not model.admits_frame(f):
            raise ModelError(f"the frame {f} breaks the model's {model.agreement!r} agreement")
    choices = memoised(frames, alg, variant)

    def keys(config: Configuration) -> tuple[SimilarityKey, object]:
        """The configuration's class, and the key of its explored subtree (with its size,
        when the rounds it allows depend on it)."""
        if sized:
            key, size = sized_key(config, model.agreement)
            return key, (key, size)
        key = similarity_key(config, model.agreement)
        return key, key

    # configurations whose subtree was explored, with the number of rounds it was explored to:
    # one reached again with more rounds left is explored again
    done: dict[object, int] = {}
    first, first_full = keys(initial)
    path_keys: list[SimilarityKey] = [first]
    path_configs: list[Configuration] = [initial]
    path_steps: list[Step] = []
    path_gathered = [stays_gathered(initial, alg, variant)]  # then only configurations not gathered
    stats = {"states": 0, "computed": 0, "depth": 0, "complete": True}
    seen: set[object] = {first_full}
    if visit is not None:
        visit(initial)
    if classes is not None:
        classes.add(first)

    def rounds(config: Configuration) -> Iterator[tuple[Configuration, Iterator[Step], int]]:
        # a stop at exactly delta adjoins one square root to a path at most
        fresh = at_delta and not any(adjoins(m.stop) for s in path_steps for m in s.moves)
        options = _options(config, model, alg, variant, stops, config is initial, frames, fresh, choices)
        if breaks is None:  # rounds to the same configuration are alike for a lasso search
            yield from _steps(config, options, model)
        else:  # a claim about each round is asked about every one
            for nxt, step in _every_step(config, options, model):
                yield nxt, iter((step,)), 1

    def dfs() -> Trace | None:
        config = path_configs[-1]
        if len(path_steps) >= depth:
            stats["complete"] = False
            return None
        for nxt, alternatives, count in rounds(config):
            if (
                time.monotonic() > deadline
                or (max_states is not None and stats["states"] >= max_states)
                or (max_work is not None and stats["computed"] >= max_work)
            ):
                stats["complete"] = False
                return None
            stats["states"] += count
            stats["computed"] += 1
            step = next(alternatives)
            gathered = stays_gathered(nxt, alg, variant)
            if breaks is not None:
                execution = Trace(algorithm, variant, model, initial, tuple(path_steps) + (step,), claim=claim)
                if breaks(execution, Run((*path_configs, nxt), None, (*path_gathered, gathered))):
                    return execution
            if gathered:  # a meeting the robots may leave is explored on
                continue
            key, full = keys(nxt)
            if visit is not None and full not in seen:
                visit(nxt)
            if classes is not None:
                classes.add(key)
            seen.add(full)
            if key in path_keys and breaks is None:  # looking for lassos
                lasso = _lasso(path_keys.index(key), nxt, itertools.chain((step,), alternatives))
                if lasso is not None:
                    return lasso
            left = depth - len(path_steps) - 1
            mark: object = full if prune else nxt
            if at_delta:  # the subtree differs with a square root adjoined (no more stops at delta)
                mark = (mark, any(adjoins(m.stop) for s in (*path_steps, step) for m in s.moves))
            if done.get(mark, -1) >= left or key in path_keys:
                continue
            path_keys.append(key)
            path_configs.append(nxt)
            path_steps.append(step)
            path_gathered.append(False)
            stats["depth"] = max(stats["depth"], len(path_steps))
            found = dfs()
            path_keys.pop()
            path_configs.pop()
            path_steps.pop()
            path_gathered.pop()
            if found is not None:
                return found
            done[mark] = max(done.get(mark, -1), left)
        return None

    def _lasso(to: int, nxt: Configuration, steps: Iterator[Step]) -> Trace | None:
        """A valid lasso back to path position ``to`` through one of the rounds ``steps``:
        its loop checked exactly (fairness, the delta rule) on the path's configurations,
        then ``accept`` asked; replay checks the whole execution again when it is saved."""
        maps = list(robot_maps(path_configs[to], nxt, model))
        run = Run((*path_configs, nxt), None, (*path_gathered, False))
        before = {m.robot for s in path_steps[to:] for m in s.moves}
        for step in steps:  # each moves the same robots: they differ in views and stops
            acting = before | {m.robot for m in step.moves}
            for rmap in maps:
                if never_acting(acting, rmap):  # unfair for ever
                    continue
                lasso = Trace(
                    algorithm, variant, model, initial, tuple(path_steps) + (step,), loop=Loop(to, rmap), claim=claim
                )
                if loop_check(lasso, run).valid and (accept is None or accept(lasso)):
                    return lasso
        return None

    found = dfs()
    return ExploreOutcome(
        found, int(stats["states"]), len(seen), int(stats["depth"]), bool(stats["complete"]), int(stats["computed"])
    )
