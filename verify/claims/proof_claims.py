"""Checkers of the statements the paper's proofs rely on (registered beside the lemmas).

- ``lemma-5/no-wait`` (proof of Lemma 5): "no robot in the hull waits indefinitely";
  broken by a lasso in which some robot never moves again;
- ``symmetry-broken`` (Section 4.1): the waiting rules ensure "that symmetry is
  eventually broken"; broken by a lasso that never gathers and in which every
  configuration has a nontrivial symmetry;
- ``lemma-6/three-longest`` and ``lemma-6/four-longest`` (proof of Lemma 6): single robots
  within delta whose four triangles have three (four) longest lines gather within two
  rounds;
- ``lemma-9/formula`` (Lemma 9's formula): the robots gather at the apex of the
  equilateral triangle over the extremal points of L1(t0), Y_max(0) + sqrt3/2 d;
- ``lemma-9/extremal-apex`` (proof of Lemma 9): an extremal robot computing an
  equilateral apex with a non-extremal position computes a vertex on its own extremal
  line, and with an extremal robot of the other line computes T.
"""

from __future__ import annotations

from collections.abc import Sequence
from math import lcm

from algorithms.errors import GeometryError
from algorithms.field import SQRT3
from algorithms.geometry import Point, Similarity, diameter2, dist2, is_equilateral
from verify.claims.records import Checker, MoveRecord, Violation, extremal_apex, extremal_lines
from verify.model.execution import Run
from verify.model.loops import LoopCheck
from verify.model.trace import Trace

__all__ = ["PROOF_PROPERTIES", "has_symmetry", "longest_lines", "permutation_order", "top_line_apex"]


def _never_gathers(loop: LoopCheck | None) -> bool:
    return loop is not None and loop.valid and loop.never_gathers


def permutation_order(robot_map: Sequence[int]) -> int:
    """The order of a permutation: the lcm of its cycle lengths."""
    seen: set[int] = set()
    order = 1
    for start in range(len(robot_map)):
        if start in seen:
            continue
        length, j = 0, start
        while j not in seen:
            seen.add(j)
            j = robot_map[j]
            length += 1
        order = lcm(order, length)
    return order


def _no_wait(trace: Trace, run: Run, records: list[MoveRecord], loop: LoopCheck | None) -> list[Violation]:
    """A robot that never moves again in a lasso (the run is unrolled over every relabelling)."""
    if not _never_gathers(loop):
        return []
    assert loop is not None
    for i in range(len(trace.initial)):
        if all(config[i] == run.positions[loop.to][i] for config in run.positions[loop.to :]):
            return [
                Violation(
                    "lemma-5/no-wait",
                    loop.to,
                    f"robot {i} waits at {run.positions[loop.to][i]} for ever after step {loop.to}",
                )
            ]
    return []


def has_symmetry(config: Sequence[Point]) -> bool:
    """Whether an isometry other than the identity maps the robots' positions (with their
    multiplicities) onto themselves, moving some position."""
    counts: dict[Point, int] = {}
    for p in config:
        counts[p] = counts.get(p, 0) + 1
    pts = sorted(counts)
    if len(pts) < 2:
        return False
    a, b = pts[0], pts[1]
    d = dist2(a, b)
    for a2 in pts:
        for b2 in pts:
            if a2 == b2 or counts[a2] != counts[a] or counts[b2] != counts[b] or dist2(a2, b2) != d:
                continue
            for mirror in (False, True):
                try:
                    s = Similarity.mapping(a, b, a2, b2, mirror)
                except GeometryError:
                    continue
                images = [s.apply(p) for p in pts]
                if images != pts and all(counts.get(q) == counts[p] for p, q in zip(pts, images, strict=True)):
                    return True
    return False


def _symmetry_kept(trace: Trace, run: Run, records: list[MoveRecord], loop: LoopCheck | None) -> list[Violation]:
    if not _never_gathers(loop):
        return []
    assert loop is not None
    if all(has_symmetry(config) for config in run.positions[loop.to :]):
        return [Violation("symmetry-broken", loop.to, "every configuration from here on is symmetric, for ever")]
    return []


