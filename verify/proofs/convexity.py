"""Convexity certificates: every destination a fixed convex combination of what the robot sees.

A property of the robogram's symbolic paths (:mod:`verify.proofs.symbolic`) behind the hull
claims and Lemma 5's "the span never grows" (verify/verdicts/proved.py).
"""

from __future__ import annotations

from algorithms.registry import AlgorithmSpec
from verify.proofs.symbolic import affine_coefficients, cross_check, robogram_paths, show

__all__ = ["convex_certificate"]


def convex_certificate(
    spec: AlgorithmSpec, variant: str | None, max_seen: int, max_paths: int = 20000
) -> tuple[bool, str, int]:
    """Whether every destination on every path, for 0..max_seen observed points, is a
    convex combination (constant non-negative weights summing to 1) of the robot's own
    position and the points it sees. Returns (holds, detail, number of paths)."""
    total = 0
    for seen in range(max_seen + 1):
        paths = robogram_paths(spec, variant, seen, max_paths - total)
        cross_check(spec, variant, paths, seen)
        total += len(paths)
        for path in paths:
            for dest in path.destinations:
                c = affine_coefficients(dest, seen)
                if c is None or any(w < 0 for w in c) or sum(c) != 1:
                    conds = " and ".join(map(str, path.conditions)) or "always"
                    return False, f"destination {show(dest)} (seeing {seen} points) when {conds}", total
    return True, f"{total} paths for 0..{max_seen} observed points", total
