"""The Q(sqrt3) kernel on the paths the main field tests do not reach: operands of every
exact kind (int, Fraction, gmpy2, subclasses), denominators past the reduction bound, the
unary operations and the text helpers. Expected values come from the pair formulas
(a1 + b1 r)(a2 + b2 r) = (a1 a2 + 3 b1 b2) + (a1 b2 + a2 b1) r over Fractions."""

from __future__ import annotations

import decimal
import math
from fractions import Fraction

import pytest
from gmpy2 import mpq, mpz
from hypothesis import given
from hypothesis import strategies as st

from algorithms.errors import ExactnessError, NumberFormatError
from algorithms.field import MAX_NUMBER_CHARS, SQRT3, QSqrt3, brief, exact, format_number, parse_number
from tests.strategies import qsqrt3

#: Denominators of about 2^50..2^70: the product of two passes the 2^96 reduction bound.
huge_fractions = st.builds(Fraction, st.integers(-(2**80), 2**80), st.integers(2**50, 2**70))
huge_qsqrt3 = qsqrt3(huge_fractions)
rationals = st.one_of(
    st.integers(-30, 30),
    st.fractions(min_value=-30, max_value=30, max_denominator=30),
    huge_fractions,
)


class Int(int):
    """An int subclass: exact, but not of type int."""


class Frac(Fraction):
    """A Fraction subclass."""


def pair(x: QSqrt3) -> tuple[Fraction, Fraction]:
    return (x.a, x.b)


def mul(a1, b1, a2, b2):
    return (a1 * a2 + 3 * b1 * b2, a1 * b2 + a2 * b1)


def inverse(a, b):
    n = a * a - 3 * b * b
    return (a / n, -b / n)


def sign_pair(a: Fraction, b: Fraction) -> int:
    """Sign of a + b sqrt3: compare a^2 with 3 b^2 when the signs differ."""
    sa, sb = (a > 0) - (a < 0), (b > 0) - (b < 0)
    if not sb:
        return sa
    if not sa or sa == sb:
        return sb
    return sa if a * a > 3 * b * b else sb


# -- operands of every exact kind -------------------------------------------------------
@pytest.mark.parametrize("kind", [int, Fraction, mpq, mpz, Int, Frac])
@given(x=qsqrt3(), i=st.integers(-12, 12).filter(bool))
def test_mixed_operands_of_every_kind(kind, x, i):
    r = kind(i)
    a, b = pair(x)
    assert pair(x + r) == (a + i, b)
    assert pair(r + x) == (a + i, b)
    assert pair(x - r) == (a - i, b)
    assert pair(r - x) == (i - a, -b)
    assert pair(x * r) == (a * i, b * i)
    assert pair(r * x) == (a * i, b * i)
    assert pair(x / r) == (a / i, b / i)
    if x:
        ia, ib = inverse(a, b)
        assert pair(r / x) == (i * ia, i * ib)
    assert (x == r) == (b == 0 and a == i)
    assert (x != r) == (not (b == 0 and a == i))
    s = sign_pair(a - i, b)
    assert (x < r, x <= r, x > r, x >= r) == (s < 0, s <= 0, s > 0, s >= 0)


@given(x=qsqrt3(), q=st.fractions(min_value=-20, max_value=20, max_denominator=9).filter(bool))
def test_fraction_operands(x, q):
    a, b = pair(x)
    assert pair(x + q) == (a + q, b) and pair(q + x) == (a + q, b)
    assert pair(x - q) == (a - q, b) and pair(q - x) == (q - a, -b)
    assert pair(x * q) == (a * q, b * q)
    assert pair(x / q) == (a / q, b / q)
    s = sign_pair(a - q, b)
    assert (x < q, x <= q, x > q, x >= q) == (s < 0, s <= 0, s > 0, s >= 0)


def test_int_subclass_and_fraction_subclass_are_exact():
    assert exact(Int(3)) == 3 and exact(Frac(1, 3)) == Fraction(1, 3)
    assert exact(mpz(5)) == 5 and exact(mpq(2, 6)) == Fraction(1, 3)
    assert QSqrt3(mpq(1, 2), mpz(2)) == Fraction(1, 2) + 2 * SQRT3
    assert QSqrt3(Int(1), Frac(1, 2)) == 1 + SQRT3 / 2


