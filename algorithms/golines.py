"""Algorithm 2 of the paper, the Go-Lines "Movement Algorithm for Robot r_i".

N robots, (N,K) defected view, agreement on the direction and orientation of the y axis
(north = +y); x may be mirrored, and origin and unit differ between robots. The
robogram maps what a robot sees, in its own frame, to the tuple of destinations it may
take; where the paper lets the robot pick ("selects one of these points arbitrarily",
a tie in Nearest) the tuple has several points and the adversary chooses.

Geometry used throughout, for a robot at (x0, y0) whose topmost observed line is y = Y
(h = Y - y0 > 0):

- the two Go-lines are the rays from the robot at 60 and 120 degrees to the horizontal,
  i.e. directions (1/2, sqrt3/2) and (-1/2, sqrt3/2); they meet the top line at
  x0 - h/sqrt3 and x0 + h/sqrt3;
- the perpendicular dropped from a point at abscissa xc onto the robot's horizontal line
  meets the Go-line on its side at (xc, y0 + sqrt3 * |xc - x0|).

Variants (see ``docs/algorithm2.md`` for the text behind each):

- ``pseudocode`` (default): the pseudocode of Algorithm 2, branch order and contents;
- ``prose``: the Case B(2.1) and B(2.2.a/b/c) descriptions of Section 6.2;
- ``intended-pseudocode`` and ``intended-prose``: each text with the two literal gaps closed
  that the paper's own proofs say are not meant: a corner of the top line on the robot's
  vertical axis is reached straight up that axis (the literal perpendicular rule sends the
  robot to its own position, so it never moves; proofs of Lemmas 7 and 9), and when every
  visible point of the top line lies on one side outside the Go-lines the perpendicular
  rule applies (the pseudocode's first branch lets the robot take the Go-line that points
  away from every robot; proof of Lemma 8). The two still differ where no proof decides:
  Case B(2.1) with the single point outside the Go-lines.

>>> from algorithms.geometry import point
>>> destinations(point(0, 0), (point(0, 3),))       # straight up the vertical axis
(Point(x=QSqrt3('0'), y=QSqrt3('3')),)
"""

from __future__ import annotations

from collections.abc import Sequence

from algorithms.field import QSqrt3
from algorithms.geometry.point import Point
from algorithms.numbers import EXACT, FLOAT, Numbers

__all__ = ["VARIANTS", "destinations", "float_destinations"]

VARIANTS: dict[str, str] = {
    "pseudocode": "Algorithm 2's pseudocode: branch order and contents as printed",
    "prose": "Section 6.2's case descriptions B(2.1) and B(2.2.a)-(c)",
    "intended-pseudocode": "the pseudocode with the gaps its proofs rule out closed (docs/algorithm2.md)",
    "intended-prose": "the case descriptions with the gaps the proofs rule out closed (docs/algorithm2.md)",
}


def _abs(v: QSqrt3) -> QSqrt3:
    return -v if v < 0 else v


def _on_go_line(own: Point, xc: QSqrt3, numbers: Numbers) -> Point:
    """Where the perpendicular through abscissa xc meets the Go-line on its side."""
    return Point(xc, own.y + numbers.sqrt3 * _abs(xc - own.x))


def _corner_target(own: Point, xc: QSqrt3, top_y: QSqrt3, intended: bool, numbers: Numbers) -> Point:
    """Where the perpendicular from the corner at abscissa xc leads. Literally, a corner on the
    robot's vertical axis gives the robot's own position; the intended reading goes up the
    axis to the corner, as Case B(2.1) does for a single point on it."""
    if intended and xc == own.x:
        return Point(xc, top_y)
    return _on_go_line(own, xc, numbers)


def _nearest(own: Point, candidates: Sequence[Point]) -> tuple[Point, ...]:
    """Nearest(d, d'): the candidates closest to own (both on a tie)."""

    def d2(p: Point) -> QSqrt3:
        dx, dy = p.x - own.x, p.y - own.y
        return dx * dx + dy * dy

    best = min(d2(p) for p in candidates)
    return _ordered({p for p in candidates if d2(p) == best})


