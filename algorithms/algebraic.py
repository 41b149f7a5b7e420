"""Exact real algebraic numbers: elements of a real number field, and exact square roots.

An :class:`Algebraic` is p(theta) for a polynomial p of degree below the field's degree
(:mod:`algorithms.numberfield`). An operation whose result is rational (a constant
polynomial) or whose field is Q(sqrt3) returns a :class:`~algorithms.field.QSqrt3`, the
fast path, so the two kinds mix freely and Q(sqrt3) code never sees the general one unless
its input does. (A value of Q(sqrt3) computed inside a bigger field, such as
(c + sqrt3) - c, stays an Algebraic of that field; it equals, and hashes like, the QSqrt3
value.) Values of two different fields combine in their compositum (computed once, then
cached).

Decisions are exact: equality compares reduced polynomials; a sign is the sign of p at a
rational point t near theta once |p(t)| exceeds |theta - t| * max |p'| on the interval
(the mean-value bound), refining theta's interval by exact bisection until it does.

>>> from fractions import Fraction
>>> r2 = sqrt(2)
>>> r2 * r2 == 2, (r2 - Fraction(141421356, 100000000)).sign()
(True, 1)
>>> sqrt(12)
QSqrt3('2*sqrt(3)')
"""

from __future__ import annotations

import math
from fractions import Fraction

from flint import fmpq, fmpq_mat, fmpq_poly

from algorithms.errors import ExactnessError, FieldError
from algorithms.field import QSqrt3, exact
from algorithms.numberfield import (
    RATIONALS,
    SQRT3_FIELD,
    NumberField,
    compositum,
    count_roots,
    generator_field,
)

__all__ = ["Algebraic", "element", "enclosure", "field_and_poly", "sqrt"]

_RATIONAL_TYPES = (int, Fraction)


def _fq(q: Fraction) -> fmpq:
    return fmpq(q.numerator, q.denominator)


def _frac(q: fmpq) -> Fraction:
    return Fraction(int(q.p), int(q.q))


def element(f: NumberField, p: fmpq_poly) -> QSqrt3 | Algebraic:
    """The value p(theta) of field f: a QSqrt3 when it is rational or f is Q(sqrt3)."""
    p = f.reduce(p)
    if p.degree() <= 0:
        c = p.coeffs()
        return QSqrt3(_frac(c[0]) if c else Fraction(0))
    if f.is_sqrt3:  # theta is +sqrt3 there
        c = p.coeffs()
        return QSqrt3(_frac(c[0]), _frac(c[1]))
    obj = object.__new__(Algebraic)
    obj.field = f
    obj.poly = p
    obj._hash = None
    return obj


def field_and_poly(x: object) -> tuple[NumberField | None, fmpq_poly]:
    """(field, polynomial in its theta) of an exact value; the field is None for a rational."""
    if type(x) is Algebraic:
        return x.field, x.poly
    if type(x) is QSqrt3:
        p, q, d = x.integers()
        if not q:
            return None, fmpq_poly([fmpq(p, d)])
        return SQRT3_FIELD, fmpq_poly([fmpq(p, d), fmpq(q, d)])
    if isinstance(x, bool) or not isinstance(x, _RATIONAL_TYPES):
        if isinstance(x, float):
            raise ExactnessError(f"an exact computation got the float {x!r}")
        rational = exact(x)  # gmpy2 rationals; anything else raises ExactnessError
        if type(rational) is not QSqrt3:
            return field_and_poly(rational)
        return None, fmpq_poly([_fq(rational.a)])
    return None, fmpq_poly([_fq(Fraction(x))])


def _foreign(other: object) -> bool:
    """True for an operand that is no kind of number this module knows (nor a float, which
    is refused): the operation returns NotImplemented, so Python asks the other operand
    (the polynomial coordinates of symbolic execution take an Algebraic constant)."""
    kind = type(other)
    return not (kind in _KINDS or kind.__module__.startswith("gmpy2") or isinstance(other, (int, Fraction, float)))


def _lift(x: object, y: object) -> tuple[NumberField, fmpq_poly, fmpq_poly]:
    fx, px = field_and_poly(x)
    fy, py = field_and_poly(y)
    if fx is None:
        return fy or RATIONALS, px, py
    if fy is None or fx is fy or fx == fy:
        return fx, px, py
    k, ex, ey = compositum(fx, fy)
    return k, ex(px), ey(py)


