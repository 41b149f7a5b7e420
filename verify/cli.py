"""The ``verify`` command line. Each subcommand is ``(args, stdout, stderr) -> exit code``."""

from __future__ import annotations

import argparse
import contextlib
import json
import sys
from collections.abc import Sequence
from pathlib import Path
from typing import Any, TextIO

from algorithms.field import exact, format_number
from verify.check import (
    DEFAULT_BUDGET,
    EXPLORE_DEPTH,
    METHODS,
    CheckResult,
    Verdict,
    applicable,
    check_claim,
    search_claim,
)
from verify.claims import CLAIMS, GENERIC_CLAIMS, Claim, resolve
from verify.custom import load_user_algorithm
from verify.errors import ModelError, ToolkitError, UsageError
from verify.model import Model
from verify.replay import ReplayResult, replay_file
from verify.report import load_results, write_report
from verify.split_cli import EXIT_INTERRUPTED, Interrupted, add_split_arguments, split_results
from verify.variants import check_under, readings

__all__ = ["main"]

EXIT_OK = 0
EXIT_FOUND = 1
EXIT_ERROR = 2
EXIT_INTERNAL = 3

EXIT_CODES = """\
exit codes:
  0  success: every file is valid and meets its expectation; every check ran to a verdict
  1  a valid file whose stated expectation ("expect") is not met; with --strict, a refuted claim
  2  usage or input error: bad arguments, or an invalid or unreadable file
  3  internal error of the tool (a bug; please report it)
  130  interrupted (SIGINT or SIGTERM): findings so far are saved; verify search leaves a
       checkpoint that --resume continues
"""

#: The repository: ``verify all`` reads counterexamples/ and writes paper_checks.md here.
REPO_ROOT = Path(__file__).resolve().parent.parent
DEFAULT_COUNTEREXAMPLES = REPO_ROOT / "counterexamples"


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
    if args.algorithm:
        load_user_algorithm(args.algorithm)
    results = [replay_file(f) for f in args.files]
    for r in results:
        if args.json:
            print(json.dumps(r.to_json()), file=stdout)
        else:
            print(_describe(r), file=stdout if r.valid else stderr)
    return _exit_code(results)


def _replay_summary(folder: Path, stdout: TextIO) -> list[ReplayResult]:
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
    return results


def _claims(names: Sequence[str]) -> list[Claim]:
    out: list[Claim] = []
    for name in names:
        try:
            out.extend(c for c in resolve(name) if c not in out)
        except KeyError:
            raise UsageError(
                f"unknown claim {name!r}; `verify list` shows the claims (ids, or e.g. lemma-5, lemma-2.1)"
            ) from None
    return out


def _result_line(r: CheckResult) -> str:
    variant = r.variant or "-"
    model = "" if r.model == "stated" else f"[{r.model}] "
    return f"{r.claim:<24} {variant:<11} {r.verdict.value:<12} {model}{r.method}: {r.evidence}"


def _user_model(args: argparse.Namespace) -> Model:
    try:
        return Model(args.scheduler, args.n, tuple(args.k), False, exact(1) / 10, args.agreement)
    except ModelError as e:
        raise UsageError(str(e)) from None


def _run_checks(claims: Sequence[Claim], args: argparse.Namespace, stdout: TextIO) -> list[CheckResult]:
    results: list[CheckResult] = []
    algorithm = getattr(args, "algorithm", None)
    if algorithm:
        if any(c.algorithm != "*" for c in claims):
            names = ", ".join(c.id for c in GENERIC_CLAIMS)
            raise UsageError(f"with --algorithm only the generic claims apply: {names}")
        load_user_algorithm(algorithm)
        model: Model | None = _user_model(args)
        folder = Path(args.dir) if args.dir else Path("findings")
    else:
        model = None
        folder = Path(args.dir) if args.dir else DEFAULT_COUNTEREXAMPLES
    every_reading = getattr(args, "every_reading", False)
    wanted = getattr(args, "model", None)
    for c in claims:
        found = check_claim(c, args.budget, args.seed, folder, algorithm=algorithm, model=model)
        if wanted or every_reading:
            chosen = [n for n in readings(c) if n != "stated"] if every_reading else [str(wanted)]
            if wanted and wanted not in readings(c):
                raise UsageError(f"{c.id}: no reading {wanted!r}; readings: {', '.join(readings(c))}")
            extra = [check_under(c, r.variant, n, args.budget, args.seed, folder) for r in found for n in chosen]
            found = (found if every_reading else []) + extra
        for r in found:
            results.append(r)
            if args.json:
                print(json.dumps(r.to_json()), file=stdout)
            else:
                print(_result_line(r), file=stdout)
    return results


