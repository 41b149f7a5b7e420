"""The bounds of the searches ``verify check`` runs, and the flags that change them.

The paper's claims are checked with these defaults (so that the report is the same on every
machine); a robogram of yours may be checked with others (``--runs``, ``--rounds``,
``--events``, ``--max-depth``, ``--stops``), and the command its verdict prints repeats them.
"""

from __future__ import annotations

from dataclasses import dataclass
from fractions import Fraction

from algorithms.field import QSqrt3, exact, format_number
from verify.searches.random_search import EVENTS, ROUNDS, RUNS

__all__ = [
    "DEFAULT_BOUNDS",
    "EXPLORE_DEPTH",
    "EXPLORE_STARTS",
    "EXPLORE_STOPS",
    "EXPLORE_STOPS_DEPTH",
    "EXPLORE_WORK",
    "Bounds",
]

#: Exhaustive exploration: initial configurations per claim, and the depth bound.
EXPLORE_STARTS = 240


EXPLORE_DEPTH = 6


#: Configurations computed at most per claim (the time budget is only a guard): the rounds
#: of one set of active robots that lead to the same configuration compute it once.
EXPLORE_WORK = 120_000


#: Where a non-rigid move may stop short of its destination, besides reaching it.
EXPLORE_STOPS: tuple[QSqrt3, ...] = (exact(Fraction(1, 2)),)


EXPLORE_STOPS_DEPTH = 3  # the stops multiply the choices of a round: a shallower search


@dataclass(frozen=True, slots=True)
class Bounds:
    """How far ``verify check`` searches: random runs and their length, exhaustive depth and
    stop fractions (the search with stops goes to at most EXPLORE_STOPS_DEPTH rounds)."""

    runs: int = RUNS  # random executions
    rounds: int = ROUNDS  # rounds of each random FSYNC or SSYNC execution
    events: int = EVENTS  # events of each random ASYNC execution
    max_depth: int = EXPLORE_DEPTH  # rounds of the exhaustive search, rigid moves
    stops: tuple[QSqrt3, ...] = EXPLORE_STOPS  # where a move may also stop (the second search)

    def flags(self) -> str:
        """The options that repeat these bounds (those that differ from the defaults)."""
        out = []
        for name, default in (("runs", RUNS), ("rounds", ROUNDS), ("events", EVENTS), ("max-depth", EXPLORE_DEPTH)):
            value = getattr(self, name.replace("-", "_"))
            if value != default:
                out.append(f"--{name} {value}")
        if self.stops != EXPLORE_STOPS:
            out.append(f"--stops {','.join(map(format_number, self.stops)) or 'none'}")
        return " ".join(out)


#: The bounds the paper's claims are checked with.
DEFAULT_BOUNDS = Bounds()
