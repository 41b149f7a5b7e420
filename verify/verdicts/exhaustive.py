"""Verdicts from the bounded exhaustive search of round-based executions (verify/searches/explore.py)."""

from __future__ import annotations

import dataclasses
import random
import time
from fractions import Fraction
from pathlib import Path

from algorithms.field import QSqrt3, exact, format_number
from algorithms.geometry.canonical import IntKey, sized_key
from verify.claims.breaks import EVENTUAL, RELATIVE_TO_START, lasso_breaks, step_breaks_as
from verify.claims.premises import PREMISES, premise_note
from verify.claims.registry import Claim
from verify.claims.replay import replay_trace
from verify.claims.verdict import CheckResult, Verdict, combined
from verify.model.generators import SHAPES, configuration, shrink_within
from verify.model.model import Model
from verify.model.semantics import Configuration
from verify.model.trace import Trace, rounds_as_events
from verify.searches.choices import frame_words, probe_frames
from verify.searches.explore import explore
from verify.searches.random_search import shapes_for, within_delta
from verify.verdicts.bounds import (
    DEFAULT_BOUNDS,
    EXPLORE_DEPTH,
    EXPLORE_STARTS,
    EXPLORE_STOPS,
    EXPLORE_STOPS_DEPTH,
    EXPLORE_WORK,
    Bounds,
)
from verify.verdicts.evidence import confirm

#: The search of ``verify check`` whose moves may also stop at exactly delta travelled
#: (:func:`verify.searches.explore.explore`, ``at_delta``): such a stop adjoins a square
#: root, and a configuration costs about ten times as much in the field it makes, so it
#: searches the first EXPLORE_DELTA_STARTS starts, to EXPLORE_DELTA_DEPTH rounds, at most
#: EXPLORE_DELTA_WORK configurations computed.
EXPLORE_DELTA_STARTS = 12
EXPLORE_DELTA_DEPTH = 2
EXPLORE_DELTA_WORK = 10_000


def explore_both(
    claim: Claim,
    variant: str | None,
    budget: float,
    seed: int,
    folder: Path,
    save: bool,
    cmd: str,
    reading: tuple[str, str, bool] = ("fsync", "others", False),
    user: tuple[str, Model] | None = None,
    bounds: Bounds = DEFAULT_BOUNDS,
) -> CheckResult:
    """The exhaustive search of ``verify check``: rigid moves to EXPLORE_DEPTH rounds, then
    moves that may also stop at EXPLORE_STOPS to EXPLORE_STOPS_DEPTH rounds (``bounds``: a
    robogram of yours may have others), then moves that may also stop at exactly delta
    travelled, from fewer starts to fewer rounds (EXPLORE_DELTA_STARTS, EXPLORE_DELTA_DEPTH,
    EXPLORE_DELTA_WORK). ``user``: a robogram of yours (its id) and its model, instead of
    the claim's algorithm."""
    t_end = time.monotonic() + budget  # the work bounds end both searches; ``budget`` seconds cap them together
    depth = bounds.max_depth
    rigid = explore_verdict(claim, variant, budget, seed, folder, save, cmd, depth, reading, (), user)
    if rigid.verdict is not Verdict.NOT_REFUTED or reading[2] or (user is not None and user[1].rigid):
        return rigid  # a rigid model has no stops
    if not bounds.stops:
        return rigid
    left = max(0.0, t_end - time.monotonic())
    stops = explore_verdict(
        claim, variant, left, seed, folder, save, cmd, min(depth, EXPLORE_STOPS_DEPTH), reading, bounds.stops, user
    )
    if stops.verdict is not Verdict.NOT_REFUTED:
        return stops
    left = max(0.0, t_end - time.monotonic())
    exactly = explore_verdict(
        claim,
        variant,
        left,
        seed,
        folder,
        save,
        cmd,
        min(depth, EXPLORE_DELTA_DEPTH),
        reading,
        bounds.stops,
        user,
        at_delta=True,
        starts=EXPLORE_DELTA_STARTS,
        work=EXPLORE_DELTA_WORK,
    )
    if exactly.verdict is not Verdict.NOT_REFUTED:
        return exactly
    fractions = ", ".join(map(format_number, bounds.stops))
    return combined(
        [
            dataclasses.replace(rigid, method="exhaustive search, rigid moves (bounded)"),
            dataclasses.replace(stops, method=f"exhaustive search, stops at {fractions} (bounded)"),
            dataclasses.replace(exactly, method=f"exhaustive search, stops at {fractions} and at delta (bounded)"),
        ]
    )


def _rounds(k: int) -> str:
    return "1 round" if k == 1 else f"{k} rounds"


