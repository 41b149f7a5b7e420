"""The driver of a split search: tasks to an executor, findings saved, a checkpoint kept.

Every finding a task returns is replayed exactly and saved under the findings folder as
soon as it arrives (one file per distinct execution, written atomically, an existing file
of the same name kept), then the checkpoint records the task as done. SIGINT or SIGTERM
stops the workers within a fraction of a second; the checkpoint is written, partial
statistics are printed, and :class:`Interrupted` tells the command line to exit 130.
``resume=True`` reads the checkpoint and runs only the tasks it does not list, so an
interrupted search finishes with the same findings as an uninterrupted one.
"""

from __future__ import annotations

import contextlib
import dataclasses
import signal
import time
from collections.abc import Iterator, Sequence
from dataclasses import dataclass, field
from pathlib import Path
from typing import Any, TextIO

from verify.claims.premises import PREMISES, premise_note
from verify.claims.registry import Claim, resolve
from verify.claims.replay import replay_trace
from verify.claims.verdict import CheckResult, Verdict
from verify.errors import CheckpointError, TraceFormatError, UsageError
from verify.errors import Interrupted as RunInterrupted
from verify.model.trace_reader import decode_trace
from verify.scale.checkpoint import checkpoint_path, read_checkpoint, validate_result, write_checkpoint
from verify.scale.parallel import Executor
from verify.scale.tasks import Budget, Group, Task, TaskResult, search_tasks
from verify.searches.choices import frame_words
from verify.searches.findings import finding_name, save_finding
from verify.verdicts.evidence import confirm
from verify.verdicts.exhaustive import explore_model
from verify.verdicts.fresh import fresh_replay

__all__ = ["Interrupted", "SearchRun", "split_search"]

CHECKPOINT_EVERY = 1.0  # seconds at least between two checkpoint writes while running


class Interrupted(RunInterrupted):
    """The search was stopped by SIGINT or SIGTERM; what was found is saved."""

    def __init__(self, message: str, run: SearchRun) -> None:
        super().__init__(message)
        self.run = run


@dataclass
class SearchRun:
    """The state of one split search (mutable: it lives only inside the driver)."""

    groups: list[Group]
    budget: Budget
    tasks: list[Task]
    done: dict[str, TaskResult] = field(default_factory=dict)
    #: task id -> (file name, encoded trace) of each finding saved, in the task's order
    files: dict[str, list[tuple[str, dict[str, Any]]]] = field(default_factory=dict)
    unconfirmed: dict[str, int] = field(default_factory=dict)  # group name -> findings replay refused
    interrupted_by: str | None = None
    timed_out: bool = False
    _by_id: dict[str, Task] = field(default_factory=dict, repr=False)

    def task(self, task_id: str) -> Task:
        if len(self._by_id) != len(self.tasks):
            self._by_id = {t.id: t for t in self.tasks}
        return self._by_id[task_id]

    def signature(self) -> dict[str, Any]:
        return {
            "groups": [[g.claim, g.variant, g.method, g.algorithm, g.seed, g.reading] for g in self.groups],
            "budget": self.budget.to_json(),
        }

    def summary(self) -> str:
        findings = len({name for fs in self.files.values() for name, _ in fs})
        runs = sum(r["stats"].get("runs", 0) for r in self.done.values())
        rounds = sum(r["stats"].get("rounds_applied", 0) for r in self.done.values())
        return (
            f"{len(self.done)} of {len(self.tasks)} tasks done ({runs} random executions, {rounds} rounds "
            f"explored), {findings} finding file(s) saved"
        )


@contextlib.contextmanager
def _stop_on_signals(run: SearchRun) -> Iterator[None]:
    """SIGINT and SIGTERM only set a flag, which the executor polls: a signal never lands
    in the middle of writing a file."""

    def handler(signum: int, frame: object) -> None:
        del frame
        run.interrupted_by = signal.Signals(signum).name

    old = {s: signal.signal(s, handler) for s in (signal.SIGINT, signal.SIGTERM)}
    try:
        yield
    finally:
        for s, h in old.items():
            signal.signal(s, h)


