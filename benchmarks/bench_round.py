"""Microseconds per FSYNC round of Algorithm 1: exact Q(sqrt3) vs sympy vs Python floats.

One round = every robot of a 4-robot configuration computing its destination for every
legal (4,2) view (12 views when the four positions are distinct). The same function,
``algorithms.gather42.compute_destination``, runs over three number types:

- the project's exact kernel (QSqrt3: integer triples (p + q*sqrt3)/d), compiled
  (``algorithms/_qsqrt3.c``, what ``pip install`` builds), and, in a child process with
  ``VERIFY_KERNEL=python``, the pure-Python reference kernel it replaces where no compiler is;
- sympy expressions with sqrt(3), wrapped so that == and < are decided exactly
  (radsimp + expand to the normal form a + b*sqrt(3));
- Python floats (exact ==, which is what a naive float port does).

The workload mixes random rational configurations with degenerate ones (lattice points
of Q(sqrt3), equilateral, isosceles, 120-degree, collinear, co-located robots). All three
are measured in the same run and the ratios printed; the run also counts the views where
floats choose a different destination than exact arithmetic.

Run: ``python benchmarks/bench_round.py [--configs N] [--sympy-configs M]``.
"""

from __future__ import annotations

import argparse
import os
import random
import subprocess
import sys
import time
from fractions import Fraction
from pathlib import Path

sys.path.insert(0, str(Path(__file__).resolve().parent.parent))

import sympy  # noqa: E402
from gmpy2 import mpq  # noqa: E402

from algorithms.field import KERNEL, SQRT3, QSqrt3, exact  # noqa: E402
from algorithms.gather42 import compute_destination  # noqa: E402
from algorithms.geometry import Point, Similarity  # noqa: E402


# -- workload -----------------------------------------------------------------------
def lattice(i: int, j: int) -> Point:
    return Point(exact(i) + exact(j) / 2, SQRT3 * j / 2)


def workload(n: int, seed: int) -> list[tuple[Point, ...]]:
    rng = random.Random(seed)

    def rat() -> QSqrt3:
        return exact(Fraction(rng.randint(-60, 60), rng.randint(1, 12)))

    def frame() -> Similarity:
        r = Similarity.rotation(rng.randrange(12))
        s = exact(Fraction(rng.randint(1, 6), rng.randint(1, 6)))
        return Similarity(r.ma * s, r.mb * s, rng.random() < 0.5, rat(), rat())

    shapes = {
        "random": lambda: [Point(rat(), rat()) for _ in range(4)],
        "lattice": lambda: [lattice(rng.randint(-4, 4), rng.randint(-4, 4)) for _ in range(4)],
        "equilateral+centre": lambda: [
            lattice(0, 0),
            lattice(2, 0),
            lattice(0, 2),
            Point(exact(1), SQRT3 / 3),
        ],
        "equilateral+point": lambda: [lattice(0, 0), lattice(2, 0), lattice(0, 2), Point(rat(), rat())],
        "isosceles": lambda: [
            Point(exact(0), abs(rat()) + 1),
            Point(exact(-1), exact(0)),
            Point(exact(1), exact(0)),
            Point(rat(), rat()),
        ],
        "120-degree": lambda: [
            Point(exact(0), exact(1)),
            Point(-SQRT3, exact(0)),
            Point(SQRT3, exact(0)),
            Point(rat(), rat()),
        ],
        "collinear": lambda: [Point(rat(), exact(0)) for _ in range(4)],
        "co-located": lambda: (lambda p, q, r: [p, p, q, r])(*[Point(rat(), rat()) for _ in range(3)]),
    }
    names = sorted(shapes)
    out = []
    while len(out) < n:
        pts = shapes[names[len(out) % len(names)]]()
        f = frame()
        out.append(tuple(f.apply(p) for p in pts))
    return out


def observations(config: tuple[Point, ...]) -> list[tuple[Point, tuple[Point, ...]]]:
    """(own, others) for every robot and every legal (4,2) view of it."""
    obs = []
    for i, own in enumerate(config):
        others = sorted({p for j, p in enumerate(config) if j != i and p != own})
        if len(others) <= 2:
            obs.append((own, tuple(others)))
        else:
            for skip in range(len(others)):
                obs.append((own, tuple(p for k, p in enumerate(others) if k != skip)))
    return obs


