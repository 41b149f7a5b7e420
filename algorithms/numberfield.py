"""Real number fields Q(theta), each embedded in the reals by a chosen root.

A field is the quotient Q[x]/(m) by an irreducible polynomial m together with one real
root theta of m, named by an isolating interval with rational ends. Its elements
(:class:`algorithms.algebraic.Algebraic`) are polynomials in theta of degree below
deg m, so a value is zero exactly when its polynomial is (m is irreducible).

Fields are built from *generators*: real algebraic numbers given by their minimal
polynomial over Q and an isolating interval. One generator gives Q(g) with theta = g;
several give the compositum Q(g1, ..., gk) through a primitive element
theta = g1 + c2*g2 + ... (the construction, :func:`compositum`, works in the tensor
algebra F1 (x) F2, where every step is exact linear algebra over Q).

Every decision is exact: a polynomial's irreducibility is FLINT's factorisation over Q,
an interval's root count is a Sturm sequence evaluated at rational points, and the sign
of an element is the sign of its polynomial at a rational point near theta, taken only
once the mean-value bound shows the distance to theta cannot change it.

>>> f = field_of([("s", parse_polynomial("x^2 - 2"), (Fraction(1), Fraction(2)))])
>>> f.degree, f.generator_names
(2, ('s',))
"""

from __future__ import annotations

import math
import re
from dataclasses import dataclass, field
from fractions import Fraction
from functools import lru_cache

from flint import fmpq, fmpq_mat, fmpq_poly

from algorithms.errors import FieldError, FieldSizeError, NumberFormatError

__all__ = [
    "MAX_COEFFICIENT_DIGITS",
    "MAX_DEGREE",
    "MAX_GENERATOR_DEGREE",
    "NumberField",
    "RATIONALS",
    "SQRT3_FIELD",
    "compositum",
    "count_roots",
    "field_of",
    "format_polynomial",
    "generator_field",
    "parse_polynomial",
]

#: Largest degree over Q of a field the toolkit builds or reads: a compositum costs linear
#: algebra in dimension deg F1 * deg F2, so this bounds the work a trace file can ask for.
MAX_DEGREE = 64
#: Largest degree of one generator's minimal polynomial in a field declaration.
MAX_GENERATOR_DEGREE = 32
#: Most decimal digits of one coefficient (numerator or denominator) of a minimal
#: polynomial or of an interval end in a field declaration.
MAX_COEFFICIENT_DIGITS = 200


def _fq(q: Fraction) -> fmpq:
    return fmpq(q.numerator, q.denominator)


def _frac(q: fmpq) -> Fraction:
    return Fraction(int(q.p), int(q.q))


# -- polynomials over Q: text form ---------------------------------------------------
_POLY_TERM = re.compile(
    r" *+(?P<sign>[+-])? *+(?:(?P<coef>[0-9]++(?: *+/ *+[0-9]++)?) *+(?P<star>\*)?)? *+"
    r"(?P<x>x(?: *+\^ *+(?P<exp>[0-9]++))?)? *+"
)


