"""``verify list``: the claims of the paper that are checked, one line (or JSON object) each."""

from __future__ import annotations

import argparse
import json
from typing import TextIO

from verify.claims.registry import CLAIMS
from verify.cli.exit_codes import EXIT_OK


def cmd_list(args: argparse.Namespace, stdout: TextIO, stderr: TextIO) -> int:
    for c in CLAIMS:
        if args.json:
            print(
                json.dumps(
                    {
                        "claim": c.id,
                        "where": c.where,
                        "quote": c.quote,
                        "reading": c.reading,
                        "algorithm": c.algorithm,
                        "variants": list(c.variants),
                        "model": c.model,
                        "method": c.method,
                    }
                ),
                file=stdout,
            )
        else:
            print(f"{c.id:<24} {c.where:<48} {c.method}", file=stdout)
    return EXIT_OK
