"""The one argument parser of the ``verify`` command: every subcommand, its options and its help.

Each subcommand's options are added by a function of its own, which imports what they
and the command need: building the parser for one command loads that command only. The
module is over 400 lines so that every command and option of the tool is read in one place."""

from __future__ import annotations

import argparse
from collections.abc import Callable, Collection
from typing import Any

from algorithms.field import KERNEL, KERNEL_REASON
from verify.cli.exit_codes import EXIT_CODES
from verify.version import __version__


def add_robogram_options(p: argparse.ArgumentParser, runs: bool) -> None:
    """--algorithm, the model of a robogram of yours and the random search's bounds (check and
    search); ``runs``: with --runs (check)."""
    from verify.cli.split_options import positive
    from verify.searches.random_search import EVENTS, ROUNDS, RUNS

    user = p.add_argument_group(
        "your own robogram",
        "the generic claims (generic/gathers, generic/span, generic/hull) for a function of yours, under "
        "this model; see docs/your-algorithm.md",
    )
    user.add_argument("--algorithm", metavar="MODULE:FUNCTION", help="import and check this robogram")
    user.add_argument(
        "--claim",
        action="append",
        default=[],
        metavar="MODULE:FUNCTION",
        help="a claim of yours to check besides those named (repeatable; docs/your-claims.md)",
    )
    user.add_argument("--scheduler", default="fsync", choices=["fsync", "ssync", "async"])
    user.add_argument("--n", type=int, default=4, help="number of robots (default 4)")
    user.add_argument(
        "--k",
        type=int,
        nargs=2,
        metavar=("KMIN", "KMAX"),
        help="range of K per Look, at most N-1 (default 2 2, or 1 1 for two robots)",
    )
    user.add_argument("--agreement", default="none", choices=["none", "y-axis"])
    motion = user.add_mutually_exclusive_group()
    motion.add_argument("--rigid", action="store_true", help="robots always reach their destination")
    motion.add_argument("--delta", default="1/10", metavar="D", help="the non-rigid move length (default 1/10)")
    if runs:  # verify search has its own (its split searches share it)
        user.add_argument(
            "--runs", type=positive, default=RUNS, metavar="R", help=f"random executions (default {RUNS})"
        )
    user.add_argument(
        "--rounds",
        type=positive,
        default=ROUNDS,
        metavar="T",
        help=f"rounds of each random FSYNC or SSYNC execution (default {ROUNDS})",
    )
    user.add_argument(
        "--events",
        type=positive,
        default=EVENTS,
        metavar="E",
        help=f"events of each random ASYNC execution (default {EVENTS})",
    )


#: The options of the model of a robogram of yours, and of its random runs' length.
_MODEL = ("scheduler", "n", "k", "agreement", "rigid", "delta", "rounds", "events")


def record_robogram_defaults(p: argparse.ArgumentParser, *dests: str) -> None:
    """Keep the defaults of the model and bound options (``args.robogram_defaults``): without
    --algorithm, one that was changed is refused (verify.cli.checking.refuse_model_options)."""
    p.set_defaults(robogram_defaults={d: p.get_default(d) for d in dests})


def add_depth_options(p: argparse.ArgumentParser, check: bool) -> None:
    """--max-depth and --stops: how deep the exhaustive search goes, and where moves may stop."""
    from verify.cli.split_options import positive
    from verify.verdicts.bounds import EXPLORE_DEPTH, EXPLORE_STOPS_DEPTH

    p.add_argument(
        "--max-depth",
        type=positive,
        default=EXPLORE_DEPTH,
        metavar="D",
        help=f"rounds explored by the exhaustive search (default {EXPLORE_DEPTH})",
    )
    p.add_argument(
        "--stops",
        metavar="F,F",
        help="exhaustive search: fractions of the way where a non-rigid move may also stop, e.g. 1/2,1/3 "
        + (
            f"(with --algorithm; default 1/2, searched to at most {EXPLORE_STOPS_DEPTH} rounds; none: rigid only)"
            if check
            else "(default: rigid moves only)"
        ),
    )


