"""The ``verify`` command line. Each subcommand is ``(args, stdout, stderr) -> exit code``."""

from __future__ import annotations

import argparse
import contextlib
import json
import sys
from collections.abc import Sequence
from pathlib import Path
from typing import Any, TextIO

from algorithms.errors import NumberFormatError
from algorithms.field import exact, format_number, parse_number
from algorithms.registry import get_algorithm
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
from verify.errors import ModelError, ToolkitError, TraceFormatError, UsageError
from verify.model import VIEW_RULES, Model
from verify.replay import ReplayResult, replay_file
from verify.report import load_results, write_report
from verify.semantics import is_gathered
from verify.split_cli import EXIT_INTERRUPTED, Interrupted, add_split_arguments, split_results
from verify.trace import Trace, encode_trace, write_json_atomic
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


def _seconds(text: str) -> float:
    """A time budget: a number of seconds, positive and finite."""
    try:
        v = float(text)
    except ValueError:
        raise argparse.ArgumentTypeError(f"expected a number of seconds, got {text!r}") from None
    if not 0 < v < float("inf"):
        raise argparse.ArgumentTypeError(f"expected a positive number of seconds, got {text!r}")
    return v


def _stops(text: str | None) -> tuple[Any, ...]:
    if not text:
        return ()
    out = []
    for part in text.split(","):
        f = parse_number(part.strip())
        if not exact(0) < f < exact(1):  # type: ignore[operator]
            raise UsageError(f"--stops takes fractions strictly between 0 and 1, got {part.strip()!r}")
        out.append(f)
    return tuple(sorted(set(out), reverse=True))


#: Work counters of the search methods, summed in ``verify search``'s statistics line.
WORK = {
    "runs": "random executions",
    "examples": "Hypothesis executions",
    "rounds_applied": "rounds explored",
    "canonical_states": "distinct configurations",
    "queries": "z3 queries",
}


def _work(stats: dict[str, Any], into: dict[str, int]) -> None:
    for k, v in stats.items():
        if isinstance(v, dict):
            _work(v, into)
        elif k in WORK and isinstance(v, int) and not isinstance(v, bool):
            into[k] = into.get(k, 0) + v


def cmd_search(args: argparse.Namespace, stdout: TextIO, stderr: TextIO) -> int:
    from verify.progress import progress

    claims = _claims(args.claims)
    methods = METHODS if args.method == "all" else (args.method,)
    folder = Path(args.dir) if args.dir else DEFAULT_COUNTEREXAMPLES
    args.stops_parsed = stops = _stops(args.stops)
    for c in claims:
        if any(applicable(c, m) for m in methods) and args.model not in readings(c):
            raise UsageError(f"{c.id}: no reading {args.model!r}; readings: {', '.join(readings(c))}")
    plan = [(c, m) for c in claims for m in methods if applicable(c, m)]
    results: list[CheckResult] = []
    # Random and exhaustive searches split into tasks, run on local workers or a Dask cluster.
    split = split_results(claims, methods, args, folder, stderr)
    with progress(stderr, stderr.isatty() and not args.json) as report:
        for c in claims:
            if not any(pc is c for pc, _ in plan):
                print(
                    f"{c.id:<24} {'-':<11} {'-':<12} no {args.method} search applies to this claim ({c.method})",
                    file=stdout,
                )
        for done, (c, m) in enumerate(plan):
            report(f"searching ({len(plan)} claim and method pairs)", done, len(plan))
            if m in split:
                found = split[m][c.id]
            else:
                found = search_claim(
                    c, m, args.time_budget, args.seed, folder, args.max_depth, reading=args.model, stops=stops
                )
            for r in found:
                results.append(r)
                print(json.dumps(r.to_json()) if args.json else _result_line(r), file=stdout)
        report(f"searching ({len(plan)} claim and method pairs)", len(plan), len(plan))
    counts = {v: sum(r.verdict is v for r in results) for v in Verdict}
    if not args.json:
        work: dict[str, int] = {}
        for r in results:
            _work(r.stats, work)
        print("Searched: " + ", ".join(f"{v.value} {n}" for v, n in counts.items()), file=stdout)
        if work:
            spent = ", ".join(f"{n} {WORK[k]}" for k, n in work.items())
            print(f"Work: {spent}", file=stdout)  # no times: the same search prints the same lines
    return _verdict_code(results, args.strict)


