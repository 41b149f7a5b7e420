"""The discrete part of a lasso: coincidences, views, each robot's choice, relabellings.

The lasso synthesis (:mod:`verify.proofs.lasso_synthesis`) enumerates these and asks a
solver for the continuous part. Everything here is combinatorics on robot labels:

- coincidence patterns (which robots share a point), as each robot's block number;
- the legal views of a robot given only the coincidences (the (N,K) rule of
  :mod:`verify.model.views`), with the robots a trace lists and the order in which the
  robot perceives the positions (the robogram's input order);
- one active robot's choice in one round (:class:`Choice`);
- patterns as data, their images under a relabelling of the robots, and the test that
  skips a pattern whose image is smaller (:func:`has_smaller_image`);
- the robogram's symbolic paths for a robot at the origin of its frame.

>>> canonical_partitions(3)
[(0, 1, 2), (0, 0, 1)]
>>> from verify.model.model import Model
>>> [v.robots for v in views((0, 1, 2), 0, Model("fsync", 3, (2, 2), True, None))]
[(1, 2)]
>>> [v.robots for v in views((0, 0, 1), 0, Model("fsync", 3, (1, 1), True, None, view_rule="own-point"))]
[(1,), (2,)]
"""

from __future__ import annotations

import itertools
from collections.abc import Iterator, Sequence
from dataclasses import dataclass
from functools import lru_cache
from typing import Any

from algorithms.geometry.point import Point
from algorithms.registry import AlgorithmSpec, get_algorithm
from verify.model.model import Model
from verify.model.views import legal_view_sizes
from verify.proofs.paths_z3 import condition_z3, constant_facts, path_polys, sqrt3_facts, to_z3, z3_feasible
from verify.proofs.symbolic import Path, Poly, cross_check, robogram_paths
from verify.proofs.synthesis import set_partitions

__all__ = [
    "Choice",
    "View",
    "all_partitions",
    "canonical_partitions",
    "closing_classes",
    "cycles",
    "has_smaller_image",
    "order_invariant",
    "paths_at_origin",
    "pattern_key",
    "stabilizer",
    "views",
]

#: A prefix of a pattern, item by item: ("round", {robot: Choice}) for the active robots of
#: a round, ("partition", blocks) for the next configuration's coincidences, ("close",
#: (robot_map, mirror)) for the closing similarity's discrete part.
PrefixItem = tuple[str, Any]


def canonical_partitions(n: int) -> list[tuple[int, ...]]:
    """One coincidence pattern per multiset of block sizes with at least two blocks (an
    ungathered configuration), as each robot's block, blocks contiguous and largest first:
    every other pattern is a relabelling of one of these. Most blocks first."""
    out: list[tuple[int, ...]] = []

    def sizes(left: int, most: int) -> Iterator[list[int]]:
        if left == 0:
            yield []
            return
        for s in range(min(left, most), 0, -1):
            for rest in sizes(left - s, s):
                yield [s, *rest]

    for parts in sizes(n, n):
        if len(parts) >= 2:
            out.append(tuple(b for b, s in enumerate(parts) for _ in range(s)))
    return sorted(out, key=lambda p: (-(max(p) + 1), p))


def all_partitions(n: int) -> list[tuple[int, ...]]:
    """Every coincidence pattern of n labelled robots (blocks numbered in order of first
    appearance), most blocks first."""
    return sorted(set_partitions(n), key=lambda p: (-(max(p) + 1), p))


def _blocks(partition: Sequence[int]) -> dict[int, list[int]]:
    out: dict[int, list[int]] = {}
    for robot, b in enumerate(partition):
        out.setdefault(b, []).append(robot)
    return out


def _mask(robots: Sequence[int] | frozenset[int]) -> int:
    return sum(1 << r for r in robots)


def _set_partition_key(partition: Sequence[int]) -> tuple[int, ...]:
    return tuple(sorted(_mask(rs) for rs in _blocks(partition).values()))


