"""The symbolic paths of a robogram as z3 terms, and z3 as the executor's feasibility oracle.

Coefficients are in Q(sqrt3): sqrt3 is a z3 real ``sqrt3`` with the facts ``sqrt3^2 = 3``
and ``sqrt3 > 0`` (:func:`sqrt3_facts`), which every query that uses it includes.

A coefficient of another real number field Q(theta) (an
:class:`~algorithms.algebraic.Algebraic` constant of the robogram, such as sqrt(2)) is
p(theta) for the field's theta, a z3 real ``theta1``, ``theta2``, ... (one per field) with
the facts m(theta) = 0 and lo <= theta <= hi for its minimal polynomial m and an interval
holding exactly one real root of m (:func:`constant_facts`): facts that name theta
exactly, so a query means what it says about the constant. Every query whose polynomials
have such coefficients includes them.
"""

from __future__ import annotations

import math
from collections.abc import Iterable, Iterator, Sequence
from fractions import Fraction
from typing import Any

from algorithms.algebraic import Algebraic, sqrt
from algorithms.errors import FieldError
from algorithms.field import QSqrt3, exact
from algorithms.numberfield import NumberField, count_roots, generator_field
from verify.proofs.symbolic import Condition, Feasible, Path, Poly

__all__ = [
    "algebraic_value",
    "condition_z3",
    "constant_facts",
    "exact_value",
    "path_polys",
    "sqrt3_facts",
    "to_z3",
    "z3_feasible",
]


def sqrt3_facts(z3: Any) -> tuple[Any, list[Any]]:
    """The z3 real standing for sqrt3, and what is true of it."""
    r3 = z3.Real("sqrt3")
    return r3, [r3 * r3 == 3, r3 > 0]


#: The z3 name of each field's theta (by the field's key), in order of first use.
_THETAS: dict[object, str] = {}


def _theta(z3: Any, f: NumberField) -> Any:
    return z3.Real(_THETAS.setdefault(f.key, f"theta{len(_THETAS) + 1}"))


def _isolating(f: NumberField) -> tuple[Fraction, Fraction]:
    """An interval holding theta and no other real root of the field's modulus."""
    for level in range(8):
        lo, hi = (f.lo, f.hi) if level == 0 else f.interval(level - 1)
        if count_roots(f.modulus, lo, hi) == 1:
            return lo, hi
    raise FieldError(f"no isolating interval found for the generator of {f.describe()}")  # pragma: no cover


def _q(z3: Any, c: Any) -> Any:
    q = Fraction(int(c.p), int(c.q)) if hasattr(c, "p") else Fraction(c)
    return z3.Q(q.numerator, q.denominator)


def field_facts(z3: Any, f: NumberField) -> list[Any]:
    """What names the field's theta among the reals: m(theta) = 0, lo <= theta <= hi."""
    theta = _theta(z3, f)
    lo, hi = _isolating(f)
    m: Any = 0
    for c in reversed(f.modulus.coeffs()):  # Horner
        m = m * theta + _q(z3, c)
    return [m == 0, theta >= _q(z3, lo), theta <= _q(z3, hi)]


def constant_facts(z3: Any, polys: Iterable[Poly]) -> list[Any]:
    """The facts of the theta of every field, other than Q and Q(sqrt3), of a coefficient
    of ``polys`` (none when every coefficient lies in Q(sqrt3))."""
    fields: dict[object, NumberField] = {}
    for poly in polys:
        for c in poly.terms.values():
            if type(c) is Algebraic:
                fields.setdefault(c.field.key, c.field)
    return [fact for f in fields.values() for fact in field_facts(z3, f)]


def path_polys(paths: Iterable[Path]) -> Iterator[Poly]:
    """Every polynomial of the paths: their conditions' and their destinations' coordinates."""
    for path in paths:
        for c in path.conditions:
            yield c.poly
        for d in path.destinations:
            yield d.x  # type: ignore[misc]
            yield d.y  # type: ignore[misc]


def _coefficient(c: Fraction | QSqrt3 | Algebraic, r3: Any) -> Any:
    import z3

    if isinstance(c, QSqrt3):
        a, b = c.a, c.b
        return z3.Q(a.numerator, a.denominator) + z3.Q(b.numerator, b.denominator) * r3
    if isinstance(c, Algebraic):  # p(theta), constant term first
        theta = _theta(z3, c.field)
        total: Any = 0
        for k in reversed(c.coordinates()):
            total = total * theta + z3.Q(k.numerator, k.denominator)
        return total
    return z3.Q(c.numerator, c.denominator)


