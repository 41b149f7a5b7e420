"""The options of ``verify search`` for split searches, and the glue to the driver."""

from __future__ import annotations

import argparse
from collections.abc import Sequence
from pathlib import Path
from typing import TextIO

from algorithms.field import format_number
from verify.claims.registry import Claim
from verify.claims.verdict import CheckResult
from verify.cli.exit_codes import EXIT_INTERRUPTED
from verify.errors import UsageError
from verify.scale.parallel import DaskExecutor, Executor, LocalExecutor, default_workers
from verify.scale.split_search import Interrupted, split_search
from verify.scale.tasks import SPLIT_METHODS, Budget, groups_for
from verify.verdicts.search import applicable

__all__ = ["EXIT_INTERRUPTED", "Interrupted", "add_split_arguments", "split_results"]


def positive(text: str) -> int:
    """A count: a positive integer."""
    try:
        v = int(text)
    except ValueError:
        raise argparse.ArgumentTypeError(f"expected a positive integer, got {text!r}") from None
    if v < 1:
        raise argparse.ArgumentTypeError(f"expected a positive integer, got {v}")
    return v


def add_split_arguments(p: argparse.ArgumentParser) -> None:
    g = p.add_argument_group(
        "parallel search (random and exhaustive methods; docs/cluster.md)",
        "the search is split into tasks fixed by the seed and the work below, so the same seed "
        "finds the same set of counterexamples with any number of workers; --budget only "
        "guards, and a search it cuts short depends on the workers' speed",
    )
    g.add_argument(
        "--workers",
        type=positive,
        metavar="N",
        help=f"local worker processes (default: all cores, {default_workers()})",
    )
    g.add_argument("--cluster", metavar="ADDRESS", help="run the tasks on the Dask cluster at tcp://HOST:PORT")
    g.add_argument("--resume", action="store_true", help="continue an interrupted search from its checkpoint")
    g.add_argument(
        "--checkpoint", metavar="FILE", help="checkpoint file (default: .verify-search-HASH.checkpoint in --dir)"
    )
    d = Budget()
    g.add_argument("--runs", type=positive, default=d.runs, help=f"random executions per claim (default {d.runs})")
    g.add_argument("--batch", type=positive, default=d.batch, help=f"random executions per task (default {d.batch})")
    g.add_argument(
        "--starts",
        type=positive,
        default=d.starts,
        help=f"exhaustive search: start configurations (default {d.starts})",
    )
    g.add_argument(
        "--max-rounds",
        type=positive,
        default=d.rounds,
        metavar="R",
        help=f"exhaustive search: rounds applied at most from each start (default {d.rounds})",
    )


def executor_for(args: argparse.Namespace) -> Executor:
    if args.cluster:
        if args.workers is not None:
            raise UsageError("--workers and --cluster exclude each other (the cluster has its own workers)")
        return DaskExecutor(args.cluster)
    return LocalExecutor(args.workers or default_workers())


def split_results(
    claims: Sequence[Claim],
    methods: Sequence[str],
    args: argparse.Namespace,
    folder: Path,
    stderr: TextIO,
    variants: Sequence[str] | None = None,
) -> dict[str, dict[str, list[CheckResult]]]:
    """Run the split searches of ``claims`` (one pool for all); results by method and claim;
    ``variants``: only these variants of the algorithm's text (default: all)."""
    groups = [
        g
        for c in claims
        for m in methods
        if m in SPLIT_METHODS and applicable(c, m)
        for g in groups_for(c, m, args.seed, args.model)
        if variants is None or g.variant in variants
    ]
    if not groups:
        if args.resume:
            raise UsageError("--resume applies to random and exhaustive searches only")
        return {}
    stops = tuple(format_number(f) for f in args.stops_parsed)
    budget = Budget(args.runs, args.batch, args.starts, args.max_rounds, args.max_depth, stops)
    if budget.depth < 1:
        raise UsageError(f"--max-depth must be at least 1, got {budget.depth}")
    pairs = len({(g.claim, g.method) for g in groups})
    results, _ = split_search(
        groups,
        budget,
        folder,
        executor_for(args),
        resume=args.resume,
        checkpoint=Path(args.checkpoint) if args.checkpoint else None,
        time_budget=args.budget * pairs,
        stderr=stderr,
    )
    out: dict[str, dict[str, list[CheckResult]]] = {}
    for g, r in zip(groups, results, strict=True):
        out.setdefault(g.method, {}).setdefault(g.claim, []).append(r)
    return out
