"""Executors of independent tasks: local worker processes, or a Dask distributed cluster.

Both have one interface, :meth:`run`: every task is run once by ``fn(task, deadline)`` (a
module-level function, so it can be sent to another process or machine) and its result
handed to ``on_result`` in the driver as it arrives; ``should_stop`` is polled a few
times a second, and when it says so the executor stops its workers at once and returns.

Faults. A local worker that dies mid-task (killed, out of memory) has its task re-run in
a fresh worker process, up to ``max_attempts`` times in all; a Dask worker that dies has
its task re-run by the scheduler on another worker (the scheduler's ``allowed-failures``
bounds the attempts). A task is handed to ``on_result`` once, so nothing is lost or
counted twice. An exception raised by a task is a bug: :class:`TaskFailed`.
"""

from __future__ import annotations

import contextlib
import multiprocessing
import os
import signal
import uuid
from collections import deque
from collections.abc import Callable, Sequence
from multiprocessing.connection import Connection, wait
from typing import Any, Protocol

from verify.errors import ToolkitError, UsageError
from verify.processes import quiet_child
from verify.scale.tasks import Task, TaskResult, run_task

__all__ = ["DaskExecutor", "Executor", "LocalExecutor", "TaskFailed", "default_workers"]

POLL = 0.2  # seconds between looks at should_stop

TaskFn = Callable[[Task, float | None], TaskResult]


class TaskFailed(ToolkitError):
    """A task raised an exception, or killed its worker on every attempt."""


class Executor(Protocol):
    def run(
        self,
        tasks: Sequence[Task],
        deadline: float | None,
        on_result: Callable[[TaskResult], None],
        should_stop: Callable[[], bool],
        on_note: Callable[[str], None] = ...,
    ) -> None: ...


def default_workers() -> int:
    """The cores this process may use."""
    try:
        return max(1, len(os.sched_getaffinity(0)))
    except AttributeError:  # not Linux
        return max(1, os.cpu_count() or 1)


def _ignore(note: str) -> None:
    del note


# -- local processes -----------------------------------------------------------------
def _worker_main(conn: Connection, fn: TaskFn) -> None:
    """A worker process: run the tasks it is sent until told to stop (None)."""
    quiet_child()  # the driver handles Ctrl-C and stops us; we end with it, without a word
    while True:
        try:
            msg = conn.recv()
        except (EOFError, OSError):
            return
        if msg is None:
            return
        task, deadline = msg
        try:
            result = fn(task, deadline)
        except Exception as e:  # reported to the driver, which stops the search
            conn.send(("error", task.id, f"{type(e).__name__}: {e}"))
        else:
            conn.send(("ok", task.id, result))


class _Worker:
    def __init__(self, ctx: Any, fn: TaskFn) -> None:
        self.conn, child = ctx.Pipe()
        self.process = ctx.Process(target=_worker_main, args=(child, fn), daemon=True)
        # Ctrl-C reaches the whole process group: the worker starts with SIGINT ignored (a
        # disposition that survives exec, and that Python keeps), so only the driver sees
        # it. Blocked meanwhile, a SIGINT for the driver waits for its own handler.
        mask = signal.pthread_sigmask(signal.SIG_BLOCK, {signal.SIGINT})
        handler = signal.signal(signal.SIGINT, signal.SIG_IGN)
        try:
            self.process.start()
        finally:
            signal.signal(signal.SIGINT, handler)
            signal.pthread_sigmask(signal.SIG_SETMASK, mask)
        child.close()
        self.tasks: deque[Task] = deque()  # sent, in order; the first is running

    def stop(self) -> None:
        with contextlib.suppress(OSError):
            self.conn.close()
        if self.process.is_alive():
            self.process.kill()
        self.process.join(timeout=5)


