"""``verify export``: the trajectories of a trace as CSV, for plotting with other tools."""

from __future__ import annotations

import argparse
from pathlib import Path
from typing import TextIO

from verify.cli.exit_codes import EXIT_OK
from verify.errors import UsageError
from verify.model.trajectories import export_csv
from verify.model.user_robograms import load_user_algorithm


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
    return EXIT_OK