def parse_polynomial(text: object, what: str = "polynomial") -> fmpq_poly:
    """A polynomial in x with rational coefficients from its text, e.g. ``x^3 + x^2 - 1``
    or ``2*x^2 - 1/3``; never evaluates anything. Terms may repeat (they add up).

    >>> parse_polynomial("x^3 + x^2 - 1")
    x^3 + x^2 + (-1)
    """
    if not isinstance(text, str):
        raise NumberFormatError(f'a {what} must be a string such as "x^2 - 2", got {text!r:.60}')
    if len(text) > 20_000:
        raise NumberFormatError(f"{what} too long: {len(text)} characters (limit 20000)")
    coeffs: dict[int, Fraction] = {}
    pos, first = 0, True
    body = text.strip()
    if not body:
        raise NumberFormatError(f"empty {what}")
    while pos < len(body):
        m = _POLY_TERM.match(body, pos)
        if m is None or m.end() == pos or (not first and m["sign"] is None):
            raise NumberFormatError(f"not a {what} in x with rational coefficients: {_excerpt(text)}")
        if m["coef"] is None and m["x"] is None or (m["star"] and m["x"] is None):
            raise NumberFormatError(f"not a {what} in x with rational coefficients: {_excerpt(text)}")
        if m["coef"] is not None and m["x"] is not None and not m["star"]:
            raise NumberFormatError(f"write a product with '*' (2*x, not 2x) in {what} {_excerpt(text)}")
        coef = Fraction(1)
        if m["coef"] is not None:
            num, _, den = m["coef"].partition("/")
            if len(num.strip()) > MAX_COEFFICIENT_DIGITS or len(den.strip()) > MAX_COEFFICIENT_DIGITS:
                raise NumberFormatError(
                    f"a coefficient of {what} {_excerpt(text)} has more than {MAX_COEFFICIENT_DIGITS} digits"
                )
            d = int(den) if den else 1
            if not d:
                raise NumberFormatError(f"zero denominator in {what} {_excerpt(text)}")
            coef = Fraction(int(num), d)
        if m["sign"] == "-":
            coef = -coef
        exp = 0
        if m["x"] is not None:
            exp = 1 if m["exp"] is None else int(m["exp"][:6])
            if exp > MAX_DEGREE or len(m["exp"] or "") > 6:
                raise NumberFormatError(f"degree above {MAX_DEGREE} in {what} {_excerpt(text)}")
        coeffs[exp] = coeffs.get(exp, Fraction(0)) + coef
        pos, first = m.end(), False
    top = max(coeffs)
    return fmpq_poly([_fq(coeffs.get(k, Fraction(0))) for k in range(top + 1)])


def format_polynomial(p: fmpq_poly) -> str:
    """The text form :func:`parse_polynomial` reads, highest degree first.

    >>> format_polynomial(parse_polynomial("-1 + x^2 + x^3"))
    'x^3 + x^2 - 1'
    """
    terms = []
    for k in range(p.degree(), -1, -1):
        c = _frac(p.coeffs()[k])
        if not c:
            continue
        mag = abs(c)
        mono = "" if k == 0 else ("x" if k == 1 else f"x^{k}")
        body = str(mag) if not mono else (mono if mag == 1 else f"{mag}*{mono}")
        terms.append(("-" if c < 0 else "+", body))
    if not terms:
        return "0"
    head = ("-" if terms[0][0] == "-" else "") + terms[0][1]
    return head + "".join(f" {s} {b}" for s, b in terms[1:])


def _excerpt(text: str) -> str:
    return repr(text) if len(text) <= 60 else repr(text[:57] + "...")


# -- real roots, exactly ---------------------------------------------------------------
@lru_cache(maxsize=256)
def _sturm(key: tuple[fmpq, ...]) -> tuple[fmpq_poly, ...]:
    p = fmpq_poly(list(key))
    seq = [p, p.derivative()]
    while seq[-1].degree() > 0:
        seq.append(-(seq[-2] % seq[-1]))
    return tuple(s for s in seq if not s.is_zero())


def _variations(seq: tuple[fmpq_poly, ...], t: fmpq) -> int:
    signs = [s(t) for s in seq]
    nz = [v for v in signs if v != 0]
    return sum(1 for a, b in zip(nz, nz[1:], strict=False) if (a > 0) != (b > 0))


def count_roots(p: fmpq_poly, lo: Fraction, hi: Fraction) -> int:
    """The number of distinct real roots of the squarefree polynomial p in [lo, hi]
    (Sturm's theorem, evaluated at the two rational ends; a root at an end counts)."""
    if lo > hi:
        return 0
    seq = _sturm(tuple(p.coeffs()))
    a, b = _fq(lo), _fq(hi)
    n = _variations(seq, a) - _variations(seq, b)
    return n + (1 if p(a) == 0 else 0)


def _root_index(p: fmpq_poly, lo: Fraction, hi: Fraction) -> int:
    """0-based rank, in increasing order, of the one root of p in [lo, hi]."""
    bound = _cauchy_bound(p)
    return count_roots(p, -bound, lo) - (1 if p(_fq(lo)) == 0 else 0)


def _cauchy_bound(p: fmpq_poly) -> Fraction:
    cs = [_frac(c) for c in p.coeffs()]
    lead = abs(cs[-1])
    return 1 + max(abs(c) for c in cs[:-1]) / lead if len(cs) > 1 else Fraction(1)


