"""The ``verify`` command line. Each subcommand is ``(args, stdout, stderr) -> exit code``; only
:func:`console_main` exits.
"""

from __future__ import annotations

import contextlib
import sys
from collections.abc import Sequence
from typing import TextIO

from verify.cli.exit_codes import EXIT_ERROR, EXIT_INTERNAL, EXIT_OK
from verify.cli.parser import build_parser
from verify.cli.split_options import EXIT_INTERRUPTED, Interrupted
from verify.errors import ToolkitError


def main(argv: Sequence[str] | None = None, stdout: TextIO | None = None, stderr: TextIO | None = None) -> int:
    """Run the command line; returns the exit code (only the console script exits)."""
    out = stdout or sys.stdout
    err = stderr or sys.stderr
    parser = build_parser()
    try:
        with contextlib.redirect_stdout(out), contextlib.redirect_stderr(err):
            args = parser.parse_args(argv)
    except SystemExit as e:  # argparse already printed its help or its one-line message
        return EXIT_OK if e.code == 0 else EXIT_ERROR
    if args.command is None:
        parser.print_help(out)
        return EXIT_ERROR
    try:
        return int(args.func(args, out, err))
    except Interrupted as e:
        print(f"verify: {e}", file=err)
        return EXIT_INTERRUPTED
    except ToolkitError as e:
        print(f"verify: error: {e}", file=err)
        return EXIT_ERROR
    except KeyboardInterrupt:
        print("verify: interrupted", file=err)
        return EXIT_INTERRUPTED
    except Exception as e:  # a bug: still one line, and a distinct exit code
        print(f"verify: internal error: {type(e).__name__}: {e}", file=err)
        return EXIT_INTERNAL


def console_main() -> None:
    sys.exit(main())

