"""A search split into independent tasks, and one task run to its findings as data.

A task is one seeded batch of random executions, or one start configuration of the
exhaustive search. The split depends only on the search's description (claim, variant,
method, seed, reading, and its budget in work units: runs, batch size, starts, rounds per
start), never on time or on the number of workers, so every worker count computes the
same tasks and the union of their findings is the same set.

A task's result is plain data (JSON values: encoded traces and integer statistics), so
it crosses process and machine boundaries and fits in a checkpoint file; the driver
(:mod:`verify.split_search`) replays and saves the findings.
"""

from __future__ import annotations

import dataclasses
import hashlib
import random
import time
from dataclasses import dataclass
from typing import Any

from algorithms.field import parse_number
from algorithms.geometry.canonical import sized_key
from algorithms.geometry.point import Point, parse_point
from verify.claims.breaks import RELATIVE_TO_START, lasso_breaks, step_breaks_as
from verify.claims.premises import PREMISES
from verify.claims.readings import MODEL_VARIANTS
from verify.claims.registry import Claim
from verify.claims.replay import replay_trace
from verify.model.generators import SHAPES, configuration, shrink_within
from verify.model.trace import encode_config, encode_trace, rounds_as_events
from verify.searches.explore import explore
from verify.searches.random_search import DELTA, random_search, shapes_for, within_delta
from verify.verdicts.exhaustive import explore_model

__all__ = [
    "SPLIT_METHODS",
    "Budget",
    "batch_seed",
    "Group",
    "Task",
    "TaskResult",
    "groups_for",
    "run_task",
    "search_tasks",
]

#: The methods whose search splits into independent tasks.
SPLIT_METHODS = ("random", "exhaustive")


@dataclass(frozen=True, slots=True)
class Budget:
    """The work of a search, in units that do not depend on time or workers."""

    runs: int = 200  # random executions per claim and variant
    batch: int = 10  # random executions per task
    starts: int = 40  # start configurations of the exhaustive search (one task each)
    rounds: int = 500  # rounds applied at most from each start
    depth: int = 4  # rounds explored from each start
    #: Exhaustive search: fractions of the way where a non-rigid move may also stop
    #: (trace-file numbers; empty: rigid moves).
    stops: tuple[str, ...] = ()

    def to_json(self) -> dict[str, Any]:
        d = dataclasses.asdict(self)
        d["stops"] = list(self.stops)
        return d


@dataclass(frozen=True, slots=True)
class Group:
    """One search of one claim (and variant) by one method: the unit a verdict is about."""

    claim: str
    variant: str | None
    method: str
    algorithm: str
    seed: int
    reading: str = "stated"

    @property
    def name(self) -> str:
        return f"{self.claim}/{self.variant or '-'}/{self.method}/{self.reading}"


@dataclass(frozen=True, slots=True)
class Task:
    """One independent piece of a group: batch ``index`` of random runs, or start ``index``."""

    id: str
    group: Group
    index: int
    budget: Budget
    #: The exhaustive search's start configuration, as trace-file numbers.
    start: tuple[tuple[str, str], ...] | None = None


#: What a task returns: {"id": ..., "findings": [encoded trace, ...], "stats": {name: int}}.
TaskResult = dict[str, Any]


def groups_for(claim: Claim, method: str, seed: int, reading: str = "stated") -> list[Group]:
    """The groups of one claim and method: one per variant the claim names."""
    return [Group(claim.id, v, method, claim.algorithm or "", seed, reading) for v in claim.variants or (None,)]


def _reading(group: Group) -> tuple[str, str, bool] | None:
    if group.reading == "stated":
        return None
    return MODEL_VARIANTS.get(group.algorithm, {}).get(group.reading)


def batch_seed(group: Group, index: int) -> int:
    """The seed of batch ``index``: a hash of the group and the index, 32 bits."""
    text = f"{group.claim}/{group.variant}/{group.seed}/{group.reading}/batch {index}"
    return int.from_bytes(hashlib.sha256(text.encode()).digest()[:4], "big")


