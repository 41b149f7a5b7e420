"""Reading trace files: strict decoding, the exact inverse of :func:`~verify.model.trace.encode_trace`.

Everything else is rejected with a :class:`~verify.errors.TraceFormatError` naming the
offending field. Files are read without evaluating anything: numbers are strings of a strict
grammar, and the limits of :mod:`verify.model.limits` bound what a hostile file can make
replay do.

A file's ``field`` (the generators of numbers outside Q(sqrt3)) is read here too,
before any number: :func:`decode_field` checks each generator, adjoins the square roots
the numbers take and gives every name its value in one field, which :class:`Numbers`, the
one context the decoding carries, reads the numbers in. The module is over 400 lines so
that the whole inverse of the writer, every key of the format with its checks, is read
in one place.
"""

from __future__ import annotations

import json
import math
import os
import re
import stat
from collections.abc import Iterator, Mapping, Sequence
from dataclasses import dataclass
from typing import Any, cast

from algorithms.algebraic import Algebraic, element, sqrt
from algorithms.algebraic_text import NAME, declare, parse_algebraic, parse_interval_end
from algorithms.errors import FieldError, GeometryError, NumberFormatError
from algorithms.field import MAX_NUMBER_CHARS, QSqrt3, parse_number
from algorithms.geometry.point import Point, parse_point
from algorithms.geometry.similarity import Similarity
from algorithms.numberfield import MAX_GENERATOR_DEGREE, field_of, parse_polynomial
from algorithms.registry import known_algorithms
from verify.errors import ModelError, TraceFormatError
from verify.model import limits
from verify.model.asynchrony import End, Event, Look, MoveTo
from verify.model.model import Model
from verify.model.semantics import ONE, Configuration, Move, Step
from verify.model.trace import (
    EXPECT_KEYS,
    FLOAT_RUN_FORMAT,
    FORMAT,
    GENERATOR_KEYS,
    MAX_FACTORS,
    MAX_GENERATORS,
    MAX_RADICANDS,
    MAX_TERMS,
    VERSION,
    Loop,
    Trace,
    declaration_problem,
)

_TOP_KEYS = {
    "format",
    "version",
    "field",
    "algorithm",
    "model",
    "initial",
    "steps",
    "events",
    "states",
    "loop",
    "claim",
    "expect",
    "meta",
}


# -- reading -------------------------------------------------------------------------
def _reject_constant(name: str) -> Any:
    raise TraceFormatError(f'{name} is not allowed; numbers are strings such as "1/2"')


def _reject_float(text: str) -> Any:
    raise TraceFormatError(f'the JSON number {text[:40]} is not allowed; write exact numbers as strings such as "1/2"')


def _no_duplicates(pairs: list[tuple[str, Any]]) -> dict[str, Any]:
    out: dict[str, Any] = {}
    for k, v in pairs:
        if k in out:
            raise TraceFormatError(f"duplicate key {k!r} in a JSON object")
        out[k] = v
    return out


def _parse_int(text: str) -> int:
    if len(text.lstrip("-")) > 18:
        raise TraceFormatError(f"the JSON integer {text[:40]}... is too large")
    return int(text)


#: From where it starts, the text up to the first bracket of the next string that holds one
#: (escapes taken out first): every string before it, and every bracket outside strings, is
#: gone over by the regular expression engine in one step (possessive: never gone over twice).
_UP_TO_A_BRACKET_IN_A_STRING = re.compile(rb'(?:[^"]*+"[^"\[\]{}]*+")*+[^"]*+"[^"\[\]{}]*+')
#: Every byte but the four brackets (a UTF-8 sequence never holds an ASCII byte).
_NOT_BRACKETS = bytes(sorted(set(range(256)) - set(b"[]{}")))
#: Braces as brackets: for the nesting, one kind of bracket.
_ONE_KIND = bytes.maketrans(b"{}", b"[]")
#: Bytes read at a time (a file is read up to the size limit plus one byte, never more).
_CHUNK = 1 << 20


def _kind_of_file(mode: int) -> str:
    for test, name in (
        (stat.S_ISDIR, "a folder"),
        (stat.S_ISFIFO, "a FIFO"),
        (stat.S_ISCHR, "a character device"),
        (stat.S_ISBLK, "a block device"),
        (stat.S_ISSOCK, "a socket"),
    ):
        if test(mode):
            return name
    return "of another kind"


