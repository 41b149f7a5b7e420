"""The readings of the model the paper leaves open (docs/model.md), and which executions each
algorithm's claims speak of.
"""

from __future__ import annotations

import dataclasses
from fractions import Fraction

from algorithms.field import exact
from verify.claims.registry import Claim
from verify.errors import UsageError, did_you_mean
from verify.model.model import Model


def paper_model_alg1(model: Model) -> bool:
    """Executions Algorithm 1's claims speak of: 4 robots, (4,2) views, under any reading
    of the view rule and scheduler (``model_variant`` names which one a trace uses).

    Rigid traces count: reaching the target is always a legal non-rigid move.
    """
    return (model.n, model.k) == (4, (2, 2))


def paper_model_alg2(model: Model) -> bool:
    """Executions Algorithm 2's claims speak of: N >= 3, K in [1, N-2], y-axis agreement.

    FSYNC and SSYNC executions count: each is also a legal ASYNC execution.
    """
    return model.n >= 3 and model.k[1] <= model.n - 2 and model.agreement == "y-axis"


#: The readings of the model each algorithm's claims are checked under (docs/model.md):
#: name -> (scheduler, view rule). "stated" is the paper's own model for the algorithm.
MODEL_VARIANTS: dict[str, dict[str, tuple[str, str, bool]]] = {
    "gather42": {
        "stated": ("fsync", "others", False),
        "own-point": ("fsync", "own-point", False),
        "at-most": ("fsync", "at-most", False),
        "distance": ("fsync", "distance", False),
        "ssync": ("ssync", "others", False),
        "async": ("async", "others", False),
        "rigid": ("fsync", "others", True),
    },
    "golines": {
        "stated": ("async", "others", False),
        "k-counts-self": ("async", "k-counts-self", False),
        "at-most": ("async", "at-most", False),
        "fsync": ("fsync", "others", False),
        "ssync": ("ssync", "others", False),
        "rigid": ("async", "others", True),
    },
}


def model_variant(algorithm: str, model: Model) -> str | None:
    """The name of the reading a trace's model is, for the algorithm's claims. A rigid
    execution is also one of the non-rigid model (every move reaches its destination), so
    a rigid trace with no rigid reading of its own belongs to the non-rigid one."""
    readings = MODEL_VARIANTS.get(algorithm, {})
    for name, reading in readings.items():
        if reading == (model.scheduler, model.view_rule, model.rigid):
            return name
    for name, reading in readings.items():
        if model.rigid and reading == (model.scheduler, model.view_rule, False):
            return name
    return None


def reading_model(model: Model, reading: tuple[str, str, bool]) -> Model:
    """``model`` played by another reading: its scheduler, view rule and motion. delta is
    kept (or 1/10): a rigid move does not need it, but claims speak of it (Lemma 6)."""
    scheduler, rule, rigid = reading
    delta = model.delta if model.delta is not None else exact(Fraction(1, 10))
    return dataclasses.replace(model, scheduler=scheduler, view_rule=rule, rigid=rigid, delta=delta)


APPLIES = {"gather42": paper_model_alg1, "golines": paper_model_alg2}


#: Claims about one round (or a number of rounds): they have no meaning under ASYNC,
#: where robots do not act in rounds.
ROUND_CLAIMS = {
    "lemma-1/same-midpoint",
    "lemma-3",
    "lemma-4/as-stated",
    "lemma-4/scalene",
    "lemma-5/strict",
    "lemma-6",
    "lemma-6/three-longest",
    "lemma-6/four-longest",
}


def readings(claim: Claim) -> list[str]:
    """The readings of the model a claim is checked under, the paper's own ("stated") first.

    >>> from verify.claims.registry import claims_named
    >>> [lemma3] = claims_named("lemma-3")
    >>> readings(lemma3)
    ['stated', 'own-point', 'at-most', 'distance', 'ssync', 'rigid']
    """
    if claim.algorithm == "*":
        return ["stated"]
    names = list(MODEL_VARIANTS[claim.algorithm or "gather42"])
    if claim.algorithm == "gather42" and claim.id in ROUND_CLAIMS:
        names = [n for n in names if MODEL_VARIANTS["gather42"][n][0] != "async"]
    if claim.method == "simulation":
        # one experiment, run as the paper describes it (docs/simulation.md)
        names = ["stated"]
    return names


def require_reading(claim: Claim, reading: str) -> None:
    """UsageError unless ``claim`` is checked under ``reading``."""
    names = readings(claim)
    if reading not in names:
        hint = did_you_mean(reading, names)
        raise UsageError(f"{claim.id}: no reading {reading!r}{hint} (readings: {', '.join(names)})")
