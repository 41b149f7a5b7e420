"""Split searches: the same findings for any number of workers, and no finding lost to a
worker killed mid-task, to SIGINT of the driver, or across --resume."""

from __future__ import annotations

import dataclasses
import json
import os
import signal
import subprocess
import sys
import time
from pathlib import Path

import pytest

from verify.claims.registry import resolve
from verify.errors import CheckpointError
from verify.scale.checkpoint import read_checkpoint
from verify.scale.parallel import LocalExecutor, TaskFailed
from verify.scale.split_search import split_search
from verify.scale.tasks import Budget, batch_seed, groups_for, run_task, search_tasks

ROOT = Path(__file__).resolve().parent.parent
SMALL = Budget(runs=40, batch=10, starts=12, rounds=300, depth=4)


def _groups(method: str, *claims: str):
    return [g for c in claims for g in groups_for(resolve(c)[0], method, seed=3)]


def _text(results, folder: Path) -> str:
    return json.dumps([r.to_json() for r in results]).replace(str(folder), "DIR")


def _found(folder: Path) -> set[str]:
    return {p.name for p in folder.glob("*.json")}


# -- the task split -------------------------------------------------------------------
def test_tasks_depend_only_on_the_search_and_its_budget():
    g = _groups("random", "lemma-3")[0]
    a, b = search_tasks(g, SMALL), search_tasks(g, SMALL)
    assert a == b and len(a) == 4 and len({t.id for t in a}) == 4
    other = dataclasses.replace(g, seed=4)
    assert batch_seed(g, 0) == batch_seed(g, 0) != batch_seed(other, 0) and batch_seed(g, 0) != batch_seed(g, 1)
    e = search_tasks(_groups("exhaustive", "theorem-1")[0], SMALL)
    assert [t.index for t in e] == list(range(12)) and len({t.start for t in e}) > 1


def test_a_task_gives_the_same_result_in_another_process(tmp_path):
    task = search_tasks(_groups("exhaustive", "theorem-1")[0], SMALL)[0]
    here = run_task(task)
    out: list = []
    LocalExecutor(1).run([task], None, out.append, lambda: False)
    assert out == [json.loads(json.dumps(here))]


# -- worker counts ----------------------------------------------------------------------
@pytest.fixture(scope="module")
def reference(tmp_path_factory):
    """The search run inline (no worker process): its findings and verdicts."""
    folder = tmp_path_factory.mktemp("inline")
    groups = _groups("random", "lemma-3") + _groups("exhaustive", "theorem-1", "lemma-3")
    results, run = split_search(groups, SMALL, folder, _Inline())
    return groups, folder, results, run


class _Inline:
    def run(self, tasks, deadline, on_result, should_stop, on_note=None):
        for t in tasks:
            on_result(run_task(t, deadline))


@pytest.mark.parametrize("workers", [1, 2])
def test_the_same_findings_with_any_number_of_workers(reference, tmp_path, workers):
    groups, folder, expected, _ = reference
    results, run = split_search(groups, SMALL, tmp_path, LocalExecutor(workers))
    assert _found(tmp_path) == _found(folder) and len(_found(folder)) > 5
    assert _text(results, tmp_path) == _text(expected, folder)
    assert len(run.done) == len(run.tasks)
    assert not list(tmp_path.glob(".*"))  # no checkpoint left behind, no temporary file


# -- a worker killed mid-task ----------------------------------------------------------
def killing_task(task, deadline):
    """Kill the worker on the first attempt of the first task of each group, then behave."""
    mark = Path(os.environ["VERIFY_TEST_MARKS"]) / task.id.replace("/", "_")
    if task.index == 0 and not mark.exists():
        mark.write_text("killed once")
        os.kill(os.getpid(), signal.SIGKILL)
    return run_task(task, deadline)


def always_killing_task(task, deadline):
    os.kill(os.getpid(), signal.SIGKILL)


def test_a_killed_worker_has_its_task_re_run(reference, tmp_path, monkeypatch):
    groups, folder, expected, _ = reference
    marks = tmp_path / "marks"
    marks.mkdir()
    monkeypatch.setenv("VERIFY_TEST_MARKS", str(marks))
    seen: list[str] = []
    notes: list[str] = []
    tasks = [t for g in groups for t in search_tasks(g, SMALL)]
    LocalExecutor(2, fn=killing_task).run(tasks, None, lambda r: seen.append(r["id"]), lambda: False, notes.append)
    assert sorted(seen) == sorted(t.id for t in tasks)  # every task once: nothing lost, nothing twice
    killed = [t for t in tasks if t.index == 0]
    assert len(notes) == len(killed) and all("re-running it" in n for n in notes)