def _regular(mode: int) -> None:
    if not stat.S_ISREG(mode):
        raise TraceFormatError(f"not a regular file ({_kind_of_file(mode)}): a trace is read from a regular file")


def read_bytes(path: str | os.PathLike[str]) -> bytes:
    """The bytes of a regular file of at most ``limits.MAX_FILE_BYTES``.

    Anything else (a FIFO, a device, a socket, a folder) is refused before it is opened,
    so that reading never waits for a writer or reads without end; it is opened without
    blocking and looked at again (the path may have changed in between), and read in chunks
    up to the limit plus one byte, so a file that grows past the limit is refused too."""
    limit = limits.MAX_FILE_BYTES
    try:
        before = os.stat(path)
        _regular(before.st_mode)
        if before.st_size > limit:
            raise TraceFormatError(f"file is larger than the limit of {limit} bytes")
        fd = os.open(path, os.O_RDONLY | getattr(os, "O_NONBLOCK", 0) | getattr(os, "O_CLOEXEC", 0))
    except OSError as e:
        raise TraceFormatError(f"cannot read file: {e.strerror or e}") from None
    try:
        opened = os.fstat(fd)
        _regular(opened.st_mode)
        data = read_at_most(fd, limit + 1, opened.st_size + 1)
    except OSError as e:
        raise TraceFormatError(f"cannot read file: {e.strerror or e}") from None
    finally:
        os.close(fd)
    if len(data) > limit:
        raise TraceFormatError(f"file is larger than the limit of {limit} bytes")
    return data


def read_at_most(fd: int, n: int, first: int = _CHUNK) -> bytes:
    """What ``fd`` holds, up to its end or ``n`` bytes, whichever comes first: ``first``
    bytes at most (the size the file says it has, and one more), then twice as many each
    time up to a chunk, so that a small file costs no buffer of the size of the limit and
    one that grows meanwhile is read on."""
    chunks: list[bytes] = []
    size = 0
    step = max(1, min(first, _CHUNK))
    while size < n:
        chunk = os.read(fd, min(step, n - size))
        if not chunk:
            break
        chunks.append(chunk)
        size += len(chunk)
        step = min(2 * step, _CHUNK)
    return b"".join(chunks)


def _structure_problem(data: bytes) -> str | None:
    """Why the JSON text is refused before it is parsed, or None: more than
    ``limits.MAX_CONTAINERS`` lists and objects, or nested deeper than ``limits.MAX_DEPTH``.

    Both are read off the brackets outside strings (a few passes in C, as the parser
    itself runs), so a file built to cost hundreds of megabytes once parsed, or to recurse
    for ever, costs little more than its bytes to refuse. A text that is not JSON is left
    to the parser, which says where."""
    return _brackets_problem(_brackets_outside_strings(data))


def _brackets_outside_strings(data: bytes) -> bytes:
    """The brackets of a JSON text that are not in a string, in order. A string cannot hold
    a raw quote: once the escaped backslashes and quotes are taken out, quotes pair up."""
    text = data.replace(b"\\\\", b"").replace(b'\\"', b"")
    marks: list[bytes] = []
    pos = 0
    while (m := _UP_TO_A_BRACKET_IN_A_STRING.match(text, pos)) is not None:
        start = text.rindex(b'"', pos, m.end())  # where the string with a bracket opens
        marks.append(text[pos:start].translate(None, _NOT_BRACKETS))
        end = text.find(b'"', m.end())
        if end < 0:  # it never closes: the parser says so
            return b"".join(marks)
        pos = end + 1
    marks.append(text[pos:].translate(None, _NOT_BRACKETS))
    return b"".join(marks)


