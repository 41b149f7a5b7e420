"""Time bounds that mean what they say (verify/verdicts/clock.py).

Without ``--budget`` every search of ``verify check`` and ``verify all`` ends on its work
bound and no clock decides anything: the results are the same however fast the clock runs.
With ``--budget`` the cap covers the whole claim, and whatever it cuts short says so in its
verdict and in the exit code; ``verify search`` never says "not refuted" from nothing
searched. No test here depends on how fast the machine is: the clocks are injected, or the
cap is a nanosecond, which no step meets.
"""

from __future__ import annotations

import dataclasses
import io
import json
import math
import signal
import time
import types
from collections.abc import Sequence
from functools import partial
from pathlib import Path

import pytest

from algorithms import Point
from verify.claims.registry import resolve
from verify.claims.verdict import CheckResult, Verdict
from verify.cli.exit_codes import EXIT_CLOCK, EXIT_OK
from verify.cli.main import main
from verify.verdicts import bounded, exhaustive
from verify.verdicts.bounds import Bounds
from verify.verdicts.check import check_claim, in_order
from verify.verdicts.clock import Clock, clock_fired, mark, run_within, work_done
from verify.verdicts.every_reading import user_model
from verify.verdicts.report import render


def run(*argv: str) -> tuple[int, str, str]:
    out, err = io.StringIO(), io.StringIO()
    code = main(list(argv), out, err)
    return code, out.getvalue(), err.getvalue()


def stay_unfollowed(own: Point, others: Sequence[Point], variant: str | None = None) -> tuple[Point, ...]:
    """Never move (so no search finds anything), in a way symbolic execution refuses to
    follow (it hashes a coordinate): no convexity proof, so every search of the check runs."""
    hash(own.x)
    return (own,)


class Manual:
    """A clock that tells the time it is set to."""

    def __init__(self, t: float = 0.0) -> None:
        self.t = t

    def __call__(self) -> float:
        return self.t


class Racing:
    """A clock that runs fast: every reading is ``step`` seconds after the last, as on a
    machine so slow (or so busy) that any time budget would run out at once."""

    def __init__(self, step: float = 1e6) -> None:
        self.t = time.monotonic()
        self.step = step

    def __call__(self) -> float:
        self.t += self.step
        return self.t


def _result(verdict: Verdict = Verdict.NOT_REFUTED, **stats: object) -> CheckResult:
    return CheckResult("hull", None, verdict, "random search (bounded)", "no violation in ...", "cmd", None, stats)


# -- the clock itself ---------------------------------------------------------------------


def test_without_a_cap_the_clock_is_never_read():
    def never() -> float:
        raise AssertionError("the clock was read")

    clock = Clock.start(None, now=never)
    assert clock.left() == math.inf and not clock.out() and not clock.capped
    assert run_within(clock, lambda x: x + 1, 1) == (True, 2)


def test_a_cap_runs_out_by_the_injected_clock():
    now = Manual(100.0)
    clock = Clock.start(5.0, now=now)
    assert clock.left() == 5.0 and clock.within(600.0) == 5.0 and clock.why() == "a hang guard"
    now.t = 104.0
    assert clock.left() == 1.0 and not clock.out()
    now.t = 105.5
    assert clock.left() == 0.0 and clock.out() and clock.why() == "--budget 5 s"
    assert run_within(clock, lambda: pytest.fail("a step ran after the cap")) == (False, None)


def test_a_step_running_when_the_cap_runs_out_is_interrupted_and_caches_nothing():
    cache: dict[str, int] = {}

    def long_step() -> int:
        for _ in range(10**8):  # the toolkit's own code, for hours: only the timer ends it
            Bounds().flags()
        cache["done"] = 1
        return 1

    previous = signal.getsignal(signal.SIGALRM)
    assert run_within(Clock.start(0.05), long_step) == (False, None)
    assert cache == {}  # interrupted before it stored anything
    assert signal.getitimer(signal.ITIMER_REAL) == (0.0, 0.0) and signal.getsignal(signal.SIGALRM) is previous
    assert run_within(Clock.start(1e9), lambda: 7) == (True, 7)  # a cap that never fires: just the value
    assert signal.getitimer(signal.ITIMER_REAL) == (0.0, 0.0)


def test_the_timer_interrupts_only_the_toolkits_own_code():
    """Raised inside a solver's bindings (a ctypes call, a ``__del__``) the interrupt would be
    swallowed or garbled: outside the toolkit's own code it waits for the next line of it."""
    reached = []

    def step() -> None:
        time.sleep(0.2)  # the timer fires during this call from a test's frame: not interrupted there
        reached.append("after the sleep")
        for _ in range(10**8):
            Bounds().flags()
        reached.append("never")

    assert run_within(Clock.start(0.05), step) == (False, None)
    assert reached == ["after the sleep"]