def test_a_task_that_always_kills_its_worker_fails_after_three_attempts(tmp_path):
    task = search_tasks(_groups("random", "lemma-3")[0], SMALL)[0]
    with pytest.raises(TaskFailed, match="3 times"):
        LocalExecutor(1, fn=always_killing_task).run([task], None, lambda r: None, lambda: False)


# -- the command line, with real signals --------------------------------------------------
SEARCH = [
    "search",
    "theorem-1",
    "lemma-3",
    "--method",
    "exhaustive",
    "--starts",
    "30",
    "--max-depth",
    "5",
    "--seed",
    "1",
]


def _verify(*args: str, session: bool = False) -> subprocess.Popen:
    return subprocess.Popen(
        [sys.executable, "-m", "verify", *args],
        cwd=ROOT,
        stdout=subprocess.PIPE,
        stderr=subprocess.PIPE,
        text=True,
        start_new_session=session,
    )


@pytest.fixture(scope="module")
def cli_reference(tmp_path_factory):
    folder = tmp_path_factory.mktemp("cli-reference")
    p = _verify(*SEARCH, "--dir", str(folder), "--workers", "2")
    out, err = p.communicate(timeout=120)
    assert p.returncode == 0, err
    return folder, out


def _wait_for(predicate, timeout=60.0):
    end = time.monotonic() + timeout
    while time.monotonic() < end:
        if predicate():
            return True
        time.sleep(0.05)
    return False


def _workers_of(pid: int) -> list[int]:
    """The worker processes of the driver ``pid`` (its spawned children)."""
    out = []
    for stat in Path("/proc").glob("[0-9]*/stat"):
        try:
            fields = stat.read_text().rsplit(")", 1)[1].split()
            cmd = (stat.parent / "cmdline").read_bytes()
        except OSError:
            continue
        if int(fields[1]) == pid and b"spawn_main" in cmd:
            out.append(int(stat.parent.name))
    return out


def test_kill_9_of_a_worker_mid_search_loses_no_finding(cli_reference, tmp_path):
    folder, expected_out = cli_reference
    p = _verify(*SEARCH, "--dir", str(tmp_path), "--workers", "2")
    assert _wait_for(lambda: list(tmp_path.glob(".verify-search-*.checkpoint")))  # a task done, others running
    workers = _workers_of(p.pid)
    assert workers
    os.kill(workers[0], signal.SIGKILL)
    out, err = p.communicate(timeout=120)
    assert p.returncode == 0, err
    assert "died (exit code -9) during task" in err
    assert _found(tmp_path) == _found(folder)
    # the lines that name the files name each folder
    assert out.replace(str(tmp_path), "DIR") == expected_out.replace(str(folder), "DIR")


def test_sigint_leaves_valid_files_and_a_checkpoint_that_resume_finishes(cli_reference, tmp_path):
    folder, expected_out = cli_reference
    p = _verify(*SEARCH, "--dir", str(tmp_path), "--workers", "2")
    assert _wait_for(lambda: list(tmp_path.glob(".verify-search-*.checkpoint")))
    t0 = time.monotonic()
    p.send_signal(signal.SIGINT)
    out, err = p.communicate(timeout=30)
    assert time.monotonic() - t0 < 5
    assert p.returncode == 130, err
    lines = err.strip().splitlines()
    assert lines[-1].startswith("verify: interrupted by SIGINT:") and "tasks done" in lines[-1]
    assert "Traceback" not in err
    (checkpoint,) = tmp_path.glob(".verify-search-*.checkpoint")
    data = json.loads(checkpoint.read_text())
    assert 0 < len(data["done"]) < 2 * 30
    assert not list(tmp_path.glob(".*.tmp"))
    partial = _found(tmp_path)
    assert partial <= _found(folder)
    if partial:
        r = subprocess.run(
            [sys.executable, "-m", "verify", "replay", *sorted(str(tmp_path / f) for f in partial)],
            cwd=ROOT,
            capture_output=True,
            text=True,
        )
        assert r.returncode == 0, r.stderr
    p = _verify(*SEARCH, "--dir", str(tmp_path), "--workers", "2", "--resume")
    out, err = p.communicate(timeout=120)
    assert p.returncode == 0, err
    assert "resuming from" in err
    assert out.replace(str(tmp_path), "DIR") == expected_out.replace(str(folder), "DIR")
    assert _found(tmp_path) == _found(folder)
    assert not list(tmp_path.glob(".verify-search-*"))  # a finished search removes its checkpoint


def test_sigterm_stops_the_search_too(tmp_path):
    p = _verify(*SEARCH, "--dir", str(tmp_path), "--workers", "1")
    assert _wait_for(lambda: list(tmp_path.glob(".verify-search-*.checkpoint")))
    p.send_signal(signal.SIGTERM)
    out, err = p.communicate(timeout=30)
    assert p.returncode == 130 and "interrupted by SIGTERM" in err