def split_search(
    groups: Sequence[Group],
    budget: Budget,
    folder: Path,
    executor: Executor,
    *,
    resume: bool = False,
    checkpoint: Path | None = None,
    time_budget: float | None = None,
    stderr: TextIO | None = None,
) -> tuple[list[CheckResult], SearchRun]:
    """Run every task of ``groups``; one CheckResult per group, in order.

    ``time_budget`` (seconds, wall clock) truncates the search: unfinished tasks are left
    for ``--resume``, and the result then depends on the speed and number of workers.
    """
    run = SearchRun(list(groups), budget, [t for g in groups for t in search_tasks(g, budget)])
    ids = {t.id for t in run.tasks}
    if len(ids) != len(run.tasks):
        raise UsageError("a claim or method is named twice")
    sig = run.signature()
    path = checkpoint or checkpoint_path(folder, sig)
    folder.mkdir(parents=True, exist_ok=True)

    def note(text: str) -> None:
        if stderr is not None:
            print(f"verify: {text}", file=stderr, flush=True)

    if resume:
        if not path.exists():
            raise CheckpointError(f"no checkpoint to resume at {path} (the search finished, or never started)")
        for res in read_checkpoint(path, sig, ids).values():
            _record(run, res, folder)
        note(f"resuming from {path}: {len(run.done)} of {len(run.tasks)} tasks already done")
    elif path.exists():  # a fresh start replaces a checkpoint of this search, and no other file
        try:
            read_checkpoint(path, sig, ids)
        except CheckpointError as e:
            raise CheckpointError(f"{path} exists and is not a checkpoint of this search; not replaced ({e})") from None
        note(f"starting afresh: {path} will be replaced (pass --resume to continue it instead)")
    last = [0.0]  # the first result is checkpointed at once

    def on_result(res: TaskResult) -> None:
        _record(run, validate_result(res, ids), folder)
        if time.monotonic() - last[0] >= CHECKPOINT_EVERY:
            write_checkpoint(path, sig, run.done)
            last[0] = time.monotonic()

    deadline = None if time_budget is None else time.time() + time_budget

    def should_stop() -> bool:
        if deadline is not None and time.time() > deadline:
            run.timed_out = True
        return run.interrupted_by is not None or run.timed_out

    pending = [t for t in run.tasks if t.id not in run.done]
    with _stop_on_signals(run):
        try:
            executor.run(pending, deadline, on_result, should_stop, note)
        finally:
            # Always leave a checkpoint while work is left (also when a task failed).
            if len(run.done) < len(run.tasks):
                write_checkpoint(path, sig, run.done)
    if run.interrupted_by is not None:
        raise Interrupted(
            f"interrupted by {run.interrupted_by}: {run.summary()}; checkpoint {path} (continue with --resume)", run
        )
    if len(run.done) < len(run.tasks):
        run.timed_out = True
        note(f"the time budget ran out: {run.summary()}; checkpoint {path} (continue with --resume)")
    else:
        with contextlib.suppress(FileNotFoundError):
            path.unlink()
    return [_verdict(run, g, folder) for g in run.groups], run


def _claim(group: Group) -> Claim:
    return next(c for c in resolve(group.claim) if c.id == group.claim)


def _record(run: SearchRun, res: TaskResult, folder: Path) -> None:
    """Replay and save the findings of one task result; mark it done if it finished."""
    task = run.task(res["id"])
    saved = run.files.setdefault(task.id, [])
    for data in res["findings"]:
        trace = decode_trace(data)
        hits = [v for v in replay_trace(trace).violations if v.claim == task.group.claim]
        if not hits:
            run.unconfirmed[task.group.name] = run.unconfirmed.get(task.group.name, 0) + 1
            continue
        new = not (folder / finding_name(trace)).exists()
        try:
            path = save_finding(trace, folder)
        except TraceFormatError:  # replay refuses it: reported, never saved
            run.unconfirmed[task.group.name] = run.unconfirmed.get(task.group.name, 0) + 1
            continue
        if new and fresh_replay(path, task.group.claim)[0] is False:  # this process alone believes it
            path.unlink()
            run.unconfirmed[task.group.name] = run.unconfirmed.get(task.group.name, 0) + 1
            continue
        name = path.name
        if all(name != n for n, _ in saved):
            saved.append((name, data))
    if res["stats"]["complete"]:
        run.done[task.id] = res


