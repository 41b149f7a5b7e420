"""``verify show``: draw an execution."""

from __future__ import annotations

import argparse
from typing import TextIO

from verify.cli.exit_codes import EXIT_OK
from verify.model.user_robograms import load_user_algorithm


def cmd_show(args: argparse.Namespace, stdout: TextIO, stderr: TextIO) -> int:
    from verify.pictures.scene import load_execution
    from verify.pictures.show import output_format, write_picture

    output_format(args.out)  # an unknown suffix fails before any work
    if args.algorithm:
        load_user_algorithm(args.algorithm)
    execution = load_execution(args.file)
    fmt = write_picture(execution, args.out, args.step)
    states = len(execution.frames)
    print(f"Wrote {args.out} ({fmt.upper()}, {states} state{'s' if states != 1 else ''})", file=stdout)
    return EXIT_OK
