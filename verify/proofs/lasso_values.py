"""A solver's model values as exact kernel numbers, decided without floats.

z3 reports an irrational real as (a polynomial with integer coefficients, the index of
the root meant among that polynomial's real roots in increasing order, 1-based); cvc5 as
(a defining polynomial, an interval holding the root). Either way the value is found here
by exact means only: FLINT factors the polynomial over Q, Sturm counts at rational points
(:func:`algorithms.numberfield.count_roots`) isolate every real root by bisection, the
irreducible factor that vanishes at the root meant is picked by a Sturm count on its
interval, and the root becomes the generator of a field
(:func:`algorithms.numberfield.generator_field`). A degree-one factor gives a rational.

Many values of one model live in one small field (the coordinates of a lasso are
polynomials in its scale and sqrt3, say) but come from the solver each with its own
polynomial. :func:`common_presentation` writes them all in one field presented by few
generators: sqrt(3) when the field holds it, then the first given value (the lasso's
scale) or, failing that, a primitive element; so the numbers print as polynomials in
``s`` and ``sqrt(3)`` and a trace file declares one generator.

>>> real_root([-2, 0, 1], 2)  # the larger root of x^2 - 2
Algebraic('r1' in Q(r1))
>>> real_root([-1, 0, 4], 1)  # the smaller root of 4x^2 - 1, rational
QSqrt3('-1/2')
"""

from __future__ import annotations

import math
from collections.abc import Sequence
from fractions import Fraction

from flint import fmpq, fmpq_poly

from algorithms.algebraic import Algebraic, element
from algorithms.errors import FieldError
from algorithms.field import QSqrt3, exact
from algorithms.numberfield import NumberField, compositum, count_roots, field_of, generator_field

__all__ = ["common_presentation", "nice_interval", "real_root", "root_in_interval"]


def _fq(q: Fraction) -> fmpq:
    return fmpq(q.numerator, q.denominator)


def _poly(coeffs: Sequence[int | Fraction]) -> fmpq_poly:
    """The polynomial with these coefficients, constant term first."""
    return fmpq_poly([_fq(Fraction(c)) for c in coeffs])


def _count_half_open(p: fmpq_poly, lo: Fraction, hi: Fraction) -> int:
    """Distinct real roots of the squarefree p in (lo, hi]."""
    return count_roots(p, lo, hi) - (1 if p(_fq(lo)) == 0 else 0)


def _bound(p: fmpq_poly) -> Fraction:
    """Every real root of p lies in (-B, B) (Cauchy's bound plus one)."""
    cs = [Fraction(int(c.p), int(c.q)) for c in p.coeffs()]
    return 2 + max(abs(c) for c in cs[:-1]) / abs(cs[-1])


def _isolate_all(p: fmpq_poly) -> list[tuple[Fraction, Fraction]]:
    """Half-open intervals (lo, hi], in increasing order, each holding exactly one of the
    real roots of the squarefree polynomial p (Sturm counts and bisection at rationals)."""
    b = _bound(p)
    out: list[tuple[Fraction, Fraction]] = []
    todo = [(-b, b)]
    while todo:
        lo, hi = todo.pop()
        n = _count_half_open(p, lo, hi)
        if n == 1:
            out.append((lo, hi))
        elif n > 1:
            mid = (lo + hi) / 2
            todo += [(mid, hi), (lo, mid)]  # the lower half is popped first
    return sorted(out)


def _squarefree_factors(p: fmpq_poly) -> list[fmpq_poly]:
    """The distinct monic irreducible factors of p over Q."""
    _, factors = p.factor()
    return [f / f.leading_coefficient() for f, _ in factors if f.degree() >= 1]


def _root_of(factors: list[fmpq_poly], lo: Fraction, hi: Fraction, name: str) -> QSqrt3 | Algebraic:
    """The one root in (lo, hi] of the product of ``factors`` (distinct irreducibles), exactly."""
    live = [f for f in factors if _count_half_open(f, lo, hi) == 1]
    if len(live) != 1:
        raise FieldError(f"internal: {len(live)} factors have a root in ({lo}, {hi}]")  # pragma: no cover
    f = live[0]
    if f.degree() == 1:
        c0, c1 = f.coeffs()
        return exact(Fraction(int((-c0 / c1).p), int((-c0 / c1).q)))
    # an irreducible f of degree >= 2 has no rational root: the closed interval holds it once
    return element(generator_field(name, f, (lo, hi)), fmpq_poly([0, 1]))


def real_root(coeffs: Sequence[int | Fraction], index: int, name: str = "r1") -> QSqrt3 | Algebraic:
    """The ``index``-th (1-based, increasing) real root of the polynomial with these
    coefficients (constant term first), as z3 names an algebraic number."""
    p = _poly(coeffs)
    if p.degree() < 1:
        raise FieldError(f"a constant polynomial {list(coeffs)} has no roots")
    factors = _squarefree_factors(p)
    squarefree = fmpq_poly([1])
    for f in factors:
        squarefree *= f
    roots = _isolate_all(squarefree)
    if not 1 <= index <= len(roots):
        raise FieldError(f"the polynomial {list(coeffs)} has {len(roots)} real roots, not a root number {index}")
    lo, hi = roots[index - 1]
    return _root_of(factors, lo, hi, name)


