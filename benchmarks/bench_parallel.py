"""Split searches on 1 and 2 local worker processes and on a local Dask cluster of 2
workers: wall time, speed-up, and the overhead of one task, measured in one run.

Workloads (neither finds anything, so every task runs in full): the exhaustive search of
Lemma 5 (strict) from ``--starts`` configurations to depth 5, at most ``--rounds`` rounds
each; the random search of Theorem 1, ``--runs`` executions in batches of 10. The
baseline runs the same tasks one after the other in this process. The overhead of a task
is measured with tasks that do nothing. A control first measures how much parallelism the
machine gives at the moment (two busy loops in two processes): on a shared machine the
speed-ups can be no better than that.

Run: ``python benchmarks/bench_parallel.py [--starts 60] [--rounds 1500] [--runs 400] [--no-dask]``.
"""

from __future__ import annotations

import argparse
import sys
import tempfile
import time
from collections.abc import Callable
from pathlib import Path
from typing import Any

sys.path.insert(0, str(Path(__file__).resolve().parent.parent))

from verify.claims.registry import resolve  # noqa: E402
from verify.scale.parallel import DaskExecutor, LocalExecutor  # noqa: E402
from verify.scale.split_search import split_search  # noqa: E402
from verify.scale.tasks import Budget, Group, Task, TaskResult, groups_for, run_task, search_tasks  # noqa: E402


class Inline:
    """The tasks one after the other in this process: the serial baseline."""

    def __init__(self, fn: Callable[[Task, float | None], TaskResult] = run_task) -> None:
        self.fn = fn

    def run(self, tasks: Any, deadline: Any, on_result: Any, should_stop: Any, on_note: Any = None) -> None:
        for t in tasks:
            on_result(self.fn(t, deadline))


def noop_task(task: Task, deadline: float | None) -> TaskResult:
    return {"id": task.id, "findings": [], "stats": {"complete": 1}}


def spin(n: int) -> int:
    s = 0
    for i in range(n):
        s += i
    return s


def control() -> float:
    """The parallelism the machine gives now: two busy loops in 2 processes vs in 1."""
    import multiprocessing

    n = 10_000_000
    t0 = time.perf_counter()
    spin(n)
    spin(n)
    serial = time.perf_counter() - t0
    with multiprocessing.get_context("spawn").Pool(2) as pool:
        pool.map(spin, [10, 10])  # started
        t0 = time.perf_counter()
        pool.map(spin, [n, n], chunksize=1)
        return serial / (time.perf_counter() - t0)


def timed(groups: list[Group], budget: Budget, executor: Any) -> tuple[float, list[str]]:
    with tempfile.TemporaryDirectory() as d:
        t0 = time.perf_counter()
        results, _ = split_search(groups, budget, Path(d), executor)
        t = time.perf_counter() - t0
        return t, sorted(p.name for p in Path(d).glob("*.json")) + [r.evidence for r in results]


def per_task(executor: Any, tasks: list[Task]) -> tuple[float, float]:
    """(start-up, marginal cost of one task): from runs of 10 and of all ``tasks``."""
    walls = []
    for some in (tasks[:10], tasks):
        seen: list[TaskResult] = []
        t0 = time.perf_counter()
        executor.run(some, None, seen.append, lambda: False)
        assert len(seen) == len(some)
        walls.append(time.perf_counter() - t0)
    each = (walls[1] - walls[0]) / (len(tasks) - 10)
    return walls[0] - 10 * each, each


def main() -> None:
    ap = argparse.ArgumentParser(description=__doc__.splitlines()[0])
    ap.add_argument("--starts", type=int, default=60)
    ap.add_argument("--rounds", type=int, default=1500)
    ap.add_argument("--runs", type=int, default=400)
    ap.add_argument("--no-dask", action="store_true")
    args = ap.parse_args()

    cluster = None
    executors: dict[str, Callable[[], Any]] = {
        "serial (in-process)": Inline,
        "1 local worker": lambda: LocalExecutor(1),
        "2 local workers": lambda: LocalExecutor(2),
    }
    if not args.no_dask:
        import distributed

        cluster = distributed.LocalCluster(
            n_workers=2, threads_per_worker=1, processes=True, host="127.0.0.1", dashboard_address=None
        )
        address = cluster.scheduler_address
        executors["Dask, 2 workers"] = lambda: DaskExecutor(address)
    workloads = {
        "exhaustive (lemma-5/strict, depth 5)": (
            groups_for(resolve("lemma-5/strict")[0], "exhaustive", 0),
            Budget(starts=args.starts, rounds=args.rounds, depth=5),
        ),
        "random (theorem-1, 10 rounds a run)": (
            groups_for(resolve("theorem-1")[0], "random", 0),
            Budget(runs=args.runs, batch=10),
        ),
    }
    try:
        print(f"control: two busy loops run {control():.2f}x faster in 2 processes than in 1 (the cores free now)")
        for name, (groups, budget) in workloads.items():
            n_tasks = sum(len(search_tasks(g, budget)) for g in groups)
            print(f"{name}: {n_tasks} tasks")
            times: dict[str, float] = {}
            outcomes = set()
            for label, make in executors.items():
                times[label], found = timed(groups, budget, make())
                outcomes.add(tuple(found))
                print(f"  {label:<22} {times[label]:7.2f} s")
            one = times["1 local worker"]
            print(f"  speed-up, 2 local workers vs 1: {one / times['2 local workers']:.2f}x")
            if "Dask, 2 workers" in times:
                print(f"  speed-up, Dask 2 workers vs 1 local worker: {one / times['Dask, 2 workers']:.2f}x")
            print(f"  the same findings and verdicts in every run: {'yes' if len(outcomes) == 1 else 'NO'}")
        tasks = search_tasks(groups_for(resolve("theorem-1")[0], "random", 0)[0], Budget(runs=2000, batch=10))
        print(f"overhead of one task ({len(tasks)} tasks that do nothing): start-up, then per task")
        runs = {"serial (in-process)": Inline(noop_task), "2 local workers": LocalExecutor(2, fn=noop_task)}
        if cluster is not None:
            runs["Dask, 2 workers"] = DaskExecutor(cluster.scheduler_address, fn=noop_task)
        for label, ex in runs.items():
            start, each = per_task(ex, tasks)
            print(f"  {label:<22} {start:6.2f} s, {each * 1e6:7.0f} us per task")
    finally:
        if cluster is not None:
            cluster.close()


if __name__ == "__main__":
    main()
