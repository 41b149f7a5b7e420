"""Execution models, adversaries, traces and replay for the paper's algorithms."""

from verify.claims.replay import ReplayResult, replay_file, replay_trace
from verify.errors import IllegalChoice, ModelError, ToolkitError, TraceFormatError, UsageError
from verify.model.loops import LoopCheck, check_loop
from verify.model.model import Model
from verify.model.semantics import Configuration, Move, Step, apply_step, is_gathered
from verify.model.trace import Loop, Trace, encode_trace
from verify.model.trace_reader import decode_trace, read_trace
from verify.model.views import check_view, legal_views

__all__ = [
    "Configuration",
    "IllegalChoice",
    "Loop",
    "LoopCheck",
    "Model",
    "ModelError",
    "Move",
    "ReplayResult",
    "Step",
    "ToolkitError",
    "Trace",
    "TraceFormatError",
    "UsageError",
    "apply_step",
    "check_loop",
    "check_view",
    "decode_trace",
    "encode_trace",
    "is_gathered",
    "legal_views",
    "read_trace",
    "replay_file",
    "replay_trace",
]
