"""The arithmetic of Q(sqrt3) in pure Python: the reference kernel.

A value is an integer triple (p + q*sqrt3) / d with d > 0, not necessarily in lowest
terms. This module and the compiled ``algorithms._qsqrt3`` have the same interface and
compute the same triples by the same formulas (``tests/test_kernels.py`` checks that they
agree on every operation); ``algorithms.field`` picks one (``VERIFY_KERNEL``) and builds
the public class :class:`~algorithms.field.QSqrt3` on its ``Base``:

- ``Base``: the hot operations (+, -, *, / and comparisons with another value or an int,
  negation, hashing, truth) and the read-only parts ``_p``, ``_q``, ``_d``;
- ``make(p, q, d)``: the value (p + q*sqrt3) / d of the registered class, reduced by the
  gcd of the three when d exceeds ``REDUCE_ABOVE``;
- ``register(cls, slow)``: the class results are made of, and the functions that handle
  every other operand (Fractions, gmpy2 numbers, int subclasses, floats, symbolic values)
  by name: ``add``, ``sub``, ``rsub``, ``mul``, ``truediv``, ``rtruediv`` (each
  ``f(value, other)``), ``eq`` (``f(value, other)``), ``diff`` (``f(value, other)`` ->
  the integers (p, q) of value - other over a positive denominator) and ``hash``
  (``f(value)``, for what the fast hash does not cover);
- ``integer_sign(p, q)``: the sign of p + q*sqrt3 for integers p, q.

Results are reduced only when the denominator outgrows ``REDUCE_ABOVE`` (or when a value
is hashed or printed): plain integer arithmetic with no gcd per operation is what makes
the kernel fast. Which operations reduce is part of the interface (``bits()`` reads the
stored triple): additions and subtractions of two values with the same denominator and
negation keep the triple as computed; every other operation goes through ``make``.
"""

from __future__ import annotations

import math
import sys
from collections.abc import Callable
from typing import Any, Self

__all__ = ["REDUCE_ABOVE", "Base", "integer_sign", "make", "register"]

REDUCE_ABOVE = 1 << 96

_alloc = object.__new__
_gcd = math.gcd
_HASH_MODULUS = sys.hash_info.modulus
#: The registered class (set by ``register``) and the handlers of other operands.
_CLS: Any = None
_SLOW: dict[str, Callable[..., Any]] = {}


def register(cls: type, slow: dict[str, Callable[..., Any]]) -> None:
    """Make results of ``cls`` (a subclass of Base) and send other operands to ``slow``."""
    global _CLS
    _CLS = cls
    _SLOW.clear()
    _SLOW.update(slow)


def make(p: int, q: int, d: int) -> Any:
    """The value (p + q*sqrt3) / d for d > 0, reduced if d is large."""
    if d > REDUCE_ABOVE:
        g = _gcd(p, q, d)
        if g > 1:
            p //= g
            q //= g
            d //= g
    r = _alloc(_CLS)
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


def _rational_hash(p: int, d: int) -> int | None:
    """hash(Fraction(p, d)) for d > 0, without building the Fraction (Python hashes a
    rational as p * d^-1 modulo a prime); None when d is a multiple of the prime."""
    if d == 1:
        return hash(p)
    if not d % _HASH_MODULUS:
        return None
    h = hash(hash(abs(p)) * pow(d, -1, _HASH_MODULUS))
    h = h if p >= 0 else -h
    return -2 if h == -1 else h


