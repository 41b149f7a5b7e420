"""The execution model a trace runs under: scheduler, (N,K) view, motion, agreement."""

from __future__ import annotations

from dataclasses import dataclass

from algorithms.field import QSqrt3, exact
from algorithms.geometry.similarity import Similarity
from verify.errors import ModelError

__all__ = ["AGREEMENTS", "SCHEDULERS", "Model"]

#: Round-based schedulers: every robot acts (fsync) or a nonempty subset does (ssync).
SCHEDULERS = ("fsync", "ssync")
#: Frame agreement among robots; "none" lets the adversary pick any similarity.
AGREEMENTS = ("none",)


@dataclass(frozen=True, slots=True)
class Model:
    """What the adversary may do.

    ``k = (kmin, kmax)``: each Look shows exactly min(K, m) distinct other positions for
    some K in [kmin, kmax], where m is the number of distinct positions occupied by the
    other robots, not counting the observer's own point. Non-rigid moves stop at any
    fraction lam in (0, 1] of the way, with lam < 1 allowed only when the robot has
    travelled at least ``delta``.
    """

    scheduler: str
    n: int
    k: tuple[int, int]
    rigid: bool
    delta: QSqrt3 | None
    agreement: str = "none"

    def __post_init__(self) -> None:
        if self.scheduler not in SCHEDULERS:
            raise ModelError(f"scheduler must be one of {', '.join(SCHEDULERS)}, got {self.scheduler!r}")
        if self.agreement not in AGREEMENTS:
            raise ModelError(f"agreement must be one of {', '.join(AGREEMENTS)}, got {self.agreement!r}")
        if type(self.n) is not int or self.n < 1:
            raise ModelError(f"n must be a positive integer, got {self.n!r}")
        kmin, kmax = self.k
        if not (type(kmin) is int and type(kmax) is int and 1 <= kmin <= kmax <= max(1, self.n - 1)):
            raise ModelError(
                f"k must be [kmin, kmax] with 1 <= kmin <= kmax <= n-1 = {self.n - 1}, got {list(self.k)}"
            )
        if not self.rigid:
            if self.delta is None:
                raise ModelError("a non-rigid model needs delta > 0")
            object.__setattr__(self, "delta", exact(self.delta))
            if self.delta <= 0:  # type: ignore[operator]
                raise ModelError(f"delta must be positive, got {self.delta}")
        elif self.delta is not None:
            object.__setattr__(self, "delta", exact(self.delta))

    def admits_frame(self, frame: Similarity) -> bool:
        """Whether the agreement allows ``frame`` as a robot's local coordinate system."""
        return self.agreement == "none"  # no agreement: any similarity
