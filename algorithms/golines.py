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
- ``intended-meet-top``: the intended reading with the third gap closed as well: the
  perpendicular point from a point of the top line outside the Go-lines lies above the top
  line, which the texts introduce "to avoid unnecessary movement" and Lemma 8's proof says a
  robot "can not cross" (the extremal line); instead a robot whose visible points of the top
  line all lie on one side outside its Go-lines goes to where its Go-line on that side meets
  the top line (the prose's own rule for one point, Case B(2.1), and the pseudocode's first
  branch of B(2.2) with the Go-line towards the robots). Both texts read so agree everywhere,
  hence one variant.

>>> from algorithms.geometry import point
>>> destinations(point(0, 0), (point(0, 3),))       # straight up the vertical axis
(Point(x=QSqrt3('0'), y=QSqrt3('3')),)
"""

from __future__ import annotations

from collections.abc import Sequence

from algorithms.field import QSqrt3
from algorithms.geometry.point import Point
from algorithms.numbers import EXACT, FLOAT, Numbers

__all__ = ["APEX", "CASES", "MEET_TOP", "VARIANTS", "case", "destinations", "float_destinations"]

VARIANTS: dict[str, str] = {
    "pseudocode": "Algorithm 2's pseudocode: branch order and contents as printed",
    "prose": "Section 6.2's case descriptions B(2.1) and B(2.2.a)-(c)",
    "intended-pseudocode": "the pseudocode with the gaps its proofs rule out closed (docs/algorithm2.md)",
    "intended-prose": "the case descriptions with the gaps the proofs rule out closed (docs/algorithm2.md)",
    "intended-meet-top": "the intended reading with the third gap closed too: a robot whose top line lies on one "
    "side outside its Go-lines goes to that side's Go-line meeting the top line (docs/algorithm2.md)",
}
#: The variant that closes the third gap (docs/algorithm2.md, "The third gap").
MEET_TOP = "intended-meet-top"
_PROSE_B21 = ("prose", "intended-prose", MEET_TOP)  # B(2.1) outside the Go-lines: the Go-line meets L1
_INTENDED = ("intended-pseudocode", "intended-prose", MEET_TOP)  # the first two gaps closed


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
    prose = variant in _PROSE_B21
    intended = variant in _INTENDED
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
        # intended-meet-top: every visible point of L1 on one side outside the Go-lines; the
        # Go-line on that side meets L1 there (the perpendicular point would be above L1)
        if variant == MEET_TOP and xmax < g_left:
            return (at_left,)
        if variant == MEET_TOP and g_right < xmin:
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


#: The cases of Algorithm 2 that :func:`case` names, each with the rule it applies.
CASES: dict[str, str] = {
    "A": "nothing else seen: stay",
    "B(1.1)": "nothing above, something below: wait",
    "B(1.2)(i)": "everything seen on its line, on both sides: wait (internal)",
    "B(1.2)(ii)": "everything seen on its line, on one side: the apex of the equilateral triangle on itself "
    "and the farthest point seen (external)",
    "B(2.1)/axis": "one point on L1, on its vertical axis: straight up to it",
    "B(2.1)/go-line": "one point on L1, outside the Go-lines (prose texts, intended-meet-top): the nearest "
    "intersection of a Go-line with L1, on the point's side",
    "B(2.1)/perpendicular": "one point on L1 (inside the Go-lines; anywhere off the axis for the pseudocode "
    "texts): the perpendicular from it meets its Go-line",
    "B(2.2)/outside": "pseudocode's first branch, every point of L1 outside the Go-lines: either Go-line's "
    "intersection with L1; intended-meet-top, after (a) and (b), every point on one side outside the Go-lines: "
    "the intersection of the Go-line on that side with L1",
    "B(2.2.a)": "both Go-lines meet L1 between the visible positions: either intersection",
    "B(2.2.b)": "exactly one Go-line meets L1 between the visible positions: that intersection",
    "B(2.2.c)": "neither does: the perpendiculars from the corners of L1, Nearest",
}
#: The one case that computes an equilateral triangle: B(1.2)(ii), the same in every variant.
APEX = "B(1.2)(ii)"


def case(own: Point, others: Sequence[Point], variant: str | None = None, numbers: Numbers = EXACT) -> str:
    """The case of Algorithm 2 (a key of :data:`CASES`) whose rule gives :func:`destinations`
    for the same arguments: the same tests in the same order, naming the branch instead of
    computing its points. The names do not depend on which side is which, so the case is the
    same in every frame of the y-axis agreement (a mirrored x axis swaps only left and right),
    global coordinates included. Case B(1) reads no variant.

    >>> from algorithms.geometry import point
    >>> case(point(0, 0), (point(2, 0),))      # external on its line: the equilateral apex
    'B(1.2)(ii)'
    >>> case(point(0, 0), (point(0, 3),))
    'B(2.1)/axis'
    """
    if variant is not None and variant not in VARIANTS:
        raise KeyError(variant)
    prose = variant in _PROSE_B21
    intended = variant in _INTENDED
    if not others:
        return "A"
    top_y = max(p.y for p in others)
    if not top_y > own.y:
        if any(p.y < own.y for p in others):
            return "B(1.1)"
        left = any(p.x < own.x for p in others)
        right = any(p.x > own.x for p in others)
        return "B(1.2)(i)" if left and right else APEX
    x0 = own.x
    h = top_y - own.y
    g_left = x0 - h * numbers.inv_sqrt3
    g_right = x0 + h * numbers.inv_sqrt3
    tops = sorted(p.x for p in others if p.y == top_y)
    if len(tops) == 1:
        xj = tops[0]
        if xj == x0:
            return "B(2.1)/axis"
        if prose and not g_left <= xj <= g_right:
            return "B(2.1)/go-line"
        return "B(2.1)/perpendicular"
    xmin, xmax = tops[0], tops[-1]
    left_between = xmin <= g_left <= xmax
    right_between = xmin <= g_right <= xmax
    if not (prose or intended) and not any(g_left <= x <= g_right for x in tops):
        return "B(2.2)/outside"
    if left_between and right_between:
        return "B(2.2.a)"
    if left_between or right_between:
        return "B(2.2.b)"
    if variant == MEET_TOP and (xmax < g_left or g_right < xmin):
        return "B(2.2)/outside"
    return "B(2.2.c)"


def float_destinations(own: Point, others: Sequence[Point], variant: str | None = None) -> tuple[Point, ...]:
    """:func:`destinations` over float coordinates (screening and plots; never a verdict)."""
    return destinations(own, others, variant, FLOAT)
