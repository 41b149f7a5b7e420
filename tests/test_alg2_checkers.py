"""Algorithm 2's checkers judge what their claim says: per checker, hand-worked cycles of the
algorithm (exact, in Q(sqrt3)) that must not be flagged, and one that must.

Every destination below is worked out by hand and compared with ``algorithms.golines``
before a checker sees it, so each cycle is one the algorithm makes (the few records no
legal execution contains say so). The initial configuration I = (0, 0), (4, 0), (2, -1)
has the extremal lines y = sqrt3 x (line 1, through (0, 0)) and y + sqrt3 x = 4 sqrt3
(line 2, through (4, 0)), which meet at T = (2, 2 sqrt3).
"""

from __future__ import annotations

import itertools
from fractions import Fraction
from types import SimpleNamespace

import pytest

from algorithms import golines
from algorithms.field import SQRT3, exact
from algorithms.geometry import Point, is_equilateral, point
from verify.claims.properties import PROPERTIES
from verify.claims.records import MoveRecord, extremal_apex, extremal_lines
from verify.model.execution import Run
from verify.model.loops import LoopCheck

H = Fraction(1, 2)
R3 = SQRT3
I_ = (point(0, 0), point(4, 0), point(2, -1))
T = Point(exact(2), 2 * R3)


def P(x, y):
    return Point(exact(x), exact(y))


def pts(*xy):
    return tuple(P(x, y) for x, y in xy)


def cycle(start, seen, dest, variant=None, choice=0, stop=1, robot=0, step=1):
    """One completed cycle; ``dest`` (worked by hand) must be what the algorithm computes."""
    assert golines.destinations(start, seen, variant)[choice] == dest
    end = Point(start.x + stop * (dest.x - start.x), start.y + stop * (dest.y - start.y))
    return MoveRecord(robot, step, start, tuple(seen), dest, end)


def trace(initial, delta=None):
    return SimpleNamespace(initial=initial, model=SimpleNamespace(delta=delta), algorithm="golines", variant=None)


def one_step(name, config, r, delta=None):
    """The claim's violations on the single step in which ``r`` completes (others stay)."""
    after = tuple(r.end if i == r.robot else p for i, p in enumerate(config))
    run = Run((config, after), None, (False, False))
    return PROPERTIES[name][1](trace(config, delta), run, [r], None)


def execution(name, positions, records=(), gathered=None, loop=None):
    gathered = gathered if gathered is not None else tuple(False for _ in positions)
    run = Run(tuple(positions), None, tuple(gathered))
    return PROPERTIES[name][1](trace(positions[0]), run, list(records), loop)


def test_the_initial_lines_and_T():
    assert extremal_apex(*extremal_lines(I_)) == T


# -- the case the algorithm applies ---------------------------------------------------

_SIGHTS = pts((-3, 0), (2, 0), (0, -1), (0, 2), (1, 2), (-2, 2), (3, 2), (5, 2))


def _abs(v):
    return -v if v < 0 else v


def _expected(own, others, variant, name):
    """The destinations the named case prescribes, from its description alone (own at the
    origin); None for "one of the two intersections of a Go-line with L1"."""
    top = max(p.y for p in others)
    tops = sorted(p.x for p in others if p.y == top)
    both = {Point(-top / R3, top), Point(top / R3, top)}
    if name in ("A", "B(1.1)", "B(1.2)(i)"):
        return {own}
    if name == golines.APEX:
        far = max(others, key=lambda p: _abs(p.x))
        return {Point(far.x / 2, R3 / 2 * _abs(far.x))}
    if name == "B(2.1)/axis":
        return {Point(exact(0), top)}
    if name == "B(2.1)/perpendicular":
        return {Point(tops[0], R3 * _abs(tops[0]))}
    if name == "B(2.2.a)" or (name == "B(2.2)/outside" and variant != golines.MEET_TOP):
        return both
    if name in ("B(2.1)/go-line", "B(2.2.b)", "B(2.2)/outside"):  # intended-meet-top: the points' side
        return None
    corners = {Point(x, R3 * _abs(x)) for x in (tops[0], tops[-1])}  # B(2.2.c): Nearest picks among these
    if variant in ("intended-pseudocode", "intended-prose", golines.MEET_TOP):
        corners = {Point(exact(0), top) if c.x == 0 else c for c in corners}
    return corners