def test_clock_fired_and_work_done_read_nested_statistics():
    combined_stats = {"random search (bounded)": {"runs": 200, "budget_exhausted": False}, "lasso": {"killed": 1}}
    assert clock_fired(combined_stats) and work_done(combined_stats)
    assert clock_fired({"tasks": 20, "tasks_done": 3}) and not clock_fired({"tasks": 20, "tasks_done": 20})
    assert clock_fired({"lasso": {"stopped": "time", "queries": 0}}) and not work_done({"lasso": {"queries": 0}})
    assert not clock_fired({"runs": 200, "budget_exhausted": False})


# -- what a cut-off says --------------------------------------------------------------------


def test_a_search_cut_short_says_so_in_its_verdict_and_the_later_ones_are_not_run():
    now = Manual()
    clock = Clock.start(5.0, now=now)

    def first() -> CheckResult:
        now.t = 10.0  # the search took longer than the cap, though it did all its runs
        return _result(runs=200, budget_exhausted=False)

    out = in_order(
        [("random search", first), ("Hypothesis search", lambda: pytest.fail("ran after the cap"))],
        clock,
        "hull",
        None,
        "cmd",
    )
    assert out.verdict is Verdict.NOT_REFUTED and out.cut_short_by == "--budget 5 s"
    assert out.verdict_text == "not-refuted, cut short by the clock (--budget 5 s)"
    assert "the clock (--budget 5 s) left these without a result: Hypothesis search" in out.evidence
    assert out.to_json()["cut_short_by"] == "--budget 5 s"
    assert CheckResult.from_json(out.to_json()) == out


def test_a_search_stopped_before_any_work_gives_no_verdict():
    zero = _result(runs=0, rounds=0, budget_exhausted=True)
    r = mark(zero, "--budget 1 s")
    assert r.verdict is Verdict.UNKNOWN and r.cut_short_by == "--budget 1 s"
    assert "0 random executions" not in r.evidence and "before it did any work" in r.evidence
    partway = mark(_result(runs=30, budget_exhausted=True), "--budget 1 s")
    assert partway.verdict is Verdict.NOT_REFUTED and partway.cut_short_by == "--budget 1 s"
    refuted = _result(Verdict.REFUTED, runs=3, budget_exhausted=True)
    assert mark(refuted, "--budget 1 s") is refuted  # a replayed refutation stands whatever the clock
    whole = _result(runs=200, budget_exhausted=False)
    assert mark(whole, "--budget 1 s") is whole


def test_the_contract_check_is_within_the_cap():
    [claim] = resolve("generic/hull")
    late = Clock(5.0, 0.0, Manual(10.0))
    spec = "tests.test_budgets:stay_unfollowed"
    from verify.model.user_robograms import load_user_algorithm

    load_user_algorithm(spec)
    [r] = check_claim(claim, late, 0, Path("unused"), algorithm=spec, model=user_model("fsync", 3))
    assert r.verdict is Verdict.UNKNOWN and r.cut_short_by == "--budget 5 s" and "contract" in r.evidence


def test_the_exhaustive_evidence_says_which_bound_cut_it_short(monkeypatch, tmp_path):
    [claim] = resolve("theorem-2")
    monkeypatch.setattr(exhaustive, "EXPLORE_STARTS", 6)

    def deepening(budget: float) -> CheckResult:
        reading = ("async", "others", True)
        return exhaustive.explore_verdict(claim, "intended-prose", budget, 0, tmp_path, False, "cmd", 6, reading, ())

    monkeypatch.setattr(exhaustive, "EXPLORE_WORK", 100)
    by_work = deepening(math.inf)
    assert "cut short by the bound of 100 configurations computed)" in by_work.evidence
    assert "or by time" not in by_work.evidence and not clock_fired(by_work.stats)
    monkeypatch.setattr(exhaustive, "EXPLORE_WORK", 10**9)
    now = Manual(time.monotonic())
    monkeypatch.setattr(exhaustive, "time", types.SimpleNamespace(monotonic=now))
    real_explore = exhaustive.explore

    def slow_explore(*args: object, **kwargs: object) -> object:
        out = real_explore(*args, **kwargs)  # type: ignore[arg-type]
        now.t += 1e7  # each start's search takes "1e7 s"
        return out

    monkeypatch.setattr(exhaustive, "explore", slow_explore)
    by_clock = deepening(1e6)
    assert "cut short by the clock)" in by_clock.evidence and by_clock.stats["budget_exhausted"] is True
    assert by_clock.stats["configurations_computed"] > 0
    assert mark(by_clock, "--budget 1e+06 s").cut_short_by == "--budget 1e+06 s"


