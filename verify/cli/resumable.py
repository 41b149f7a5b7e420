"""``verify all`` that loses nothing: every finished claim kept as it goes, one run per folder,
and Ctrl-C or SIGTERM turned into a clean stop that ``--resume`` continues.

The results file (``.verify-all.partial``, JSON, beside the report) is rewritten atomically
after each claim, with the options of the run; ``--resume`` takes the claims it holds and
checks the rest, so the report is the one an uninterrupted run writes. A lock file
(``.verify-all.lock``, an advisory ``flock``) keeps a second run from interleaving its
writes with the first.
"""

from __future__ import annotations

import contextlib
import fcntl
import json
import os
import signal
import tempfile
from collections.abc import Iterator
from pathlib import Path
from types import FrameType
from typing import Any

from verify.claims.verdict import CheckResult
from verify.errors import UsageError
from verify.files import write_json_atomic

__all__ = ["ALL_HINT", "LOCK", "PARTIAL", "REPORT_HINT", "Partial", "Stop", "locked", "stoppable", "writable"]

PARTIAL = ".verify-all.partial"
LOCK = ".verify-all.lock"


#: What works when ``verify all`` cannot write a folder it needs: new findings are saved in
#: the findings folder, the report and the run's bookkeeping in the report folder.
ALL_HINT = (
    "verify all saves new findings in the folder of findings and the report in the project folder: "
    "--dir DIR names a writable folder of findings (a copy of counterexamples/), --report DIR a writable "
    "folder for the report"
)

#: What works when ``verify report`` cannot write the report's folder.
REPORT_HINT = "--report DIR rewrites the report in a writable folder holding a copy of paper_checks.json"


def writable(folder: Path, hint: str = ALL_HINT) -> None:
    """UsageError, before any work, unless a file can be created in ``folder``; the message
    ends with ``hint``, what the user can do instead."""
    if not folder.is_dir():
        raise UsageError(f"no such folder: {folder}")
    try:
        fd, probe = tempfile.mkstemp(prefix=".verify-write-test.", dir=folder)
        os.close(fd)
        os.unlink(probe)
    except OSError as e:
        raise UsageError(f"cannot write to {folder} ({e.strerror or e}); nothing was done. {hint}") from None


@contextlib.contextmanager
def locked(folder: Path) -> Iterator[None]:
    """Hold the folder's lock for the run (``verify all``, ``verify report``: the one writing
    its report); a second run gets one clear line instead."""
    path = folder / LOCK
    fd = os.open(path, os.O_CREAT | os.O_RDWR, 0o644)
    try:
        fcntl.flock(fd, fcntl.LOCK_EX | fcntl.LOCK_NB)
    except BlockingIOError:
        os.close(fd)
        raise UsageError(
            f"another verify all is running in {folder} (or a verify report: it holds {path}); wait for it to end"
        ) from None
    except OSError as e:
        os.close(fd)
        raise UsageError(f"cannot lock {path} ({e.strerror or e})") from None
    try:
        yield
    finally:  # the file stays: removing it would let a waiting run and a new one both lock
        fcntl.flock(fd, fcntl.LOCK_UN)
        os.close(fd)


class Stop:
    """Set by SIGINT or SIGTERM. The handler also raises KeyboardInterrupt at once; should a
    library swallow that (an exception raised inside a garbage-collection callback is only
    printed), the flag still stops the run at the next check."""

    def __init__(self) -> None:
        self.requested = False

    def check(self) -> None:
        if self.requested:
            raise KeyboardInterrupt


@contextlib.contextmanager
def stoppable() -> Iterator[Stop]:
    """SIGINT and SIGTERM both stop the run (KeyboardInterrupt), and are remembered."""
    stop = Stop()

    def handler(signum: int, frame: FrameType | None) -> None:
        stop.requested = True
        raise KeyboardInterrupt

    previous = {s: signal.getsignal(s) for s in (signal.SIGINT, signal.SIGTERM)}
    try:
        for s in previous:
            signal.signal(s, handler)
    except ValueError:  # not the main thread (an embedding program): leave its handlers alone
        previous = {}
    try:
        yield stop
    finally:
        for s, h in previous.items():
            signal.signal(s, h)


class Partial:
    """The claims a run has finished, saved after each one."""

    def __init__(self, folder: Path, options: dict[str, Any]) -> None:
        self.path = folder / PARTIAL
        self.options = options
        self.done: dict[str, list[CheckResult]] = {}

    def load(self) -> None:
        """Take the finished claims of an interrupted run with the same options (UsageError otherwise)."""
        try:
            data = json.loads(self.path.read_text())
            if data.get("options") != self.options:
                raise UsageError(
                    f"{self.path} was left by a run with other options ({data.get('options')}); "
                    "run without --resume to start again"
                )
            self.done = {c: [CheckResult.from_json(r) for r in rs] for c, rs in data["claims"].items()}
        except FileNotFoundError:
            raise UsageError(f"nothing to resume: no {self.path}") from None
        except (ValueError, KeyError, TypeError, AttributeError) as e:
            raise UsageError(f"{self.path} is not a results file of verify all ({e})") from None

    def add(self, claim: str, results: list[CheckResult]) -> None:
        self.done[claim] = results
        self.save()

    def save(self) -> None:
        data = {"options": self.options, "claims": {c: [r.to_json() for r in rs] for c, rs in self.done.items()}}
        write_json_atomic(self.path, data, overwrite=True)

    def remove(self) -> None:
        with contextlib.suppress(FileNotFoundError):
            self.path.unlink()