def seconds(text: str) -> float:
    """A time budget: a number of seconds, positive and finite."""
    try:
        v = float(text)
    except ValueError:
        raise argparse.ArgumentTypeError(f"expected a number of seconds, got {text!r}") from None
    if not 0 < v < float("inf"):
        raise argparse.ArgumentTypeError(f"expected a positive number of seconds, got {text!r}")
    return v


def add_common_options(p: argparse.ArgumentParser, default: Any) -> None:
    """-q and -v, accepted before the command and after it."""
    p.add_argument("-q", "--quiet", action="store_true", default=default, help="no progress display on stderr")
    p.add_argument(
        "-v",
        "--verbose",
        action="store_true",
        default=default,
        help="progress lines on stderr even when it is not a terminal",
    )


def readings_help() -> str:
    """Every reading of the model, per algorithm (docs/model.md)."""
    from verify.claims.readings import MODEL_VARIANTS

    return "; ".join(f"{alg}: {', '.join(names)}" for alg, names in MODEL_VARIANTS.items())


def checking_options(p: argparse.ArgumentParser) -> None:
    """--budget, --allow-clock, --seed, --json, --strict and --dir (check and all)."""
    p.add_argument(
        "--budget",
        type=seconds,
        metavar="SECONDS",
        help="a wall-clock cap on checking each claim: all its variants (and with verify all all its "
        "readings) together, every search, proof, z3 child process, lasso synthesis and contract check in "
        "it (not the replays of the files a verdict cites, which take a second or two). When it runs out "
        "the running step stops, the later ones are not run, and the verdict says 'cut short by the clock' "
        "(exit code 4 unless --allow-clock). Default: no cap; every search runs to its work bound, so any "
        "machine, busy or idle, gives the same verdicts (docs/search.md)",
    )
    p.add_argument(
        "--allow-clock",
        action="store_true",
        help="exit 0 even when a verdict was cut short by the clock (--budget, or a guard against a hung "
        "process); the verdict still says so",
    )
    p.add_argument("--seed", type=int, default=0, help="seed of the random searches (default 0)")
    p.add_argument(
        "--json",
        action="store_true",
        help="only JSON objects on stdout, one a line: one per claim and variant (verify all: first one per "
        "file it replays, last a summary); notes on stderr",
    )
    p.add_argument("--strict", action="store_true", help="exit 1 when a claim is refuted")
    p.add_argument("--dir", help="folder of counterexample files (default: counterexamples/ of the project folder)")


def _replay(p: argparse.ArgumentParser) -> Callable[..., int]:
    """The options of ``verify replay``; returns the function that runs it."""
    from verify.claims.readings import MODEL_VARIANTS
    from verify.cli.replay import cmd_replay

    p.add_argument("files", nargs="+", metavar="FILE")
    p.add_argument("--json", action="store_true", help="one JSON object per file on stdout")
    p.add_argument(
        "--algorithm", metavar="MODULE:FUNCTION", help="load this robogram of yours, for traces that name it"
    )
    p.add_argument(
        "--claim",
        action="append",
        default=[],
        metavar="MODULE:FUNCTION",
        help="also check this claim of yours (repeatable; docs/your-claims.md)",
    )
    p.add_argument(
        "--variant",
        metavar="VARIANT",
        help="replay under this variant of the algorithm's text (gather42: pseudocode; golines: pseudocode, "
        "prose, intended-pseudocode, intended-prose, intended-meet-top), the adversary's choices unchanged",
    )
    p.add_argument(
        "--model",
        metavar="READING",
        help="replay under this reading of the model (docs/model.md; gather42: "
        + ", ".join(MODEL_VARIANTS["gather42"])
        + "; golines: "
        + ", ".join(MODEL_VARIANTS["golines"])
        + "), the adversary's choices unchanged; a round-based trace replays as ASYNC events",
    )
    return cmd_replay


