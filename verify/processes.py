"""Child processes (solvers, workers) that end quietly with the toolkit.

A forked child inherits its parent's signal handlers: ``verify all`` turns SIGTERM into
KeyboardInterrupt, so a solver child stopped with its parent printed a traceback of 25
lines, and a worker writing to a parent already gone printed a BrokenPipeError. A child
calls :func:`quiet_child` first: Ctrl-C is its parent's to handle (the parent stops it),
SIGTERM ends it at once, a write to a closed pipe ends it without a word, and on Linux it
ends when its parent does.
"""

from __future__ import annotations

import os
import signal
import sys

__all__ = ["die_with_parent", "fresh_environment", "quiet_child"]


def die_with_parent() -> None:  # pragma: no cover - depends on the platform
    """Ask Linux to end this process (SIGKILL) when its parent ends; elsewhere nothing."""
    try:
        import ctypes

        ctypes.CDLL(None, use_errno=True).prctl(1, signal.SIGKILL)  # PR_SET_PDEATHSIG
    except (OSError, AttributeError):
        pass


def quiet_child() -> None:
    """Make this child process end quietly with its parent (see the module's docstring)."""
    signal.signal(signal.SIGINT, signal.SIG_IGN)
    signal.signal(signal.SIGTERM, signal.SIG_DFL)
    if hasattr(signal, "SIGPIPE"):
        signal.signal(signal.SIGPIPE, signal.SIG_DFL)
    die_with_parent()


def fresh_environment() -> dict[str, str]:
    """The environment of a fresh interpreter that imports what this one imports: this
    one's environment, with its import path (the folders of ``sys.path``) as PYTHONPATH."""
    paths = [p for p in sys.path if p and os.path.isdir(p)]
    return dict(os.environ, PYTHONPATH=os.pathsep.join(paths))