# -- the sympy baseline ---------------------------------------------------------------
_S3 = sympy.sqrt(3)


class SymNum:
    """A sympy expression with exact == and < (normal form a + b*sqrt(3))."""

    __slots__ = ("e",)

    def __init__(self, e: sympy.Expr) -> None:
        self.e = e

    @staticmethod
    def _v(o: object) -> sympy.Expr:
        return o.e if isinstance(o, SymNum) else sympy.Integer(o)  # type: ignore[arg-type]

    def __add__(self, o: object) -> SymNum:
        return SymNum(self.e + self._v(o))

    __radd__ = __add__

    def __sub__(self, o: object) -> SymNum:
        return SymNum(self.e - self._v(o))

    def __mul__(self, o: object) -> SymNum:
        return SymNum(self.e * self._v(o))

    __rmul__ = __mul__

    def __truediv__(self, o: object) -> SymNum:
        return SymNum(self.e / self._v(o))

    def _norm(self, o: object) -> sympy.Expr:
        return sympy.expand(sympy.radsimp(self.e - self._v(o)))

    def __eq__(self, o: object) -> bool:  # type: ignore[override]
        return self._norm(o) == 0

    def __hash__(self) -> int:
        return hash(sympy.expand(sympy.radsimp(self.e)))

    def __lt__(self, o: object) -> bool:
        return bool(self._norm(o).is_negative)

    def __gt__(self, o: object) -> bool:
        return bool(self._norm(o).is_positive)

    def __bool__(self) -> bool:
        return self._norm(0) != 0


def to_sympy(x: QSqrt3) -> SymNum:
    a, b = x.a, x.b
    return SymNum(sympy.Rational(a.numerator, a.denominator) + sympy.Rational(b.numerator, b.denominator) * _S3)


def convert(obs, num):
    return [(Point(num(o.x), num(o.y)), tuple(Point(num(p.x), num(p.y)) for p in others)) for o, others in obs]


# -- timing -------------------------------------------------------------------------
def per_round_us(rounds: list[list[tuple[Point, tuple[Point, ...]]]], repeat: int) -> float:
    best = float("inf")
    for _ in range(repeat):
        t0 = time.perf_counter()
        for obs in rounds:
            for own, others in obs:
                compute_destination(own, others)
        best = min(best, time.perf_counter() - t0)
    return best / len(rounds) * 1e6


class PairQ:
    """The design alternative: a + b*sqrt3 as a pair of rationals (gmpy2 mpq or Fraction)."""

    __slots__ = ("a", "b")

    def __init__(self, a, b):
        self.a = a
        self.b = b

    def __add__(self, o):
        return PairQ(self.a + o.a, self.b + o.b)

    def __sub__(self, o):
        return PairQ(self.a - o.a, self.b - o.b)

    def __mul__(self, o):
        return PairQ(self.a * o.a + 3 * self.b * o.b, self.a * o.b + self.b * o.a)


def field_ops_ns(make, repeat: int = 5, n: int = 20000) -> float:
    """ns per operation of a Q(sqrt3) mix (a*b + c - d) for one representation."""
    rng = random.Random(7)
    xs = [
        make(
            Fraction(rng.randint(-99, 99), rng.randint(1, 30)),
            Fraction(rng.randint(-99, 99), rng.randint(1, 30)),
        )
        for _ in range(64)
    ]
    best = float("inf")
    for _ in range(repeat):
        t0 = time.perf_counter()
        for k in range(n):
            a, b, c = xs[k & 63], xs[(k + 7) & 63], xs[(k + 13) & 63]
            _ = a * b + c - a
        best = min(best, time.perf_counter() - t0)
    return best / (3 * n) * 1e9


KERNEL_NAMES = {"c": "compiled, algorithms/_qsqrt3.c", "python": "pure Python, algorithms/_qsqrt3_py.py"}