class Base:
    """The hot operations of a value (p + q*sqrt3) / d; see the module docstring."""

    __slots__ = ("_p", "_q", "_d")
    _p: int
    _q: int
    _d: int

    # Each operation handles a value of the registered class first, then a plain int, and
    # hands anything else to the registered handlers; object creation is inlined where no
    # reduction can be needed.
    def __add__(self, other: Any) -> Self:
        if type(other) is _CLS:
            d1 = self._d
            d2 = other._d
            if d1 == d2:
                r = _alloc(_CLS)
                r._p = self._p + other._p
                r._q = self._q + other._q
                r._d = d1
                return r
            d = d1 * d2
            if d > REDUCE_ABOVE:
                return make(self._p * d2 + other._p * d1, self._q * d2 + other._q * d1, d)
            r = _alloc(_CLS)
            r._p = self._p * d2 + other._p * d1
            r._q = self._q * d2 + other._q * d1
            r._d = d
            return r
        if type(other) is int:
            return make(self._p + other * self._d, self._q, self._d)
        return _SLOW["add"](self, other)

    __radd__ = __add__

    def __sub__(self, other: Any) -> Self:
        if type(other) is _CLS:
            d1 = self._d
            d2 = other._d
            if d1 == d2:
                r = _alloc(_CLS)
                r._p = self._p - other._p
                r._q = self._q - other._q
                r._d = d1
                return r
            d = d1 * d2
            if d > REDUCE_ABOVE:
                return make(self._p * d2 - other._p * d1, self._q * d2 - other._q * d1, d)
            r = _alloc(_CLS)
            r._p = self._p * d2 - other._p * d1
            r._q = self._q * d2 - other._q * d1
            r._d = d
            return r
        if type(other) is int:
            return make(self._p - other * self._d, self._q, self._d)
        return _SLOW["sub"](self, other)

    def __rsub__(self, other: Any) -> Self:
        if type(other) is int:
            return make(other * self._d - self._p, -self._q, self._d)
        return _SLOW["rsub"](self, other)

    def __mul__(self, other: Any) -> Self:
        p1 = self._p
        q1 = self._q
        if type(other) is _CLS:
            p2 = other._p
            q2 = other._q
            d = self._d * other._d
            if d > REDUCE_ABOVE:
                return make(p1 * p2 + 3 * q1 * q2, p1 * q2 + q1 * p2, d)
            r = _alloc(_CLS)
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
            return make(p1 * other, q1 * other, self._d)
        return _SLOW["mul"](self, other)

    __rmul__ = __mul__

    def __truediv__(self, other: Any) -> Self:
        if type(other) is _CLS:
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
            return make(-p, -q, -d) if d < 0 else make(p, q, d)
        if type(other) is int:
            if other > 0:
                d = self._d * other
                if d > REDUCE_ABOVE:
                    return make(self._p, self._q, d)
                r = _alloc(_CLS)
                r._p = self._p
                r._q = self._q
                r._d = d
                return r
            if not other:
                raise ZeroDivisionError("division of a QSqrt3 by zero")
            return make(-self._p, -self._q, -self._d * other)
        return _SLOW["truediv"](self, other)

    def __rtruediv__(self, other: Any) -> Self:
        return _SLOW["rtruediv"](self, other)

    def __neg__(self) -> Self:
        r = _alloc(_CLS)
        r._p = -self._p
        r._q = -self._q
        r._d = self._d
        return r

    def __pos__(self) -> Self:
        return self

    def __abs__(self) -> Self:
        return self if _sign(self._p, self._q) >= 0 else -self

    # -- comparison ------------------------------------------------------------------
    def _diff(self, other: Any) -> tuple[int, int]:
        """Numerator (p, q) of self - other over a positive denominator."""
        if type(other) is _CLS:
            d1 = self._d
            d2 = other._d
            if d1 == d2:
                return self._p - other._p, self._q - other._q
            return self._p * d2 - other._p * d1, self._q * d2 - other._q * d1
        if type(other) is int:
            return self._p - other * self._d, self._q
        return _SLOW["diff"](self, other)  # type: ignore[no-any-return]

    def __eq__(self, other: Any) -> bool:
        if type(other) is _CLS:
            d1 = self._d
            d2 = other._d
            if d1 == d2:
                return self._p == other._p and self._q == other._q
            return self._p * d2 == other._p * d1 and self._q * d2 == other._q * d1
        if type(other) is int:
            return not self._q and self._p == other * self._d
        return _SLOW["eq"](self, other)  # type: ignore[no-any-return]

    def __ne__(self, other: Any) -> bool:
        eq = self.__eq__(other)
        return eq if eq is NotImplemented else not eq

    # The order tests inline the case of a rational difference (no sqrt3 part) before
    # falling back to the full sign computation.
    def __lt__(self, other: Any) -> bool:
        if type(other) is _CLS and self._d == other._d:
            p = self._p - other._p
            q = self._q - other._q
        else:
            r = self._diff(other)
            if r is NotImplemented:
                return r  # type: ignore[no-any-return]
            p, q = r
        return p < 0 if not q else _sign(p, q) < 0

    def __le__(self, other: Any) -> bool:
        r = self._diff(other)
        if r is NotImplemented:
            return r  # type: ignore[no-any-return]
        p, q = r
        return p <= 0 if not q else _sign(p, q) < 0

    def __gt__(self, other: Any) -> bool:
        if type(other) is _CLS and self._d == other._d:
            p = self._p - other._p
            q = self._q - other._q
        else:
            r = self._diff(other)
            if r is NotImplemented:
                return r  # type: ignore[no-any-return]
            p, q = r
        return p > 0 if not q else _sign(p, q) > 0

    def __ge__(self, other: Any) -> bool:
        r = self._diff(other)
        if r is NotImplemented:
            return r  # type: ignore[no-any-return]
        p, q = r
        return p >= 0 if not q else _sign(p, q) > 0

    def __bool__(self) -> bool:
        return bool(self._p) or bool(self._q)

    def __hash__(self) -> int:
        if not self._q:
            h = _rational_hash(self._p, self._d)
            return _SLOW["hash"](self) if h is None else h  # type: ignore[no-any-return]
        g = _gcd(self._p, self._q, self._d)
        return hash((self._p // g, self._q // g, self._d // g))

    def integers(self) -> tuple[int, int, int]:
        """Integers (p, q, d), d > 0, with self = (p + q*sqrt3) / d; not necessarily in lowest
        terms (for code that works over a common denominator, such as canonical forms)."""
        return self._p, self._q, self._d
