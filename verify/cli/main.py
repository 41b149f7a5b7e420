"""The ``verify`` command line. Each subcommand is ``(args, stdout, stderr) -> exit code``; only
:func:`console_main` exits.

Every fault is one line on stderr and a documented exit code, wherever it happens: Ctrl-C
at any moment, the imports included, is 130 (SIGTERM too, in verify all and a split
search); a file or the standard output the system refuses to write (a full disk, a size
limit, a read-only folder) and a bad environment variable are 2, naming the path or the
variable; a closed pipe is a quiet 141.
So this module imports only the standard library at load time: the toolkit itself, whose
import reads ``VERIFY_KERNEL``, is imported inside :func:`main`.
"""

from __future__ import annotations

import contextlib
import errno
import os
import sys
from collections.abc import Sequence
from typing import Any, TextIO, cast

from verify.cli.exit_codes import EXIT_ERROR, EXIT_INTERNAL, EXIT_INTERRUPTED, EXIT_OK, EXIT_PIPE

#: Faults of the machine, not of the tool: a full disk or quota, a size limit, a read-only or
#: forbidden place, an input/output error, no memory or file descriptors left.
ENVIRONMENT_ERRNOS = frozenset(
    getattr(errno, name)
    for name in ("ENOSPC", "EDQUOT", "EFBIG", "EROFS", "EACCES", "EPERM", "EIO", "ENOMEM", "EMFILE", "ENFILE")
    if hasattr(errno, name)
)

#: What a fault of the standard output is named by in its one line.
STDOUT = "standard output"


def _command_word(argv: Sequence[str]) -> str | None:
    """The command asked for: the first word that is not an option (the options before it,
    -q, -v, -h and --version, take no value)."""
    return next((a for a in argv if not a.startswith("-")), None)


def _unknown_command(argv: Sequence[str], commands: Sequence[str]) -> str | None:
    """The one-line error for a first word that is not a command, with the nearest ones."""
    from verify.errors import did_you_mean

    first = _command_word(argv)
    if first is None or first in commands:
        return None
    hint = did_you_mean(first, commands, 2)
    return f"verify: error: unknown command {first!r}{hint} (verify --help lists the commands)"


class _NamedOutput:
    """The process's standard output, whose write faults (other than a closed pipe) name it:
    ``cannot write standard output: No space left on device``."""

    def __init__(self, stream: TextIO) -> None:
        self._stream = stream
        #: The first fault, kept: a caller may swallow it (argparse prints --version and
        #: --help ignoring OSError), the command still fails with it.
        self.fault: OSError | None = None

    def _fault(self, e: OSError) -> OSError:
        from verify.errors import FileWriteError

        self.fault = self.fault or FileWriteError(STDOUT, e)
        return self.fault

    def write(self, text: str) -> int:
        try:
            return self._stream.write(text)
        except BrokenPipeError:
            raise
        except OSError as e:
            raise self._fault(e) from None

    def writelines(self, lines: Any) -> None:
        for line in lines:
            self.write(line)

    def flush(self) -> None:
        try:
            self._stream.flush()
        except BrokenPipeError:
            raise
        except OSError as e:
            raise self._fault(e) from None

    def __getattr__(self, name: str) -> Any:
        return getattr(self._stream, name)


def main(argv: Sequence[str] | None = None, stdout: TextIO | None = None, stderr: TextIO | None = None) -> int:
    """Run the command line; returns the exit code (only the console script exits)."""
    real = stdout or sys.stdout
    named = _NamedOutput(real) if real is sys.stdout else None
    out = cast(TextIO, named) if named is not None else real
    err = stderr or sys.stderr
    try:
        code = _run(list(sys.argv[1:] if argv is None else argv), out, err)
        if named is not None:  # what is still buffered fails here, not at exit with a traceback
            named.flush()
            if named.fault is not None:
                raise named.fault
        return code
    except BaseException as e:  # noqa: BLE001 - every fault becomes one line and an exit code
        return _fault(e, real, err)


def _run(args_in: list[str], out: TextIO, err: TextIO) -> int:
    from verify.cli.parser import build_parser  # imports the toolkit: VERIFY_KERNEL is read here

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
    return int(args.func(args, out, err))


def _loaded(module: str, name: str) -> type[BaseException] | None:
    """An error class of the toolkit, when its module was imported (a fault that happened
    before could not be one of its instances)."""
    cls = getattr(sys.modules.get(module), name, None)
    return cls if isinstance(cls, type) and issubclass(cls, BaseException) else None


def _fault(e: BaseException, out: TextIO, err: TextIO) -> int:
    """The one line and the exit code of a fault that ended a command."""
    interrupted = EXIT_INTERRUPTED
    if isinstance(e, SystemExit):  # a library exiting on its own: its code, unchanged
        return e.code if isinstance(e.code, int) else EXIT_ERROR
    if isinstance(e, BrokenPipeError):
        return _closed_pipe(out)
    interrupted_error = _loaded("verify.errors", "Interrupted")
    toolkit_error = _loaded("algorithms.errors", "ToolkitError")
    write_error = _loaded("verify.errors", "FileWriteError")
    try:
        if isinstance(e, KeyboardInterrupt):
            _say(err, "verify: interrupted")
            return interrupted
        if interrupted_error is not None and isinstance(e, interrupted_error):
            _say(err, f"verify: {e}")
            return interrupted
        if toolkit_error is not None and isinstance(e, toolkit_error):
            _say(err, f"verify: error: {_short(str(e))}")
            if write_error is not None and isinstance(e, write_error) and getattr(e, "filename", None) == STDOUT:
                _quiet_stdout(out)
            return EXIT_ERROR
        if isinstance(e, OSError) and e.filename is not None:  # the system refused a file: the user's to fix
            _say(err, f"verify: error: {e.filename}: {e.strerror or e}")
            return EXIT_ERROR
        if isinstance(e, OSError) and e.errno in ENVIRONMENT_ERRNOS:  # no file named, still not a bug
            _say(err, f"verify: error: {e.strerror or e}")
            return EXIT_ERROR
        if not isinstance(e, Exception):
            raise e
        _say(err, f"verify: internal error: {type(e).__name__}: {_short(str(e))}")  # a bug: still one line
        return EXIT_INTERNAL
    except KeyboardInterrupt:  # a second Ctrl-C while the first is reported
        return interrupted


def _short(message: str) -> str:
    try:
        from verify.errors import excerpt
    except BaseException:  # noqa: BLE001 - the toolkit itself may be what failed to import
        return message[:500]
    return excerpt(message)


def _say(err: TextIO, line: str) -> None:
    """Print one line on stderr; a stderr that cannot be written is not a second fault."""
    with contextlib.suppress(OSError, ValueError):
        print(line, file=err)
        err.flush()


def _quiet_stdout(out: TextIO) -> None:
    """Point the process's standard output at /dev/null, so that Python flushing what is
    left at exit does not fail again with a traceback."""
    if out is sys.stdout or out is sys.__stdout__:
        with contextlib.suppress(OSError, ValueError, AttributeError):
            devnull = os.open(os.devnull, os.O_WRONLY)
            os.dup2(devnull, sys.stdout.fileno())


def _closed_pipe(out: TextIO) -> int:
    """The reader went away (``verify list | head -1``): stop quietly, as a program killed by
    SIGPIPE would, and keep Python from failing again when it flushes stdout at exit."""
    _quiet_stdout(out)
    return EXIT_PIPE


def console_main() -> None:
    try:
        code = main()
    except KeyboardInterrupt:  # between two statements of main's own handler
        code = EXIT_INTERRUPTED
    sys.exit(code)
