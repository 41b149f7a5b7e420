"""Hard examples are really found by the whole adversary: a bug on a Pythagorean start
shape falls to ``verify check`` itself, and a bug that only a robot's mirrored frame
reaches falls to the exhaustive search, which gives robots the frames the model allows."""

from __future__ import annotations

import json
import time

import pytest

from algorithms.field import exact
from algorithms.geometry import Point
from tests.quality.adversary_robograms import is_345
from tests.test_custom import run
from verify.claims.registry import resolve
from verify.claims.replay import replay_file, replay_trace
from verify.claims.verdict import Verdict
from verify.model.model import Model
from verify.model.user_robograms import load_user_algorithm
from verify.searches.choices import probe_frames
from verify.searches.explore import explore
from verify.verdicts.search import search_yours

FREEZES = "tests.quality.adversary_robograms:freezes_on_345"
LEFT_HANDED = "tests.quality.adversary_robograms:freezes_on_left_handed_345"
THREE = ["--scheduler", "fsync", "--n", "3", "--k", "2", "2", "--rigid"]
#: A 3-4-5 triangle, right angle at the origin.
TRIANGLE = (Point(exact(0), exact(0)), Point(exact(3), exact(0)), Point(exact(0), exact(4)))


def _saved(folder):
    [path] = [p for p in folder.iterdir() if p.suffix == ".json"]
    return path


def test_a_freeze_on_a_3_4_5_triangle_is_refuted_by_verify_check(tmp_path, monkeypatch):
    """The start shapes have Pythagorean triangles: three robots on a 3-4-5 triangle never
    move, which the check finds and saves as a lasso that replays."""
    monkeypatch.chdir(tmp_path)
    code, out, err = run("check", "generic/gathers", "--algorithm", FREEZES, *THREE, "--dir", "mine", "--json")
    [row] = [json.loads(line) for line in out.splitlines() if line.startswith("{") and '"claim"' in line]
    assert row["verdict"] == "refuted", (row, err)
    replayed = replay_file(_saved(tmp_path / "mine"))
    assert replayed.valid and replayed.loop is not None and replayed.loop.valid and replayed.loop.never_gathers
    assert any(v.claim == "generic/gathers" for v in replayed.violations)
    repeated = (replayed.trace.initial, *replayed.states)[replayed.loop.to]
    assert is_345(*repeated)  # the robots stand on a 3-4-5 triangle, and stay there


@pytest.mark.parametrize("agreement", ["none", "y-axis"])
def test_a_bug_only_a_mirrored_frame_reaches_is_found_by_the_exhaustive_search(agreement):
    """Under the global axes the robots of a 3-4-5 triangle see it with both handednesses,
    so some move and the robots gather; with a robot's frame mirrored (which both
    agreements allow) all three stay, and the search finds that lasso."""
    load_user_algorithm(LEFT_HANDED)
    model = Model("fsync", 3, (2, 2), True, None, agreement)
    deadline = time.monotonic() + 600
    only_global = explore(LEFT_HANDED, None, model, TRIANGLE, 3, deadline, "generic/gathers", frames=(None,))
    assert only_global.found is None and only_global.complete  # the whole tree: the robots gather
    out = explore(LEFT_HANDED, None, model, TRIANGLE, 3, deadline, "generic/gathers")
    assert out.found is not None and out.found.loop is not None
    frames = [m.frame for s in out.found.steps for m in s.moves]
    assert any(f is not None and f.mirror for f in frames)
    assert all(f in probe_frames(model) for f in frames)
    replayed = replay_trace(out.found)
    assert replayed.valid and replayed.loop.valid and replayed.loop.never_gathers


def test_the_mirror_bug_falls_to_verify_search_exhaustive_from_its_generated_starts(tmp_path):
    load_user_algorithm(LEFT_HANDED)
    [claim] = resolve("generic/gathers")
    model = Model("fsync", 3, (2, 2), True, None)
    result = search_yours(claim, "exhaustive", LEFT_HANDED, model, 600.0, 0, tmp_path, max_depth=2)
    assert result.verdict is Verdict.REFUTED, result.evidence
    assert result.method.startswith("exhaustive search, counterexample replayed")
    replayed = replay_file(_saved(tmp_path))
    assert replayed.valid and replayed.loop is not None and replayed.loop.never_gathers
    assert any(m.frame is not None and m.frame.mirror for s in replayed.trace.steps for m in s.moves)
