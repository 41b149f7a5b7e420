"""Text forms of real algebraic numbers: polynomials in named generators.

A number is a sum of terms, each an integer or a product of integers and generators
(with ``^`` powers), optionally divided by integers: ``1/2 + 3*s^2 - s*sqrt(3)/4``.
Generator names are identifiers (``s``, ``c2``) declared with their minimal polynomial
and interval (a trace's ``field``, :func:`declare`), or ``sqrt(n)`` for a positive
integer n, which needs no declaration (the positive root of x^2 - n). The parser is a
strict tokenizer and never evaluates text as code; the printer writes the canonical form
(the monomials of the field's printing basis, reduced fractions), which it reads back.

>>> from fractions import Fraction
>>> names = declare([("s", "x^3 + x^2 - 1", ("3/4", "1"))])
>>> s = parse_algebraic("s", names)
>>> str(s ** 3)
'1 - s^2'
>>> parse_algebraic(format_algebraic(s / 2 + 1), names) == s / 2 + 1
True
"""

from __future__ import annotations

import re
from collections.abc import Mapping, Sequence
from fractions import Fraction

from flint import fmpq, fmpq_mat

from algorithms.algebraic import Algebraic, element, field_and_poly, sqrt
from algorithms.errors import NumberFormatError
from algorithms.field import MAX_NUMBER_CHARS, QSqrt3, format_number
from algorithms.numberfield import (
    MAX_COEFFICIENT_DIGITS,
    MAX_DEGREE,
    NumberField,
    field_of,
    format_polynomial,
    parse_polynomial,
)

__all__ = [
    "canonical_text",
    "declare",
    "declaration_of",
    "format_algebraic",
    "parse_algebraic",
    "parse_interval_end",
    "NAME",
]

#: A generator's name: an identifier, or sqrt(n) for a positive integer n.
NAME = re.compile(r"[A-Za-z_][A-Za-z0-9_]{0,31}|sqrt\([1-9][0-9]{0,30}\)")

_TOKEN = re.compile(
    r"\s*+(?:(?P<int>[0-9]++)|(?P<sqrt>sqrt\(\s*+(?P<rad>[0-9]++)\s*+\))|(?P<name>[A-Za-z_][A-Za-z0-9_]*+)"
    r"|(?P<op>[-+*/^]))"
)


def _excerpt(text: str) -> str:
    return repr(text) if len(text) <= 60 else repr(text[:57] + "...")


def _tokens(text: str) -> list[tuple[str, str]]:
    out: list[tuple[str, str]] = []
    pos, end = 0, len(text.rstrip())
    while pos < end:
        m = _TOKEN.match(text, pos)
        if m is None:
            raise NumberFormatError(f"unexpected character {text[pos:].lstrip()[:1]!r} in number {_excerpt(text)}")
        if m["sqrt"] is not None:
            out.append(("sqrt", m["rad"]))
        else:
            kind = str(m.lastgroup)
            out.append((kind, m[kind]))
        pos = m.end()
    return out


def _integer(digits: str, text: str) -> int:
    if len(digits) > MAX_NUMBER_CHARS:
        raise NumberFormatError(f"number too long: {len(text)} characters (limit {MAX_NUMBER_CHARS})")
    from gmpy2 import mpz

    return int(mpz(digits))


def parse_algebraic(text: object, names: Mapping[str, object] | None = None) -> QSqrt3 | Algebraic:
    """The exact value of ``text``, a polynomial in the generators ``names`` maps to their
    values (``sqrt(n)`` needs no entry); raises NumberFormatError on anything else."""
    if not isinstance(text, str):
        raise NumberFormatError(
            f'a number must be a string such as "1/2 + s*sqrt(3)", got {text!r:.60} of type {type(text).__name__}'
        )
    if len(text) > MAX_NUMBER_CHARS:
        raise NumberFormatError(f"number too long: {len(text)} characters (limit {MAX_NUMBER_CHARS})")
    names = names or {}
    toks = _tokens(text)
    if not toks:
        raise NumberFormatError(f"empty number {_excerpt(text)}")
    total: object = Fraction(0)
    i, sign = 0, 1
    if toks[0] == ("op", "-"):
        sign, i = -1, 1
    elif toks[0] == ("op", "+"):
        raise NumberFormatError(f"a number does not start with '+': {_excerpt(text)}")
    while True:
        value, i = _term(toks, i, names, text)
        total = total + value if sign > 0 else total - value  # type: ignore[operator]
        if i == len(toks):
            break
        kind, op = toks[i]
        if kind != "op" or op not in "+-":
            raise NumberFormatError(f"expected '+' or '-' in number {_excerpt(text)}")
        sign, i = (1 if op == "+" else -1), i + 1
    return total if type(total) in (QSqrt3, Algebraic) else QSqrt3(total)  # type: ignore[arg-type, return-value]


