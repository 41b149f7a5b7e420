"""The compiled Q(sqrt3) kernel against the pure-Python reference, in one process.

Both kernels must compute the same integer triple for every operation (not only the same
value: ``bits()`` reads the triple), the same comparisons, truth values and hashes, and
raise the same errors. Programs of operations are drawn by Hypothesis over values whose
parts straddle the int64 boundary and the 2^96 reduction bound, so that the compiled
kernel's machine-integer path, its overflow checks and its Python-int path all run.
"""

from __future__ import annotations

import importlib
import importlib.util
import operator
import os
import shutil
import sysconfig
import tracemalloc
from fractions import Fraction

import pytest
from gmpy2 import mpq, mpz
from hypothesis import given, settings
from hypothesis import strategies as st

import algorithms.field as field
from algorithms.errors import ExactnessError

try:
    compiled = importlib.import_module("algorithms._qsqrt3")
except ImportError:
    compiled = None
needs_c = pytest.mark.skipif(field.KERNEL != "c", reason="the compiled kernel is not the one running")


def test_the_compiled_kernel_is_built_where_there_is_a_compiler():
    # The build is optional (a machine without a compiler gets the pure-Python kernel), so
    # a failed build would otherwise go unnoticed: where a compiler is, it must be there.
    cc = (sysconfig.get_config_var("CC") or "cc").split()[0]
    if shutil.which(cc) is None:
        pytest.skip(f"no C compiler ({cc})")
    assert compiled is not None, "pip install did not build algorithms._qsqrt3"
    wanted = "python" if os.environ.get("VERIFY_KERNEL", "").lower() == "python" else "c"
    assert wanted == field.KERNEL


def _pure_kernel():
    """A private copy of the pure-Python kernel with its own class, handled like field's."""
    path = field.__file__.replace("field.py", "_qsqrt3_py.py")
    spec = importlib.util.spec_from_file_location("pure_kernel_copy", path)
    module = importlib.util.module_from_spec(spec)
    spec.loader.exec_module(module)

    class Pure(module.Base):
        __slots__ = ()

    def to_pure(v):
        return module.make(*v.integers()) if type(v) is field.QSqrt3 else v

    def wrap(handler):
        return lambda x, other: to_pure(handler(x, other))

    def rtruediv(x, other):
        if not isinstance(other, field._OPERANDS):
            return NotImplemented
        n, m = field._ratio(other, "operand")
        return module.make(n, 0, m) / x

    names = {"add": field._add, "sub": field._sub, "rsub": field._rsub, "mul": field._mul, "truediv": field._truediv}
    slow = {name: wrap(f) for name, f in names.items()}
    slow.update(rtruediv=rtruediv, diff=field._diff, eq=field._eq, hash=field._hash)
    module.register(Pure, slow)
    return module, Pure


PURE, PURE_CLS = _pure_kernel()
C_MAKE = compiled.make if field.KERNEL == "c" else None

BIG = 2**63
edge_ints = st.sampled_from(
    [
        0,
        1,
        -1,
        2,
        3,
        BIG - 1,
        -(BIG - 1),
        BIG,
        -BIG,
        BIG + 1,
        2**62,
        -(2**62),
        3037000499,
        3037000500,
        2**96,
        2**96 + 1,
        2**100,
    ]
)
ints = st.one_of(st.integers(-50, 50), st.integers(-(2**70), 2**70), edge_ints)
dens = st.one_of(
    st.integers(1, 50), st.integers(1, 2**70), st.sampled_from([BIG - 1, BIG, 2**61 - 1, 3 * (2**61 - 1), 2**96, 2**97])
)
triples = st.tuples(ints, ints, dens)
others = st.one_of(
    ints,
    st.builds(Fraction, ints, dens),
    st.builds(lambda n, d: mpq(n, d), ints, dens),
    ints.map(mpz),
    st.sampled_from([True, 0.5, "x", None]),
)
BINARY = ["add", "sub", "mul", "truediv", "radd", "rsub", "rmul", "rtruediv"]
COMPARE = ["eq", "ne", "lt", "le", "gt", "ge"]


def _apply(op, x, y):
    """x op y; for the reflected names (radd, ...), y op x."""
    if op.startswith("r"):
        return getattr(operator, op[1:])(y, x)
    return getattr(operator, op)(x, y)


def _outcome(op, x, y):
    """("ok", x op y), or the error it raises."""
    try:
        return ("ok", _apply(op, x, y))
    except (ZeroDivisionError, ExactnessError) as e:
        return (type(e).__name__, str(e))
    except TypeError:  # the message names the class, which differs between the two
        return ("TypeError", "")


def _same(c, p):
    """The two outcomes agree: both raised the same error, or gave the same triple / value."""
    if c[0] != "ok" or p[0] != "ok":
        assert c == p
        return
    cv, pv = c[1], p[1]
    if type(cv) is field.QSqrt3:
        assert type(pv) is PURE_CLS and cv.integers() == pv.integers()
        assert hash(cv) == hash(pv) and bool(cv) == bool(pv)
    else:
        assert cv == pv and type(cv) is type(pv)