def pure_python_us(args: argparse.Namespace) -> float:
    """The same exact workload on the pure-Python kernel, timed in a child process."""
    env = dict(os.environ, VERIFY_KERNEL="python")
    cmd = [sys.executable, __file__, "--exact-only", "--configs", str(args.configs), "--seed", str(args.seed)]
    out = subprocess.run(cmd, env=env, capture_output=True, text=True, check=True).stdout
    return float(out.split()[-1])


def main() -> None:
    ap = argparse.ArgumentParser(description=__doc__.splitlines()[0])
    ap.add_argument("--configs", type=int, default=400)
    ap.add_argument("--sympy-configs", type=int, default=24)
    ap.add_argument("--seed", type=int, default=2026)
    ap.add_argument("--exact-only", action="store_true", help="print only the exact kernel's us / round")
    args = ap.parse_args()

    configs = workload(args.configs, args.seed)
    exact_rounds = [observations(c) for c in configs]
    if args.exact_only:
        print(f"{per_round_us(exact_rounds, 5):.3f}")
        return
    views = sum(len(r) for r in exact_rounds)
    float_rounds = [convert(r, float) for r in exact_rounds]
    sym_rounds = [convert(r, to_sympy) for r in exact_rounds[: args.sympy_configs]]

    # Agreement: sympy must agree exactly; floats may not.
    wrong = 0
    for ex, fl in zip(exact_rounds, float_rounds, strict=True):
        for (own, others), (fown, fothers) in zip(ex, fl, strict=True):
            d = compute_destination(own, others)
            fd = compute_destination(fown, fothers)
            if abs(float(d.x) - fd.x) + abs(float(d.y) - fd.y) > 1e-6:
                wrong += 1
    for ex, sy in zip(exact_rounds, sym_rounds, strict=False):
        for (own, others), (sown, sothers) in zip(ex, sy, strict=True):
            d, sd = compute_destination(own, others), compute_destination(sown, sothers)
            assert to_sympy(d.x) == sd.x and to_sympy(d.y) == sd.y, "sympy disagrees with the exact kernel"

    t_exact = per_round_us(exact_rounds, 5)
    t_float = per_round_us(float_rounds, 5)
    t_sym = per_round_us(sym_rounds, 1)
    t_pure = pure_python_us(args) if KERNEL == "c" else t_exact

    print(
        f"workload: {len(configs)} configurations, {views} views "
        f"({views / len(configs):.1f} per round); sympy on the first {len(sym_rounds)}"
    )
    print(f"{'implementation':<28}{'us / round':>12}")
    print(f"{'exact Q(sqrt3) kernel':<28}{t_exact:>12.1f}   ({KERNEL_NAMES[KERNEL]})")
    if KERNEL == "c":
        print(f"{'  pure-Python kernel':<28}{t_pure:>12.1f}   ({t_pure / t_exact:.1f}x the compiled one)")
    print(f"{'sympy, sqrt(3) expressions':<28}{t_sym:>12.1f}")
    print(f"{'Python floats':<28}{t_float:>12.1f}")
    print(f"exact is {t_sym / t_exact:.0f}x faster than sympy (target >= 100x)")
    print(f"exact is {t_exact / t_float:.1f}x slower than floats (target <= 5x)")
    print(f"floats chose a different destination in {wrong} of {views} views ({100 * wrong / views:.1f}%)")
    kernel = field_ops_ns(QSqrt3)
    pair_mpq = field_ops_ns(lambda a, b: PairQ(mpq(a), mpq(b)))
    pair_fraction = field_ops_ns(PairQ)
    print("Q(sqrt3) representations, ns per field operation (a*b + c - d):")
    print(f"  {f'integer triples (this kernel, {KERNEL})':<34}{kernel:6.0f}")
    print(f"  {'pair of gmpy2 mpq':<34}{pair_mpq:6.0f}  ({pair_mpq / kernel:.1f}x)")
    print(f"  {'pair of fractions.Fraction':<34}{pair_fraction:6.0f}  ({pair_fraction / kernel:.1f}x)")


if __name__ == "__main__":
    main()
