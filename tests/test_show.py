"""`verify show`: pictures of executions (PNG, SVG, GIF, HTML), and what they are drawn from."""

from __future__ import annotations

import copy
import io
import json
import os
import re
import shutil
import tempfile
import xml.etree.ElementTree as ET
from pathlib import Path

import pytest
from PIL import Image

from algorithms.field import SQRT3, format_number
from verify.cli.main import main
from verify.pictures.scene import load_execution

ROOT = Path(__file__).resolve().parent.parent
CX = ROOT / "counterexamples"
ROUND = CX / "theorem-1-8e985c382cef.json"  # FSYNC, the Figure-10 lasso (one round, a loop)
ASYNC = CX / "lemma-5-non-increasing-d4405779347f.json"  # ASYNC events, no loop, robots move
LOOP = CX / "theorem-2-043beb5522ed.json"  # ASYNC Algorithm 2, the freeze, a loop over 8 events
GOLINES_ROUNDS = CX / "lemma-8-62c945703d31.json"  # FSYNC Algorithm 2, robots move
TRACES = {"round": ROUND, "async": ASYNC, "loop": LOOP, "golines-rounds": GOLINES_ROUNDS}


def run(*argv):
    out, err = io.StringIO(), io.StringIO()
    code = main([str(a) for a in argv], out, err)
    return code, out.getvalue(), err.getvalue()


def length(path: Path) -> int:
    data = json.loads(path.read_text())
    return len(data.get("steps") or data.get("events"))


def robots(path: Path) -> int:
    return int(json.loads(path.read_text())["model"]["n"])


def show(tmp_path: Path, trace: Path, suffix: str, *extra) -> Path:
    out = tmp_path / f"{trace.stem}.{suffix}"
    code, stdout, err = run("show", trace, "--out", out, *extra)
    assert code == 0, err
    assert f"Wrote {out}" in stdout
    assert out.is_file()
    assert not [p for p in tmp_path.iterdir() if p.name.endswith(".tmp")]
    return out


# -- the pictures ---------------------------------------------------------------------
@pytest.mark.parametrize("name", sorted(TRACES))
def test_png_is_a_real_picture(tmp_path, name):
    out = show(tmp_path, TRACES[name], "png")
    assert out.stat().st_size > 20_000
    with Image.open(out) as im:
        assert im.format == "PNG"
        assert im.width >= 600 and im.height >= 600
        colours = im.convert("RGB").getcolors(maxcolors=1 << 20)
        assert colours is not None and len(colours) > 50
        # The robots' own colours are on the page, not only black text on white.
        rgb = {c for _, c in colours}
        assert (0xD6, 0x27, 0x28) in rgb and (0x1F, 0x77, 0xB4) in rgb


@pytest.mark.parametrize("name", sorted(TRACES))
def test_svg_has_one_marker_per_robot(tmp_path, name):
    out = show(tmp_path, TRACES[name], "svg", "--step", 1)
    tree = ET.parse(out)
    ids = [e.get("id") for e in tree.iter() if re.fullmatch(r"robot-\d+", e.get("id") or "")]
    assert sorted(ids) == sorted(f"robot-{i}" for i in range(robots(TRACES[name])))


@pytest.mark.parametrize("name", ["round", "async", "loop"])
def test_gif_has_one_frame_per_state(tmp_path, name):
    out = show(tmp_path, TRACES[name], "gif")
    with Image.open(out) as im:
        assert im.format == "GIF"
        assert im.n_frames == length(TRACES[name]) + 1
        assert im.width >= 600


@pytest.mark.parametrize("name", sorted(TRACES))
def test_html_is_self_contained(tmp_path, name):
    out = show(tmp_path, TRACES[name], "html")
    text = out.read_text()
    assert "<script src" not in text and "<link" not in text and "@import" not in text
    assert not re.search(r"(src|href)\s*=\s*[\"']?(https?:)?//", text)
    blob = re.search(r'<script type="application/json" id="execution-data">(.*?)</script>', text, re.S)
    assert blob is not None
    data = json.loads(blob.group(1))
    assert len(data["frames"]) == length(TRACES[name]) + 1