def _bisect(p: fmpq_poly, lo: Fraction, hi: Fraction) -> tuple[Fraction, Fraction]:
    """Halve an interval holding exactly one root of p (a sign change or a root at an end)."""
    mid = (lo + hi) / 2
    vm = p(_fq(mid))
    if vm == 0:
        return mid, mid
    vl = p(_fq(lo))
    if vl == 0:
        return lo, lo
    return (lo, mid) if (vl > 0) != (vm > 0) else (mid, hi)


def _isolate(p: fmpq_poly, lo: Fraction, hi: Fraction) -> tuple[Fraction, Fraction]:
    """An interval inside [lo, hi] where p changes sign across its one root there (or a
    degenerate interval at a rational root), so that bisection keeps the root."""
    while True:
        if p(_fq(lo)) == 0:
            return lo, lo
        if p(_fq(hi)) == 0:
            return hi, hi
        if (p(_fq(lo)) > 0) != (p(_fq(hi)) > 0):
            return lo, hi
        # an even number of sign changes cannot hold one simple root: never for squarefree p
        raise FieldError("internal: an isolating interval without a sign change")


# -- the fields -------------------------------------------------------------------------
@dataclass(eq=False, slots=True)
class NumberField:
    """Q(theta) for a real root theta of the irreducible monic polynomial ``modulus``.

    ``key`` (the modulus's coefficients and the rank of theta among its real roots)
    decides identity: two fields with one key are one field, whatever their generator
    names. ``generators`` names the numbers the field was made from, each as the
    polynomial in theta it equals; elements are printed in those names.
    """

    modulus: fmpq_poly
    lo: Fraction
    hi: Fraction
    generators: tuple[tuple[str, fmpq_poly], ...]
    #: For each generator name: its monic minimal polynomial over Q and an interval
    #: isolating it, as declared (what a trace file writes to declare the field).
    origins: tuple[tuple[str, fmpq_poly, Fraction, Fraction], ...] = ()
    key: tuple[tuple[Fraction, ...], int] = field(init=False)
    _levels: list[tuple[Fraction, Fraction]] = field(init=False, repr=False)
    _points: list[tuple[fmpq, fmpq, fmpq]] = field(init=False, repr=False)
    #: True for Q(sqrt3) with theta = +sqrt3, whose elements are held as QSqrt3.
    is_sqrt3: bool = field(init=False, repr=False)
    _traces: list[fmpq] | None = field(init=False, repr=False, default=None)
    _basis: tuple[tuple[tuple[int, ...], ...], fmpq_mat] | None = field(init=False, repr=False, default=None)

    def __post_init__(self) -> None:
        self.key = (tuple(_frac(c) for c in self.modulus.coeffs()), _root_index(self.modulus, self.lo, self.hi))
        self._levels = [_isolate(self.modulus, self.lo, self.hi)]
        self._points = []
        self.is_sqrt3 = self.key == ((Fraction(-3), Fraction(0), Fraction(1)), 1)

    def power_traces(self) -> list[fmpq]:
        """Tr(theta^k) for k < degree: the power sums of the modulus's roots (Newton's
        identities), so that the trace of an element is a dot product with its coefficients."""
        if self._traces is None:
            n = self.degree
            a = list(self.modulus.coeffs())  # monic: a[n] = 1
            p = [fmpq(n)]
            for k in range(1, n):
                s = fmpq(k) * a[n - k]
                for i in range(1, k):
                    s += a[n - i] * p[k - i]
                p.append(-s)
            self._traces = p
        return self._traces

    def point(self, level: int) -> tuple[fmpq, fmpq, fmpq]:
        """(t, w, m) for theta's interval at ``level``: its midpoint, half its width and
        the largest absolute value in it, as FLINT rationals (what a sign test needs)."""
        while len(self._points) <= level:
            lo, hi = self.interval(len(self._points))
            self._points.append(
                (
                    fmpq(((lo + hi) / 2).numerator, ((lo + hi) / 2).denominator),
                    fmpq(((hi - lo) / 2).numerator, ((hi - lo) / 2).denominator),
                    fmpq(max(abs(lo), abs(hi)).numerator, max(abs(lo), abs(hi)).denominator),
                )
            )
        return self._points[level]

    def __eq__(self, other: object) -> bool:
        return isinstance(other, NumberField) and self.key == other.key

    def __hash__(self) -> int:
        return hash(self.key)

    @property
    def degree(self) -> int:
        return int(self.modulus.degree())

    @property
    def generator_names(self) -> tuple[str, ...]:
        return tuple(n for n, _ in self.generators)

    def generator(self, name: str) -> fmpq_poly:
        for n, g in self.generators:
            if n == name:
                return g
        raise FieldError(f"the field {self.describe()} has no generator {name!r}")

    def describe(self) -> str:
        """Q(g1, g2, ...) with each generator's minimal polynomial, for messages."""
        return "Q(" + ", ".join(self.generator_names) + ")" if self.generators else "Q"

    # -- enclosures of theta ------------------------------------------------------
    def interval(self, level: int) -> tuple[Fraction, Fraction]:
        """A rational interval holding theta, of width at most 2^-(32 * 2^level) times the
        first one's (or a point, if theta is rational)."""
        while len(self._levels) <= level:
            lo, hi = self._levels[-1]
            first_lo, first_hi = self._levels[0]
            target = (first_hi - first_lo) / 2 ** (32 * 2 ** len(self._levels))
            while hi - lo > target:
                lo, hi = _bisect(self.modulus, lo, hi)
            self._levels.append((lo, hi))
        return self._levels[level]

    # -- the printing basis -----------------------------------------------------------
    def monomial_basis(self) -> tuple[tuple[tuple[int, ...], ...], fmpq_mat]:
        """Monomials in the generators (exponent tuples) forming a basis of the field
        over Q, and the matrix taking an element's coordinates in powers of theta to its
        coordinates in those monomials."""
        if self._basis is None:
            self._basis = _monomial_basis(self)
        return self._basis

    def reduce(self, p: fmpq_poly) -> fmpq_poly:
        return p % self.modulus if p.degree() >= self.modulus.degree() else p

    def power(self, g: fmpq_poly, e: int) -> fmpq_poly:
        result = fmpq_poly([1])
        base = g
        while e:
            if e & 1:
                result = self.reduce(result * base)
            base = self.reduce(base * base)
            e >>= 1
        return result