def test_bool_is_rejected_by_name_and_never_equals_a_number():
    with pytest.raises(ExactnessError, match="the bool True"):
        exact(True)
    with pytest.raises(ExactnessError, match="sqrt\\(3\\) part"):
        QSqrt3(1, 0.5)
    with pytest.raises(ExactnessError, match="rational part"):
        QSqrt3(0.5, 1)
    one = exact(1)
    assert (one == True) is False  # noqa: E712 - a bool is not an exact number
    assert (one != True) is True  # noqa: E712
    assert (one == "1") is False and (one != "1") is True


def test_float_comparison_is_refused():
    with pytest.raises(ExactnessError, match="float 1.0"):
        _ = exact(1) == 1.0


def test_float_operands_on_the_left_are_refused_as_operands():
    with pytest.raises(ExactnessError, match="^value must be exact .* got the float 0.5$"):
        exact(0.5)
    for op in (lambda: SQRT3 + 0.5, lambda: SQRT3 - 0.5, lambda: SQRT3 * 0.5, lambda: 0.5 + SQRT3):
        with pytest.raises(ExactnessError, match="^operand must be exact .* got the float 0.5$"):
            op()
    with pytest.raises(ExactnessError, match="^operand must be exact .* got the float 0.5$"):
        _ = 0.5 - SQRT3
    with pytest.raises(ExactnessError, match="^operand must be exact .* got the float 0.5$"):
        _ = 0.5 / SQRT3
    with pytest.raises(ExactnessError, match="^divisor must be exact"):
        _ = SQRT3 / 0.5
    for compare in (lambda: SQRT3 < 0.5, lambda: SQRT3 <= 0.5, lambda: SQRT3 > 0.5, lambda: SQRT3 >= 0.5):
        with pytest.raises(ExactnessError, match="^operand must be exact .* got the float 0.5$"):
            compare()


# -- denominators past the reduction bound ---------------------------------------------
@given(huge_qsqrt3, huge_qsqrt3)
def test_huge_denominators_match_pair_formulas(x, y):
    (a1, b1), (a2, b2) = pair(x), pair(y)
    assert pair(x + y) == (a1 + a2, b1 + b2)
    assert pair(x - y) == (a1 - a2, b1 - b2)
    assert pair(x * y) == mul(a1, b1, a2, b2)
    if y:
        assert pair(x / y) == mul(a1, b1, *inverse(a2, b2))
    s = sign_pair(a1 - a2, b1 - b2)
    assert (x < y, x <= y, x > y, x >= y, x == y) == (s < 0, s <= 0, s > 0, s >= 0, s == 0)
    assert hash(x) == hash(QSqrt3(a1, b1))


@given(huge_qsqrt3, rationals)
def test_huge_denominators_with_rational_operands(x, r):
    a, b = pair(x)
    assert pair(x + r) == (a + r, b)
    assert pair(x - r) == (a - r, b)
    assert pair(r - x) == (r - a, -b)
    assert pair(x * r) == (a * r, b * r)
    if r:
        assert pair(x / r) == (a / r, b / r)
    if x:
        assert pair(r / x) == mul(Fraction(r), Fraction(0), *inverse(a, b))


@given(huge_qsqrt3, st.integers(1, 2**40))
def test_division_by_a_positive_int_with_huge_denominators(x, k):
    a, b = pair(x)
    assert pair(x / k) == (a / k, b / k)
    assert pair(x / -k) == (-a / k, -b / k)


def test_products_of_irrationals_with_equal_and_huge_denominators():
    d = 2**97 + 1  # prime to 2: nothing reduces
    x, y = QSqrt3(Fraction(1, d), Fraction(1, d)), QSqrt3(Fraction(1, d), Fraction(-1, d))
    # (1 + r)(1 - r) = 1 - 3 = -2, over d^2
    assert pair(x * y) == (Fraction(-2, d * d), 0)
    assert pair(x + y) == (Fraction(2, d), 0)
    assert pair(x - y) == (0, Fraction(2, d))


def test_representations_past_the_bound_are_reduced():
    # 2^100 / 2^100: the denominator outgrows 2^96, so the stored triple is reduced to 1/1.
    x = exact(Fraction(1, 2**100)) * 2**100
    assert x == 1 and x.bits() == 1
    y = QSqrt3(Fraction(3, 2**100), Fraction(5, 2**100)) * 2**100
    assert pair(y) == (3, 5) and y.bits() == 3
    z = exact(Fraction(7, 2**99)) + exact(Fraction(1, 2**99))  # equal denominators: 8/2^99
    w = z * 2**96
    assert w == 1 and w.bits() == 1


