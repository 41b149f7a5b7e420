"""The paper's claims, written with the claims API that claims of yours use (docs/your-claims.md).

Each function is the property one claim of the paper states, as the toolkit checks it;
:mod:`verify.claims.properties` registers them under the claims' ids (``lemma-8``,
``theorem-2``, ...). Import one the way you would import a claim of yours::

    verify replay FILE --claim verify.claims.paper:width_never_grows

Numbers are exact (``QSqrt3``); the points are ``algorithms.geometry.Point``.
"""

from __future__ import annotations

from collections.abc import Sequence

from algorithms import golines
from algorithms.field import SQRT3, brief
from algorithms.geometry import (
    Point,
    convex_hull,
    cross,
    diameter2,
    dist2,
    is_collinear,
    is_equilateral,
    is_in_closed_hull,
    isosceles_vertex,
    midpoint,
)
from verify.claims.api import ExecutionInfo, StepInfo, claim
from verify.claims.records import extremal_apex, extremal_lines, horizontal_width, on_extremal_lines, top_line
from verify.model.semantics import is_gathered

__all__ = [
    "all_collinear",
    "along_go_lines",
    "bounded_progress",
    "collinear_gathers",
    "collinear_same_destination",
    "convex_position_no_isosceles",
    "diagonal_midpoint",
    "extremal_apex_vertex",
    "formula_height",
    "gathers",
    "gathers_at_T",
    "hull_same_destination",
    "inside_extremal_lines",
    "inside_observed_hull",
    "positive_progress",
    "scalene_same_destination",
    "span_never_grows",
    "span_shrinks",
    "triangles_of",
    "two_equal_sides",
    "within_delta_gathers",
    "width_never_grows",
]


def _never_gathers(execution: ExecutionInfo) -> bool:
    loop = execution.loop
    return loop is not None and loop.valid and loop.never_gathers


def all_collinear(config: Sequence[Point]) -> bool:
    pts = sorted(set(config))
    return all(is_collinear(pts[0], pts[1], p) for p in pts[2:])


def _all_differ(step: StepInfo) -> bool:
    """Two or more robots computed a destination in the step, and no two agree."""
    dests = [r.dest for r in step.moves]
    return len(dests) >= 2 and len(set(dests)) == len(dests)


def triangles_of(config: Sequence[Point]) -> list[tuple[Point, Point, Point]]:
    a, b, c, d = config
    return [(a, b, c), (a, b, d), (a, c, d), (b, c, d)]


# -- every execution ---------------------------------------------------------------------


@claim("execution")
def gathers(execution: ExecutionInfo) -> tuple[int, str] | None:
    """The robots gather: broken by a valid loop that never gathers (Theorems 1 and 2)."""
    if _never_gathers(execution):
        assert execution.loop is not None
        return execution.loop.to, "a valid loop: the execution repeats for ever and never gathers"
    return None


@claim("step")
def span_never_grows(step: StepInfo) -> str | None:
    """Lemma 5: the span (the largest distance between two robots) never grows."""
    before, after = diameter2(step.before), diameter2(step.after)
    return f"span^2 grows from {brief(before)} to {brief(after)}" if after > before else None


@claim("step")
def inside_observed_hull(step: StepInfo) -> list[str]:
    """Every destination lies in the closed convex hull of what its robot saw (itself included)."""
    return [
        f"robot {r.robot}'s destination {r.dest} is outside the hull of what it saw"
        for r in step.moves
        if not is_in_closed_hull(r.dest, (r.start,) + r.seen)
    ]


# -- Algorithm 1 -------------------------------------------------------------------------


@claim("execution")
def collinear_gathers(execution: ExecutionInfo) -> tuple[int, str] | None:
    """Lemma 1: robots that start on one line gather."""
    return gathers(execution) if all_collinear(execution.positions[0]) else None


@claim("step")
def collinear_same_destination(step: StepInfo) -> str | None:
    """Lemma 1: robots on one line compute a common destination (two of them at least)."""
    if len(set(step.before)) < 2 or not all_collinear(step.before):
        return None
    return "collinear robots compute pairwise different destinations" if _all_differ(step) else None


def convex_position_no_isosceles(config: Sequence[Point]) -> bool:
    if len(config) != 4 or len(set(config)) != 4 or len(convex_hull(config)) != 4:
        return False
    return not any(isosceles_vertex(*t) or is_equilateral(*t) for t in triangles_of(config))