def _list(p: argparse.ArgumentParser) -> Callable[..., int]:
    """The options of ``verify list``; returns the function that runs it."""
    from verify.cli.listing import cmd_list

    p.add_argument("--json", action="store_true", help="one JSON object per claim")
    return cmd_list


def _check(p: argparse.ArgumentParser) -> Callable[..., int]:
    """The options of ``verify check``; returns the function that runs it."""
    from verify.cli.checking import cmd_check

    p.add_argument("claims", nargs="*", metavar="CLAIM")
    p.add_argument(
        "--proof-dir",
        metavar="DIR",
        help="for a claim proved by a case split, write its SMT-LIB 2 queries (one file each, the case it "
        "covers in a comment) and a manifest under DIR/<claim>/",
    )
    p.add_argument(
        "--recheck",
        metavar="DIR",
        help="re-run the proof files under DIR (written by --proof-dir) with z3 and cvc5; exit 1 if any differs",
    )
    checking_options(p)
    p.add_argument(
        "--model",
        metavar="READING",
        help="check under this reading of the model instead of the paper's (docs/model.md): " + readings_help(),
    )
    add_robogram_options(p, runs=True)
    add_depth_options(p, check=True)
    record_robogram_defaults(p, *_MODEL, "runs", "max_depth", "stops")
    return cmd_check


def _all(p: argparse.ArgumentParser) -> Callable[..., int]:
    """The options of ``verify all``; returns the function that runs it."""
    from verify.cli.checking import cmd_all

    checking_options(p)
    p.add_argument("--report", metavar="DIR", help="write paper_checks.md and .json here (default: the project folder)")
    p.add_argument("--resume", action="store_true", help="finish an interrupted run, keeping the claims it finished")
    return cmd_all


def _search(p: argparse.ArgumentParser) -> Callable[..., int]:
    """The options of ``verify search``; returns the function that runs it."""
    from verify.cli.lasso_options import add_lasso_options
    from verify.cli.search import cmd_search
    from verify.cli.split_options import add_split_arguments
    from verify.verdicts.search import METHODS

    p.add_argument("claims", nargs="*", metavar="CLAIM")
    p.add_argument("--method", default="all", choices=[*METHODS, "all"])
    p.add_argument(
        "--budget",
        type=seconds,
        default=60.0,
        metavar="SECONDS",
        help="a wall-clock limit in seconds per claim and method (default 60); a search it stops says so in "
        "its verdict, and one it stops before its first execution gives none (unknown, exit code 4)",
    )
    p.add_argument("--time-budget", type=seconds, dest="budget", help=argparse.SUPPRESS)  # its former name
    p.add_argument("--seed", type=int, default=0)
    add_depth_options(p, check=False)
    p.add_argument("--json", action="store_true")
    p.add_argument("--strict", action="store_true", help="exit 1 when a claim is refuted")
    p.add_argument("--dir", help="folder for findings (default: counterexamples/ of the project folder)")
    p.add_argument(
        "--model",
        default="stated",
        metavar="READING",
        help="search under this reading of the model (default: the paper's, stated; docs/model.md): " + readings_help(),
    )
    p.add_argument(
        "--variant",
        metavar="V",
        help="search only this variant of the algorithm's text (e.g. prose; default: every variant the claim names)",
    )
    add_robogram_options(p, runs=False)
    add_lasso_options(p)
    add_split_arguments(p)
    record_robogram_defaults(p, *_MODEL)
    return cmd_search


def _show(p: argparse.ArgumentParser) -> Callable[..., int]:
    """The options of ``verify show``; returns the function that runs it."""
    from verify.cli.show import cmd_show

    p.add_argument("file", metavar="FILE")
    p.add_argument("--out", required=True, metavar="PATH", help="the picture to write (.png, .svg, .gif or .html)")
    p.add_argument("--step", type=int, metavar="I", help="the state drawn (0 = initial; PNG and SVG) or shown first")
    p.add_argument("--force", action="store_true", help="replace PATH if it exists")
    p.add_argument(
        "--algorithm", metavar="MODULE:FUNCTION", help="load this robogram of yours, for traces that name it"
    )
    return cmd_show