def _coords(f: NumberField, p: fmpq_poly) -> list[fmpq]:
    cs = list(p.coeffs())
    return cs + [fmpq(0)] * (f.degree - len(cs))


_PRIME = (1 << 61) - 1  # a Mersenne prime: the rank tests of the printing basis work modulo it


def _monomial_basis(f: NumberField) -> tuple[tuple[tuple[int, ...], ...], fmpq_mat]:
    n, k = f.degree, len(f.generators)
    gens = [g for _, g in f.generators]
    powers: list[dict[int, fmpq_poly]] = [{0: fmpq_poly([1])} for _ in gens]
    # exponent vectors lexicographically from the last generator, so Q(a)(b) prints as a
    # tower: 1, a, a^2, b, a*b, ...; the basis is made of the first ones that are linearly
    # independent modulo a fixed prime (independent mod p implies independent over Q, so
    # the choice is a basis, and the same one on every machine).
    candidates = sorted(_exponents(k, n), key=lambda e: tuple(reversed(e)))
    chosen: list[tuple[int, ...]] = []
    rows: list[list[fmpq]] = []
    echelon: list[tuple[int, list[int]]] = []
    for e in candidates:
        if len(chosen) == n:
            break
        value = fmpq_poly([1])
        for i, (g, ei) in enumerate(zip(gens, e, strict=True)):
            if ei:
                if ei not in powers[i]:
                    powers[i][ei] = f.power(g, ei)
                value = f.reduce(value * powers[i][ei])
        coords = _coords(f, value)
        residues = [_mod(c) for c in coords]
        if None in residues:
            continue  # a denominator divisible by the prime: leave this monomial out
        v = [r for r in residues if r is not None]
        for pivot, row in echelon:
            c = v[pivot]
            if c:
                v = [(a - c * b) % _PRIME for a, b in zip(v, row, strict=True)]
        lead = next((j for j, c in enumerate(v) if c), None)
        if lead is None:
            continue
        inv = pow(v[lead], -1, _PRIME)
        echelon.append((lead, [c * inv % _PRIME for c in v]))
        chosen.append(e)
        rows.append(coords)
    if len(chosen) != n:
        raise FieldError(f"the generators {', '.join(f.generator_names)} do not generate the field")
    # columns: monomial values in theta coordinates; to_mono maps theta coords -> monomial coords
    values = fmpq_mat(n, n, [rows[j][i] for i in range(n) for j in range(n)])
    return tuple(chosen), values.inv()