def _brackets_problem(marks: bytes) -> str | None:
    containers = marks.count(b"[") + marks.count(b"{")
    if containers > limits.MAX_CONTAINERS:
        return f"{containers:,} lists and objects are more than the {limits.MAX_CONTAINERS:,} a trace file may hold"
    # Nesting does not depend on the kind of bracket (the parser checks that they match). Each
    # pass removes the innermost pairs, one level: within the limit, nothing is left after
    # MAX_DEPTH passes. Unbalanced brackets stop it early (the parser says where).
    marks = marks.translate(_ONE_KIND)
    for _ in range(limits.MAX_DEPTH):
        inner = marks.replace(b"[]", b"")
        if len(inner) == len(marks):
            break
        marks = inner
    deeper = b"[]" in marks or b"[" * (limits.MAX_DEPTH + 1) in marks
    return f"JSON nested too deeply (more than {limits.MAX_DEPTH} levels)" if deeper else None


def load_json(path: str | os.PathLike[str]) -> Any:
    """Read a JSON file strictly: a regular file within the size limit, UTF-8, nested at
    most ``limits.MAX_DEPTH`` levels, at most ``limits.MAX_CONTAINERS`` lists and objects,
    no duplicate keys, no NaN, no floats, no integer of more than 18 digits. The size and
    the brackets are checked before the text is parsed."""
    data = read_bytes(path)
    problem = _structure_problem(data)
    if problem is not None:
        raise TraceFormatError(problem)
    try:
        text = data.decode("utf-8")
    except UnicodeDecodeError as e:
        raise TraceFormatError(f"file is not UTF-8 text (byte {e.start})") from None
    del data
    try:
        return json.loads(
            text,
            object_pairs_hook=_no_duplicates,
            parse_constant=_reject_constant,
            parse_float=_reject_float,
            parse_int=_parse_int,
        )
    except json.JSONDecodeError as e:
        raise TraceFormatError(f"not valid JSON: {e.msg} at line {e.lineno} column {e.colno}") from None
    except RecursionError:  # only past the depth check when the parser's own stack is smaller
        raise TraceFormatError("JSON nested too deeply") from None


def _obj(v: Any, where: str) -> dict[str, Any]:
    if not isinstance(v, dict):
        raise TraceFormatError(f"expected an object, got {_kind(v)}", where)
    return v


def _list(v: Any, where: str, limit: int | None = None) -> list[Any]:
    if not isinstance(v, list):
        raise TraceFormatError(f"expected a list, got {_kind(v)}", where)
    if limit is not None and len(v) > limit:
        raise TraceFormatError(f"list of {len(v)} items exceeds the limit of {limit}", where)
    return v


def _int(v: Any, where: str) -> int:
    if type(v) is not int:
        raise TraceFormatError(f"expected an integer, got {_kind(v)}", where)
    return v


def _bool(v: Any, where: str) -> bool:
    if type(v) is not bool:
        raise TraceFormatError(f"expected true or false, got {_kind(v)}", where)
    return v


def _str(v: Any, where: str) -> str:
    if not isinstance(v, str):
        raise TraceFormatError(f"expected a string, got {_kind(v)}", where)
    return v


def _kind(v: Any) -> str:
    names = {dict: "an object", list: "a list", str: "a string", bool: "a boolean", int: "an integer"}
    if v is None:
        return "null"
    text = json.dumps(v)[:40] if isinstance(v, (str, int, bool)) else ""
    return f"{names.get(type(v), type(v).__name__)} {text}".rstrip()


@dataclass(frozen=True, slots=True)
class Numbers:
    """How the numbers of one file are read: the one context its decoding carries.

    Without a ``field`` (``names`` None) a number is an element of Q(sqrt3) in the
    original strict grammar (:func:`algorithms.field.parse_number`), so every file written
    before fields existed reads as it always did. With one, it is a polynomial in the
    names the field declares and in ``sqrt(n)``
    (:func:`algorithms.algebraic_text.parse_algebraic`), a QSqrt3 or an
    :class:`~algorithms.algebraic.Algebraic`; ``names`` maps each name, and each
    ``sqrt(n)`` the file uses, to its value, all in one field (:func:`decode_field`).
    """

    names: Mapping[str, object] | None = None

    def number(self, v: Any, where: str) -> QSqrt3:
        """One number; with a ``field``, a QSqrt3 or an :class:`Algebraic` (the value
        types of the model, Move, MoveTo, Point, annotate every exact number as QSqrt3)."""
        if self.names is None:
            try:
                return parse_number(v)
            except NumberFormatError as e:
                raise TraceFormatError(str(e), where) from None
        if isinstance(v, str) and len(v) <= MAX_NUMBER_CHARS:
            _check_size(v, where)
        try:
            return cast(QSqrt3, parse_algebraic(v, self.names))
        except (NumberFormatError, FieldError) as e:
            raise TraceFormatError(str(e), where) from None

    def point(self, v: Any, where: str) -> Point:
        if self.names is None:
            try:
                return parse_point(v)
            except NumberFormatError as e:
                raise TraceFormatError(str(e), where) from None
        if not isinstance(v, list) or len(v) != 2:
            raise TraceFormatError(f"a point must be a pair [x, y] of number strings, got {_kind(v)}", where)
        return Point(self.number(v[0], f"{where}[0]"), self.number(v[1], f"{where}[1]"))