def _export(p: argparse.ArgumentParser) -> Callable[..., int]:
    """The options of ``verify export``; returns the function that runs it."""
    from verify.cli.export import cmd_export

    p.add_argument("files", nargs="+", metavar="FILE")
    p.add_argument("--csv", required=True, metavar="OUT", help="the CSV file to write")
    p.add_argument("--force", action="store_true", help="replace OUT if it exists")
    p.add_argument(
        "--algorithm", metavar="MODULE:FUNCTION", help="load this robogram of yours, for traces that name it"
    )
    return cmd_export


def _report(p: argparse.ArgumentParser) -> Callable[..., int]:
    """The options of ``verify report``; returns the function that runs it."""
    from verify.cli.checking import cmd_report

    p.add_argument("--report", metavar="DIR", help="the folder of paper_checks.json (default: the project folder)")
    return cmd_report


def _simulate(p: argparse.ArgumentParser) -> Callable[..., int]:
    """The options of ``verify simulate``; returns the function that runs it."""
    from verify.cli.simulate import cmd_simulate
    from verify.model.model import VIEW_RULES

    p.add_argument(
        "--algorithm",
        required=True,
        metavar="ID",
        help="gather42, golines, or MODULE:FUNCTION for a robogram of yours (docs/your-algorithm.md)",
    )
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
    p.add_argument(
        "--start",
        default="random",
        metavar="START",
        help='initial placement: random (the default), collinear, or the points themselves, "x,y; x,y; ..." '
        '(exact numbers; sqrt(n) allowed, e.g. "0,0; 1,1" or "0,0; sqrt(2),0")',
    )
    p.add_argument("--side", type=int, default=10, help="initial positions in [0, SIDE]^2 (default 10)")
    p.add_argument("--out", metavar="FILE", help="write the trace (exact) or the float run here")
    p.add_argument("--force", action="store_true", help="replace FILE if it exists")
    return cmd_simulate


def _reproduce(p: argparse.ArgumentParser) -> Callable[..., int]:
    """The options of ``verify reproduce``; returns the function that runs it."""
    from verify.cli.simulate import cmd_reproduce

    p.add_argument(
        "--out",
        metavar="DIR",
        help="output folder (default: reproduction/ of the project folder; with --quick a new temporary folder)",
    )
    p.add_argument(
        "--quick",
        action="store_true",
        help="a small configuration (a few seconds), for tests; never written over reproduction/",
    )
    p.add_argument("--processes", type=int, help="worker processes for the sweep (default 2; quick 1)")
    return cmd_reproduce


