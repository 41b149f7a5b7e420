"""The exit codes of every subcommand, documented in each ``--help``."""

from __future__ import annotations

EXIT_OK = 0


EXIT_FOUND = 1


#: Usage or input error, and a fault of the environment: a write the system refuses (a full
#: disk, a size limit, a read-only folder), a bad environment variable; one line on stderr.
EXIT_ERROR = 2


EXIT_INTERNAL = 3


#: A clock cut a check short: a verdict of verify check or verify all that --budget (or a
#: guard against a hung process) cut short, or a verify search the clock stopped before it
#: searched anything.
EXIT_CLOCK = 4


#: Stopped by SIGINT or SIGTERM (128 + SIGINT): what was finished is kept.
EXIT_INTERRUPTED = 130


#: The reader of the output went away (a pipe closed early): 128 + SIGPIPE, as the shell reports it.
EXIT_PIPE = 141


EXIT_CODES = """\
exit codes:
  0  success: every file is valid and meets its expectation; every check ran to a verdict
  1  a valid file whose stated expectation ("expect") is not met; with --strict, a refuted claim
  2  usage or input error: bad arguments, or an invalid or unreadable file; a file of yours
     that --force was not given to replace; a file or the standard output the system refuses
     to write (a full disk, ulimit -f, a read-only folder: the path and the reason); a bad
     environment variable (VERIFY_KERNEL)
  3  internal error of the tool (a bug; please report it)
  4  a clock cut a check short: verify check and verify all, a verdict that --budget (or a
     guard against a hung process) cut short before its work bound (--allow-clock: exit 0
     for it); verify search, a search its --budget stopped before its first execution
  130  interrupted (Ctrl-C at any moment, or SIGTERM during verify all and verify search):
       findings so far are saved; verify search leaves a checkpoint that --resume continues
  141  the output was closed early (e.g. piped into head): the program stopped quietly
"""
