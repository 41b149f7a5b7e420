"""Exact checks of what a paper claims about robot gathering under the adversarial (N,K)
defected view, and the executions that break the claims: the Python API.

Everything the ``verify`` command does can be called from a script or a notebook
(``docs/api.md``, and ``docs/tutorial.ipynb``). The names below are the stable surface;
the wings under ``verify/`` (model, claims, searches, proofs, pictures, experiments,
verdicts, scale, cli) are internal.

Read, replay, write
    :func:`load_trace`, :func:`replay`, :func:`save_trace`, :func:`export_csv`
Check the claims
    :func:`check`, :func:`search`, :data:`CLAIMS`, :func:`readings`
Run and draw
    :func:`simulate`, :func:`show`
Your own robogram and claims
    :func:`register_robogram` (a function of type :data:`Robogram`), :func:`register_claim`,
    :func:`claim`
Values
    :class:`Model`, :class:`Trace`, :class:`Loop`, :class:`Step`, :class:`Move`,
    :class:`ReplayResult`, :class:`Violation`, :class:`CheckResult`, :class:`Verdict`,
    :class:`Claim`, :class:`Execution`
Errors (one root, :class:`ToolkitError`)
    :class:`UsageError`, :class:`TraceFormatError`, :class:`ModelError`, :class:`IllegalChoice`

>>> import verify
>>> result = verify.replay("counterexamples/theorem-1-8e985c382cef.json")
>>> result.valid, result.loop.never_gathers
(True, True)

In Jupyter, an execution, a trace and a replay result display themselves as the
interactive viewer of ``verify show``.
"""

import importlib
import sys
from typing import TYPE_CHECKING, Any

if TYPE_CHECKING:  # what each name is, for type checkers and editors; imported on first use
    from algorithms.registry import Robogram
    from verify.claims.properties import Violation
    from verify.claims.readings import readings
    from verify.claims.registry import CLAIMS, Claim
    from verify.claims.replay import ReplayResult, replay
    from verify.claims.user_claims import claim, register_claim
    from verify.claims.verdict import CheckResult, Verdict
    from verify.errors import IllegalChoice, ModelError, ToolkitError, TraceFormatError, UsageError
    from verify.experiments.runs import simulate
    from verify.model.model import Model
    from verify.model.semantics import Move, Step
    from verify.model.trace import Loop, Trace, save_trace
    from verify.model.trace_reader import load_trace
    from verify.model.trajectories import export_csv
    from verify.model.user_robograms import register_robogram
    from verify.pictures.scene import Execution
    from verify.pictures.show import show
    from verify.verdicts.every_reading import check
    from verify.verdicts.search import search
    from verify.version import __version__

__all__ = [
    "CLAIMS",
    "CheckResult",
    "Claim",
    "Execution",
    "IllegalChoice",
    "Loop",
    "Model",
    "ModelError",
    "Move",
    "ReplayResult",
    "Robogram",
    "Step",
    "ToolkitError",
    "Trace",
    "TraceFormatError",
    "UsageError",
    "Verdict",
    "Violation",
    "__version__",
    "check",
    "claim",
    "export_csv",
    "load_trace",
    "readings",
    "register_claim",
    "register_robogram",
    "replay",
    "save_trace",
    "search",
    "show",
    "simulate",
]

#: The module each public name comes from. A name is imported when it is first used (PEP 562),
#: so that ``import verify``, and the ``verify`` command, which imports ``verify.cli``
#: through this package, load no search engine (Hypothesis, z3, cvc5) they do not need.
_HOME = {
    "CLAIMS": "verify.claims.registry",
    "CheckResult": "verify.claims.verdict",
    "Claim": "verify.claims.registry",
    "Execution": "verify.pictures.scene",
    "IllegalChoice": "verify.errors",
    "Loop": "verify.model.trace",
    "Model": "verify.model.model",
    "ModelError": "verify.errors",
    "Move": "verify.model.semantics",
    "ReplayResult": "verify.claims.replay",
    "Robogram": "algorithms.registry",
    "Step": "verify.model.semantics",
    "ToolkitError": "verify.errors",
    "Trace": "verify.model.trace",
    "TraceFormatError": "verify.errors",
    "UsageError": "verify.errors",
    "Verdict": "verify.claims.verdict",
    "Violation": "verify.claims.properties",
    "__version__": "verify.version",
    "check": "verify.verdicts.every_reading",
    "claim": "verify.claims.user_claims",
    "export_csv": "verify.model.trajectories",
    "load_trace": "verify.model.trace_reader",
    "readings": "verify.claims.readings",
    "register_claim": "verify.claims.user_claims",
    "register_robogram": "verify.model.user_robograms",
    "replay": "verify.claims.replay",
    "save_trace": "verify.model.trace",
    "search": "verify.verdicts.search",
    "show": "verify.pictures.show",
    "simulate": "verify.experiments.runs",
}


def __getattr__(name: str) -> Any:
    """A public name, imported from its module the first time it is asked for, then kept."""
    home = _HOME.get(name)
    if home is None:
        raise AttributeError(f"module {__name__!r} has no attribute {name!r}")
    value = getattr(importlib.import_module(home), name)
    globals()[name] = value
    return value


def __dir__() -> list[str]:
    return sorted(set(globals()) | set(__all__))


if "IPython" in sys.modules:  # inline display in a running IPython; nothing otherwise
    from verify.pictures.notebook import register_formatters as _register_formatters

    _register_formatters()
