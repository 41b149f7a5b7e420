"""Exact numbers of the field Q(sqrt3) = { a + b*sqrt3 : a, b rational }.

Every construction the paper's algorithms make (midpoints, centroids, equilateral
apexes, lines at 60 degrees) stays inside this field, so every equality and every sign
the algorithms test is decided exactly.

>>> from algorithms.field import QSqrt3, SQRT3, parse_number
>>> SQRT3 * SQRT3 == 3
True
>>> x = parse_number("1/2 + 1/6*sqrt(3)")
>>> str(x * 6)
'3 + sqrt(3)'
>>> (SQRT3 - 2).sign()
-1
"""

from __future__ import annotations

import decimal
import math
import re
import sys
from fractions import Fraction
from typing import Union

from gmpy2 import mpq, mpz

from algorithms.errors import ExactnessError, NumberFormatError

__all__ = [
    "MAX_NUMBER_CHARS",
    "SQRT3",
    "QSqrt3",
    "Rational",
    "exact",
    "brief",
    "format_number",
    "integer_sign",
    "parse_number",
]

#: Longest text form :func:`parse_number` accepts. Numbers written by the tool grow with
#: the length of an execution (each midpoint may double a denominator); ten thousand
#: characters holds executions of thousands of rounds and keeps hostile input cheap.
MAX_NUMBER_CHARS = 10_000

Rational = Union[int, Fraction, "mpq"]

_MPQ = type(mpq(0))
_MPZ = type(mpz(0))
_alloc = object.__new__
_gcd = math.gcd
# Results are kept as an integer triple over a common denominator and reduced only when
# the denominator outgrows this bound (or when the value is hashed or printed): plain
# int arithmetic without a gcd per operation is what makes the kernel fast.
_REDUCE_ABOVE = 1 << 96


def _ratio(value: object, what: str = "value") -> tuple[int, int]:
    """(numerator, denominator > 0) of an exact rational; anything else is rejected."""
    kind = type(value)
    if kind is int:
        return value, 1  # type: ignore[return-value]
    if kind is Fraction or kind is _MPQ:
        return int(value.numerator), int(value.denominator)  # type: ignore[attr-defined]
    if kind is _MPZ:
        return int(value), 1  # type: ignore[call-overload]
    if isinstance(value, bool):
        raise ExactnessError(f"{what} must be an exact number, got the bool {value!r}")
    if isinstance(value, float):
        raise ExactnessError(f"{what} must be exact (int, Fraction or QSqrt3), got the float {value!r}")
    if isinstance(value, (int, Fraction)):
        f = Fraction(value)
        return f.numerator, f.denominator
    raise ExactnessError(f"{what} must be an exact number, got {value!r} of type {type(value).__name__}")


def _make(p: int, q: int, d: int) -> QSqrt3:
    """The value (p + q*sqrt3) / d for d > 0, reduced if d is large."""
    if d > _REDUCE_ABOVE:
        g = _gcd(p, q, d)
        if g > 1:
            p //= g
            q //= g
            d //= g
    r = _alloc(QSqrt3)
    r._p = p
    r._q = q
    r._d = d
    return r


def integer_sign(p: int, q: int) -> int:
    """Sign of p + q*sqrt3 for integers p, q.

    When p and q have opposite signs the answer is the sign of the larger magnitude,
    decided without roots by comparing p^2 with 3*q^2 (never equal unless p = q = 0,
    since sqrt3 is irrational).
    """
    if not q:
        return (p > 0) - (p < 0)
    sq = 1 if q > 0 else -1
    if not p:
        return sq
    sp = 1 if p > 0 else -1
    if sp == sq:
        return sp
    return sp if p * p > 3 * q * q else sq


_sign = integer_sign

#: Operands the arithmetic converts (a float among them, to refuse it with its own message);
#: with any other kind of value an operation returns NotImplemented, so that Python asks the
#: other operand (the polynomial coordinates of symbolic execution take a QSqrt3 constant).
_OPERANDS = (int, Fraction, _MPQ, _MPZ, float)

_HASH_MODULUS = sys.hash_info.modulus


def _rational_hash(p: int, d: int) -> int:
    """hash(Fraction(p, d)) for d > 0, without building the Fraction: Python hashes a
    rational as p * d^-1 modulo a prime, which does not depend on the representation."""
    if d == 1:
        return hash(p)
    if not d % _HASH_MODULUS:
        return hash(Fraction(p, d))
    h = hash(hash(abs(p)) * pow(d, -1, _HASH_MODULUS))
    h = h if p >= 0 else -h
    return -2 if h == -1 else h