@claim("step")
def diagonal_midpoint(step: StepInfo) -> str | None:
    """Lemma 3: in convex position with no isosceles triangle, at least two robots go to the
    midpoint of the longest diagonal."""
    config = step.before
    if not convex_position_no_isosceles(config):
        return None
    hull = convex_hull(config)
    diagonals = [(hull[0], hull[2]), (hull[1], hull[3])]
    longest = max(dist2(*d) for d in diagonals)
    targets = {midpoint(*d) for d in diagonals if dist2(*d) == longest}
    hits = sum(1 for r in step.moves if r.dest in targets)
    if len(step.moves) >= 2 and hits < 2:
        return f"{hits} robot(s) go to the midpoint of the longest diagonal (at least 2 claimed)"
    return None


@claim("step")
def hull_same_destination(step: StepInfo) -> str | None:
    """Lemma 4 as stated: when every robot is on the hull, two compute a common destination."""
    config = step.before
    if len(config) != 4 or len(set(config)) != 4 or len(convex_hull(config)) < 3:
        return None
    hull = convex_hull(config)
    edges = [(hull[i], hull[(i + 1) % len(hull)]) for i in range(len(hull))]
    if not all(any(not cross(a, b, p) for a, b in edges) for p in config):
        return None  # some robot is strictly inside the hull
    return "robots on the hull compute pairwise different destinations" if _all_differ(step) else None


def two_equal_sides(a: Point, b: Point, c: Point) -> bool:
    ab, bc, ca = dist2(a, b), dist2(b, c), dist2(c, a)
    return ab == bc or bc == ca or ca == ab


@claim("step")
def scalene_same_destination(step: StepInfo) -> str | None:
    """Lemma 4, scalene reading: with no isosceles triangle, two robots compute a common destination."""
    config = step.before
    if len(config) != 4 or len(set(config)) != 4:
        return None
    if any(two_equal_sides(*t) for t in triangles_of(config)):
        return None  # an isosceles triangle, degenerate ones (a midpoint) included
    return "no two robots compute the same destination" if _all_differ(step) else None


@claim("step")
def span_shrinks(step: StepInfo) -> str | None:
    """Lemma 5, strict reading: the span shrinks in every round that starts ungathered."""
    before = diameter2(step.before)
    if not is_gathered(step.before) and not diameter2(step.after) < before:
        return f"span^2 stays at {brief(before)}"
    return None


@claim("execution")
def within_delta_gathers(execution: ExecutionInfo) -> tuple[int, str] | None:
    """Lemma 6: robots all single and within delta of each other gather within 3 rounds."""
    delta = getattr(execution.model, "delta", None)
    if delta is None:
        return None
    states = execution.positions
    for k, config in enumerate(states):
        if len(set(config)) == len(config) and diameter2(config) <= delta * delta:
            if _never_gathers(execution):
                return k, "all robots single and within delta, and the execution never gathers"
            g = execution.gathered_at  # gathered for good: every later state is gathered too
            if k + 3 < len(states) and (g is None or g > k + 3):
                return k, "all robots single and within delta, not gathered 3 rounds later"
    return None


# -- Algorithm 2 -------------------------------------------------------------------------


def _progress(step: StepInfo, bounded: bool) -> list[str]:
    """Vertical progress of completed cycles of robots below their topmost observed line.

    ``bounded``: the robot moves (its destination is not its own position: the proof of
    Lemma 7 says it "moves at least delta along the 60 degree line") and the gain is at
    least sin(60 degrees) times the guaranteed travel min(delta, |d - s|); otherwise: the
    gain is positive (a robot that stays gains nothing).
    """
    delta = getattr(step.model, "delta", None)
    out = []
    for r in step.moves:
        if not any(q.y > r.start.y for q in r.seen):
            continue  # on its topmost observed line
        gain = r.end.y - r.start.y
        if bounded and r.dest == r.start:
            out.append(f"robot {r.robot}, below its top line, does not move (its destination is its own position)")
            continue
        if bounded:
            way = dist2(r.start, r.dest)
            travel2 = way if delta is None or way < delta * delta else delta * delta
            bad = gain < 0 or 4 * gain * gain < 3 * travel2
            need = "at least sqrt(3)/2 * min(delta, |d - s|)"
        else:
            bad = not gain > 0
            need = "a positive gain"
        if bad:
            out.append(f"robot {r.robot}, below its top line, gains {brief(gain)} in y ({need} claimed)")
    return out


@claim("step")
def positive_progress(step: StepInfo) -> list[str]:
    """Lemma 7: a robot below its topmost observed line gains height when it moves."""
    return _progress(step, bounded=False)


@claim("step")
def bounded_progress(step: StepInfo) -> list[str]:
    """Lemma 7, bounded reading: it moves, and gains at least sqrt(3)/2 of its guaranteed travel."""
    return _progress(step, bounded=True)