def test_hash_of_huge_irrationals():
    x = exact(10**400) + SQRT3
    y = (x * 3) / 3
    assert hash(x) == hash(y)
    # parts far beyond the range of a float, over a denominator beyond it too
    d = 10**400 + 1
    z = QSqrt3(Fraction(1, d), 10**400)
    assert hash(z) == hash((z * 7) / 7) == hash(QSqrt3(Fraction(1, d), 10**400))


def test_hash_spreads_distinct_irrationals():
    """Positions are dictionary keys throughout the views: distinct values rarely collide."""
    values = {QSqrt3(Fraction(i, 7), Fraction(j, 3)) for i in range(1, 40) for j in range(1, 40)}
    assert len({hash(v) for v in values}) > 0.99 * len(values)


# -- unary operations and parts ----------------------------------------------------------
@given(qsqrt3())
def test_unary_operations(x):
    a, b = pair(x)
    assert pair(-x) == (-a, -b)
    assert +x is x
    assert pair(abs(x)) == ((a, b) if sign_pair(a, b) >= 0 else (-a, -b))
    assert pair(x.conjugate()) == (a, -b)
    assert x.norm() == a * a - 3 * b * b
    assert x.is_rational() == (b == 0)
    assert bool(x) == (a != 0 or b != 0)


def test_parts_of_known_values():
    x = QSqrt3(Fraction(5, 3), 7)  # stored as (5 + 21 r) / 3
    assert x.a == Fraction(5, 3) and x.b == 7
    assert x.norm() == Fraction(25, 9) - 147
    assert x.conjugate() == Fraction(5, 3) - 7 * SQRT3
    assert x.bits() == 5  # 21 needs five bits
    assert QSqrt3(-9).bits() == 4 and QSqrt3(0, Fraction(1, 1000)).bits() == 10
    assert abs(exact(-2)) == 2 and abs(1 - SQRT3) == SQRT3 - 1 and abs(SQRT3) == SQRT3
    assert abs(exact(0)) == 0
    assert QSqrt3(0).is_rational() and QSqrt3(5).is_rational() and not SQRT3.is_rational()
    assert bool(SQRT3) and bool(exact(Fraction(1, 2))) and not bool(exact(0))


def test_powers():
    x = 1 + SQRT3
    assert x**0 == 1 and x**1 == x
    assert x**2 == 4 + 2 * SQRT3  # 1 + 2r + 3
    assert x**3 == 10 + 6 * SQRT3  # (4 + 2r)(1 + r) = 4 + 6 + (4 + 2) r
    assert x**5 == x * x * x * x * x
    assert x**-1 == (SQRT3 - 1) / 2  # (1 + r)(r - 1) = 2
    assert x**-2 == 1 / (4 + 2 * SQRT3)
    assert (2 * SQRT3) ** 6 == 1728  # 2^6 * 27
    with pytest.raises(ExactnessError, match="exponent must be an int"):
        _ = x ** Fraction(1, 2)
    with pytest.raises(ExactnessError, match="exponent"):
        _ = x**2.0


def test_division_by_zero_in_every_form():
    x = 1 + SQRT3
    for zero in (exact(0), 0, Fraction(0), mpz(0)):
        with pytest.raises(ZeroDivisionError):
            _ = x / zero
    with pytest.raises(ZeroDivisionError):
        _ = 1 / exact(0)


def test_division_keeps_the_denominator_positive():
    x = SQRT3 / (1 - SQRT3)  # r (1 + r) / (1 - 3) = -(3 + r)/2
    assert pair(x) == (Fraction(-3, 2), Fraction(-1, 2))
    assert x < 0 and x.sign() == -1
    assert (exact(1) / -3) < 0 and pair(exact(1) / -3) == (Fraction(-1, 3), 0)
    assert pair(SQRT3 / Fraction(-2, 3)) == (0, Fraction(-3, 2))


@given(qsqrt3())
def test_float_of_rationals_and_irrationals(x):
    f = float(x)
    reference = float(x.a) + float(x.b) * math.sqrt(3)
    assert math.isclose(f, reference, rel_tol=1e-9, abs_tol=1e-9)