def stabilizer(partition: Sequence[int]) -> list[tuple[int, ...]]:
    """Permutations sigma (robot r -> sigma[r]) keeping the set partition, identity first."""
    key = _set_partition_key(partition)
    n = len(partition)
    out = []
    for sigma in itertools.permutations(range(n)):
        image = [0] * n
        for r in range(n):
            image[sigma[r]] = partition[r]
        if _set_partition_key(image) == key:
            out.append(sigma)
    return out


@dataclass(frozen=True, slots=True)
class View:
    """A legal view: the blocks shown (in the order the robot perceives them), the robots
    a trace lists for them, the robots standing at each (a label-free form), and the
    shown blocks other than the robot's own (what its robogram is given, in order)."""

    blocks: tuple[int, ...]
    robots: tuple[int, ...]
    shown: tuple[frozenset[int], ...]
    seen: tuple[int, ...]


def views(partition: Sequence[int], robot: int, model: Model) -> list[View]:
    """Every legal view of ``robot`` given only the coincidences, as
    :func:`verify.model.views.legal_views` makes them: each position represented by the
    least robot standing there (other than the observer), listed in that order."""
    blocks = _blocks(partition)
    own = partition[robot]
    cands = [b for b in blocks if b != own]
    if model.view_rule == "own-point" and len(blocks[own]) > 1:
        cands.append(own)
    reps = {b: min(j for j in blocks[b] if j != robot) for b in cands}
    order = sorted(cands, key=lambda b: reps[b])
    out = []
    for size in sorted(legal_view_sizes(len(cands), model)):
        for combo in itertools.combinations(order, size):
            shown = tuple(frozenset(blocks[b]) for b in combo)
            out.append(View(combo, tuple(reps[b] for b in combo), shown, tuple(b for b in combo if b != own)))
    return out


@dataclass(frozen=True, slots=True)
class Choice:
    """One active robot's discrete choices in one round: its view, whether its frame is
    mirrored, the path of its robogram (an index into :func:`paths_at_origin` for that
    many seen positions), the destination (an index among the path's ``ndest``), and
    whether it stops short of it."""

    view: View
    mirrored: bool
    path: int
    choice: int
    ndest: int
    short: bool

    def key(self, sigma: Sequence[int] | None = None) -> tuple[Any, ...]:
        """The choice as data, the robots at its shown positions renamed by sigma."""
        shown = self.view.shown if sigma is None else tuple(frozenset(sigma[r] for r in s) for s in self.view.shown)
        return (
            1,
            tuple(_mask(s) for s in shown),
            self.mirrored,
            len(self.view.seen),
            self.path,
            self.choice,
            self.short,
        )


def _round_key(round_: dict[int, Choice], n: int, sigma: Sequence[int] | None) -> tuple[Any, ...] | None:
    """A round as data, robot by robot, renamed by sigma: None if the image is not a
    pattern this enumeration makes (a robot would perceive its positions in another order,
    so the same path index would mean another path)."""
    rows: list[Any] = [(0,)] * n
    for r, ch in round_.items():
        target = r if sigma is None else sigma[r]
        if sigma is not None and len(ch.view.seen) > 1:
            # the enumeration lists positions by their least robot other than the observer
            renamed = [frozenset(sigma[x] for x in s) for s in ch.view.shown]
            reps = [min(x for x in s if x != target) for s in renamed]
            seen_reps = [rep for rep, b in zip(reps, ch.view.blocks, strict=True) if b in ch.view.seen]
            if seen_reps != sorted(seen_reps):
                return None
        rows[target] = ch.key(sigma)
    return tuple(rows)