def _verdict_code(results: Sequence[CheckResult], strict: bool) -> int:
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
    results = _run_checks(_claims(args.claims), args, stdout)
    return _verdict_code(results, args.strict)


def cmd_all(args: argparse.Namespace, stdout: TextIO, stderr: TextIO) -> int:
    folder = Path(args.dir) if args.dir else DEFAULT_COUNTEREXAMPLES
    if not folder.is_dir():
        raise UsageError(f"no such folder: {folder}")
    replays = _replay_summary(folder, stdout)
    print(f"Checking {len(CLAIMS)} claims (budget {args.budget:g} s per search, seed {args.seed})", file=stdout)
    args.every_reading = True
    results = _run_checks(CLAIMS, args, stdout)
    if not args.dir:
        write_report(results, REPO_ROOT)
        print(f"Wrote {REPO_ROOT / 'paper_checks.md'}", file=stdout)
    counts = {v: sum(r.verdict is v for r in results) for v in Verdict}
    print("Verdicts: " + ", ".join(f"{v.value} {n}" for v, n in counts.items()), file=stdout)
    if any(not r.valid for r in replays):
        return EXIT_ERROR
    return _verdict_code(results, args.strict)


def cmd_search(args: argparse.Namespace, stdout: TextIO, stderr: TextIO) -> int:
    claims = _claims(args.claims)
    methods = METHODS if args.method == "all" else (args.method,)
    folder = Path(args.dir) if args.dir else DEFAULT_COUNTEREXAMPLES
    for c in claims:
        if any(applicable(c, m) for m in methods) and args.model not in readings(c):
            raise UsageError(f"{c.id}: no reading {args.model!r}; readings: {', '.join(readings(c))}")
    # Random and exhaustive searches split into tasks, run on local workers or a Dask cluster.
    split = split_results(claims, methods, args, folder, stderr)
    results: list[CheckResult] = []
    for c in claims:
        usable = [m for m in methods if applicable(c, m)]
        if not usable:
            print(
                f"{c.id:<24} {'-':<11} {'-':<12} no {args.method} search applies to this claim ({c.method})",
                file=stdout,
            )
            continue
        for m in usable:
            if m in split:
                found = split[m][c.id]
            else:
                if sys.stderr.isatty() and not args.json:
                    print(f"searching {c.id} ({m}) ...", file=stderr)
                found = search_claim(c, m, args.time_budget, args.seed, folder, args.max_depth, reading=args.model)
            for r in found:
                results.append(r)
                print(json.dumps(r.to_json()) if args.json else _result_line(r), file=stdout)
    counts = {v: sum(r.verdict is v for r in results) for v in Verdict}
    if not args.json:
        print("Searched: " + ", ".join(f"{v.value} {n}" for v, n in counts.items()), file=stdout)
    return _verdict_code(results, args.strict)


def cmd_report(args: argparse.Namespace, stdout: TextIO, stderr: TextIO) -> int:
    try:
        results = load_results(REPO_ROOT)
    except (OSError, ValueError, KeyError) as e:
        raise UsageError(f"no stored results to report ({e}); run `verify all` first") from None
    write_report(results, REPO_ROOT)
    print(f"Wrote {REPO_ROOT / 'paper_checks.md'} from {len(results)} stored results", file=stdout)
    return EXIT_OK


