"""Real number fields, worked by hand: Q(sqrt2), Q(sqrt3)(cbrt2), and a cubic with three
real roots whose interval picks the root; the number text, its round trip and its refusals.

Expected values come from identities worked out on paper (Pell equations, the factorisation
c^3 - 1 = (c - 1)(c^2 + c + 1), the trigonometric roots of x^3 - 3x + 1) and from integer
roots computed here, never from the kernel under test.
"""

from __future__ import annotations

import math
import pickle
import time
from fractions import Fraction

import pytest
from hypothesis import given
from hypothesis import strategies as st

from algorithms import sqrt
from algorithms.algebraic import Algebraic, enclosure
from algorithms.algebraic_text import declaration_of, declare, format_algebraic, parse_algebraic
from algorithms.errors import ExactnessError, FieldError, NumberFormatError
from algorithms.field import SQRT3, QSqrt3, format_number


def icbrt(n: int) -> int:
    """floor(n^(1/3)) for n >= 0, by bisection on integers."""
    lo, hi = 0, 1 << (n.bit_length() // 3 + 2)
    while hi - lo > 1:
        mid = (lo + hi) // 2
        lo, hi = (mid, hi) if mid**3 <= n else (lo, mid)
    return lo


# -- Q(sqrt2) ------------------------------------------------------------------------
R2 = sqrt(2)


def test_sqrt2_is_a_new_field_and_squares_back():
    assert type(R2) is Algebraic
    assert R2.field.degree == 2
    assert R2 * R2 == 2 and type(R2 * R2) is QSqrt3
    assert (1 + R2) ** 2 == 3 + 2 * R2
    assert 1 / (1 + R2) == R2 - 1  # (sqrt2 + 1)(sqrt2 - 1) = 1
    assert (R2 / 2) * R2 == 1


def pell(k: int) -> tuple[int, int]:
    """The k-th solution of p^2 - 2 q^2 = +-1: p/q converges to sqrt2 from alternate sides."""
    p, q = 1, 1
    for _ in range(k):
        p, q = p + 2 * q, p + q
    return p, q


@pytest.mark.parametrize("k", [1, 2, 10, 40, 55])
def test_sqrt2_sign_against_pell_convergents(k):
    p, q = pell(k)
    side = p * p - 2 * q * q  # +1: p/q above sqrt2, -1: below
    gap = R2 - Fraction(p, q)
    assert gap.sign() == -side
    assert (R2 < Fraction(p, q)) == (side > 0)  # noqa: SIM300 (the reflected comparison)
    if k == 55:  # |sqrt2 - p/q| = 1/(q^2 (sqrt2 + p/q)) < 1e-30
        assert q * q > 10**30


def test_sqrt2_parses_and_prints_back():
    x = parse_algebraic("3/2 - 5*sqrt(2)")
    assert x == Fraction(3, 2) - 5 * R2
    assert format_algebraic(x) == "3/2 - 5*sqrt(2)"
    assert parse_algebraic(format_algebraic(x)) == x
    assert format_number(x) == "3/2 - 5*sqrt(2)"
    assert parse_algebraic("sqrt(2)/4 + 1") == R2 / 4 + 1


def test_sqrt_of_squares_stays_in_its_field():
    assert sqrt(Fraction(9, 4)) == Fraction(3, 2) and type(sqrt(Fraction(9, 4))) is QSqrt3
    assert sqrt(12) == 2 * SQRT3 and type(sqrt(12)) is QSqrt3
    assert sqrt(4 + 2 * SQRT3) == 1 + SQRT3  # (1 + sqrt3)^2
    assert sqrt(3 + 2 * R2) == 1 + R2  # (1 + sqrt2)^2, found in Q(sqrt2) itself
    assert sqrt(3 + 2 * R2).field == R2.field
    assert sqrt(0) == 0
    with pytest.raises(FieldError):
        sqrt(-R2)
    with pytest.raises(ExactnessError):
        sqrt(2.0)


def test_sqrt_of_a_non_square_extends_the_field():
    r = sqrt(1 + R2)  # (1 + sqrt2) is not a square in Q(sqrt2): degree 4
    assert r * r == 1 + R2
    assert r.field.degree == 4
    assert r > 1 and r < Fraction(16, 10)  # sqrt(2.414...) = 1.5537...


# -- Q(sqrt3)(cbrt2) -------------------------------------------------------------------
C = declare([("c", "x^3 - 2", ("1", "2"))])["c"]


def test_cube_root_of_two_with_sqrt3_is_degree_six():
    z = C + SQRT3
    assert z.field.degree == 6
    assert C**3 == 2
    assert (C * SQRT3) ** 2 == 3 * C**2
    assert (C + SQRT3) * (C - SQRT3) == C**2 - 3
    assert 1 / (C - 1) == C**2 + C + 1  # c^3 - 1 = (c - 1)(c^2 + c + 1) = 1
    assert z - SQRT3 == C and z - C == SQRT3


def test_values_of_qsqrt3_held_in_a_bigger_field_equal_and_hash_like_qsqrt3():
    s = (C + SQRT3) - C  # sqrt3 as an element of Q(c, sqrt3)
    assert s == SQRT3 and SQRT3 == s  # noqa: SIM300 (both operand orders)
    assert hash(s) == hash(SQRT3)
    assert len({s, SQRT3}) == 1
    half = (C + 1) / 2 - C / 2  # 1/2, a constant polynomial: a QSqrt3 again
    assert type(half) is QSqrt3 and half == Fraction(1, 2)


def test_cube_root_sign_within_1e30_of_zero():
    scale = 10**30
    a = Fraction(icbrt(2 * scale**3), scale)  # a <= cbrt2 < a + 1e-30
    assert (C - a).sign() == 1
    assert (C - a - Fraction(1, scale)).sign() == -1
    mixed = C * SQRT3 - a * SQRT3  # sqrt3 (c - a), also tiny and positive
    assert mixed.sign() == 1
    assert 0 < float(C - a) < 1e-30


def test_degree_six_parse_round_trip():
    names = {"c": C}
    text = "1/2 - 3*c^2 + c*sqrt(3)/5"
    x = parse_algebraic(text, names)
    assert x == Fraction(1, 2) - 3 * C**2 + C * SQRT3 / 5
    assert parse_algebraic(format_algebraic(x), names) == x
    assert format_algebraic(x) == "1/2 - 3*c^2 + 1/5*c*sqrt(3)"


# -- a cubic with three real roots: the interval picks the root -------------------------
CUBIC = "x^3 - 3*x + 1"  # roots 2cos(2pi/9) ~ 1.532, 2cos(4pi/9) ~ 0.347, 2cos(8pi/9) ~ -1.879


def test_the_interval_picks_the_root():
    u = declare([("u", CUBIC, ("1", "2"))])["u"]
    v = declare([("v", CUBIC, ("0", "1"))])["v"]
    w = declare([("w", CUBIC, ("-2", "-1"))])["w"]
    assert 1 < u < 2 and 0 < v < 1 and -2 < w < -1
    assert u.field != v.field  # one polynomial, three embeddings
    # 2cos(4pi/9) = (2cos(2pi/9))^2 - 2, and the three roots sum to 0
    assert u * u - 2 == v
    assert -u - v == w
    assert (u * u - 2) ** 3 - 3 * (u * u - 2) + 1 == 0


def test_a_root_already_in_the_field_adds_no_degree():
    names = declare([("u", CUBIC, ("1", "2")), ("v", CUBIC, ("0", "1"))])
    assert names["u"].field.degree == 3
    assert names["v"] == names["u"] ** 2 - 2


# -- mixing, order, hashing, pickling ------------------------------------------------------
def test_mixed_fields_order_consistently():
    values = [R2, SQRT3, C, QSqrt3(Fraction(3, 2)), sqrt(5) / 2, -C]
    approx = [math.sqrt(2), math.sqrt(3), 2 ** (1 / 3), 1.5, math.sqrt(5) / 2, -(2 ** (1 / 3))]
    order = sorted(range(len(values)), key=lambda i: values[i])
    assert order == sorted(range(len(values)), key=lambda i: approx[i])  # well separated: floats agree
    assert hash(R2 * SQRT3) == hash(sqrt(6))
    assert R2 * SQRT3 == sqrt(6)  # noqa: SIM300


def test_floats_are_refused():
    with pytest.raises(ExactnessError):
        R2 + 1.5
    with pytest.raises(ExactnessError):
        R2 < 1.5  # noqa: B015


def test_pickle_round_trip_keeps_value_and_field():
    x = 1 + C * SQRT3 / 7
    y = pickle.loads(pickle.dumps(x))
    assert y == x and hash(y) == hash(x) and y.field == x.field


def test_declaration_of_reads_back():
    x = C * SQRT3 + 1
    decl = declaration_of([x, R2])
    assert decl == [("c", "x^3 - 2", ("1", "2"))]
    names = declare(decl)
    assert parse_algebraic(format_algebraic(x), names) == x


# -- refusals: one line each, in bounded time ----------------------------------------------
@pytest.mark.parametrize(
    "generators",
    [
        [("s", "x^2 - 4", ("1", "3"))],  # reducible: (x - 2)(x + 2)
        [("s", "x^4 - 4", ("1", "2"))],  # reducible: (x^2 - 2)(x^2 + 2)
        [("s", "x^2 - 2", ("2", "3"))],  # no root in the interval
        [("s", "x^2 - 2", ("-2", "2"))],  # two roots in the interval
        [("s", "x^3 - 3*x + 1", ("-2", "2"))],  # three
        [("s", "x^2 - 2", ("1", "0"))],  # empty interval
        [("s", "7", ("1", "2"))],  # constant
        [("s", "x^2 - 2", ("1", "2")), ("s", "x^2 - 3", ("1", "2"))],  # a repeated name
        [("1s", "x^2 - 2", ("1", "2"))],  # not an identifier
        [("s", "x^40 - 2", ("1", "2"))],  # degree past MAX_GENERATOR_DEGREE
        [("s", "x^2 - " + "9" * 201, ("1", "2"))],  # a coefficient past MAX_COEFFICIENT_DIGITS
        [("s", "2x^2 - 1", ("0", "1"))],  # a product without '*'
        [("s", "x**2 - 2", ("1", "2"))],
        [("s", "__import__('os')", ("1", "2"))],
        [("s", "x^2 - 2", ("1", "1e3"))],
        [("sqrt(2)", "x^2 - 2", ("-2", "-1"))],  # sqrt(n) must be the positive root
    ],
)
def test_declarations_refused_in_one_line(generators):
    start = time.process_time()
    with pytest.raises((FieldError, NumberFormatError)) as info:
        declare(generators)
    assert "\n" not in str(info.value) and len(str(info.value)) < 300
    assert time.process_time() - start < 5  # generous: refusals are cheap, never a hang


@pytest.mark.parametrize(
    "text",
    ["", "s s", "2s", "s^", "s^100", "s/0", "s/", "+s", "1 +", "t", "sqrt(0)", "sqrt(-2)", "s**2", "(s)", "1.5"]
    + ["eval"],
)
def test_numbers_refused_in_one_line(text):
    with pytest.raises(NumberFormatError) as info:
        parse_algebraic(text, {"s": C})
    assert "\n" not in str(info.value)


def test_huge_fields_are_refused_not_built():
    start = time.process_time()
    generators = [(f"g{k}", f"x^5 - {p}", ("1", "2")) for k, p in enumerate([2, 3, 5, 7])]  # degree 625
    with pytest.raises(FieldError, match="limit"):
        declare(generators)
    assert time.process_time() - start < 30


# -- properties ---------------------------------------------------------------------------
small = st.fractions(min_value=-20, max_value=20, max_denominator=12)


@st.composite
def in_k(draw):
    """An element of Q(c, sqrt3), c = cbrt2, drawn by its six rational coordinates."""
    cs = [draw(small) for _ in range(6)]
    return sum((cs[2 * i] + cs[2 * i + 1] * SQRT3) * C**i for i in range(3))


@given(in_k(), in_k(), in_k())
def test_field_laws(x, y, z):
    assert (x + y) * z == x * z + y * z
    assert x - y + y == x
    if y != 0:
        assert (x / y) * y == x
    assert (x < y) == (y > x)
    assert (x == y) == (hash(x) == hash(y) or x == y)


@given(in_k(), in_k())
def test_order_is_total_and_matches_enclosures(x, y):
    assert sum([x < y, x == y, x > y]) == 1
    lo, hi = enclosure(x - y, 80)
    assert lo <= hi
    if x > y:
        assert hi > 0
    if x < y:
        assert lo < 0


@given(in_k())
def test_text_round_trip(x):
    assert parse_algebraic(format_algebraic(x), {"c": C}) == x


# -- the examples in the modules and in docs/numbers.md run as written ---------------------
@pytest.mark.parametrize("name", ["algorithms.numberfield", "algorithms.algebraic", "algorithms.algebraic_text"])
def test_module_examples(name):
    import doctest
    import importlib

    results = doctest.testmod(importlib.import_module(name), optionflags=doctest.ELLIPSIS)
    assert results.attempted > 0 and results.failed == 0


def test_numbers_doc_examples():
    import doctest
    from pathlib import Path

    doc = Path(__file__).resolve().parent.parent / "docs" / "numbers.md"
    results = doctest.testfile(str(doc), module_relative=False, optionflags=doctest.ELLIPSIS)
    assert results.attempted > 0 and results.failed == 0


def test_roots_adjoined_separately_keep_distinct_names_when_combined():
    a = sqrt(1 + R2)  # r1 of Q(sqrt2, r1)
    b = sqrt(1 + SQRT3)  # r1 of Q(sqrt3, r1): another number under the same automatic name
    assert str(a) == "r1" and str(b) == "r1"
    total = a + b
    assert total - b == a and total - a == b
    assert sorted(str(total).split(" + ")) == ["r1", "r2"]
    with pytest.raises(FieldError, match="both named 's'"):
        declare([("s", "x^2 - 2", ("1", "2"))])["s"] + declare([("s", "x^2 - 5", ("2", "3"))])["s"]


def test_sqrt_of_a_generator_of_a_degree_six_field():
    z = C + SQRT3  # generates Q(c, sqrt3); not a square there
    r = sqrt(z)
    assert r.field.degree == 12
    assert r * r == z
    assert r - sqrt(z) == 0
    assert (r * r - C) == SQRT3
    assert format_algebraic(r) == "r1"
    assert r.field.generator_names == ("c", "sqrt(3)", "r1")


def test_declaration_of_values_of_two_fields_names_every_generator():
    a, b = sqrt(1 + R2), sqrt(2 + R2)  # both r1 of their own fields
    decl = declaration_of([a, b])
    assert sorted(name for name, _, _ in decl) == ["r1", "r2"]
    names = declare(decl)
    both = a + b  # the common field, where a and b have two names
    in_common = [both - b, both - a]
    assert sorted(format_algebraic(v) for v in in_common) == ["r1", "r2"]
    assert [parse_algebraic(format_algebraic(v), names) for v in in_common] == [a, b]


def test_a_field_holding_another_under_other_names_absorbs_it():
    x = sqrt(1 + R2)
    y = sqrt(2 + R2)
    total = x + y  # Q(sqrt2, r1, r2): holds Q(sqrt2, r1) where y is named r1
    assert (total - x) == y and (total - y) == x
    assert (total * y).field.degree == total.field.degree


def test_a_declared_interval_is_kept_whatever_was_made_before():
    wide = declare([("s", "x^3 + x^2 - 1", ("0", "1"))])["s"]
    narrow = declare([("s", "x^3 + x^2 - 1", ("3/4", "1"))])["s"]
    assert wide == narrow  # one number, one field
    assert declaration_of([narrow * SQRT3]) == [("s", "x^3 + x^2 - 1", ("3/4", "1"))]
    assert declaration_of([wide * SQRT3]) == [("s", "x^3 + x^2 - 1", ("0", "1"))]