def test_the_report_marks_cells_cut_short():
    cut = dataclasses.replace(_result(runs=3, budget_exhausted=True), cut_short_by="--budget 1 s")
    text = render([cut])
    assert "not-refuted, **cut short by the clock** (--budget 1 s)" in text
    assert "**1 of 1 cells were cut short by the clock** (--budget 1 s)" in text
    assert "cut short" not in render([_result(runs=200, budget_exhausted=False)])


# -- the commands ---------------------------------------------------------------------------


def test_verify_check_exits_4_when_the_cap_cuts_a_verdict_short(tmp_path):
    code, out, err = run("check", "theorem-1", "--budget", "1e-9", "--dir", str(tmp_path), "--json")
    assert code == EXIT_CLOCK and "--allow-clock" in err
    [obj] = [json.loads(line) for line in out.splitlines()]
    assert obj["verdict"] == "unknown" and obj["cut_short_by"] == "--budget 1e-09 s"
    code, out, _ = run("check", "theorem-1", "--budget", "1e-9", "--dir", str(tmp_path), "--allow-clock")
    assert code == EXIT_OK and "unknown, cut short by the clock (--budget 1e-09 s)" in out


@pytest.mark.parametrize("method", ["random", "hypothesis"])
def test_verify_search_never_says_not_refuted_from_nothing_searched(tmp_path, method):
    code, out, err = run(
        "search", "lemma-3", "--method", method, "--budget", "1e-9", "--dir", str(tmp_path), "--workers", "1"
    )
    assert code == EXIT_CLOCK and "before its first execution" in err
    assert "not-refuted" not in out.split("Searched:")[0] and "in 0 " not in out
    assert "unknown, cut short by the clock (--budget 1e-09 s)" in out


# -- no clock decides anything without a cap -----------------------------------------------

SEARCH_MODULES = ("verify.searches.random_search", "verify.searches.explore", "verify.searches.hypothesis_search")


def _racing_clocks(monkeypatch: pytest.MonkeyPatch) -> None:
    """Every clock the searches and their verdicts read runs a million seconds a reading."""
    import importlib

    fast = Racing()
    fake = types.SimpleNamespace(monotonic=fast, perf_counter=fast, time=fast)
    for name in (*SEARCH_MODULES, "verify.verdicts.exhaustive", "verify.verdicts.clock"):
        monkeypatch.setattr(importlib.import_module(name), "time", fake)


def _small_check(monkeypatch: pytest.MonkeyPatch, tmp_path: Path, budget: float | None) -> list[CheckResult]:
    """verify check generic/hull for a robogram no proof applies to, with small work bounds:
    the random search, the exhaustive search and Hypothesis all run and find nothing."""
    monkeypatch.setattr(exhaustive, "EXPLORE_STARTS", 12)
    monkeypatch.setattr(bounded, "hypothesis_search", partial(bounded.hypothesis_search, max_examples=15))
    [claim] = resolve("generic/hull")
    spec = "tests.test_budgets:stay_unfollowed"
    from verify.model.user_robograms import load_user_algorithm

    load_user_algorithm(spec)
    model = user_model("fsync", 3)
    return check_claim(claim, budget, 0, tmp_path, algorithm=spec, model=model, bounds=Bounds(4, 3, 10, 2, ()))


def test_without_a_cap_the_check_is_the_same_however_fast_the_clock_runs(monkeypatch, tmp_path):
    [idle] = _small_check(monkeypatch, tmp_path / "idle", None)
    assert idle.verdict is Verdict.NOT_REFUTED and idle.cut_short_by is None
    assert "random search" in idle.method and "exhaustive search" in idle.method and "Hypothesis" in idle.method
    [capped] = _small_check(monkeypatch, tmp_path / "capped", 1e9)  # a cap that never fires changes nothing
    assert capped == idle
    _racing_clocks(monkeypatch)
    [busy] = _small_check(monkeypatch, tmp_path / "busy", None)
    assert busy == idle


def test_the_searches_do_the_same_work_however_fast_the_clock_runs(monkeypatch, tmp_path):
    from verify.searches.hypothesis_search import hypothesis_search
    from verify.searches.random_search import random_search

    def searches() -> list[object]:
        rnd = random_search("lemma-5/non-increasing", "gather42", None, math.inf, 0, max_runs=4)
        hyp = hypothesis_search("lemma-5/non-increasing", "gather42", None, math.inf, 0, max_examples=10)
        return [rnd.found, rnd.stats, hyp.found, {k: v for k, v in hyp.stats.items() if k != "seconds"}]

    idle = searches()
    _racing_clocks(monkeypatch)
    assert searches() == idle
    assert idle[1]["runs"] == 4 and idle[3]["examples"] > 0  # type: ignore[index]
