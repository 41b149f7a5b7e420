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
from verify.pictures.notebook import register_formatters as _register_formatters
from verify.pictures.scene import Execution
from verify.pictures.show import show
from verify.verdicts.check import search
from verify.verdicts.every_reading import check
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

_register_formatters()  # inline display in a running IPython; nothing otherwise
