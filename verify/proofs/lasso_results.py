"""What the lasso synthesis returns: its budget, its counts, its result (frozen values).

:func:`verify.proofs.lasso_synthesis.synthesize_lasso` takes a :class:`LassoBudget` and
returns a :class:`LassoResult`, whose :class:`LassoCounts` say what was enumerated and what
the solvers answered, so that a "none" can say exactly what was searched.
"""

from __future__ import annotations

from collections.abc import Mapping
from dataclasses import dataclass, field, fields
from typing import Any

from verify.claims.replay import ReplayResult
from verify.model.model import Model
from verify.model.trace import Trace

__all__ = ["FRAMES", "STOPS", "LassoBudget", "LassoCounts", "LassoResult", "lasso_sentence"]

FRAMES = ("common", "mirrored")
STOPS = ("rigid", "short")


@dataclass(frozen=True, slots=True)
class LassoBudget:
    """How much the synthesis may do: the solvers' deterministic resource limits per query
    (``cvc5_rlimit`` 0: z3 only), the most queries and z3 resource units in all (then the
    result is incomplete, and says so), and wall-clock guards: one per query that only
    protects against a solver running past its limit (a query it stops counts as killed),
    and ``seconds`` for the whole search (None: no clock at all; ``verify search``'s time
    budget), which makes a search it stops incomplete."""

    z3_rlimit: int = 1_000_000
    cvc5_rlimit: int = 300_000
    max_queries: int = 100_000
    #: z3's resource units in all (None: no bound but max_queries)
    max_work: int | None = None
    guard_seconds: float = 120.0
    #: cvc5 can run past its resource limit on a hard query: its own, shorter guard
    cvc5_guard_seconds: float = 2.0
    seconds: float | None = None


@dataclass(frozen=True, slots=True)
class LassoCounts:
    """What was enumerated and what the solvers answered."""

    #: complete discrete patterns (k rounds and a closing similarity) sent to the solver
    patterns: int = 0
    #: prefixes asked (one robot's choice, part of a round, a configuration's coincidences)
    prefixes: int = 0
    sat: int = 0
    unsat: int = 0
    unknown: int = 0
    #: of these, queries the wall-clock guard stopped (counted in unknown too)
    killed: int = 0
    #: queries z3 left unknown and cvc5 decided
    by_cvc5: int = 0
    #: patterns and prefixes skipped as relabelled copies of ones asked
    symmetric: int = 0
    #: closings skipped because some robot would never act (unfair)
    unfair: int = 0
    #: sat models whose numbers could not be made exact or whose trace did not replay
    rejected: int = 0
    #: lassos that replay but do not break the claim searched for (the search goes on)
    passed_over: int = 0
    #: the C0 coincidence patterns and frame normalisations started
    starts: int = 0
    #: z3's resource units spent in all (deterministic: the same on every machine)
    z3_work: int = 0
    #: the most z3 spent on one query (what the resource limit must allow)
    z3_peak: int = 0

    @property
    def queries(self) -> int:
        return self.patterns + self.prefixes


@dataclass(frozen=True, slots=True)
class LassoResult:
    """The outcome of :func:`synthesize_lasso`.

    ``status``: ``"found"`` (``trace`` replays as a valid never-gathering loop),
    ``"none"`` (every pattern up to ``rounds`` rounds decided unsat: no such lasso with
    these choices), or ``"incomplete"`` (some query unknown, a model rejected, or the
    query budget spent)."""

    status: str
    trace: Trace | None
    counts: LassoCounts
    rounds: int
    algorithm: str
    variant: str | None
    model: Model
    frames: str
    stops: str
    #: the replay of the found trace (valid loop, never gathers), and of its JSON form
    replay: ReplayResult | None = field(default=None, compare=False, repr=False)
    json_replay: ReplayResult | None = field(default=None, compare=False, repr=False)
    #: why the found trace could not be written as a file, if it could not
    json_error: str | None = None
    #: the found lasso in words: one line per robot and round, the closing similarity
    pattern: tuple[str, ...] = ()
    #: the field of the found numbers: generator names, minimal polynomials, intervals
    field_text: str | None = None
    seconds: float = 0.0
    #: per rounds k = 1..rounds: the counts of that k alone
    per_k: tuple[LassoCounts, ...] = ()
    #: the claim the lasso had to break (None: never gathering was enough)
    claim: str | None = None
    #: what ended an incomplete search early: "queries", "work" or "time" (None: nothing)
    stopped: str | None = None
    budget: LassoBudget = field(default_factory=LassoBudget)

    def facts(self) -> dict[str, Any]:
        """What was searched and what came of it, as data (no times: the same search gives
        the same facts on every machine, as long as no wall-clock guard fired)."""
        m = self.model
        return {
            "status": self.status,
            "rounds": self.rounds,
            "rounds_searched": len(self.per_k),
            "scheduler": m.scheduler,
            "n": m.n,
            "k": list(m.k),
            "view_rule": m.view_rule,
            "agreement": m.agreement,
            "rigid": m.rigid,
            "frames": self.frames,
            "stops": self.stops,
            "claim": self.claim,
            "stopped": self.stopped,
            "z3_rlimit": self.budget.z3_rlimit,
            "cvc5_rlimit": self.budget.cvc5_rlimit,
            "max_queries": self.budget.max_queries,
            "max_work": self.budget.max_work,
            **{f.name: getattr(self.counts, f.name) for f in fields(LassoCounts)},
            "queries": self.counts.queries,
        }

    def evidence(self) -> str:
        """One sentence: what was searched and what came of it."""
        return lasso_sentence(self.facts())


