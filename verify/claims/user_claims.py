"""Claims of yours: a property of executions, checked by replay and by every search.

A claim is a function that returns a violation message, or None when the claim holds,
and says what it speaks of: each configuration, each step or event, the whole execution,
or a goal reached eventually, again and again, or for good (the temporal kinds;
:mod:`verify.claims.api` has the details). The paper's own
claims are written the same way (:mod:`verify.claims.paper`).

For a valid loop the states and cycles go on past the recorded ones, as many passes of the
cycle as the built-in claims are read on (verify/claims/infinite.py); a property that is
invariant under similarities is decided by them. Numbers are exact (``QSqrt3``), and the
points are those the built-in claims get (``algorithms.geometry.Point``). A claim applies
to every algorithm, the paper's and yours. ``docs/your-claims.md`` has examples.
"""

from __future__ import annotations

import re
from collections.abc import Callable, Sequence

from verify.claims.api import ABOUT, TEMPORAL, ExecutionInfo, StepInfo, checker, claim
from verify.claims.breaks import EVENTUAL
from verify.claims.claim import Claim
from verify.claims.properties import PROPERTIES
from verify.claims.registry import USER_CLAIMS
from verify.errors import UsageError
from verify.model.user_robograms import import_function

__all__ = ["ABOUT", "USER_CLAIMS", "ExecutionInfo", "StepInfo", "claim", "load_user_claim", "register_claim"]

_NAME = re.compile(r"[A-Za-z_][A-Za-z0-9_./-]*(:[A-Za-z_][A-Za-z0-9_./-]*)?")


def register_claim(fn: Callable[..., object] | str, about: str | None = None, name: str | None = None) -> str:
    """Make a claim of yours known to replay and to every search; returns its id.

    ``fn``: the claim function, or a ``"module:function"`` string as ``--claim`` takes;
    ``about``: what it speaks of (one of ABOUT; default: what :func:`claim` marked);
    ``name``: its id (default ``module:function``). Registering an id again replaces it.

    >>> def apart(config):
    ...     return None if len(set(config)) == len(config) else "two robots on one point"
    >>> register_claim(apart, "configuration", "mine:apart")
    'mine:apart'
    """
    if isinstance(fn, str):
        if name is not None:
            raise UsageError("a module:function claim is known by that name; leave out name")
        return load_user_claim(fn, about)
    if not callable(fn):
        raise UsageError(f"a claim is a function or a 'module:function' string, got {type(fn).__name__}")
    about = about or getattr(fn, "__verify_about__", None)
    if about not in ABOUT:
        raise UsageError(
            f"say what the claim speaks of: about= one of {', '.join(ABOUT)} (or mark it with @verify.claim)"
        )
    if name is None:
        name = f"{getattr(fn, '__module__', '') or ''}:{getattr(fn, '__name__', '')}"
    if not _NAME.fullmatch(name):
        raise UsageError(f"a claim's name is a dotted name or module:function, got {name!r}; pass name=")
    if name in PROPERTIES and name not in USER_CLAIMS:
        raise UsageError(f"{name!r} is a claim of the toolkit; give yours another name")
    doc = (getattr(fn, "__doc__", None) or "").strip().splitlines()
    words = doc[0] if doc else f"your claim {name}"
    USER_CLAIMS[name] = Claim(name, "your claim", words, words, "*", (), "the model you give", "search")
    PROPERTIES[name] = ("**", checker(name, about, fn))
    if about in (*TEMPORAL, "execution"):
        EVENTUAL.add(name)
    else:
        EVENTUAL.discard(name)
    return name


def load_user_claim(spec: str, about: str | None = None) -> str:
    """Import ``module:function`` (from the current folder or the installed packages) and
    register it as a claim with that id."""
    fn, _ = import_function(spec, "--claim", "examples.claims:apart")
    return register_claim(fn, about, spec)


def user_claims(names: Sequence[str]) -> list[Claim]:
    """The registered claims of yours with these ids."""
    return [USER_CLAIMS[n] for n in names]
