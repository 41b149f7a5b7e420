"""Errors of the execution layer; all derive from the toolkit's one root."""

from __future__ import annotations

import difflib
from collections.abc import Iterable

from algorithms.errors import ToolkitError

__all__ = [
    "CheckpointError",
    "IllegalChoice",
    "Interrupted",
    "ModelError",
    "ToolkitError",
    "TraceFormatError",
    "UsageError",
    "did_you_mean",
]


class TraceFormatError(ToolkitError, ValueError):
    """A trace file is unreadable or not of the documented shape.

    ``where`` names the offending field, e.g. ``steps[2].moves[0].stop``.
    """

    def __init__(self, message: str, where: str | None = None) -> None:
        self.where = where
        super().__init__(f"{where}: {message}" if where else message)


class IllegalChoice(TraceFormatError):
    """An adversary choice the model does not allow (a view, a stop, a frame, ...)."""


class ModelError(ToolkitError, ValueError):
    """A model description that is not one of the supported models."""


class UsageError(ToolkitError):
    """The command line asked for something that cannot be done."""


class CheckpointError(ToolkitError, ValueError):
    """A search checkpoint file that is unreadable, malformed, or of another search."""


class Interrupted(ToolkitError):
    """A run stopped by SIGINT or SIGTERM; what it had finished is kept (exit code 130)."""


def did_you_mean(word: str, names: Iterable[str], n: int = 1) -> str:
    """``"; did you mean 'x'?"`` for the names nearest to ``word`` (any case), or ``""``."""
    near = difflib.get_close_matches(word.lower(), list(names), n=n, cutoff=0.6)
    return f"; did you mean {' or '.join(repr(x) for x in near)}?" if near else ""
