"""Exact arithmetic beyond Q(sqrt3): field operations and one FSYNC round of Algorithm 2.

Three number types, measured in the same run and compared by ratios:

- Q(sqrt3), the project's fast path (``algorithms.field.QSqrt3``, integer triples, the
  compiled kernel where it was built);
- the degree-6 field Q(sqrt3, cbrt2) of the general kernel (``algorithms.algebraic``:
  polynomials in a primitive element over FLINT, signs by exact interval refinement),
  with the generator declared as ``declare([("c", "x^3 - 2", ("1", "2"))])``;
- sympy for the same degree-6 values: ``QQ.algebraic_field(sqrt(3), cbrt(2))`` elements
  for + - * /, and, for the order, sympy expressions in sqrt(3) and 2**(1/3).
  AlgebraicField's own < is not an order of the reals (the run shows it on
  sqrt(3) < 1; sympy issues 14210, 26787), so a < b is decided as
  ``(expr_b - expr_a).is_positive``: sympy's numerical evaluation (evalf), NOT a
  certified decision. Equality of expressions is exact (expand to the normal form, a rational
  combination of 2**(i/3) * 3**(j/2)).

Part 1, field operations: ns per operation of a mix ``a*b + c - a``, of ``a/b`` and of
``a < b`` over 64 values; the degree-6 values have all six coordinates (in the basis
c^i * sqrt3^j) non-zero small rationals.

Part 2, one FSYNC round of Algorithm 2 (``algorithms.golines.destinations``, the
pseudocode variant unless ``--variant``): every robot of a configuration of N = 4, 5 or 6
robots computes its destinations for every legal (N, N-2) view
(``verify.model.views.legal_views``). The workload mixes random rational configurations
with degenerate ones: robots on one horizontal line, several on the top line, points on
a robot's 60-degree Go-lines and where they meet the top line, lattice points
(equilateral triangles), symmetric corners (Nearest ties), co-located robots; each in a
random frame keeping the y axis. The same configurations are mapped into the degree-6
field by x -> s*x + t, y -> s*y + u (s = 1 + c/5 + c*sqrt3/7 > 0, t = c^2 + sqrt3/2,
u = c*sqrt3), a similarity that keeps the y direction and so every branch the algorithm
takes: the run checks that every degree-6 destination is the mapped Q(sqrt3) one, and
that sympy (on the first ``--sympy-configs`` mapped configurations) finds the same, and
aborts if not.

The run times nothing it asserts; every ratio is of two timings of the same run. "us / op"
divides a round's time by its count of field operations (an untimed pass with a counting
wrapper); for the degree-6 field it includes hashing points (``set`` in Nearest), which
is not counted as an operation.

Run: ``python benchmarks/bench_numbers.py [--configs N] [--sympy-configs M] [--seed S]
[--variant V] [--op-scale F]`` (defaults: 210 configurations, about 3,700 views; sympy on 7).
"""

from __future__ import annotations

import argparse
import random
import sys
import time
from collections.abc import Callable, Sequence
from fractions import Fraction
from pathlib import Path
from typing import Any

sys.path.insert(0, str(Path(__file__).resolve().parent.parent))

import sympy  # noqa: E402
from flint import fmpq, fmpq_mat  # noqa: E402

from algorithms.algebraic import Algebraic  # noqa: E402
from algorithms.algebraic_text import declare  # noqa: E402
from algorithms.field import KERNEL, SQRT3, QSqrt3, exact  # noqa: E402
from algorithms.geometry import Point  # noqa: E402
from algorithms.golines import VARIANTS, destinations  # noqa: E402
from algorithms.numbers import EXACT, Numbers  # noqa: E402
from verify.model.model import Model  # noqa: E402
from verify.model.views import legal_views  # noqa: E402