def _mod(c: fmpq) -> int | None:
    d = int(c.q) % _PRIME
    return None if not d else int(c.p) * pow(d, -1, _PRIME) % _PRIME


def _exponents(k: int, limit: int) -> list[tuple[int, ...]]:
    if k == 0:
        return [()]
    out: list[tuple[int, ...]] = []

    def walk(prefix: tuple[int, ...], left: int) -> None:
        if len(prefix) == k:
            out.append(prefix)
            return
        for e in range(limit):
            if math.prod(x + 1 for x in prefix) * (e + 1) > left:
                break
            walk(prefix + (e,), left)

    walk((), limit)
    return out


_FIELDS: dict[tuple[object, ...], NumberField] = {}


def _presentation(f: NumberField) -> tuple[object, ...]:
    """The field's key, each generator's name and value, and each declared origin: what makes
    two field objects interchangeable, so what a file written from either would declare
    does not depend on which one was made first in the process."""
    return (
        f.key,
        tuple((name, tuple(_frac(c) for c in g.coeffs())) for name, g in f.generators),
        tuple((name, tuple(_frac(c) for c in p.coeffs()), lo, hi) for name, p, lo, hi in f.origins),
    )


def _intern(f: NumberField) -> NumberField:
    """One object per field and presentation (:func:`_presentation`)."""
    return _FIELDS.setdefault(_presentation(f), f)


def _short(x: object) -> str:
    text = x if isinstance(x, str) else format_polynomial(x) if isinstance(x, fmpq_poly) else str(x)
    return text if len(text) <= 40 else f"{text[:18]}...{text[-18:]}"


def _checked_generator(name: str, poly: fmpq_poly, interval: tuple[Fraction, Fraction]) -> NumberField:
    if poly.degree() < 1:
        raise FieldError(f"generator {name!r}: its minimal polynomial {_short(poly)} is constant")
    if poly.degree() > MAX_GENERATOR_DEGREE:
        raise FieldSizeError(f"generator {name!r}: degree {poly.degree()} is above the limit {MAX_GENERATOR_DEGREE}")
    lo, hi = interval
    if lo > hi:
        raise FieldError(f"generator {name!r}: the interval [{_short(lo)}, {_short(hi)}] is empty")
    _, factors = poly.factor()
    if len(factors) != 1 or factors[0][1] != 1:
        raise FieldError(f"generator {name!r}: {_short(poly)} is reducible over Q")
    monic = poly / poly.leading_coefficient()
    n = count_roots(monic, lo, hi)
    if n != 1:
        what = "no real root" if n == 0 else f"{n} real roots"
        raise FieldError(
            f"generator {name!r}: the interval [{_short(lo)}, {_short(hi)}] holds {what} of {_short(poly)}, "
            "not exactly one"
        )
    return _intern(NumberField(monic, lo, hi, ((name, fmpq_poly([0, 1])),), ((name, monic, lo, hi),)))


def generator_field(name: str, poly: fmpq_poly, interval: tuple[Fraction, Fraction]) -> NumberField:
    """Q(g) for the one root g of ``poly`` in ``interval``, with g named ``name``.
    Refuses a reducible polynomial and an interval that isolates no root or several."""
    return _checked_generator(name, poly, interval)


#: Q itself (theta = 0).
RATIONALS = _intern(NumberField(fmpq_poly([0, 1]), Fraction(0), Fraction(0), ()))
#: Q(sqrt3), whose elements are held as :class:`algorithms.field.QSqrt3` instead.
SQRT3_FIELD = generator_field("sqrt(3)", fmpq_poly([-3, 0, 1]), (Fraction(1), Fraction(2)))


def field_of(generators: list[tuple[str, fmpq_poly, tuple[Fraction, Fraction]]]) -> NumberField:
    """Q(g1, ..., gk) of the named generators, in that order (each a real root of its
    minimal polynomial, picked by its interval)."""
    names = [n for n, _, _ in generators]
    if len(set(names)) != len(names):
        raise FieldError(f"generator names repeat: {', '.join(names)}")
    f = RATIONALS
    for name, poly, interval in generators:
        f = compositum(f, generator_field(name, poly, interval))[0]
    return f


