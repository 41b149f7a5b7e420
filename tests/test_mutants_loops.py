"""Lasso validation on hand-built positions: the similarity search (translations, mirrors,
the y-axis group), fairness over the cycles of the relabelling, the open ASYNC cycles, the
shrinking rule for partial stops and every reason a loop is refused."""

from __future__ import annotations

from fractions import Fraction

from algorithms.field import SQRT3, exact
from algorithms.geometry import Point, Similarity, point
from verify.model.asynchrony import Cycle
from verify.model.loops import LoopCheck, _cycles_match, check_loop, find_similarity, never_acting
from verify.model.model import Model

FREE = Model("ssync", 3, (1, 2), False, exact(1) / 10)
YAXIS = Model("ssync", 3, (1, 2), False, exact(1) / 10, "y-axis")
TRI = (point(0, 0), point(2, 0), point(0, 1))


def images(s: Similarity, config, robot_map):
    """final[robot_map[i]] = s(config[i])."""
    out: list[Point | None] = [None] * len(config)
    for i, p in enumerate(config):
        out[robot_map[i]] = s.apply(p)
    return tuple(out)


def test_find_similarity_recovers_the_map():
    s = Similarity(exact(0), exact(2), False, exact(1), exact(5))  # turn 90 degrees, scale 2, shift
    final = images(s, TRI, (0, 1, 2))
    found = find_similarity(TRI, final, (0, 1, 2), FREE)
    assert found is not None and found.apply(point(7, 3)) == s.apply(point(7, 3))
    # a relabelling: robot i's role passes to robot robot_map[i]
    rmap = (2, 0, 1)
    final2 = images(s, TRI, rmap)
    assert find_similarity(TRI, final2, rmap, FREE) is not None
    assert find_similarity(TRI, final2, (0, 1, 2), FREE) is None


def test_find_similarity_tries_the_mirror_image():
    m = Similarity(exact(1), exact(0), True, exact(3), exact(0))  # (x, y) -> (x + 3, -y)
    final = images(m, TRI, (0, 1, 2))
    found = find_similarity(TRI, final, (0, 1, 2), FREE)
    assert found is not None and found.mirror and found.apply(point(1, 1)) == point(4, -1)
    # the first robot shares its point with others: the second point is the first distinct one
    base = (point(0, 0), point(0, 0), point(2, 0), point(0, 1))
    found = find_similarity(base, images(m, base, (0, 1, 2, 3)), (0, 1, 2, 3), FREE)
    assert found is not None and found.apply(point(0, 1)) == point(3, -1)


def test_find_similarity_respects_the_frame_group():
    rot = Similarity.rotation(1)
    final = images(rot, TRI, (0, 1, 2))
    assert find_similarity(TRI, final, (0, 1, 2), FREE) is not None
    assert find_similarity(TRI, final, (0, 1, 2), YAXIS) is None
    flip_x = Similarity(exact(-2), exact(0), True, exact(0), exact(1))  # (x, y) -> (-2x, 2y + 1)
    found = find_similarity(TRI, images(flip_x, TRI, (0, 1, 2)), (0, 1, 2), YAXIS)
    assert found is not None and found.apply(point(1, 1)) == point(-2, 3)


def test_find_similarity_of_a_gathered_configuration_is_a_translation():
    base = (point(1, 1),) * 3
    found = find_similarity(base, (point(4, -1),) * 3, (0, 1, 2), YAXIS)
    assert found is not None and found.apply(point(0, 0)) == point(3, -2) and found.scale2() == 1
    # a single robot
    found = find_similarity((point(1, 1),), (point(0, 5),), (0,), FREE)
    assert found is not None and found.apply(point(1, 1)) == point(0, 5)
    # a spread configuration is not the image of a gathered one
    assert find_similarity(base, TRI, (0, 1, 2), FREE) is None
    # nor a gathered one the image of a spread one (two distinct points onto one)
    assert find_similarity(TRI, base, (0, 1, 2), FREE) is None


def testnever_acting_robots_follow_the_cycles_of_the_relabelling():
    assert never_acting({0, 1, 2, 3}, (0, 1, 2, 3)) == []
    assert never_acting({3}, (0, 1, 2, 3)) == [0, 1, 2]
    assert never_acting({3}, (1, 2, 0, 3)) == [0, 1, 2]
    assert never_acting({0}, (1, 2, 0, 3)) == [3]
    assert never_acting({2}, (1, 0, 3, 2)) == [0, 1]
    assert never_acting({1, 3}, (1, 0, 3, 2)) == []
    assert never_acting(set(), (2, 3, 0, 1)) == [0, 1, 2, 3]
    assert never_acting({4}, (1, 2, 3, 4, 0)) == []  # one cycle of five