class Algebraic:
    """An element of a real number field other than Q and Q(sqrt3): see the module text.

    Immutable and hashable; equal values hash alike whatever field holds them (the hash
    is that of the minimal polynomial over Q, or of the QSqrt3 or rational value).
    Arithmetic mixes with int, Fraction, QSqrt3 and other Algebraic values; a float is
    refused.
    """

    __slots__ = ("field", "poly", "_hash")
    field: NumberField
    poly: fmpq_poly
    _hash: int | None

    def __init__(self) -> None:  # pragma: no cover - values come from element()
        raise TypeError("make Algebraic values with algorithms.algebraic.element or parse_algebraic")

    # -- arithmetic --------------------------------------------------------------
    def __add__(self, other: object) -> QSqrt3 | Algebraic:
        if _foreign(other):
            return NotImplemented
        f, a, b = _lift(self, other)
        return element(f, a + b)

    __radd__ = __add__

    def __sub__(self, other: object) -> QSqrt3 | Algebraic:
        if _foreign(other):
            return NotImplemented
        f, a, b = _lift(self, other)
        return element(f, a - b)

    def __rsub__(self, other: object) -> QSqrt3 | Algebraic:
        if _foreign(other):
            return NotImplemented
        f, a, b = _lift(other, self)
        return element(f, a - b)

    def __mul__(self, other: object) -> QSqrt3 | Algebraic:
        if _foreign(other):
            return NotImplemented
        f, a, b = _lift(self, other)
        return element(f, f.reduce(a * b))

    __rmul__ = __mul__

    def __truediv__(self, other: object) -> QSqrt3 | Algebraic:
        if _foreign(other):
            return NotImplemented
        f, a, b = _lift(self, other)
        return element(f, f.reduce(a * _inverse(f, b)))

    def __rtruediv__(self, other: object) -> QSqrt3 | Algebraic:
        if _foreign(other):
            return NotImplemented
        f, a, b = _lift(other, self)
        return element(f, f.reduce(a * _inverse(f, b)))

    def __neg__(self) -> QSqrt3 | Algebraic:
        return element(self.field, -self.poly)

    def __pos__(self) -> Algebraic:
        return self

    def __abs__(self) -> QSqrt3 | Algebraic:
        return -self if self.sign() < 0 else self

    def __pow__(self, exponent: int) -> QSqrt3 | Algebraic:
        if type(exponent) is not int:
            raise ExactnessError(f"exponent must be an int, got {exponent!r}")
        if exponent < 0:
            return (1 / self) ** (-exponent)  # type: ignore[operator, no-any-return]
        return element(self.field, self.field.power(self.poly, exponent))

    # -- order ---------------------------------------------------------------------
    def sign(self) -> int:
        """-1 or 1 (an Algebraic value is never zero), decided exactly."""
        return _sign(self.field, self.poly)

    def _cmp(self, other: object) -> int:
        if isinstance(other, float):
            raise ExactnessError(f"cannot compare an exact number with the float {other!r}")
        f, a, b = _lift(self, other)
        return _sign(f, a - b)

    def __lt__(self, other: object) -> bool:
        return NotImplemented if _foreign(other) else self._cmp(other) < 0

    def __le__(self, other: object) -> bool:
        return NotImplemented if _foreign(other) else self._cmp(other) <= 0

    def __gt__(self, other: object) -> bool:
        return NotImplemented if _foreign(other) else self._cmp(other) > 0

    def __ge__(self, other: object) -> bool:
        return NotImplemented if _foreign(other) else self._cmp(other) >= 0

    def __eq__(self, other: object) -> bool:
        if isinstance(other, float):
            raise ExactnessError(f"cannot compare an exact number with the float {other!r}")
        if type(other) is Algebraic and other.field is self.field:
            return bool(self.poly == other.poly)
        if not (type(other) in (QSqrt3, Algebraic, Fraction, int) or _is_gmpy(other)):
            return NotImplemented
        f, a, b = _lift(self, other)
        return bool(a == b)

    def __ne__(self, other: object) -> bool:
        eq = self.__eq__(other)
        return eq if eq is NotImplemented else not eq

    def __hash__(self) -> int:
        if self._hash is None:
            self._hash = _value_hash(self)
        return self._hash

    def __bool__(self) -> bool:
        return True

    # -- parts and sizes --------------------------------------------------------------
    def is_rational(self) -> bool:
        return False

    def bits(self) -> int:
        """The size, in bits, of the largest numerator or denominator of its coefficients."""
        return max(max(int(c.p).bit_length(), int(c.q).bit_length()) for c in self.poly.coeffs())

    def minimal_polynomial(self) -> fmpq_poly:
        """The monic minimal polynomial over Q."""
        return _multiplication_matrix(self.field, self.poly).minpoly()

    def coordinates(self) -> tuple[Fraction, ...]:
        """Coefficients of the polynomial in theta, constant term first, deg F of them."""
        cs = [_frac(c) for c in self.poly.coeffs()]
        return tuple(cs + [Fraction(0)] * (self.field.degree - len(cs)))

    # -- conversion ---------------------------------------------------------------------
    def __float__(self) -> float:
        """The nearest float, for pictures and screening only (never for a decision)."""
        return _approximate(self.field, self.poly)

    def __repr__(self) -> str:
        from algorithms.algebraic_text import format_algebraic

        return f"Algebraic({format_algebraic(self)!r} in {self.field.describe()})"

    def __str__(self) -> str:
        from algorithms.algebraic_text import format_algebraic

        return format_algebraic(self)

    def __reduce__(self) -> tuple[object, tuple[object, ...]]:
        return (_rebuild, (_field_state(self.field), tuple(self.coordinates())))

    def __copy__(self) -> Algebraic:
        return self

    def __deepcopy__(self, memo: object) -> Algebraic:
        return self


