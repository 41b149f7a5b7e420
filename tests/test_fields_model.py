"""Coordinates outside Q(sqrt3): canonical forms, geometry, user robograms with square
roots through simulate, check, search and show, and proofs with constants of other fields."""

from __future__ import annotations

import io
import json
import random
import time
from collections.abc import Sequence
from pathlib import Path

import pytest
from hypothesis import given, settings
from hypothesis import strategies as st

from algorithms.algebraic import Algebraic, sqrt
from algorithms.field import SQRT3, QSqrt3, exact
from algorithms.geometry import (
    Point,
    Similarity,
    centroid,
    convex_hull,
    dist2,
    is_120_vertex,
    is_between,
    is_collinear,
    is_equilateral,
    is_in_closed_hull,
    midpoint,
    orientation,
)
from algorithms.geometry.canonical import similarity_key, sized_key
from verify.cli.main import main
from verify.errors import UsageError
from verify.experiments.runs import parse_start, simulate
from verify.model.generators import configuration
from verify.model.model import Model
from verify.model.user_robograms import load_user_algorithm
from verify.searches.explore import canonical_key, explore
from verify.searches.strategies import configurations

ROOT = Path(__file__).resolve().parent.parent
STEP_ONE = "examples.step_one:robogram"
R2 = sqrt(2)
HALF_R2 = R2 / 2
TWO = Model("fsync", 2, (1, 1), True, None)


@pytest.fixture(autouse=True)
def in_repo(monkeypatch):
    monkeypatch.chdir(ROOT)  # examples/ and tests/ are imported from the current folder


def run(*argv):
    out, err = io.StringIO(), io.StringIO()
    code = main([str(a) for a in argv], out, err)
    return code, out.getvalue(), err.getvalue()


def P(x, y) -> Point:
    return Point(exact(x), exact(y))


def _irrational(config: Sequence[Point]) -> bool:
    return any(type(v) is Algebraic for p in config for v in p)


def _turn45(p: Point, scale: object = 1, tx: object = 0, ty: object = 0) -> Point:
    """A rotation by 45 degrees (cos = sin = sqrt(2)/2), a scaling and a translation."""
    return Point(scale * HALF_R2 * (p.x - p.y) + tx, scale * HALF_R2 * (p.x + p.y) + ty)  # type: ignore[operator]


# -- robograms of these tests (``--algorithm tests.test_fields_model:NAME``) -------------------
def toward_centroid(own: Point, others: Sequence[Point], variant: str | None = None) -> tuple[Point, ...]:
    """sqrt(2)/2 of the way to the centroid of what it sees: a convex combination with
    weights in Q(sqrt(2))."""
    c = centroid(own, *others)
    return (Point(own.x + (c.x - own.x) * HALF_R2, own.y + (c.y - own.y) * HALF_R2),)


def past_nearest(own: Point, others: Sequence[Point], variant: str | None = None) -> tuple[Point, ...]:
    """sqrt(2) times the way to the nearest robot: two robots end farther apart than they began."""
    if not others:
        return (own,)
    q = min(others, key=lambda p: (dist2(own, p), p.y, p.x))
    return (Point(own.x + (q.x - own.x) * R2, own.y + (q.y - own.y) * R2),)


def scaled_first(own: Point, others: Sequence[Point], variant: str | None = None) -> tuple[Point, ...]:
    """Wrong on purpose: sqrt(2)/2 of the way to the first robot listed (order-dependent)."""
    if not others:
        return (own,)
    q = others[0]
    return (Point(own.x + (q.x - own.x) * HALF_R2, own.y + (q.y - own.y) * HALF_R2),)


# -- canonical forms ------------------------------------------------------------------------
KITE = (P(0, 0), Point(R2, exact(0)), Point(HALF_R2, exact(1)), Point(exact(1) / 3, exact(-2)))  # no symmetry


def test_a_rotated_scaled_relabelled_copy_in_q_sqrt2_has_the_same_key():
    moved = tuple(_turn45(p, 3, 1, -R2) for p in reversed(KITE))
    assert _irrational(moved) and moved != KITE
    assert similarity_key(moved) == similarity_key(KITE)
    mirrored = tuple(_turn45(Point(p.x, -p.y), 2) for p in KITE)
    assert similarity_key(mirrored) == similarity_key(KITE)
    key, size = sized_key(KITE)
    moved_key, moved_size = sized_key(moved)
    assert key == moved_key and size != moved_size  # scaled by 3: the size tells them apart
    assert similarity_key(moved, "y-axis") != similarity_key(KITE, "y-axis")  # a turn is not y-preserving
    upright = tuple(Point(-3 * p.x + R2, 3 * p.y - 1) for p in KITE)  # mirror, scale, translate
    assert similarity_key(upright, "y-axis") == similarity_key(KITE, "y-axis")


