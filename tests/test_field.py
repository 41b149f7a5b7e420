"""The Q(sqrt3) kernel against an independent computation over pairs of Fractions."""

from __future__ import annotations

import math
import pickle
from fractions import Fraction

import pytest
from hypothesis import given
from hypothesis import strategies as st

from algorithms.errors import ExactnessError
from algorithms.field import SQRT3, QSqrt3, exact
from tests.strategies import fractions, nonzero_qsqrt3, qsqrt3


def pair(x: QSqrt3) -> tuple[Fraction, Fraction]:
    return (x.a, x.b)


def independent_sign(a: Fraction, b: Fraction) -> int:
    """Sign of a + b*sqrt3 by interval refinement of sqrt3 with integer square roots."""
    if b == 0:
        return (a > 0) - (a < 0)
    q = 1
    while True:
        lo = Fraction(math.isqrt(3 * q * q), q)  # lo <= sqrt3 < lo + 1/q
        hi = lo + Fraction(1, q)
        vals = (a + b * lo, a + b * hi)
        if min(vals) > 0:
            return 1
        if max(vals) < 0:
            return -1
        q *= 1000


@given(qsqrt3(fractions), qsqrt3(fractions))
def test_sum_product_match_pair_formulas(x, y):
    (a1, b1), (a2, b2) = pair(x), pair(y)
    assert pair(x + y) == (a1 + a2, b1 + b2)
    assert pair(x - y) == (a1 - a2, b1 - b2)
    assert pair(x * y) == (a1 * a2 + 3 * b1 * b2, a1 * b2 + a2 * b1)


@given(qsqrt3(), nonzero_qsqrt3)
def test_division_inverts_multiplication(x, y):
    assert (x / y) * y == x
    assert (x * y) / y == x
    assert y * (1 / y) == 1
    # equal values built along different paths hash alike (unreduced representations)
    assert hash((x * y) / y) == hash(x) and hash(y * (1 / y)) == hash(1)


def test_long_chains_stay_exact_and_reduced():
    x = QSqrt3(Fraction(1, 3), Fraction(2, 7))
    y = x
    for _ in range(300):
        y = (y + SQRT3) / 2
    for _ in range(300):
        y = y * 2 - SQRT3
    assert y == x and hash(y) == hash(x)
    assert str(y) == "1/3 + 2/7*sqrt(3)"


@given(qsqrt3(), qsqrt3(), qsqrt3())
def test_ring_laws(x, y, z):
    assert (x + y) + z == x + (y + z)
    assert (x * y) * z == x * (y * z)
    assert x * (y + z) == x * y + x * z
    assert x + y == y + x and x * y == y * x
    assert x - x == 0 and x + 0 == x and x * 1 == x and x.__neg__().__neg__() == x


@given(qsqrt3(fractions))
def test_sign_matches_independent_refinement(x):
    assert x.sign() == independent_sign(*pair(x))


@given(qsqrt3(), qsqrt3())
def test_order_is_total_and_matches_sign_of_difference(x, y):
    s = independent_sign(*pair(x - y))
    assert (x < y) == (s < 0) and (x > y) == (s > 0) and (x == y) == (s == 0)
    assert (x <= y) == (not x > y) and (x >= y) == (not x < y)


@given(qsqrt3(), qsqrt3(), qsqrt3())
def test_order_is_compatible_with_addition(x, y, z):
    if x < y:
        assert x + z < y + z


@given(qsqrt3())
def test_hash_agrees_with_equality_and_rationals(x):
    y = QSqrt3(x.a, x.b)
    assert hash(x) == hash(y) and x == y
    if x.b == 0:
        assert x == x.a and hash(x) == hash(x.a)


def test_near_ties_are_decided_exactly():
    # 1351/780 is a convergent of sqrt3: the difference is about 5e-7.
    x = QSqrt3(Fraction(1351, 780), -1)
    assert x > 0
    assert QSqrt3(Fraction(-1351, 780), 1) < 0
    assert SQRT3 * SQRT3 == 3
    assert (2 - SQRT3) * (2 + SQRT3) == 1


@pytest.mark.parametrize("bad", [0.5, float("nan"), True, "1", None, 1j])
def test_inexact_inputs_are_rejected_with_their_type(bad):
    with pytest.raises(ExactnessError) as e:
        exact(bad)
    assert type(bad).__name__ in str(e.value)


def test_float_operands_are_rejected():
    with pytest.raises(ExactnessError, match="float"):
        SQRT3 + 0.5
    with pytest.raises(ExactnessError, match="float"):
        SQRT3 * 2.0
    with pytest.raises(ExactnessError, match="float"):
        _ = SQRT3 < 2.0


def test_mixed_rational_arithmetic():
    assert QSqrt3(1, 1) == SQRT3 + 1
    assert QSqrt3(1, -1) == 1 - SQRT3
    assert Fraction(1, 2) * SQRT3 == QSqrt3(0, Fraction(1, 2))
    assert 3 / SQRT3 == SQRT3
    assert SQRT3**4 == 9 and Fraction(1, 3) == SQRT3**-2


@given(qsqrt3())
def test_pickle_round_trip(x):
    assert pickle.loads(pickle.dumps(x)) == x


@given(st.integers(-10, 10), st.integers(-10, 10))
def test_norm_is_multiplicative(i, j):
    x, y = QSqrt3(i, 1), QSqrt3(1, j)
    assert (x * y).norm() == x.norm() * y.norm()


@given(qsqrt3(fractions))
def test_float_has_the_exact_sign_and_full_precision(x):
    f = float(x)
    assert (f > 0) - (f < 0) == x.sign()
    reference = float(x.a) + float(x.b) * math.sqrt(3)
    if x.a * x.b >= 0:  # no cancellation: the naive sum is accurate too
        assert math.isclose(f, reference, rel_tol=1e-12, abs_tol=1e-300)


def test_float_survives_cancellation():
    tiny = (2 - SQRT3) ** 40  # about 1.3e-23, written as a huge a minus a huge b*sqrt3
    assert math.isclose(float(tiny), (2 - math.sqrt(3)) ** 40, rel_tol=1e-9)
    x = exact(173205080756888270) - 100000000000000312 * SQRT3
    assert x.sign() == 1 and float(x) > 0


def test_constructor_accepts_exact_parts():
    assert QSqrt3(SQRT3, 2) == 3 * SQRT3
    assert QSqrt3(exact(Fraction(1, 2))) == Fraction(1, 2)