#: The cases each variant has (A, nothing seen, is asked on its own).
_REACHED = {
    "pseudocode": {"B(2.2)/outside"},
    "prose": {"B(2.1)/go-line"},
    "intended-pseudocode": set(),
    "intended-prose": {"B(2.1)/go-line"},
    "intended-meet-top": {"B(2.1)/go-line", "B(2.2)/outside"},
}


@pytest.mark.parametrize("variant", list(golines.VARIANTS))
def test_case_names_the_branch_that_gives_the_destinations(variant):
    own = point(0, 0)
    reached = set()
    for k in (1, 2, 3):
        for others in itertools.combinations(_SIGHTS, k):
            name = golines.case(own, others, variant)
            reached.add(name)
            got = set(golines.destinations(own, others, variant))
            want = _expected(own, others, variant, name)
            if want is None:
                top = max(p.y for p in others)
                [g] = got
                assert g.y == top and _abs(g.x) == top / R3, (others, name)
            elif name == "B(2.2.c)":
                assert got and got <= want, (others, name)
            else:
                assert got == want, (others, name)
    every = set(golines.CASES) - {"A", "B(2.2)/outside", "B(2.1)/go-line"}
    assert reached == every | _REACHED[variant]
    assert golines.case(own, (), variant) == "A"
    assert set(golines.destinations(own, (), variant)) == {own}


def test_case_of_an_apex_and_of_the_cycles_that_only_look_like_one():
    # B(1.2)(ii) is the same in every variant; a vertical move is B(2.1), never an apex
    for v in golines.VARIANTS:
        assert golines.case(point(0, 0), pts((2, 0)), v) == golines.APEX
        assert golines.case(point(0, 0), pts((0, 2), (1, 1)), v) == "B(2.1)/axis"
    with pytest.raises(KeyError):
        golines.case(point(0, 0), pts((2, 0)), "intended")


# -- lemma-7/progress --------------------------------------------------------------------


def test_lemma_7_progress():
    config = pts((0, 0), (0, 3), (1, 3), (0, -5))
    # straight up the axis, stopped a third of the way: gains 1
    up = cycle(point(0, 0), pts((0, 3)), point(0, 3), stop=Fraction(1, 3))
    assert one_step("lemma-7/progress", config, up) == []
    # on its top line a robot that waits is no robot below its line: not judged
    wait = cycle(point(0, 3), pts((0, -5)), point(0, 3), robot=1)
    assert one_step("lemma-7/progress", config, wait) == []
    # the literal freeze: corners (0, 3) and (1, 3), the one on its axis gives its own point
    frozen = cycle(point(0, 0), pts((0, 3), (1, 3)), point(0, 0), "pseudocode")
    [v] = one_step("lemma-7/progress", config, frozen)
    assert "gains 0" in v.detail
    # the intended reading: the corner on the axis is reached up it, (0, 3), 3 away; the other
    # corner's perpendicular point (1, sqrt3) is 2 away and Nearest takes it
    closed = cycle(point(0, 0), pts((0, 3), (1, 3)), Point(exact(1), R3), "intended-pseudocode")
    assert one_step("lemma-7/progress", config, closed) == []


# -- lemma-7/bounded ---------------------------------------------------------------------


def test_lemma_7_bounded():
    delta = exact(Fraction(1, 10))
    config = pts((0, 0), (-1, 3), (2, 3), (0, -5))
    # B(2.2.b): only the right Go-line meets L1 between -1 and 2, at (sqrt3, 3), 2 sqrt3 away;
    # stopped after exactly delta: stop = delta / (2 sqrt3) = sqrt3/60, gain sqrt3/20 = sqrt3/2 delta
    stop = R3 / 60
    go = cycle(point(0, 0), pts((-1, 3), (2, 3)), Point(R3, exact(3)), stop=stop)
    assert golines.case(point(0, 0), pts((-1, 3), (2, 3))) == "B(2.2.b)"
    assert go.end == Point(exact(Fraction(1, 20)), R3 / 20)
    assert one_step("lemma-7/bounded", config, go, delta) == []  # on the bound: not below it
    # a destination nearer than delta: the guarantee is its distance, reached in full
    near = cycle(point(0, 0), pts((0, Fraction(1, 20))), P(0, Fraction(1, 20)))
    assert one_step("lemma-7/bounded", config, near, delta) == []
    # half of that travel (no legal non-rigid move stops there): below sqrt3/2 delta
    short = cycle(point(0, 0), pts((-1, 3), (2, 3)), Point(R3, exact(3)), stop=stop / 2)
    [v] = one_step("lemma-7/bounded", config, short, delta)
    assert "at least sqrt(3)/2" in v.detail


