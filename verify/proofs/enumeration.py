"""Exhaustive enumeration of finite case spaces (one-round statements about Algorithm 1)."""

from __future__ import annotations

import itertools
from dataclasses import dataclass

from algorithms.field import exact
from algorithms.geometry import Point
from algorithms.registry import get_algorithm
from verify.model.model import Model
from verify.model.semantics import Configuration, Move, Step, apply_step
from verify.model.trace import Trace
from verify.model.views import legal_views

__all__ = ["ExhaustiveOutcome", "collinear_same_destination"]

#: Four positions whose pairwise midpoints are all distinct (sums 1, 4, 13, 5, 14, 17):
#: two destinations coincide exactly when they are the midpoint of the same pair.
GENERIC = (0, 1, 4, 13)


@dataclass(frozen=True, slots=True)
class ExhaustiveOutcome:
    holds: bool
    cases: int
    detail: str
    counterexample: Trace | None = None


def _compositions(total: int) -> list[tuple[int, ...]]:
    """Ordered ways of splitting ``total`` robots over 2 or more distinct points of a line."""
    out = []
    for k in range(2, total + 1):
        for cuts in itertools.combinations(range(1, total), k - 1):
            bounds = (0,) + cuts + (total,)
            out.append(tuple(bounds[i + 1] - bounds[i] for i in range(k)))
    return out


def collinear_same_destination(model: Model, variant: str | None = None) -> ExhaustiveOutcome:
    """Lemma 1, first part: on a line, some two robots always compute the same destination.

    Every order type of 4 collinear robots (how many robots stand on each of 2..4 distinct
    points, in order along the line) and every legal view assignment is enumerated, at
    the generic positions GENERIC. Algorithm 1's collinear branch depends only on the order
    of the three points it sees (internal or extreme; the farther point is the farther in
    order), so each destination is the midpoint of the same pair of positions in every
    configuration of that order type, and the generic positions make equal pairs the only
    way to equal destinations.
    """
    alg = get_algorithm("gather42")
    cases = 0
    for pattern in _compositions(model.n):
        config: Configuration = tuple(
            Point(exact(GENERIC[i]), exact(0)) for i, count in enumerate(pattern) for _ in range(count)
        )
        options = [list(legal_views(config, i, model)) for i in range(model.n)]
        actives = (
            [tuple(range(model.n))]
            if model.scheduler == "fsync"
            else [a for k in range(1, model.n + 1) for a in itertools.combinations(range(model.n), k)]
        )
        for active, views in ((a, v) for a in actives for v in itertools.product(*(options[i] for i in a))):
            cases += 1
            step = Step(tuple(Move(i, v) for i, v in zip(active, views, strict=True)))
            dests = apply_step(config, step, alg, variant, model).destinations
            if len(dests) >= 2 and len(set(dests.values())) == len(dests):
                trace = Trace("gather42", variant, model, config, (step,))
                return ExhaustiveOutcome(False, cases, f"order type {pattern}: four different destinations", trace)
    return ExhaustiveOutcome(
        True, cases, f"{len(_compositions(model.n))} order types, {cases} view assignments, all covered"
    )
