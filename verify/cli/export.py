"""``verify export``: the trajectories of a trace as CSV, for plotting with other tools."""

from __future__ import annotations

import argparse
import csv
import re
from collections.abc import Sequence
from pathlib import Path
from typing import TextIO

from algorithms.algebraic_text import declaration_of
from verify.cli.exit_codes import EXIT_OK
from verify.errors import UsageError
from verify.model.execution import run_steps
from verify.model.trace_reader import read_trace
from verify.model.trajectories import export_csv
from verify.model.user_robograms import load_user_algorithm

#: A generator's name in an exact number of the CSV (``sqrt(n)`` taken out first).
_NAME = re.compile(r"[A-Za-z_]")
_SQRT = re.compile(r"sqrt\(\s*[0-9]+\s*\)")


def cmd_export(args: argparse.Namespace, stdout: TextIO, stderr: TextIO) -> int:
    if args.algorithm:
        load_user_algorithm(args.algorithm)
    out = Path(args.csv)
    folder = out.parent if str(out.parent) else Path(".")
    if not folder.is_dir():
        raise UsageError(f"no such folder: {folder}")
    try:
        rows = export_csv(args.files, out, overwrite=args.force)
    except FileExistsError:
        raise UsageError(f"{out} exists; pass --force to replace it") from None
    except OSError as e:
        raise UsageError(f"cannot write {out}: {e.strerror or e}") from None
    traces = f"{len(args.files)} trace{'s' if len(args.files) != 1 else ''}"
    print(f"Wrote {out} ({rows} rows: one per robot per state of {traces})", file=stdout)
    note = generators_note(args.files, out)
    if note:
        print(note, file=stdout)
    return EXIT_OK


def generators_note(files: Sequence[str | Path], out: Path) -> str | None:
    """What the generators named in the CSV's exact numbers are (each a root of its
    minimal polynomial in an interval, as a trace's ``field`` declares it), or None when
    every number lies in Q(sqrt3). Looked up only when some number names one: the
    positions are then computed again to find their fields."""
    with out.open(newline="") as fh:
        named = any(_NAME.search(_SQRT.sub("", row[k])) for row in csv.DictReader(fh) for k in ("x", "y"))
    if not named:
        return None
    values: list[object] = []
    for f in files:
        for config in run_steps(read_trace(f)).positions:
            for p in config:
                values += (p.x, p.y)
    declared = [f"{name} = the root of {poly} in [{lo}, {hi}]" for name, poly, (lo, hi) in declaration_of(values)]
    return "The exact numbers name generators: " + "; ".join(declared) if declared else None
