"""The (N,K) defected view: which sets of robots an observer may be shown."""

from __future__ import annotations

import random
from collections.abc import Iterator, Sequence
from itertools import combinations

from algorithms.geometry.point import Point
from verify.errors import IllegalChoice
from verify.model import Model

__all__ = ["check_view", "legal_view_sizes", "legal_views", "positions_seen_by", "random_view"]


def positions_seen_by(config: Sequence[Point], i: int) -> dict[Point, list[int]]:
    """Distinct positions other than robot i's own, each with the robots standing there."""
    own = config[i]
    where: dict[Point, list[int]] = {}
    for j, p in enumerate(config):
        if j != i and p != own:
            where.setdefault(p, []).append(j)
    return where


def legal_view_sizes(m: int, model: Model) -> set[int]:
    """Numbers of distinct positions a legal view shows when m are available."""
    kmin, kmax = model.k
    own = 1 if model.view_rule == "k-counts-self" else 0
    return {min(k - own, m) for k in range(kmin, kmax + 1)}


def check_view(config: Sequence[Point], i: int, view: Sequence[int], model: Model) -> None:
    """Raise IllegalChoice unless ``view`` is a legal view of robot i in ``config``."""
    n = len(config)
    seen: dict[Point, int] = {}
    for j in view:
        if type(j) is not int or not 0 <= j < n:
            raise IllegalChoice(f"robot {j!r} does not exist (robots are 0..{n - 1})")
        if j == i:
            raise IllegalChoice(f"robot {i} cannot list itself in its own view")
        p = config[j]
        if p == config[i]:
            raise IllegalChoice(f"robot {j} stands on robot {i}'s own point {p}, which is not another position")
        if p in seen:
            raise IllegalChoice(f"robots {seen[p]} and {j} share the point {p}; a view shows a point once")
        seen[p] = j
    m = len(positions_seen_by(config, i))
    sizes = legal_view_sizes(m, model)
    if len(seen) not in sizes:
        raise IllegalChoice(
            f"robot {i} is shown {len(seen)} positions; with {m} other positions and "
            f"K in [{model.k[0]}, {model.k[1]}] it must be shown " + " or ".join(str(s) for s in sorted(sizes))
        )


def random_view(config: Sequence[Point], i: int, model: Model, rng: random.Random) -> tuple[int, ...]:
    """A uniformly random size, then a uniformly random legal view of that size.

    Samples without listing every view (there are C(m, K) of them).
    """
    where = positions_seen_by(config, i)
    size = rng.choice(sorted(legal_view_sizes(len(where), model)))
    chosen = rng.sample(sorted(where), size)
    return tuple(sorted(rng.choice(where[p]) for p in chosen))


def legal_views(config: Sequence[Point], i: int, model: Model) -> Iterator[tuple[int, ...]]:
    """Every legal view of robot i, one per set of shown positions.

    Robots sharing a point are indistinguishable to the observer; each position is
    represented by the lowest-numbered robot standing on it.
    """
    where = positions_seen_by(config, i)
    reps = sorted(min(robots) for robots in where.values())
    for size in sorted(legal_view_sizes(len(reps), model)):
        yield from combinations(reps, size)
