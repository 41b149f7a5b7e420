"""What a trace file may hold: the limits ``verify replay`` enforces (docs/trace-format.md),
in one place for the reader and for the tools that write traces.

The reader looks them up as ``limits.NAME`` when it runs, so a test can lower one.
"""

from __future__ import annotations

__all__ = ["MAX_FILE_BYTES", "MAX_ROBOTS", "MAX_STEPS", "MAX_WORK", "replay_limit_problem"]

MAX_FILE_BYTES = 32 * 1024 * 1024
MAX_ROBOTS = 1_000
MAX_STEPS = 1_000_000
#: Replay checks every move against every robot's position: robots x moves (or events)
#: bounds its work, so a downloaded file cannot keep it busy for hours.
MAX_WORK = 10_000_000


def replay_limit_problem(n: int, moves: int, size: int | None = None) -> str | None:
    """Why ``verify replay`` would refuse a trace of ``n`` robots, ``moves`` moves or events
    (and ``size`` bytes, when known), or None: the limits below, in one place for the reader
    and for the tools that write traces."""
    if not 1 <= n <= MAX_ROBOTS:
        return f"n = {n} is outside 1..{MAX_ROBOTS}"
    if moves > MAX_STEPS:
        return f"{moves} moves or events are more than the {MAX_STEPS:,} a trace file may hold"
    if n * moves > MAX_WORK:
        return f"{n} robots and {moves} moves or events exceed the replay limit of {MAX_WORK:,} robots x moves"
    if size is not None and size > MAX_FILE_BYTES:
        return f"{size:,} bytes are more than the {MAX_FILE_BYTES:,} (32 MiB) a trace file may have"
    return None