def test_a_configuration_that_is_not_similar_gets_another_key():
    other = (P(0, 0), Point(R2, exact(0)), Point(HALF_R2, exact(1)), Point(exact(1) / 3, exact(-3)))
    assert similarity_key(other) != similarity_key(KITE)
    assert similarity_key(other, "y-axis") != similarity_key(KITE, "y-axis")
    doubled = (*KITE[:3], KITE[2])  # multiplicities count
    assert similarity_key(doubled) != similarity_key((*KITE[:3], KITE[1]))


def test_a_configuration_similar_to_one_of_q_sqrt3_gets_the_integer_key_of_that_one():
    square = (P(0, 0), P(1, 0), P(1, 1), P(0, 1))
    tilted = tuple(_turn45(p, R2 / 3, HALF_R2, 2) for p in square)
    assert _irrational(tilted)
    assert similarity_key(tilted) == similarity_key(square)
    assert isinstance(similarity_key(tilted)[0], int)  # the fast path's integer form
    grown = tuple(Point(R2 * p.x + 1, R2 * p.y - R2) for p in square)  # keeps the y direction
    assert similarity_key(grown, "y-axis") == similarity_key(square, "y-axis")
    assert sized_key(grown, "y-axis") == (similarity_key(square, "y-axis"), (4, 0, 1))  # diameter^2 = 2 * 2
    two = (P(0, 0), Point(HALF_R2, HALF_R2))  # every pair of points is similar to every other
    assert similarity_key(two) == similarity_key((P(3, 1), P(3, 5)))
    assert sized_key(two)[1] == (1, 0, 1)  # |two|^2 = 1, in lowest terms


field_configs = st.one_of(configurations(3, constants=(R2,)), configurations(4, constants=(R2, SQRT3 / 2)))


@settings(max_examples=25, deadline=None)
@given(field_configs, st.permutations(range(4)), st.integers(1, 3))
def test_the_key_in_q_sqrt2_identifies_what_the_value_form_identifies(config, perm, k):
    moved = tuple(_turn45(config[i], k, R2, 1) for i in perm if i < len(config))
    assert similarity_key(moved) == similarity_key(config)
    assert canonical_key(moved) == canonical_key(config)
    pinched = (*config[:-1], Point(config[-1].x + HALF_R2, config[-1].y))
    assert (similarity_key(pinched) == similarity_key(config)) == (canonical_key(pinched) == canonical_key(config))


# -- geometry over Q(sqrt2) and Q(sqrt2, sqrt3) ----------------------------------------------
def test_the_geometry_decides_exactly_in_other_fields():
    a, b = P(0, 0), Point(R2, R2)
    m = midpoint(a, b)
    assert m == Point(HALF_R2, HALF_R2) and is_collinear(a, m, b) and is_between(m, a, b)
    assert dist2(a, b) == 4 and type(dist2(a, b)) is QSqrt3
    c = Point(R2, exact(0))
    assert orientation(a, c, b) == 1 and orientation(a, b, c) == -1
    apex = Point(HALF_R2, HALF_R2 * SQRT3)  # (0, 0), (sqrt2, 0) and this: equilateral, in Q(sqrt2, sqrt3)
    assert is_equilateral(a, c, apex) and not is_equilateral(a, c, m)
    top = Point(HALF_R2, HALF_R2 / SQRT3)  # the apex of a 120-degree isosceles triangle on a c
    assert is_120_vertex(top, a, c) and not is_120_vertex(apex, a, c)
    assert set(convex_hull([a, c, b, m, centroid(a, c, b)])) == {a, c, b}
    assert is_in_closed_hull(centroid(a, c, b), [a, c, b]) and not is_in_closed_hull(Point(-R2, R2), [a, c, b])
    s = Similarity.mapping(a, c, P(1, 1), P(1, 3), False)  # z -> sqrt2*i*z + 1 + i
    assert s.apply(b) == P(-1, 3) and s.inverse().apply(s.apply(apex)) == apex and s.scale2() == 2


# -- a user robogram with square roots: the model, the searches, the CLI --------------------------
def test_the_step_one_robogram_swaps_for_ever_from_distance_sqrt2():
    load_user_algorithm(STEP_ONE)
    trace = simulate(STEP_ONE, steps=3, start="0,0; 1,1", k=(1, 1), rigid=True)
    low, high = Point(1 - HALF_R2, 1 - HALF_R2), Point(HALF_R2, HALF_R2)
    # a unit step each along the diagonal, to distance 2 - sqrt2 < 1; then each jumps onto the other
    assert trace.states == ((high, low), (low, high), (high, low))
    from verify.claims.replay import replay

    result = replay(trace)
    assert result.valid and result.met_at is None


