"""The algorithms of the paper, listed in one place.

Each entry is a robogram: a pure function from what a robot observes, in its own
frame, to the tuple of destinations it may choose among (one, for a deterministic
rule; the adversary picks when there are several).
"""

from __future__ import annotations

from collections.abc import Callable, Mapping, Sequence
from dataclasses import dataclass

from algorithms import gather42, golines
from algorithms.geometry.point import Point

__all__ = [
    "ALGORITHMS",
    "USER_ALGORITHMS",
    "AlgorithmSpec",
    "get_algorithm",
    "known_algorithms",
    "register_user_algorithm",
]

Robogram = Callable[[Point, Sequence[Point], "str | None"], tuple[Point, ...]]


@dataclass(frozen=True, slots=True)
class AlgorithmSpec:
    """An algorithm of the paper and the readings (variants) of its text we implement."""

    id: str
    title: str
    where: str
    variants: Mapping[str, str]
    default_variant: str
    robogram: Robogram
    #: The paper's own assumptions for this algorithm (informative; models may differ).
    assumes: Mapping[str, object]
    #: The same robogram over float coordinates, for screening runs that never decide a
    #: verdict (None: the algorithm has no float mode).
    float_robogram: Robogram | None = None

    def destinations(self, own: Point, others: Sequence[Point], variant: str | None = None) -> tuple[Point, ...]:
        return self.robogram(own, others, variant)


ALGORITHMS: Mapping[str, AlgorithmSpec] = {
    "gather42": AlgorithmSpec(
        id="gather42",
        title="Algorithm 1, ComputeDestination: 4 robots, FSYNC, (4,2) defected view",
        where="Section 4 and Algorithm 1",
        variants=gather42.VARIANTS,
        default_variant="pseudocode",
        robogram=gather42.destinations,
        assumes={
            "n": 4,
            "k": (2, 2),
            "scheduler": "fsync",
            "rigid": False,
            "agreement": "none",
        },
        # ComputeDestination uses only +, -, * and / by an int: the same function runs on floats.
        float_robogram=gather42.destinations,
    ),
    "golines": AlgorithmSpec(
        id="golines",
        title="Algorithm 2, Go-Lines: N robots, ASYNC, (N,K) defected view, y-axis agreement",
        where="Section 6 and Algorithm 2",
        variants=golines.VARIANTS,
        default_variant="pseudocode",
        robogram=golines.destinations,
        assumes={
            "n": ">= 3",
            "k": "[1, N-2]",
            "scheduler": "async",
            "rigid": False,
            "agreement": "y-axis",
        },
        float_robogram=golines.float_destinations,
    ),
}


#: Robograms a user asked for explicitly (``verify ... --algorithm module:function``);
#: empty unless a front end registers one. Trace files can name only registered ids.
USER_ALGORITHMS: dict[str, AlgorithmSpec] = {}


def register_user_algorithm(spec: AlgorithmSpec) -> None:
    """Make a user's robogram known under ``spec.id`` (never replacing a built-in)."""
    if spec.id in ALGORITHMS:
        raise KeyError(f"{spec.id!r} is a built-in algorithm")
    USER_ALGORITHMS[spec.id] = spec


def known_algorithms() -> dict[str, AlgorithmSpec]:
    """Built-in and registered user algorithms, by id."""
    return {**ALGORITHMS, **USER_ALGORITHMS}


def get_algorithm(algorithm_id: str) -> AlgorithmSpec:
    """The registered algorithm with this id; KeyError names the known ids."""
    known = known_algorithms()
    try:
        return known[algorithm_id]
    except KeyError:
        raise KeyError(f"unknown algorithm {algorithm_id!r}; known: {', '.join(sorted(known))}") from None