@dataclass(frozen=True, slots=True)
class Embedding:
    """Where a field's theta goes in a bigger field (a polynomial in the bigger theta)."""

    source: NumberField
    target: NumberField
    image: fmpq_poly
    is_identity: bool = field(init=False)

    def __post_init__(self) -> None:
        object.__setattr__(self, "is_identity", self.image == fmpq_poly([0, 1]))

    def __call__(self, p: fmpq_poly) -> fmpq_poly:
        """The image of the element p(theta_source) as a polynomial in theta_target."""
        if p.degree() <= 0 or self.is_identity:
            return p
        cs = p.coeffs()
        if len(cs) == 2:  # a + b*theta: one scaling, no reduction (a QSqrt3 value, say)
            return self.image * cs[1] + cs[0]
        out = fmpq_poly([0])
        for c in reversed(cs):  # Horner in the target field
            out = self.target.reduce(out * self.image) + c
        return out


def _companion(p: fmpq_poly) -> list[list[fmpq]]:
    n = p.degree()
    cs = p.coeffs()
    m = [[fmpq(0)] * n for _ in range(n)]
    for i in range(1, n):
        m[i][i - 1] = fmpq(1)
    for i in range(n):
        m[i][n - 1] = -cs[i]
    return m


_COMPOSITA: dict[tuple[int, int], tuple[NumberField, NumberField, tuple[NumberField, Embedding, Embedding]]] = {}
_COMPOSITA_BY_KEY: dict[tuple[object, ...], tuple[NumberField, Embedding, Embedding]] = {}


def compositum(f1: NumberField, f2: NumberField) -> tuple[NumberField, Embedding, Embedding]:
    """The smallest field holding both, with the two embeddings. When one field already
    holds the other, that field is returned (with the other's generator names added).

    The primitive element is theta1 + c*theta2 for the first c in 1, -1, 2, -2, ... whose
    characteristic polynomial on F1 (x) F2 is squarefree; the factor that vanishes at the
    real value of theta1 + c*theta2 is found by Sturm counts on shrinking intervals.
    """
    hit = _COMPOSITA.get((id(f1), id(f2)))
    if hit is not None and hit[0] is f1 and hit[1] is f2:
        return hit[2]
    ck = (_presentation(f1), _presentation(f2))
    result = _COMPOSITA_BY_KEY.get(ck)
    if result is None:
        result = _compositum(f1, f2)
        _COMPOSITA_BY_KEY[ck] = result
    _COMPOSITA[(id(f1), id(f2))] = (f1, f2, result)  # the pair is held, so ids stay theirs
    return result


def _identity(f: NumberField, target: NumberField | None = None) -> Embedding:
    return Embedding(f, target or f, fmpq_poly([0, 1]))


def _rational_embedding(target: NumberField) -> Embedding:
    return Embedding(RATIONALS, target, fmpq_poly([0]))


_AUTO_NAME = re.compile(r"r[0-9]+")


def _merge_names(base: NumberField, extra: NumberField, extra_in_base: Embedding) -> NumberField:
    """``base`` with the generators of ``extra`` (a subfield, through the embedding) added.

    A name both use for the same number is kept once. Two different numbers under one
    name is an error, except for the names ``r1``, ``r2``, ... that :func:`algorithms.sqrt`
    gives the roots it adjoins: the second one is renamed to the first free such name.
    """
    gens = list(base.generators)
    origins = list(base.origins)
    taken = set(base.generator_names)
    extra_origins = {o[0]: o for o in extra.origins}
    for name, g in extra.generators:
        image = extra_in_base(g)
        if name in taken:
            if dict(gens)[name] == image:
                continue
            if not _AUTO_NAME.fullmatch(name):
                raise FieldError(f"two different numbers are both named {name!r}; rename one of the generators")
            k = 1
            while f"r{k}" in taken:
                k += 1
            new_name = f"r{k}"
        else:
            new_name = name
        taken.add(new_name)
        gens.append((new_name, image))
        if name in extra_origins:
            _, poly, lo, hi = extra_origins[name]
            origins.append((new_name, poly, lo, hi))
    if len(gens) == len(base.generators):
        return base
    return _intern(NumberField(base.modulus, base.lo, base.hi, tuple(gens), tuple(origins)))