class QSqrt3:
    """An exact element a + b*sqrt3 of Q(sqrt3), with a and b rational.

    Stored as integers (p + q*sqrt3) / d with d > 0, not necessarily in lowest terms;
    equality, order and hashing never depend on the representation. Values are
    immutable (the parts are written only when the value is made) and hashable; a value
    with b = 0 equals, and hashes like, the rational a. Arithmetic mixes with int,
    Fraction and gmpy2 rationals; a float operand raises
    :class:`~algorithms.errors.ExactnessError` rather than silently losing exactness.
    """

    __slots__ = ("_p", "_q", "_d")
    _p: int
    _q: int
    _d: int

    def __new__(cls, a: Rational | QSqrt3 = 0, b: Rational | QSqrt3 = 0) -> QSqrt3:
        if type(a) is QSqrt3 or type(b) is QSqrt3:
            return exact(a) + exact(b) * SQRT3
        an, ad = _ratio(a, "rational part")
        bn, bd = _ratio(b, "sqrt(3) part")
        d = ad * bd // _gcd(ad, bd)
        return _make(an * (d // ad), bn * (d // bd), d)

    # -- parts -----------------------------------------------------------------------
    @property
    def a(self) -> Fraction:
        """The rational part, as a Fraction."""
        return Fraction(self._p, self._d)

    @property
    def b(self) -> Fraction:
        """The coefficient of sqrt3, as a Fraction."""
        return Fraction(self._q, self._d)

    def bits(self) -> int:
        """An upper bound on the size, in bits, of the numerators and denominators of a and b
        (the largest of the integers stored for the number)."""
        return max(abs(self._p).bit_length(), abs(self._q).bit_length(), self._d.bit_length())

    def integers(self) -> tuple[int, int, int]:
        """Integers (p, q, d), d > 0, with self = (p + q*sqrt3) / d; not necessarily in lowest
        terms (for code that works over a common denominator, such as canonical forms)."""
        return self._p, self._q, self._d

    def is_rational(self) -> bool:
        """True when the sqrt3 part is zero."""
        return not self._q

    def conjugate(self) -> QSqrt3:
        """The Galois conjugate a - b*sqrt3."""
        return _make(self._p, -self._q, self._d)

    def norm(self) -> Fraction:
        """The field norm a^2 - 3 b^2 (zero only for zero)."""
        return Fraction(self._p * self._p - 3 * self._q * self._q, self._d * self._d)

    def sign(self) -> int:
        """-1, 0 or 1, decided exactly."""
        return _sign(self._p, self._q)

    # -- arithmetic ------------------------------------------------------------------
    # Each operation handles a QSqrt3 operand first, then a plain int, and only then
    # converts; these are the hot paths of every predicate, so object creation is inlined
    # where no reduction can be needed.
    def __add__(self, other: object) -> QSqrt3:
        if type(other) is QSqrt3:
            d1 = self._d
            d2 = other._d
            if d1 == d2:
                r = _alloc(QSqrt3)
                r._p = self._p + other._p
                r._q = self._q + other._q
                r._d = d1
                return r
            d = d1 * d2
            if d > _REDUCE_ABOVE:
                return _make(self._p * d2 + other._p * d1, self._q * d2 + other._q * d1, d)
            r = _alloc(QSqrt3)
            r._p = self._p * d2 + other._p * d1
            r._q = self._q * d2 + other._q * d1
            r._d = d
            return r
        if type(other) is int:
            return _make(self._p + other * self._d, self._q, self._d)
        if not isinstance(other, _OPERANDS):
            return NotImplemented  # another kind of value (a symbolic one) may know how
        n, m = _ratio(other, "operand")
        d = self._d
        return _make(self._p * m + n * d, self._q * m, d * m)

    __radd__ = __add__

    def __sub__(self, other: object) -> QSqrt3:
        if type(other) is QSqrt3:
            d1 = self._d
            d2 = other._d
            if d1 == d2:
                r = _alloc(QSqrt3)
                r._p = self._p - other._p
                r._q = self._q - other._q
                r._d = d1
                return r
            d = d1 * d2
            if d > _REDUCE_ABOVE:
                return _make(self._p * d2 - other._p * d1, self._q * d2 - other._q * d1, d)
            r = _alloc(QSqrt3)
            r._p = self._p * d2 - other._p * d1
            r._q = self._q * d2 - other._q * d1
            r._d = d
            return r
        if type(other) is int:
            return _make(self._p - other * self._d, self._q, self._d)
        if not isinstance(other, _OPERANDS):
            return NotImplemented  # another kind of value (a symbolic one) may know how
        n, m = _ratio(other, "operand")
        d = self._d
        return _make(self._p * m - n * d, self._q * m, d * m)

    def __rsub__(self, other: object) -> QSqrt3:
        if not isinstance(other, _OPERANDS):
            return NotImplemented  # another kind of value (a symbolic one) may know how
        n, m = _ratio(other, "operand")
        d = self._d
        return _make(n * d - self._p * m, -self._q * m, d * m)

    def __mul__(self, other: object) -> QSqrt3:
        p1 = self._p
        q1 = self._q
        if type(other) is QSqrt3:
            p2 = other._p
            q2 = other._q
            d = self._d * other._d
            if d > _REDUCE_ABOVE:
                return _make(p1 * p2 + 3 * q1 * q2, p1 * q2 + q1 * p2, d)
            r = _alloc(QSqrt3)
            if not q2:
                r._p = p1 * p2
                r._q = q1 * p2
            elif not q1:
                r._p = p1 * p2
                r._q = p1 * q2
            else:
                r._p = p1 * p2 + 3 * q1 * q2
                r._q = p1 * q2 + q1 * p2
            r._d = d
            return r
        if type(other) is int:
            return _make(p1 * other, q1 * other, self._d)
        if not isinstance(other, _OPERANDS):
            return NotImplemented  # another kind of value (a symbolic one) may know how
        n, m = _ratio(other, "operand")
        return _make(p1 * n, q1 * n, self._d * m)

    __rmul__ = __mul__

    def __truediv__(self, other: object) -> QSqrt3:
        if type(other) is QSqrt3:
            p2 = other._p
            q2 = other._q
            if not (p2 or q2):
                raise ZeroDivisionError("division of a QSqrt3 by zero")
            # x / y = x * conj(y) * d2 / (d1 * norm), norm = p2^2 - 3 q2^2 (nonzero)
            p1 = self._p
            q1 = self._q
            n = p2 * p2 - 3 * q2 * q2
            d2 = other._d
            p = (p1 * p2 - 3 * q1 * q2) * d2
            q = (q1 * p2 - p1 * q2) * d2
            d = self._d * n
            return _make(-p, -q, -d) if d < 0 else _make(p, q, d)
        if type(other) is int and other > 0:
            d = self._d * other
            if d > _REDUCE_ABOVE:
                return _make(self._p, self._q, d)
            r = _alloc(QSqrt3)
            r._p = self._p
            r._q = self._q
            r._d = d
            return r
        if not isinstance(other, _OPERANDS):
            return NotImplemented
        n, m = (other, 1) if type(other) is int else _ratio(other, "divisor")
        if not n:
            raise ZeroDivisionError("division of a QSqrt3 by zero")
        if n < 0:
            return _make(-self._p * m, -self._q * m, -self._d * n)
        return _make(self._p * m, self._q * m, self._d * n)

    def __rtruediv__(self, other: object) -> QSqrt3:
        if not isinstance(other, _OPERANDS):
            return NotImplemented  # another kind of value (a symbolic one) may know how
        n, m = _ratio(other, "operand")
        return _make(n, 0, m) / self

    def __neg__(self) -> QSqrt3:
        r = _alloc(QSqrt3)
        r._p = -self._p
        r._q = -self._q
        r._d = self._d
        return r

    def __pos__(self) -> QSqrt3:
        return self

    def __abs__(self) -> QSqrt3:
        return self if _sign(self._p, self._q) >= 0 else -self

    def __pow__(self, exponent: int) -> QSqrt3:
        if type(exponent) is not int:
            raise ExactnessError(f"exponent must be an int, got {exponent!r}")
        if exponent < 0:
            return (1 / self) ** (-exponent)
        result = _make(1, 0, 1)
        base = self
        while exponent:
            if exponent & 1:
                result = result * base
            base = base * base
            exponent >>= 1
        return result

    # -- comparison ------------------------------------------------------------------
    def _diff(self, other: object) -> tuple[int, int]:
        """Numerator (p, q) of self - other over a positive denominator."""
        if type(other) is QSqrt3:
            d1 = self._d
            d2 = other._d
            if d1 == d2:
                return self._p - other._p, self._q - other._q
            return self._p * d2 - other._p * d1, self._q * d2 - other._q * d1
        if type(other) is int:
            return self._p - other * self._d, self._q
        n, m = _ratio(other, "operand")
        return self._p * m - n * self._d, self._q * m

    def __eq__(self, other: object) -> bool:
        if type(other) is QSqrt3:
            d1 = self._d
            d2 = other._d
            if d1 == d2:
                return self._p == other._p and self._q == other._q
            return self._p * d2 == other._p * d1 and self._q * d2 == other._q * d1
        if isinstance(other, (int, Fraction, _MPQ, _MPZ)) and not isinstance(other, bool):
            n, m = _ratio(other)
            return not self._q and self._p * m == n * self._d
        if isinstance(other, float):
            raise ExactnessError(f"cannot compare an exact number with the float {other!r}")
        return NotImplemented

    def __ne__(self, other: object) -> bool:
        eq = self.__eq__(other)
        return eq if eq is NotImplemented else not eq

    # The order tests inline the case of a rational difference (no sqrt3 part) before
    # falling back to the full sign computation.
    def __lt__(self, other: object) -> bool:
        if type(other) is QSqrt3 and self._d == other._d:
            p = self._p - other._p
            q = self._q - other._q
        else:
            p, q = self._diff(other)
        return p < 0 if not q else _sign(p, q) < 0

    def __le__(self, other: object) -> bool:
        p, q = self._diff(other)
        return p <= 0 if not q else _sign(p, q) < 0

    def __gt__(self, other: object) -> bool:
        if type(other) is QSqrt3 and self._d == other._d:
            p = self._p - other._p
            q = self._q - other._q
        else:
            p, q = self._diff(other)
        return p > 0 if not q else _sign(p, q) > 0

    def __ge__(self, other: object) -> bool:
        p, q = self._diff(other)
        return p >= 0 if not q else _sign(p, q) > 0

    def __bool__(self) -> bool:
        return bool(self._p) or bool(self._q)

    def __hash__(self) -> int:
        if not self._q:
            return _rational_hash(self._p, self._d)
        g = _gcd(self._p, self._q, self._d)
        return hash((self._p // g, self._q // g, self._d // g))

    # -- conversion ------------------------------------------------------------------
    def __float__(self) -> float:
        """The nearest float, for plots and screening only; never for decisions.

        Computed in decimal arithmetic with enough digits that the two parts cannot
        cancel each other out: the result has the exact sign and full float precision.
        """
        p, q, d = self._p, self._q, self._d
        if not q:
            return float(Fraction(p, d))
        digits = len(str(mpz(abs(p)))) + len(str(mpz(abs(q)))) + len(str(mpz(d))) + 40
        with decimal.localcontext() as ctx:
            ctx.prec = digits
            value = (decimal.Decimal(p) + decimal.Decimal(q) * decimal.Decimal(3).sqrt()) / decimal.Decimal(d)
            return float(value)

    def __repr__(self) -> str:
        return f"QSqrt3({format_number(self)!r})"

    def __str__(self) -> str:
        return format_number(self)

    def __reduce__(self) -> tuple[object, tuple[str]]:
        return (parse_number, (format_number(self),))


#: The number sqrt3 itself.
SQRT3 = _make(0, 1, 1)


def exact(value: object) -> QSqrt3:
    """Return ``value`` as a QSqrt3; accepts QSqrt3, int, Fraction and gmpy2 rationals.

    >>> exact(Fraction(1, 2))
    QSqrt3('1/2')
    """
    if type(value) is QSqrt3:
        return value
    n, d = _ratio(value)
    return _make(n, 0, d)


# -- text form -----------------------------------------------------------------------
# Possessive quantifiers (*+, ++) never give back what they matched, so a rejected
# input costs linear time, not the quadratic backtracking of plain " *" runs.
_SP = " *+"
_UINT = r"[0-9]++"
_URAT = rf"{_UINT}(?:{_SP}/{_SP}{_UINT})?"


def _sqrt_term(tag: str) -> str:
    return (
        rf"(?:(?P<c{tag}>{_URAT}){_SP}\*{_SP})?sqrt\({_SP}3{_SP}\)"
        rf"(?:{_SP}/{_SP}(?P<n{tag}>{_UINT}))?"
    )


_NUMBER = re.compile(
    rf"{_SP}(?P<neg>-)?{_SP}(?:(?P<r>{_URAT})(?:{_SP}(?P<op>[+-]){_SP}{_sqrt_term('1')})?"
    rf"|(?P<s>{_sqrt_term('2')})){_SP}"
)


def _excerpt(text: str) -> str:
    return repr(text) if len(text) <= 60 else repr(text[:57] + "...")


def _parse_urat(text: str, whole: str) -> Fraction:
    # gmpy2 converts digit strings of any length (int() stops at 4300 digits).
    num, _, den = text.partition("/")
    d = int(mpz(den.strip())) if den else 1
    if not d:
        raise NumberFormatError(f"zero denominator in number {_excerpt(whole)}")
    return Fraction(int(mpz(num.strip())), d)


def parse_number(text: object) -> QSqrt3:
    """Parse the text form of a number of Q(sqrt3); never evaluates anything.

    Accepted forms (spaces optional around operators): an integer ``-3``, a fraction
    ``p/q``, ``sqrt(3)``, ``c*sqrt(3)``, ``sqrt(3)/n``, ``c*sqrt(3)/n``, and the sums
    ``a + b*sqrt(3)`` and ``a - b*sqrt(3)`` where a is an integer or fraction, each with an
    optional leading minus sign. Anything else raises NumberFormatError.

    >>> parse_number("3 - 2*sqrt(3)") == 3 - 2 * SQRT3
    True
    >>> parse_number("sqrt(3)/2")
    QSqrt3('1/2*sqrt(3)')
    """
    if not isinstance(text, str):
        raise NumberFormatError(
            f'a number must be a string such as "1/2 + sqrt(3)", got {text!r:.60} of type {type(text).__name__}'
        )
    if len(text) > MAX_NUMBER_CHARS:
        raise NumberFormatError(f"number too long: {len(text)} characters (limit {MAX_NUMBER_CHARS})")
    m = _NUMBER.fullmatch(text)
    if m is None:
        raise NumberFormatError(f"not a number of the form a, p/q, c*sqrt(3), a + b*sqrt(3): {_excerpt(text)}")
    sign = -1 if m["neg"] else 1
    if m["s"] is not None:
        a = Fraction(0)
        b_sign = sign
        tag = "2"
    else:
        a = sign * _parse_urat(m["r"], text)
        if m["op"] is None:
            return QSqrt3(a)
        b_sign = 1 if m["op"] == "+" else -1
        tag = "1"
    c = _parse_urat(m["c" + tag], text) if m["c" + tag] else Fraction(1)
    n = _parse_urat(m["n" + tag], text) if m["n" + tag] else Fraction(1)
    if not n:
        raise NumberFormatError(f"division by zero in number {_excerpt(text)}")
    return QSqrt3(a, b_sign * c / n)


def _format_rational(q: Fraction) -> str:
    # gmpy2 prints integers of any length (str() of an int stops at 4300 digits).
    num = str(mpz(q.numerator))
    return num if q.denominator == 1 else f"{num}/{mpz(q.denominator)}"


def format_number(x: QSqrt3 | Rational) -> str:
    """The canonical text form: reduced fractions, zero parts left out.

    >>> format_number(QSqrt3(Fraction(1, 2), Fraction(-1, 6)))
    '1/2 - 1/6*sqrt(3)'
    >>> format_number(-SQRT3 / 3)
    '-1/3*sqrt(3)'
    """
    x = exact(x)
    a, b = x.a, x.b
    if not b:
        return _format_rational(a)
    mag = abs(b)
    sq = "sqrt(3)" if mag == 1 else f"{_format_rational(mag)}*sqrt(3)"
    if not a:
        return sq if b > 0 else f"-{sq}"
    return f"{_format_rational(a)} {'+' if b > 0 else '-'} {sq}"


def brief(x: QSqrt3 | Rational, limit: int = 60) -> str:
    """The canonical text of x, shortened with "..." beyond ``limit`` characters (messages)."""
    text = format_number(x)
    return text if len(text) <= limit else f"{text[: limit // 2]}...{text[-limit // 2 :]}"
