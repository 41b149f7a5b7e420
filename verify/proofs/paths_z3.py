"""The symbolic paths of a robogram as z3 terms, and z3 as the executor's feasibility oracle.

Coefficients are in Q(sqrt3): sqrt3 is a z3 real ``sqrt3`` with the facts ``sqrt3^2 = 3``
and ``sqrt3 > 0`` (:func:`sqrt3_facts`), which every query that uses it includes.
"""

from __future__ import annotations

import math
from collections.abc import Sequence
from fractions import Fraction
from typing import Any

from algorithms.field import QSqrt3, exact
from verify.proofs.symbolic import Condition, Feasible, Poly

__all__ = ["condition_z3", "exact_value", "sqrt3_facts", "to_z3", "z3_feasible"]


def sqrt3_facts(z3: Any) -> tuple[Any, list[Any]]:
    """The z3 real standing for sqrt3, and what is true of it."""
    r3 = z3.Real("sqrt3")
    return r3, [r3 * r3 == 3, r3 > 0]


def _coefficient(c: Fraction | QSqrt3, r3: Any) -> Any:
    import z3

    if isinstance(c, QSqrt3):
        a, b = c.a, c.b
        return z3.Q(a.numerator, a.denominator) + z3.Q(b.numerator, b.denominator) * r3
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
        solver.add(*facts, *(condition_z3(c, values, r3) for c in conditions))
        return bool(solver.check() != z3.unsat)

    return feasible


def exact_value(v: Any) -> QSqrt3 | None:
    """A z3 model value as an exact number: rational, or a quadratic irrational in Q(sqrt3)."""
    import z3

    if z3.is_rational_value(v):
        return exact(Fraction(v.numerator_as_long(), v.denominator_as_long()))
    if not z3.is_algebraic_value(v):
        return None
    coeffs = [Fraction(int(str(c))) for c in v.poly()]  # integers, constant term first
    if len(coeffs) != 3:
        return None
    c0, c1, c2 = coeffs  # c2 x^2 + c1 x + c0 = 0
    q = _rational_sqrt((c1 * c1 - 4 * c2 * c0) / 3)  # the discriminant is 3 q^2 in Q(sqrt3)
    if q is None:
        return None
    approx = exact(v.approx(30).as_fraction())
    for sign in (1, -1):
        x = QSqrt3(Fraction(-c1, 2 * c2), Fraction(sign, 2 * c2) * q)
        if abs(x - approx) < exact(Fraction(1, 10**6)):  # type: ignore[operator]
            return x
    return None


def _rational_sqrt(q: Fraction) -> Fraction | None:
    if q < 0:
        return None
    n, d = q.numerator, q.denominator
    rn, rd = math.isqrt(n), math.isqrt(d)
    return Fraction(rn, rd) if rn * rn == n and rd * rd == d else None