def test_float_values():
    assert float(exact(Fraction(1, 3))) == 1 / 3
    assert float(SQRT3) == math.sqrt(3)
    assert float(SQRT3 / 2) == math.sqrt(3) / 2
    assert float(-SQRT3 + 2) == pytest.approx(2 - math.sqrt(3), rel=1e-15)
    assert float(10**30 * SQRT3) == pytest.approx(math.sqrt(3) * 1e30, rel=1e-15)
    # small parts over a huge denominator: (1 + sqrt3) / 10^100
    tiny = QSqrt3(Fraction(1, 10**100), Fraction(1, 10**100))
    assert float(tiny) == pytest.approx((1 + math.sqrt(3)) * 1e-100, rel=1e-15)
    # a convergent of sqrt3: the parts cancel to about -9.05e-13
    x = exact(1694157) / 978122 - SQRT3
    with decimal.localcontext() as ctx:
        ctx.prec = 60
        reference = float(decimal.Decimal(1694157) / decimal.Decimal(978122) - decimal.Decimal(3).sqrt())
    assert float(x) == pytest.approx(reference, rel=1e-14)


# -- text helpers --------------------------------------------------------------------------
def test_repr_and_str():
    x = QSqrt3(Fraction(1, 2), Fraction(-1, 6))
    assert repr(x) == "QSqrt3('1/2 - 1/6*sqrt(3)')"
    assert str(x) == "1/2 - 1/6*sqrt(3)"
    assert repr(SQRT3) == "QSqrt3('sqrt(3)')"
    assert format_number(Fraction(-3, 4)) == "-3/4" and format_number(7) == "7"
    assert format_number(-2 * SQRT3) == "-2*sqrt(3)" and format_number(-SQRT3) == "-sqrt(3)"
    assert format_number(1 - SQRT3) == "1 - sqrt(3)" and format_number(1 + SQRT3) == "1 + sqrt(3)"


def test_brief_shortens_beyond_the_limit():
    x = exact(10**70)  # 71 digits
    text = str(10**70)
    assert brief(x) == text[:30] + "..." + text[-30:]
    assert brief(x, limit=10) == text[:5] + "..." + text[-5:]
    assert brief(x, limit=71) == text
    assert brief(exact(12345)) == "12345"
    assert brief(exact(10**59)) == str(10**59)  # 60 characters: kept whole


def test_parse_errors_quote_the_text():
    with pytest.raises(NumberFormatError, match=r"not a number of the form .*: '1\.5'$"):
        parse_number("1.5")
    long_bad = "9" * 70 + "x"
    with pytest.raises(NumberFormatError) as e:
        parse_number(long_bad)
    assert str(e.value).endswith(repr("9" * 57 + "..."))
    sixty_one = "9" * 60 + "x"
    with pytest.raises(NumberFormatError) as e:
        parse_number(sixty_one)
    assert str(e.value).endswith(repr("9" * 57 + "..."))
    exactly_60 = "9" * 59 + "x"
    with pytest.raises(NumberFormatError) as e:
        parse_number(exactly_60)
    assert str(e.value).endswith(repr(exactly_60))
    with pytest.raises(NumberFormatError, match="zero denominator in number '1/0'"):
        parse_number("1/0")
    with pytest.raises(NumberFormatError, match=r"zero denominator in number '2 \+ 1/0\*sqrt\(3\)'"):
        parse_number("2 + 1/0*sqrt(3)")
    with pytest.raises(NumberFormatError, match=r"division by zero in number 'sqrt\(3\)/0'"):
        parse_number("sqrt(3)/0")


def test_parse_signs_and_parts():
    assert pair(parse_number("-1/2 - 3/4*sqrt(3)/5")) == (Fraction(-1, 2), Fraction(-3, 20))
    assert pair(parse_number("-2/3*sqrt(3)")) == (0, Fraction(-2, 3))
    assert pair(parse_number("- sqrt(3) / 7")) == (0, Fraction(-1, 7))
    assert pair(parse_number("5 / 10")) == (Fraction(1, 2), 0)
    assert pair(parse_number("1 + 4 / 6 * sqrt(3)")) == (1, Fraction(2, 3))
    longest = "1" * MAX_NUMBER_CHARS  # the limit itself is allowed
    assert parse_number(longest) == (10**MAX_NUMBER_CHARS - 1) // 9
    big = "1" + "0" * 4500  # past the 4300 digits of int()
    assert parse_number(big) == 10**4500
    assert parse_number(big + "/" + big) == 1