# The exact-number hooks: algorithms.field.exact passes an Algebraic through unchanged.
Algebraic._exact_number = True  # type: ignore[attr-defined]
_KINDS = (int, Fraction, QSqrt3, Algebraic)


def _is_gmpy(x: object) -> bool:
    return type(x).__module__.startswith("gmpy2")


def _inverse(f: NumberField, p: fmpq_poly) -> fmpq_poly:
    if p.is_zero():
        raise ZeroDivisionError("division by zero in a number field")
    g, s, _ = p.xgcd(f.modulus)
    return s / g.coeffs()[0] if g.degree() == 0 else s  # g is a unit: m is irreducible


def _bound_terms(f: NumberField, p: fmpq_poly, level: int) -> tuple[fmpq, fmpq]:
    """(p(t), an upper bound of |p(theta) - p(t)|) for t the midpoint of theta's interval
    at ``level``: |theta - t| <= w and |p'| <= sum of k*|c_k|*m^(k-1) there."""
    t, w, m = f.point(level)
    v = p(t)
    if w == 0:
        return v, w
    dcoeffs = p.derivative().coeffs()
    slope = fmpq_poly([abs(c) for c in dcoeffs])(m)
    return v, w * slope


def _sign(f: NumberField, p: fmpq_poly) -> int:
    if p.degree() <= 0:
        c = p.coeffs()
        return 0 if not c else (1 if c[0] > 0 else -1)
    level = 1  # theta to within 2^-64 of the isolating interval's width: most signs need no more
    while True:
        v, err = _bound_terms(f, p, level)
        if v > err:
            return 1
        if -v > err:
            return -1
        level += 1


def enclosure(x: object, bits: int = 64) -> tuple[Fraction, Fraction]:
    """Rational bounds lo <= x <= hi with hi - lo <= 2^-bits * max(1, |x|)."""
    f, p = field_and_poly(x)
    if f is None or p.degree() <= 0:
        c = p.coeffs()
        q = _frac(c[0]) if c else Fraction(0)
        return q, q
    level = 0
    while True:
        v, err = _bound_terms(f, p, level)
        scale = max(Fraction(1), abs(_frac(v)))
        if err == 0 or _frac(err) * 2 <= scale / 2**bits:
            return _frac(v - err), _frac(v + err)
        level += 1


def _approximate(f: NumberField, p: fmpq_poly) -> float:
    level = 0
    while True:
        v, err = _bound_terms(f, p, level)
        if v != 0 and err * 2**60 <= abs(v):
            return float(_frac(v))
        level += 1