def test_open_cycles_must_correspond():
    s = Similarity.translation(1, 0)
    c = Cycle(point(0, 0), point(2, 0), exact(1) / 2)
    moved = Cycle(point(1, 0), point(3, 0), exact(1) / 2)
    assert _cycles_match(s, (c, None), (moved, None), (0, 1))
    assert _cycles_match(s, (None, c), (moved, None), (1, 0))
    assert not _cycles_match(s, (c, None), (None, moved), (0, 1))
    assert not _cycles_match(s, (None, None), (moved, None), (0, 1))
    assert not _cycles_match(s, (c, None), (Cycle(point(1, 0), point(3, 0), exact(1) / 3), None), (0, 1))
    assert not _cycles_match(s, (c, None), (Cycle(point(0, 0), point(3, 0), exact(1) / 2), None), (0, 1))
    assert not _cycles_match(s, (c, None), (Cycle(point(1, 0), point(2, 0), exact(1) / 2), None), (0, 1))
    assert _cycles_match(s, (None, None), (None, None), (0, 1))


def test_a_valid_loop():
    s = Similarity.rotation(4)  # 120 degrees about the origin: an equilateral triangle
    eq = (point(2, 0), Point(exact(-1), SQRT3), Point(exact(-1), -SQRT3))
    rmap = (1, 2, 0)
    final = images(s, eq, rmap)
    assert final == eq
    out = check_loop([eq, eq], 0, rmap, FREE, acting={0}, partial=True, gathered=(False, False))
    assert out.valid and out.to == 0 and out.reason is None and out.never_gathers
    assert out.scale2 == 1  # partial stops are fine when nothing shrinks
    out = check_loop([eq, eq], 0, rmap, FREE, acting={0}, partial=False, gathered=(False, True))
    assert out.valid and not out.never_gathers
    out = check_loop([eq, eq], 0, rmap, FREE, acting={0}, partial=False)
    assert out.valid and out.never_gathers


def test_each_refused_loop_is_explained():
    tri2 = tuple(Point(p.x / 2, p.y / 2) for p in TRI)  # TRI halved
    positions = [TRI, TRI, tri2]
    ident = (0, 1, 2)
    out = check_loop(positions, 2, ident, FREE, acting={0, 1, 2}, partial=False)
    assert out.valid is False and out.to == 2
    assert out.reason == "loop.to must be in 0..1 (a loop repeats at least one step)"
    out = check_loop(positions, -1, ident, FREE, acting={0, 1, 2}, partial=False, cycles=[(None,) * 3] * 3)
    assert out.reason == "loop.to must be in 0..1 (a loop repeats at least one event)"
    out = check_loop(positions, 0, (0, 1, 1), FREE, acting={0, 1, 2}, partial=False)
    assert out.valid is False and out.to == 0 and out.reason == "loop.robot_map must be a permutation of 0..2"
    out = check_loop(positions, 0, (0, 1), FREE, acting={0, 1, 2}, partial=False)
    assert out.reason == "loop.robot_map must be a permutation of 0..2"
    out = check_loop(positions, 0, (1, 0, 2), FREE, acting={0, 1, 2}, partial=False)
    assert out.valid is False and out.to == 0
    assert out.reason == "the final state is not a similar copy of the one after step 0 under this robot_map"
    assert out.similarity is None and out.scale2 is None
    turned = images(Similarity.rotation(1), TRI, ident)
    out = check_loop([TRI, turned], 0, ident, YAXIS, acting={0, 1, 2}, partial=False)
    assert out.reason == (
        "the final state is not a similar copy of the one after step 0 under this robot_map"
        " (frame group: y-axis preserving)"
    )
    # halved: fine with full moves, refused with a partial stop
    out = check_loop(positions, 1, ident, FREE, acting={0, 1, 2}, partial=False)
    assert out.valid and out.scale2 == Fraction(1, 4)
    out = check_loop(positions, 1, ident, FREE, acting={0, 1, 2}, partial=True)
    assert out.valid is False and out.to == 1 and "shrinks the configuration" in out.reason
    assert out.similarity is not None
    # grown: a partial stop is fine
    out = check_loop([tri2, TRI], 0, ident, FREE, acting={0, 1, 2}, partial=True)
    assert out.valid and out.scale2 == 4
    out = check_loop(positions, 1, ident, FREE, acting={0, 2}, partial=False)
    assert (
        out.valid is False
        and out.to == 1
        and out.reason == ("robots [1] never act in the repeated part, so the infinite execution would not be fair")
    )
    assert out.similarity is not None


def test_async_loops_compare_the_open_cycles():
    ident = (0, 1, 2)
    s = Similarity.translation(1, 0)
    shifted = images(s, TRI, ident)
    open0 = Cycle(TRI[0], point(1, 0), exact(1) / 2)
    open1 = Cycle(shifted[0], point(2, 0), exact(1) / 2)
    cycles = [(open0, None, None), (open1, None, None)]
    out = check_loop([TRI, shifted], 0, ident, FREE, acting={0, 1, 2}, partial=False, cycles=cycles)
    assert out.valid
    wrong = [(open0, None, None), (Cycle(shifted[0], point(3, 0), exact(1) / 2), None, None)]
    out = check_loop([TRI, shifted], 0, ident, FREE, acting={0, 1, 2}, partial=False, cycles=wrong)
    assert not out.valid and out.reason is not None and "after event 0" in out.reason


def test_loop_check_scale2_property():
    assert LoopCheck(False, 0).scale2 is None
    assert LoopCheck(True, 0, None, Similarity.scaling(3)).scale2 == 9