def _key(prefix: Sequence[PrefixItem], n: int, sigma: Sequence[int] | None = None) -> list[Any] | None:
    """A pattern prefix as comparable data, renamed by sigma (None: not a pattern made)."""
    out: list[Any] = []
    for kind, item in prefix:
        if kind == "round":
            k = _round_key(item, n, sigma)
            if k is None:
                return None
            out.append((kind, k))
        elif kind == "partition":
            image = list(item)
            if sigma is not None:
                for r in range(n):
                    image[sigma[r]] = item[r]
            out.append((kind, _set_partition_key(image)))
        else:  # the closing: robot i's role passes to robot_map[i]; conjugated by sigma
            robot_map, mirror = item
            mapped = list(robot_map)
            if sigma is not None:
                for i in range(n):
                    mapped[sigma[i]] = sigma[robot_map[i]]
            out.append((kind, (tuple(mapped), mirror)))
    return out


def pattern_key(prefix: Sequence[PrefixItem], n: int) -> tuple[Any, ...]:
    """A pattern prefix as hashable data (what :func:`has_smaller_image` compares): two
    prefixes with one key are one pattern."""
    return tuple(_key(prefix, n) or ())


def has_smaller_image(prefix: Sequence[PrefixItem], n: int, group: Sequence[tuple[int, ...]]) -> bool:
    """Whether a relabelling of ``group`` (the permutations keeping C0's coincidences, the
    identity first) maps the pattern prefix to a lexicographically smaller one that the
    enumeration also makes: then that one is asked instead, and this one may be skipped."""
    key = _key(prefix, n)
    for sigma in group[1:]:
        image = _key(prefix, n, sigma)
        if image is not None and image < key:  # type: ignore[operator]
            return True
    return False


def closing_classes(n: int, group: Sequence[tuple[int, ...]]) -> list[tuple[int, ...]]:
    """One robot map per class of conjugacy under ``group`` (the relabellings keeping C0's
    coincidences): the lexicographically least of each class. Relabelling a lasso by sigma
    conjugates its robot map (robot_map -> sigma robot_map sigma^-1), so a lasso with any
    map of the class has a relabelled twin with the least one. The largest classes come
    first (each stands for that many robot maps; the identity, whose closing admits whole
    families of solutions with S the identity, comes last), the least map first among
    classes of one size.

    >>> [''.join(map(str, p)) for p in closing_classes(4, list(itertools.permutations(range(4))))]
    ['0231', '0132', '1230', '1032', '0123']
    """
    size: dict[tuple[int, ...], int] = {}
    for robot_map in itertools.permutations(range(n)):
        images = set()
        for sigma in group:
            image = [0] * n
            for i in range(n):
                image[sigma[i]] = sigma[robot_map[i]]
            images.add(tuple(image))
        if min(images) == robot_map:
            size[robot_map] = len(images)
    identity = tuple(range(n))
    return sorted(size, key=lambda p: (p == identity, -size[p], p))


def cycles(robot_map: Sequence[int]) -> list[tuple[int, ...]]:
    """The cycles of a robot map, each listed from its least robot as (i, robot_map[i],
    robot_map[robot_map[i]], ...), in the order of their least robots; a fixed robot is a
    cycle of one.

    >>> cycles((0, 2, 3, 1))
    [(0,), (1, 2, 3)]
    """
    out: list[tuple[int, ...]] = []
    placed: set[int] = set()
    for i in range(len(robot_map)):
        if i in placed:
            continue
        cycle = [i]
        while robot_map[cycle[-1]] != i:
            cycle.append(robot_map[cycle[-1]])
        placed.update(cycle)
        out.append(tuple(cycle))
    return out


# -- the robogram's paths ---------------------------------------------------------------
def _at_origin(seen: int) -> tuple[int, Any]:
    """The robogram's input for a robot at the origin of its frame seeing ``seen`` points:
    variables for the points seen only (the model puts each observer at its own origin);
    one unused variable when it sees none."""

    def embed(v: list[Poly]) -> list[Point]:
        zero = v[0] * 0
        return [Point(zero, zero), *(Point(v[2 * j], v[2 * j + 1]) for j in range(seen))]  # type: ignore[arg-type]

    return max(1, 2 * seen), embed