def cmd_show(args: argparse.Namespace, stdout: TextIO, stderr: TextIO) -> int:
    from verify.show import load_execution, output_format, write_picture

    output_format(args.out)  # an unknown suffix fails before any work
    if args.algorithm:
        load_user_algorithm(args.algorithm)
    execution = load_execution(args.file)
    fmt = write_picture(execution, args.out, args.step)
    states = len(execution.frames)
    print(f"Wrote {args.out} ({fmt.upper()}, {states} state{'s' if states != 1 else ''})", file=stdout)
    return EXIT_OK


def cmd_report(args: argparse.Namespace, stdout: TextIO, stderr: TextIO) -> int:
    try:
        results = load_results(REPO_ROOT)
    except (OSError, ValueError, KeyError) as e:
        raise UsageError(f"no stored results to report ({e}); run `verify all` first") from None
    write_report(results, REPO_ROOT)
    print(f"Wrote {REPO_ROOT / 'paper_checks.md'} from {len(results)} stored results", file=stdout)
    return EXIT_OK


def _sim_model(args: argparse.Namespace, alg_id: str) -> Model:
    assumes = get_algorithm(alg_id).assumes
    n = args.n if args.n is not None else (4 if alg_id == "gather42" else 9)
    k = tuple(args.k) if args.k else ((2, 2) if alg_id == "gather42" else (1, max(1, n - 2)))
    agreement = args.agreement or str(assumes.get("agreement", "none"))
    try:
        delta = None if args.rigid else parse_number(args.delta)
        return Model(args.scheduler, n, k, bool(args.rigid), delta, agreement, args.view_rule)  # type: ignore[arg-type]
    except (ModelError, NumberFormatError) as e:
        raise UsageError(str(e)) from None


def cmd_simulate(args: argparse.Namespace, stdout: TextIO, stderr: TextIO) -> int:
    from verify.adversary import simulate_async
    from verify.progress import progress
    from verify.reproduce import collinear_start, random_start
    from verify.simulation import float_run_json, simulate_steps

    try:
        alg = get_algorithm(args.algorithm)
    except KeyError as e:
        raise UsageError(str(e.args[0])) from None
    if args.variant is not None and args.variant not in alg.variants:
        raise UsageError(f"{alg.id} has no variant {args.variant!r}; variants: {', '.join(alg.variants)}")
    if args.steps < 0:
        raise UsageError(f"--steps must be at least 0, got {args.steps}")
    model = _sim_model(args, alg.id)
    if args.side < 1:
        raise UsageError(f"--side must be at least 1, got {args.side}")
    if model.n > (100 * args.side + 1) ** 2:  # distinct points of the 1/100 grid of [0, side]^2
        raise UsageError(f"--n {model.n} robots do not fit on distinct points of the grid of [0, {args.side}]^2")
    mode = "float" if args.float else "exact"
    if args.start == "collinear":
        initial = collinear_start(args.seed, args.side) if model.n == 4 else None
        if initial is None:
            raise UsageError("--start collinear places four robots (--n 4)")
    else:
        initial = random_start(model.n, args.seed, args.side)
    if model.scheduler == "async":
        if mode == "float":
            raise UsageError("float mode runs rounds (--scheduler fsync or ssync); ASYNC events run exactly")
        trace: Trace | None = simulate_async(alg, args.variant, model, initial, args.steps, args.seed)
        assert trace is not None and trace.states is not None
        last, count, unit, data = (trace.states or (initial,))[-1], len(trace.events or ()), "events", None
    else:
        with progress(stderr, not args.quiet) as report:
            run = simulate_steps(
                alg,
                args.variant,
                model,
                initial,
                args.steps,
                args.seed,
                mode,
                stop_when=is_gathered,
                record_states=True,
                on_step=lambda t: report("simulate", t, args.steps),
            )
        trace = run.trace
        assert run.states is not None
        last = run.states[-1]
        count, unit = run.steps, "rounds"
        data = None if trace is not None else float_run_json(run)
    xs = [float(p.x) for p in last]
    ys = [float(p.y) for p in last]
    label = "float run (screening only, not exact)" if mode == "float" else "exact run"
    print(
        f"{label}: {alg.id}, n = {model.n}, K in [{model.k[0]}, {model.k[1]}], {model.scheduler}, "
        f"seed {args.seed}, {count} {unit}",
        file=stdout,
    )
    print(
        f"final horizontal width {max(xs) - min(xs):.6g}, vertical span {max(ys) - min(ys):.6g}, "
        f"gathered: {is_gathered(last)}",
        file=stdout,
    )
    if args.out:
        try:
            write_json_atomic(args.out, encode_trace(trace) if trace is not None else data, overwrite=True)
        except (OSError, TraceFormatError) as e:
            raise UsageError(f"cannot write {args.out}: {e}") from None
        if trace is not None:
            print(f"trace written to {args.out} (verify replay {args.out})", file=stdout)
        else:
            print(f"float run written to {args.out} (not a trace: verify replay refuses it)", file=stdout)
    return EXIT_OK


