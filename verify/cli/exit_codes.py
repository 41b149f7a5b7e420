"""The exit codes of every subcommand, documented in each ``--help``."""

from __future__ import annotations

EXIT_OK = 0


EXIT_FOUND = 1


EXIT_ERROR = 2


EXIT_INTERNAL = 3
#: The reader of the output went away (a pipe closed early): 128 + SIGPIPE, as the shell reports it.
EXIT_PIPE = 141


EXIT_CODES = """\
exit codes:
  0  success: every file is valid and meets its expectation; every check ran to a verdict
  1  a valid file whose stated expectation ("expect") is not met; with --strict, a refuted claim
  2  usage or input error: bad arguments, or an invalid or unreadable file
  3  internal error of the tool (a bug; please report it)
  130  interrupted (SIGINT or SIGTERM): findings so far are saved; verify search leaves a
       checkpoint that --resume continues
  141  the output was closed early (e.g. piped into head): the program stopped quietly
"""