#: ``sqrt(n)`` in a number, as the parser's tokenizer reads it (the parser checks the rest).
_SQRT = re.compile(r"sqrt\(\s*([0-9]+)\s*\)")
#: A generator factor of a term, with its power: what one multiplication in the field costs.
_FACTOR = re.compile(r"(?:sqrt\(\s*[0-9]+\s*\)|[A-Za-z_][A-Za-z0-9_]*)(?:\s*\^\s*([0-9]{1,4}))?")


def _check_size(text: str, where: str) -> None:
    """Refuse a number whose evaluation would cost too much, before evaluating it: more
    than MAX_TERMS terms, or a term whose generator factors, powers counted, are more than
    MAX_FACTORS (a product in a field of degree 64 grows with each factor). The canonical
    form the tool writes has at most one term per basis monomial (64) and at most 63
    factors in each, so it always passes."""
    terms = text.split("+")
    terms = [piece for term in terms for piece in term.split("-")]
    if len(terms) > MAX_TERMS + 1:  # a leading "-" makes one empty piece
        raise TraceFormatError(f"a number of more than {MAX_TERMS} terms is not allowed in a trace file", where)
    for term in terms:
        factors = sum(int(m[1]) if m[1] is not None else 1 for m in _FACTOR.finditer(term))
        if factors > MAX_FACTORS:
            raise TraceFormatError(
                f"a term with more than {MAX_FACTORS} generator factors (powers counted) is not allowed "
                f"in a trace file: {term.strip()[:40]!r}",
                where,
            )


def _number_texts(obj: dict[str, Any]) -> Iterator[tuple[str, str]]:
    """(where, text) of every string in a place where a trace holds a number, before the
    shape of the file is checked (anything of another shape is left to the decoder)."""

    def items(v: Any) -> list[tuple[int, Any]]:
        return list(enumerate(v)) if isinstance(v, list) else []

    def get(v: Any, key: str) -> Any:
        return v.get(key) if isinstance(v, dict) else None

    def frame(v: Any, where: str) -> Iterator[tuple[str, Any]]:
        for j, x in items(get(v, "m")):
            yield f"{where}.frame.m[{j}]", x

    def found() -> Iterator[tuple[str, Any]]:
        yield "model.delta", get(obj.get("model"), "delta")
        for i, p in items(obj.get("initial")):
            for j, x in items(p):
                yield f"initial[{i}][{j}]", x
        for k, c in items(obj.get("states")):
            for i, p in items(c):
                for j, x in items(p):
                    yield f"states[{k}][{i}][{j}]", x
        for k, step in items(obj.get("steps")):
            for i, mv in items(get(step, "moves")):
                where = f"steps[{k}].moves[{i}]"
                yield f"{where}.stop", get(mv, "stop")
                yield from frame(get(mv, "frame"), where)
        for k, e in items(obj.get("events")):
            yield f"events[{k}].to", get(e, "to")
            yield from frame(get(e, "frame"), f"events[{k}]")

    return ((where, x) for where, x in found() if isinstance(x, str))


def _radicands(obj: dict[str, Any]) -> list[int]:
    """The distinct n of the ``sqrt(n)`` in the file's numbers; at most MAX_RADICANDS
    (each may be a field to adjoin to the declared one)."""
    seen: dict[int, None] = {}
    for where, text in _number_texts(obj):
        for m in _SQRT.finditer(text):
            digits = m[1].lstrip("0")
            if not digits or len(digits) > 31:
                continue  # the parser refuses it, at its place
            seen.setdefault(int(digits))
            if len(seen) > MAX_RADICANDS:
                raise TraceFormatError(
                    f"the numbers of this file take sqrt(n) for more than {MAX_RADICANDS} distinct n, the limit",
                    where,
                )
    return list(seen)