def longest_lines(config: Sequence[Point]) -> set[frozenset[Point]]:
    """The longest sides (all of them, when tied) of the four triangles of four points."""
    out: set[frozenset[Point]] = set()
    for skip in range(4):
        tri = [p for k, p in enumerate(config) if k != skip]
        sides = [(tri[0], tri[1]), (tri[1], tri[2]), (tri[0], tri[2])]
        top = max(dist2(*s) for s in sides)
        out.update(frozenset(s) for s in sides if dist2(*s) == top)
    return out


def _within_delta_gathers(claim: str, lines: int) -> Checker:
    def check(trace: Trace, run: Run, records: list[MoveRecord], loop: LoopCheck | None) -> list[Violation]:
        delta = trace.model.delta
        if delta is None:
            return []
        for k, config in enumerate(run.positions):
            if len(set(config)) != len(config) or len(config) != 4 or diameter2(config) > delta * delta:
                continue
            if len(longest_lines(config)) != lines:
                continue
            window = run.gathered[k : k + 3]
            if any(window):
                continue
            if len(window) == 3 or _never_gathers(loop):
                return [Violation(claim, k, f"{lines} longest lines, all within delta, not gathered 2 rounds later")]
        return []

    return check


def top_line_apex(config: Sequence[Point]) -> Point:
    """Lemma 9's T: the apex of the equilateral triangle over the extremal points of the
    topmost line L1, at Y_max + sqrt3/2 d above their midpoint."""
    top = max(p.y for p in config)
    xs = [p.x for p in config if p.y == top]
    lo, hi = min(xs), max(xs)
    return Point((lo + hi) / 2, top + SQRT3 / 2 * (hi - lo))


def _formula(trace: Trace, run: Run, records: list[MoveRecord], loop: LoopCheck | None) -> list[Violation]:
    k = run.gathered_at()
    t = top_line_apex(trace.initial)
    if k is not None and run.positions[k][0] != t:
        return [Violation("lemma-9/formula", k, f"gathered at {run.positions[k][0]}, not at Y_max(0) + sqrt3/2 d: {t}")]
    return []


def _extremal_apex(trace: Trace, run: Run, records: list[MoveRecord], loop: LoopCheck | None) -> list[Violation]:
    c1, c2 = extremal_lines(trace.initial)
    t = extremal_apex(c1, c2)

    def side(p: Point) -> set[int]:
        return {n for n, on in ((1, p.y - SQRT3 * p.x == c1), (2, p.y + SQRT3 * p.x == c2)) if on}

    out = []
    for r in records:
        mine = side(r.start)
        if len(mine) != 1 or r.dest == r.start:
            continue
        [line] = mine
        for q in r.seen:
            if not is_equilateral(r.start, q, r.dest) or r.dest.y <= max(r.start.y, q.y):
                continue
            other = side(q)
            if other and line not in other and r.dest != t:
                out.append(
                    Violation(
                        "lemma-9/extremal-apex",
                        r.step,
                        f"robot {r.robot} on an extremal line computes the apex {r.dest} with an extremal robot "
                        f"of the other line, not T = {t}",
                    )
                )
            elif not other and line not in side(r.dest):
                out.append(
                    Violation(
                        "lemma-9/extremal-apex",
                        r.step,
                        f"robot {r.robot} on an extremal line computes the apex {r.dest} with a non-extremal "
                        "position, off its own extremal line",
                    )
                )
    return out


#: claim id -> (algorithm, checker), merged into verify.claims.properties.PROPERTIES
PROOF_PROPERTIES: dict[str, tuple[str, Checker]] = {
    "lemma-5/no-wait": ("gather42", _no_wait),
    "symmetry-broken": ("gather42", _symmetry_kept),
    "lemma-6/three-longest": ("gather42", _within_delta_gathers("lemma-6/three-longest", 3)),
    "lemma-6/four-longest": ("gather42", _within_delta_gathers("lemma-6/four-longest", 4)),
    "lemma-9/formula": ("golines", _formula),
    "lemma-9/extremal-apex": ("golines", _extremal_apex),
}


def whole_cycle_passes(robot_map: Sequence[int]) -> int:
    """Passes after which every robot has played every role of its relabelling cycle."""
    return permutation_order(robot_map) + 1
