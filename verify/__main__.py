"""``python -m verify``: the same as the ``verify`` command."""

from verify.cli.main import console_main

console_main()
