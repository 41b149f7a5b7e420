"""What a trace file may hold: the limits ``verify replay`` enforces (docs/trace-format.md),
in one place for the reader and for the tools that write traces.

The reader looks them up as ``limits.NAME`` when it runs, so a test can lower one.
"""

from __future__ import annotations

__all__ = [
    "MAX_CONTAINERS",
    "MAX_DEPTH",
    "MAX_FILE_BYTES",
    "MAX_ROBOTS",
    "MAX_STEPS",
    "MAX_WORK",
    "replay_limit_problem",
]

MAX_FILE_BYTES = 32 * 1024 * 1024
MAX_ROBOTS = 1_000
MAX_STEPS = 1_000_000
#: Replay checks every move against every robot's position: robots x moves (or events)
#: bounds its work, so a downloaded file cannot keep it busy for hours.
MAX_WORK = 10_000_000
#: JSON nesting: a trace nests at most 7 levels (a frame in a move of a round); its free-form
#: ``meta`` may nest a little deeper. Checked before the file is parsed.
MAX_DEPTH = 32
#: Lists and objects in the whole file, counted before it is parsed: once parsed each costs
#: 60 to 250 bytes, so a file of small ones (3 bytes for ``{}``) could cost 30 times its size.
#: This caps that at about 150 MB. A trace needs at least 16 bytes for each of its lists and
#: objects (44 to 113 in the files ``verify simulate`` writes), so a trace of MAX_FILE_BYTES
#: has at most about 2 million; ``replay_limit_problem`` tells the writers when they pass it.
MAX_CONTAINERS = 1_000_000


def replay_limit_problem(n: int, moves: int, size: int | None = None, containers: int | None = None) -> str | None:
    """Why ``verify replay`` would refuse a trace of ``n`` robots, ``moves`` moves or events
    (and ``size`` bytes and ``containers`` lists and objects, when known), or None: the
    limits above, in one place for the reader and for the tools that write traces."""
    if not 1 <= n <= MAX_ROBOTS:
        return f"n = {n} is outside 1..{MAX_ROBOTS}"
    if moves > MAX_STEPS:
        return f"{moves} moves or events are more than the {MAX_STEPS:,} a trace file may hold"
    if n * moves > MAX_WORK:
        return f"{n} robots and {moves} moves or events exceed the replay limit of {MAX_WORK:,} robots x moves"
    if size is not None and size > MAX_FILE_BYTES:
        return f"{size:,} bytes are more than the {MAX_FILE_BYTES:,} (32 MiB) a trace file may have"
    if containers is not None and containers > MAX_CONTAINERS:
        return f"{containers:,} lists and objects are more than the {MAX_CONTAINERS:,} a trace file may hold"
    return None
