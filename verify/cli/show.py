"""``verify show``: draw an execution."""

from __future__ import annotations

import argparse
from pathlib import Path
from typing import TextIO

from verify.cli.exit_codes import EXIT_OK
from verify.errors import UsageError
from verify.model.user_robograms import load_user_algorithm


def cmd_show(args: argparse.Namespace, stdout: TextIO, stderr: TextIO) -> int:
    from verify.pictures.scene import load_execution
    from verify.pictures.show import output_format, write_picture

    output_format(args.out)  # an unknown suffix fails before any work
    if not args.force and Path(args.out).exists():  # before any work; the write checks again
        raise UsageError(f"{args.out} exists; pass --force to replace it")
    if args.algorithm:
        load_user_algorithm(args.algorithm)
    execution = load_execution(args.file)
    try:
        fmt = write_picture(execution, args.out, args.step, overwrite=args.force)
    except FileExistsError:
        raise UsageError(f"{args.out} exists; pass --force to replace it") from None
    states = len(execution.frames)
    print(f"Wrote {args.out} ({fmt.upper()}, {states} state{'s' if states != 1 else ''})", file=stdout)
    return EXIT_OK