def _verdict(run: SearchRun, g: Group, folder: Path) -> CheckResult:
    tasks = [t for t in run.tasks if t.group == g]
    results = [run.done[t.id] for t in tasks if t.id in run.done]
    found = [f for t in tasks for f in run.files.get(t.id, [])]
    files = list(dict.fromkeys(name for name, _ in found))
    total: dict[str, int] = {}
    for r in results:
        for k, v in r["stats"].items():
            total[k] = total.get(k, 0) + v
    stats: dict[str, Any] = {"tasks": len(tasks), "tasks_done": len(results), "findings": len(files)}
    stats.update({k: v for k, v in total.items() if k != "complete"})
    claim = _claim(g)
    cmd = f"verify search {g.claim} --method {g.method} --seed {g.seed}" + (
        f" --model {g.reading}" if g.reading != "stated" else ""
    )
    b = run.budget
    cut = "" if len(results) == len(tasks) else f"; cut short: {len(results)} of {len(tasks)} tasks done"
    if files:
        trace = decode_trace(found[0][1])
        label = "random search" if g.method == "random" else "exhaustive search"
        out = confirm(
            claim, g.variant, trace, folder, True, f"{label} ({len(tasks)} tasks), counterexample replayed", stats, cmd
        )
        if out.verdict is Verdict.REFUTED and len(files) > 1:
            out = dataclasses.replace(out, evidence=out.evidence + f" ({len(files)} distinct findings saved)")
        return dataclasses.replace(out, model=g.reading)
    if run.unconfirmed.get(g.name):
        return CheckResult(
            g.claim,
            g.variant,
            Verdict.UNKNOWN,
            f"{g.method} search (split)",
            f"the search reported {run.unconfirmed[g.name]} violation(s) that exact replay does not confirm{cut}",
            cmd,
            None,
            stats,
            g.reading,
        )
    if g.method == "random":
        unit = "rounds" if g.algorithm == "gather42" and g.reading not in ("async",) else "events"
        evidence = (
            f"no violation in {total.get('runs', 0)} random executions ({total.get('steps', 0)} {unit}, "
            f"seed {g.seed}, {len(tasks)} batches of {b.batch}{cut}); {total.get('gathered_runs', 0)} of them gathered"
        )
        if "premise_states" in total:
            evidence += "; " + premise_note(g.claim, total["premise_states"], total["states"])
        method = "random search (bounded, split)"
    else:
        evidence = (
            f"no execution breaking the claim within {b.depth} rounds of {len(tasks)} generated configurations "
            f"(every view assignment and destination, "
            + (f"moves that reach their destination or stop at {', '.join(b.stops)} of the way" * bool(b.stops))
            + ("rigid moves" * (not b.stops))
            + f", {frame_words(explore_model(g.algorithm, ('fsync', 'others', True), ()))}, modulo the frame "
            f"group and relabelling, at most {b.rounds} rounds "
            f"from each: {total.get('rounds_applied', 0)} rounds applied, {total.get('exhausted', 0)} starts "
            f"whose whole reachable space was explored{cut})"
        )
        if "premise_met" in total:
            unit = "starts" if PREMISES[g.claim].start_only else "distinct configurations (counted per start)"
            seen = len(results) if PREMISES[g.claim].start_only else total.get("canonical_states", 0)
            evidence += "; " + premise_note(g.claim, total["premise_met"], seen, unit)
        method = "exhaustive search (bounded, split)"
    return CheckResult(g.claim, g.variant, Verdict.NOT_REFUTED, method, evidence, cmd, None, stats, g.reading)
