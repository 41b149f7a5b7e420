"""The execution model a trace runs under: scheduler, (N,K) view, motion, agreement."""

from __future__ import annotations

from dataclasses import dataclass

from algorithms.field import QSqrt3, exact
from algorithms.geometry.similarity import Similarity
from verify.errors import ModelError

__all__ = ["AGREEMENTS", "SCHEDULERS", "VIEW_RULES", "Model"]

#: fsync: every robot acts each round; ssync: a nonempty subset does; async: robots'
#: Look, Move (possibly in several advances) and End events interleave freely.
SCHEDULERS = ("fsync", "ssync", "async")
#: Frame agreement among robots: "none" lets the adversary pick any similarity as a
#: robot's frame; "y-axis" only those keeping the direction and orientation of y (x may
#: be mirrored, scale and origin are free).
AGREEMENTS = ("none", "y-axis")
#: Readings of the (N,K) view rule (docs/model.md quotes the sentences behind each):
#: "others" (default): a Look shows exactly min(K, m) of the m distinct positions of the
#:   other robots, the observer's own point excluded (Section 2);
#: "k-counts-self": the observer is one of the K (Section 5, "at most K robot positions ...,
#:   including the robot's own position"; Section 7.2), so min(K - 1, m) other positions are shown;
#: "own-point": a robot standing on the observer's point is one of "the positions occupied by
#:   the other N-1 robots", so the adversary may spend one of the K on it;
#: "at-most": any number from 1 to min(K, m) (the abstract, "at most K of the other N-1");
#: "distance": the K nearest other positions, the adversary breaking ties (the
#:   distance-based model of Kim et al.).
VIEW_RULES = ("others", "k-counts-self", "own-point", "at-most", "distance")


@dataclass(frozen=True, slots=True)
class Model:
    """What the adversary may do.

    ``k = (kmin, kmax)``: each Look shows exactly min(K, m) distinct other positions for
    some K in [kmin, kmax], where m is the number of distinct positions occupied by the
    other robots, not counting the observer's own point. kmax may reach n-1 (every other
    robot seen) although the paper's range ends at N-2, so the defect-free model can be run
    as a baseline. Non-rigid moves stop at any
    fraction lam in (0, 1] of the way, with lam < 1 allowed only when the robot has
    travelled at least ``delta``.
    """

    scheduler: str
    n: int
    k: tuple[int, int]
    rigid: bool
    delta: QSqrt3 | None
    agreement: str = "none"
    view_rule: str = "others"

    def __post_init__(self) -> None:
        if self.scheduler not in SCHEDULERS:
            raise ModelError(f"scheduler must be one of {', '.join(SCHEDULERS)}, got {self.scheduler!r}")
        if self.agreement not in AGREEMENTS:
            raise ModelError(f"agreement must be one of {', '.join(AGREEMENTS)}, got {self.agreement!r}")
        if self.view_rule not in VIEW_RULES:
            raise ModelError(f"view_rule must be one of {', '.join(VIEW_RULES)}, got {self.view_rule!r}")
        if type(self.n) is not int or self.n < 1:
            raise ModelError(f"n must be a positive integer, got {self.n!r}")
        kmin, kmax = self.k
        top = self.n if self.view_rule == "k-counts-self" else max(1, self.n - 1)
        if not (type(kmin) is int and type(kmax) is int and 1 <= kmin <= kmax <= top):
            raise ModelError(f"k must be [kmin, kmax] with 1 <= kmin <= kmax <= {top}, got {list(self.k)}")
        if not self.rigid:
            if self.delta is None:
                raise ModelError("a non-rigid model needs delta > 0")
            object.__setattr__(self, "delta", exact(self.delta))
            if self.delta <= 0:  # type: ignore[operator]
                raise ModelError(f"delta must be positive, got {self.delta}")
        elif self.delta is not None:
            object.__setattr__(self, "delta", exact(self.delta))
            if self.delta <= 0:  # type: ignore[operator]
                raise ModelError(f"delta must be positive, got {self.delta}")

    def admits_frame(self, frame: Similarity) -> bool:
        """Whether the agreement allows ``frame`` as a robot's local coordinate system."""
        if self.agreement == "y-axis":
            return frame.preserves_y_axis()
        return True  # no agreement: any similarity
