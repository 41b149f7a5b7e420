"""The ``verify`` command line. Each subcommand is ``(args, stdout, stderr) -> exit code``."""

from __future__ import annotations

import argparse
import contextlib
import json
import sys
from collections.abc import Sequence
from pathlib import Path
from typing import TextIO

from algorithms.field import format_number
from verify.errors import ToolkitError, UsageError
from verify.replay import ReplayResult, replay_file

__all__ = ["main"]

EXIT_OK = 0
EXIT_FOUND = 1
EXIT_ERROR = 2
EXIT_INTERNAL = 3

EXIT_CODES = """\
exit codes:
  0  success: every file is valid and meets its expectation
  1  a valid file whose stated expectation ("expect") is not met
  2  usage or input error: bad arguments, or an invalid or unreadable file
  3  internal error of the tool (a bug; please report it)
"""

#: Where ``verify all`` looks for committed findings by default.
DEFAULT_COUNTEREXAMPLES = Path(__file__).resolve().parent.parent / "counterexamples"


def _describe(r: ReplayResult) -> str:
    if not r.valid:
        return f"{r.file}: INVALID: {r.error}"
    parts = [f"{r.steps} {r.unit}{'s' if r.steps != 1 else ''}"]
    if r.gathered_at is not None:
        parts.append(f"gathered after {r.unit} {r.gathered_at}")
    else:
        parts.append("not gathered")
    if r.loop is not None:
        if r.loop.valid:
            scale2 = r.loop.scale2
            assert scale2 is not None
            s = f"loop to {r.unit} {r.loop.to} valid (similarity with scale^2 {format_number(scale2)})"
            if r.loop.never_gathers:
                s += ": an infinite execution that never gathers"
            parts.append(s)
        else:
            parts.append(f"loop INVALID: {r.loop.reason}")
    if r.expect_met is not None:
        parts.append("expectation met" if r.expect_met else "EXPECTATION NOT MET")
    return f"{r.file}: valid; " + "; ".join(parts)


def _exit_code(results: Sequence[ReplayResult]) -> int:
    if any(not r.valid for r in results):
        return EXIT_ERROR
    if any(r.expect_met is False for r in results):
        return EXIT_FOUND
    return EXIT_OK


def cmd_replay(args: argparse.Namespace, stdout: TextIO, stderr: TextIO) -> int:
    results = [replay_file(f) for f in args.files]
    for r in results:
        if args.json:
            print(json.dumps(r.to_json()), file=stdout)
        else:
            print(_describe(r), file=stdout if r.valid else stderr)
    return _exit_code(results)


def cmd_all(args: argparse.Namespace, stdout: TextIO, stderr: TextIO) -> int:
    folder = Path(args.dir) if args.dir else DEFAULT_COUNTEREXAMPLES
    if not folder.is_dir():
        raise UsageError(f"no such folder: {folder}")
    files = sorted(folder.glob("*.json"))
    results = [replay_file(f) for f in files]
    print(f"Replaying {len(files)} counterexample file(s) in {folder}", file=stdout)
    for r in results:
        print("  " + _describe(r).replace(str(folder) + "/", ""), file=stdout)
    n_valid = sum(r.valid for r in results)
    n_never = sum(bool(r.loop and r.loop.valid and r.loop.never_gathers) for r in results)
    n_unmet = sum(r.expect_met is False for r in results)
    print(
        f"Summary: {n_valid}/{len(results)} valid, {n_never} non-gathering infinite "
        f"execution(s), {n_unmet} expectation(s) not met",
        file=stdout,
    )
    return _exit_code(results)


def build_parser() -> argparse.ArgumentParser:
    parser = argparse.ArgumentParser(
        prog="verify",
        description="Exact checks of the claims of 'Gathering Autonomous Mobile Robots Under "
        "the Adversarial Defected View Model', and replay of execution traces.",
        epilog=EXIT_CODES,
        formatter_class=argparse.RawDescriptionHelpFormatter,
    )
    sub = parser.add_subparsers(dest="command", metavar="COMMAND")
    p = sub.add_parser(
        "replay",
        help="validate and re-execute trace files exactly",
        description="Validate each trace file and re-execute it exactly: every view, stop and "
        "frame is checked against the model, recorded states are compared, and a loop is "
        "validated up to similarity.",
        epilog=EXIT_CODES,
        formatter_class=argparse.RawDescriptionHelpFormatter,
    )
    p.add_argument("files", nargs="+", metavar="FILE")
    p.add_argument("--json", action="store_true", help="one JSON object per file on stdout")
    p.set_defaults(func=cmd_replay)
    p = sub.add_parser(
        "all",
        help="the main job: replay every committed counterexample and summarise",
        epilog=EXIT_CODES,
        formatter_class=argparse.RawDescriptionHelpFormatter,
    )
    p.add_argument("--dir", help="folder of trace files (default: the repository's counterexamples/)")
    p.set_defaults(func=cmd_all)
    return parser


def main(
    argv: Sequence[str] | None = None, stdout: TextIO | None = None, stderr: TextIO | None = None
) -> int:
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
    except ToolkitError as e:
        print(f"verify: error: {e}", file=err)
        return EXIT_ERROR
    except KeyboardInterrupt:
        print("verify: interrupted", file=err)
        return 130
    except Exception as e:  # a bug: still one line, and a distinct exit code
        print(f"verify: internal error: {type(e).__name__}: {e}", file=err)
        return EXIT_INTERNAL


def console_main() -> None:
    sys.exit(main())
