"""Symbolic execution of robograms: paths cover every input, destinations are exact polynomials."""

from __future__ import annotations

import random
from fractions import Fraction

import pytest

from algorithms.field import SQRT3
from algorithms.geometry import Point, point
from algorithms.registry import AlgorithmSpec, get_algorithm
from verify.proofs.convexity import convex_certificate
from verify.proofs.symbolic import NotSymbolic, Poly, robogram_paths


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
