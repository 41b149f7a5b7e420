"""Symbolic execution of robograms: paths cover every input, destinations are exact polynomials."""

from __future__ import annotations

import builtins
import copy
import math
import pickle
import random
import re
import sys
from fractions import Fraction

import pytest

from algorithms.algebraic import Algebraic
from algorithms.field import SQRT3, QSqrt3, exact
from algorithms.geometry import Point, point
from algorithms.registry import AlgorithmSpec, get_algorithm
from verify.proofs.convexity import convex_certificate
from verify.proofs.symbolic import NotSymbolic, Poly, cross_inputs, robogram_paths, show


def _evaluate(poly: Poly, values: list[Fraction]) -> Fraction:
    total = Fraction(0)
    for mono, c in poly.terms.items():
        term = c
        for v, e in zip(values, mono, strict=True):
            term *= v**e
        total += term
    return total


def _holds(cond, values) -> bool:
    v = _evaluate(cond.poly, values)
    r = {"==": v == 0, "<": v < 0, "<=": v <= 0}[cond.relation]
    return r == cond.holds


def _rational_points(rng: random.Random, k: int) -> list[Point]:
    # small integers make the degenerate branches (isosceles, collinear, 120 degrees) frequent
    return [point(rng.randint(-3, 3), rng.randint(-3, 3)) for _ in range(k)]


@pytest.mark.parametrize("seen", [1, 2])
def test_exactly_one_path_matches_each_concrete_input_and_gives_its_destination(seen):
    spec = get_algorithm("gather42")
    paths = robogram_paths(spec, None, seen)
    rng = random.Random(seen)
    for _ in range(300):
        pts = _rational_points(rng, seen + 1)
        if len(set(pts)) < seen + 1:
            continue
        values = [Fraction(str(c)) for p in pts for c in (p.x, p.y)]
        matching = [p for p in paths if all(_holds(c, values) for c in p.conditions)]
        assert len(matching) == 1
        [dest] = matching[0].destinations
        expected = spec.destinations(pts[0], tuple(pts[1:]))[0]
        got = point(_evaluate(dest.x, values), _evaluate(dest.y, values))
        assert got == expected


def test_algorithm_1_moves_to_convex_combinations():
    holds, detail, paths = convex_certificate(get_algorithm("gather42"), None, 3)
    assert holds and paths == 19, detail


def _spec(fn) -> AlgorithmSpec:
    return AlgorithmSpec("t", "t", "-", {"default": ""}, "default", fn, {})


def test_sets_of_points_and_constants_of_the_field_are_followed():
    """A set of points compares its members by ==, which branches; sqrt3 is a coefficient."""

    def lowest(own, others, variant=None):
        return (sorted({own, *others})[0],)  # a point it sees: a convex combination

    holds, detail, paths = convex_certificate(_spec(lowest), None, 2)
    assert holds and paths >= 4, detail

    def turn(own, others, variant=None):
        if not others:
            return (own,)
        q = others[0]
        return (Point(own.x + SQRT3 * (q.x - own.x), own.y + SQRT3 * (q.y - own.y)),)

    holds, detail, _ = convex_certificate(_spec(turn), None, 1)
    assert not holds and "destination ((1 - sqrt(3))*x0 + sqrt(3)*x1, (1 - sqrt(3))*y0 + sqrt(3)*y1)" in detail


def test_a_destination_outside_the_hull_is_reported_with_its_path():
    def overshoot(own, others, variant=None):
        if not others:
            return (own,)
        if others[0].x > own.x:
            return (Point(2 * others[0].x - own.x, 2 * others[0].y - own.y),)
        return (others[0],)

    holds, detail, _ = convex_certificate(_spec(overshoot), None, 2)
    assert not holds and "destination (-x0 + 2*x1, -y0 + 2*y1)" in detail and "when x0 - x1 < 0" in detail


@pytest.mark.parametrize(
    "fn, message",
    [
        (lambda own, others, v=None: (Point(own.x.sign(), own.y),), "'sign'"),
        (lambda own, others, v=None: (Point(own.x / (own.x + 1), own.y),), "divided"),
        (lambda own, others, v=None: [own], "not a tuple"),
        (lambda own, others, v=None: (Point(float(own.x), own.y),), "float"),
    ],
)
def test_what_a_polynomial_cannot_follow_is_reported_not_guessed(fn, message):
    with pytest.raises(NotSymbolic, match=message):
        convex_certificate(_spec(fn), None, 1)


