"""The claims of the paper, listed in one place, each with the reading we check.

A claim of the paper that is ambiguous, or has an evident typo, appears once per reading
(``lemma-5/non-increasing`` and ``lemma-5/strict``). Each entry records the paper's
wording and where it is, the formal reading, the algorithm and the variants of it it is
checked under, the model, and the method.
"""

from __future__ import annotations

from verify.claims.algorithm2_claims import ALGORITHM2_CLAIMS
from verify.claims.claim import ALG1_MODEL, Claim
from verify.errors import UsageError, did_you_mean

__all__ = ["ALIASES", "CLAIMS", "GENERIC_CLAIMS", "USER_CLAIMS", "Claim", "resolve"]

#: The claims of yours registered in this process (verify/claims/user_claims.py), by id.
USER_CLAIMS: dict[str, Claim] = {}

_A1 = ("pseudocode",)
_A2 = ("pseudocode", "prose")

CLAIMS: tuple[Claim, ...] = (
    Claim(
        "lemma-1/same-midpoint",
        "Section 4.3, Lemma 1",
        "If robots are collinear, then at least two robots compute the same midpoint",
        "for every configuration of 4 collinear robots (co-located robots allowed, not all on one point) "
        "and every legal view assignment, two robots compute the same destination",
        "gather42",
        _A1,
        ALG1_MODEL,
        "exhaustive:collinear",
    ),
    Claim(
        "lemma-1/gathers",
        "Section 4.3, Lemma 1",
        "and all the collinear robots gather at a single point in a finite number of rounds",
        "every execution from a collinear configuration gathers after finitely many rounds",
        "gather42",
        _A1,
        ALG1_MODEL,
        "search",
    ),
    Claim(
        "lemma-2",
        "Section 4.3, Lemma 2",
        "A convex hull of 4 distinct robot positions that does not contain any isosceles or equilateral "
        "triangle, then such a configuration has at most 3 longest lines.",
        "for 4 distinct points no three of which form an isosceles or equilateral triangle, the longest sides "
        "of the 4 triangles they form are at most 3 distinct segments",
        None,
        (),
        "a statement about point sets (no execution)",
        "smt:lemma-2",
    ),
    Claim(
        "lemma-3",
        "Section 4.3, Lemma 3",
        "If all the robots are single and located at the vertex of the convex hull, then at least two robots "
        "compute the midpoint on the longest diagonal line.",
        "4 single robots at the vertices of their convex hull, no observed triangle isosceles or equilateral "
        "(the setting of the proof): in every round at least two robots go to the midpoint of the longest diagonal",
        "gather42",
        _A1,
        ALG1_MODEL,
        "search",
    ),
    Claim(
        "lemma-4/as-stated",
        "Section 4.3, Lemma 4",
        "If all the robots are single and located on the convex hull, then at least two robots compute the "
        "midpoint on the same longest line.",
        "4 single robots, all on the boundary of their convex hull: in every round two robots compute the same "
        "destination",
        "gather42",
        _A1,
        ALG1_MODEL,
        "search",
    ),
    Claim(
        "lemma-4/scalene",
        "Section 4.3, Lemma 4 (with the hypothesis of Lemma 3's proof)",
        "By a similar argument to Lemma 3, we can prove this Lemma.",
        "4 distinct points, no three forming an isosceles or equilateral triangle (a collinear triple with "
        "one point midway between the others counts as isosceles): whatever triangle each robot "
        "is shown (one containing itself), two robots go to the midpoint of the same longest side",
        "gather42",
        _A1,
        ALG1_MODEL,
        "smt:lemma-4/scalene",
    ),
    Claim(
        "lemma-5/non-increasing",
        "Section 4.3, Lemma 5",
        "The geometric span G(t) of all the robot positions monotonically decreases, i.e., for any t' > t, "
        "the span G(t) <= G(t').",
        "the printed inequality is reversed (a typo); reading 1: the span never increases, G(t+1) <= G(t)",
        "gather42",
        _A1,
        ALG1_MODEL,
        "search",
    ),
    Claim(
        "lemma-5/strict",
        "Section 4.3, Lemma 5",
        "The geometric span G(t) of all the robot positions monotonically decreases",
        "reading 2: the span strictly decreases in every round that starts ungathered",
        "gather42",
        _A1,
        ALG1_MODEL,
        "search",
    ),
    Claim(
        "lemma-5/no-wait",
        "Section 4.3, proof of Lemma 5",
        "As no robot in the hull waits indefinitely, and there exists at least two positions defining the "
        "geometrical span, we can conclude that the geometrical span of the robot positions is monotonically "
        "decreasing",
        "in every fair execution that does not gather, every robot moves again and again: no robot stays on one "
        "point for ever (refuted by a valid lasso in which a robot never moves once the loop starts)",
        "gather42",
        _A1,
        ALG1_MODEL,
        "search",
    ),
    Claim(
        "lemma-6",
        "Section 4.3, Lemma 6",
        "Assume that all the robots are single. If the distance between every robot position is less than or "
        "equal to delta, then gathering can be achieved in at most three rounds.",
        "for every execution, if at some round all robots are single and pairwise within delta, they are "
        "gathered at most three rounds later",
        "gather42",
        _A1,
        ALG1_MODEL,
        "search",
    ),
    Claim(
        "lemma-6/three-longest",
        "Section 4.3, proof of Lemma 6",
        "If there are three longest lines: ... In all these scenarios, gathering will be achieved in at most 2 rounds.",
        "4 single robots within delta of each other whose four triangles have exactly three distinct longest "
        "sides (tied longest sides all counted), none of them inside an isosceles or equilateral triangle of the "
        "other three (the proof's third case, treated apart), are gathered at most 2 rounds later",
        "gather42",
        _A1,
        ALG1_MODEL,
        "search",
    ),
    Claim(
        "lemma-6/four-longest",
        "Section 4.3, proof of Lemma 6",
        "If there are four longest lines: According to Lemma 2, there must be either an isosceles or equilateral "
        "triangle. Now, according to Lemma 16 discussed in [kim2023gathering], that type of configuration can be "
        "gathered in two rounds.",
        "4 single robots within delta of each other whose four triangles have four distinct longest sides "
        "(tied longest sides all counted), none of them inside an isosceles or equilateral triangle of the other "
        "three (the proof's third case, treated apart), are gathered at most 2 rounds later",
        "gather42",
        _A1,
        ALG1_MODEL,
        "search",
    ),
    Claim(
        "theorem-1",
        "Section 4.3, Theorem 1",
        "Algorithm 1 gathers all synchronized robots in finite time under the adversarial (4,2)-defected view model.",
        "every fair execution gathers after finitely many rounds (refuted by a valid lasso that never gathers)",
        "gather42",
        _A1,
        ALG1_MODEL,
        "search",
    ),
    Claim(
        "hull",
        "Section 4.1, High-Level Idea",
        "All computed destinations lie within the convex hull of the observed positions",
        "every destination lies in the closed convex hull of the robot's own and observed positions",
        "gather42",
        _A1,
        ALG1_MODEL,
        "search",
    ),
    Claim(
        "symmetry-broken",
        "Section 4.1, High-Level Idea",
        "Symmetric configurations that could prevent progress are handled through carefully designed waiting "
        "rules, ensuring that symmetry is eventually broken even under adversarial defected observations.",
        "no fair execution stays symmetric for ever without gathering: refuted by a valid lasso that never "
        "gathers in which every configuration has a symmetry (an isometry other than the identity maps the "
        "positions, with their multiplicities, onto themselves)",
        "gather42",
        _A1,
        ALG1_MODEL,
        "search",
    ),
    *ALGORITHM2_CLAIMS,
    Claim(
        "sim-42-collinear",
        "Section 7.1",
        "The horizontal span decreases monotonically and almost linearly across synchronous rounds",
        "on the paper's random (4,2) collinear runs, the horizontal span decreases every round, about linearly",
        "gather42",
        _A1,
        "FSYNC (4,2), pseudorandom initial configuration and views",
        "simulation",
    ),
    Claim(
        "sim-42-area",
        "Section 7.1",
        "The area of the convex hull decreases monotonically across synchronous rounds",
        "on the paper's random (4,2) non-collinear runs, the hull area decreases every round",
        "gather42",
        _A1,
        "FSYNC (4,2), pseudorandom initial configuration and views",
        "simulation",
    ),
    Claim(
        "sim-nk-horizontal",
        "Section 7.2",
        "Horizontal convergence remains tightly bounded (approximately 500-650 steps) and exhibits only mild "
        "growth with increasing N.",
        "average steps until the horizontal width is below 0.1, N = 5, 7, ..., 49, 5 seeds: between about 500 "
        "and 650, growing mildly with N",
        "golines",
        _A2,
        "ASYNC, K in [1, N-2] per activation, pseudorandom scheduler",
        "simulation",
    ),
    Claim(
        "sim-nk-vertical",
        "Section 7.2",
        "Vertical convergence shows a more pronounced dependence on swarm size, reaching several thousand steps "
        "for larger values of N.",
        "average steps until the vertical span is below 0.1, 17 seeds: several thousand for large N",
        "golines",
        _A2,
        "ASYNC, K in [1, N-2] per activation, pseudorandom scheduler",
        "simulation",
    ),
)


