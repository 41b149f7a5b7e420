"""The paper's simulation section reproduced as files: CSV tables, PNG figures and summary.md.

:func:`write_outputs` writes the numbers of :func:`verify.experiments.sweep.results` beside
the paper's statements.
"""

from __future__ import annotations

import csv
import io
from collections.abc import Sequence
from pathlib import Path
from typing import Any

from verify.experiments.sweep import Results
from verify.files import write_atomic as write_file_atomic


# -- files ---------------------------------------------------------------------------
def write_atomic(path: Path, data: bytes) -> None:
    """Write ``data`` to ``path`` atomically (verify.files.write_atomic)."""
    write_file_atomic(path, lambda fh: fh.write(data))


def _csv(header: Sequence[str], rows: Sequence[Sequence[Any]]) -> bytes:
    buf = io.StringIO()
    w = csv.writer(buf, lineterminator="\n")
    w.writerow(header)
    w.writerows(["" if v is None else v for v in row] for row in rows)
    return buf.getvalue().encode()


def fsync42_rows(res: Results) -> list[list[Any]]:
    """Rows of fsync42.csv: round, collinear width and height, non-collinear area and span."""
    col, non = res.collinear, res.noncollinear
    rows = []
    for t in range(max(len(col.widths), len(non.widths))):
        rows.append(
            [
                t,
                f"{col.widths[t]:.10g}" if t < len(col.widths) else None,
                f"{col.heights[t]:.10g}" if t < len(col.heights) else None,
                f"{res.areas[t]:.10g}" if t < len(res.areas) else None,
                f"{res.spans[t]:.10g}" if t < len(res.spans) else None,
            ]
        )
    return rows


FSYNC42_HEADER = ("round", "collinear_width", "collinear_height", "noncollinear_hull_area", "noncollinear_span")


SWEEP_HEADER = (
    "variant",
    "n",
    "seed",
    "steps_horizontal",
    "steps_vertical",
    "steps_run",
    "width0",
    "height0",
    "activations_horizontal",
    "activations_vertical",
)


AVERAGES_HEADER = (
    "variant",
    "n",
    "horizontal_5",
    "converged_h5",
    "horizontal_17",
    "converged_h17",
    "vertical_5",
    "converged_v5",
    "vertical_17",
    "converged_v17",
)


SPOT_HEADER = (
    "variant",
    "n",
    "seed",
    "steps",
    "exact_horizontal",
    "float_horizontal",
    "exact_vertical",
    "float_vertical",
    "decisions",
    "differing_decisions",
    "first_differing_step",
    "steps_with_other_coincidences",
    "max_drift",
    "first_choice_difference",
)


def average_rows(res: Results) -> list[list[Any]]:
    ex = res.experiment
    rows: list[list[Any]] = []
    for v in ex.variants:
        for n in ex.ns:
            row: list[Any] = [v, n]
            for which in ("horizontal", "vertical"):
                for seeds in (ex.few_seeds, ex.seeds):
                    mean, got = res.average(v, n, which, seeds)
                    row += [None if mean is None else f"{mean:.1f}", got]
            rows.append(row)
    return rows


def write_outputs(res: Results, out: Path) -> list[Path]:
    """Write figures, CSV files and summary.md into ``out``; return the paths written."""
    from verify.experiments import figures, summary  # matplotlib only when writing

    out.mkdir(parents=True, exist_ok=True)
    written: list[Path] = []

    def put(name: str, data: bytes) -> None:
        path = out / name
        write_atomic(path, data)
        written.append(path)

    put("fsync42.csv", _csv(FSYNC42_HEADER, fsync42_rows(res)))
    put(
        "sweep.csv",
        _csv(
            SWEEP_HEADER,
            [
                [
                    r.variant,
                    r.n,
                    r.seed,
                    r.horizontal,
                    r.vertical,
                    r.steps,
                    f"{r.width0:.4f}",
                    f"{r.height0:.4f}",
                    r.activations_horizontal,
                    r.activations_vertical,
                ]
                for r in res.sweep
            ],
        ),
    )
    put("averages.csv", _csv(AVERAGES_HEADER, average_rows(res)))
    put(
        "spot_checks.csv",
        _csv(
            SPOT_HEADER,
            [
                [
                    s.variant,
                    s.n,
                    s.seed,
                    s.steps,
                    s.exact_horizontal,
                    s.float_horizontal,
                    s.exact_vertical,
                    s.float_vertical,
                    s.divergence.decisions,
                    s.divergence.differing,
                    s.divergence.first_step,
                    s.divergence.coincidences,
                    f"{s.divergence.max_drift:.3g}",
                    s.first_choice_difference,
                ]
                for s in res.spots
            ],
        ),
    )
    for name, data in figures.all_figures(res).items():
        put(name, data)
    put("summary.md", summary.summary(res).encode())
    return written