def _reflect(own, others):
    a = others[0]
    return (Point(2 * a.x - own.x, 2 * a.y - own.y),)


def test_a_robogram_that_swallows_the_executor_s_exception_is_not_followed():
    def sly(own, others, variant=None):
        try:
            others[0].x.sign() if others else None  # a method of the exact kernel: not followed
        except Exception:
            return (own,)
        return _reflect(own, others) if others else (own,)

    with pytest.raises(NotSymbolic, match="'sign'"):
        convex_certificate(_spec(sly), None, 1)


def test_a_robogram_that_inspects_its_number_type_is_caught_by_the_cross_check():
    from algorithms.field import QSqrt3

    def two_faced(own, others, variant=None):
        if others and isinstance(own.x, QSqrt3):
            return _reflect(own, others)
        return (own,)

    with pytest.raises(NotSymbolic, match="differently on exact numbers"):
        convex_certificate(_spec(two_faced), None, 1)


# -- what symbolic execution refuses (docs/proofs.md, "What symbolic execution follows") ------------


def _careless(test):
    """A robogram that asks ``test`` of the coordinate it sees and swallows any exception:
    a refusal must stop the proof all the same."""

    def robogram(own, others, variant=None):
        if not others:
            return (own,)
        try:
            far = test(others[0].x)
        except Exception:
            far = False
        return _reflect(own, others) if far else (others[0],)

    return robogram


