"""Trajectories out: the position of every robot after every step, as rows to plot elsewhere.

One row per robot per state: the trace file it comes from, the state's index (0 = initial; then one per round, or per
event of an ASYNC trace), the robot, its exact coordinates in the canonical text of
:func:`algorithms.field.format_number` (which :func:`algorithms.field.parse_number` reads
back), and their float values for plotting tools. The trace is re-executed exactly to get
the states, so a file whose choices are illegal is refused, not exported.
"""

from __future__ import annotations

import csv
import io
import os
from collections.abc import Sequence

from algorithms.field import format_number
from verify.errors import TraceFormatError
from verify.files import write_atomic
from verify.model.execution import first_mismatch, run_steps
from verify.model.trace import Trace
from verify.model.trace_reader import read_trace

__all__ = ["HEADER", "export_csv", "trajectory_rows"]

HEADER = ("file", "step", "robot", "x", "y", "x_float", "y_float")

Row = tuple[int, int, str, str, float, float]


def trajectory_rows(trace: Trace) -> list[Row]:
    """Every robot's position after every step (ASYNC: every event), initial state first.

    The trace is validated as replay validates it (recorded states included): an invalid
    one raises TraceFormatError."""
    run = run_steps(trace)
    if trace.states is not None:
        mismatch = first_mismatch(trace.states, run.positions[1:])
        if mismatch is not None:
            raise TraceFormatError(mismatch)
    rows = []
    for step, config in enumerate(run.positions):
        for robot, p in enumerate(config):
            rows.append((step, robot, format_number(p.x), format_number(p.y), float(p.x), float(p.y)))
    return rows


def export_csv(
    sources: Trace | str | os.PathLike[str] | Sequence[Trace | str | os.PathLike[str]],
    out: str | os.PathLike[str],
    overwrite: bool = False,
) -> int:
    """Write the trajectories of one or several traces (or trace files) to ``out`` as CSV,
    atomically; returns the number of rows. An existing file is kept (FileExistsError)
    unless ``overwrite``. A trace given as a value is named ``<trace>`` in the file column.

    >>> import csv, tempfile, pathlib
    >>> from algorithms.field import parse_number
    >>> with tempfile.TemporaryDirectory() as folder:
    ...     out = pathlib.Path(folder) / "fig10.csv"
    ...     export_csv("counterexamples/theorem-1-8e985c382cef.json", out)
    ...     rows = list(csv.DictReader(out.open()))
    8
    >>> rows[2]["step"], rows[2]["robot"], rows[2]["x"], rows[2]["y"]
    ('0', '2', '-1', '-sqrt(3)')
    >>> parse_number(rows[2]["y"]) ** 2
    QSqrt3('3')
    """
    many = sources if isinstance(sources, Sequence) and not isinstance(sources, str) else [sources]
    buf = io.StringIO()
    writer = csv.writer(buf, lineterminator="\n")
    writer.writerow(HEADER)
    count = 0
    for source in many:
        trace = source if isinstance(source, Trace) else read_trace(source)
        name = "<trace>" if isinstance(source, Trace) else os.fspath(source)
        rows = trajectory_rows(trace)
        writer.writerows((name, *row) for row in rows)
        count += len(rows)
    data = buf.getvalue().encode("utf-8")
    write_atomic(out, lambda fh: fh.write(data), overwrite)
    return count