def build_parser(commands: Collection[str] | None = None) -> argparse.ArgumentParser:
    """The parser of the ``verify`` command. Every command is listed (``verify --help``), but
    only those of ``commands`` (all when None) get their options, and the function that runs
    them, as ``func``: each imports what it needs, so that ``verify replay`` or ``verify
    --version`` starts without loading the searches and solvers the other commands use."""
    parser = argparse.ArgumentParser(
        prog="verify",
        description="Exact checks of the claims of 'Gathering Autonomous Mobile Robots Under "
        "the Adversarial Defected View Model', and replay of execution traces.",
        epilog=EXIT_CODES,
        formatter_class=argparse.RawDescriptionHelpFormatter,
    )
    kernel = "compiled" if KERNEL == "c" else f"pure Python: {KERNEL_REASON}"  # why it is not the compiled one
    parser.add_argument("--version", action="version", version=f"verify {__version__} (Q(sqrt3) kernel: {kernel})")
    add_common_options(parser, False)
    sub = parser.add_subparsers(dest="command", metavar="COMMAND")
    subcommands: dict[str, argparse.ArgumentParser] = {}

    def command(name: str, options: Callable[[argparse.ArgumentParser], Callable[..., int]], **kwargs: Any) -> None:
        """A command, listed with its help; ``options`` adds its options and returns the
        function that runs it (called only for the commands asked for)."""
        kwargs.setdefault("description", kwargs.get("help", "").capitalize() + ".")
        p = sub.add_parser(name, epilog=EXIT_CODES, formatter_class=argparse.RawDescriptionHelpFormatter, **kwargs)
        add_common_options(p, argparse.SUPPRESS)  # also after the command, without undoing one given before
        subcommands[name] = p
        if commands is None or name in commands:
            p.set_defaults(func=options(p))

    command(
        "replay",
        _replay,
        help="validate and re-execute trace files exactly",
        description="Validate each trace file and re-execute it exactly: every view, stop and "
        "frame is checked against the model, recorded states are compared, and a loop is "
        "validated up to similarity. A folder stands for every .json file in it (with a summary line).",
    )
    command(
        "list",
        _list,
        help="list the claims of the paper that are checked",
    )
    command(
        "check",
        _check,
        help="check claims: verdict, method and evidence for each",
        description="Check each named claim (an id such as lemma-2 or lemma-5/strict, a lemma with "
        "several readings such as lemma-5, or an alias such as lemma-2.1).",
    )
    command(
        "all",
        _all,
        help="the main job: replay the counterexamples, check every claim, write paper_checks.md",
        description="Replay every finding in counterexamples/, check every claim of the paper under every "
        "reading of the model, and write paper_checks.md and paper_checks.json. Each finished claim is kept "
        "as the run goes (.verify-all.partial): after Ctrl-C or SIGTERM, --resume checks the rest.",
    )
    command(
        "search",
        _search,
        help="search for counterexamples to claims with a chosen method",
        description="A fresh search (committed findings are not consulted): random executions, "
        "Hypothesis (choices drawn from data, failures shrunk), exhaustive exploration modulo "
        "similarity (rigid moves, or also stops at --stops fractions), or z3 (the case split of the proofs, or "
        "synthesis of a one-round violation). Findings are "
        "replayed, then saved under counterexamples/ (a finding already saved is not saved again).",
    )
    command(
        "show",
        _show,
        help="draw an execution: PNG, SVG, GIF or a self-contained HTML page with a step slider",
        description="Validate and re-execute a trace file exactly (as replay does), then draw it: "
        "trajectories, positions, whom each robot saw, computed destinations, the repeated part of a "
        "loop, and for Algorithm 2 the horizontal levels, Go-lines, extremal lines and T. The format "
        "comes from the suffix of --out: .png and .svg show one state (--step, default 0), .gif one "
        "frame per state, .html a page with a slider and exact coordinates on hover. docs/pictures.md",
    )
    command(
        "export",
        _export,
        help="write the trajectories of a trace as CSV (exact and float coordinates)",
        description="Validate and re-execute trace files exactly, then write one row per robot per "
        "state (0 = initial, then one per round, or per event of an ASYNC trace): the file, step, robot, the "
        "exact x and y in the trace format's number syntax, and their float values, for plotting elsewhere.",
    )
    command(
        "report",
        _report,
        help="rewrite paper_checks.md from the stored results (paper_checks.json), without checking",
    )
    command(
        "simulate",
        _simulate,
        help="one random execution of the paper's simulator, exact (a replayable trace) or float",
        description="Rounds of the paper's simulator (Section 7): a random nonempty set of robots "
        "(all under FSYNC) looks, each with K drawn from --k, and moves delta towards its destination "
        "(rounded up to 1/1024 of its way), from random grid positions in [0, SIDE]^2. --scheduler async "
        "runs ASYNC events of the random adversary instead (exact only). Exact runs are written as trace "
        "files that `verify replay` re-executes; float runs are screening only and are not traces.",
    )
    command(
        "reproduce",
        _reproduce,
        help="reproduce the paper's simulation section: figures, CSV and summary.md",
        description="Run the experiments of Section 7 of the paper ((4,2) FSYNC exactly; the (N,K) sweep "
        "for N = 5, 7, ..., 49 over 17 seeds in float mode, with exact spot checks) and write PNG figures, "
        "CSV files and summary.md, which sets the numbers beside the paper's statements.",
    )
    parser.set_defaults(subcommands=subcommands)
    return parser
