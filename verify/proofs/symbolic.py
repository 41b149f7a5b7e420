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
kernel, print a coordinate, hash it...) is reported as not symbolically executable, never
guessed, even if it catches the exception (docs/proofs.md, "What symbolic execution
follows"); :func:`cross_check` compares every path with the robogram run on exact inputs.

>>> from algorithms.registry import get_algorithm
>>> paths = robogram_paths(get_algorithm("gather42"), None, 1)
>>> [show(p.destinations[0]) for p in paths]
['(1/2*x0 + 1/2*x1, 1/2*y0 + 1/2*y1)']

The module is over 400 lines: what the executor follows and what it refuses (the guards
on text, hashing, conversions and the exact kernel) are one mechanism, kept in one place so
that no operation is followed without its guard; the cross-check sits beside them.
"""

from __future__ import annotations

import builtins
import contextlib
import functools
import itertools
import os
import random
import re
import sys
import sysconfig
from collections.abc import Callable, Iterator, Mapping, Sequence
from dataclasses import dataclass
from fractions import Fraction
from typing import Any

from algorithms.algebraic import Algebraic
from algorithms.field import SQRT3, QSqrt3, exact, format_number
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

    def met(self, values: Sequence[Coefficient]) -> bool:
        v = self.poly._value(values)
        return {"==": v == 0, "<": v < 0, "<=": v <= 0}[self.relation] == self.holds

    def __str__(self) -> str:
        rel = self.relation if self.holds else {"==": "!=", "<": ">=", "<=": ">"}[self.relation]
        return f"{self.poly} {rel} 0"


_ZERO = exact(0)
#: The modules of the exact kernel: code that takes exact numbers (a robogram's constants,
#: algorithms.sqrt), not polynomials.
_KERNEL = frozenset(
    ("algorithms.field", "algorithms.algebraic", "algorithms.algebraic_text", "algorithms.numberfield")
    + ("algorithms._qsqrt3_py", "algorithms.numbers", "algorithms.errors")
)
#: Files of the standard library (its copy module keys a memo by id(), say).
_STDLIB = re.compile(re.escape(os.path.join(sysconfig.get_paths()["stdlib"], "")))

#: The symbolic runs in progress, innermost last (a robogram runs in one at a time).
_RUNS: list[_Decider] = []


def _fail(decider: _Decider | None, why: str) -> NotSymbolic:
    """The refusal ``why``, recorded by the run in progress (or by ``decider``), so that it
    stops the proof even if the robogram catches the exception and goes on."""
    run = _RUNS[-1] if _RUNS else decider
    return run.fail(why) if run is not None else NotSymbolic(why)


def _toolkit(depth: int) -> bool:
    """Whether the code ``depth`` frames above the caller is the toolkit's own (verify.*):
    the executor, the proofs and their oracles read a polynomial's terms and print it; a
    robogram (even one that comes with the toolkit, in algorithms.*) does not."""
    return str(sys._getframe(depth + 1).f_globals.get("__name__", "")).startswith("verify.")


def _describe(value: object) -> str:
    """A value named in a refusal without printing a polynomial (which would refuse again)."""
    if _symbolic(value):
        return "a coordinate"
    if isinstance(value, (int, Fraction, QSqrt3, Algebraic)):
        return f"{type(value).__name__} {value!r:.40}"
    return type(value).__name__


def _symbolic(value: object) -> bool:
    """Whether ``value`` is a polynomial coordinate, or a tuple (a point) holding one."""
    if type(value) is Poly:
        return True
    return isinstance(value, tuple) and any(_symbolic(v) for v in value)


def _guarded(builtin: Callable[[Any], int], name: str) -> Callable[[Any], int]:
    """``builtin`` (hash or id) refusing a coordinate or a point of them: a value a robogram
    could decide on that says nothing about the coordinates (every polynomial hashes alike,
    so that sets and dicts compare their members by ==, which branches)."""

    def guarded(value: Any, /) -> int:
        if _symbolic(value) and not _toolkit(1) and not _STDLIB.match(sys._getframe(1).f_code.co_filename):
            raise _fail(None, f"the robogram called {name}() on a coordinate")
        return builtin(value)  # the toolkit's and the standard library's own (copy.deepcopy's memo...)

    guarded.__name__ = guarded.__qualname__ = name
    return guarded


@contextlib.contextmanager
def _symbolic_run(decider: _Decider) -> Iterator[None]:
    """A run of the robogram on polynomial coordinates: refusals are recorded by ``decider``,
    and hash() and id() refuse coordinates while it lasts."""
    saved = builtins.hash, builtins.id
    _RUNS.append(decider)
    builtins.hash, builtins.id = _guarded(saved[0], "hash"), _guarded(saved[1], "id")  # type: ignore[assignment]
    try:
        yield
    finally:
        builtins.hash, builtins.id = saved
        _RUNS.pop()


def _refuse(name: str, why: str, outside: Callable[..., Any] | None = None) -> Callable[..., Any]:
    """A special method that refuses: the operation ``why`` says nothing a comparison or
    field arithmetic could follow (``outside``: what it does when no run is in progress)."""

    def refused(self: Poly, *args: Any) -> Any:
        if outside is not None and not _RUNS:
            return outside(self, *args)
        raise _fail(self._decider, f"the robogram {why}")

    refused.__name__ = refused.__qualname__ = name
    return refused


class Poly:
    """A polynomial with exact coefficients (rational ones are Fractions; a robogram's
    constant such as sqrt3 is a QSqrt3, sqrt(2) an Algebraic); comparisons branch through
    the decider.

    What a robogram may do with one is what it may do with a number the executor can
    follow (docs/proofs.md, "What symbolic execution follows"): field arithmetic (+, -, *,
    division by a nonzero constant, integer powers), comparisons and truthiness (each a
    branch), abs (a branch on the sign), hashing inside sets and dicts (every polynomial
    hashes alike, so members compare by ==), copying. Anything else (str, repr, format,
    hash(), id(), int, float, round, math.*, len, iteration, indexing, %, //, bit
    operations, pickling, an attribute of the exact kernel or of the executor) stops the
    run with the reason, recorded even if the robogram catches the exception."""

    __slots__ = ("_terms", "_nvars", "_decider", "_exact")

    def __init__(self, terms: Mapping[Monomial, Coefficient], nvars: int, decider: _Decider | None) -> None:
        self._terms: dict[Monomial, Coefficient] = {
            m: c.a if isinstance(c, QSqrt3) and c.is_rational() else c for m, c in terms.items() if c
        }
        self._nvars = nvars
        self._decider = decider
        self._exact: list[tuple[Coefficient, tuple[int, ...]]] | None = None  # for _value

    # -- the executor's own reading (a robogram that reads it is refused) -------------
    def _internal(self, name: str) -> None:
        if _RUNS and not _toolkit(2):
            raise _fail(self._decider, f"the robogram read {name!r}, an internal of the symbolic executor")

    @property
    def terms(self) -> dict[Monomial, Coefficient]:
        self._internal("terms")
        return self._terms

    @property
    def nvars(self) -> int:
        self._internal("nvars")
        return self._nvars

    @property
    def decider(self) -> _Decider | None:
        self._internal("decider")
        return self._decider

    # -- construction ---------------------------------------------------------------
    @classmethod
    def variable(cls, index: int, nvars: int, decider: _Decider | None) -> Poly:
        m = tuple(1 if j == index else 0 for j in range(nvars))
        return cls({m: Fraction(1)}, nvars, decider)

    def _lift(self, other: object) -> Poly:
        if type(other) is Poly:
            return other
        nvars = self._nvars
        if isinstance(other, QSqrt3):  # a constant of the field, such as sqrt3
            return Poly({(0,) * nvars: other.a if other.is_rational() else other}, nvars, self._decider)
        if type(other) is Algebraic:  # a constant of another field, such as sqrt(2)
            return Poly({(0,) * nvars: other}, nvars, self._decider)
        if isinstance(other, bool) or not isinstance(other, (int, Fraction)):
            raise _fail(self._decider, f"the robogram combined a coordinate with {_describe(other)}")
        return Poly({(0,) * nvars: Fraction(other)}, nvars, self._decider)

    # -- arithmetic -----------------------------------------------------------------
    def __add__(self, other: object) -> Poly:
        o = self._lift(other)
        terms = dict(self._terms)
        for m, c in o._terms.items():
            terms[m] = terms.get(m, Fraction(0)) + c
        return Poly(terms, self._nvars, self._decider)

    __radd__ = __add__

    def __neg__(self) -> Poly:
        return Poly({m: -c for m, c in self._terms.items()}, self._nvars, self._decider)

    def __pos__(self) -> Poly:
        return self

    def __sub__(self, other: object) -> Poly:
        return self + (-self._lift(other))

    def __rsub__(self, other: object) -> Poly:
        return self._lift(other) - self

    def __mul__(self, other: object) -> Poly:
        o = self._lift(other)
        terms: dict[Monomial, Coefficient] = {}
        for (m1, c1), (m2, c2) in itertools.product(self._terms.items(), o._terms.items()):
            m = tuple(a + b for a, b in zip(m1, m2, strict=True))
            terms[m] = terms.get(m, Fraction(0)) + c1 * c2
        return Poly(terms, self._nvars, self._decider)

    __rmul__ = __mul__

    def __truediv__(self, other: object) -> Poly:
        o = self._lift(other)
        c = o._constant()
        if c is None or c == 0:
            raise _fail(self._decider, "the robogram divided by a coordinate-dependent value")
        return Poly({m: v / c for m, v in self._terms.items()}, self._nvars, self._decider)

    def __rtruediv__(self, other: object) -> Poly:
        return self._lift(other) / self

    def __pow__(self, k: object) -> Poly:
        if type(k) is not int or k < 0:
            raise _fail(self._decider, f"the robogram raised a coordinate to the power {_describe(k)}")
        out = self._lift(1)
        for _ in range(k):
            out = out * self
        return out

    def __abs__(self) -> Poly:
        return -self if self < 0 else self  # a branch on the sign, as abs of a number is

    def __copy__(self) -> Poly:
        return self  # immutable

    def __deepcopy__(self, memo: object) -> Poly:
        return self

    # -- comparisons: branches ------------------------------------------------------
    def _constant(self) -> Coefficient | None:
        if not self._terms:
            return Fraction(0)
        zero = (0,) * self._nvars
        if len(self._terms) == 1 and zero in self._terms:
            return self._terms[zero]
        return None

    def constant(self) -> Coefficient | None:
        """The value, when the polynomial is a constant."""
        self._internal("constant")
        return self._constant()

    def _branch(self, relation: str) -> bool:
        c = self._constant()
        if c is not None:  # decided without branching
            return {"==": c == 0, "<": c < 0, "<=": c <= 0}[relation]
        if self._decider is None:
            raise NotSymbolic("a comparison outside a symbolic run")
        if _RUNS and self._decider is not _RUNS[-1]:  # a coordinate of another run: the robogram keeps state
            raise _fail(None, "the robogram compared a coordinate kept from another run (it keeps state)")
        return self._decider.decide(self, relation)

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
        return not self._branch("==")  # a number's truth is x != 0: a comparison

    def __hash__(self) -> int:
        # One hash for every polynomial: a set or dict of coordinates (or of points) then
        # tells them apart by ==, which branches, so it holds what it would hold on numbers.
        # A robogram that reads the hash itself (hash(), id()) is refused (_symbolic_run).
        return 0

    # -- what a polynomial cannot follow: refused, with the operation named ----------
    __float__ = _refuse("__float__", "converted a coordinate to float (float(), or a math function)")
    __complex__ = _refuse("__complex__", "converted a coordinate to complex")
    __int__ = _refuse("__int__", "converted a coordinate to int")
    __index__ = _refuse("__index__", "used a coordinate as an integer (an index, range(), bin(), math.isqrt()...)")
    __round__ = _refuse("__round__", "rounded a coordinate (round())")
    __trunc__ = _refuse("__trunc__", "truncated a coordinate (math.trunc())")
    __floor__ = _refuse("__floor__", "took math.floor() of a coordinate")
    __ceil__ = _refuse("__ceil__", "took math.ceil() of a coordinate")
    __len__ = _refuse("__len__", "took len() of a coordinate")
    __iter__ = _refuse("__iter__", "iterated over a coordinate")
    __getitem__ = _refuse("__getitem__", "indexed a coordinate")
    __contains__ = _refuse("__contains__", "used `in` on a coordinate")
    __bytes__ = _refuse("__bytes__", "converted a coordinate to bytes")
    # paths may be pickled for another process once the runs are over
    __sizeof__ = _refuse("__sizeof__", "took the size in memory of a coordinate", object.__sizeof__)
    __reduce__ = _refuse("__reduce__", "pickled a coordinate", object.__reduce__)
    __reduce_ex__ = _refuse("__reduce_ex__", "pickled a coordinate", object.__reduce_ex__)
    __getstate__ = _refuse("__getstate__", "pickled a coordinate", object.__getstate__)
    __mod__ = __rmod__ = _refuse("__mod__", "took % of a coordinate")
    __floordiv__ = __rfloordiv__ = _refuse("__floordiv__", "took // of a coordinate")
    __divmod__ = __rdivmod__ = _refuse("__divmod__", "took divmod() of a coordinate")
    __rpow__ = _refuse("__rpow__", "used a coordinate as an exponent")
    __matmul__ = __rmatmul__ = _refuse("__matmul__", "used @ on a coordinate")
    __and__ = __rand__ = __or__ = __ror__ = __xor__ = __rxor__ = _refuse(
        "__and__", "used a bit operation (&, |, ^) on a coordinate"
    )
    __lshift__ = __rlshift__ = __rshift__ = __rrshift__ = _refuse("__lshift__", "shifted a coordinate (<<, >>)")
    __invert__ = _refuse("__invert__", "used ~ on a coordinate")

    def __getattr__(self, name: str) -> Any:
        raise _fail(self._decider, f"the robogram used {name!r}, which a polynomial coordinate does not have")

    # -- reading --------------------------------------------------------------------
    def at(self, values: Sequence[Coefficient]) -> Coefficient:
        """The value at the given values of the variables."""
        self._internal("at")
        return self._at(values)

    def _at(self, values: Sequence[Coefficient]) -> Coefficient:
        total: Coefficient = Fraction(0)
        for mono, c in self._terms.items():
            term: Coefficient = c
            for v, e in zip(values, mono, strict=True):
                if e:
                    term *= v**e
            total += term
        return total

    def _value(self, values: Sequence[Coefficient]) -> Coefficient:
        """The value at exact values of the variables (the cross-check's evaluation: the
        coefficients made exact once, powers as products)."""
        if self._exact is None:
            self._exact = [
                (exact(c), tuple(j for j, e in enumerate(m) for _ in range(e))) for m, c in self._terms.items()
            ]
        total: Coefficient = _ZERO
        for c, factors in self._exact:
            term = c
            for j in factors:
                term = term * values[j]
            total = total + term
        return total

    def _text(self, what: str) -> str:
        if _RUNS and not _toolkit(2):
            caller = str(sys._getframe(2).f_globals.get("__name__", ""))
            if caller in _KERNEL:  # the exact kernel names the value it refuses
                raise _fail(self._decider, f"the robogram passed a coordinate to {caller}, which needs an exact number")
            raise _fail(self._decider, f"the robogram converted a coordinate to text ({what})")
        if not self._terms:
            return "0"
        parts = []
        for m in sorted(self._terms, reverse=True):
            c = self._terms[m]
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

    def __str__(self) -> str:
        return self._text("str()")

    def __repr__(self) -> str:
        return self._text("repr()")

    def __format__(self, spec: str) -> str:
        text = self._text("format(), or an f-string")
        return format(text, spec)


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
        raised: Exception | None = None
        with _symbolic_run(dec):
            v = [Poly.variable(j, nvars, dec) for j in range(nvars)]
            pts = _points(v, seen) if embed is None else embed[1](v)
            try:
                result = spec.destinations(pts[0], tuple(pts[1:]), variant)
            except Exception as exc:  # a refusal, or the robogram's own failure on a symbolic input
                raised = exc
        if dec.failure is not None:  # first: the robogram may have caught the refusal and gone on
            raise NotSymbolic(dec.failure) from raised
        if isinstance(raised, NotSymbolic):
            raise raised
        if raised is not None:
            raise NotSymbolic(f"the robogram raised {type(raised).__name__}: {raised}") from raised
        if not isinstance(result, tuple) or not all(
            isinstance(p, Point) and type(p.x) is Poly and type(p.y) is Poly for p in result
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
        cx = p.x._terms.get(mx, Fraction(0))  # type: ignore[attr-defined]
        cy = p.y._terms.get(my, Fraction(0))  # type: ignore[attr-defined]
        if cx != cy:
            return None
        coeffs.append(cx)
    for coord, axis in ((p.x, 0), (p.y, 1)):
        expected = {tuple(1 if i == 2 * j + axis else 0 for i in range(nvars)) for j in range(seen + 1)}
        if any(m not in expected for m in coord._terms):  # type: ignore[attr-defined]
            return None
    return coeffs


#: The exact inputs of the cross-check, by kind, and how many of each (the searches' kinds
#: of values: small integers, which make the degenerate branches frequent, coincident,
#: collinear and isosceles shapes, Q(sqrt3), large numerators and denominators, and a value
#: of another field, sqrt(2)).
CROSS_CHECK_KINDS = {
    "small": 30,
    "co-located": 12,
    "collinear": 12,
    "isosceles": 12,
    "sqrt3": 14,
    "large": 12,
    "sqrt2": 8,
}


def _small(rng: random.Random) -> Fraction:
    return Fraction(rng.randint(-3, 3))


def _fraction(rng: random.Random) -> Fraction:
    return Fraction(rng.randint(-6, 6), rng.randint(1, 3))


def _value(kind: str, rng: random.Random) -> Coefficient:
    if kind == "sqrt3":
        return exact(_fraction(rng)) + _fraction(rng) * SQRT3
    if kind == "sqrt2":
        return exact(_fraction(rng)) + _fraction(rng) * _sqrt2()
    if kind == "large":
        return Fraction(rng.randint(-(10**12), 10**12), rng.randint(1, 10**12))
    return _small(rng)


@functools.cache
def _sqrt2() -> Coefficient:
    from algorithms.algebraic import sqrt

    return sqrt(exact(2))


def _rotations() -> list[tuple[Coefficient, Coefficient]]:
    """(cos, sin) of the rotations by multiples of 60 and 90 degrees."""
    h = SQRT3 / 2
    half = Fraction(1, 2)
    return [(Fraction(1), Fraction(0)), (half, h), (-half, h), (Fraction(-1), Fraction(0)), (Fraction(0), Fraction(1))]


def _shape(kind: str, rng: random.Random, count: int) -> list[tuple[Coefficient, Coefficient]]:
    """``count`` points of the given kind; the robot's own point first."""
    if kind == "collinear":  # on a line through a point, along a rational or a 60-degree direction
        bx, by = _small(rng), _small(rng)
        dx, dy = rng.choice([(_small(rng), _small(rng)), (Fraction(1), SQRT3), (Fraction(1), Fraction(0))])
        ts = [_fraction(rng) for _ in range(count)]
        return [(bx + t * dx, by + t * dy) for t in ts]
    if kind == "isosceles":  # the others at one distance from the robot (rotated copies of one offset)
        ox, oy = _small(rng), _small(rng)
        vx, vy = _fraction(rng), _fraction(rng)
        pts: list[tuple[Coefficient, Coefficient]] = [(ox, oy)]
        for j in range(1, count):
            if j == count - 1 and count > 3 and rng.random() < 0.5:  # one robot elsewhere
                pts.append((_small(rng), _small(rng)))
                continue
            c, s_ = rng.choice(_rotations())
            mirrored = rng.random() < 0.3
            x, y = (vx, -vy) if mirrored else (vx, vy)
            pts.append((ox + c * x - s_ * y, oy + s_ * x + c * y))
        return pts
    pts = [(_value(kind, rng), _value(kind, rng)) for _ in range(count)]
    if kind == "co-located" and count > 1:  # one point onto another (the robot's own, or one it sees)
        i, j = rng.sample(range(count), 2)
        pts[i] = pts[j]
    return pts


def cross_inputs(nvars: int, seen: int, embedded: bool) -> list[tuple[str, list[Coefficient]]]:
    """The exact inputs the cross-check tries, each with its kind (deterministic): values
    of the ``nvars`` variables; without an embedding, the coordinates of the robot's own
    point and of the ``seen`` points it sees."""
    rng = random.Random(f"cross-check/{seen}/{nvars}/{embedded}")
    out: list[tuple[str, list[Coefficient]]] = []
    for kind, count in CROSS_CHECK_KINDS.items():
        if embedded and kind in ("collinear", "isosceles"):
            continue  # the embedding gives the inputs their shape
        for _ in range(count):
            if embedded:
                values = [_value(kind, rng) for _ in range(nvars)]
                if kind == "co-located" and nvars > 1:
                    i, j = rng.sample(range(nvars), 2)
                    values[i] = values[j]
            else:
                values = [c for p in _shape(kind, rng, seen + 1) for c in p]
            out.append((kind, values))
    return out


def cross_check(
    spec: AlgorithmSpec,
    variant: str | None,
    paths: list[Path],
    seen: int,
    embed: Embedding | None = None,
) -> None:
    """Run the robogram on exact inputs and compare with the path their values take: a
    robogram that computes differently on exact numbers than on polynomials (one that
    inspects the type of its coordinates, or decides on their hashes, say) is not
    followed, so no proof rests on it. The inputs (:func:`cross_inputs`) are of the kinds
    the searches draw: small integers (frequent degenerate branches), co-located,
    collinear and isosceles shapes, Q(sqrt3) values, large numerators and denominators,
    and values of another field (sqrt(2)); each input takes exactly one path."""
    nvars = 2 * (seen + 1) if embed is None else embed[0]
    symbols = [Poly.variable(j, nvars, None) for j in range(nvars)]
    inputs = _points(symbols, seen) if embed is None else embed[1](symbols)
    for kind, values in cross_inputs(nvars, seen, embed is not None):
        values = [exact(v) for v in values]
        exact_pts = [Point(p.x._value(values), p.y._value(values)) for p in inputs]  # type: ignore[attr-defined]
        taken = [p for p in paths if all(c.met(values) for c in p.conditions)]
        if len(taken) != 1:
            raise NotSymbolic(
                f"the robogram computes differently on exact numbers than on polynomial coordinates: "
                f"{len(taken)} of its paths hold for the {kind} input {_points_text(exact_pts)}"
            )
        try:
            real = tuple(spec.destinations(exact_pts[0], tuple(exact_pts[1:]), variant))
        except Exception as exc:  # a robogram that fails on numbers its paths follow
            raise NotSymbolic(
                f"the robogram computes differently on exact numbers than on polynomial coordinates: "
                f"it raised {type(exc).__name__} on the {kind} input {_points_text(exact_pts)}"
            ) from exc
        symbolic = tuple(Point(d.x._value(values), d.y._value(values)) for d in taken[0].destinations)  # type: ignore[attr-defined]
        if symbolic != real:
            raise NotSymbolic(
                f"the robogram computes differently on exact numbers than on polynomial coordinates: "
                f"on the {kind} input {_points_text(exact_pts)} it returns {_points_text(real)}, "
                f"its path {_points_text(symbolic)}"
            )


def _points_text(points: Sequence[object]) -> str:
    return ", ".join(
        f"({format_number(p.x)}, {format_number(p.y)})" if isinstance(p, Point) else repr(p) for p in points
    )
