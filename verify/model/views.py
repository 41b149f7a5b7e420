"""The (N,K) defected view: which sets of robots an observer may be shown."""

from __future__ import annotations

import random
from collections.abc import Iterator, Sequence
from itertools import combinations

from algorithms.geometry.measurement import dist2
from algorithms.geometry.point import Point
from verify.errors import IllegalChoice
from verify.model.model import Model

__all__ = [
    "aligned_view",
    "check_view",
    "legal_view_sizes",
    "legal_views",
    "positions_seen_by",
    "random_view",
    "shown_candidates",
]


def positions_seen_by(config: Sequence[Point], i: int) -> dict[Point, list[int]]:
    """Distinct positions other than robot i's own, each with the robots standing there."""
    own = config[i]
    where: dict[Point, list[int]] = {}
    for j, p in enumerate(config):
        if j != i and p != own:
            where.setdefault(p, []).append(j)
    return where


def shown_candidates(config: Sequence[Point], i: int, model: Model) -> dict[Point, list[int]]:
    """The positions a view may show: the other positions, and under the "own-point"
    reading also robot i's own point when another robot stands on it."""
    where = positions_seen_by(config, i)
    if model.view_rule == "own-point":
        twins = [j for j, p in enumerate(config) if j != i and p == config[i]]
        if twins:
            where[config[i]] = twins
    return where


def legal_view_sizes(m: int, model: Model) -> set[int]:
    """Numbers of distinct positions a legal view shows when m are available."""
    kmin, kmax = model.k
    if model.view_rule == "at-most":
        return set(range(1, min(kmax, m) + 1)) or {0}
    own = 1 if model.view_rule == "k-counts-self" else 0
    return {min(k - own, m) for k in range(kmin, kmax + 1)}


def _nearest(config: Sequence[Point], i: int, shown: set[Point], where: dict[Point, list[int]]) -> bool:
    """The shown positions are as near as any other: no hidden one is strictly nearer."""
    if not shown:
        return True
    own = config[i]
    farthest_shown = max(dist2(own, p) for p in shown)
    return all(dist2(own, p) >= farthest_shown for p in where if p not in shown)


def check_view(config: Sequence[Point], i: int, view: Sequence[int], model: Model) -> None:
    """Raise IllegalChoice unless ``view`` is a legal view of robot i in ``config``."""
    n = len(config)
    where = shown_candidates(config, i, model)
    seen: dict[Point, int] = {}
    for j in view:
        if type(j) is not int or not 0 <= j < n:
            raise IllegalChoice(f"robot {j!r} does not exist (robots are 0..{n - 1})")
        if j == i:
            raise IllegalChoice(f"robot {i} cannot list itself in its own view")
        p = config[j]
        if p not in where:
            raise IllegalChoice(f"robot {j} stands on robot {i}'s own point {p}, which is not another position")
        if p in seen:
            raise IllegalChoice(f"robots {seen[p]} and {j} share the point {p}; a view shows a point once")
        seen[p] = j
    m = len(where)
    sizes = legal_view_sizes(m, model)
    if len(seen) not in sizes:
        raise IllegalChoice(
            f"robot {i} is shown {len(seen)} positions; with {m} other positions and "
            f"K in [{model.k[0]}, {model.k[1]}] it must be shown " + " or ".join(str(s) for s in sorted(sizes))
        )
    if model.view_rule == "distance" and not _nearest(config, i, set(seen), where):
        raise IllegalChoice(f"robot {i} is not shown its nearest positions (distance-based view)")


def random_view(config: Sequence[Point], i: int, model: Model, rng: random.Random) -> tuple[int, ...]:
    """A uniformly random size, then a random legal view of that size.

    Samples without listing every view (there are C(m, K) of them); under the distance
    rule, the nearest positions with ties broken at random.
    """
    where = shown_candidates(config, i, model)
    size = rng.choice(sorted(legal_view_sizes(len(where), model)))
    if model.view_rule == "distance":
        own = config[i]
        order = sorted(where, key=lambda p: (dist2(own, p), rng.random()))
        chosen = order[:size]
    else:
        chosen = rng.sample(sorted(where), size)
    return tuple(sorted(rng.choice(where[p]) for p in chosen))


def legal_views(config: Sequence[Point], i: int, model: Model) -> Iterator[tuple[int, ...]]:
    """Every legal view of robot i, one per set of shown positions.

    Robots sharing a point are indistinguishable to the observer; each position is
    represented by the lowest-numbered robot standing on it.
    """
    where = shown_candidates(config, i, model)
    reps = {min(robots): p for p, robots in where.items()}
    for size in sorted(legal_view_sizes(len(reps), model)):
        for combo in combinations(sorted(reps), size):
            if model.view_rule != "distance" or _nearest(config, i, {reps[j] for j in combo}, where):
                yield combo


def aligned_view(config: Sequence[Point], i: int, model: Model, rng: random.Random) -> tuple[int, ...] | None:
    """A legal view of positions on one line through the observer (the line to a random
    other position; under the y-axis agreement, half the time its horizontal line if
    others stand on it), or None if no legal size fits on it: the degenerate views where a
    robogram's collinear branches ("everything on its line") run. Never under the distance
    rule, whose views are the nearest positions."""
    if model.view_rule == "distance":
        return None
    own = config[i]
    where = shown_candidates(config, i, model)
    others = sorted(p for p in where if p != own)
    if not others:
        return None
    level = [p for p in others if p.y == own.y]
    horizontal = model.agreement == "y-axis" and level and rng.random() < 0.5  # the robot's own horizontal line
    q = level[0] if horizontal else rng.choice(others)
    line = sorted(p for p in others if (q.x - own.x) * (p.y - own.y) == (q.y - own.y) * (p.x - own.x))
    sizes = sorted(k for k in legal_view_sizes(len(where), model) if 1 <= k <= len(line))
    if not sizes:
        return None
    chosen = rng.sample(line, rng.choice(sizes))
    return tuple(sorted(rng.choice(where[p]) for p in chosen))