def search_tasks(group: Group, budget: Budget) -> list[Task]:
    """The independent tasks of ``group``, in a fixed order."""
    if group.method == "random":
        count = -(-budget.runs // budget.batch)
        return [Task(f"{group.name}/batch-{i:04d}", group, i, budget) for i in range(count)]
    if group.method == "exhaustive":
        rng = random.Random(f"{group.claim}/{group.seed}")
        shapes = shapes_for(group.claim) or SHAPES
        tasks = []
        for i in range(budget.starts):
            config = configuration(rng, 4, shapes)
            if within_delta(group.claim):  # Lemma 6's premise: all within delta of each other
                config = shrink_within(config, DELTA)
            start = tuple((x, y) for x, y in encode_config(config))
            tasks.append(Task(f"{group.name}/start-{i:04d}", group, i, budget, start))
        return tasks
    raise ValueError(f"the {group.method} search does not split into tasks")


def run_task(task: Task, deadline: float | None = None) -> TaskResult:
    """Run one task; ``deadline`` (seconds since the epoch) truncates it, and the stats
    then say ``complete: 0``. Returns findings as encoded traces."""
    if task.group.method == "random":
        return _random_task(task, deadline)
    return _explore_task(task, deadline)


def _left(deadline: float | None) -> float:
    return float("inf") if deadline is None else max(0.0, deadline - time.time())


def _random_task(task: Task, deadline: float | None) -> TaskResult:
    g, b = task.group, task.budget
    runs = min(b.batch, b.runs - task.index * b.batch)
    seed = batch_seed(g, task.index)
    out = random_search(g.claim, g.algorithm, g.variant, _left(deadline), seed, max_runs=runs, reading=_reading(g))
    findings = []
    if out.found is not None:
        meta = dict(out.found.meta)
        meta["found_by"] = (
            f"verify search {g.claim} --method random --seed {g.seed}: batch {task.index} "
            f"(batch seed {seed}), run {out.stats['runs']} of the batch"
        )
        findings.append(encode_trace(dataclasses.replace(out.found, meta=meta)))
        stats = {"runs": int(str(out.stats["runs"])), "steps": 0, "gathered_runs": 0, "complete": 1}
    else:
        s = out.stats
        steps = s.get("rounds", s.get("events", 0))
        stats = {
            "runs": int(str(s["runs"])),
            "steps": int(str(steps)),
            "gathered_runs": int(str(s["gathered_runs"])),
            "complete": int(not s["budget_exhausted"]),
        }
        if "premise_states" in s:
            stats.update(premise_states=int(str(s["premise_states"])), states=int(str(s["states"])))
    return {"id": task.id, "findings": findings, "stats": stats}


def _explore_task(task: Task, deadline: float | None) -> TaskResult:
    g, b = task.group, task.budget
    assert task.start is not None
    reading = _reading(g) or ("fsync", "others", False)
    as_events = reading[0] == "async"
    stops = tuple(parse_number(f) for f in b.stops)
    model = explore_model(g.algorithm, reading, stops)
    start = _decode_start(task.start)
    t_end = time.monotonic() + _left(deadline)
    rule = reading[1] if as_events else None
    breaks = step_breaks_as(g.claim, rule)
    premise = PREMISES.get(g.claim)  # a premise about states (one about cycles is counted where cycles are kept)
    premise = premise if premise is not None and premise.cycle is None else None
    met: set[object] = set()  # the classes reached that meet the claim's premise

    def visit(config: tuple[Point, ...]) -> None:
        if premise is not None and premise.holds(config, model.delta):
            met.add(sized_key(config, model.agreement))

    out = explore(
        g.algorithm,
        g.variant,
        model,
        start,
        b.depth,
        t_end,
        g.claim,
        breaks,
        b.rounds,
        stops,
        lasso_breaks(g.claim, rule),
        g.claim not in RELATIVE_TO_START,
        visit if premise is not None and not premise.start_only else None,
    )
    findings = []
    if out.found is not None:
        found = rounds_as_events(out.found, reading[1]) if as_events else out.found
        if found.loop is not None:
            expect = {"never_gathers": True}
        else:  # the round that breaks a one-round claim may itself gather the robots
            expect = {"gathered": replay_trace(found).gathered_at is not None}
        trace = dataclasses.replace(
            found,
            expect=expect,
            meta={
                "title": f"exhaustive search found an execution that breaks {g.claim}",
                "found_by": f"verify search {g.claim} --method exhaustive --seed {g.seed} "
                f"--max-depth {b.depth}" + (f" --stops {','.join(b.stops)}" * bool(b.stops)) + f": start {task.index}",
            },
        )
        findings.append(encode_trace(trace))
    # Only the deadline truncates a task: the depth and the rounds bound are its work.
    finished = out.found is not None or out.complete or out.states >= b.rounds or time.monotonic() <= t_end
    stats = {
        "rounds_applied": out.states,
        "canonical_states": out.distinct,
        "exhausted": int(out.complete),
        "complete": int(finished),
    }
    if premise is not None:
        stats["premise_met"] = int(premise.holds(start, model.delta)) if premise.start_only else len(met)
    return {"id": task.id, "findings": findings, "stats": stats}


def _decode_start(start: tuple[tuple[str, str], ...]) -> tuple[Point, ...]:
    """The start configuration back from its trace-file numbers."""
    return tuple(parse_point(list(p)) for p in start)