def test_the_step_drawn_changes_the_still(tmp_path):
    a = show(tmp_path, ASYNC, "png", "--step", 0).read_bytes()
    b = (tmp_path / "b.png").resolve()
    code, _, err = run("show", ASYNC, "--out", b, "--step", 5)
    assert code == 0, err
    assert a != b.read_bytes()


def test_overwrites_the_named_output_atomically_with_force_only(tmp_path):
    out = tmp_path / "x.png"
    out.write_bytes(b"old")
    code, _, err = run("show", ROUND, "--out", out)
    assert code == 2 and "exists; pass --force to replace it" in err and out.read_bytes() == b"old"
    code, _, err = run("show", ROUND, "--out", out, "--force")
    assert code == 0, err
    assert out.read_bytes()[:8] == b"\x89PNG\r\n\x1a\n"
    assert sorted(p.name for p in tmp_path.iterdir()) == ["x.png"]


# -- what is drawn, exactly -----------------------------------------------------------
def test_round_frames_hold_views_destinations_and_the_loop():
    e = load_execution(ROUND)
    assert [len(f.positions) for f in e.frames] == [4, 4]
    first = e.frames[0]
    assert {look.robot: look.seen for look in first.looks} == {0: (1, 3), 1: (2, 3), 2: (0, 3), 3: (0, 1)}
    # Every move of the Figure-10 round reaches its target: the next state is the destinations.
    for look in first.looks:
        assert look.dest == look.stop_at == e.frames[1].positions[look.robot]
    # The centre robot waits, each vertex robot goes to the midpoint of its edge.
    assert first.looks[3].dest == first.positions[3]
    p0, p1 = first.positions[0], first.positions[1]
    assert first.looks[0].dest == type(p0)((p0.x + p1.x) / 2, (p0.y + p1.y) / 2)
    assert e.loop is not None and e.loop.valid and e.loop.to == 0
    assert first.repeated and not e.frames[1].repeated
    assert not e.golines and not e.extremal


def test_async_frames_hold_looks_and_open_cycles():
    e = load_execution(ASYNC)
    data = json.loads(ASYNC.read_text())
    assert len(e.frames) == len(data["events"]) + 1
    for k, event in enumerate(data["events"]):
        frame = e.frames[k]
        if "look" in event:
            (look,) = frame.looks
            assert look.robot == event["look"] and look.seen == tuple(event["view"])
            # the robot's open cycle after the Look goes to the destination it computed
            assert (event["look"], look.dest) in [(i, s.b) for i, s in e.frames[k + 1].cycles]
        else:
            assert frame.looks == ()
            robot = event.get("move", event.get("end"))
            assert robot in [i for i, _ in frame.cycles]
    assert e.loop is None and not any(f.repeated for f in e.frames)


def test_golines_overlays_are_the_paper_geometry():
    e = load_execution(LOOP)
    assert e.golines
    initial = e.frames[0].positions
    # Extremal lines: 60 and 120 degrees, every robot of state 0 between them, meeting at T,
    # sqrt3/2 * d above the top line, d the distance between the extremal points on it (Lemma 9).
    left, right = e.extremal
    for seg, sign in ((left, 1), (right, -1)):
        dx, dy = seg.b.x - seg.a.x, seg.b.y - seg.a.y
        assert dy > 0 and dy * dy == 3 * dx * dx and (dx > 0) == (sign > 0)
        assert seg.b == e.extremal_t
    inv = SQRT3 / 3
    assert all(p.x - p.y * inv >= left.a.x - left.a.y * inv for p in initial)
    assert all(p.x + p.y * inv <= right.a.x + right.a.y * inv for p in initial)
    assert any(p.x - p.y * inv == left.a.x - left.a.y * inv for p in initial)
    top = max(p.y for p in initial)
    on_top = sorted(p.x for p in initial if p.y == top)
    assert e.extremal_t is not None
    assert e.extremal_t.y == top + SQRT3 / 2 * (on_top[-1] - on_top[0])
    assert e.levels(0) == tuple(sorted({p.y for p in initial}))
    assert all(look.apex is None for f in e.frames for look in f.looks)


