"""The paper's simulator: exact runs are replayable traces, float runs reuse the robograms."""

from __future__ import annotations

import dataclasses
import io
import json
from fractions import Fraction

import pytest

from algorithms import golines
from algorithms.field import exact
from algorithms.geometry import point
from algorithms.geometry.point import Point
from algorithms.numbers import EXACT, FLOAT
from algorithms.registry import get_algorithm
from verify.claims.replay import replay_trace
from verify.cli.main import main
from verify.experiments.simulation import STOP_GRID, float_divergence, hull_area, simulate_steps
from verify.experiments.sweep import random_start
from verify.model.model import Model
from verify.model.trace_reader import decode_trace

GOLINES = get_algorithm("golines")
GATHER = get_algorithm("gather42")


def nk_model(n: int) -> Model:
    return Model("ssync", n, (1, n - 2), False, exact(Fraction(1, 10)), "y-axis", "k-counts-self")


def run(cli_args: list[str]) -> tuple[int, str, str]:
    out, err = io.StringIO(), io.StringIO()
    code = main(cli_args, out, err)
    return code, out.getvalue(), err.getvalue()


@pytest.fixture(scope="module")
def exact_run():
    n = 7
    return simulate_steps(GOLINES, None, nk_model(n), random_start(n, 3), 60, 3, "exact")


def test_exact_run_is_a_replayable_trace(exact_run):
    assert exact_run.trace is not None and exact_run.steps == 60
    result = replay_trace(exact_run.trace)
    assert result.valid, result.error
    assert result.states[-1] == exact_run.states[-1]


def test_partial_moves_travel_delta_rounded_up_to_the_grid(exact_run):
    delta = exact(Fraction(1, 10))
    partial = 0
    for t, step in enumerate(exact_run.choices):
        before, after = exact_run.states[t], exact_run.states[t + 1]
        for i, _view, _choice, units in step:
            if units == STOP_GRID:
                continue
            partial += 1
            dx, dy = after[i].x - before[i].x, after[i].y - before[i].y
            travelled2 = dx * dx + dy * dy
            assert travelled2 >= delta * delta  # the non-rigid contract, exactly
            # one grid unit less would fall short of delta: the smallest legal stop
            lam = exact(Fraction(units, STOP_GRID))
            shorter = exact(Fraction(units - 1, STOP_GRID))
            assert shorter * shorter * travelled2 < lam * lam * delta * delta
    assert partial > 0


def test_float_mode_follows_the_exact_run_until_robots_meet(exact_run):
    f = simulate_steps(GOLINES, None, nk_model(7), random_start(7, 3), 60, 3, "float")
    assert f.trace is None
    same = 0
    for a, b in zip(exact_run.choices, f.choices, strict=True):
        if a != b:
            break
        same += 1
    assert same >= 10
    for t in range(same + 1):
        assert f.widths[t] == pytest.approx(exact_run.widths[t], abs=1e-9)
        assert f.heights[t] == pytest.approx(exact_run.heights[t], abs=1e-9)


def test_float_divergence_counts_no_difference_on_the_same_choices(exact_run):
    d = float_divergence(GOLINES, exact_run)
    assert d.decisions == sum(len(s) for s in exact_run.choices)
    assert d.differing == 0 and d.first_step is None
    assert d.max_drift < 1e-9


def test_float_divergence_sees_a_float_robogram_that_decides_otherwise(exact_run):
    def shifted(own, others, variant=None):
        return tuple(Point(p.x + 1.0, p.y) for p in golines.float_destinations(own, others, variant))

    wrong = dataclasses.replace(GOLINES, float_robogram=shifted)
    d = float_divergence(wrong, exact_run)
    assert d.differing == d.decisions > 0 and d.first_step == 1


CASES = [
    (point(0, 0), (point(0, 3),)),
    (point(0, 0), (point(2, 3), point(-1, 3))),
    (point(0, 0), (point(5, 1), point(-5, 1), point(0, 1))),
    (point(0, 0), (point(4, 0), point(1, -2))),
    (point(0, 0), (point(4, 0),)),
    (point(1, 1), (point(Fraction(7, 3), 5), point(3, 2))),
]


@pytest.mark.parametrize("variant", ["pseudocode", "prose"])
@pytest.mark.parametrize("own, others", CASES)
def test_float_golines_is_the_same_code(own, others, variant):
    e = golines.destinations(own, others, variant)
    f = golines.destinations(
        Point(float(own.x), float(own.y)), [Point(float(p.x), float(p.y)) for p in others], variant, FLOAT
    )
    assert len(e) == len(f)
    for p, q in zip(e, f, strict=True):
        assert q.x == pytest.approx(float(p.x)) and q.y == pytest.approx(float(p.y))
    assert golines.destinations(own, others, variant, EXACT) == e


def test_hull_area_is_exact():
    assert hull_area((point(0, 0), point(2, 0), point(2, 2), point(0, 2), point(1, 1))) == 4
    assert hull_area((point(0, 0), point(1, 0), point(3, 0))) == 0


