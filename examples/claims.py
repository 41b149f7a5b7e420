"""Claims of yours, to check with ``--claim examples.claims:NAME`` (docs/your-claims.md).

A claim returns a violation message, or None when it holds; ``@claim`` says what it
speaks of. Numbers are exact: compare them with ``==`` and ``<``, never a tolerance.
"""

from __future__ import annotations

from algorithms.geometry import diameter2
from verify import claim


@claim("configuration")
def apart(config):
    """No two robots ever share a point (unless all of them do)."""
    if len(set(config)) in (1, len(config)):
        return None
    return "two robots on one point, the others elsewhere"


@claim("step")
def span_halves(step):
    """Each step at least halves the span (squared: at least quarters it), until gathered."""
    before, after = diameter2(step.before), diameter2(step.after)
    if before and 4 * after > before:
        return f"span^2 goes from {before} to {after}, not a quarter of it"
    return None


@claim("eventually")
def two_places_or_fewer(config):
    """Eventually the robots occupy at most two points."""
    return len(set(config)) <= 2


@claim("execution")
def someone_moves(execution):
    """Some robot moves at some time (a loop counts as moving for ever)."""
    if any(m.end != m.start for m in execution.moves):
        return None
    return "no robot ever moves"