def test_ctrl_c_to_the_process_group_reaches_only_the_driver(tmp_path):
    """As in a terminal: SIGINT to the driver and its workers alike."""
    p = _verify(*SEARCH, "--dir", str(tmp_path), "--workers", "2", session=True)
    assert _wait_for(lambda: list(tmp_path.glob(".verify-search-*.checkpoint")))
    os.killpg(p.pid, signal.SIGINT)
    out, err = p.communicate(timeout=30)
    assert p.returncode == 130, err
    assert "Traceback" not in err and "died" not in err
    assert err.strip().splitlines()[-1].startswith("verify: interrupted by SIGINT:")


# -- checkpoints are input too ---------------------------------------------------------------
def test_resume_without_a_checkpoint_is_an_input_error(tmp_path):
    p = _verify("search", "lemma-3", "--method", "random", "--dir", str(tmp_path), "--resume")
    out, err = p.communicate(timeout=60)
    assert p.returncode == 2 and err.count("\n") == 1 and "no checkpoint to resume" in err


BAD_CHECKPOINTS = {
    "not-json": ("{", "not valid JSON"),
    "wrong-format": ('{"format": "x"}', 'expected "format"'),
    "other-search": (
        '{"format": "defected-view-search-checkpoint", "version": 1, "search": {}, "done": []}',
        "another search",
    ),
    "nan": ('{"format": "defected-view-search-checkpoint", "version": NaN}', "NaN is not allowed"),
}


@pytest.mark.parametrize("name", sorted(BAD_CHECKPOINTS))
def test_a_bad_checkpoint_is_rejected_with_one_line(tmp_path, name):
    text, message = BAD_CHECKPOINTS[name]
    path = tmp_path / "c.checkpoint"
    path.write_text(text)
    p = _verify(
        "search", "lemma-3", "--method", "random", "--dir", str(tmp_path), "--checkpoint", str(path), "--resume"
    )
    out, err = p.communicate(timeout=60)
    assert p.returncode == 2 and err.count("\n") == 1 and message in err, err


def test_checkpoint_entries_are_validated(tmp_path):
    groups = _groups("random", "lemma-3")
    _, run = split_search(groups, SMALL, tmp_path, _Inline())
    sig = run.signature()
    ids = {t.id for t in run.tasks}
    good = {"id": run.tasks[0].id, "findings": [], "stats": {"runs": 10, "complete": 1}}
    from verify.scale.checkpoint import write_checkpoint

    cases = [
        ({**good, "id": "lemma-3/other"}, "not a task of this search"),
        ({**good, "stats": {"runs": -1, "complete": 1}}, "expected an integer"),
        ({**good, "stats": {"runs": True, "complete": 1}}, "expected an integer"),
        ({**good, "stats": {"speed": 1, "complete": 1}}, "unknown field"),
        ({**good, "findings": [{"format": "defected-view-trace"}]}, "findings[0]"),
        ({**good, "extra": 1}, "exactly id, findings, stats"),
    ]
    for entry, message in cases:
        path = tmp_path / "c.checkpoint"
        write_checkpoint(path, sig, {"x": entry})
        with pytest.raises(CheckpointError, match=message.replace("[", r"\[")):
            read_checkpoint(path, sig, ids)
    write_checkpoint(path, sig, {"a": good, "b": good})
    with pytest.raises(CheckpointError, match="listed twice"):
        read_checkpoint(path, sig, ids)


def test_a_time_budget_cuts_the_search_short_and_leaves_a_checkpoint(tmp_path):
    groups = _groups("exhaustive", "theorem-1")
    results, run = split_search(groups, SMALL, tmp_path, LocalExecutor(1), time_budget=0.0)
    assert run.timed_out and len(run.done) < len(run.tasks)
    assert f"cut short: {len(run.done)} of 12 tasks done" in results[0].evidence
    (checkpoint,) = tmp_path.glob(".verify-search-*.checkpoint")
    assert len(read_checkpoint(checkpoint, run.signature(), {t.id for t in run.tasks})) == len(run.done)
    results, run = split_search(groups, SMALL, tmp_path, LocalExecutor(1), resume=True)
    assert len(run.done) == 12 and "cut short" not in results[0].evidence


def test_no_file_of_another_content_is_ever_replaced(reference, tmp_path):
    groups, folder, _, _ = reference
    name = sorted(_found(folder))[0]
    (tmp_path / name).write_text("a file of the user's\n")
    other = tmp_path / "notes.checkpoint"
    other.write_text("my notes\n")
    with pytest.raises(CheckpointError, match="not a checkpoint of this search; not replaced"):
        split_search(groups, SMALL, tmp_path, _Inline(), checkpoint=other)
    assert other.read_text() == "my notes\n"
    split_search(groups, SMALL, tmp_path, _Inline())
    assert (tmp_path / name).read_text() == "a file of the user's\n"
    assert _found(tmp_path) == _found(folder)