def to_z3(poly: Poly, values: Sequence[Any], r3: Any) -> Any:
    """``poly`` with its variables replaced by the z3 terms ``values``."""
    total: Any = 0
    for mono, c in poly.terms.items():
        term: Any = _coefficient(c, r3)
        for v, e in zip(values, mono, strict=True):
            for _ in range(e):
                term = term * v
        total = total + term
    return total


def condition_z3(cond: Condition, values: Sequence[Any], r3: Any) -> Any:
    """The z3 formula of one branch condition."""
    e = to_z3(cond.poly, values, r3)
    if cond.relation == "==":
        return e == 0 if cond.holds else e != 0
    if cond.relation == "<":
        return e < 0 if cond.holds else e >= 0
    return e <= 0 if cond.holds else e > 0


def z3_feasible(nvars: int, rlimit: int = 2_000_000) -> Feasible:
    """An oracle for :func:`verify.proofs.symbolic.robogram_paths`: False only when z3
    decides the conditions unsat (unknown counts as feasible, so no path is lost)."""
    import z3

    values = [z3.Real(f"v{j}") for j in range(nvars)]
    r3, facts = sqrt3_facts(z3)

    def feasible(conditions: Sequence[Condition]) -> bool:
        solver = z3.SolverFor("QF_NRA")
        solver.set("rlimit", rlimit)
        solver.add(*facts, *constant_facts(z3, (c.poly for c in conditions)))
        solver.add(*(condition_z3(c, values, r3) for c in conditions))
        return bool(solver.check() != z3.unsat)

    return feasible


def exact_value(v: Any) -> QSqrt3 | None:
    """A z3 model value as an exact number: rational, or a quadratic irrational in Q(sqrt3)."""
    x = algebraic_value(v)
    return x if type(x) is QSqrt3 else None


def algebraic_value(v: Any) -> QSqrt3 | Algebraic | None:
    """A z3 model value as an exact number: rational, a quadratic irrational (in Q(sqrt3)
    or Q(sqrt(n))), or the one root of z3's polynomial in an interval that holds no other
    (an Algebraic value); None when none of these applies. Whoever uses the value replays
    the execution it builds, so a value is never trusted, only tried."""
    import z3

    if z3.is_rational_value(v):
        return exact(Fraction(v.numerator_as_long(), v.denominator_as_long()))
    if not z3.is_algebraic_value(v):
        return None
    coeffs = [Fraction(int(str(c))) for c in v.poly()]  # integers, constant term first
    near = v.approx(30).as_fraction()
    approx = exact(near)
    if len(coeffs) == 3:
        c0, c1, c2 = coeffs  # c2 x^2 + c1 x + c0 = 0
        q = _rational_sqrt((c1 * c1 - 4 * c2 * c0) / 3)  # the discriminant is 3 q^2 in Q(sqrt3)
        if q is not None:
            for sign in (1, -1):
                x = QSqrt3(Fraction(-c1, 2 * c2), Fraction(sign, 2 * c2) * q)
                if abs(x - approx) < exact(Fraction(1, 10**6)):  # type: ignore[operator]
                    return x
            return None
        root = sqrt(c1 * c1 - 4 * c2 * c0)
        for y in ((-c1 + root) / (2 * c2), (-c1 - root) / (2 * c2)):
            if abs(y - approx) < Fraction(1, 10**6):  # type: ignore[operator]
                return y
        return None
    return _root_near(coeffs, near)


def _root_near(coeffs: list[Fraction], approx: Fraction) -> Algebraic | None:
    """The root of the polynomial within 10^-25 of ``approx`` (z3 gives 30 digits), as an
    element of a field generated by it, if that interval holds exactly one root of one
    irreducible factor; None otherwise."""
    from flint import fmpq, fmpq_poly

    from algorithms.algebraic import element

    poly = fmpq_poly([fmpq(c.numerator, c.denominator) for c in coeffs])
    lo, hi = approx - Fraction(1, 10**25), approx + Fraction(1, 10**25)
    _, factors = poly.factor()
    live = [g / g.leading_coefficient() for g, _ in factors if count_roots(g / g.leading_coefficient(), lo, hi)]
    if len(live) != 1 or count_roots(live[0], lo, hi) != 1 or live[0].degree() < 2:
        return None
    try:
        f = generator_field("r1", live[0], (lo, hi))
    except FieldError:
        return None
    value = element(f, fmpq_poly([0, 1]))
    return value if type(value) is Algebraic else None


def _rational_sqrt(q: Fraction) -> Fraction | None:
    if q < 0:
        return None
    n, d = q.numerator, q.denominator
    rn, rd = math.isqrt(n), math.isqrt(d)
    return Fraction(rn, rd) if rn * rn == n and rd * rd == d else None