def _reach(full: int, deeper: int, finished: int) -> str:
    """How deep the starts were searched: every one to ``full`` rounds, ``deeper`` of them
    one round deeper, ``finished`` of them to the end of their tree."""
    if not full:
        return f"{deeper} of them to 1 round, the others not at all"
    return (
        f"every one to {_rounds(full)}"
        + (f" (for {finished} of them that is their whole tree)" if finished else "")
        + (f", {deeper} of them to {_rounds(full + 1)}" if deeper else "")
    )


def _confirm_found(
    claim: Claim,
    variant: str | None,
    found: Trace,
    reading: tuple[str, str, bool],
    as_events: bool,
    seed: int,
    depth: int,
    folder: Path,
    save: bool,
    cmd: str,
    stats: dict[str, int],
    user: tuple[str, Model] | None,
    algorithm: str,
) -> CheckResult:
    """A finding of the exhaustive search, replayed and saved (as events under ASYNC)."""
    found_trace = rounds_as_events(found, reading[1]) if as_events else found
    if found_trace.loop is not None:
        expect: dict[str, bool] = {"never_gathers": True}
    else:
        expect = {"gathered": replay_trace(found_trace).gathered_at is not None}
    trace = dataclasses.replace(
        found_trace,
        expect=expect,
        meta={
            "title": f"exhaustive search found an execution that breaks {claim.id}",
            "found_by": f"verify.searches.explore, seed {seed}, depth {depth}",
        },
    )
    return confirm(
        claim,
        variant,
        trace,
        folder,
        save,
        "exhaustive search, counterexample replayed",
        stats,
        cmd,
        algorithm if user is not None else None,
    )


def explore_model(algorithm: str, reading: tuple[str, str, bool], stops: tuple[QSqrt3, ...]) -> Model:
    """The model the exhaustive search plays: the algorithm's own (4 robots), with rigid
    moves when no stop fractions are given; under ASYNC, SSYNC rounds (each is an ASYNC
    execution), rewritten as events when a finding is saved."""
    scheduler = "ssync" if reading[0] == "async" else reading[0]
    rigid = not stops or reading[2]
    delta = exact(Fraction(1, 10))  # rigid moves do not need it; claims speak of it (Lemma 6)
    if algorithm == "golines":
        return Model(scheduler, 4, (1, 2), rigid, delta, "y-axis", reading[1])
    return Model(scheduler, 4, (2, 2), rigid, delta, "none", reading[1])