# -- lemma-7/go-lines --------------------------------------------------------------------


def test_lemma_7_go_lines():
    config = pts((0, 0), (-1, 3), (2, 3), (0, -5))
    go = cycle(point(0, 0), pts((-1, 3), (2, 3)), Point(R3, exact(3)), stop=H)  # 60 degrees
    up = cycle(point(0, 0), pts((0, 3)), point(0, 3), stop=H)  # vertical
    perp = cycle(point(0, 0), pts((3, 1)), Point(exact(3), 3 * R3), "pseudocode")  # its Go-line, beyond L1
    for r in (go, up, perp):
        assert one_step("lemma-7/go-lines", config, r) == []
    # no rule sends a robot below its line off these directions: a record of such a move is flagged
    sideways = MoveRecord(0, 1, point(0, 0), pts((0, 3)), point(1, 1), point(1, 1))
    [v] = one_step("lemma-7/go-lines", config, sideways)
    assert "not vertically or along a Go-line" in v.detail


# -- lemma-8 -----------------------------------------------------------------------------


def test_lemma_8_width():
    # B(2.1) inside the Go-lines: the perpendicular from (2, 2 sqrt3) meets the Go-line there; width 4 -> 2
    config = (point(0, 0), point(4, 0), Point(exact(2), 2 * R3))
    inward = cycle(point(0, 0), (config[2],), config[2], "prose")
    assert one_step("lemma-8", config, inward) == []
    # the pseudocode's first branch, both points of L1 outside the Go-lines: the left one
    # (-sqrt3/3, 1) points away from both, width 4 -> 4 + sqrt3/3
    config = pts((0, 0), (3, 1), (4, 1))
    away = cycle(point(0, 0), config[1:], Point(-R3 / 3, exact(1)), "pseudocode", choice=0)
    [v] = one_step("lemma-8", config, away)
    assert "grows from 4 to 4 + 1/3*sqrt(3)" in v.detail
    # the intended reading takes the nearer corner's perpendicular, (3, 3 sqrt3): width 4 -> 1
    corner = cycle(point(0, 0), config[1:], Point(exact(3), 3 * R3), "intended-pseudocode")
    assert one_step("lemma-8", config, corner) == []


# -- no-cross-T --------------------------------------------------------------------------


def test_no_cross_t():
    # an extremal robot's apex with the other extremal robot is T itself: on both lines, inside
    to_t = cycle(point(0, 0), pts((4, 0)), T)
    assert execution("no-cross-T", [I_, (T, I_[1], I_[2])], [to_t]) == []
    # the pseudocode's perpendicular from (3, 1), outside the Go-lines, lands at (3, 3 sqrt3):
    # y + sqrt3 x = 6 sqrt3 > 1 + 3 sqrt3, across line 2 of (0, 0), (3, 1), (0, -1)
    start = pts((0, 0), (3, 1), (0, -1))
    over = cycle(point(0, 0), pts((3, 1)), Point(exact(3), 3 * R3), "pseudocode")
    [v] = execution("no-cross-T", [start, (over.end, start[1], start[2])], [over])
    assert v.step == 1 and "outside the initial extremal lines" in v.detail
    # the prose goes to the Go-line's meeting point with L1, (sqrt3/3, 1): on line 1, inside
    prose = cycle(point(0, 0), pts((3, 1)), Point(R3 / 3, exact(1)), "prose")
    assert execution("no-cross-T", [start, (prose.end, start[1], start[2])], [prose]) == []


# -- lemma-9 -----------------------------------------------------------------------------