def _origin_key(origin: tuple[str, fmpq_poly, Fraction, Fraction]) -> tuple[object, ...]:
    name, poly, lo, hi = origin
    return (name, tuple(_frac(c) for c in poly.coeffs()), _root_index(poly, lo, hi))


def _by_names(small: NumberField, big: NumberField) -> Embedding | None:
    """The embedding of ``small`` into ``big`` when every generator of ``small`` is one of
    ``big``'s (the same name for the same number: same minimal polynomial, same root), or
    None. theta_small is written in its own generators (its printing basis), each replaced
    by its value in ``big``; the image is checked to be a root of small's modulus."""
    if not small.origins or len(small.origins) != len(small.generators):
        return None
    # a generator of big for each of small's: the same number (minimal polynomial and root),
    # whatever its name
    theirs = {_origin_key(o)[1:]: o[0] for o in big.origins}
    values = {}
    for o in small.origins:
        name = theirs.get(_origin_key(o)[1:])
        if name is None or name not in big.generator_names:
            return None
        values[o[0]] = big.generator(name)
    if set(values) != set(small.generator_names):
        return None
    monomials, to_mono = small.monomial_basis()
    n = small.degree
    theta = fmpq_mat(n, 1, _coords(small, fmpq_poly([0, 1])))
    coords = to_mono * theta
    image = fmpq_poly([0])
    for j, e in enumerate(monomials):
        c = coords[j, 0]
        if c == 0:
            continue
        term = fmpq_poly([c])
        for name, ei in zip(small.generator_names, e, strict=True):
            if ei:
                term = big.reduce(term * big.power(values[name], ei))
        image += term
    image = big.reduce(image)
    check = fmpq_poly([0])
    for c in reversed(small.modulus.coeffs()):
        check = big.reduce(check * image) + c
    return Embedding(small, big, image) if check.is_zero() else None


def _compositum(f1: NumberField, f2: NumberField) -> tuple[NumberField, Embedding, Embedding]:
    if f2.degree == 1:
        merged = _merge_names(f1, f2, _rational_embedding(f1))
        return merged, _identity(f1, merged), Embedding(f2, merged, fmpq_poly([0]))
    if f1.degree == 1:
        merged = _merge_names(f2, f1, _rational_embedding(f2))
        return merged, Embedding(f1, merged, fmpq_poly([0])), _identity(f2, merged)
    if f1 == f2:
        merged = _merge_names(f1, f2, _identity(f2, f1))
        return merged, _identity(f1, merged), _identity(f2, merged)
    inside = _by_names(f2, f1)
    if inside is not None:
        merged = _merge_names(f1, f2, inside)
        return merged, _identity(f1, merged), Embedding(f2, merged, inside.image)
    inside = _by_names(f1, f2)
    if inside is not None:
        merged = _merge_names(f2, f1, inside)
        return merged, Embedding(f1, merged, inside.image), _identity(f2, merged)
    n1, n2 = f1.degree, f2.degree
    if n1 * n2 > MAX_DEGREE:
        raise FieldSizeError(
            f"combining {f1.describe()} (degree {n1}) and {f2.describe()} (degree {n2}) needs linear algebra "
            f"in dimension {n1 * n2}, above the limit {MAX_DEGREE}"
        )
    d = n1 * n2
    c1, c2 = _companion(f1.modulus), _companion(f2.modulus)
    # multiplication by theta1 and by theta2 on the basis theta1^i theta2^j (index i*n2 + j)
    zero = fmpq(0)
    mu = [[c1[a][b] if j == jj else zero for b in range(n1) for jj in range(n2)] for a in range(n1) for j in range(n2)]
    mv = [[c2[j][jj] if a == b else zero for b in range(n1) for jj in range(n2)] for a in range(n1) for j in range(n2)]
    for c in (1, -1, 2, -2, 3, -3, 4, -4, 5, -5, 6, -6, 7, -7):
        m = fmpq_mat(d, d, [mu[r][s] + c * mv[r][s] for r in range(d) for s in range(d)])
        chi = m.charpoly()
        if chi.gcd(chi.derivative()).degree() == 0:
            break
    else:  # pragma: no cover - some c in any 2*d + 1 values works
        raise FieldError("internal: no primitive element found")
    factor, lo, hi = _real_factor(chi, f1, f2, c)
    if factor.degree() > MAX_DEGREE:
        raise FieldSizeError(
            f"combining {f1.describe()} and {f2.describe()} needs a field of degree {factor.degree()}, "
            f"above the limit {MAX_DEGREE}"
        )
    # powers of theta = theta1 + c*theta2 applied to 1, as columns: the Krylov matrix
    cols = []
    v = fmpq_mat(d, 1, [fmpq(1)] + [fmpq(0)] * (d - 1))
    for _ in range(d):
        cols.append([v[r, 0] for r in range(d)])
        v = m * v
    krylov = fmpq_mat(d, d, [cols[s][r] for r in range(d) for s in range(d)])
    e_u = fmpq_mat(d, 1, [fmpq(1) if r == n2 else fmpq(0) for r in range(d)])  # theta1
    e_v = fmpq_mat(d, 1, [fmpq(1) if r == 1 else fmpq(0) for r in range(d)])  # theta2
    su, sv = krylov.solve(e_u), krylov.solve(e_v)
    u_poly = fmpq_poly([su[r, 0] for r in range(d)]) % factor
    v_poly = fmpq_poly([sv[r, 0] for r in range(d)]) % factor
    if factor.degree() == n1:
        return _absorbed(f1, f2, factor, lo, hi, u_poly, v_poly, first=True)
    if factor.degree() == n2:
        return _absorbed(f2, f1, factor, lo, hi, v_poly, u_poly, first=False)
    bare = NumberField(factor, lo, hi, ())
    e1 = Embedding(f1, bare, u_poly)
    gens = [(n, e1(g)) for n, g in f1.generators]
    big = _intern(NumberField(factor, lo, hi, tuple(gens), f1.origins))
    merged = _merge_names(big, f2, Embedding(f2, big, v_poly))
    return merged, Embedding(f1, merged, u_poly), Embedding(f2, merged, v_poly)


