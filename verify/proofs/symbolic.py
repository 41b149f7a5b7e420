"""Symbolic execution of a robogram over polynomial coordinates.

The robogram's own code runs on points whose coordinates are polynomials with rational
coefficients in the coordinates of what the robot observes (``x0, y0`` its own position,
``x1, y1, ...`` the points it sees). Every comparison the code makes on such a value is a
branch: the executor runs the function once per sequence of outcomes, depth first, so
the paths it returns cover every input, each with the conditions that lead to it and the
destinations it returns as polynomials. Infeasible paths are kept (the path set is an
over-approximation); whoever uses the paths either needs no feasibility (a property of
every path's result) or decides it exactly (z3, :mod:`verify.synthesis`).

Exact constants may appear as coefficients: those of Q(sqrt3) (sqrt3), and those of any
other real number field (an :class:`~algorithms.algebraic.Algebraic` value such as
``sqrt(2)``, which :mod:`verify.proofs.paths_z3` gives z3 through its minimal polynomial
and an isolating interval). Sets and dicts of coordinates work (every polynomial hashes
alike, so they compare by ==, which branches). A robogram that does something a
polynomial cannot (take a square root of a coordinate, call a method of the exact
kernel) is reported as not symbolically executable, never guessed.

>>> from algorithms.registry import get_algorithm
>>> paths = robogram_paths(get_algorithm("gather42"), None, 1)
>>> [show(p.destinations[0]) for p in paths]
['(1/2*x0 + 1/2*x1, 1/2*y0 + 1/2*y1)']
"""

from __future__ import annotations

import itertools
import random
from collections.abc import Callable, Mapping, Sequence
from dataclasses import dataclass
from fractions import Fraction
from typing import Any

from algorithms.algebraic import Algebraic
from algorithms.field import QSqrt3, exact
from algorithms.geometry.point import Point
from algorithms.registry import AlgorithmSpec
from verify.errors import ToolkitError

__all__ = [
    "Condition",
    "Embedding",
    "NotSymbolic",
    "Path",
    "Poly",
    "affine_coefficients",
    "robogram_paths",
    "show",
]

Monomial = tuple[int, ...]  # exponent of each variable
Coefficient = Fraction | QSqrt3 | Algebraic  # rational ones are kept as Fractions


class NotSymbolic(ToolkitError):
    """The robogram did something the polynomial executor cannot follow."""


#: Whether a conjunction of conditions may hold (False only when that is certain).
Feasible = Callable[[Sequence["Condition"]], bool]
#: Inputs of a robogram as polynomials: the number of variables, and a map from them to
#: the robot's own point followed by the points it sees.
Embedding = tuple[int, Callable[[list["Poly"]], list[Point]]]


class _Decider:
    """Outcomes of the branches of one run: a prescribed prefix, then False (or, with a
    feasibility oracle, the one outcome that may hold when the other cannot: forced)."""

    def __init__(self, prefix: list[bool], forced: list[bool], limit: int, feasible: Feasible | None) -> None:
        self.prefix = prefix
        self.taken: list[bool] = []
        self.forced: list[bool] = list(forced)
        self.conditions: list[Condition] = []
        self.limit = limit
        self.feasible = feasible
        #: Why the run left what a polynomial can follow, if it did (even if the robogram
        #: caught the exception and went on).
        self.failure: str | None = None

    def fail(self, why: str) -> NotSymbolic:
        self.failure = self.failure or why
        return NotSymbolic(why)

    def decide(self, poly: Poly, relation: str) -> bool:
        if len(self.taken) >= self.limit:
            raise self.fail(f"more than {self.limit} branches on one path")
        i = len(self.taken)
        if i < len(self.prefix):
            outcome = self.prefix[i]
        else:
            outcome, forced = False, False
            if self.feasible is not None:
                # the conditions so far may hold, so one outcome at least may too
                no = self.feasible([*self.conditions, Condition(poly, relation, False)])
                yes = not no or self.feasible([*self.conditions, Condition(poly, relation, True)])
                outcome, forced = not no, not (no and yes)
            self.forced.append(forced)
        self.taken.append(outcome)
        self.conditions.append(Condition(poly, relation, outcome))
        return outcome