def _multiplication_matrix(f: NumberField, p: fmpq_poly) -> fmpq_mat:
    n = f.degree
    cols, cur = [], p
    for _ in range(n):
        cs = list(cur.coeffs())
        cols.append(cs + [fmpq(0)] * (n - len(cs)))
        cur = f.reduce(cur * fmpq_poly([0, 1]))
    return fmpq_mat(n, n, [cols[j][i] for i in range(n) for j in range(n)])


def _mean_trace(f: NumberField, p: fmpq_poly) -> Fraction:
    """The mean of the conjugates of p(theta) (its trace over the field's degree): the same
    in every field that holds the value, so it can be hashed."""
    traces = f.power_traces()
    total = fmpq(0)
    for c, t in zip(p.coeffs(), traces, strict=False):
        total += c * t
    return _frac(total / f.degree)


def _value_hash(x: Algebraic) -> int:
    """A hash that depends only on the value: the QSqrt3 hash for a value in Q(sqrt3), else
    that of the means of its conjugates and of their squares (field-independent invariants;
    the minimal polynomial would do too, at twenty times the cost)."""
    f = x.field
    t1 = _mean_trace(f, x.poly)
    t2 = _mean_trace(f, f.reduce(x.poly * x.poly))
    # in Q(sqrt3), x = a +- b*sqrt3 with a = t1 and 3 b^2 = t2 - a^2
    b2 = (t2 - t1 * t1) / 3
    if b2 > 0:
        rn, rd = math.isqrt(b2.numerator), math.isqrt(b2.denominator)
        if rn * rn == b2.numerator and rd * rd == b2.denominator:
            for candidate in (QSqrt3(t1, Fraction(rn, rd)), QSqrt3(t1, -Fraction(rn, rd))):
                if x == candidate:
                    return hash(candidate)
    return hash(("algebraic", t1, t2))


# -- pickling: a field travels as its definition -------------------------------------
def _field_state(f: NumberField) -> tuple[object, ...]:
    return (
        tuple(_frac(c) for c in f.modulus.coeffs()),
        f.lo,
        f.hi,
        tuple((n, tuple(_frac(c) for c in g.coeffs())) for n, g in f.generators),
    )


_REBUILT: dict[tuple[object, ...], NumberField] = {}


def _field_from_state(state: tuple[object, ...]) -> NumberField:
    hit = _REBUILT.get(state)
    if hit is None:
        from algorithms.numberfield import _intern

        modulus, lo, hi, gens = state
        hit = _intern(
            NumberField(
                fmpq_poly([_fq(c) for c in modulus]),  # type: ignore[attr-defined]
                lo,  # type: ignore[arg-type]
                hi,  # type: ignore[arg-type]
                tuple((n, fmpq_poly([_fq(c) for c in cs])) for n, cs in gens),  # type: ignore[attr-defined]
            )
        )
        _REBUILT[state] = hit
    return hit


def _rebuild(state: tuple[object, ...], coords: tuple[Fraction, ...]) -> QSqrt3 | Algebraic:
    return element(_field_from_state(state), fmpq_poly([_fq(c) for c in coords]))


# -- square roots --------------------------------------------------------------------
def _rational_sqrt_bounds(q: Fraction, bits: int) -> tuple[Fraction, Fraction]:
    scale = 1 << (bits + 2)
    a, b = q.numerator, q.denominator
    r = math.isqrt(a * b * scale * scale)
    return Fraction(r, b * scale), Fraction(r + 1, b * scale)


