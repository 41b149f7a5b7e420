"""A split search on a real Dask cluster (a scheduler and two workers on loopback) finds
what the local workers find."""

from __future__ import annotations

import json
import os
import signal
import subprocess
import sys
import time
from pathlib import Path

import pytest

from verify.claims.registry import resolve
from verify.errors import UsageError
from verify.scale.parallel import DaskExecutor
from verify.scale.tasks import Budget, groups_for, search_tasks

distributed = pytest.importorskip("distributed")

ROOT = Path(__file__).resolve().parent.parent
SEARCH = ["search", "theorem-1", "lemma-3", "--method", "all", "--starts", "30", "--runs", "40", "--seed", "2"]


def _dask(module: str, *args: str, log: Path) -> subprocess.Popen:
    return subprocess.Popen(
        [sys.executable, "-m", f"distributed.cli.{module}", *args],
        cwd=ROOT,
        stdout=subprocess.DEVNULL,
        stderr=log.open("w"),
        start_new_session=True,
    )


@pytest.fixture(scope="module")
def cluster(tmp_path_factory):
    """``dask scheduler`` and two ``dask worker`` processes on 127.0.0.1."""
    d = tmp_path_factory.mktemp("dask")
    info = d / "scheduler.json"
    common = ["--no-dashboard"]
    procs = [
        _dask(
            "dask_scheduler",
            "--host",
            "127.0.0.1",
            "--port",
            "0",
            "--scheduler-file",
            str(info),
            *common,
            log=d / "scheduler.log",
        )
    ]
    try:
        end = time.monotonic() + 30
        while not info.exists() and time.monotonic() < end:
            time.sleep(0.1)
        address = json.loads(info.read_text())["address"]
        for i in range(2):
            procs.append(
                _dask(
                    "dask_worker",
                    address,
                    "--host",
                    "127.0.0.1",
                    "--nthreads",
                    "1",
                    "--nworkers",
                    "1",
                    "--local-directory",
                    str(d / f"w{i}"),
                    *common,
                    log=d / f"worker-{i}.log",
                )
            )
        with distributed.Client(address, timeout=30) as client:
            client.wait_for_workers(2, timeout=60)
        yield address
    finally:
        for p in reversed(procs):
            with_group = os.getpgid(p.pid) == p.pid
            if with_group:
                os.killpg(p.pid, signal.SIGTERM)
            p.wait(timeout=30)


def _verify(*args: str) -> subprocess.CompletedProcess:
    return subprocess.run(
        [sys.executable, "-m", "verify", *args], cwd=ROOT, capture_output=True, text=True, timeout=180
    )


def test_a_dask_cluster_finds_what_local_workers_find(cluster, tmp_path):
    local, remote = tmp_path / "local", tmp_path / "dask"
    a = _verify(*SEARCH, "--dir", str(local), "--workers", "1", "--method", "exhaustive")
    b = _verify(*SEARCH, "--dir", str(remote), "--cluster", cluster, "--method", "exhaustive")
    assert a.returncode == 0, a.stderr
    assert b.returncode == 0, b.stderr
    assert "2 worker(s)" in b.stderr
    assert a.stdout.replace(str(local), "DIR") == b.stdout.replace(str(remote), "DIR")
    found = sorted(p.name for p in local.glob("*.json"))
    assert found and found == sorted(p.name for p in remote.glob("*.json"))


def test_a_dask_search_of_random_runs(cluster, tmp_path):
    local, remote = tmp_path / "local", tmp_path / "dask"
    a = _verify(*SEARCH, "--dir", str(local), "--workers", "2", "--method", "random")
    b = _verify(*SEARCH, "--dir", str(remote), "--cluster", cluster, "--method", "random")
    assert a.returncode == b.returncode == 0, a.stderr + b.stderr
    assert a.stdout.replace(str(local), "DIR") == b.stdout.replace(str(remote), "DIR")


def test_an_unreachable_scheduler_is_a_usage_error():
    task = search_tasks(groups_for(resolve("lemma-3")[0], "random", 0)[0], Budget())[0]
    with pytest.raises(UsageError, match="cannot reach the Dask scheduler at tcp://127.0.0.1:9"):
        DaskExecutor("tcp://127.0.0.1:9", connect_timeout=1).run([task], None, lambda r: None, lambda: False)


@pytest.mark.slow
def test_sigint_and_resume_on_the_cluster(cluster, tmp_path):
    local, remote = tmp_path / "local", tmp_path / "dask"
    search = [*SEARCH, "--method", "exhaustive", "--starts", "40", "--max-depth", "5"]
    a = _verify(*search, "--dir", str(local), "--workers", "2")
    p = subprocess.Popen(
        [sys.executable, "-m", "verify", *search, "--dir", str(remote), "--cluster", cluster],
        cwd=ROOT,
        stdout=subprocess.PIPE,
        stderr=subprocess.PIPE,
        text=True,
    )
    end = time.monotonic() + 60
    while not list(remote.glob(".verify-search-*.checkpoint")) and time.monotonic() < end:
        time.sleep(0.05)
    p.send_signal(signal.SIGINT)
    _, err = p.communicate(timeout=30)
    assert p.returncode == 130 and "interrupted by SIGINT" in err, err
    b = _verify(*search, "--dir", str(remote), "--cluster", cluster, "--resume")
    assert b.returncode == 0, b.stderr
    assert b.stdout.replace(str(remote), "DIR") == a.stdout.replace(str(local), "DIR")
    assert sorted(x.name for x in remote.glob("*.json")) == sorted(x.name for x in local.glob("*.json"))


@pytest.mark.slow
def test_a_dask_worker_killed_mid_search_loses_no_finding(cluster, tmp_path):
    """Last in this file: the killed worker's nanny starts a new one, the scheduler re-runs
    its tasks."""
    local, remote = tmp_path / "local", tmp_path / "dask"
    search = [*SEARCH, "--method", "exhaustive", "--starts", "40", "--max-depth", "5"]
    a = _verify(*search, "--dir", str(local), "--workers", "2")
    assert a.returncode == 0, a.stderr
    with distributed.Client(cluster, timeout=30) as client:
        pids = sorted(client.run(os.getpid).values())
        p = subprocess.Popen(
            [sys.executable, "-m", "verify", *search, "--dir", str(remote), "--cluster", cluster],
            cwd=ROOT,
            stdout=subprocess.PIPE,
            stderr=subprocess.PIPE,
            text=True,
        )
        end = time.monotonic() + 60
        while not list(remote.glob(".verify-search-*.checkpoint")) and time.monotonic() < end:
            time.sleep(0.05)
        os.kill(pids[0], signal.SIGKILL)
        out, err = p.communicate(timeout=180)
        assert p.returncode == 0, err
        client.wait_for_workers(2, timeout=60)
        assert pids[0] not in client.run(os.getpid).values()  # that worker really died
    assert out.replace(str(remote), "DIR") == a.stdout.replace(str(local), "DIR")
    assert sorted(x.name for x in remote.glob("*.json")) == sorted(x.name for x in local.glob("*.json"))