def build_parser() -> argparse.ArgumentParser:
    parser = argparse.ArgumentParser(
        prog="verify",
        description="Exact checks of the claims of 'Gathering Autonomous Mobile Robots Under "
        "the Adversarial Defected View Model', and replay of execution traces.",
        epilog=EXIT_CODES,
        formatter_class=argparse.RawDescriptionHelpFormatter,
    )
    sub = parser.add_subparsers(dest="command", metavar="COMMAND")

    def command(name: str, **kwargs: Any) -> argparse.ArgumentParser:
        return sub.add_parser(name, epilog=EXIT_CODES, formatter_class=argparse.RawDescriptionHelpFormatter, **kwargs)

    p = command(
        "replay",
        help="validate and re-execute trace files exactly",
        description="Validate each trace file and re-execute it exactly: every view, stop and "
        "frame is checked against the model, recorded states are compared, and a loop is "
        "validated up to similarity.",
    )
    p.add_argument("files", nargs="+", metavar="FILE")
    p.add_argument("--json", action="store_true", help="one JSON object per file on stdout")
    p.add_argument(
        "--algorithm", metavar="MODULE:FUNCTION", help="load this robogram of yours, for traces that name it"
    )
    p.set_defaults(func=cmd_replay)
    p = command(
        "list",
        help="list the claims of the paper that are checked",
    )
    p.add_argument("--json", action="store_true", help="one JSON object per claim")
    p.set_defaults(func=cmd_list)

    def checking(p: argparse.ArgumentParser) -> None:
        p.add_argument(
            "--budget",
            type=float,
            default=DEFAULT_BUDGET,
            metavar="SECONDS",
            help=f"time for each bounded search (default {DEFAULT_BUDGET:g})",
        )
        p.add_argument("--seed", type=int, default=0, help="seed of the random searches (default 0)")
        p.add_argument("--json", action="store_true", help="one JSON object per claim and variant")
        p.add_argument("--strict", action="store_true", help="exit 1 when a claim is refuted")
        p.add_argument("--dir", help="folder of counterexample files (default: the repository's)")

    p = command(
        "check",
        help="check claims: verdict, method and evidence for each",
        description="Check each named claim (an id such as lemma-2 or lemma-5/strict, a lemma with "
        "several readings such as lemma-5, or an alias such as lemma-2.1).",
    )
    p.add_argument("claims", nargs="+", metavar="CLAIM")
    checking(p)
    p.add_argument(
        "--model",
        metavar="READING",
        help="check under this reading of the model instead of the paper's (docs/model.md): "
        "own-point, at-most, distance, ssync (Algorithm 1); k-counts-self, at-most (Algorithm 2)",
    )
    user = p.add_argument_group(
        "your own robogram",
        "check the generic claims (generic/gathers, generic/span, generic/hull) for a "
        "function of yours; see docs/your-algorithm.md",
    )
    user.add_argument("--algorithm", metavar="MODULE:FUNCTION", help="import and check this robogram")
    user.add_argument("--scheduler", default="fsync", choices=["fsync", "ssync", "async"])
    user.add_argument("--n", type=int, default=4, help="number of robots (default 4)")
    user.add_argument(
        "--k", type=int, nargs=2, default=[2, 2], metavar=("KMIN", "KMAX"), help="range of K per Look (default 2 2)"
    )
    user.add_argument("--agreement", default="none", choices=["none", "y-axis"])
    p.set_defaults(func=cmd_check)
    p = command(
        "all",
        help="the main job: replay the counterexamples, check every claim, write paper_checks.md",
    )
    checking(p)
    p.set_defaults(func=cmd_all)
    p = command(
        "search",
        help="search for counterexamples to claims with a chosen method",
        description="A fresh search (committed findings are not consulted): random executions, "
        "Hypothesis (choices drawn from data, failures shrunk), exhaustive exploration modulo "
        "similarity (Algorithm 1), or the z3 case split. Findings are "
        "replayed, then saved under counterexamples/ (a finding already saved is not saved again).",
    )
    p.add_argument("claims", nargs="+", metavar="CLAIM")
    p.add_argument("--method", default="all", choices=[*METHODS, "all"])
    p.add_argument(
        "--time-budget", type=float, default=60.0, metavar="S", help="seconds per claim and method (default 60)"
    )
    p.add_argument("--seed", type=int, default=0)
    p.add_argument(
        "--max-depth",
        type=int,
        default=EXPLORE_DEPTH,
        metavar="D",
        help=f"rounds explored by the exhaustive search (default {EXPLORE_DEPTH})",
    )
    p.add_argument("--json", action="store_true")
    p.add_argument("--strict", action="store_true", help="exit 1 when a claim is refuted")
    p.add_argument("--dir", help="folder for findings (default: the repository's counterexamples/)")
    p.add_argument(
        "--model",
        default="stated",
        metavar="READING",
        help="search under this reading of the model (docs/model.md; default: the paper's)",
    )
    add_split_arguments(p)
    p.set_defaults(func=cmd_search)
    p = command(
        "report",
        help="rewrite paper_checks.md from the stored results (paper_checks.json), without checking",
    )
    p.set_defaults(func=cmd_report)
    return parser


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