def test_a_start_is_given_as_exact_points_in_any_field():
    assert parse_start("0,0; 1/2 + sqrt(2)/2, sqrt(3)") == (P(0, 0), Point(exact(1) / 2 + HALF_R2, SQRT3))
    for bad, words in (("0,0; 1", "not x,y"), ("0,0; 1,pi", "robot 1"), ("0,0; 1,0.5", "robot 1")):
        with pytest.raises(UsageError, match=words):
            parse_start(bad)
    load_user_algorithm(STEP_ONE)
    with pytest.raises(UsageError, match="--n 3 robots, but --start places 2"):
        simulate(STEP_ONE, steps=1, start="0,0; 1,1", n=3)
    with pytest.raises(UsageError, match="float"):
        simulate(STEP_ONE, steps=1, start=[(0, 0), (0.5, 1)])


def test_the_exhaustive_search_finds_the_loop_from_the_sqrt2_start():
    load_user_algorithm(STEP_ONE)
    out = explore(STEP_ONE, None, TWO, (P(0, 0), P(1, 1)), 4, time.monotonic() + 30)
    assert out.found is not None and out.found.loop is not None
    from verify.claims.replay import replay

    result = replay(out.found)
    assert result.valid and result.loop is not None and result.loop.valid and result.loop.never_gathers
    assert result.loop.similarity is not None and _irrational([Point(result.loop.similarity.ma, exact(0))])


def test_algebraic_destinations_are_checked_like_any_other():
    load_user_algorithm("tests.test_fields_model:scaled_first")
    with pytest.raises(UsageError, match="depends on the order of the robots"):
        simulate("tests.test_fields_model:scaled_first", steps=2, start="0,0; 1,0; 0,sqrt(2)", k=(2, 2), rigid=True)


def test_the_searches_draw_points_of_a_given_field():
    assert not any(_irrational(configuration(random.Random(s), 4)) for s in range(20))
    drawn = [configuration(random.Random(s), 4, constants=(R2,)) for s in range(20)]
    assert any(_irrational(c) for c in drawn)
    from verify.searches.random_search import random_search

    load_user_algorithm("tests.test_fields_model:past_nearest")
    load_user_algorithm("tests.test_fields_model:toward_centroid")
    model = Model("fsync", 3, (2, 2), True, None)
    past, toward = "tests.test_fields_model:past_nearest", "tests.test_fields_model:toward_centroid"
    out = random_search("generic/hull", past, None, 30, 0, 5, model, constants=(R2,))
    assert out.found is not None  # past the nearest robot is outside the hull
    quiet = random_search("generic/hull", toward, None, 30, 0, 5, model, constants=(R2,))
    assert quiet.found is None and quiet.stats["constants"] == ["sqrt(2)"]


def test_simulate_check_and_search_run_the_step_one_robogram(tmp_path):
    trace_file = tmp_path / "step.json"
    code, out, err = run(
        "simulate", "--algorithm", STEP_ONE, "--n", "2", "--k", "1", "1", "--rigid", "--steps", "4", "--out", trace_file
    )
    assert code == 0, err
    assert "exact run" in out and "gathered: False" in out
    states = json.loads(trace_file.read_text())["states"]
    assert any("sqrt(" in v and "sqrt(3)" not in v for s in states for p in s for v in p), states
    code, out, err = run("replay", "--json", "--algorithm", STEP_ONE, trace_file)
    assert code == 0, err
    assert json.loads(out)["valid"] and json.loads(out)["steps"] == 4
    code, out, err = run("show", "--algorithm", STEP_ONE, trace_file, "--out", tmp_path / "step.svg", "--step", "2")
    assert code == 0 and (tmp_path / "step.svg").read_text().startswith("<?xml"), err
    code, out, err = run(
        "check", "generic/gathers", "--algorithm", STEP_ONE, "--n", "2", "--rigid", "--json", "--dir", tmp_path / "f"
    )
    assert code == 0, err
    [obj] = [json.loads(line) for line in out.splitlines()]
    # a unit step does not scale with the frame: a frame that grows with the robots keeps the
    # step a fixed fraction of the distance, and the adversary repeats the round for ever
    assert obj["verdict"] == "refuted" and "valid loop" in obj["evidence"], obj
    [found] = list((tmp_path / "f").iterdir())
    code, out, err = run("replay", "--json", "--algorithm", STEP_ONE, found)
    assert code == 0 and json.loads(out)["loop"]["never_gathers"], err
    code, out, err = run(
        "search", "generic/hull", "--method", "exhaustive", "--algorithm", STEP_ONE, "--n", "2", "--rigid",
        "--max-depth", "3", "--json", "--dir", tmp_path / "g",
    )  # fmt: skip
    assert code == 0, err
    [obj] = [json.loads(line) for line in out.splitlines()]
    assert obj["verdict"] == "not-refuted", obj  # the step stays on the segment to the nearest robot


