"""``verify search``: a fresh search by one method or all, on this machine or split over workers."""

from __future__ import annotations

import argparse
import json
from collections.abc import Sequence
from pathlib import Path
from typing import Any, TextIO

from verify.claims.readings import require_reading
from verify.claims.registry import Claim
from verify.claims.verdict import CheckResult, Verdict
from verify.cli.checking import named_and_yours, refuse_model_options, result_line, verdict_code
from verify.cli.exit_codes import EXIT_CLOCK
from verify.cli.lasso_options import lasso_plan
from verify.cli.split_options import split_results
from verify.errors import UsageError
from verify.model.user_robograms import load_user_algorithm, require_contract
from verify.project import counterexamples_dir
from verify.verdicts.clock import mark
from verify.verdicts.every_reading import only_generic, user_model
from verify.verdicts.plans import stop_fractions
from verify.verdicts.search import METHODS, applicable, applicable_to_yours, search_claim, search_yours

#: Work counters of the search methods, summed in ``verify search``'s statistics line.
WORK = {
    "runs": "random executions",
    "examples": "Hypothesis executions",
    "rounds_applied": "rounds explored",
    "canonical_states": "distinct configurations",
    "queries": "z3 queries",
}


#: Work counters of the lasso synthesis (its facts, ``stats["lasso"]``).
LASSO_WORK = {"queries": "lasso queries", "z3_work": "z3 resource units"}


def _work(stats: dict[str, Any], into: dict[str, int]) -> None:
    for k, v in stats.items():
        if k == "lasso" and isinstance(v, dict):
            for name, label in LASSO_WORK.items():
                into[label] = into.get(label, 0) + int(v.get(name, 0))
        elif isinstance(v, dict):
            _work(v, into)
        elif k in WORK and isinstance(v, int) and not isinstance(v, bool):
            into[WORK[k]] = into.get(WORK[k], 0) + v


def only_variant(claims: Sequence[Claim], variant: str | None) -> list[str] | None:
    """``--variant``: the variants searched (None: all), refused for a claim without it."""
    if variant is None:
        return None
    for c in claims:
        if variant not in (c.variants or ()):
            names = ", ".join(c.variants) or "none"
            raise UsageError(f"--variant {variant}: {c.id} is checked under the variants {names}")
    return [variant]


def _search_yours(
    claims: list[Claim], methods: Sequence[str], args: argparse.Namespace, stdout: TextIO, stderr: TextIO
) -> int:
    """The searches of a robogram of yours (the generic claims), on this machine."""
    only_generic(claims, "with --algorithm")
    load_user_algorithm(args.algorithm)
    algorithm = args.algorithm
    model = user_model(
        args.scheduler, args.n, tuple(args.k) if args.k else None, args.agreement, args.rigid, args.delta
    )
    require_contract(algorithm, model)  # order and state: refused before any search
    folder = Path(args.dir) if args.dir else Path("findings")
    results = []
    for c in claims:
        usable = [m for m in methods if applicable_to_yours(c, m)]
        if not usable:  # a note, on stderr with --json (stdout holds only JSON objects)
            print(
                f"{c.id:<24} {'-':<11} {'-':<12} no {args.method} search applies to this claim",
                file=stderr if args.json else stdout,
            )
        for m in usable:
            runs = (args.runs, args.rounds, args.events)
            r = search_yours(
                c,
                m,
                algorithm,
                model,
                args.budget,
                args.seed,
                folder,
                args.max_depth,
                args.stops_parsed,
                runs,
                lasso_plan(args),
            )
            results.append(r)
            print(json.dumps(r.to_json()) if args.json else result_line(r), file=stdout)
    return search_code(results, args.strict)


def search_code(results: Sequence[CheckResult], strict: bool) -> int:
    """The exit code of ``verify search``: EXIT_CLOCK when its clock stopped a search before
    it searched anything (no verdict), else as verify check's."""
    if any(r.verdict is Verdict.UNKNOWN and r.cut_short_by is not None for r in results):
        return EXIT_CLOCK
    return verdict_code(results, strict)


def cmd_search(args: argparse.Namespace, stdout: TextIO, stderr: TextIO) -> int:
    from verify.cli.progress import progress, wanted

    refuse_model_options(args)
    claims = named_and_yours(args)
    if not claims:
        raise UsageError("name at least one claim (`verify list` shows them), or --claim MODULE:FUNCTION")
    methods = METHODS if args.method == "all" else (args.method,)
    args.stops_parsed = stops = stop_fractions(args.stops.split(",")) if args.stops else ()
    lasso = lasso_plan(args)
    if args.algorithm:
        if args.variant:
            raise UsageError("--variant names a variant of the paper's algorithms; a robogram of yours has one")
        return _search_yours(claims, methods, args, stdout, stderr)
    variants = only_variant(claims, args.variant)
    folder = Path(args.dir) if args.dir else counterexamples_dir()
    for c in claims:
        if any(applicable(c, m) for m in methods):
            require_reading(c, args.model)
    plan = [(c, m) for c in claims for m in methods if applicable(c, m)]
    results: list[CheckResult] = []
    # Random and exhaustive searches split into tasks, run on local workers or a Dask cluster.
    split = split_results(claims, methods, args, folder, stderr, variants)
    with progress(stderr, wanted(args, stderr) and not args.json) as report:
        for c in claims:
            if not any(pc is c for pc, _ in plan):
                report.say(  # a note, on stderr with --json (stdout holds only JSON objects)
                    f"{c.id:<24} {'-':<11} {'-':<12} no {args.method} search applies to this claim ({c.method})",
                    stderr if args.json else stdout,
                )
        for done, (c, m) in enumerate(plan):
            report(f"searching ({len(plan)} claim and method pairs)", done, len(plan))
            if m in split:  # what the clock stopped says so, as the others do (search_claim)
                found = [mark(r, f"--budget {args.budget:g} s") for r in split[m][c.id]]
            else:
                found = search_claim(
                    c,
                    m,
                    args.budget,
                    args.seed,
                    folder,
                    args.max_depth,
                    reading=args.model,
                    stops=stops,
                    plan=lasso,
                    variants=variants,
                )
            for r in found:
                results.append(r)
                report.say(json.dumps(r.to_json()) if args.json else result_line(r), stdout)
        report(f"searching ({len(plan)} claim and method pairs)", len(plan), len(plan))
    counts = {v: sum(r.verdict is v for r in results) for v in Verdict}
    if not args.json:
        work: dict[str, int] = {}
        for r in results:
            _work(r.stats, work)
        print("Searched: " + ", ".join(f"{v.value} {n}" for v, n in counts.items()), file=stdout)
        if work:
            spent = ", ".join(f"{n} {label}" for label, n in work.items())
            print(f"Work: {spent}", file=stdout)  # no times: the same search prints the same lines
    code = search_code(results, args.strict)
    if code == EXIT_CLOCK:
        print("verify: the clock (--budget) stopped a search before its first execution: no verdict", file=stderr)
    return code