@pytest.mark.parametrize("trace", [LOOP, GOLINES_ROUNDS, CX / "lemma-8-022622f05a80.json"], ids=lambda p: p.stem)
def test_go_lines_are_those_the_destinations_lie_on(trace):
    """Go-lines at 60 and 120 degrees up to the topmost line seen (the traces use y-preserving
    frames, some mirrored or scaled), and every destination of a robot below that line is on
    one of them, straight above it, or where it stands."""
    e = load_execution(trace)
    below = [look for f in e.frames for look in f.looks if look.top is not None]
    assert below
    for look in below:
        assert len(look.go_lines) == 2
        for seg in look.go_lines:
            dx, dy = seg.b.x - seg.a.x, seg.b.y - seg.a.y
            assert seg.a == look.own and seg.b.y == look.top and dy > 0 and dy * dy == 3 * dx * dx
        assert {seg.b.x > look.own.x for seg in look.go_lines} == {True, False}
        dx, dy = look.dest.x - look.own.x, look.dest.y - look.own.y
        assert look.dest == look.own or dx == 0 < dy or (dy > 0 and dy * dy == 3 * dx * dx)

    def d2(p, q):
        return (p.x - q.x) ** 2 + (p.y - q.y) ** 2

    for f in e.frames:
        for look in f.looks:
            if look.apex is None:
                continue
            # Case B(1.2)(ii): up off its own line, nothing seen above it, the apex of an
            # equilateral triangle on itself and a position it saw on its line.
            t, own = look.apex, look.own
            assert look.top is None and t.y > own.y
            assert any(
                f.positions[j].y == own.y and d2(t, own) == d2(t, f.positions[j]) == d2(own, f.positions[j])
                for j in look.seen
            )


def test_html_hover_text_holds_the_exact_coordinates(tmp_path):
    out = show(tmp_path, ASYNC, "html")
    data = json.loads(re.search(r'id="execution-data">(.*?)</script>', out.read_text(), re.S).group(1))
    initial = json.loads(ASYNC.read_text())["initial"]
    texts = [p[2] for p in data["frames"][0]["pos"]]
    assert texts == [f"({x}, {y})" for x, y in initial]
    assert any("sqrt(3)" in t for t in texts)
    assert texts[0] == f"({format_number(load_execution(ASYNC).frames[0].positions[0].x)}, -7/8)"


# -- bad input ------------------------------------------------------------------------
def _bad_trace(tmp_path: Path) -> Path:
    data = json.loads(ROUND.read_text())
    data = copy.deepcopy(data)
    data["steps"][0]["moves"][0]["view"] = [1]  # shown too few positions: illegal
    f = tmp_path / "bad.json"
    f.write_text(json.dumps(data))
    return f


@pytest.mark.parametrize(
    "case, expected",
    [
        ("invalid-trace", "steps[0]: robot 0 is shown 1 positions"),
        ("missing-file", "cannot read file"),
        ("not-json", "not valid JSON"),
        ("unknown-suffix", "cannot tell the picture format from '.jpg'"),
        ("no-suffix", "cannot tell the picture format from no suffix"),
        ("step-out-of-range", "--step 2 is outside 0..1"),
        ("no-such-folder", "no such folder"),
    ],
)
def test_bad_input_exits_2_with_one_line(tmp_path, case, expected):
    trace, out, extra = ROUND, tmp_path / "out.png", []
    if case == "invalid-trace":
        trace = _bad_trace(tmp_path)
    elif case == "missing-file":
        trace = tmp_path / "missing.json"
    elif case == "not-json":
        trace = tmp_path / "x.json"
        trace.write_text("{")
    elif case == "unknown-suffix":
        out = tmp_path / "out.jpg"
    elif case == "no-suffix":
        out = tmp_path / "out"
    elif case == "step-out-of-range":
        extra = ["--step", "2"]
    elif case == "no-such-folder":
        out = tmp_path / "nowhere" / "out.png"
    code, stdout, err = run("show", trace, "--out", out, *extra)
    assert code == 2
    lines = err.strip().splitlines()
    assert len(lines) == 1 and expected in lines[0], err
    assert "Traceback" not in err + stdout
    assert not out.exists()
    assert not [p for p in tmp_path.rglob("*.tmp")]


# -- the HTML page in a real browser --------------------------------------------------
def _browser_paths() -> tuple[str, str] | None:
    chromium = next((p for p in map(shutil.which, ("chromium", "chromium-browser", "google-chrome")) if p), None)
    driver = shutil.which("chromedriver")
    return (chromium, driver) if chromium and driver else None