@dataclass(frozen=True, slots=True)
class Condition:
    """``poly <relation> 0`` held (``holds``) or failed on this path; relation in == < <=."""

    poly: Poly
    relation: str
    holds: bool

    def met(self, values: Sequence[Fraction]) -> bool:
        v = self.poly.at(values)
        return {"==": v == 0, "<": v < 0, "<=": v <= 0}[self.relation] == self.holds

    def __str__(self) -> str:
        rel = self.relation if self.holds else {"==": "!=", "<": ">=", "<=": ">"}[self.relation]
        return f"{self.poly} {rel} 0"


def _fail(decider: _Decider | None, why: str) -> NotSymbolic:
    return decider.fail(why) if decider is not None else NotSymbolic(why)


class Poly:
    """A polynomial with exact coefficients (rational ones are Fractions; a robogram's
    constant such as sqrt3 is a QSqrt3, sqrt(2) an Algebraic); comparisons branch through
    the decider."""

    __slots__ = ("terms", "nvars", "decider")

    def __init__(self, terms: Mapping[Monomial, Coefficient], nvars: int, decider: _Decider | None) -> None:
        self.terms: dict[Monomial, Coefficient] = {
            m: c.a if isinstance(c, QSqrt3) and c.is_rational() else c for m, c in terms.items() if c
        }
        self.nvars = nvars
        self.decider = decider

    # -- construction ---------------------------------------------------------------
    @classmethod
    def variable(cls, index: int, nvars: int, decider: _Decider | None) -> Poly:
        m = tuple(1 if j == index else 0 for j in range(nvars))
        return cls({m: Fraction(1)}, nvars, decider)

    def _lift(self, other: object) -> Poly:
        if isinstance(other, Poly):
            return other
        if isinstance(other, QSqrt3):  # a constant of the field, such as sqrt3
            return Poly({(0,) * self.nvars: other.a if other.is_rational() else other}, self.nvars, self.decider)
        if type(other) is Algebraic:  # a constant of another field, such as sqrt(2)
            return Poly({(0,) * self.nvars: other}, self.nvars, self.decider)
        if isinstance(other, bool) or not isinstance(other, (int, Fraction)):
            raise _fail(self.decider, f"the robogram combined a coordinate with {type(other).__name__} {other!r:.40}")
        return Poly({(0,) * self.nvars: Fraction(other)}, self.nvars, self.decider)

    # -- arithmetic -----------------------------------------------------------------
    def __add__(self, other: object) -> Poly:
        o = self._lift(other)
        terms = dict(self.terms)
        for m, c in o.terms.items():
            terms[m] = terms.get(m, Fraction(0)) + c
        return Poly(terms, self.nvars, self.decider)

    __radd__ = __add__

    def __neg__(self) -> Poly:
        return Poly({m: -c for m, c in self.terms.items()}, self.nvars, self.decider)

    def __sub__(self, other: object) -> Poly:
        return self + (-self._lift(other))

    def __rsub__(self, other: object) -> Poly:
        return self._lift(other) - self

    def __mul__(self, other: object) -> Poly:
        o = self._lift(other)
        terms: dict[Monomial, Coefficient] = {}
        for (m1, c1), (m2, c2) in itertools.product(self.terms.items(), o.terms.items()):
            m = tuple(a + b for a, b in zip(m1, m2, strict=True))
            terms[m] = terms.get(m, Fraction(0)) + c1 * c2
        return Poly(terms, self.nvars, self.decider)

    __rmul__ = __mul__

    def __truediv__(self, other: object) -> Poly:
        o = self._lift(other)
        c = o.constant()
        if c is None or c == 0:
            raise _fail(self.decider, "the robogram divided by a coordinate-dependent value")
        return Poly({m: v / c for m, v in self.terms.items()}, self.nvars, self.decider)

    def __pow__(self, k: int) -> Poly:
        if not isinstance(k, int) or k < 0:
            raise _fail(self.decider, f"power {k!r} of a coordinate")
        out = self._lift(1)
        for _ in range(k):
            out = out * self
        return out

    # -- comparisons: branches ------------------------------------------------------
    def constant(self) -> Coefficient | None:
        if not self.terms:
            return Fraction(0)
        if set(self.terms) == {(0,) * self.nvars}:
            return self.terms[(0,) * self.nvars]
        return None

    def _branch(self, relation: str) -> bool:
        c = self.constant()
        if c is not None:  # decided without branching
            return {"==": c == 0, "<": c < 0, "<=": c <= 0}[relation]
        if self.decider is None:
            raise NotSymbolic("a comparison outside a symbolic run")
        return self.decider.decide(self, relation)

    def __eq__(self, other: object) -> bool:  # type: ignore[override]
        return (self - self._lift(other))._branch("==")

    def __ne__(self, other: object) -> bool:  # type: ignore[override]
        return not self.__eq__(other)

    def __lt__(self, other: object) -> bool:
        return (self - self._lift(other))._branch("<")

    def __le__(self, other: object) -> bool:
        return (self - self._lift(other))._branch("<=")

    def __gt__(self, other: object) -> bool:
        return (self._lift(other) - self)._branch("<")

    def __ge__(self, other: object) -> bool:
        return (self._lift(other) - self)._branch("<=")

    def __bool__(self) -> bool:
        return not self._branch("==")

    def __hash__(self) -> int:
        # One hash for every polynomial: a set or dict of coordinates (or of points) then
        # tells them apart by ==, which branches, so it holds what it would hold on numbers.
        return 0

    def __float__(self) -> float:
        raise _fail(self.decider, "the robogram converted a coordinate to float")

    def __getattr__(self, name: str) -> Any:
        raise _fail(self.decider, f"the robogram used {name!r}, which a polynomial coordinate does not have")

    # -- reading --------------------------------------------------------------------
    def at(self, values: Sequence[Fraction]) -> Coefficient:
        """The value at the given values of the variables."""
        total: Coefficient = Fraction(0)
        for mono, c in self.terms.items():
            term: Coefficient = c
            for v, e in zip(values, mono, strict=True):
                if e:
                    term *= v**e
            total += term
        return total

    def __str__(self) -> str:
        if not self.terms:
            return "0"
        parts = []
        for m in sorted(self.terms, reverse=True):
            c = self.terms[m]
            names = "*".join((f"{'xy'[j % 2]}{j // 2}" + (f"^{e}" if e > 1 else "")) for j, e in enumerate(m) if e)
            if not names:
                parts.append(str(c))
            elif c == 1:
                parts.append(names)
            elif c == -1:
                parts.append("-" + names)
            else:
                text = str(c)  # a coefficient a + b*sqrt(3) in parentheses: (1 - sqrt(3))*x0
                parts.append(f"({text})*{names}" if " " in text else f"{text}*{names}")
        return " + ".join(parts).replace("+ -", "- ")

    __repr__ = __str__