def root_in_interval(
    coeffs: Sequence[int | Fraction], lo: Fraction, hi: Fraction, name: str = "r1"
) -> QSqrt3 | Algebraic:
    """The one real root in [lo, hi] of the polynomial with these coefficients, as cvc5
    names an algebraic number (its interval may be open or closed: the root is inside)."""
    p = _poly(coeffs)
    factors = _squarefree_factors(p)
    squarefree = fmpq_poly([1])
    for f in factors:
        squarefree *= f
    roots = [(a, b) for a, b in _isolate_all(squarefree) if b >= lo and a < hi]
    inside = [r for r in roots if count_roots(squarefree, max(r[0], lo), min(r[1], hi)) >= 1]
    if len(inside) != 1:
        raise FieldError(f"the interval [{lo}, {hi}] holds {len(inside)} real roots of {list(coeffs)}, not one")
    a, b = inside[0]
    return _root_of(factors, a, b, name)


def _field(x: object) -> NumberField | None:
    return x.field if type(x) is Algebraic else None


def _embed(target: NumberField, source: NumberField, x: QSqrt3 | Algebraic) -> QSqrt3 | Algebraic | None:
    poly = fmpq_poly([_fq(x.a), _fq(x.b)]) if type(x) is QSqrt3 else x.poly  # type: ignore[union-attr]
    try:
        merged, _, into = compositum(target, source)
    except FieldError:
        return None
    if merged.modulus != target.modulus or merged.key != target.key:
        return None  # target does not hold the value
    return element(target, into(poly))


def _sqrt3_field() -> NumberField:
    return generator_field("sqrt(3)", fmpq_poly([-3, 0, 1]), (Fraction(1), Fraction(2)))


def _in_q_sqrt3(v: QSqrt3 | Algebraic) -> QSqrt3 | Algebraic:
    """v as a QSqrt3 when it lies in Q(sqrt3) (z3 may name -sqrt3 as a root of x^2 - 3 of
    its own, a field the kernel keeps apart from Q(sqrt3) by its embedding)."""
    if type(v) is not Algebraic or v.field.degree != 2:
        return v
    inside = _embed(_sqrt3_field(), v.field, v)
    return inside if type(inside) is QSqrt3 else v


def common_presentation(values: Sequence[QSqrt3 | Algebraic], first_name: str = "s") -> list[QSqrt3 | Algebraic]:
    """The same values, every irrational one outside Q(sqrt3) an element of one field
    presented by sqrt(3) (when the field holds it) and one value named ``first_name``
    (``values[0]`` if it serves, else the value of least degree that does: with sqrt(3),
    it must generate the field), else by a primitive element ``t``. Values in Q(sqrt3)
    become QSqrt3. Equal as numbers to what was given."""
    values = [_in_q_sqrt3(v) for v in values]
    whole: NumberField | None = None
    for v in values:
        f = _field(v)
        if f is not None:
            whole = f if whole is None else compositum(whole, f)[0]
    if whole is None:
        return list(values)
    has_sqrt3 = whole.degree % 2 == 0 and _embed(whole, _sqrt3_field(), QSqrt3(0, 1)) is not None
    candidates: list[NumberField] = []
    irrational = [v for v in values if type(v) is Algebraic]
    ranked = [values[0]] if type(values[0]) is Algebraic else []
    ranked += sorted(irrational, key=lambda v: v.minimal_polynomial().degree())  # type: ignore[union-attr]
    for head in ranked:
        assert type(head) is Algebraic
        mono = head.minimal_polynomial()
        gens = [(first_name, mono, nice_interval(head, mono))]
        if has_sqrt3:
            gens = [("sqrt(3)", fmpq_poly([-3, 0, 1]), (Fraction(1), Fraction(2))), *gens]
        try:
            candidate = field_of(gens)
        except FieldError:
            continue
        if candidate.degree == whole.degree:
            candidates.append(candidate)
            break
    candidates.append(generator_field("t", whole.modulus, nice_interval(None, whole.modulus, (whole.lo, whole.hi))))
    for target in candidates:
        out = [v if type(v) is QSqrt3 else _embed(target, v.field, v) for v in values]  # type: ignore[union-attr]
        if all(o is not None and o == v for o, v in zip(out, values, strict=True)):
            return out  # type: ignore[return-value]
    return list(values)  # pragma: no cover - the primitive element always presents the field


def nice_interval(
    x: Algebraic | None, mono: fmpq_poly, bounds: tuple[Fraction, Fraction] | None = None
) -> tuple[Fraction, Fraction]:
    """A short-to-write interval holding x (or the one root of ``mono`` in ``bounds``) and
    no other real root of ``mono``, irreducible of degree >= 2: [a/10^d, (a+1)/10^d] for
    the least d that isolates it."""
    lo, hi = bounds if bounds is not None else _isolating(x, mono)  # type: ignore[arg-type]
    d = 0
    while True:
        unit = Fraction(1, 10**d)
        while hi - lo >= unit:  # bisect, keeping the root (never at a rational point)
            mid = (lo + hi) / 2
            lo, hi = (lo, mid) if count_roots(mono, lo, mid) == 1 else (mid, hi)
        a = math.floor(lo / unit)
        if a == math.floor(hi / unit) and count_roots(mono, a * unit, (a + 1) * unit) == 1:
            return a * unit, (a + 1) * unit
        d += 1


def _isolating(x: Algebraic, mono: fmpq_poly) -> tuple[Fraction, Fraction]:
    """An interval holding x and no other real root of its minimal polynomial."""
    from algorithms.algebraic import enclosure

    bits = 64
    while True:
        lo, hi = enclosure(x, bits)
        if count_roots(mono, lo, hi) == 1:
            return lo, hi
        bits *= 2