_MOVES = {
    ("rigid", True): "rigid moves",
    ("rigid", False): "every move reaching its destination",
    ("short", False): "moves that reach their destination or stop short",
}


def _plural(n: int, word: str, ending: str = "s") -> str:
    return f"{n:,} {word}" + ("" if n == 1 else ending)


def lasso_sentence(f: Mapping[str, Any]) -> str:
    """The one rendering of a lasso search's facts (:meth:`LassoResult.facts`): what was
    enumerated, what the solvers answered, and what the outcome means. "No lasso" is
    worded as what it is, evidence about these choices, never a proof of gathering."""
    k = f["k"]
    kk = f"K = {k[0]}" if k[0] == k[1] else f"K in [{k[0]}, {k[1]}]"
    what = (
        f"{f['n']} robots, {kk} (view rule {f['view_rule']}), {f['agreement']} agreement, "
        f"{_MOVES[f['stops'], f['rigid']]}, "
        f"{f['frames']} frames"
    )
    asked = (
        f"{_plural(f['patterns'], 'pattern')} and {_plural(f['prefixes'], 'prefix', 'es')} asked ({f['sat']} sat, "
        f"{f['unsat']} unsat, {f['unknown']} unknown"
        + (f", of which {f['killed']} stopped by the wall-clock guard" if f["killed"] else "")
        + (f"; {f['by_cvc5']} decided by cvc5 where z3 gave up" if f["by_cvc5"] else "")
        + f"), {f['symmetric']} relabelled copies and {f['unfair']} unfair closings skipped"
        + (f", {f['rejected']} models rejected" if f["rejected"] else "")
        + (f", {_plural(f['passed_over'], 'lasso')} found that do not break {f['claim']}" if f["passed_over"] else "")
    )
    solvers = f"z3 within {f['z3_rlimit']:,} resource units per query" + (
        f", then cvc5 within {f['cvc5_rlimit']:,}" if f["cvc5_rlimit"] else ", no cvc5"
    )
    rounds = f"{f['rounds']} {f['scheduler'].upper()} round" + ("s" if f["rounds"] != 1 else "")
    if f["status"] == "found":
        return f"a lasso synthesized and replayed exactly ({what}; {asked}; {solvers})"
    if f["status"] == "none":
        return (
            f"no lasso of at most {rounds} with these choices ({what}): every pattern decided unsat"
            + (f" or its lasso passed over (it does not break {f['claim']})" if f["passed_over"] else "")
            + f"; {asked}; {solvers}. Evidence about these choices, not a proof of gathering: longer "
            "lassos, other frames and stops, ASYNC interleavings and executions that never repeat are not covered"
        )
    bound = {
        "queries": f"the bound of {f['max_queries']:,} queries was reached",
        "work": f"the bound of {f['max_work']:,} z3 resource units was reached" if f["max_work"] else "",
        "time": "the time budget ran out",
    }.get(f["stopped"] or "", "")
    if bound:
        searched = f["rounds_searched"]
        why = f"{bound} among the lassos of {searched} round" + ("s" if searched != 1 else "")
    else:
        why = "some query stayed unknown or some model was rejected"
    return (
        f"no lasso found, and the search is incomplete ({why}): lassos of at most {rounds} ({what}); {asked}; {solvers}"
    )