def _ordered(points: set[Point] | Sequence[Point]) -> tuple[Point, ...]:
    """Allowed destinations in a fixed order (by local x, then y): ``choice`` indexes it."""
    return tuple(sorted(set(points)))


def _top_line(own: Point, others: Sequence[Point], numbers: Numbers) -> tuple[Point, ...]:
    """Destinations of a robot that sees nothing above its own line (Case B(1))."""
    if any(p.y < own.y for p in others):
        return (own,)  # B(1.1): something seen below: wait
    # B(1.2): everything seen is on its line ("sees all robot positions on the topmost
    # line" is read as: sees nothing below; an oblivious robot cannot know more).
    left = any(p.x < own.x for p in others)
    right = any(p.x > own.x for p in others)
    if left and right:
        return (own,)  # (i) internal: wait
    # (ii) external: the other external visible position is the farthest one seen.
    far = max(others, key=lambda p: _abs(p.x - own.x))
    side = _abs(far.x - own.x)
    apex = Point((own.x + far.x) / 2, own.y + side * numbers.sqrt3 / 2)  # strictly above the line
    return (apex,)


def destinations(
    own: Point, others: Sequence[Point], variant: str | None = None, numbers: Numbers = EXACT
) -> tuple[Point, ...]:
    """Allowed destinations of a robot at ``own`` observing the distinct points ``others``.

    ``others`` are the observed positions other than ``own``, in the robot's local frame
    (y axis shared with every robot); the result is in the same frame. ``numbers`` is the
    kind of the coordinates: exact (the default) or, for screening only, floats.
    """
    if variant is not None and variant not in VARIANTS:
        raise KeyError(variant)
    prose = variant in ("prose", "intended-prose")
    intended = variant in ("intended-pseudocode", "intended-prose")
    if not others:
        return (own,)  # Case A: nothing else seen: stop
    top_y = max(p.y for p in others)
    if not top_y > own.y:
        return _top_line(own, others, numbers)
    # Case B(2): the robot is below its topmost observed line L1.
    x0 = own.x
    h = top_y - own.y
    g_left = x0 - h * numbers.inv_sqrt3  # Go-line intersections with L1
    g_right = x0 + h * numbers.inv_sqrt3
    at_left, at_right = Point(g_left, top_y), Point(g_right, top_y)
    tops = sorted(p.x for p in others if p.y == top_y)
    if len(tops) == 1:  # B(2.1)
        xj = tops[0]
        if xj == x0:
            return (Point(xj, top_y),)  # on the vertical axis: go straight up
        if prose and xj < g_left:
            return (at_left,)  # outside the Go-lines: the nearest intersection with L1
        if prose and xj > g_right:
            return (at_right,)
        # inside the Go-lines (prose), or always (pseudocode): perpendicular from p_j
        # onto the robot's line, intersected with the Go-line on p_j's side.
        return (_on_go_line(own, xj, numbers),)
    xmin, xmax = tops[0], tops[-1]
    left_between = xmin <= g_left <= xmax
    right_between = xmin <= g_right <= xmax
    # the perpendicular rule from the corners of L1, then Nearest; intended: a corner on
    # the robot's vertical axis is reached straight up it (proofs of Lemmas 7 and 9)
    corners = _nearest(own, [_corner_target(own, xc, top_y, intended, numbers) for xc in (xmin, xmax)])
    if prose or intended:  # B(2.2.a), (b), (c); intended: Lemma 8's proof prescribes (c)
        if left_between and right_between:
            return _ordered([at_left, at_right])
        if left_between:
            return (at_left,)
        if right_between:
            return (at_right,)
        return corners
    # pseudocode order
    if not any(g_left <= x <= g_right for x in tops):  # all points outside the Go-lines
        return _ordered([at_left, at_right])  # "along one of the Go-Lines"
    if left_between != right_between:  # exactly one Go-line meets L1 between them
        return (at_left,) if left_between else (at_right,)
    if left_between and right_between:
        return _ordered([at_left, at_right])
    return corners


def float_destinations(own: Point, others: Sequence[Point], variant: str | None = None) -> tuple[Point, ...]:
    """:func:`destinations` over float coordinates (screening and plots; never a verdict)."""
    return destinations(own, others, variant, FLOAT)