def test_simulate_cli_writes_a_trace_that_replays(tmp_path):
    out = tmp_path / "t.json"
    code, text, _ = run(
        [
            "simulate",
            "--algorithm",
            "golines",
            "--n",
            "6",
            "--scheduler",
            "ssync",
            "--steps",
            "40",
            "--seed",
            "2",
            "--quiet",
            "--out",
            str(out),
        ]
    )
    assert code == 0 and "exact run" in text
    trace = decode_trace(json.loads(out.read_text()))
    assert len(trace.steps) == 40 and trace.meta["mode"] == "exact"
    code, text, _ = run(["replay", str(out)])
    assert code == 0 and "valid" in text


def test_simulate_cli_async_is_exact_events(tmp_path):
    out = tmp_path / "a.json"
    code, text, _ = run(
        [
            "simulate",
            "--algorithm",
            "golines",
            "--n",
            "5",
            "--scheduler",
            "async",
            "--steps",
            "80",
            "--quiet",
            "--out",
            str(out),
        ]
    )
    assert code == 0 and "80 events" in text
    assert run(["replay", str(out)])[0] == 0


def test_float_run_file_is_labelled_and_refused_by_replay(tmp_path):
    out = tmp_path / "f.json"
    code, text, _ = run(
        [
            "simulate",
            "--algorithm",
            "golines",
            "--n",
            "6",
            "--scheduler",
            "ssync",
            "--steps",
            "30",
            "--float",
            "--quiet",
            "--out",
            str(out),
        ]
    )
    assert code == 0 and text.startswith("float run (screening only")
    data = json.loads(out.read_text())
    assert data["mode"] == "float" and data["format"] == "defected-view-float-run"
    code, _, err = run(["replay", str(out)])
    assert code == 2
    assert len(err.strip().splitlines()) == 1 and "float run" in err and "cannot be replayed" in err


def test_float_and_exact_runs_agree_on_a_short_cli_run():
    args = ["simulate", "--algorithm", "gather42", "--steps", "5", "--quiet", "--seed", "4"]
    _, exact_text, _ = run(args)
    _, float_text, _ = run([*args, "--float"])
    assert exact_text.splitlines()[1] == float_text.splitlines()[1]


@pytest.mark.parametrize(
    "args",
    [
        ["--algorithm", "nope"],
        ["--algorithm", "golines", "--delta", "0.1"],
        ["--algorithm", "golines", "--delta", "-1"],
        ["--algorithm", "golines", "--variant", "poetry"],
        ["--algorithm", "golines", "--scheduler", "async", "--float"],
        ["--algorithm", "golines", "--n", "5", "--k", "1", "9"],
        ["--algorithm", "golines", "--start", "collinear"],
        ["--algorithm", "golines", "--steps", "-3"],
    ],
)
def test_simulate_cli_bad_input_is_one_line_and_exit_2(args):
    code, _, err = run(["simulate", *args, "--quiet"])
    assert code == 2
    assert len(err.strip().splitlines()) == 1 and "Traceback" not in err


def test_simulate_cli_conflicting_motion_flags_exit_2():
    code, _, err = run(["simulate", "--algorithm", "golines", "--rigid", "--delta", "1"])
    assert code == 2 and "not allowed with argument --rigid" in err.strip().splitlines()[-1]


def test_a_run_too_large_to_replay_is_refused_before_it_runs(tmp_path):
    """49 robots x 300000 events exceed what replay reads: refused at once, nothing written."""
    import time

    from verify.model.limits import MAX_WORK

    out = tmp_path / "big.json"
    t0 = time.perf_counter()
    err = io.StringIO()
    args = ["simulate", "--algorithm", "golines", "--n", "49", "--scheduler", "async", "--steps", "300000"]
    code = main([*args, "--out", str(out)], io.StringIO(), err)
    assert code == 2 and not out.exists() and time.perf_counter() - t0 < 5
    assert f"{MAX_WORK:,} robots x moves" in err.getvalue() and err.getvalue().count("\n") == 1


def test_a_trace_over_the_file_limit_is_not_written(tmp_path, monkeypatch):
    monkeypatch.setattr("verify.model.limits.MAX_FILE_BYTES", 2000)
    out = tmp_path / "t.json"
    err = io.StringIO()
    code = main(["simulate", "--algorithm", "gather42", "--steps", "30", "--out", str(out)], io.StringIO(), err)
    assert code == 2 and not out.exists() and "not written" in err.getvalue()


def test_a_float_run_that_gathers_ends_cleanly():
    """Gathering for good is decided on float coordinates too (screening runs only)."""
    out = io.StringIO()
    args = ["simulate", "--algorithm", "gather42", "--float", "--rigid", "--steps", "300", "-q"]
    code = main(args, out, io.StringIO())
    assert code == 0 and "gathered: True" in out.getvalue()
