"""What a claim of the paper is, as the toolkit checks it (verify/claims/registry.py lists them)."""

from __future__ import annotations

from dataclasses import dataclass

__all__ = ["ALG1_MODEL", "ALG2_MODEL", "Claim"]

ALG1_MODEL = "FSYNC, N = 4, adversarial (4,2) view, non-rigid (delta > 0), no agreement"
ALG2_MODEL = "ASYNC, N >= 3, adversarial (N,K) view with K in [1, N-2] per Look, non-rigid, y-axis agreement"


@dataclass(frozen=True, slots=True)
class Claim:
    """One checkable reading of a statement of the paper."""

    id: str
    where: str
    quote: str
    reading: str
    algorithm: str | None
    variants: tuple[str, ...]
    model: str
    #: How it is checked: "smt:<name>", "exhaustive:<name>", "search" (bounded random
    #: executions, checked step by step), or "simulation" (the paper's experiments).
    method: str
