"""Checkers of the statements the paper's proofs rely on (registered beside the lemmas).

- ``lemma-5/no-wait`` (proof of Lemma 5): "no robot in the hull waits indefinitely";
  broken by a lasso in which some robot never moves again;
- ``symmetry-broken`` (Section 4.1): the waiting rules ensure "that symmetry is
  eventually broken", read as "infinitely often asymmetric" (a symmetry that comes back
  for good is not broken); broken by a lasso that never gathers and in which every
  configuration of the repeated part has a nontrivial symmetry;
- ``lemma-6/three-longest`` and ``lemma-6/four-longest`` (proof of Lemma 6): single robots
  within delta whose four triangles have three (four) longest lines gather within two
  rounds;
- ``lemma-9/formula`` (Lemma 9's formula): the robots gather at the height
  Y_max(0) + sqrt3/2 d, d the distance between the extremal points of L1(t0);
- ``lemma-9/extremal-apex`` (proof of Lemma 9): an extremal robot computing the
  equilateral triangle (Case B(1.2)(ii)) with a non-extremal position computes a vertex on
  its own extremal line, and with an extremal robot of the other line computes T.

The last two are claims-API functions of :mod:`verify.claims.paper`, registered here.
"""

from __future__ import annotations

from collections.abc import Sequence
from math import lcm

from algorithms.errors import GeometryError
from algorithms.field import SQRT3
from algorithms.geometry import Point, Similarity, diameter2, dist2
from verify.claims import paper
from verify.claims.api import checker
from verify.claims.records import Checker, MoveRecord, Violation
from verify.model.execution import Run
from verify.model.generators import inside_isosceles, longest_lines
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


def _within_delta_gathers(claim: str, lines: int) -> Checker:
    """A case of Lemma 6's proof: exactly ``lines`` longest lines, and not the proof's third
    case (a robot inside an isosceles or equilateral triangle), which the proof treats apart
    ("If one robot is located inside an isosceles or an equilateral triangle", in at most
    three rounds): a sub-claim of a proof is judged only on configurations of its case."""

    def check(trace: Trace, run: Run, records: list[MoveRecord], loop: LoopCheck | None) -> list[Violation]:
        delta = trace.model.delta
        if delta is None:
            return []
        for k, config in enumerate(run.positions):
            if len(set(config)) != len(config) or len(config) != 4 or diameter2(config) > delta * delta:
                continue
            if len(longest_lines(config)) != lines or inside_isosceles(config):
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


#: claim id -> (algorithm, checker), merged into verify.claims.properties.PROPERTIES
PROOF_PROPERTIES: dict[str, tuple[str, Checker]] = {
    "lemma-5/no-wait": ("gather42", _no_wait),
    "symmetry-broken": ("gather42", _symmetry_kept),
    "lemma-6/three-longest": ("gather42", _within_delta_gathers("lemma-6/three-longest", 3)),
    "lemma-6/four-longest": ("gather42", _within_delta_gathers("lemma-6/four-longest", 4)),
    # Algorithm 2's checkers are written with the claims API, beside the lemmas' (verify/claims/paper.py)
    "lemma-9/formula": ("golines", checker("lemma-9/formula", "execution", paper.formula_height)),
    "lemma-9/extremal-apex": ("golines", checker("lemma-9/extremal-apex", "execution", paper.extremal_apex_vertex)),
}


def whole_cycle_passes(robot_map: Sequence[int]) -> int:
    """Passes after which every robot has played every role of its relabelling cycle."""
    return permutation_order(robot_map) + 1
