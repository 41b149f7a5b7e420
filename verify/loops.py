"""Exact validation of a lasso: a final configuration that repeats an earlier one.

Robots are oblivious, so if the configuration after the last step is the image of the
configuration after step J under a similarity S of the model's frame group (with the
robots relabelled), the adversary can repeat steps J+1..end forever: each robot's role
passes to its relabelled twin, its frame is composed with S^-r so that it sees exactly
what its twin saw, and so it computes the image of its twin's destination. What may
break is the delta rule, since S^r scales every move, and fairness: every robot must act
infinitely often; both are checked here.
"""

from __future__ import annotations

import contextlib
from collections.abc import Sequence
from dataclasses import dataclass

from algorithms.errors import GeometryError
from algorithms.field import QSqrt3
from algorithms.geometry.similarity import Similarity
from verify.model import Model
from verify.semantics import Configuration, Step, is_gathered

__all__ = ["LoopCheck", "check_loop", "find_similarity"]


@dataclass(frozen=True, slots=True)
class LoopCheck:
    """The outcome of validating a ``loop``: valid or not, and why."""

    valid: bool
    to: int
    reason: str | None = None
    similarity: Similarity | None = None
    never_gathers: bool = False

    @property
    def scale2(self) -> QSqrt3 | None:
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


def _never_active(steps: Sequence[Step], robot_map: Sequence[int]) -> list[int]:
    """Robots that the repeated steps never activate, however often they are repeated.

    In repetition r the role of robot i is played by robot robot_map^r(i), so robot j acts
    infinitely often exactly when some robot of its cycle of the permutation acts in the
    repeated steps (fairness of the infinite execution).
    """
    active = {m.robot for st in steps for m in st.moves}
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
        if not active.intersection(cycle):
            idle.extend(cycle)
    return sorted(idle)


def check_loop(
    states: Sequence[Configuration],
    steps: Sequence[Step],
    to: int,
    robot_map: Sequence[int],
    model: Model,
) -> LoopCheck:
    """Validate the lasso ``states[to] ~ states[-1]``; ``states[0]`` is the initial state."""
    last = len(steps)
    n = model.n
    if not 0 <= to < last:
        return LoopCheck(False, to, f"loop.to must be in 0..{last - 1} (a loop repeats at least one step)")
    if sorted(robot_map) != list(range(n)):
        return LoopCheck(False, to, f"loop.robot_map must be a permutation of 0..{n - 1}")
    s = find_similarity(states[to], states[last], robot_map, model)
    if s is None:
        return LoopCheck(
            False,
            to,
            f"the final configuration is not a similar copy of the one after step {to} under this robot_map",
        )
    if s.scale2() < 1 and any(m.stop != 1 for st in steps[to:] for m in st.moves):
        return LoopCheck(
            False,
            to,
            "the similarity shrinks the configuration, so a repeated partial stop "
            "would eventually travel less than delta",
            s,
        )
    idle = _never_active(steps[to:], robot_map)
    if idle:
        return LoopCheck(
            False,
            to,
            f"robots {idle} are never activated in the repeated part, so the infinite "
            "execution would not be fair",
            s,
        )
    never = not any(is_gathered(c) for c in states)
    return LoopCheck(True, to, None, s, never)