@needs_c
@settings(max_examples=400, deadline=None)
@given(
    triples,
    st.one_of(triples.map(lambda t: ("value", t)), others.map(lambda o: ("other", o))),
    st.sampled_from(BINARY + COMPARE),
)
def test_every_binary_operation_gives_the_same_triple_in_both_kernels(t, other, op):
    x_c, x_p = C_MAKE(*t), PURE.make(*t)
    assert x_c.integers() == x_p.integers()  # make reduces alike
    kind, o = other
    y_c, y_p = (C_MAKE(*o), PURE.make(*o)) if kind == "value" else (o, o)
    _same(_outcome(op, x_c, y_c), _outcome(op, x_p, y_p))


@needs_c
@settings(max_examples=300, deadline=None)
@given(triples)
def test_unary_operations_hashes_and_parts_agree(t):
    x_c, x_p = C_MAKE(*t), PURE.make(*t)
    for f in (lambda v: -v, lambda v: +v, abs):
        assert f(x_c).integers() == f(x_p).integers()
    assert hash(x_c) == hash(x_p) and bool(x_c) == bool(x_p)
    assert (x_c._p, x_c._q, x_c._d) == (x_p._p, x_p._q, x_p._d)
    assert compiled.integer_sign(t[0], t[1]) == PURE.integer_sign(t[0], t[1])
    if not t[1]:
        assert hash(x_c) == hash(Fraction(t[0], t[2]))  # a rational value hashes like the rational


@needs_c
@settings(max_examples=150, deadline=None)
@given(
    st.lists(
        st.tuples(st.sampled_from(["add", "sub", "mul", "truediv"]), st.integers(0, 7), st.integers(0, 7)),
        min_size=1,
        max_size=30,
    ),
    st.lists(triples, min_size=8, max_size=8),
)
def test_programs_of_operations_stay_identical(program, seeds):
    # Long chains make the parts grow past int64 and past the reduction bound.
    pool_c = [C_MAKE(*t) for t in seeds]
    pool_p = [PURE.make(*t) for t in seeds]
    for op, i, j in program:
        c = _outcome(op, pool_c[i], pool_c[j])
        p = _outcome(op, pool_p[i], pool_p[j])
        _same(c, p)
        if c[0] == "ok":
            pool_c[i], pool_p[i] = c[1], p[1]
        for k in range(8):
            assert (pool_c[i] < pool_c[k]) == (pool_p[i] < pool_p[k])
            assert (pool_c[i] == pool_c[k]) == (pool_p[i] == pool_p[k])


EDGES = [
    (-(2**62), 0, 1),
    (-(2**62), -(2**62), 5),
    (2**62, 2**62, 5),
    (-(2**31), 0, 1),
    (2**32, -(2**31), 1),
    (BIG - 1, 1, 1),
    (-(BIG - 1), -1, BIG - 1),
    (1, 1, 2**62),
    (0, 1, 2**48),
    (3037000499, 3037000499, 1),
    (-1, 0, 1),
    (1, 0, 2**61 - 1),
]


@needs_c
@pytest.mark.parametrize("op", BINARY + COMPARE)
def test_results_at_the_int64_boundary_agree(op):
    # Sums and products that land exactly on -2^63 (not kept in int64: its negation
    # overflows) or just past +-2^63, then negated and compared.
    for s in EDGES:
        for t in EDGES + [2**62, -(2**62), BIG - 1, -(BIG - 1), BIG, 2, 1, 0, -1, -2]:
            for neg in (False, True):
                x_c, x_p = C_MAKE(*s), PURE.make(*s)
                y_c, y_p = (C_MAKE(*t), PURE.make(*t)) if isinstance(t, tuple) else (t, t)
                c, p = _outcome(op, x_c, y_c), _outcome(op, x_p, y_p)
                if neg and c[0] == "ok" and type(c[1]) is field.QSqrt3:
                    c, p = ("ok", -c[1]), ("ok", -p[1])
                _same(c, p)


@needs_c
def test_the_compiled_kernel_refuses_what_the_reference_refuses():
    x = field.QSqrt3(1, 2)
    with pytest.raises(ExactnessError):
        x + 0.5
    with pytest.raises(ExactnessError):
        x == 0.5  # noqa: B015
    with pytest.raises(ZeroDivisionError):
        x / 0
    with pytest.raises(ZeroDivisionError):
        x / field.QSqrt3(0)
    with pytest.raises(TypeError):
        compiled.make(1, 2)
    with pytest.raises(TypeError):
        compiled.register(int, {})
    assert (x == "x") is False and x != None  # noqa: E711


@needs_c
def test_the_compiled_kernel_does_not_leak():
    a = field.QSqrt3(Fraction(2**70 + 1, 3**40), Fraction(-(2**65), 7**30))
    b = field.QSqrt3(Fraction(5, 7), 1)

    def work():
        for _ in range(2000):
            c = (a * b + a - b) / b
            _ = (c < a, c == b, hash(c), abs(-c), 3 - c, c * 2, c / -3, c.integers())

    work()
    tracemalloc.start()
    try:
        work()
        before = tracemalloc.get_traced_memory()[0]
        work()
        work()
        after = tracemalloc.get_traced_memory()[0]
    finally:
        tracemalloc.stop()
    assert after - before < 50_000, f"{after - before} bytes kept by 4000 rounds of operations"
