"""Execution models, adversaries, traces and replay for the paper's algorithms."""

from verify.errors import IllegalChoice, ModelError, ToolkitError, TraceFormatError, UsageError
from verify.loops import LoopCheck, check_loop
from verify.model import Model
from verify.replay import ReplayResult, replay_file, replay_trace
from verify.semantics import Configuration, Move, Step, apply_step, is_gathered
from verify.trace import Loop, Trace, decode_trace, encode_trace, read_trace
from verify.views import check_view, legal_views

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