#: Claims any robogram can be checked against (``verify check ... --algorithm mod:fn``):
#: the properties the paper relies on for both of its algorithms.
GENERIC_CLAIMS: tuple[Claim, ...] = (
    Claim(
        "generic/gathers",
        "-",
        "the robots gather in finite time",
        "no fair execution repeats for ever without gathering (refuted by a valid loop)",
        "*",
        ("default",),
        "the model given on the command line",
        "search",
    ),
    Claim(
        "generic/span",
        "-",
        "the span does not increase",
        "the largest distance between two robots never grows",
        "*",
        ("default",),
        "the model given on the command line",
        "search",
    ),
    Claim(
        "generic/hull",
        "-",
        "destinations lie within the convex hull of the observed positions",
        "every destination lies in the closed convex hull of the robot's own and observed positions",
        "*",
        ("default",),
        "the model given on the command line",
        "search",
    ),
)

#: The paper numbers the lemmas of Section 6.3 both 7-9 and 2.1-2.3.
ALIASES = {"lemma-2.1": "lemma-7", "lemma-2.2": "lemma-8", "lemma-2.3": "lemma-9"}


def resolve(name: str) -> list[Claim]:
    """The claims a name stands for: an id, an alias (``lemma-2.1``), or a claim of the
    paper with several readings (``lemma-5`` gives each reading of Lemma 5)."""
    name = ALIASES.get(name, name)
    every = CLAIMS + GENERIC_CLAIMS + tuple(USER_CLAIMS.values())
    found = [c for c in every if c.id == name] or [c for c in every if c.id.split("/")[0] == name]
    if not found:
        raise KeyError(name)
    return found


def claims_named(name: str | Claim) -> list[Claim]:
    """The claims a name stands for, in any case: an id (``lemma-5/strict``), a lemma with
    several readings (``lemma-5``) or an alias (``lemma-2.1``); UsageError for an unknown
    name, with the nearest names."""
    if isinstance(name, Claim):
        return [name]
    if name in USER_CLAIMS:  # ids of yours are case-sensitive module:function names
        return [USER_CLAIMS[name]]
    every = CLAIMS + GENERIC_CLAIMS
    spelled = {c.id.lower(): c.id for c in every} | {c.id.split("/")[0].lower(): c.id.split("/")[0] for c in every}
    try:
        return resolve(spelled.get(name.lower(), name.lower()))
    except KeyError:
        pass
    names = sorted({c.id.lower() for c in every} | {c.id.split("/")[0].lower() for c in every} | set(ALIASES))
    hint = did_you_mean(name, names, 3)
    raise UsageError(f"unknown claim {name!r}{hint} (`verify list` shows the claims: ids, or e.g. lemma-5, lemma-2.1)")