def _term(toks: list[tuple[str, str]], i: int, names: Mapping[str, object], text: str) -> tuple[object, int]:
    value: object = Fraction(1)
    expect_item = True
    while i < len(toks):
        kind, tok = toks[i]
        if expect_item:
            if kind == "int":
                value = value * _integer(tok, text)  # type: ignore[operator]
                i += 1
            elif kind in ("name", "sqrt"):
                base = _generator(kind, tok, names, text)
                i += 1
                if i < len(toks) and toks[i] == ("op", "^"):
                    k = int(toks[i + 1][1]) if i + 1 < len(toks) and toks[i + 1][0] == "int" else -1
                    if not 0 <= k <= MAX_DEGREE or len(toks[i + 1][1]) > 3:
                        raise NumberFormatError(
                            f"a power is written name^k with 0 <= k <= {MAX_DEGREE}: {_excerpt(text)}"
                        )
                    base = base**k  # type: ignore[operator]
                    i += 2
                value = value * base  # type: ignore[operator]
            else:
                raise NumberFormatError(f"expected a number or a generator in {_excerpt(text)}")
            expect_item = False
            continue
        if kind == "op" and tok == "*":
            expect_item, i = True, i + 1
        elif kind == "op" and tok == "/":
            if i + 1 >= len(toks) or toks[i + 1][0] != "int":
                raise NumberFormatError(f"'/' must be followed by a positive integer in {_excerpt(text)}")
            d = _integer(toks[i + 1][1], text)
            if not d:
                raise NumberFormatError(f"division by zero in number {_excerpt(text)}")
            value = value / d  # type: ignore[operator]
            i += 2
        else:
            break
    if expect_item:
        raise NumberFormatError(f"incomplete number {_excerpt(text)}")
    return value, i


def _generator(kind: str, tok: str, names: Mapping[str, object], text: str) -> object:
    if kind == "sqrt":
        label = f"sqrt({int(tok)})" if len(tok) <= 31 else None
        if label is None or int(tok) == 0:
            raise NumberFormatError(f"sqrt(n) needs a positive integer n of at most 31 digits: {_excerpt(text)}")
        return names[label] if label in names else sqrt(int(tok))
    if tok not in names:
        known = ", ".join(sorted(names)) or "none declared"
        raise NumberFormatError(f"unknown generator {tok!r} in number {_excerpt(text)} (generators: {known})")
    return names[tok]


# -- printing -----------------------------------------------------------------------
def format_algebraic(x: object) -> str:
    """The canonical text of an exact value: :func:`algorithms.field.format_number` for a
    QSqrt3 or rational; for an Algebraic, its coordinates in the field's printing basis."""
    if type(x) is not Algebraic:
        return format_number(x)  # type: ignore[arg-type]
    f = x.field
    monomials, to_mono = f.monomial_basis()
    n = f.degree
    cs = list(x.poly.coeffs()) + [fmpq(0)] * (n - x.poly.degree() - 1)
    coords = to_mono * fmpq_mat(n, 1, cs)
    names = f.generator_names
    terms: list[tuple[int, str]] = []
    for k, e in enumerate(monomials):
        c = coords[k, 0]
        if c == 0:
            continue
        q = Fraction(int(c.p), int(c.q))
        mono = "*".join(nm if ei == 1 else f"{nm}^{ei}" for nm, ei in zip(names, e, strict=True) if ei)
        mag = abs(q)
        mag_text = f"{mag.numerator}" if mag.denominator == 1 else f"{mag.numerator}/{mag.denominator}"
        if not mono:
            body = mag_text
        elif mag == 1:
            body = mono
        else:
            body = f"{mag_text}*{mono}"
        terms.append((-1 if q < 0 else 1, body))
    head = ("-" if terms[0][0] < 0 else "") + terms[0][1]
    return head + "".join(f" {'-' if s < 0 else '+'} {b}" for s, b in terms[1:])


