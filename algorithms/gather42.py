"""Algorithm 1 of the paper, ``ComputeDestination(r_i)``: four robots, (4,2) defected view.

The robogram is a pure function of what the robot sees, in its own frame: its own
position and the set of distinct other positions it observes (multiplicities are not
observable). It returns the one destination the pseudocode assigns.

Sections of the paper this follows: Section 4 ("Detailed Description of Algorithm 1")
and the pseudocode ``ComputeDestination``. Where they differ or leave a case open, see
``docs/algorithm1.md``; every reading is listed there, and the prose and pseudocode
give the same destination in every case the (4,2) model can produce.

>>> from algorithms.geometry import point
>>> compute_destination(point(0, 0), (point(4, 0),))
Point(x=QSqrt3('2'), y=QSqrt3('0'))
"""

from __future__ import annotations

from collections.abc import Sequence

from algorithms.geometry.constructive import centroid, midpoint
from algorithms.geometry.point import Point

__all__ = ["VARIANTS", "compute_destination", "destinations"]

#: Named readings of the paper for this algorithm. ``pseudocode`` is the default (None).
VARIANTS: dict[str, str] = {
    "pseudocode": "ComputeDestination exactly as the pseudocode of Algorithm 1 reads",
}


def _dist2(p: Point, q: Point) -> object:
    dx = p.x - q.x
    dy = p.y - q.y
    return dx * dx + dy * dy


def compute_destination(own: Point, others: Sequence[Point]) -> Point:
    """Destination of a robot at ``own`` that observes the distinct points ``others``.

    ``others`` are the observed positions other than ``own`` (distinct, none equal to
    ``own``), all in the robot's local frame; the result is in the same frame.
    """
    n = len(others)
    if n == 0:  # |O| = 1: nothing else seen, stay (the prose: stop executing)
        return own
    if n == 1:  # |O| = 2: midpoint of own and the other point
        return midpoint(own, others[0])
    if n != 2:  # |O| > 3 cannot happen under (4,2); the pseudocode's last Else waits
        return own
    pj, pk = others
    # Vectors from own; the cross product decides collinearity.
    ux, uy = pj.x - own.x, pj.y - own.y
    vx, vy = pk.x - own.x, pk.y - own.y
    if not (ux * vy - uy * vx):
        # Collinear. own is internal iff it lies strictly between pj and pk, i.e. the
        # vectors to them point in opposite directions.
        if ux * vx + uy * vy < 0:  # type: ignore[operator]
            return midpoint(pj, pk)  # q_min, q_max are pj, pk
        # own is an extreme point: go to the midpoint with the farthest other point.
        far = pj if ux * ux + uy * uy > vx * vx + vy * vy else pk  # type: ignore[operator]
        return midpoint(own, far)
    d_ij = ux * ux + uy * uy
    d_ik = vx * vx + vy * vy
    d_jk = _dist2(pj, pk)
    eq_ij_ik = d_ij == d_ik
    eq_ij_jk = d_ij == d_jk
    eq_ik_jk = d_ik == d_jk
    if eq_ij_ik and eq_ij_jk:  # equilateral
        return centroid(own, pj, pk)
    if eq_ij_ik:  # vertex = own, base = pj pk
        if d_jk == 3 * d_ij:  # |base|^2 = 3 |leg|^2  <=>  vertex angle 120 degrees
            return own
        return midpoint(pj, pk)
    if eq_ij_jk:  # vertex = pj, base = own pk
        return midpoint(own, pk)
    if eq_ik_jk:  # vertex = pk, base = own pj
        return midpoint(own, pj)
    # Scalene: midpoint of the (unique) longest side.
    if d_ij > d_ik:  # type: ignore[operator]
        return midpoint(own, pj) if d_ij > d_jk else midpoint(pj, pk)  # type: ignore[operator]
    return midpoint(own, pk) if d_ik > d_jk else midpoint(pj, pk)  # type: ignore[operator]


def destinations(own: Point, others: Sequence[Point], variant: str | None = None) -> tuple[Point]:
    """The allowed destinations (always exactly one for this algorithm)."""
    if variant not in (None, "pseudocode"):
        raise KeyError(variant)
    return (compute_destination(own, others),)