def explore_verdict(
    claim: Claim,
    variant: str | None,
    budget: float,
    seed: int,
    folder: Path,
    save: bool,
    cmd: str,
    depth: int = EXPLORE_DEPTH,
    reading: tuple[str, str, bool] = ("fsync", "others", False),
    stops: tuple[QSqrt3, ...] = EXPLORE_STOPS,
    user: tuple[str, Model] | None = None,
    at_delta: bool = False,
    starts: int | None = None,
    work: int | None = None,
) -> CheckResult:
    """Every legal adversary choice of each round (views, destinations, each robot's frame
    the global axes or a probe frame of the model's group where it gives another destination,
    stops at the given fractions, and with ``at_delta`` at exactly delta travelled), depth
    first from ``starts`` (default EXPLORE_STARTS) generated configurations, all of them to
    one round, then all to two, and so on up to ``depth`` rounds or the work bound (``work``
    configurations computed, default EXPLORE_WORK): for an eventual claim a lasso that never
    gathers, for any other claim a round that breaks it. ``reading``: the (scheduler, view
    rule) played. ``user``: a robogram of yours (its id) and its model: its scheduler (ASYNC
    played as SSYNC rounds), robots, K, agreement and delta; rigid when no stops are given."""
    count = EXPLORE_STARTS if starts is None else starts
    bound = EXPLORE_WORK if work is None else work
    rng = random.Random(f"{claim.id}/{seed}")
    if user is not None:
        algorithm, given = user
        as_events = given.scheduler == "async"
        model = dataclasses.replace(
            given, scheduler="ssync" if as_events else given.scheduler, rigid=given.rigid or not stops
        )
        reading = (given.scheduler, given.view_rule, given.rigid)
    else:
        algorithm = claim.algorithm or ""
        as_events = reading[0] == "async"
        model = explore_model(algorithm, reading, stops)
    shapes = shapes_for(claim.id) or SHAPES
    t_end = time.monotonic() + budget
    n = 4 if user is None else model.n
    initial = [configuration(rng, n, shapes) for _ in range(count)]
    if within_delta(claim.id) and model.delta is not None:  # Lemma 6's premise: all within delta
        initial = [shrink_within(c, model.delta) for c in initial]
    frames = probe_frames(model)
    classes: set[IntKey] = set()
    states = computed = 0
    premise = PREMISES.get(claim.id)  # a premise about states (one about cycles is counted where cycles are kept)
    premise = premise if premise is not None and premise.cycle is None else None
    premise_classes: set[object] = set()  # the classes reached that meet the claim's premise

    def visit(config: Configuration) -> None:
        if premise is not None and premise.holds(config, model.delta):
            premise_classes.add(sized_key(config, model.agreement))  # a premise may speak of size (delta)

    # Iterative deepening over the starts: every start one round deep, then every start two
    # rounds deep, and so on, so that the work bound leaves every start searched to the same
    # depth (and some a round deeper) rather than a few starts searched deep and the rest not
    # at all. reached[i]: the depth start i was searched to in full; finished: starts whose
    # whole tree ended before the depth bound (reached: the bound).
    reached = [0] * len(initial)
    finished: set[int] = set()
    out_of_work = by_clock = False
    for d in range(1, depth + 1):
        for i, start in enumerate(initial):
            if i in finished:
                continue
            if computed >= bound or time.monotonic() > t_end:
                out_of_work, by_clock = True, computed < bound
                break
            out = explore(
                algorithm,
                variant,
                model,
                start,
                d,
                t_end,
                claim.id,
                step_breaks_as(claim.id, reading[1] if as_events else None),
                max_work=bound - computed,
                stops=stops,
                accept=lasso_breaks(claim.id, reading[1] if as_events else None),
                prune=claim.id not in RELATIVE_TO_START,
                classes=classes,
                visit=visit if premise is not None and not premise.start_only else None,
                frames=frames,
                at_delta=at_delta,
            )
            states += out.states
            computed += out.computed
            if out.found is not None:
                return _confirm_found(
                    claim,
                    variant,
                    out.found,
                    reading,
                    as_events,
                    seed,
                    d,
                    folder,
                    save,
                    cmd,
                    {"starts": i + 1, "rounds_applied": states},
                    user,
                    algorithm,
                )
            if computed >= bound or time.monotonic() > t_end:
                # this start's search to depth d was cut short, by the work bound or by the clock
                out_of_work, by_clock = True, computed < bound
                break
            reached[i] = d
            if out.complete:  # its whole tree: as good as searched to any depth
                finished.add(i)
                reached[i] = depth
        if out_of_work or len(finished) == len(initial):
            break
    full = min(reached)
    deeper = sum(1 for i, r in enumerate(reached) if i not in finished and r > full)
    stats = {
        "starts": len(initial),
        "rounds_applied": states,
        "configurations_computed": computed,
        "canonical_states": len(classes),
        "depth": depth,
        "depth_of_every_start": full,
        "starts_one_round_deeper": deeper,
        **({"budget_exhausted": True} if by_clock else {}),  # the clock, not the work bound, stopped it
    }
    note = ""
    if premise is not None:
        if premise.start_only:
            met = sum(1 for c in initial if premise.holds(c, model.delta))
            note = "; " + premise_note(claim.id, met, len(initial), "starts")
        else:
            met = len(premise_classes)
            note = "; " + premise_note(claim.id, met, len(classes), "distinct configurations")
        stats["premise_met"] = met
    delta = format_number(model.delta) if model.delta is not None else ""
    moves = (
        "rigid moves"
        if model.rigid
        else "moves that reach their destination or stop at "
        + ", ".join(format_number(f) for f in stops)
        + f" of the way (when that travels at least delta = {delta})"
        + (
            " or at exactly delta travelled (by one robot of one round of an execution at most, when that "
            "adjoins a square root)"
            if at_delta
            else ""
        )
    )
    return CheckResult(
        claim.id,
        variant,
        Verdict.NOT_REFUTED,
        "exhaustive search (bounded)",
        ("no explored round breaks the claim " if claim.id not in EVENTUAL else "no lasso that breaks the claim ")
        + f"within {depth} rounds of {len(initial)} generated configurations, searched a round deeper at a "
        f"time: {_reach(full, deeper, len(finished))}"
        + f": every view assignment and destination, {moves}, {frame_words(model, frames)}; "
        "configurations identified modulo "
        f"{'y-preserving similarities' if model.agreement == 'y-axis' else 'similarity'} and relabelling "
        f"({states} rounds applied, {computed} configurations computed, {len(classes)} distinct configurations"
        + (
            f"; cut short by {'the clock' if by_clock else f'the bound of {bound} configurations computed'}"
            if out_of_work
            else ""
        )
        + ")"
        + (" (SSYNC rounds, which are ASYNC executions)" if as_events else "")
        + note,
        cmd,
        None,
        stats,
    )
