"""Errors of the execution layer; all derive from the toolkit's one root."""

from __future__ import annotations

import difflib
import re
from collections.abc import Iterable

from algorithms.errors import ToolkitError

__all__ = [
    "CheckpointError",
    "FileWriteError",
    "IllegalChoice",
    "Interrupted",
    "ModelError",
    "ToolkitError",
    "TraceFormatError",
    "UsageError",
    "did_you_mean",
    "excerpt",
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


class FileWriteError(UsageError, OSError):
    """A file, or the standard output, could not be written: a full disk, a file size
    limit, a read-only or forbidden folder. One line naming the path and the reason (exit
    code 2); still an OSError, with its ``errno``, ``strerror`` and ``filename``."""

    def __init__(self, path: object, error: OSError) -> None:
        super().__init__(error.errno, error.strerror or str(error), str(path))

    def __str__(self) -> str:
        return f"cannot write {self.filename}: {self.strerror}"


class CheckpointError(ToolkitError, ValueError):
    """A search checkpoint file that is unreadable, malformed, or of another search."""


class Interrupted(ToolkitError):
    """A run stopped by SIGINT or SIGTERM; what it had finished is kept (exit code 130)."""


def did_you_mean(word: str, names: Iterable[str], n: int = 1) -> str:
    """``"; did you mean 'x'?"`` for the names nearest to ``word`` (any case), or ``""``."""
    near = difflib.get_close_matches(word.lower(), list(names), n=n, cutoff=0.6)
    return f"; did you mean {' or '.join(repr(x) for x in near)}?" if near else ""


#: A run of digits longer than a message shows (the numbers of a file may have 10,000).
_LONG_DIGITS = re.compile(r"[0-9]{41,}")


def excerpt(message: str, limit: int = 500) -> str:
    """``message`` short enough for one line: each run of more than 40 digits as its first
    and last 12 and its length, then anything past ``limit`` characters cut out of the
    middle, with how much was cut.

    >>> excerpt("x = " + "9" * 9991 + "/7")
    'x = 999999999999...999999999999 (9,991 digits)/7'
    """
    text = _LONG_DIGITS.sub(lambda m: f"{m[0][:12]}...{m[0][-12:]} ({len(m[0]):,} digits)", message)
    if len(text) <= limit:
        return text
    keep = limit // 2
    return f"{text[:keep]} ... ({len(text) - 2 * keep:,} characters) ... {text[-keep:]}"