@claim("step")
def along_go_lines(step: StepInfo) -> list[str]:
    """Lemma 7: robots below their top line move ("always moves", its proof says), vertically
    or along a 60/120-degree Go-line; a robot whose destination is its own position does not."""
    out = []
    for r in step.moves:
        if not any(q.y > r.start.y for q in r.seen):
            continue
        if r.dest == r.start:
            out.append(f"robot {r.robot}, below its top line, does not move (its destination is its own position)")
            continue
        dx, dy = r.end.x - r.start.x, r.end.y - r.start.y
        if dy < 0 or (dx and dy * dy != 3 * dx * dx):
            out.append(f"robot {r.robot} moves by ({brief(dx)}, {brief(dy)}), not vertically or along a Go-line")
    return out


@claim("step")
def width_never_grows(step: StepInfo) -> str | None:
    """Lemma 8 (Section 6.3): the horizontal width HW(t+1) <= HW(t), after every event."""
    before, after = horizontal_width(step.before), horizontal_width(step.after)
    return f"horizontal width grows from {brief(before)} to {brief(after)}" if after > before else None


@claim("execution")
def inside_extremal_lines(execution: ExecutionInfo) -> tuple[int, str] | None:
    """No robot crosses the initial extremal lines (the region below T)."""
    c1, c2 = extremal_lines(execution.positions[0])
    for k, config in enumerate(execution.positions):
        for i, p in enumerate(config):
            if p.y - SQRT3 * p.x > c1 or p.y + SQRT3 * p.x > c2:
                return k, f"robot {i} at {p} is outside the initial extremal lines"
    return None


@claim("execution")
def gathers_at_T(execution: ExecutionInfo) -> tuple[int, str] | None:
    """Lemma 9: the robots gather at T, where the initial extremal lines meet."""
    t = extremal_apex(*extremal_lines(execution.positions[0]))
    if _never_gathers(execution):
        assert execution.loop is not None
        return execution.loop.to, f"a valid loop that never gathers (T = {t})"
    k = execution.gathered_at
    if k is not None and execution.positions[k][0] != t:
        return k, f"gathered at {execution.positions[k][0]}, not at T = {t}"
    return None


@claim("execution")
def formula_height(execution: ExecutionInfo) -> tuple[int, str] | None:
    """Lemma 9's formula: robots that gather do so at the height Y_max(0) + sqrt3/2 d, d the
    distance between the extremal points (leftmost and rightmost) of the initial top line.
    Only the height: where on that line the meeting point lies is T's business (lemma-9)."""
    k = execution.gathered_at
    if k is None:
        return None
    y_max, lo, hi = top_line(execution.positions[0])
    height = y_max + SQRT3 / 2 * (hi - lo)
    at = execution.positions[k][0]
    if at.y == height:
        return None
    return k, f"gathered at {at}, not at the height Y_max(0) + sqrt3/2 d = {brief(height)} (d = {brief(hi - lo)})"


@claim("execution")
def extremal_apex_vertex(execution: ExecutionInfo) -> list[tuple[int, str]]:
    """Lemma 9's proof: an extremal robot that computes the equilateral triangle computes the
    vertex on its own extremal line when its partner is non-extremal, and T when the partner is
    on the other extremal line.

    Judged only on the cycles that compute the triangle: those whose case is
    :data:`algorithms.golines.APEX` (B(1.2)(ii), the algorithm's one equilateral rule), whose
    partner is the farthest position the robot saw on its line and whose destination is the
    apex. A destination that happens to make an equilateral triangle with some position (a
    vertical B(2.1) move, a Go-line point) is no apex the robot computed. "Extremal": on
    exactly one extremal line of the initial configuration.
    """
    lines = extremal_lines(execution.positions[0])
    t = extremal_apex(*lines)
    out = []
    for r in execution.moves:
        mine = on_extremal_lines(r.start, lines)
        others = [q for q in r.seen if q != r.start]
        if len(mine) != 1 or golines.case(r.start, others) != golines.APEX:
            continue
        [line] = mine
        partner = max(others, key=lambda q: q.x - r.start.x if q.x > r.start.x else r.start.x - q.x)
        if not (is_equilateral(r.start, partner, r.dest) and r.dest.y > r.start.y):
            continue  # not the apex (a replayed cycle of this case always goes there)
        theirs = on_extremal_lines(partner, lines)
        if theirs and line not in theirs and r.dest != t:
            out.append(
                (
                    r.step,
                    f"robot {r.robot} on an extremal line computes the apex {r.dest} with the extremal position "
                    f"{partner} of the other line, not T = {t}",
                )
            )
        elif not theirs and line not in on_extremal_lines(r.dest, lines):
            out.append(
                (
                    r.step,
                    f"robot {r.robot} on an extremal line computes the apex {r.dest} with the non-extremal position "
                    f"{partner}, off its own extremal line",
                )
            )
    return out