def _absorbed(
    big: NumberField,
    small: NumberField,
    factor: fmpq_poly,
    lo: Fraction,
    hi: Fraction,
    big_poly: fmpq_poly,
    small_poly: fmpq_poly,
    first: bool,
) -> tuple[NumberField, Embedding, Embedding]:
    """The compositum is ``big`` itself: write ``small``'s theta in ``big``'s theta."""
    n = big.degree
    k = NumberField(factor, lo, hi, ())
    # coordinates (in powers of the new theta) of big_theta^i, i < n, as columns
    powers, cur = [], fmpq_poly([1])
    for _ in range(n):
        powers.append(_coords(k, cur))
        cur = k.reduce(cur * big_poly)
    mat = fmpq_mat(n, n, [powers[j][i] for i in range(n) for j in range(n)])
    target = fmpq_mat(n, 1, _coords(k, small_poly))
    sol = mat.solve(target)
    image = fmpq_poly([sol[i, 0] for i in range(n)])
    into_big = Embedding(small, big, image)
    merged = _merge_names(big, small, into_big)
    e_big, e_small = _identity(big, merged), Embedding(small, merged, image)
    return (merged, e_big, e_small) if first else (merged, e_small, e_big)


def _real_factor(chi: fmpq_poly, f1: NumberField, f2: NumberField, c: int) -> tuple[fmpq_poly, Fraction, Fraction]:
    """The monic irreducible factor of chi with theta1 + c*theta2 as a root, and an
    interval isolating that root among the factor's roots."""
    _, factors = chi.factor()
    polys = [p / p.leading_coefficient() for p, _ in factors]
    level = 0
    while True:
        a_lo, a_hi = f1.interval(level)
        b_lo, b_hi = f2.interval(level)
        lo, hi = (a_lo + c * b_lo, a_hi + c * b_hi) if c > 0 else (a_lo + c * b_hi, a_hi + c * b_lo)
        live = [p for p in polys if count_roots(p, lo, hi) > 0]
        if len(live) == 1 and count_roots(live[0], lo, hi) == 1:
            return live[0], lo, hi
        if not live:  # pragma: no cover - the enclosure always holds the value
            raise FieldError("internal: the primitive element's value is a root of no factor")
        level += 1
        if level > 12:  # pragma: no cover - distinct roots separate long before 2^-130000
            raise FieldError("internal: could not separate the roots of a primitive element")
