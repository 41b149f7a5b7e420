"""Claims of the paper written as claims of yours (docs/your-claims.md): the same API.

``verify replay FILE --claim examples.paper_claims:width_never_grows`` reports Lemma 8's
violations as the built-in ``lemma-8`` does (tests/test_your_claims.py checks that on every
committed finding).
"""

from __future__ import annotations

from verify import claim


def _width(config):
    xs = [p.x for p in config]
    return max(xs) - min(xs)


@claim("step")
def width_never_grows(step):
    """Lemma 8 (Section 6.3): the horizontal width HW(t+1) <= HW(t), after every event."""
    before, after = _width(step.before), _width(step.after)
    return f"horizontal width grows from {before} to {after}" if after > before else None


@claim("execution")
def gathers(execution):
    """Theorem 2's conclusion: the robots gather (a valid loop that never does breaks it)."""
    loop = execution.loop
    if loop is not None and loop.valid and loop.never_gathers:
        return "a valid loop: the execution repeats for ever and never gathers"
    return None