@pytest.fixture(scope="module")
def browser():
    paths = _browser_paths()
    try:
        from selenium import webdriver
        from selenium.webdriver.chrome.service import Service
    except ImportError:
        paths = None
    if paths is None:
        if os.environ.get("CI"):
            pytest.fail("CI needs chromium, chromium-driver and selenium for the HTML test (.ci/run installs them)")
        pytest.skip("no chromium, chromedriver or selenium found (apt-get install chromium chromium-driver)")
    opts = webdriver.ChromeOptions()
    opts.binary_location = paths[0]
    profile = tempfile.mkdtemp(prefix="verify-show-chromium-")
    for flag in (
        "--headless",
        "--no-sandbox",
        "--disable-gpu",
        "--disable-quic",
        "--no-first-run",
        "--disable-background-networking",
        "--disable-component-update",
        "--disable-sync",
        "--window-size=1000,1100",
        f"--user-data-dir={profile}",
    ):
        opts.add_argument(flag)
    opts.set_capability("goog:loggingPrefs", {"browser": "ALL"})
    driver = webdriver.Chrome(options=opts, service=Service(paths[1]))
    try:
        yield driver
    finally:
        driver.quit()
        shutil.rmtree(profile, ignore_errors=True)


def _severe(driver) -> list:
    return [e for e in driver.get_log("browser") if e.get("level") == "SEVERE"]


def _robots_drawn(driver, n: int) -> list[tuple[str, str]]:
    from selenium.webdriver.common.by import By

    circles = [driver.find_element(By.ID, f"robot-{i}") for i in range(n)]
    return [(c.get_attribute("cx"), c.get_attribute("cy")) for c in circles]


@pytest.mark.parametrize("name", ["round", "async", "loop"])
def test_html_loads_and_the_slider_changes_the_step(tmp_path, browser, name):
    from selenium.webdriver.common.action_chains import ActionChains
    from selenium.webdriver.common.by import By
    from selenium.webdriver.common.keys import Keys

    trace = TRACES[name]
    out = show(tmp_path, trace, "html")
    browser.get(out.resolve().as_uri())
    assert _severe(browser) == []
    n, last = robots(trace), length(trace)
    label = browser.find_element(By.ID, "step-label")
    assert label.text.startswith(f"state 0 of {last}")
    before = _robots_drawn(browser, n)
    assert len(browser.find_elements(By.CSS_SELECTOR, "line.sight")) > 0  # the first Look's arrows
    bands = browser.find_elements(By.CSS_SELECTOR, "polyline.loop-band")
    assert len(bands) == (n if json.loads(trace.read_text()).get("loop") else 0)
    slider = browser.find_element(By.ID, "step")
    slider.send_keys(Keys.END)  # keyboard on the slider, as a person would
    assert label.text.startswith(f"state {last} of {last}")
    assert browser.find_element(By.ID, "caption").text.startswith(f"state {last} of {last}")
    after = _robots_drawn(browser, n)
    execution = load_execution(trace)
    moved = execution.frames[0].positions != execution.frames[-1].positions
    assert (before != after) == moved
    slider.send_keys(Keys.HOME)
    assert label.text.startswith(f"state 0 of {last}") and _robots_drawn(browser, n) == before
    # Hovering a robot shows its exact coordinates.
    ActionChains(browser).move_to_element(browser.find_element(By.ID, "robot-0")).perform()
    tip = browser.find_element(By.ID, "tip")
    p = execution.frames[0].positions[0]
    assert tip.text == f"robot 0: ({format_number(p.x)}, {format_number(p.y)})"
    assert _severe(browser) == []


def test_html_console_errors_are_caught(tmp_path, browser):
    """The console check can fail: a page whose script throws is reported as SEVERE."""
    page = tmp_path / "broken.html"
    page.write_text("<!DOCTYPE html><html><body><script>undefinedFunction();</script></body></html>")
    browser.get(page.resolve().as_uri())
    assert _severe(browser)


def test_the_readme_picture_is_committed_and_referenced():
    picture = ROOT / "docs" / "images" / "theorem-1-figure-10.png"
    with Image.open(picture) as im:
        assert im.format == "PNG" and im.width >= 600
    assert "docs/images/theorem-1-figure-10.png" in (ROOT / "README.md").read_text()