# -- the degree-6 field Q(sqrt3, cbrt2) ------------------------------------------------
C = declare([("c", "x^3 - 2", ("1", "2"))])["c"]
BASIS = (1, C, C * C, SQRT3, C * SQRT3, C * C * SQRT3)  # c^i * sqrt3^j
S = 1 + C / 5 + C * SQRT3 / 7  # the similarity's scale: degree 6, positive
T, U = C * C + SQRT3 / 2, C * SQRT3  # its translation (both of degree 6)

_SYM_S3, _SYM_C = sympy.sqrt(3), sympy.cbrt(2)
SYM_GENERATORS = {"c": _SYM_C, "sqrt(3)": _SYM_S3}


def _rational(q: Fraction | fmpq) -> sympy.Rational:
    if isinstance(q, Fraction):
        return sympy.Rational(q.numerator, q.denominator)
    return sympy.Rational(int(q.p), int(q.q))


def to_sym(x: object) -> sympy.Expr:
    """The sympy expression of an exact value (QSqrt3, Algebraic, int or Fraction)."""
    if type(x) is QSqrt3:
        return _rational(x.a) + _rational(x.b) * _SYM_S3
    if type(x) is Algebraic:
        f = x.field
        monomials, to_mono = f.monomial_basis()
        cs = [fmpq(q.numerator, q.denominator) for q in x.coordinates()]
        coords = to_mono * fmpq_mat(f.degree, 1, cs)
        gens = [SYM_GENERATORS[name] for name in f.generator_names]
        total = sympy.Integer(0)
        for k, mono in enumerate(monomials):
            term = _rational(coords[k, 0])
            for g, e in zip(gens, mono, strict=True):
                term *= g**e
            total += term
        return total
    return _rational(Fraction(x))  # type: ignore[arg-type]


def is_zero_expr(e: sympy.Expr) -> bool:
    return sympy.expand(e) == 0


# -- the sympy baseline for Algorithm 2 -----------------------------------------------
class SymNum:
    """A sympy expression in sqrt(3), 2**(1/3): exact ==, and < by sympy's is_positive.

    Equality expands the difference to its normal form (a rational combination of
    2**(i/3) * 3**(j/2), zero exactly when the value is: Algorithm 2 divides only by
    integers); the sign of a non-zero difference is ``is_positive``, which sympy decides
    by numerical evaluation: not a certified decision.
    """

    __slots__ = ("e",)

    def __init__(self, e: sympy.Expr) -> None:
        self.e = e

    @staticmethod
    def _v(o: object) -> sympy.Expr:
        if isinstance(o, SymNum):
            return o.e
        return o if isinstance(o, sympy.Basic) else to_sym(o)

    def __add__(self, o: object) -> SymNum:
        return SymNum(self.e + self._v(o))

    __radd__ = __add__

    def __sub__(self, o: object) -> SymNum:
        return SymNum(self.e - self._v(o))

    def __rsub__(self, o: object) -> SymNum:
        return SymNum(self._v(o) - self.e)

    def __mul__(self, o: object) -> SymNum:
        return SymNum(self.e * self._v(o))

    __rmul__ = __mul__

    def __truediv__(self, o: object) -> SymNum:
        if isinstance(o, SymNum):
            raise NotImplementedError("only division by rationals is needed (Algorithm 2 divides by integers)")
        return SymNum(self.e / self._v(o))

    def __neg__(self) -> SymNum:
        return SymNum(-self.e)

    def _sign(self, o: object) -> int:
        d = sympy.expand(self.e - self._v(o))
        if d == 0:
            return 0
        positive = d.is_positive
        if positive is None:
            raise ArithmeticError(f"sympy cannot decide the sign of {d}")
        return 1 if positive else -1

    def __eq__(self, o: object) -> bool:  # type: ignore[override]
        return is_zero_expr(self.e - self._v(o))

    def __hash__(self) -> int:
        return hash(sympy.expand(self.e))

    def __lt__(self, o: object) -> bool:
        return self._sign(o) < 0

    def __le__(self, o: object) -> bool:
        return self._sign(o) <= 0

    def __gt__(self, o: object) -> bool:
        return self._sign(o) > 0

    def __ge__(self, o: object) -> bool:
        return self._sign(o) >= 0


