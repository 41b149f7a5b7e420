"""The options of ``verify search --method lasso`` and the lasso search they ask for."""

from __future__ import annotations

import argparse

from verify.cli.split_options import positive
from verify.proofs.lasso_results import FRAMES, STOPS
from verify.verdicts.lasso import CHECK_PLAN, LassoPlan
from verify.verdicts.plans import search_plan

__all__ = ["add_lasso_options", "lasso_plan"]


def count(text: str) -> int:
    """A resource limit or bound: a non-negative integer."""
    try:
        v = int(text.replace("_", "").replace(",", ""))
    except ValueError:
        raise argparse.ArgumentTypeError(f"expected a whole number, got {text!r}") from None
    if v < 0:
        raise argparse.ArgumentTypeError(f"expected a number >= 0, got {v}")
    return v


def add_lasso_options(p: argparse.ArgumentParser) -> None:
    """The lasso synthesis's options (verify search --method lasso; docs/lasso-synthesis.md)."""
    g = p.add_argument_group(
        "lasso synthesis (--method lasso, eventual claims; docs/lasso-synthesis.md)",
        "a configuration and k rounds after which it is a similar copy of itself, the discrete choices "
        "enumerated and the numbers solved for by z3 (cvc5 on z3's unknowns), found lassos replayed exactly, "
        "saved and replayed again in a fresh process",
    )
    d = CHECK_PLAN
    g.add_argument(
        "--lasso-rounds",
        type=positive,
        default=d.rounds,
        metavar="K",
        help=f"lassos of at most K rounds, shortest first (default {d.rounds})",
    )
    g.add_argument(
        "--lasso-frames",
        choices=list(FRAMES),
        default=d.frames,
        help="common: every robot in the frame the lasso fixes; mirrored: each robot's frame also mirrored, per round",
    )
    g.add_argument(
        "--lasso-stops",
        choices=list(STOPS),
        default=d.stops,
        help="rigid: every move reaches its destination; short: a move may stop short (non-rigid models)",
    )
    g.add_argument(
        "--z3-rlimit",
        type=count,
        default=d.budget.z3_rlimit,
        metavar="UNITS",
        help=f"z3's resource limit per query (default {d.budget.z3_rlimit:,}; z3's own count, the same anywhere)",
    )
    g.add_argument(
        "--cvc5-rlimit",
        type=count,
        default=300_000,
        metavar="UNITS",
        help="cvc5's resource limit per query z3 leaves unknown (default 300,000; 0: z3 only, as verify check "
        "runs it, since cvc5 may run past its limit and is then stopped by a 2 s guard)",
    )
    g.add_argument(
        "--lasso-queries",
        type=positive,
        default=100_000,
        metavar="Q",
        help="solver queries at most (default 100,000)",
    )
    g.add_argument(
        "--lasso-work",
        type=positive,
        metavar="UNITS",
        help=f"z3 resource units at most, in all (default: no bound; verify check: {d.budget.max_work:,})",
    )


def lasso_plan(args: argparse.Namespace) -> LassoPlan:
    """The lasso synthesis the options ask for; ``--budget`` seconds at most."""
    return search_plan(
        args.budget,
        rounds=args.lasso_rounds,
        frames=args.lasso_frames,
        stops=args.lasso_stops,
        z3_rlimit=args.z3_rlimit,
        cvc5_rlimit=args.cvc5_rlimit,
        max_queries=args.lasso_queries,
        max_work=args.lasso_work,
    )
