"""`verify reproduce --quick`: the files exist, decode, and hold the numbers of the runs."""

from __future__ import annotations

import csv
import io
from pathlib import Path

import pytest

from algorithms.geometry.measurement import diameter2
from algorithms.registry import get_algorithm
from verify.cli.main import main
from verify.experiments.reproduce import AVERAGES_HEADER, FSYNC42_HEADER, SPOT_HEADER, SWEEP_HEADER
from verify.experiments.simulation import hull_area, simulate_steps
from verify.experiments.sweep import QUICK, collinear_start, model42, noncollinear_start, random_start, results
from verify.model.semantics import is_gathered

PNGS = (
    "fsync42_collinear_span.png",
    "fsync42_hull_area.png",
    "fsync42_snapshots.png",
    f"nk_convergence_{QUICK.few_seeds}_runs.png",
    f"nk_convergence_{QUICK.seeds}_runs.png",
    f"nk_movement_n{QUICK.movement_n}.png",
)


@pytest.fixture(scope="module")
def outdir(tmp_path_factory) -> Path:
    out = tmp_path_factory.mktemp("reproduction")
    err = io.StringIO()
    code = main(["reproduce", "--quick", "--out", str(out)], io.StringIO(), err)
    assert code == 0, err.getvalue()
    return out


@pytest.fixture(scope="module")
def res():
    return results(QUICK)


def read_csv(path: Path) -> list[dict[str, str]]:
    with path.open() as fh:
        return list(csv.DictReader(fh))


@pytest.mark.parametrize("name", PNGS)
def test_png_decodes_and_is_not_blank(outdir, name):
    from PIL import Image

    with Image.open(outdir / name) as im:
        im.load()
        assert im.format == "PNG" and im.width >= 300 and im.height >= 200
        colours = im.convert("RGB").getcolors(maxcolors=1 << 16)
    assert colours is None or len(colours) > 20  # lines, labels and markers, not a blank canvas


def test_csv_columns(outdir):
    for name, header in (
        ("fsync42.csv", FSYNC42_HEADER),
        ("sweep.csv", SWEEP_HEADER),
        ("averages.csv", AVERAGES_HEADER),
        ("spot_checks.csv", SPOT_HEADER),
    ):
        with (outdir / name).open() as fh:
            assert next(csv.reader(fh)) == list(header)
    rows = read_csv(outdir / "sweep.csv")
    assert len(rows) == len(QUICK.variants) * len(QUICK.ns) * QUICK.seeds


def test_collinear_span_is_what_rerunning_the_exact_simulation_gives(outdir):
    run = simulate_steps(
        get_algorithm("gather42"),
        None,
        model42(QUICK.delta),
        collinear_start(QUICK.seed),
        QUICK.rounds42,
        QUICK.seed,
        "exact",
        stop_when=is_gathered,
    )
    rows = [r for r in read_csv(outdir / "fsync42.csv") if r["collinear_width"]]
    assert [float(r["collinear_width"]) for r in rows] == pytest.approx(list(run.widths), rel=1e-9)
    assert all(float(r["collinear_height"]) == 0 for r in rows)
    # The paper: the horizontal span decreases monotonically. Checked on the exact states.
    assert run.states is not None
    spans = [max(p.x for p in c) - min(p.x for p in c) for c in run.states]
    assert all(b <= a for a, b in zip(spans, spans[1:], strict=False))
    assert spans[0] > spans[-1]


def test_hull_area_is_what_rerunning_gives_and_never_grows(outdir, res):
    run = simulate_steps(
        get_algorithm("gather42"),
        None,
        model42(QUICK.delta),
        noncollinear_start(QUICK.seed),
        QUICK.rounds42,
        QUICK.seed,
        "exact",
        stop_when=is_gathered,
    )
    assert run.states is not None
    areas = [hull_area(c) for c in run.states]
    assert all(b <= a for a, b in zip(areas, areas[1:], strict=False))
    assert areas[0] > 0
    rows = [r for r in read_csv(outdir / "fsync42.csv") if r["noncollinear_hull_area"]]
    assert [float(r["noncollinear_hull_area"]) for r in rows] == pytest.approx([float(a) for a in areas], rel=1e-9)
    spans = [float(diameter2(c)) ** 0.5 for c in run.states]
    assert [float(r["noncollinear_span"]) for r in rows] == pytest.approx(spans, rel=1e-9)