SYMPY = Numbers("sympy", SymNum(_SYM_S3), SymNum(_SYM_S3 / 3))


# -- part 1: field operations ---------------------------------------------------------
def small(rng: random.Random) -> Fraction:
    """A non-zero small rational."""
    while True:
        q = Fraction(rng.randint(-9, 9), rng.randint(1, 6))
        if q:
            return q


def op_ns(
    xs: Sequence[object],
    op: Callable[[object, object, object], object],
    n: int,
    repeat: int = 3,
    distinct: bool = False,
) -> float:
    """Best-of-``repeat`` ns per call of ``op`` on n triples of the 64 values.

    ``distinct``: every call gets a pair (a, b) no other call of the loop gets, and
    sympy's cache is cleared before each loop, so that no result comes from sympy's
    cache of expressions and their assumptions (is_positive is cached per expression).
    """
    if distinct:
        pairs = [(i, j) for i in range(64) for j in range(64) if i != j]
        random.Random(n).shuffle(pairs)
        triples = [(i, j, 0) for i, j in pairs[:n]]
    else:
        triples = [(k & 63, (k + 7) & 63, (k + 13) & 63) for k in range(n)]
    best = float("inf")
    for _ in range(repeat):
        if distinct:
            sympy.core.cache.clear_cache()
        t0 = time.perf_counter()
        for i, j, k in triples:
            op(xs[i], xs[j], xs[k])
        best = min(best, time.perf_counter() - t0)
    return best / len(triples) * 1e9


def _mix(a, b, c):  # type: ignore[no-untyped-def]
    return a * b + c - a


def _div(a, b, c):  # type: ignore[no-untyped-def]
    return a / b


def _lt(a, b, c):  # type: ignore[no-untyped-def]
    return a < b


def _expr_lt(a, b, c):  # type: ignore[no-untyped-def]
    return (b - a).is_positive


def field_ops(seed: int, scale: float) -> list[tuple[str, float, float, float]]:
    """(label, ns per op of the mix, of a/b, of a < b) for each number type."""
    rng = random.Random(seed)
    qs = [QSqrt3(small(rng), small(rng)) for _ in range(64)]
    coords = [[small(rng) for _ in range(6)] for _ in range(64)]
    alg = [sum((q * b for q, b in zip(cs, BASIS, strict=True)), QSqrt3(0)) for cs in coords]
    assert all(type(a) is Algebraic and a.field.degree == 6 for a in alg)

    field = sympy.QQ.algebraic_field(_SYM_S3, _SYM_C)
    gens = {g: field.from_sympy(g) for g in (_SYM_S3, _SYM_C)}  # from_sympy is slow: only the generators
    c_, s_ = gens[_SYM_C], gens[_SYM_S3]
    anp_basis = [field.one, c_, c_ * c_, s_, c_ * s_, c_ * c_ * s_]
    anps = []
    for cs in coords:
        total = field.zero
        for q, b in zip(cs, anp_basis, strict=True):
            total += field.convert(_rational(q)) * b
        anps.append(total)
    exprs = [field.to_sympy(a) for a in anps]

    # the three representations hold the same values, and their results agree
    for k in range(64):
        assert is_zero_expr(exprs[k] - to_sym(alg[k])), "sympy and the kernel hold different values"
        a, b, c = (k, (k + 7) & 63, (k + 13) & 63)
        assert is_zero_expr(field.to_sympy(_mix(anps[a], anps[b], anps[c])) - to_sym(_mix(alg[a], alg[b], alg[c])))
        assert is_zero_expr(field.to_sympy(anps[a] / anps[b]) - to_sym(alg[a] / alg[b]))
        assert bool(_expr_lt(exprs[a], exprs[b], None)) == (alg[a] < alg[b]), "sympy's sign disagrees"

    def n(base: int) -> int:
        return max(8, int(base * scale))

    rows = [(f"Q(sqrt3), QSqrt3 ({KERNEL} kernel)", qs, qs, _lt, 20000)]
    rows.append(("Q(sqrt3, cbrt2), Algebraic", alg, alg, _lt, 2000))
    out = []
    for label, xs, cmp_xs, lt, base in rows:
        out.append((label, op_ns(xs, _mix, n(base)) / 3, op_ns(xs, _div, n(base)), op_ns(cmp_xs, lt, n(base))))
    out.append(
        (
            "sympy AlgebraicField (< on exprs)",
            op_ns(anps, _mix, n(1000)) / 3,
            op_ns(anps, _div, n(1000)),
            op_ns(exprs, _expr_lt, n(150), distinct=True),
        )
    )
    return out