def _square_part(n: int) -> tuple[int, int]:
    """(k, m) with n = k^2 * m and m square-free (FLINT's factorisation of n)."""
    from flint import fmpz

    k, m = 1, 1
    for prime, e in fmpz(n).factor():
        k *= int(prime) ** (e // 2)
        m *= int(prime) ** (e % 2)
    return k, m


def _fresh_name(f: NumberField | None) -> str:
    taken = set(f.generator_names) if f is not None else set()
    k = 1
    while f"r{k}" in taken:
        k += 1
    return f"r{k}"


def sqrt(x: object) -> QSqrt3 | Algebraic:
    """The exact non-negative square root of an exact x >= 0.

    In x's own field when x is a square there (sqrt(12) is 2*sqrt(3), a QSqrt3);
    otherwise in the field extended by the root, which is named ``sqrt(n)`` for a
    positive integer n that is not a square and ``r1``, ``r2``, ... otherwise (the first
    name the field does not use). A negative x raises FieldError.

    >>> sqrt(Fraction(9, 4))
    QSqrt3('3/2')
    >>> str(sqrt(2) * sqrt(3))
    'sqrt(2)*sqrt(3)'
    """
    if isinstance(x, float):
        raise ExactnessError(f"sqrt needs an exact number, got the float {x!r}")
    f, p = field_and_poly(x)
    s = _sign(f, p) if f is not None else (0 if p.is_zero() else (1 if p.coeffs()[0] > 0 else -1))
    if s < 0:
        raise FieldError(f"sqrt of a negative number ({x})")
    if s == 0:
        return QSqrt3(0)
    if f is None:
        q = _frac(p.coeffs()[0])
        rn, rd = math.isqrt(q.numerator), math.isqrt(q.denominator)
        if rn * rn == q.numerator and rd * rd == q.denominator:
            return QSqrt3(Fraction(rn, rd))
        if q.denominator != 1:  # sqrt(n/d) = sqrt(n*d)/d
            return sqrt(q.numerator * q.denominator) / q.denominator  # type: ignore[no-any-return]
        k, m = _square_part(q.numerator)
        if m == 3:
            return QSqrt3(0, k)
        lo, hi = _rational_sqrt_bounds(Fraction(m), 8)
        g = generator_field(f"sqrt({m})", fmpq_poly([-m, 0, 1]), (lo, hi))
        return element(g, fmpq_poly([0, k]))
    chi = _multiplication_matrix(f, p).charpoly()
    # sqrt(x) is a root of chi(y^2)
    doubled_coeffs: list[fmpq] = []
    for c in chi.coeffs():
        doubled_coeffs += [c, fmpq(0)]
    doubled = fmpq_poly(doubled_coeffs[:-1])
    _, factors = doubled.factor()
    polys = [g / g.leading_coefficient() for g, _ in factors]
    bits = 16
    while True:
        lo_x, hi_x = enclosure(x, bits)
        if lo_x > 0:
            lo = _rational_sqrt_bounds(lo_x, bits)[0]
            hi = _rational_sqrt_bounds(hi_x, bits)[1]
            live = [g for g in polys if count_roots(g, lo, hi) > 0]
            if len(live) == 1 and count_roots(live[0], lo, hi) == 1:
                break
        bits *= 2
    root = live[0]
    if root.degree() == 1:
        return QSqrt3(-_frac(root.coeffs()[0]))
    name = _fresh_name(f)
    gen = generator_field(name, root, (lo, hi))
    if root.degree() == 2 * f.degree and chi.gcd(chi.derivative()).degree() == 0:
        # x generates F (its characteristic polynomial is squarefree) and F(r) has degree
        # 2 deg F = deg Q(r): F(r) is Q(r), and theta = P(x) = P(r^2) there.
        return element(_root_field(f, p, gen, name), fmpq_poly([0, 1]))
    big, _, eg = compositum(f, gen)
    if big.degree == f.degree:  # the root is in F: no new generator name for it
        return element(f, eg(fmpq_poly([0, 1])))
    return element(big, eg(fmpq_poly([0, 1])))


def _root_field(f: NumberField, p: fmpq_poly, gen: NumberField, name: str) -> NumberField:
    """Q(r) for r^2 = p(theta), presented with F's generators first, when it holds F."""
    from algorithms.numberfield import Embedding, _intern

    n = f.degree
    powers, cur = [], fmpq_poly([1])
    for _ in range(n):  # coordinates of x^i, i < n, as columns
        cs = list(cur.coeffs())
        powers.append(cs + [fmpq(0)] * (n - len(cs)))
        cur = f.reduce(cur * p)
    mat = fmpq_mat(n, n, [powers[j][i] for i in range(n) for j in range(n)])
    sol = mat.solve(fmpq_mat(n, 1, [fmpq(0), fmpq(1)] + [fmpq(0)] * (n - 2)))
    square = fmpq_poly([0, 0, 1])  # r^2 in Q(r)
    image = fmpq_poly([0])
    for i in range(n - 1, -1, -1):  # theta = sum sol_i x^i, x = r^2
        image = gen.reduce(image * square) + sol[i, 0]
    into = Embedding(f, gen, image)
    gens = tuple((g_name, into(g)) for g_name, g in f.generators) + ((name, fmpq_poly([0, 1])),)
    return _intern(NumberField(gen.modulus, gen.lo, gen.hi, gens, f.origins + gen.origins))
