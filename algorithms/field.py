"""Exact numbers of the field Q(sqrt3) = { a + b*sqrt3 : a, b rational }.

Every construction the paper's algorithms make (midpoints, centroids, equilateral apexes,
lines at 60 degrees) stays inside this field, so every equality and every sign the
algorithms test is decided exactly.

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

import re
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
    "format_number",
    "parse_number",
]

#: Longest text form :func:`parse_number` accepts. Numbers written by the tool grow with
#: the length of an execution (each midpoint may double a denominator); ten thousand
#: characters holds executions of thousands of rounds and keeps hostile input cheap.
MAX_NUMBER_CHARS = 10_000

Rational = Union[int, Fraction, "mpq"]

_MPQ = type(mpq(0))
_MPZ = type(mpz(0))
_ZERO = mpq(0)


def _rational(value: object, what: str = "value") -> mpq:
    """Convert an exact rational (int, Fraction, gmpy2 mpq/mpz) to mpq; reject the rest."""
    kind = type(value)
    if kind is _MPQ:
        return value  # type: ignore[return-value]
    if kind is int or kind is _MPZ:
        return mpq(value)  # type: ignore[call-overload]
    if kind is Fraction:
        return mpq(value.numerator, value.denominator)  # type: ignore[attr-defined]
    if isinstance(value, bool):
        raise ExactnessError(f"{what} must be an exact number, got the bool {value!r}")
    if isinstance(value, float):
        raise ExactnessError(f"{what} must be exact (int, Fraction or QSqrt3), got the float {value!r}")
    if isinstance(value, (int, Fraction)):
        return _rational(Fraction(value), what)
    raise ExactnessError(f"{what} must be an exact number, got {value!r} of type {type(value).__name__}")


def _new(a: mpq, b: mpq) -> QSqrt3:
    """Build a QSqrt3 from two mpq without checks (the hot path of every operation)."""
    r = object.__new__(QSqrt3)
    r._a = a
    r._b = b
    return r


def _sign(a: mpq, b: mpq) -> int:
    """Sign of a + b*sqrt3.

    When a and b have opposite signs the answer is the sign of the larger magnitude,
    decided without roots by comparing a^2 with 3*b^2 (they cannot be equal: sqrt3 is
    irrational, so a^2 = 3 b^2 forces a = b = 0).
    """
    if not b:
        return (a > 0) - (a < 0)
    sb = 1 if b > 0 else -1
    if not a:
        return sb
    sa = 1 if a > 0 else -1
    if sa == sb:
        return sa
    return sa if a * a > 3 * b * b else sb


class QSqrt3:
    """An exact element a + b*sqrt3 of Q(sqrt3), with a and b rational.

    Values are immutable (the two parts are written only when the value is made) and
    hashable; a value with b = 0 equals, and hashes like, the rational a. Arithmetic
    mixes with int, Fraction and gmpy2 rationals; a float operand raises
    :class:`~algorithms.errors.ExactnessError` rather than silently losing exactness.
    """

    __slots__ = ("_a", "_b")
    _a: mpq
    _b: mpq

    def __new__(cls, a: Rational = 0, b: Rational = 0) -> QSqrt3:
        return _new(_rational(a, "rational part"), _rational(b, "sqrt(3) part"))

    # -- parts -----------------------------------------------------------------------
    @property
    def a(self) -> Fraction:
        """The rational part, as a Fraction."""
        return Fraction(int(self._a.numerator), int(self._a.denominator))

    @property
    def b(self) -> Fraction:
        """The coefficient of sqrt3, as a Fraction."""
        return Fraction(int(self._b.numerator), int(self._b.denominator))

    def is_rational(self) -> bool:
        """True when the sqrt3 part is zero."""
        return not self._b

    def conjugate(self) -> QSqrt3:
        """The Galois conjugate a - b*sqrt3."""
        return _new(self._a, -self._b)

    def norm(self) -> Fraction:
        """The field norm a^2 - 3 b^2 (zero only for zero)."""
        n = self._a * self._a - 3 * self._b * self._b
        return Fraction(int(n.numerator), int(n.denominator))

    def sign(self) -> int:
        """-1, 0 or 1, decided exactly."""
        return _sign(self._a, self._b)

    # -- arithmetic ------------------------------------------------------------------
    def __add__(self, other: object) -> QSqrt3:
        if type(other) is QSqrt3:
            return _new(self._a + other._a, self._b + other._b)
        return _new(self._a + _rational(other, "operand"), self._b)

    __radd__ = __add__

    def __sub__(self, other: object) -> QSqrt3:
        if type(other) is QSqrt3:
            return _new(self._a - other._a, self._b - other._b)
        return _new(self._a - _rational(other, "operand"), self._b)

    def __rsub__(self, other: object) -> QSqrt3:
        return _new(_rational(other, "operand") - self._a, -self._b)

    def __mul__(self, other: object) -> QSqrt3:
        a1 = self._a
        b1 = self._b
        if type(other) is QSqrt3:
            a2 = other._a
            b2 = other._b
            if not b2:
                return _new(a1 * a2, b1 * a2) if b1 else _new(a1 * a2, _ZERO)
            if not b1:
                return _new(a1 * a2, a1 * b2)
            return _new(a1 * a2 + 3 * (b1 * b2), a1 * b2 + b1 * a2)
        r = _rational(other, "operand")
        return _new(a1 * r, b1 * r)

    __rmul__ = __mul__

    def __truediv__(self, other: object) -> QSqrt3:
        if type(other) is QSqrt3:
            a2 = other._a
            b2 = other._b
            if not b2:
                return _new(self._a / a2, self._b / a2)
            n = a2 * a2 - 3 * (b2 * b2)
            # x / y = x * conj(y) / norm(y)
            a1 = self._a
            b1 = self._b
            return _new((a1 * a2 - 3 * (b1 * b2)) / n, (b1 * a2 - a1 * b2) / n)
        r = _rational(other, "divisor")
        return _new(self._a / r, self._b / r)

    def __rtruediv__(self, other: object) -> QSqrt3:
        return QSqrt3(_rational(other, "operand")) / self

    def __neg__(self) -> QSqrt3:
        return _new(-self._a, -self._b)

    def __pos__(self) -> QSqrt3:
        return self

    def __abs__(self) -> QSqrt3:
        return self if _sign(self._a, self._b) >= 0 else _new(-self._a, -self._b)

    def __pow__(self, exponent: int) -> QSqrt3:
        if type(exponent) is not int:
            raise ExactnessError(f"exponent must be an int, got {exponent!r}")
        if exponent < 0:
            return (1 / self) ** (-exponent)
        result = _new(mpq(1), _ZERO)
        base = self
        while exponent:
            if exponent & 1:
                result = result * base
            base = base * base
            exponent >>= 1
        return result

    # -- comparison ------------------------------------------------------------------
    def _diff(self, other: object) -> tuple[mpq, mpq]:
        if type(other) is QSqrt3:
            return self._a - other._a, self._b - other._b
        return self._a - _rational(other, "operand"), self._b

    def __eq__(self, other: object) -> bool:
        if type(other) is QSqrt3:
            return self._a == other._a and self._b == other._b
        if isinstance(other, (int, Fraction, _MPQ, _MPZ)) and not isinstance(other, bool):
            return not self._b and self._a == other
        if isinstance(other, float):
            raise ExactnessError(f"cannot compare an exact number with the float {other!r}")
        return NotImplemented

    def __ne__(self, other: object) -> bool:
        eq = self.__eq__(other)
        return eq if eq is NotImplemented else not eq

    def __lt__(self, other: object) -> bool:
        return _sign(*self._diff(other)) < 0

    def __le__(self, other: object) -> bool:
        return _sign(*self._diff(other)) <= 0

    def __gt__(self, other: object) -> bool:
        return _sign(*self._diff(other)) > 0

    def __ge__(self, other: object) -> bool:
        return _sign(*self._diff(other)) >= 0

    def __bool__(self) -> bool:
        return bool(self._a) or bool(self._b)

    def __hash__(self) -> int:
        if not self._b:
            return hash(self._a)
        return hash((self._a, self._b))

    # -- conversion ------------------------------------------------------------------
    def __float__(self) -> float:
        """A float approximation, for plots and screening only; never for decisions."""
        return float(self._a) + float(self._b) * 1.7320508075688772

    def __repr__(self) -> str:
        return f"QSqrt3({format_number(self)!r})"

    def __str__(self) -> str:
        return format_number(self)

    def __reduce__(self) -> tuple[object, tuple[str]]:
        return (parse_number, (format_number(self),))


#: The number sqrt3 itself.
SQRT3 = _new(mpq(0), mpq(1))


def exact(value: object) -> QSqrt3:
    """Return ``value`` as a QSqrt3; accepts QSqrt3, int, Fraction and gmpy2 rationals.

    >>> exact(Fraction(1, 2))
    QSqrt3('1/2')
    """
    if type(value) is QSqrt3:
        return value
    return _new(_rational(value), _ZERO)


# -- text form -----------------------------------------------------------------------
_UINT = r"[0-9]+"
_URAT = rf"{_UINT}(?: */ *{_UINT})?"


def _sqrt_term(tag: str) -> str:
    return rf"(?:(?P<c{tag}>{_URAT}) *\* *)?sqrt\( *3 *\)(?: */ *(?P<n{tag}>{_UINT}))?"


_NUMBER = re.compile(
    rf" *(?P<neg>-)? *(?:(?P<r>{_URAT})(?: *(?P<op>[+-]) *{_sqrt_term('1')})?"
    rf"|(?P<s>{_sqrt_term('2')})) *"
)


def _parse_urat(text: str, whole: str) -> mpq:
    num, _, den = text.partition("/")
    d = mpz(den.strip()) if den else mpz(1)
    if not d:
        raise NumberFormatError(f"zero denominator in number {_excerpt(whole)}")
    return mpq(mpz(num.strip()), d)


def _excerpt(text: str) -> str:
    return repr(text) if len(text) <= 60 else repr(text[:57] + "...")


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
            f'a number must be a string such as "1/2 + sqrt(3)", got {text!r} of type {type(text).__name__}'
        )
    if len(text) > MAX_NUMBER_CHARS:
        raise NumberFormatError(f"number too long: {len(text)} characters (limit {MAX_NUMBER_CHARS})")
    m = _NUMBER.fullmatch(text)
    if m is None:
        raise NumberFormatError(
            f"not a number of the form a, p/q, c*sqrt(3), a + b*sqrt(3): {_excerpt(text)}"
        )
    sign = -1 if m["neg"] else 1
    if m["s"] is not None:
        a = _ZERO
        b_sign = sign
    else:
        a = sign * _parse_urat(m["r"], text)
        if m["op"] is None:
            return _new(a, _ZERO)
        b_sign = 1 if m["op"] == "+" else -1
    tag = "2" if m["s"] is not None else "1"
    c = _parse_urat(m["c" + tag], text) if m["c" + tag] else mpq(1)
    n = _parse_urat(m["n" + tag], text) if m["n" + tag] else mpq(1)
    if not n:
        raise NumberFormatError(f"division by zero in number {_excerpt(text)}")
    return _new(a, b_sign * c / n)


def _format_rational(q: mpq) -> str:
    return str(q.numerator) if q.denominator == 1 else f"{q.numerator}/{q.denominator}"


def format_number(x: QSqrt3 | Rational) -> str:
    """The canonical text form: reduced fractions, zero parts left out.

    >>> format_number(QSqrt3(Fraction(1, 2), Fraction(-1, 6)))
    '1/2 - 1/6*sqrt(3)'
    >>> format_number(-SQRT3 / 3)
    '-1/3*sqrt(3)'
    """
    x = exact(x)
    a, b = x._a, x._b
    if not b:
        return _format_rational(a)
    mag = abs(b)
    sq = "sqrt(3)" if mag == 1 else f"{_format_rational(mag)}*sqrt(3)"
    if not a:
        return sq if b > 0 else f"-{sq}"
    return f"{_format_rational(a)} {'+' if b > 0 else '-'} {sq}"