def test_lemma_9_gathers_at_t():
    at_t = (T, T, T)
    assert execution("lemma-9", [I_, at_t], gathered=(False, True)) == []
    # not gathered (yet), and no loop: a finite run says nothing of where they gather
    assert execution("lemma-9", [I_, I_]) == []
    elsewhere = (Point(exact(2), R3),) * 3
    [v] = execution("lemma-9", [I_, elsewhere], gathered=(False, True))
    assert v.step == 1 and "not at T = (2, 2*sqrt(3))" in v.detail
    loop = LoopCheck(True, 0, never_gathers=True)
    [v] = execution("lemma-9", [I_, I_], loop=loop)
    assert "never gathers" in v.detail


# -- lemma-9/formula ---------------------------------------------------------------------


def test_lemma_9_formula_judges_the_height():
    # L1(t0) = {(0, 2), (2, 2)}: d = 2, Y_max(0) + sqrt3/2 d = 2 + sqrt3 (and T = (1, 2 + sqrt3))
    start = pts((0, 2), (2, 2), (1, 0))
    apex = Point(exact(1), 2 + R3)
    assert extremal_apex(*extremal_lines(start)) == apex
    assert execution("lemma-9/formula", [start, (apex,) * 3], gathered=(False, True)) == []
    # the formula's height, elsewhere on that line: the formula holds (where is lemma-9's business)
    aside = (Point(exact(5), 2 + R3),) * 3
    assert execution("lemma-9/formula", [start, aside], gathered=(False, True)) == []
    assert execution("lemma-9", [start, aside], gathered=(False, True)) != []
    low = (point(1, 3),) * 3
    [v] = execution("lemma-9/formula", [start, low], gathered=(False, True))
    assert "not at the height Y_max(0) + sqrt3/2 d = 2 + sqrt(3) (d = 2)" in v.detail
    # never gathered: nothing to judge
    assert execution("lemma-9/formula", [start, start]) == []


# -- lemma-9/extremal-apex ---------------------------------------------------------------


def test_lemma_9_extremal_apex_judges_only_the_apex_it_computes():
    # the false alarm: (0, 0), on line 1, sees one point of L1 on its axis, (0, 2 sqrt3), and
    # (3, sqrt3) on line 2 below it; it goes straight up (B(2.1)), and its destination makes an
    # equilateral triangle (sides 2 sqrt3) with (3, sqrt3), which is not T: no apex computed
    seen = (Point(exact(0), 2 * R3), Point(exact(3), R3))
    up = cycle(point(0, 0), seen, seen[0])
    assert golines.case(point(0, 0), seen) == "B(2.1)/axis"
    assert is_equilateral(up.start, seen[1], up.dest) and up.dest != T
    assert execution("lemma-9/extremal-apex", [I_, I_], [up]) == []
    # apexes computed as the proof says: with the non-extremal (2, 0) on line 1, with (4, 0) at T
    on_line = cycle(point(0, 0), pts((2, 0)), Point(exact(1), R3))
    to_t = cycle(point(0, 0), pts((4, 0)), T)
    assert execution("lemma-9/extremal-apex", [I_, I_], [on_line, to_t]) == []
    # a partner across line 1, (-2, 0): the apex (-1, sqrt3) is off line 1
    off = cycle(point(0, 0), pts((-2, 0)), Point(exact(-1), R3))
    [v] = execution("lemma-9/extremal-apex", [I_, I_], [off])
    assert "non-extremal position (-2, 0), off its own extremal line" in v.detail
    # above T, (3, 3 sqrt3) on line 1 and (1, 3 sqrt3) on line 2: their apex (2, 4 sqrt3) is not T
    pair = (Point(exact(3), 3 * R3), Point(exact(1), 3 * R3))
    above = cycle(pair[0], pair[1:], Point(exact(2), 4 * R3))
    [v] = execution("lemma-9/extremal-apex", [I_, I_], [above])
    assert "of the other line, not T = (2, 2*sqrt(3))" in v.detail


# -- theorem-2 ---------------------------------------------------------------------------


def test_theorem_2():
    assert execution("theorem-2", [I_, I_]) == []  # a finite prefix refutes nothing
    assert execution("theorem-2", [I_, I_], loop=LoopCheck(False, 0, "no similarity")) == []
    assert execution("theorem-2", [I_, (T,) * 3], gathered=(False, True), loop=LoopCheck(True, 1)) == []
    [v] = execution("theorem-2", [I_, I_], loop=LoopCheck(True, 0, never_gathers=True))
    assert v.step == 0 and "never gathers" in v.detail
