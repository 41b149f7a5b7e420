"""The ``verify`` command line: the parser (parser), one module per subcommand, exit codes,
progress. Only ``main.console_main`` exits. The top wing.
"""
