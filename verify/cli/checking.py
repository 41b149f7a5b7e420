"""``verify list``, ``verify check``, ``verify all`` and ``verify report``: verdicts on the claims."""

from __future__ import annotations

import argparse
import json
from collections.abc import Sequence
from pathlib import Path
from typing import TextIO

from verify.claims.readings import readings, require_reading
from verify.claims.registry import CLAIMS, Claim
from verify.claims.registry import claims_named as claims_for
from verify.claims.verdict import CheckResult, Verdict
from verify.cli.exit_codes import EXIT_ERROR, EXIT_FOUND, EXIT_OK
from verify.cli.replay import replay_summary
from verify.errors import UsageError
from verify.model.model import Model
from verify.model.user_robograms import load_user_algorithm
from verify.project import counterexamples_dir, project_root
from verify.verdicts.check import check_claim
from verify.verdicts.every_reading import check_under, only_generic, user_model
from verify.verdicts.report import load_results, write_report


def claims_named(names: Sequence[str]) -> list[Claim]:
    """The claims named on the command line, each once, in order."""
    out: list[Claim] = []
    for name in names:
        out.extend(c for c in claims_for(name) if c not in out)
    return out


def result_line(r: CheckResult) -> str:
    variant = r.variant or "-"
    model = "" if r.model == "stated" else f"[{r.model}] "
    return f"{r.claim:<24} {variant:<11} {r.verdict.value:<12} {model}{r.method}: {r.evidence}"


def run_checks(claims: Sequence[Claim], args: argparse.Namespace, stdout: TextIO) -> list[CheckResult]:
    results: list[CheckResult] = []
    algorithm = getattr(args, "algorithm", None)
    if algorithm:
        only_generic(claims, "with --algorithm")
        load_user_algorithm(algorithm)
        model: Model | None = user_model(args.scheduler, args.n, tuple(args.k), args.agreement)
        folder = Path(args.dir) if args.dir else Path("findings")
    else:
        model = None
        folder = Path(args.dir) if args.dir else counterexamples_dir()
    every_reading = getattr(args, "every_reading", False)
    wanted = getattr(args, "model", None)
    for c in claims:
        found = check_claim(c, args.budget, args.seed, folder, algorithm=algorithm, model=model)
        if wanted or every_reading:
            chosen = [n for n in readings(c) if n != "stated"] if every_reading else [str(wanted)]
            if wanted:
                require_reading(c, str(wanted))
            extra = [check_under(c, r.variant, n, args.budget, args.seed, folder) for r in found for n in chosen]
            found = (found if every_reading else []) + extra
        for r in found:
            results.append(r)
            if args.json:
                print(json.dumps(r.to_json()), file=stdout)
            else:
                print(result_line(r), file=stdout)
    return results


def verdict_code(results: Sequence[CheckResult], strict: bool) -> int:
    if strict and any(r.verdict is Verdict.REFUTED for r in results):
        return EXIT_FOUND
    return EXIT_OK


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


def cmd_check(args: argparse.Namespace, stdout: TextIO, stderr: TextIO) -> int:
    results = run_checks(claims_named(args.claims), args, stdout)
    return verdict_code(results, args.strict)


def cmd_all(args: argparse.Namespace, stdout: TextIO, stderr: TextIO) -> int:
    folder = Path(args.dir) if args.dir else counterexamples_dir()
    if not folder.is_dir():
        raise UsageError(f"no such folder: {folder}")
    replays = replay_summary(folder, stdout)
    print(f"Checking {len(CLAIMS)} claims (budget {args.budget:g} s per search, seed {args.seed})", file=stdout)
    args.every_reading = True
    results = run_checks(CLAIMS, args, stdout)
    if not args.dir:
        write_report(results, project_root())
        print(f"Wrote {project_root() / 'paper_checks.md'}", file=stdout)
    counts = {v: sum(r.verdict is v for r in results) for v in Verdict}
    print("Verdicts: " + ", ".join(f"{v.value} {n}" for v, n in counts.items()), file=stdout)
    if any(not r.valid for r in replays):
        return EXIT_ERROR
    return verdict_code(results, args.strict)


def cmd_report(args: argparse.Namespace, stdout: TextIO, stderr: TextIO) -> int:
    try:
        results = load_results(project_root())
    except (OSError, ValueError, KeyError) as e:
        raise UsageError(f"no stored results to report ({e}); run `verify all` first") from None
    write_report(results, project_root())
    print(f"Wrote {project_root() / 'paper_checks.md'} from {len(results)} stored results", file=stdout)
    return EXIT_OK