# -- part 2: the workload -------------------------------------------------------------
def lattice(i: int, j: int) -> Point:
    return Point(exact(i) + exact(j) / 2, SQRT3 * j / 2)


SHAPES = ("random", "lattice", "one-line", "top-line", "go-lines", "symmetric", "co-located")


def configuration(shape: str, n: int, rng: random.Random) -> tuple[Point, ...]:
    """n robots of the given shape, in a random frame keeping the y axis."""

    def rat() -> QSqrt3:
        return exact(Fraction(rng.randint(-40, 40), rng.randint(1, 8)))

    def below(y: int) -> Point:
        return Point(rat(), exact(y) - exact(Fraction(rng.randint(1, 40), rng.randint(1, 8))))

    if shape == "random":
        pts = [Point(rat(), rat()) for _ in range(n)]
    elif shape == "lattice":  # equilateral triangles, points on 60-degree lines
        pts = [lattice(0, 0), lattice(2, 0), lattice(0, 2)]
        pts += [lattice(rng.randint(-3, 3), rng.randint(-3, 3)) for _ in range(n - 3)]
    elif shape == "one-line":  # everyone on one horizontal line (Case B(1.2))
        pts = [Point(rat(), exact(1)) for _ in range(n)]
    elif shape == "top-line":  # several robots on the top line, the rest below
        pts = [Point(rat(), exact(2)) for _ in range(n - 2)] + [below(2), below(2)]
    elif shape == "go-lines":  # a robot's Go-lines and where they meet the top line
        h = rng.randint(1, 4)
        pts = [Point(exact(0), exact(0)), Point(-SQRT3 * h / 3, exact(h)), Point(SQRT3 * h / 3, exact(h))]
        pts += [Point(exact(r) / 2 * rng.choice((-1, 1)), SQRT3 * r / 2) for r in range(1, n - 2)]
    elif shape == "symmetric":  # corners symmetric about a robot's vertical axis: Nearest ties
        h, a = rng.randint(1, 4), exact(Fraction(rng.randint(1, 12), rng.randint(1, 4)))
        pts = [Point(exact(0), exact(0)), Point(-a, exact(h)), Point(a, exact(h)), Point(exact(0), exact(h + 1))]
        pts += [below(h) for _ in range(n - 4)]
    elif shape == "co-located":
        spots = [Point(rat(), rat()) for _ in range(n // 2 + 1)]
        pts = spots + [rng.choice(spots) for _ in range(n - len(spots))]
    else:
        raise KeyError(shape)
    rng.shuffle(pts)
    k = exact(Fraction(rng.randint(1, 6), rng.randint(1, 6)))
    mirror = -1 if rng.random() < 0.5 else 1
    dx, dy = rat(), rat()
    return tuple(Point(p.x * k * mirror + dx, p.y * k + dy) for p in pts)


def workload(count: int, seed: int) -> list[tuple[Point, ...]]:
    """``count`` configurations cycling through the shapes and through N = 4, 5, 6."""
    rng = random.Random(seed)
    return [configuration(SHAPES[k % len(SHAPES)], 4 + k % 3, rng) for k in range(count)]


Observation = tuple[Point, tuple[Point, ...]]


def round_views(config: tuple[Point, ...]) -> list[tuple[int, tuple[int, ...]]]:
    """(robot, shown robots) for every robot and every legal (N, N-2) view of it."""
    n = len(config)
    model = Model("fsync", n, (n - 2, n - 2), rigid=True, delta=None, agreement="y-axis")
    return [(i, view) for i in range(n) for view in legal_views(config, i, model)]


def observations(config: Sequence[Point], views: list[tuple[int, tuple[int, ...]]]) -> list[Observation]:
    return [(config[i], tuple(config[j] for j in view)) for i, view in views]


def to_degree6(p: Point) -> Point:
    return Point(S * p.x + T, S * p.y + U)


def to_sympy_point(p: Point) -> Point:
    return Point(SymNum(to_sym(p.x)), SymNum(to_sym(p.y)))  # type: ignore[arg-type]


class Counted:
    """A QSqrt3 that counts the field operations (+ - * /, negation, comparisons, ==) made
    on it: one untimed pass over the workload gives the operations per round, the same in
    every number type since the mapped configurations take the same branches."""

    __slots__ = ("v",)
    ops = 0

    def __init__(self, v: object) -> None:
        self.v = v

    @staticmethod
    def _u(o: object) -> object:
        return o.v if isinstance(o, Counted) else o

    def _op(self, r: object) -> Counted:
        Counted.ops += 1
        return Counted(r)

    def __add__(self, o: object) -> Counted:
        return self._op(self.v + self._u(o))  # type: ignore[operator]

    __radd__ = __add__

    def __sub__(self, o: object) -> Counted:
        return self._op(self.v - self._u(o))  # type: ignore[operator]

    def __rsub__(self, o: object) -> Counted:
        return self._op(self._u(o) - self.v)  # type: ignore[operator]

    def __mul__(self, o: object) -> Counted:
        return self._op(self.v * self._u(o))  # type: ignore[operator]

    __rmul__ = __mul__

    def __truediv__(self, o: object) -> Counted:
        return self._op(self.v / self._u(o))  # type: ignore[operator]

    def __neg__(self) -> Counted:
        return self._op(-self.v)  # type: ignore[operator]

    def _pair(self, o: object) -> tuple[Any, Any]:
        Counted.ops += 1
        return self.v, self._u(o)

    def __eq__(self, o: object) -> bool:  # type: ignore[override]
        a, b = self._pair(o)
        return bool(a == b)

    def __hash__(self) -> int:
        return hash(self.v)

    def __lt__(self, o: object) -> bool:
        a, b = self._pair(o)
        return bool(a < b)

    def __le__(self, o: object) -> bool:
        a, b = self._pair(o)
        return bool(a <= b)

    def __gt__(self, o: object) -> bool:
        a, b = self._pair(o)
        return bool(a > b)

    def __ge__(self, o: object) -> bool:
        a, b = self._pair(o)
        return bool(a >= b)


def ops_per_round(rounds: list[list[Observation]], variant: str | None) -> float:
    """Field operations per round (untimed, through :class:`Counted`)."""
    numbers = Numbers("counted", Counted(SQRT3), Counted(SQRT3 / 3))

    def wrap(p: Point) -> Point:
        return Point(Counted(p.x), Counted(p.y))  # type: ignore[arg-type]

    Counted.ops = 0
    for obs in rounds:
        run_round([(wrap(own), tuple(wrap(p) for p in others)) for own, others in obs], variant, numbers)
    return Counted.ops / max(1, len(rounds))


def run_round(obs: list[Observation], variant: str | None, numbers: Numbers) -> list[tuple[Point, ...]]:
    return [destinations(own, others, variant, numbers) for own, others in obs]


def per_round_us(
    rounds: list[list[Observation]], variant: str | None, numbers: Numbers, repeat: int
) -> tuple[float, list[list[tuple[Point, ...]]]]:
    """Best-of-``repeat`` us per round, and the destinations of the last run."""
    best, results = float("inf"), []
    for _ in range(repeat):
        t0 = time.perf_counter()
        results = [run_round(obs, variant, numbers) for obs in rounds]
        best = min(best, time.perf_counter() - t0)
    return best / max(1, len(rounds)) * 1e6, results


def main() -> None:
    ap = argparse.ArgumentParser(description=__doc__.splitlines()[0])
    ap.add_argument("--configs", type=int, default=210, help="configurations in the workload")
    ap.add_argument("--sympy-configs", type=int, default=7, help="how many of them sympy runs (at least 1)")
    ap.add_argument("--seed", type=int, default=2026)
    ap.add_argument("--variant", choices=sorted(VARIANTS), default=None, help="Algorithm 2 variant (pseudocode)")
    ap.add_argument("--op-scale", type=float, default=1.0, help="scale the field-operation loop counts")
    args = ap.parse_args()
    start = time.perf_counter()

    configs = workload(args.configs, args.seed)
    views = [round_views(c) for c in configs]
    q_rounds = [observations(c, v) for c, v in zip(configs, views, strict=True)]
    six_configs = [tuple(to_degree6(p) for p in c) for c in configs]
    assert all(type(v) is Algebraic and v.field.degree == 6 for c in six_configs for p in c for v in p)
    six_rounds = [observations(c, v) for c, v in zip(six_configs, views, strict=True)]
    m = max(1, min(args.sympy_configs, len(configs)))  # sympy runs at least one configuration
    sym_rounds = [
        observations(tuple(to_sympy_point(p) for p in c), v) for c, v in zip(six_configs[:m], views[:m], strict=True)
    ]
    n_views = sum(len(v) for v in views)
    n_sym_views = sum(len(v) for v in views[:m])

    # -- part 1
    sympy_field = sympy.QQ.algebraic_field(_SYM_S3, _SYM_C)
    wrong_order = sympy_field.from_sympy(_SYM_S3) < sympy_field.one
    ops = field_ops(args.seed, args.op_scale)

    # -- part 2, timed; then every destination is checked against the Q(sqrt3) one
    t_q, q_dest = per_round_us(q_rounds, args.variant, EXACT, 5)
    t_6, six_dest = per_round_us(six_rounds, args.variant, EXACT, 3)
    t_6_sub, _ = per_round_us(six_rounds[:m], args.variant, EXACT, 3)
    sympy.core.cache.clear_cache()  # sympy caches expressions and their signs: start afresh
    t_sym, sym_dest = per_round_us(sym_rounds, args.variant, SYMPY, 1)
    ops_q = ops_per_round(q_rounds, args.variant)
    ops_sub = ops_per_round(q_rounds[:m], args.variant)
    branches: dict[int, int] = {}
    for r, (qd, sd) in enumerate(zip(q_dest, six_dest, strict=True)):
        for v, (a, b) in enumerate(zip(qd, sd, strict=True)):
            mapped = tuple(to_degree6(p) for p in a)
            if mapped != b:
                i, view = views[r][v]
                sys.exit(f"degree-6 destination differs: configuration {r}, robot {i}, view {view}: {a} -> {b}")
            branches[len(a)] = branches.get(len(a), 0) + 1
    moved = sum(
        d != (own,) for obs, ds in zip(q_rounds, q_dest, strict=True) for (own, _), d in zip(obs, ds, strict=True)
    )
    for r, (sd, yd) in enumerate(zip(six_dest, sym_dest, strict=False)):
        for v, (a, b) in enumerate(zip(sd, yd, strict=True)):
            if len(a) != len(b) or not all(
                p.x == to_sym(q.x) and p.y == to_sym(q.y) for p, q in zip(b, a, strict=True)
            ):
                sys.exit(f"sympy destination differs: configuration {r}, view {views[r][v]}: {a} -> {b}")

    # -- report
    counts = ", ".join(f"N={n}: {sum(1 for c in configs if len(c) == n)}" for n in (4, 5, 6))
    print(
        f"workload: {len(configs)} configurations ({counts}; shapes {', '.join(SHAPES)}), "
        f"{n_views} legal (N, K = N-2) views, view rule 'others' ({n_views / len(configs):.1f} per round), "
        f"Algorithm 2 {args.variant or 'pseudocode'}; degree 6: the same configurations under "
        f"x -> s*x + t, y -> s*y + u, s = 1 + c/5 + c*sqrt3/7, t = c^2 + sqrt3/2, u = c*sqrt3, c = cbrt2; "
        f"sympy on the first {m} ({n_sym_views} views)"
    )
    print()
    print("field operations, ns per op (64 values; degree 6: all six coordinates non-zero)")
    print(f"  {'':<36}{'a*b+c-a (/3)':>14}{'a/b':>12}{'a < b':>12}")
    for label, mix, div, lt in ops:
        print(f"  {label:<36}{mix:>14.0f}{div:>12.0f}{lt:>12.0f}")
    (_, qm, qd, ql), (_, am, ad, al), (_, sm, sd_, sl) = ops
    print(f"  {'degree 6 / Q(sqrt3)':<36}{am / qm:>13.0f}x{ad / qd:>11.0f}x{al / ql:>11.0f}x")
    print(f"  {'sympy / degree 6':<36}{sm / am:>13.1f}x{sd_ / ad:>11.1f}x{sl / al:>11.1f}x")
    print(
        f"  sympy's a < b: (expr_b - expr_a).is_positive on to_sympy() expressions, decided by evalf: "
        f"not certified (it agreed with the exact sign on all 64 pairs checked; timed on distinct pairs, "
        f"sympy's cache cleared); AlgebraicField's own < "
        f"says sqrt(3) < 1 is {wrong_order} (sympy issues 14210, 26787)"
    )
    print()
    print("one FSYNC round of Algorithm 2 (every robot, every legal view)")
    print(f"  {'':<36}{'us / round':>12}{'us / view':>12}{'us / op':>10}")
    per_view, per_view_sub = len(configs) / n_views, m / max(1, n_sym_views)
    table = [
        (f"Q(sqrt3), QSqrt3 ({KERNEL} kernel)", t_q, per_view, ops_q),
        ("Q(sqrt3, cbrt2), Algebraic", t_6, per_view, ops_q),
        (f"  the same, first {m} configurations", t_6_sub, per_view_sub, ops_sub),
        (f"sympy expressions, first {m}", t_sym, per_view_sub, ops_sub),
    ]
    for label, t, pv, ops_round in table:
        print(f"  {label:<36}{t:>12.1f}{t * pv:>12.1f}{t / ops_round:>10.2f}")
    print(
        f"  ({ops_q:.0f} field operations per round, counted: + - * /, negation, comparisons, ==; "
        f"sympy's cache cleared before its round, on during it)"
    )
    print(f"  degree 6 is {t_6 / t_q:.0f}x slower than Q(sqrt3) on the whole workload")
    print(f"  sympy is {t_sym / t_6_sub:.0f}x slower than degree 6 on the same {m} configurations")
    print(
        f"  checked: all {n_views} degree-6 destinations are the mapped Q(sqrt3) ones, and sympy's "
        f"{n_sym_views} agree; {moved} of {n_views} views move the robot; "
        f"views with 1 / 2 allowed destinations: {branches.get(1, 0)} / {branches.get(2, 0)}"
    )
    print(f"total run time {time.perf_counter() - start:.1f} s")


if __name__ == "__main__":
    main()
