"""A user's own robogram, loaded only when asked for: on the command line, or from Python.

``--algorithm module:function`` imports ``module`` (from the current folder or the
installed packages) and takes ``function``, which has the built-ins' signature:
``function(own, others, variant=None) -> tuple[Point, ...]``, the observation in the
robot's local frame and the allowed destinations in the same frame. A trace naming such
an algorithm replays only when the same ``--algorithm`` is given: a file never makes the
tool import code.
"""

from __future__ import annotations

import importlib
import re
import sys
from collections.abc import Callable, Sequence
from pathlib import Path

from algorithms.algebraic import Algebraic
from algorithms.field import QSqrt3
from algorithms.geometry.point import Point
from algorithms.registry import AlgorithmSpec, register_user_algorithm
from verify.errors import UsageError
from verify.model.contract import check_contract, importable
from verify.model.model import Model
from verify.model.views import legal_view_sizes

__all__ = ["import_function", "load_user_algorithm", "register_robogram", "require_contract"]

_SPEC = re.compile(r"[A-Za-z_][A-Za-z0-9_]*(\.[A-Za-z_][A-Za-z0-9_]*)*:[A-Za-z_][A-Za-z0-9_]*")


def _coordinate(x: object) -> bool:
    """An exact coordinate as points hold them: a QSqrt3, or an Algebraic of another field."""
    return type(x) is QSqrt3 or type(x) is Algebraic


def _points(ps: Sequence[Point]) -> str:
    return "[" + ", ".join(str(p) for p in ps) + "]"


def _checked(name: str, fn: object):  # type: ignore[no-untyped-def]
    def call(own: Point, others: tuple[Point, ...], variant: str | None) -> tuple[Point, ...]:
        try:
            out = fn(own, others, variant)  # type: ignore[operator]
        except Exception as e:  # the user's code: report it, do not crash the tool
            raise UsageError(f"{name} raised {type(e).__name__}: {e}") from None
        if isinstance(out, Point):
            out = (out,)
        if not isinstance(out, (tuple, list)) or not out:
            raise UsageError(f"{name} must return a nonempty tuple of points, got {out!r:.80}")
        return tuple(out)

    def robogram(own: Point, others: Sequence[Point], variant: str | None = None) -> tuple[Point, ...]:
        seen = tuple(others)
        out = call(own, seen, variant)
        if not _coordinate(own.x):  # a symbolic run (verify/proofs/symbolic.py) checks its own results
            return out
        for p in out:
            if not (isinstance(p, Point) and _coordinate(p.x) and _coordinate(p.y)):
                raise UsageError(f"{name} returned {p!r:.80}, not an exact Point (use algorithms.point)")
        # robots are anonymous and oblivious: the answer may depend on neither the order in
        # which the others are listed nor anything kept from an earlier call
        if len(seen) > 1:
            turned = call(own, seen[::-1], variant)
            if set(turned) != set(out):
                raise UsageError(
                    f"{name} depends on the order of the robots it sees (they are anonymous): at {own} "
                    f"shown {_points(seen)} it returns {_points(out)}, shown {_points(seen[::-1])} {_points(turned)}"
                )
        again = call(own, seen, variant)
        if set(again) != set(out):
            raise UsageError(
                f"{name} answers one observation twice differently (robots are oblivious: no state): at {own} "
                f"shown {_points(seen)} it returns {_points(out)}, then {_points(again)}"
            )
        return out

    return robogram


def import_function(spec: str, flag: str, example: str) -> tuple[Callable[..., object], str]:
    """The function ``module:function`` names (imported from the current folder or the
    installed packages), and where it comes from; UsageError in one line otherwise."""
    if not _SPEC.fullmatch(spec):
        raise UsageError(f"{flag} takes module:function (e.g. {example}), got {spec!r}")
    module_name, func_name = spec.split(":")
    cwd = str(Path.cwd())
    if cwd not in sys.path:
        sys.path.insert(0, cwd)
    try:
        module = importlib.import_module(module_name)
    except ImportError as e:
        raise UsageError(f"cannot import {module_name!r}: {e}") from None
    fn = getattr(module, func_name, None)
    if not callable(fn):
        raise UsageError(f"{module_name!r} has no function {func_name!r}")
    return fn, getattr(module, "__file__", module_name) or module_name