def test_sweep_rows_are_what_rerunning_the_float_runs_gives(outdir):
    rows = read_csv(outdir / "sweep.csv")
    alg = get_algorithm("golines")
    from verify.experiments.sweep import _converged, model_nk

    for r in rows[:: max(1, len(rows) // 4)]:
        n, seed = int(r["n"]), int(r["seed"])
        run = simulate_steps(
            alg,
            r["variant"],
            model_nk(n, QUICK.delta),
            random_start(n, seed),
            QUICK.max_steps,
            seed,
            "float",
            stop_when=_converged(QUICK.threshold),
        )
        h, v = run.first_below(0.1, "horizontal"), run.first_below(0.1, "vertical")
        assert r["steps_horizontal"] == ("" if h is None else str(h))
        assert r["steps_vertical"] == ("" if v is None else str(v))
        assert int(r["steps_run"]) == run.steps


def test_averages_match_the_sweep(outdir):
    sweep = read_csv(outdir / "sweep.csv")
    for row in read_csv(outdir / "averages.csv"):
        got = [
            int(s["steps_horizontal"])
            for s in sweep
            if s["variant"] == row["variant"]
            and s["n"] == row["n"]
            and s["steps_horizontal"]
            and int(s["seed"]) < QUICK.few_seeds
        ]
        assert int(row["converged_h5"]) == len(got)
        if got:
            assert float(row["horizontal_5"]) == pytest.approx(sum(got) / len(got), abs=0.05)


def test_spot_checks_count_decisions(outdir, res):
    rows = read_csv(outdir / "spot_checks.csv")
    assert len(rows) == len(QUICK.spots) * len(QUICK.variants)
    for r, s in zip(rows, res.spots, strict=True):
        assert int(r["decisions"]) == s.divergence.decisions > 0
        assert int(r["differing_decisions"]) == s.divergence.differing


def test_results_are_reproducible(res):
    again = results(QUICK)
    assert again.sweep == res.sweep
    assert again.collinear.widths == res.collinear.widths
    assert again.areas == res.areas


def test_summary_names_each_claim_mode_and_open_parameter(outdir):
    text = (outdir / "summary.md").read_text()
    for word in (
        "sim-42-collinear",
        "sim-42-area",
        "sim-nk-horizontal",
        "sim-nk-vertical",
        "float mode",
        "exact",
        "delta = 1/10",
        "500-650",
        "several thousand",
        "decisions differ",
    ):
        assert word in text, word


def test_reproduce_cli_refuses_a_file_as_folder(tmp_path):
    f = tmp_path / "x"
    f.write_text("")
    err = io.StringIO()
    assert main(["reproduce", "--quick", "--out", str(f), "--quiet"], io.StringIO(), err) == 2
    assert len(err.getvalue().strip().splitlines()) == 1


def test_quick_reproduce_never_writes_over_the_committed_results(tmp_path, monkeypatch):
    """Without --out, --quick writes to a new temporary folder; reproduction/ is untouched."""
    root = Path(__file__).resolve().parent.parent
    committed = {p.name: p.read_bytes() for p in (root / "reproduction").iterdir()}
    monkeypatch.chdir(root)
    out = io.StringIO()
    assert main(["reproduce", "--quick", "-q"], out, io.StringIO()) == 0
    written = Path(out.getvalue().split("files to ", 1)[1].split(":\n", 1)[0])
    assert written.is_dir() and written.resolve() != (root / "reproduction").resolve()
    assert {p.name: p.read_bytes() for p in (root / "reproduction").iterdir()} == committed
    assert (written / "summary.md").exists()