@dataclass(frozen=True, slots=True)
class Path:
    """One path through the robogram: its branch conditions and returned destinations."""

    seen: int  # number of other points observed
    conditions: tuple[Condition, ...]
    destinations: tuple[Point, ...]


def robogram_paths(
    spec: AlgorithmSpec,
    variant: str | None,
    seen: int,
    max_paths: int = 20000,
    max_branches: int = 200,
    feasible: Feasible | None = None,
    embed: Embedding | None = None,
) -> list[Path]:
    """Every path of ``spec``'s robogram for a robot that observes ``seen`` other points.

    ``feasible``: an oracle that rules out branch outcomes no input can take (then only the
    paths some input may take are returned); without one every outcome is taken.
    ``embed``: the inputs as polynomials of other variables (their number, and the map from
    them to the robot's own point and the points it sees), e.g. points on a line; by default
    the coordinates ``x0, y0, x1, y1, ...`` themselves."""
    nvars = 2 * (seen + 1) if embed is None else embed[0]
    out: list[Path] = []
    prefix: list[bool] = []
    forced: list[bool] = []
    while True:
        dec = _Decider(prefix, forced, max_branches, feasible)
        v = [Poly.variable(j, nvars, dec) for j in range(nvars)]
        pts = _points(v, seen) if embed is None else embed[1](v)
        try:
            result = spec.destinations(pts[0], tuple(pts[1:]), variant)
        except NotSymbolic:
            raise
        except Exception as exc:  # the robogram's own failure on a symbolic input
            raise NotSymbolic(f"the robogram raised {type(exc).__name__}: {exc}") from exc
        if dec.failure is not None:
            raise NotSymbolic(dec.failure)
        if not isinstance(result, tuple) or not all(
            isinstance(p, Point) and isinstance(p.x, Poly) and isinstance(p.y, Poly) for p in result
        ):
            raise NotSymbolic(f"the robogram returned {result!r:.60}, not a tuple of points of its inputs")
        out.append(Path(seen, tuple(dec.conditions), result))
        if len(out) > max_paths:
            raise NotSymbolic(f"more than {max_paths} paths")
        taken, forced = dec.taken, dec.forced
        while taken and (taken[-1] or forced[-1]):  # the last outcome with an untried other one
            taken.pop()
            forced.pop()
        if not taken:
            return out
        taken[-1] = True
        prefix = taken