#: id -> (the function as given, the module:function a fresh interpreter imports it by).
_RAW: dict[str, tuple[Callable[..., object], str | None]] = {}


def require_contract(algorithm: str, model: Model) -> str | None:
    """Refuse a robogram of yours that breaks the robogram contract on the observations
    ``model`` can show (verify/model/contract.py); what was checked, in words (None for
    the paper's robograms)."""
    if algorithm not in _RAW:
        return None
    fn, importable_as = _RAW[algorithm]
    sizes = sorted({s for m in range(1, model.n) for s in legal_view_sizes(m, model) if s >= 1})
    return check_contract(algorithm, fn, sizes, importable_as)  # type: ignore[arg-type]


def load_user_algorithm(spec: str) -> AlgorithmSpec:
    """Import ``module:function`` and register it as an algorithm with that id."""
    fn, where = import_function(spec, "--algorithm", "examples.centroid:robogram")
    _RAW[spec] = (fn, spec)
    algorithm = AlgorithmSpec(
        id=spec,
        title=f"user robogram {spec}",
        where=where,
        variants={"default": "the function as given"},
        default_variant="default",
        robogram=_checked(spec, fn),
        assumes={},
    )
    register_user_algorithm(algorithm)
    return algorithm


_NAME = re.compile(r"[A-Za-z_][A-Za-z0-9_.]*(:[A-Za-z_][A-Za-z0-9_.]*)?")


def _import_path(fn: Callable[..., object]) -> str | None:
    """The module:function a fresh interpreter would import ``fn`` by, if there is one."""
    module, qualname = getattr(fn, "__module__", None), getattr(fn, "__qualname__", "")
    path = f"{module}:{qualname}"
    if not module or not _SPEC.fullmatch(path) or not importable(path):
        return None
    loaded = sys.modules.get(module)
    return path if loaded is not None and getattr(loaded, qualname, None) is fn else None


def register_robogram(robogram: Callable[..., object] | str, name: str | None = None) -> str:
    """Make a robogram of yours known to every check, search, replay and picture; returns its id.

    ``robogram`` is a function ``(own, others, variant=None) -> tuple[Point, ...]`` (the
    observation in the robot's frame, the allowed destinations in the same frame), or a
    ``"module:function"`` string as ``--algorithm`` takes. A function is known as ``name``,
    by default ``module:function``; registering the same id again replaces it (a notebook
    cell run twice). Traces name the id, so a trace of your robogram replays once it is
    registered again.

    >>> from algorithms.geometry import centroid
    >>> def to_centroid(own, others, variant=None):
    ...     return (centroid(own, *others),)
    >>> register_robogram(to_centroid, "mine:to_centroid")
    'mine:to_centroid'
    """
    if isinstance(robogram, str):
        if name is not None:
            raise UsageError("a module:function robogram is known by that name; leave out name")
        return load_user_algorithm(robogram).id
    if not callable(robogram):
        raise UsageError(f"a robogram is a function or a 'module:function' string, got {type(robogram).__name__}")
    if name is None:
        module = getattr(robogram, "__module__", None) or ""
        name = f"{module}:{getattr(robogram, '__name__', '')}"
    if not _NAME.fullmatch(name):
        raise UsageError(f"a robogram's name is a dotted name or module:function, got {name!r}; pass name=")
    _RAW[name] = (robogram, _import_path(robogram))
    algorithm = AlgorithmSpec(
        id=name,
        title=f"user robogram {name}",
        where=getattr(robogram, "__module__", None) or name,
        variants={"default": "the function as given"},
        default_variant="default",
        robogram=_checked(name, robogram),
        assumes={},
    )
    try:
        register_user_algorithm(algorithm)
    except KeyError as e:
        raise UsageError(str(e.args[0])) from None
    return name
