"""Exact validation of a lasso: a final configuration that repeats an earlier one.

Robots are oblivious, so if the configuration after the last step is the image of the
configuration after step J under a similarity S of the model's frame group (with the
robots relabelled), the adversary can repeat steps J+1..end forever: each robot's role
passes to its relabelled twin, its frame is composed with S^-r so that it sees exactly
what its twin saw, and so it computes the image of its twin's destination. What may
break is the delta rule, since S^r scales every move, and fairness: every robot must act
infinitely often; both are checked here.

Every test is exact in whatever field the coordinates lie: S is solved for from two
points, so its entries and its scale |S|^2 are QSqrt3 values for Q(sqrt3) coordinates and
:class:`~algorithms.algebraic.Algebraic` ones in a larger field (a trace's ``field``).
"""

from __future__ import annotations

import contextlib
from collections.abc import Sequence
from dataclasses import dataclass

from algorithms.algebraic import Algebraic
from algorithms.errors import GeometryError
from algorithms.field import QSqrt3
from algorithms.geometry.similarity import Similarity
from verify.model.asynchrony import Cycle
from verify.model.model import Model
from verify.model.semantics import Configuration

__all__ = ["LoopCheck", "check_loop", "find_similarity", "never_acting"]


@dataclass(frozen=True, slots=True)
class LoopCheck:
    """The outcome of validating a ``loop``: valid or not, and why."""

    valid: bool
    to: int
    reason: str | None = None
    similarity: Similarity | None = None
    never_gathers: bool = False

    @property
    def scale2(self) -> QSqrt3 | Algebraic | None:
        """|S|^2, exact: a QSqrt3, or an Algebraic when the coordinates' field is larger."""
        return self.similarity.scale2() if self.similarity is not None else None


def find_similarity(
    base: Configuration, final: Configuration, robot_map: Sequence[int], model: Model
) -> Similarity | None:
    """A similarity S of the frame group with final[robot_map[i]] = S(base[i]) for all i."""
    images = [final[robot_map[i]] for i in range(len(base))]
    u = 0
    v = next((j for j, p in enumerate(base) if p != base[u]), None)
    candidates: list[Similarity] = []
    if v is None:
        t = Similarity.translation(images[0].x - base[0].x, images[0].y - base[0].y)
        candidates.append(t)
    else:
        for mirror in (False, True):
            with contextlib.suppress(GeometryError):  # two points sent onto one
                candidates.append(Similarity.mapping(base[u], base[v], images[u], images[v], mirror))
    for s in candidates:
        if model.admits_frame(s) and all(s.apply(p) == q for p, q in zip(base, images, strict=True)):
            return s
    return None


def never_acting(acting: set[int], robot_map: Sequence[int]) -> list[int]:
    """Robots that never act, however often the repeated part is repeated.

    In repetition r the role of robot i is played by robot robot_map^r(i), so robot j acts
    infinitely often exactly when some robot of its cycle of the permutation acts in the
    repeated part (fairness of the infinite execution).
    """
    idle: list[int] = []
    seen: set[int] = set()
    for start in range(len(robot_map)):
        if start in seen:
            continue
        cycle = [start]
        j = robot_map[start]
        while j != start:
            cycle.append(j)
            j = robot_map[j]
        seen.update(cycle)
        if not acting.intersection(cycle):
            idle.extend(cycle)
    return sorted(idle)


def _cycles_match(
    s: Similarity, base: Sequence[Cycle | None], final: Sequence[Cycle | None], robot_map: Sequence[int]
) -> bool:
    """Open ASYNC cycles correspond too: same progress, start and destination mapped by s."""
    for i, cb in enumerate(base):
        cf = final[robot_map[i]]
        if (cb is None) != (cf is None):
            return False
        if (
            cb is not None
            and cf is not None
            and not (cb.lam == cf.lam and s.apply(cb.start) == cf.start and s.apply(cb.dest) == cf.dest)
        ):
            return False
    return True


def check_loop(
    positions: Sequence[Configuration],
    to: int,
    robot_map: Sequence[int],
    model: Model,
    *,
    acting: set[int],
    partial: bool,
    cycles: Sequence[Sequence[Cycle | None]] | None = None,
    gathered: Sequence[bool] = (),
) -> LoopCheck:
    """Validate the lasso ``positions[to] ~ positions[-1]`` (``positions[0]`` is the start).

    ``acting``: robots that act in the repeated part (active in a round, or ending a cycle
    under ASYNC); ``partial``: whether a repeated move stops short of its destination;
    ``cycles``: the open cycles after each event, for ASYNC; ``gathered``: whether each state
    is gathered for good (a meeting the robots leave again is not gathering).
    """
    last = len(positions) - 1
    n = model.n
    unit = "event" if cycles is not None else "step"
    if not 0 <= to < last:
        return LoopCheck(False, to, f"loop.to must be in 0..{last - 1} (a loop repeats at least one {unit})")
    if sorted(robot_map) != list(range(n)):
        return LoopCheck(False, to, f"loop.robot_map must be a permutation of 0..{n - 1}")
    s = find_similarity(positions[to], positions[last], robot_map, model)
    if s is None or (cycles is not None and not _cycles_match(s, cycles[to], cycles[last], robot_map)):
        return LoopCheck(
            False,
            to,
            f"the final state is not a similar copy of the one after {unit} {to} under this robot_map"
            + (" (frame group: y-axis preserving)" if model.agreement == "y-axis" else ""),
        )
    if s.scale2() < 1 and partial:
        return LoopCheck(
            False,
            to,
            "the similarity shrinks the configuration, so a repeated partial stop "
            "would eventually travel less than delta",
            s,
        )
    idle = never_acting(acting, robot_map)
    if idle:
        return LoopCheck(
            False,
            to,
            f"robots {idle} never act in the repeated part, so the infinite execution would not be fair",
            s,
        )
    never = not any(gathered)
    return LoopCheck(True, to, None, s, never)