def _points(v: list[Poly], seen: int) -> list[Point]:
    return [Point(v[2 * j], v[2 * j + 1]) for j in range(seen + 1)]  # type: ignore[arg-type]


def show(p: Point) -> str:
    """A symbolic point as text."""
    return f"({p.x}, {p.y})"


def affine_coefficients(p: Point, seen: int) -> list[Fraction] | None:
    """The constants c_j with p = sum_j c_j * (x_j, y_j), if p is such a combination."""
    nvars = 2 * (seen + 1)
    coeffs: list[Fraction] = []
    for j in range(seen + 1):
        mx = tuple(1 if i == 2 * j else 0 for i in range(nvars))
        my = tuple(1 if i == 2 * j + 1 else 0 for i in range(nvars))
        cx = p.x.terms.get(mx, Fraction(0))  # type: ignore[attr-defined]
        cy = p.y.terms.get(my, Fraction(0))  # type: ignore[attr-defined]
        if cx != cy:
            return None
        coeffs.append(cx)
    for coord, axis in ((p.x, 0), (p.y, 1)):
        expected = {tuple(1 if i == 2 * j + axis else 0 for i in range(nvars)) for j in range(seen + 1)}
        if any(m not in expected for m in coord.terms):  # type: ignore[attr-defined]
            return None
    return coeffs


def cross_check(
    spec: AlgorithmSpec,
    variant: str | None,
    paths: list[Path],
    seen: int,
    runs: int = 100,
    embed: Embedding | None = None,
) -> None:
    """Run the robogram on exact inputs and compare with the path their values take: a
    robogram that computes differently on exact numbers than on polynomials (one that
    inspects the type of its coordinates, say) is not followed, so no proof rests on it.
    Small integer coordinates make the degenerate branches frequent."""
    rng = random.Random(f"cross-check/{seen}")
    nvars = 2 * (seen + 1) if embed is None else embed[0]
    for _ in range(runs):
        values = [Fraction(rng.randint(-3, 3)) for _ in range(nvars)]
        symbols = [Poly.variable(j, nvars, None) for j in range(nvars)]
        exact_pts = [
            Point(exact(p.x.at(values)), exact(p.y.at(values)))  # type: ignore[attr-defined]
            for p in (_points(symbols, seen) if embed is None else embed[1](symbols))
        ]
        if len(set(exact_pts)) < seen + 1:
            continue
        taken = [p for p in paths if all(c.met(values) for c in p.conditions)]
        real = spec.destinations(exact_pts[0], tuple(exact_pts[1:]), variant)
        symbolic = [
            tuple(Point(exact(d.x.at(values)), exact(d.y.at(values))) for d in p.destinations)  # type: ignore[attr-defined]
            for p in taken
        ]
        if len(taken) != 1 or symbolic[0] != tuple(real):
            raise NotSymbolic("the robogram computes differently on exact numbers than on polynomial coordinates")