def canonical_text(x: object) -> str:
    """A text of the value alone, the same whatever field holds it or how that field's
    generators were named or ordered: format_number for a QSqrt3 or rational, otherwise
    ``<minimal polynomial>#<k>`` for the k-th real root (from 0, increasing) of the minimal
    polynomial over Q. For canonical forms and file names, not for reading back."""
    if type(x) is not Algebraic:
        return format_number(x)  # type: ignore[arg-type]
    from algorithms.algebraic import enclosure
    from algorithms.numberfield import _root_index, count_roots

    mp = x.minimal_polynomial()
    bits = 16
    while True:
        lo, hi = enclosure(x, bits)
        if count_roots(mp, lo, hi) == 1:
            return f"{format_polynomial(mp)}#{_root_index(mp, lo, hi)}"
        bits *= 2


# -- declarations -------------------------------------------------------------------
def parse_interval_end(text: object, what: str) -> Fraction:
    """A rational interval end: an integer, p/q, or a decimal such as -0.75."""
    if (
        isinstance(text, str)
        and re.fullmatch(r"-?[0-9]+(?:/[0-9]+|\.[0-9]+)?", text[:1000])
        and any(len(part) > MAX_COEFFICIENT_DIGITS for part in re.split(r"[-/.]", text))
    ):
        raise NumberFormatError(f"{what} has a part of more than {MAX_COEFFICIENT_DIGITS} digits")
    if not isinstance(text, str) or not re.fullmatch(r"-?[0-9]{1,200}(?:/[0-9]{1,200}|\.[0-9]{1,200})?", text):
        raise NumberFormatError(f'{what} must be a rational such as "3/4" or "0.75", got {_excerpt(repr(text))}')
    q = Fraction(text)  # the pattern above admits only integers, p/q and decimals
    return q


def declare(generators: Sequence[tuple[str, str, tuple[str, str]]]) -> dict[str, object]:
    """The values of declared generators, (name, minimal polynomial, (lo, hi)) as text
    each, keyed by name; the field they generate is checked (irreducible polynomials,
    intervals isolating one root each, the documented size limits)."""
    parsed = []
    for name, poly_text, (lo_text, hi_text) in generators:
        if not isinstance(name, str) or not NAME.fullmatch(name):
            raise NumberFormatError(f"a generator's name must be an identifier or sqrt(n), got {name!r:.60}")
        poly = parse_polynomial(poly_text, f"minimal polynomial of {name}")
        lo = parse_interval_end(lo_text, f"the interval's lower end for {name}")
        hi = parse_interval_end(hi_text, f"the interval's upper end for {name}")
        parsed.append((name, poly, (lo, hi)))
    f = field_of(parsed)
    values: dict[str, object] = {name: element(f, f.generator(name)) for name, _, _ in parsed}
    for name, poly, _ in parsed:
        if name.startswith("sqrt("):
            n = int(name[5:-1])
            if poly.degree() != 2 or values[name] != sqrt(n):
                raise NumberFormatError(f"the generator {name} must be the positive root of x^2 - {n}")
    return values


def declaration_of(values: Sequence[object]) -> list[tuple[str, str, tuple[str, str]]]:
    """The declaration (name, minimal polynomial, interval) of the generators that the
    given values' fields use, except ``sqrt(n)``, which needs none: what a writer puts in
    a trace so that :func:`declare` and :func:`parse_algebraic` read its numbers back."""
    common = field_of_values(values)
    if common is None:
        return []
    return [
        (name, format_polynomial(poly), (_rational_text(lo), _rational_text(hi)))
        for name, poly, lo, hi in common.origins
        if not name.startswith("sqrt(")
    ]


def _rational_text(q: Fraction) -> str:
    return str(q.numerator) if q.denominator == 1 else f"{q.numerator}/{q.denominator}"


def field_of_values(values: Sequence[object]) -> NumberField | None:
    """The smallest field this module knows that holds all the values (None: all rational)."""
    from algorithms.numberfield import compositum

    out: NumberField | None = None
    for v in values:
        f, _ = field_and_poly(v)
        if f is None:
            continue
        out = f if out is None else compositum(out, f)[0]
    return out
