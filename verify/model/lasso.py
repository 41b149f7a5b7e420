"""The infinite execution a valid lasso describes, pass by pass, exactly.

A valid loop (verify/model/loops.py) says that the state after the last recorded step is
S(state after step ``to``) with the robots relabelled (``robot_map[i]`` plays robot i's
role), so the adversary repeats steps ``to+1..last`` for ever. State k of the infinite
execution is, for k <= last, the recorded state k; beyond, it lies in pass p >= 2 of the
cycle at offset j (1 <= j <= period): the recorded state ``to + j`` mapped by S^(p-1),
robot i's position held by robot robot_map^(p-1)(i). Pass 1 is the recorded cycle.

Claims about *always* or *eventually* read this whole execution: :func:`unroll` builds as
many passes as a claim needs, and :func:`first_pass_above` finds exactly the first pass
where a quantity that an affine map drives from pass to pass exceeds a bound, however far.
"""

from __future__ import annotations

from collections.abc import Sequence
from dataclasses import dataclass

from algorithms.field import QSqrt3, exact
from algorithms.geometry.point import Point
from algorithms.geometry.similarity import Similarity
from verify.model.asynchrony import Cycle
from verify.model.execution import Run

__all__ = ["MAX_PASSES", "Lasso", "first_pass_above", "first_power_beyond", "unroll"]

#: The most passes built explicitly; beyond, only closed-form reasoning reaches.
MAX_PASSES = 64


@dataclass(frozen=True, slots=True)
class Lasso:
    """A validated loop: states ``to..last`` repeat for ever under ``similarity``."""

    to: int
    last: int
    similarity: Similarity
    robot_map: tuple[int, ...]

    @property
    def period(self) -> int:
        return self.last - self.to

    def place(self, k: int) -> tuple[int, int] | None:
        """(pass, offset) of state k of the infinite execution, or None in the prefix."""
        if k <= self.to:
            return None
        p, j = divmod(k - self.to - 1, self.period)
        return p + 1, j + 1

    def state_index(self, pass_no: int, offset: int) -> int:
        return self.to + (pass_no - 1) * self.period + offset

    def power(self, r: int) -> tuple[Similarity, tuple[int, ...]]:
        """S^r and robot_map^r."""
        s, m = Similarity.identity(), tuple(range(len(self.robot_map)))
        for _ in range(r):
            s = self.similarity.compose(s)
            m = tuple(self.robot_map[m[i]] for i in range(len(m)))
        return s, m


def _map_config(config: Sequence[Point], s: Similarity, m: Sequence[int]) -> tuple[Point, ...]:
    out: list[Point | None] = [None] * len(config)
    for i, p in enumerate(config):
        out[m[i]] = s.apply(p)
    return tuple(q for q in out if q is not None)


def _map_cycles(cycles: Sequence[Cycle | None], s: Similarity, m: Sequence[int]) -> tuple[Cycle | None, ...]:
    out: list[Cycle | None] = [None] * len(cycles)
    for i, c in enumerate(cycles):
        out[m[i]] = None if c is None else Cycle(s.apply(c.start), s.apply(c.dest), c.lam)
    return tuple(out)


def unroll(run: Run, lasso: Lasso, passes: int) -> Run:
    """The first ``passes`` passes of the cycle (1 = the recorded run itself)."""
    positions, cycles, gathered = list(run.positions), list(run.cycles or ()), list(run.gathered)
    for r in range(1, passes):
        s, m = lasso.power(r)
        for j in range(1, lasso.period + 1):
            k = lasso.to + j
            positions.append(_map_config(run.positions[k], s, m))
            if run.cycles is not None:
                cycles.append(_map_cycles(run.cycles[k], s, m))
            if run.gathered:
                gathered.append(run.gathered[k])
    return Run(tuple(positions), tuple(cycles) if run.cycles is not None else None, tuple(gathered))


def _floor(q: QSqrt3) -> int:
    """The largest integer n <= q, exactly (a float guess corrected by exact comparisons)."""
    n = int(float(q))
    step = 1
    while exact(n) > q:
        n -= step
        step *= 2
    step = 1
    while exact(n + step) <= q:
        n += step
        step *= 2
    # now n <= q < n + step: bisect
    while step > 1:
        step //= 2
        if exact(n + step) <= q:
            n += step
    return n


def first_power_beyond(a: QSqrt3, bound: QSqrt3, below: bool) -> int:
    """The least r >= 0 with a^r > bound (or a^r < bound when ``below``), by doubling."""

    def past(x: QSqrt3) -> bool:
        return x < bound if below else x > bound

    if past(exact(1)):
        return 0
    powers = [a]  # a^(2^i)
    while not past(powers[-1]):
        powers.append(powers[-1] * powers[-1])
    r, value = 0, exact(1)
    for i in range(len(powers) - 2, -1, -1):  # the largest r with a^r not yet past
        candidate = value * powers[i]
        if not past(candidate):
            r, value = r + (1 << i), candidate
    return r + 1


def first_pass_above(g0: QSqrt3, a: QSqrt3, b: QSqrt3, c: QSqrt3) -> int | None:
    """The least r >= 0 with g_r > c, where g_(r+1) = a*g_r + b and a > 0; None if never.

    For a = 1 the sequence moves by b each time; otherwise it tends to (a < 1) or moves
    away from (a > 1) its fixed point L = b / (1 - a), with g_r - L = a^r (g0 - L).
    """
    if g0 > c:
        return 0
    if a == 1:
        return None if b <= 0 else _floor((c - g0) / b) + 1
    fixed = b / (1 - a)
    if a < 1:
        # monotone towards the fixed point: exceeds c exactly when L > c
        return None if fixed <= c else first_power_beyond(a, (fixed - c) / (fixed - g0), below=True)
    if g0 <= fixed:
        return None  # moves away from L downwards (or stays)
    return first_power_beyond(a, (c - fixed) / (g0 - fixed), below=False)
