"""The ``verify`` command line. Each subcommand is ``(args, stdout, stderr) -> exit code``; only
:func:`console_main` exits.
"""

from __future__ import annotations

import contextlib
import os
import sys
from collections.abc import Sequence
from typing import TextIO

from verify.cli.exit_codes import EXIT_ERROR, EXIT_INTERNAL, EXIT_INTERRUPTED, EXIT_OK, EXIT_PIPE
from verify.cli.parser import build_parser
from verify.errors import Interrupted, ToolkitError, did_you_mean, excerpt


def _command_word(argv: Sequence[str]) -> str | None:
    """The command asked for: the first word that is not an option (the options before it,
    -q, -v, -h and --version, take no value)."""
    return next((a for a in argv if not a.startswith("-")), None)


def _unknown_command(argv: Sequence[str], commands: Sequence[str]) -> str | None:
    """The one-line error for a first word that is not a command, with the nearest ones."""
    first = _command_word(argv)
    if first is None or first in commands:
        return None
    hint = did_you_mean(first, commands, 2)
    return f"verify: error: unknown command {first!r}{hint} (verify --help lists the commands)"


def main(argv: Sequence[str] | None = None, stdout: TextIO | None = None, stderr: TextIO | None = None) -> int:
    """Run the command line; returns the exit code (only the console script exits)."""
    out = stdout or sys.stdout
    err = stderr or sys.stderr
    args_in = list(sys.argv[1:] if argv is None else argv)
    word = _command_word(args_in)
    parser = build_parser([word] if word is not None else [])  # only this command's options and imports
    subcommands = parser.get_default("subcommands")
    try:
        with contextlib.redirect_stdout(out), contextlib.redirect_stderr(err):
            unknown = _unknown_command(args_in, list(subcommands))
            if unknown is not None:
                print(unknown, file=err)
                return EXIT_ERROR
            args, extra = parser.parse_known_args(args_in)
            if extra:  # the usage of the command the bad option was given to
                target = subcommands.get(args.command, parser)
                target.error(f"unrecognized arguments: {' '.join(extra)}")
    except SystemExit as e:  # argparse already printed its help or its one-line message
        return EXIT_OK if e.code == 0 else EXIT_ERROR
    if args.command is None:
        parser.print_help(out)
        return EXIT_ERROR
    try:
        return int(args.func(args, out, err))
    except BrokenPipeError:
        return _closed_pipe(out)
    except Interrupted as e:
        print(f"verify: {e}", file=err)
        return EXIT_INTERRUPTED
    except ToolkitError as e:
        print(f"verify: error: {excerpt(str(e))}", file=err)
        return EXIT_ERROR
    except KeyboardInterrupt:
        print("verify: interrupted", file=err)
        return EXIT_INTERRUPTED
    except Exception as e:  # a bug: still one line, and a distinct exit code
        print(f"verify: internal error: {type(e).__name__}: {excerpt(str(e))}", file=err)
        return EXIT_INTERNAL


def _closed_pipe(out: TextIO) -> int:
    """The reader went away (``verify list | head -1``): stop quietly, as a program killed by
    SIGPIPE would, and keep Python from failing again when it flushes stdout at exit."""
    if out is sys.stdout:
        with contextlib.suppress(OSError, ValueError):
            devnull = os.open(os.devnull, os.O_WRONLY)
            os.dup2(devnull, sys.stdout.fileno())
    return EXIT_PIPE


def console_main() -> None:
    sys.exit(main())