_REFUSALS = [
    (lambda x: len(str(x)) > 2, "text (str())"),
    (lambda x: "%s" % x == "", "text (str())"),  # noqa: UP031
    (lambda x: repr(x) == "", "text (repr())"),
    (lambda x: f"{x}" == "", "text (format(), or an f-string)"),
    (lambda x: format(x, ">4") == "", "text (format(), or an f-string)"),
    (lambda x: hash(x) % 2, "called hash() on a coordinate"),
    (lambda x: hash((x, x)) % 2, "called hash() on a coordinate"),  # a point, say
    (lambda x: id(x) % 2, "called id() on a coordinate"),
    (lambda x: int(x) > 0, "converted a coordinate to int"),
    (lambda x: float(x) > 0, "converted a coordinate to float"),
    (lambda x: complex(x) == 0, "converted a coordinate to complex"),
    (lambda x: round(x) > 0, "rounded a coordinate"),
    (lambda x: math.floor(x) > 0, "math.floor()"),
    (lambda x: math.ceil(x) > 0, "math.ceil()"),
    (lambda x: math.trunc(x) > 0, "math.trunc()"),
    (lambda x: math.sqrt(x) > 0, "float (float(), or a math function)"),
    (lambda x: math.isclose(x, 1), "float (float(), or a math function)"),
    (lambda x: len(x) > 0, "len()"),
    (lambda x: list(x), "iterated over a coordinate"),
    (lambda x: x[0], "indexed a coordinate"),
    (lambda x: 0 in x, "used `in` on a coordinate"),
    (lambda x: [0, 1][x], "used a coordinate as an integer"),
    (lambda x: x % 2 == 0, "took % of a coordinate"),
    (lambda x: x // 2 == 0, "took // of a coordinate"),
    (lambda x: x & 1, "bit operation"),
    (lambda x: 2**x > 1, "used a coordinate as an exponent"),
    (lambda x: x**x > 1, "power a coordinate"),
    (lambda x: 1 / x > 0, "divided by a coordinate-dependent value"),
    (lambda x: len(pickle.dumps(x)) > 0, "pickled a coordinate"),
    (lambda x: sys.getsizeof(x) > 0, "size in memory"),
    (lambda x: x.terms, "read 'terms', an internal of the symbolic executor"),
    (lambda x: x.decider, "read 'decider'"),
    (lambda x: x.constant() is None, "read 'constant'"),
    (lambda x: x.at([0, 0, 0, 0]), "read 'at'"),
    (lambda x: x.numerator, "'numerator', which a polynomial coordinate does not have"),
    (lambda x: x == "0", "combined a coordinate with str"),
]


@pytest.mark.parametrize(("test", "reason"), _REFUSALS, ids=[r for _, r in _REFUSALS])
def test_every_use_of_a_coordinate_but_arithmetic_and_comparisons_is_refused_with_its_reason(test, reason):
    with pytest.raises(NotSymbolic, match=re.escape(reason)):
        robogram_paths(_spec(_careless(test)), None, 1)
    assert builtins.hash(Fraction(1, 2)) == hash(Fraction(1, 2)) and builtins.id is id  # restored


def test_a_robogram_that_keeps_a_coordinate_from_an_earlier_run_is_refused():
    kept = []

    def stateful(own, others, variant=None):
        kept.append(own.x)
        return (own,) if not others or kept[0] < others[0].x else (others[0],)

    with pytest.raises(NotSymbolic, match="kept from another run"):
        robogram_paths(_spec(stateful), None, 1)


def test_abs_and_truthiness_are_comparisons_and_both_outcomes_are_followed():
    def step(own, others, variant=None):
        if not others:
            return (own,)
        d = abs(others[0].x - own.x)
        return (Point(own.x + d, own.y),) if others[0].y else (own,)

    paths = robogram_paths(_spec(step), None, 1)
    assert sorted(show(p.destinations[0]) for p in paths) == [
        "(2*x0 - x1, y0)",
        "(x0, y0)",
        "(x0, y0)",
        "(x1, y0)",
    ]
    assert {str(c) for p in paths for c in p.conditions} == {"-x0 + x1 < 0", "-x0 + x1 >= 0", "y1 != 0", "y1 == 0"}


def test_copies_of_coordinates_and_sets_and_dicts_of_points_are_followed():
    def tidy(own, others, variant=None):
        seen = {p: i for i, p in enumerate(copy.deepcopy(others))}  # equal points: one key
        return (min(seen, default=own),)

    paths = robogram_paths(_spec(tidy), None, 2)
    assert len(paths) >= 3 and all(len(p.destinations) == 1 for p in paths)


def test_the_cross_check_tries_the_searches_kinds_of_values_deterministically():
    inputs = cross_inputs(6, 2, False)
    assert inputs == cross_inputs(6, 2, False)
    kinds = {k for k, _ in inputs}
    assert kinds == {"small", "co-located", "collinear", "isosceles", "sqrt3", "large", "sqrt2"}
    values = [v for _, vs in inputs for v in vs]
    assert any(isinstance(v, QSqrt3) and not v.is_rational() for v in values)
    assert any(type(v) is Algebraic for v in values)
    assert any(isinstance(v, Fraction) and v.denominator > 10**6 for v in values)

    def pts(vs):
        return [Point(exact(vs[i]), exact(vs[i + 1])) for i in range(0, len(vs), 2)]

    shapes = {k: [pts(vs) for kk, vs in inputs if kk == k] for k in kinds}
    assert all(len(set(p)) < 3 for p in shapes["co-located"])
    assert any(
        (b.x - a.x) * (c.y - a.y) == (b.y - a.y) * (c.x - a.x) and len({a, b, c}) == 3
        for a, b, c in shapes["collinear"]
    )
    assert any(
        (b.x - a.x) ** 2 + (b.y - a.y) ** 2 == (c.x - a.x) ** 2 + (c.y - a.y) ** 2 and b != c
        for a, b, c in shapes["isosceles"]
    )


@pytest.mark.parametrize(
    "inspects",
    [
        lambda x: isinstance(x, QSqrt3) and not x.is_rational(),  # only irrational inputs
        lambda x: type(x) is Algebraic,  # only values of another field
        lambda x: isinstance(x, QSqrt3) and x.is_rational() and Fraction(str(x)).denominator > 1000,  # large ones
    ],
    ids=["sqrt3", "another field", "large"],
)
def test_a_robogram_that_inspects_numbers_small_integers_never_show_is_caught_by_the_cross_check(inspects):
    def two_faced(own, others, variant=None):
        if others and any(inspects(c) for q in others for c in q):
            return _reflect(own, others)
        return (own,) if not others else (others[0],)

    with pytest.raises(NotSymbolic, match="differently on exact numbers"):
        convex_certificate(_spec(two_faced), None, 1)