def decode_field(v: Any, radicands: Sequence[int] = ()) -> dict[str, object]:
    """The values of the names the numbers of a file with this ``field`` may use: the
    generators it declares, each checked on its own (its name, an irreducible minimal
    polynomial within the size limits, an interval isolating exactly one root), and
    ``sqrt(n)`` for each n of ``radicands``.

    All the values lie in one field, the declared generators' with the square roots the
    numbers take adjoined (at most degree 64), so that reading a number combines no two
    fields (the kernel combines a field with one that contains it by linear algebra in the
    product of their degrees)."""
    obj = _obj(v, "field")
    _keys(obj, {"generators"}, "field")
    if "generators" not in obj:
        raise TraceFormatError("missing field 'generators' (a list of generators, possibly empty)", "field")
    raw = _list(obj["generators"], "field.generators", MAX_GENERATORS)
    declaration: list[tuple[str, str, tuple[str, str]]] = []
    degrees: list[int] = []
    for i, g in enumerate(raw):
        where = f"field.generators[{i}]"
        gobj = _obj(g, where)
        _keys(gobj, set(GENERATOR_KEYS), where)
        for key in GENERATOR_KEYS:
            if key not in gobj:
                raise TraceFormatError(f"missing field {key!r}", where)
        name = _str(gobj["name"], f"{where}.name")
        if not NAME.fullmatch(name):
            raise TraceFormatError(
                f"a generator's name is an identifier of at most 32 letters, digits and _ "
                f"or sqrt(n) for a positive integer n, got {_kind(name)}",
                f"{where}.name",
            )
        if any(name == d[0] for d in declaration):
            raise TraceFormatError(f"the generator {name!r} is declared twice", f"{where}.name")
        poly_text = _str(gobj["minimal_polynomial"], f"{where}.minimal_polynomial")
        interval = _list(gobj["interval"], f"{where}.interval")
        if len(interval) != 2:
            raise TraceFormatError("expected two rationals [lo, hi]", f"{where}.interval")
        lo, hi = _str(interval[0], f"{where}.interval[0]"), _str(interval[1], f"{where}.interval[1]")
        try:
            degree = parse_polynomial(poly_text, f"minimal polynomial of {name}").degree()
        except NumberFormatError as e:
            raise TraceFormatError(str(e), f"{where}.minimal_polynomial") from None
        if degree > MAX_GENERATOR_DEGREE:
            raise TraceFormatError(
                f"degree {degree} is above the limit {MAX_GENERATOR_DEGREE} for one generator",
                f"{where}.minimal_polynomial",
            )
        degrees.append(max(degree, 1))
        problem = declaration_problem(degrees)
        if problem is not None:  # before any field is built: the product bounds its cost
            raise TraceFormatError(problem, "field.generators")
        try:
            declare([(name, poly_text, (lo, hi))])  # this generator alone: the error names it
        except (NumberFormatError, FieldError) as e:
            raise TraceFormatError(str(e), where) from None
        declaration.append((name, poly_text, (lo, hi)))
    # sqrt(n) = k * sqrt(m), m square-free: the sqrt(m) not declared are adjoined
    roots = {n: _square_free_part(n) for n in radicands}
    for m in sorted(set(roots.values()) - {1}):  # in increasing order, whatever the file's
        if not any(d[0] == f"sqrt({m})" for d in declaration):
            declaration.append((f"sqrt({m})", f"x^2 - {m}", (str(math.isqrt(m)), str(math.isqrt(m) + 1))))
    try:
        names = _values(declaration)
    except (NumberFormatError, FieldError) as e:
        raise TraceFormatError(f"the numbers of this file need a field too large to build: {e}", "field") from None
    for n, m in roots.items():
        k = math.isqrt(n // m)
        names.setdefault(f"sqrt({n})", k * names[f"sqrt({m})"] if m > 1 else k)  # type: ignore[operator]
    return names


def _values(declaration: Sequence[tuple[str, str, tuple[str, str]]]) -> dict[str, object]:
    """The generators' values in the one field they generate. Each was checked on its own
    (a name sqrt(n) against the square root of n, in its own small field) or adjoined as
    the positive root of x^2 - m, so :func:`~algorithms.algebraic_text.declare`'s check,
    which compares in the whole field, is not repeated."""
    parsed = [
        (name, parse_polynomial(poly), (parse_interval_end(lo, name), parse_interval_end(hi, name)))
        for name, poly, (lo, hi) in declaration
    ]
    f = field_of(parsed)
    return {name: element(f, f.generator(name)) for name, _, _ in parsed}


def _square_free_part(n: int) -> int:
    """m with n = k^2 * m and m square-free (the field of sqrt(n) is that of sqrt(m))."""
    root = sqrt(n)  # the kernel's exact square root names its generator sqrt(m)
    if type(root) is QSqrt3:
        return 1 if root.integers()[1] == 0 else 3
    [name] = cast(Algebraic, root).field.generator_names
    return int(name[len("sqrt(") : -1])


def _config(v: Any, where: str, num: Numbers, n: int | None = None) -> Configuration:
    items = _list(v, where, limits.MAX_ROBOTS)
    if n is not None and len(items) != n:
        raise TraceFormatError(f"expected {n} positions (model.n), got {len(items)}", where)
    return tuple(num.point(p, f"{where}[{i}]") for i, p in enumerate(items))


def _keys(obj: dict[str, Any], allowed: set[str], where: str) -> None:
    extra = sorted(set(obj) - allowed)
    if extra:
        raise TraceFormatError(f"unknown field {extra[0]!r}", where)


def _frame(v: Any, where: str, num: Numbers) -> Similarity:
    obj = _obj(v, where)
    _keys(obj, {"m", "mirror"}, where)
    if "m" not in obj:
        raise TraceFormatError('a frame needs "m": [re, im], its rotation and scale', where)
    m = _list(obj["m"], f"{where}.m")
    if len(m) != 2:
        raise TraceFormatError("expected two numbers [re, im]", f"{where}.m")
    ma, mb = num.number(m[0], f"{where}.m[0]"), num.number(m[1], f"{where}.m[1]")
    mirror = _bool(obj.get("mirror", False), f"{where}.mirror")
    try:
        return Similarity.linear(ma, mb, mirror)
    except GeometryError as e:
        raise TraceFormatError(str(e), where) from None


def _move(v: Any, where: str, n: int, num: Numbers) -> Move:
    obj = _obj(v, where)
    _keys(obj, {"robot", "view", "stop", "frame", "choice"}, where)
    for key in ("robot", "view"):
        if key not in obj:
            raise TraceFormatError(f"missing field {key!r}", where)
    robot = _int(obj["robot"], f"{where}.robot")
    if not 0 <= robot < n:
        raise TraceFormatError(f"robot {robot} does not exist (robots are 0..{n - 1})", f"{where}.robot")
    view = tuple(_int(j, f"{where}.view[{x}]") for x, j in enumerate(_list(obj["view"], f"{where}.view", n)))
    stop = num.number(obj["stop"], f"{where}.stop") if "stop" in obj else ONE
    frame = _frame(obj["frame"], f"{where}.frame", num) if obj.get("frame") is not None else None
    choice = _int(obj["choice"], f"{where}.choice") if obj.get("choice") is not None else None
    return Move(robot, view, stop, frame, choice)


def _event(v: Any, where: str, n: int, num: Numbers) -> Event:
    obj = _obj(v, where)
    kinds = [k for k in ("look", "move", "end") if k in obj]
    if len(kinds) != 1:
        raise TraceFormatError('an event has exactly one of "look", "move", "end"', where)
    kind = kinds[0]
    robot = _int(obj[kind], f"{where}.{kind}")
    if not 0 <= robot < n:
        raise TraceFormatError(f"robot {robot} does not exist (robots are 0..{n - 1})", f"{where}.{kind}")
    if kind == "look":
        _keys(obj, {"look", "view", "frame", "choice"}, where)
        if "view" not in obj:
            raise TraceFormatError("missing field 'view'", where)
        view = tuple(_int(j, f"{where}.view[{x}]") for x, j in enumerate(_list(obj["view"], f"{where}.view", n)))
        frame = _frame(obj["frame"], f"{where}.frame", num) if obj.get("frame") is not None else None
        choice = _int(obj["choice"], f"{where}.choice") if obj.get("choice") is not None else None
        return Look(robot, view, frame, choice)
    if kind == "move":
        _keys(obj, {"move", "to"}, where)
        if "to" not in obj:
            raise TraceFormatError("missing field 'to'", where)
        return MoveTo(robot, num.number(obj["to"], f"{where}.to"))
    _keys(obj, {"end"}, where)
    return End(robot)


def _work(n: int, moves: int, where: str) -> None:
    if n * moves > limits.MAX_WORK:
        raise TraceFormatError(
            f"{n} robots and {moves} moves or events exceed the replay limit of {limits.MAX_WORK:,} robots x moves",
            where,
        )


def _model(v: Any, num: Numbers) -> Model:
    obj = _obj(v, "model")
    _keys(obj, {"scheduler", "n", "k", "rigid", "delta", "agreement", "view_rule"}, "model")
    for key in ("scheduler", "n", "k", "rigid"):
        if key not in obj:
            raise TraceFormatError(f"missing field {key!r}", "model")
    n = _int(obj["n"], "model.n")
    if not 1 <= n <= limits.MAX_ROBOTS:
        raise TraceFormatError(f"n = {n} is outside 1..{limits.MAX_ROBOTS}", "model.n")
    k = _list(obj["k"], "model.k")
    if len(k) != 2:
        raise TraceFormatError("expected [kmin, kmax]", "model.k")
    kk = (_int(k[0], "model.k[0]"), _int(k[1], "model.k[1]"))
    delta = obj.get("delta")
    try:
        return Model(
            scheduler=_str(obj["scheduler"], "model.scheduler"),
            n=n,
            k=kk,
            rigid=_bool(obj["rigid"], "model.rigid"),
            delta=num.number(delta, "model.delta") if delta is not None else None,
            agreement=_str(obj.get("agreement", "none"), "model.agreement"),
            view_rule=_str(obj.get("view_rule", "others"), "model.view_rule"),
        )
    except ModelError as e:
        raise TraceFormatError(str(e), "model") from None


def decode_trace(data: Any) -> Trace:
    """Build a Trace from parsed JSON, checking its shape (not yet its legality)."""
    obj = _obj(data, "file")
    if obj.get("format") == FLOAT_RUN_FORMAT:
        raise TraceFormatError(
            "a float run (screening only, not exact) cannot be replayed; "
            "`verify simulate --exact` writes a replayable trace",
            "format",
        )
    if obj.get("format") != FORMAT:
        raise TraceFormatError(f'expected "format": "{FORMAT}"', "format")
    if type(obj.get("version")) is not int or obj.get("version") != VERSION:
        raise TraceFormatError(f"unsupported version {obj.get('version')!r} (this tool reads {VERSION})", "version")
    _keys(obj, _TOP_KEYS, "file")
    for key in ("algorithm", "model", "initial"):
        if key not in obj:
            raise TraceFormatError(f"missing field {key!r}", "file")
    alg = _obj(obj["algorithm"], "algorithm")
    _keys(alg, {"id", "variant"}, "algorithm")
    alg_id = _str(alg.get("id"), "algorithm.id")
    algorithms = known_algorithms()
    if alg_id not in algorithms:
        hint = " (a user robogram: pass --algorithm module:function to load it)" if ":" in alg_id else ""
        raise TraceFormatError(
            f"unknown algorithm {alg_id!r}; known: {', '.join(sorted(algorithms))}{hint}", "algorithm.id"
        )
    variant = alg.get("variant")
    if variant is not None:
        variant = _str(variant, "algorithm.variant")
        if variant not in algorithms[alg_id].variants:
            raise TraceFormatError(
                f"unknown variant {variant!r} of {alg_id}; known: " + ", ".join(algorithms[alg_id].variants),
                "algorithm.variant",
            )
    num = Numbers(decode_field(obj["field"], _radicands(obj)) if "field" in obj else None)
    model = _model(obj["model"], num)
    initial = _config(obj["initial"], "initial", num, model.n)
    steps: list[Step] = []
    events: list[Event] | None = None
    if model.scheduler == "async":
        if "steps" in obj or "events" not in obj:
            raise TraceFormatError('an async trace lists "events", not "steps"', "file")
        raw_events = _list(obj["events"], "events", limits.MAX_STEPS)
        _work(model.n, len(raw_events), "events")
        events = [_event(e, f"events[{x}]", model.n, num) for x, e in enumerate(raw_events)]
    else:
        if "events" in obj or "steps" not in obj:
            raise TraceFormatError(f'a {model.scheduler} trace lists "steps" (rounds), not "events"', "file")
        total_moves = 0
        for x, st in enumerate(_list(obj["steps"], "steps", limits.MAX_STEPS)):
            sobj = _obj(st, f"steps[{x}]")
            _keys(sobj, {"moves"}, f"steps[{x}]")
            if "moves" not in sobj:
                raise TraceFormatError("missing field 'moves'", f"steps[{x}]")
            moves = _list(sobj["moves"], f"steps[{x}].moves", model.n)
            total_moves += len(moves)
            _work(model.n, total_moves, f"steps[{x}]")
            steps.append(Step(tuple(_move(m, f"steps[{x}].moves[{y}]", model.n, num) for y, m in enumerate(moves))))
    states = None
    if obj.get("states") is not None:
        raw = _list(obj["states"], "states", limits.MAX_STEPS)
        states = tuple(_config(c, f"states[{i}]", num, model.n) for i, c in enumerate(raw))
    loop = None
    if obj.get("loop") is not None:
        lobj = _obj(obj["loop"], "loop")
        _keys(lobj, {"to", "robot_map"}, "loop")
        if "to" not in lobj:
            raise TraceFormatError("missing field 'to'", "loop")
        to = _int(lobj["to"], "loop.to")
        count = len(events) if events is not None else len(steps)
        if not 0 <= to < count:
            unit = "event" if events is not None else "step"
            raise TraceFormatError(
                f"must be in 0..{count - 1}: a loop repeats at least one {unit} after state {to}",
                "loop.to",
            )
        rmap = lobj.get("robot_map", list(range(model.n)))
        robot_map = tuple(_int(j, f"loop.robot_map[{i}]") for i, j in enumerate(_list(rmap, "loop.robot_map", model.n)))
        if sorted(robot_map) != list(range(model.n)):
            raise TraceFormatError(f"must be a permutation of 0..{model.n - 1}", "loop.robot_map")
        loop = Loop(to, robot_map)
    claim = _str(obj["claim"], "claim") if obj.get("claim") is not None else None
    expect = None
    if obj.get("expect") is not None:
        expect = _obj(obj["expect"], "expect")
        _keys(expect, set(EXPECT_KEYS), "expect")
        for key in ("gathered", "loop_valid", "never_gathers"):
            if key in expect:
                _bool(expect[key], f"expect.{key}")
        if expect.get("gathered_at") is not None:
            _int(expect["gathered_at"], "expect.gathered_at")
    meta = _obj(obj.get("meta", {}), "meta")
    return Trace(
        alg_id,
        variant,
        model,
        initial,
        tuple(steps),
        states,
        loop,
        claim,
        expect,
        meta,
        tuple(events) if events is not None else None,
    )


def read_trace(path: str | os.PathLike[str]) -> Trace:
    """Load and decode a trace file."""
    return decode_trace(load_json(path))


def load_trace(path: str | os.PathLike[str]) -> Trace:
    """Read a trace file: the execution as values, every number exact.

    A file that is not a valid trace raises :class:`~verify.errors.TraceFormatError`,
    naming the offending field; nothing in the file is evaluated.

    >>> trace = load_trace("counterexamples/theorem-1-8e985c382cef.json")
    >>> trace.algorithm, trace.model.scheduler, trace.model.n, trace.loop.to
    ('gather42', 'fsync', 4, 0)
    >>> trace.initial[1]
    Point(x=QSqrt3('-1'), y=QSqrt3('sqrt(3)'))
    """
    return read_trace(path)