def cmd_reproduce(args: argparse.Namespace, stdout: TextIO, stderr: TextIO) -> int:
    import dataclasses

    from verify.progress import progress
    from verify.reproduce import FULL, QUICK, results, write_outputs

    ex = QUICK if args.quick else FULL
    if args.processes is not None:
        if args.processes < 1:
            raise UsageError(f"--processes must be at least 1, got {args.processes}")
        ex = dataclasses.replace(ex, processes=args.processes)
    out = Path(args.out) if args.out else REPO_ROOT / "reproduction"
    if out.exists() and not out.is_dir():
        raise UsageError(f"{out} exists and is not a folder")
    with progress(stderr, not args.quiet) as report:
        res = results(ex, report)
    try:
        written = write_outputs(res, out)
    except OSError as e:
        raise UsageError(f"cannot write into {out}: {e}") from None
    total = sum(res.seconds.values())
    print(f"Reproduced Section 6 ({ex.name} configuration) in {total:.1f} s; wrote {len(written)} files to {out}:",
          file=stdout)
    for p in written:
        print(f"  {p.name}", file=stdout)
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
            type=_seconds,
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
        "similarity (rigid moves, or also stops at --stops fractions), or z3 (the case split of the proofs, or "
        "synthesis of a one-round violation). Findings are "
        "replayed, then saved under counterexamples/ (a finding already saved is not saved again).",
    )
    p.add_argument("claims", nargs="+", metavar="CLAIM")
    p.add_argument("--method", default="all", choices=[*METHODS, "all"])
    p.add_argument(
        "--time-budget", type=_seconds, default=60.0, metavar="S", help="seconds per claim and method (default 60)"
    )
    p.add_argument("--seed", type=int, default=0)
    p.add_argument(
        "--max-depth",
        type=int,
        default=EXPLORE_DEPTH,
        metavar="D",
        help=f"rounds explored by the exhaustive search (default {EXPLORE_DEPTH})",
    )
    p.add_argument(
        "--stops",
        metavar="F,F",
        help="exhaustive search: fractions of the way where a non-rigid move may also stop, e.g. 1/2,1/3 "
        "(default: rigid moves only)",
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
        "show",
        help="draw an execution: PNG, SVG, GIF or a self-contained HTML page with a step slider",
        description="Validate and re-execute a trace file exactly (as replay does), then draw it: "
        "trajectories, positions, whom each robot saw, computed destinations, the repeated part of a "
        "loop, and for Algorithm 2 the horizontal levels, Go-lines, extremal lines and T. The format "
        "comes from the suffix of --out: .png and .svg show one state (--step, default 0), .gif one "
        "frame per state, .html a page with a slider and exact coordinates on hover. docs/pictures.md",
    )
    p.add_argument("file", metavar="FILE")
    p.add_argument("--out", required=True, metavar="PATH", help="the picture to write (.png, .svg, .gif or .html)")
    p.add_argument("--step", type=int, metavar="I", help="the state drawn (0 = initial; PNG and SVG) or shown first")
    p.add_argument(
        "--algorithm", metavar="MODULE:FUNCTION", help="load this robogram of yours, for traces that name it"
    )
    p.set_defaults(func=cmd_show)
    p = command(
        "report",
        help="rewrite paper_checks.md from the stored results (paper_checks.json), without checking",
    )
    p.set_defaults(func=cmd_report)
    p = command(
        "simulate",
        help="one random execution of the paper's simulator, exact (a replayable trace) or float",
        description="Rounds of the paper's simulator (Section 6): a random nonempty set of robots "
        "(all under FSYNC) looks, each with K drawn from --k, and moves delta towards its destination "
        "(rounded up to 1/1024 of its way), from random grid positions in [0, SIDE]^2. --scheduler async "
        "runs ASYNC events of the random adversary instead (exact only). Exact runs are written as trace "
        "files that `verify replay` re-executes; float runs are screening only and are not traces.",
    )
    p.add_argument("--algorithm", required=True, metavar="ID", help="gather42 or golines")
    p.add_argument("--variant", metavar="V", help="a reading of the algorithm (e.g. prose for golines)")
    p.add_argument("--n", type=int, metavar="N", help="robots (default 4 for gather42, 9 for golines)")
    p.add_argument("--k", type=int, nargs=2, metavar=("A", "B"), help="K range (default 2 2; golines 1 N-2)")
    p.add_argument("--scheduler", default="fsync", choices=["fsync", "ssync", "async"])
    p.add_argument("--seed", type=int, default=0)
    p.add_argument("--steps", type=int, default=200, metavar="T", help="rounds, or events under async (default 200)")
    motion = p.add_mutually_exclusive_group()
    motion.add_argument("--rigid", action="store_true", help="robots always reach their destination")
    motion.add_argument("--delta", default="1/10", metavar="D", help="the non-rigid move length (default 1/10)")
    numbers = p.add_mutually_exclusive_group()
    numbers.add_argument("--exact", action="store_true", help="exact arithmetic (the default)")
    numbers.add_argument("--float", action="store_true", help="float arithmetic: fast, screening only")
    p.add_argument("--view-rule", default="others", choices=list(VIEW_RULES), help="reading of the view rule")
    p.add_argument("--agreement", choices=["none", "y-axis"], help="frame agreement (default: the algorithm's)")
    p.add_argument("--start", default="random", choices=["random", "collinear"], help="initial placement")
    p.add_argument("--side", type=int, default=10, help="initial positions in [0, SIDE]^2 (default 10)")
    p.add_argument("--out", metavar="FILE", help="write the trace (exact) or the float run here")
    p.add_argument("--quiet", action="store_true", help="no progress report on stderr")
    p.set_defaults(func=cmd_simulate)
    p = command(
        "reproduce",
        help="reproduce the paper's simulation section: figures, CSV and summary.md",
        description="Run the experiments of Section 6 of the paper ((4,2) FSYNC exactly; the (N,K) sweep "
        "for N = 5, 7, ..., 49 over 17 seeds in float mode, with exact spot checks) and write PNG figures, "
        "CSV files and summary.md, which sets the numbers beside the paper's statements.",
    )
    p.add_argument("--out", metavar="DIR", help="output folder (default: reproduction/ in the repository)")
    p.add_argument("--quick", action="store_true", help="a small configuration (a few seconds), for tests")
    p.add_argument("--processes", type=int, help="worker processes for the sweep (default 2; quick 1)")
    p.add_argument("--quiet", action="store_true", help="no progress report on stderr")
    p.set_defaults(func=cmd_reproduce)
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
