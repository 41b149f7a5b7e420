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
import importlib
import math
import os
import re
from fractions import Fraction
from types import ModuleType
from typing import TYPE_CHECKING, Union

from gmpy2 import mpq, mpz

from algorithms.errors import ExactnessError, NumberFormatError, SettingError

__all__ = [
    "KERNEL",
    "KERNEL_REASON",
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


def _load_kernel() -> tuple[ModuleType, str]:
    """The arithmetic kernel ``VERIFY_KERNEL`` names: ``c`` (the compiled one, built by
    ``pip install``), ``python`` (the pure-Python reference), or, unset or empty, the
    compiled one where it was built and the pure-Python one otherwise; with why that one
    runs. Both compute the same triples. Any other value, or ``c`` where the compiled kernel
    cannot be loaded, is a :class:`SettingError` naming the variable."""
    raw = os.environ.get("VERIFY_KERNEL", "")
    choice = raw.strip().lower()
    if choice not in ("", "c", "python"):
        shown = raw if len(raw) <= 40 else raw[:40] + "..."
        raise SettingError(f"VERIFY_KERNEL must be 'c', 'python' or unset, not {shown!r}")
    if choice == "python":
        return importlib.import_module("algorithms._qsqrt3_py"), "VERIFY_KERNEL=python"
    try:
        return importlib.import_module("algorithms._qsqrt3"), "built by pip install"
    except ImportError as e:
        unbuilt = isinstance(e, ModuleNotFoundError) and e.name == "algorithms._qsqrt3"
        why = "pip install did not build it: no C compiler or Python headers?" if unbuilt else str(e)
        if choice == "c":
            raise SettingError(
                f"VERIFY_KERNEL=c asks for the compiled kernel, which cannot be loaded ({why}); install with a C "
                "compiler and the Python headers (pip install -e .), or unset VERIFY_KERNEL for the pure-Python one"
            ) from None
        return importlib.import_module("algorithms._qsqrt3_py"), f"the compiled kernel cannot be loaded: {why}"


_kernel, KERNEL_REASON = _load_kernel()
#: Which kernel does the arithmetic: "c" or "python"; KERNEL_REASON says why that one.
KERNEL = "python" if _kernel.__name__.endswith("_py") else "c"
_make = _kernel.make
integer_sign = _kernel.integer_sign
_gcd = math.gcd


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


#: Operands the arithmetic converts (a float among them, to refuse it with its own message);
#: with any other kind of value an operation returns NotImplemented, so that Python asks the
#: other operand (the polynomial coordinates of symbolic execution take a QSqrt3 constant).
_OPERANDS = (int, Fraction, _MPQ, _MPZ, float)


# -- the operands the kernel hands over: neither a QSqrt3 nor an int ------------------
def _add(x: QSqrt3, other: object) -> QSqrt3:
    if not isinstance(other, _OPERANDS):
        return NotImplemented  # another kind of value (a symbolic one) may know how
    n, m = _ratio(other, "operand")
    p, q, d = x.integers()
    return _make(p * m + n * d, q * m, d * m)  # type: ignore[no-any-return]


def _sub(x: QSqrt3, other: object) -> QSqrt3:
    if not isinstance(other, _OPERANDS):
        return NotImplemented
    n, m = _ratio(other, "operand")
    p, q, d = x.integers()
    return _make(p * m - n * d, q * m, d * m)  # type: ignore[no-any-return]


def _rsub(x: QSqrt3, other: object) -> QSqrt3:
    if not isinstance(other, _OPERANDS):
        return NotImplemented
    n, m = _ratio(other, "operand")
    p, q, d = x.integers()
    return _make(n * d - p * m, -q * m, d * m)  # type: ignore[no-any-return]


def _mul(x: QSqrt3, other: object) -> QSqrt3:
    if not isinstance(other, _OPERANDS):
        return NotImplemented
    n, m = _ratio(other, "operand")
    p, q, d = x.integers()
    return _make(p * n, q * n, d * m)  # type: ignore[no-any-return]


def _truediv(x: QSqrt3, other: object) -> QSqrt3:
    if not isinstance(other, _OPERANDS):
        return NotImplemented
    n, m = _ratio(other, "divisor")
    if not n:
        raise ZeroDivisionError("division of a QSqrt3 by zero")
    p, q, d = x.integers()
    if n < 0:
        return _make(-p * m, -q * m, -d * n)  # type: ignore[no-any-return]
    return _make(p * m, q * m, d * n)  # type: ignore[no-any-return]


def _rtruediv(x: QSqrt3, other: object) -> QSqrt3:
    if not isinstance(other, _OPERANDS):
        return NotImplemented
    n, m = _ratio(other, "operand")
    return _make(n, 0, m) / x  # type: ignore[no-any-return]


def _diff(x: QSqrt3, other: object) -> tuple[int, int]:
    if getattr(type(other), "_exact_number", False):
        return NotImplemented  # an Algebraic value compares itself (the reflected operator)
    n, m = _ratio(other, "operand")
    p, q, d = x.integers()
    return p * m - n * d, q * m


def _eq(x: QSqrt3, other: object) -> bool:
    if isinstance(other, (int, Fraction, _MPQ, _MPZ)) and not isinstance(other, bool):
        n, m = _ratio(other)
        p, q, d = x.integers()
        return not q and p * m == n * d
    if isinstance(other, float):
        raise ExactnessError(f"cannot compare an exact number with the float {other!r}")
    return NotImplemented


def _hash(x: QSqrt3) -> int:
    """The hash of any value: that of the rational it equals, or of its reduced triple."""
    p, q, d = x.integers()
    if not q:
        return hash(Fraction(p, d))
    g = _gcd(p, q, d)
    return hash((p // g, q // g, d // g))


if TYPE_CHECKING:
    from algorithms._qsqrt3_py import Base as _Base
else:
    _Base = _kernel.Base


class QSqrt3(_Base):
    """An exact element a + b*sqrt3 of Q(sqrt3), with a and b rational.

    Stored as integers (p + q*sqrt3) / d with d > 0, not necessarily in lowest terms;
    equality, order and hashing never depend on the representation. Values are
    immutable (the parts are written only when the value is made) and hashable; a value
    with b = 0 equals, and hashes like, the rational a. Arithmetic mixes with int,
    Fraction and gmpy2 rationals; a float operand raises
    :class:`~algorithms.errors.ExactnessError` rather than silently losing exactness.
    The arithmetic itself is the kernel's (:data:`KERNEL`).
    """

    __slots__ = ()
    _p: int
    _q: int
    _d: int

    def __new__(cls, a: Rational | QSqrt3 = 0, b: Rational | QSqrt3 = 0) -> QSqrt3:
        if type(a) is QSqrt3 or type(b) is QSqrt3:
            return exact(a) + exact(b) * SQRT3  # type: ignore[no-any-return]
        an, ad = _ratio(a, "rational part")
        bn, bd = _ratio(b, "sqrt(3) part")
        d = ad * bd // _gcd(ad, bd)
        return _make(an * (d // ad), bn * (d // bd), d)  # type: ignore[no-any-return]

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
        p, q, d = self.integers()
        return max(abs(p).bit_length(), abs(q).bit_length(), d.bit_length())

    def is_rational(self) -> bool:
        """True when the sqrt3 part is zero."""
        return not self._q

    def conjugate(self) -> QSqrt3:
        """The Galois conjugate a - b*sqrt3."""
        return _make(self._p, -self._q, self._d)  # type: ignore[no-any-return]

    def norm(self) -> Fraction:
        """The field norm a^2 - 3 b^2 (zero only for zero)."""
        p, q, d = self.integers()
        return Fraction(p * p - 3 * q * q, d * d)

    def sign(self) -> int:
        """-1, 0 or 1, decided exactly."""
        return integer_sign(self._p, self._q)  # type: ignore[no-any-return]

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
        return result  # type: ignore[no-any-return]

    # -- conversion ------------------------------------------------------------------
    def __float__(self) -> float:
        """The nearest float, for plots and screening only; never for decisions.

        Computed in decimal arithmetic with enough digits that the two parts cannot
        cancel each other out: the result has the exact sign and full float precision.
        """
        p, q, d = self.integers()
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


_kernel.register(
    QSqrt3,
    {
        "add": _add,
        "sub": _sub,
        "rsub": _rsub,
        "mul": _mul,
        "truediv": _truediv,
        "rtruediv": _rtruediv,
        "diff": _diff,
        "eq": _eq,
        "hash": _hash,
    },
)

#: The number sqrt3 itself.
SQRT3 = _make(0, 1, 1)


def exact(value: object) -> QSqrt3:
    """Return ``value`` as a QSqrt3; accepts QSqrt3, int, Fraction and gmpy2 rationals,
    and returns an :class:`~algorithms.algebraic.Algebraic` value unchanged.

    >>> exact(Fraction(1, 2))
    QSqrt3('1/2')
    """
    if type(value) is QSqrt3 or getattr(type(value), "_exact_number", False):
        return value  # type: ignore[return-value]  # an Algebraic value stays what it is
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
    if type(x) is not QSqrt3:
        return str(x)  # an Algebraic value prints itself in its field's generators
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