@lru_cache(maxsize=64)
def _paths(algorithm: str, robogram: int, variant: str | None, seen: int) -> tuple[Path, ...]:
    spec = get_algorithm(algorithm)
    embed = _at_origin(seen)
    if seen == 0:
        return tuple(robogram_paths(spec, variant, 0, embed=embed))
    paths = robogram_paths(spec, variant, seen, feasible=z3_feasible(embed[0]), embed=embed)
    cross_check(spec, variant, paths, seen, embed=embed)
    return tuple(paths)


def paths_at_origin(spec: AlgorithmSpec, variant: str | None, seen: int) -> tuple[Path, ...]:
    """The paths of the robogram for a robot at its origin that sees ``seen`` positions:
    every branch taken that some input may take (z3 decides), each cross-checked on exact
    inputs (:func:`verify.proofs.symbolic.cross_check`); variables x1, y1, x2, y2, ... of the
    positions seen, in the order seen. Kept per robogram function."""
    return _paths(spec.id, id(spec.robogram), variant, seen)


@lru_cache(maxsize=64)
def _order_invariant(algorithm: str, robogram: int, variant: str | None, seen: int, rlimit: int) -> bool:
    import z3

    paths = _paths(algorithm, robogram, variant, seen)
    r3, facts = sqrt3_facts(z3)
    v = [z3.Real(f"v{j}") for j in range(2 * seen)]
    points = [(v[2 * j], v[2 * j + 1]) for j in range(seen)]
    apart = [z3.Or(x != 0, y != 0) for x, y in points]
    apart += [z3.Or(p[0] != q[0], p[1] != q[1]) for p, q in itertools.combinations(points, 2)]
    consts = constant_facts(z3, path_polys(paths))
    for j in range(seen - 1):  # adjacent transpositions generate every order
        w = list(v)
        w[2 * j : 2 * j + 4] = v[2 * j + 2 : 2 * j + 4] + v[2 * j : 2 * j + 2]
        for a, b in itertools.product(paths, repeat=2):
            da = [(to_z3(d.x, v, r3), to_z3(d.y, v, r3)) for d in a.destinations]  # type: ignore[arg-type]
            db = [(to_z3(d.x, w, r3), to_z3(d.y, w, r3)) for d in b.destinations]  # type: ignore[arg-type]

            def missing(xs: list[tuple[Any, Any]], ys: list[tuple[Any, Any]]) -> Any:
                return z3.Or(*(z3.And(*(z3.Or(p[0] != q[0], p[1] != q[1]) for q in ys)) for p in xs))

            solver = z3.SolverFor("QF_NRA")
            solver.set("rlimit", rlimit)
            solver.add(*facts, *consts, *apart)
            solver.add(*(condition_z3(c, v, r3) for c in a.conditions))
            solver.add(*(condition_z3(c, w, r3) for c in b.conditions))
            solver.add(z3.Or(missing(da, db), missing(db, da)))
            if solver.check() != z3.unsat:  # unknown counts against: the reduction is then not used
                return False
    return True


def order_invariant(spec: AlgorithmSpec, variant: str | None, seen: int, rlimit: int = 2_000_000) -> bool:
    """Whether the robogram's allowed destinations for a robot at its origin seeing
    ``seen`` distinct positions (none its own) are the same set in whatever order it is
    given them: z3 shows, for every two paths and every transposition of neighbouring
    positions, that no input takes the one path in one order and the other in the other
    with another set of destinations (unknown: False). Then relabelling the robots of a
    lasso, which reorders what they perceive, gives a lasso of this enumeration again
    (each robot takes whatever path its robogram takes on the new order, to the same
    destinations); kept per robogram function.

    >>> order_invariant(get_algorithm("gather42"), None, 2)
    True
    """
    if seen < 2:
        return True
    return _order_invariant(spec.id, id(spec.robogram), variant, seen, rlimit)