class LocalExecutor:
    """``workers`` local processes (spawned, so each imports the toolkit afresh).

    Each worker holds up to ``PREFETCH`` tasks while many are left, so it never waits
    while the driver saves the findings of its last one.
    """

    PREFETCH = 2

    def __init__(self, workers: int, fn: TaskFn = run_task, max_attempts: int = 3) -> None:
        if workers < 1:
            raise UsageError(f"--workers must be at least 1, got {workers}")
        self.workers = workers
        self.fn = fn
        self.max_attempts = max_attempts

    def run(
        self,
        tasks: Sequence[Task],
        deadline: float | None,
        on_result: Callable[[TaskResult], None],
        should_stop: Callable[[], bool],
        on_note: Callable[[str], None] = _ignore,
    ) -> None:
        queue = deque(tasks)
        if not queue:
            return
        ctx = multiprocessing.get_context("spawn")
        deaths: dict[str, int] = {}
        pool = [_Worker(ctx, self.fn) for _ in range(min(self.workers, len(queue)))]
        try:
            while True:
                for i, w in enumerate(pool):
                    if not w.tasks and queue and not w.process.is_alive():  # died between tasks
                        w.stop()
                        pool[i] = w = _Worker(ctx, self.fn)
                    # Near the end, one task each: a queued task must not wait behind a long one.
                    depth = self.PREFETCH if len(queue) >= self.PREFETCH * len(pool) else 1
                    while len(w.tasks) < depth and queue:
                        w.tasks.append(queue.popleft())
                        try:
                            w.conn.send((w.tasks[-1], deadline))
                        except OSError:  # it died: its sentinel says so below, and its tasks go back
                            break
                busy = [w for w in pool if w.tasks]
                if not busy or should_stop():
                    return
                ready = set(wait([w.conn for w in busy] + [w.process.sentinel for w in busy], timeout=POLL))
                for i, w in enumerate(pool):
                    if not w.tasks or (w.conn not in ready and w.process.sentinel not in ready):
                        continue
                    msg = None
                    try:
                        if w.conn.poll():
                            msg = w.conn.recv()
                    except (EOFError, OSError):
                        msg = None
                    if msg is None:  # the worker died mid-task: its tasks go to a new worker
                        task = w.tasks[0]
                        w.stop()
                        deaths[task.id] = deaths.get(task.id, 0) + 1
                        if deaths[task.id] >= self.max_attempts:
                            raise TaskFailed(f"task {task.id} killed its worker {deaths[task.id]} times")
                        code = w.process.exitcode
                        on_note(f"worker {w.process.pid} died (exit code {code}) during task {task.id}; re-running it")
                        queue.extendleft(reversed(w.tasks))
                        pool[i] = _Worker(ctx, self.fn)
                        continue
                    kind, task_id, payload = msg
                    w.tasks.popleft()
                    if kind == "error":
                        raise TaskFailed(f"task {task_id} failed: {payload}")
                    on_result(payload)
        finally:
            for w in pool:
                if w.process.is_alive():
                    with contextlib.suppress(OSError):
                        w.conn.send(None)
            for w in pool:
                w.stop()


# -- Dask ----------------------------------------------------------------------------
def _distributed() -> Any:
    try:
        import distributed
    except ImportError:
        raise UsageError(
            "--cluster needs Dask: pip install 'defected-view-verify[cluster]' (or 'dask[distributed]')"
        ) from None
    return distributed


#: How often a task lost with its worker is submitted again before the search gives up.
LOST_RETRIES = 3


class DaskExecutor:
    """The tasks as futures on the Dask cluster whose scheduler is at ``address``.

    Each worker needs this toolkit installed (the same version): tasks are sent as
    references to :func:`verify.tasks.run_task` and its dataclasses.
    """

    def __init__(self, address: str, fn: TaskFn = run_task, connect_timeout: float = 10.0) -> None:
        self.address = address
        self.fn = fn
        self.connect_timeout = connect_timeout

    def run(
        self,
        tasks: Sequence[Task],
        deadline: float | None,
        on_result: Callable[[TaskResult], None],
        should_stop: Callable[[], bool],
        on_note: Callable[[str], None] = _ignore,
    ) -> None:
        if not tasks:
            return
        distributed = _distributed()
        try:
            client = distributed.Client(self.address, timeout=self.connect_timeout, set_as_default=True)
        except (OSError, TimeoutError, ValueError) as e:
            raise UsageError(f"cannot reach the Dask scheduler at {self.address}: {e}") from None
        token = uuid.uuid4().hex[:8]
        try:
            on_note(f"Dask cluster at {self.address}: {len(client.scheduler_info().get('workers', {}))} worker(s)")
            task_of = {}
            for t in tasks:
                f = client.submit(self.fn, t, deadline, key=f"verify-{token}-{t.id}", pure=False, retries=0)
                task_of[f] = (t, 0)
            order = {t.id: k for k, t in enumerate(tasks)}
            pending = set(task_of)
            while pending:
                if should_stop():
                    client.cancel(list(pending))
                    return
                try:
                    done, pending = distributed.wait(pending, timeout=POLL, return_when="FIRST_COMPLETED")
                except TimeoutError:
                    continue
                for f in sorted(done, key=lambda f: order[task_of[f][0].id]):
                    task, tries = task_of.pop(f)
                    if f.status == "finished":
                        on_result(f.result())
                        continue
                    error = f.exception() if f.status == "error" else None
                    if error is None and tries < LOST_RETRIES:
                        # lost with its worker (killed, or the connection to it dropped): a task
                        # is fixed by its seed and its work, so running it again gives the same result
                        again = client.submit(
                            self.fn, task, deadline, key=f"verify-{token}-{task.id}-again{tries + 1}", pure=False
                        )
                        task_of[again] = (task, tries + 1)
                        pending.add(again)
                        continue
                    raise TaskFailed(f"task {f.key} failed on the cluster ({f.status}): {error!r}")
        finally:
            with contextlib.suppress(Exception):
                client.close(timeout=5)