# -- symbolic execution and proofs --------------------------------------------------------------
def test_a_constant_of_q_sqrt2_is_followed_and_the_convexity_proof_holds(tmp_path):
    code, out, err = run(
        "check", "generic/hull", "generic/span", "--algorithm", "tests.test_fields_model:toward_centroid",
        "--n", "3", "--json", "--dir", tmp_path,
    )  # fmt: skip
    assert code == 0, err
    verdicts = {json.loads(line)["claim"]: json.loads(line) for line in out.splitlines()}
    assert {c: v["verdict"] for c, v in verdicts.items()} == {"generic/hull": "proved", "generic/span": "proved"}
    assert "convex combination" in verdicts["generic/hull"]["evidence"]


def test_a_square_root_of_a_coordinate_is_refused_by_the_symbolic_executor():
    from algorithms.registry import get_algorithm
    from verify.proofs.symbolic import NotSymbolic, robogram_paths

    load_user_algorithm(STEP_ONE)
    with pytest.raises(NotSymbolic, match="exact number"):
        robogram_paths(get_algorithm(STEP_ONE), None, 1)


def test_z3_gets_a_constant_of_q_sqrt2_by_its_minimal_polynomial_and_interval():
    z3 = pytest.importorskip("z3")
    from verify.proofs.paths_z3 import constant_facts, sqrt3_facts, to_z3
    from verify.proofs.symbolic import Poly

    x = Poly.variable(0, 1, None)
    poly = x * R2 - 1  # sqrt(2)*x - 1
    facts = constant_facts(z3, [poly])
    assert len(facts) == 3  # m(theta) = 0 and the two ends of theta's interval
    v = z3.Real("v")
    term = to_z3(poly, [v], sqrt3_facts(z3)[0])
    for low, answer in ((7070, z3.unsat), (7071, z3.sat)):  # v = 1/sqrt(2) = 0.70710678...
        s = z3.Solver()
        s.add(*facts, term == 0, v > z3.Q(low, 10000), v < z3.Q(low + 1, 10000))
        assert s.check() == answer
    s = z3.Solver()
    s.add(*facts, term == 0, v < 0)  # the facts name +sqrt(2), not its conjugate
    assert s.check() == z3.unsat
    assert constant_facts(z3, [x * SQRT3 - 1]) == []  # Q(sqrt3) keeps its own facts


def test_z3_synthesis_with_a_constant_of_q_sqrt2_finds_a_round_that_replays():
    pytest.importorskip("z3")
    from verify.claims.replay import breaks_claim
    from verify.proofs.synthesis import synthesize

    load_user_algorithm("tests.test_fields_model:past_nearest")
    out = synthesize("generic/span", "tests.test_fields_model:past_nearest", None, TWO, 60)
    assert out.status == "found" and out.found is not None, out.stats
    loop, broken = breaks_claim(out.found, "generic/span")
    assert broken
    from verify.claims.replay import replay

    result = replay(out.found)
    assert result.valid and _irrational(result.states[-1])


# -- pictures -----------------------------------------------------------------------------------
def test_a_picture_of_the_sqrt2_run_is_drawn_with_exact_labels(tmp_path):
    from PIL import Image

    from verify.pictures.scene import build_execution
    from verify.pictures.show import write_picture

    load_user_algorithm(STEP_ONE)
    trace = simulate(STEP_ONE, steps=3, start="0,0; 1,1", k=(1, 1), rigid=True)
    execution = build_execution(trace)
    write_picture(execution, tmp_path / "step.png", 1)
    with Image.open(tmp_path / "step.png") as img:
        assert img.size[0] > 100 and len(img.convert("RGB").getcolors(1 << 16) or ()) > 2
    write_picture(execution, tmp_path / "step.html")
    page = (tmp_path / "step.html").read_text()
    assert "1/2*sqrt(2)" in page and "1 - 1/2*sqrt(2)" in page


def test_the_documented_sqrt2_start_runs_and_its_file_replays(tmp_path, monkeypatch):
    import re

    text = (ROOT / "docs" / "your-algorithm.md").read_text()
    [snippet] = [b for b in re.findall(r"```python\n(.*?)```", text, flags=re.S) if 'start="0,0; 1,1"' in b]
    monkeypatch.syspath_prepend(str(ROOT))
    monkeypatch.chdir(tmp_path)
    exec(compile(snippet, "docs/your-algorithm.md", "exec"), {})
    assert (tmp_path / "sqrt2.png").stat().st_size > 0
    code, out, err = run("replay", "--json", "--algorithm", STEP_ONE, tmp_path / "sqrt2.json")
    assert code == 0, err
    obj = json.loads(out)
    assert obj["valid"] and obj["steps"] == 3 and obj["met_at"] is None
    assert "sqrt(2)" in (tmp_path / "sqrt2.json").read_text()
