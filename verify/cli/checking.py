"""``verify list``, ``verify check``, ``verify all`` and ``verify report``: verdicts on the claims."""

from __future__ import annotations

import argparse
import json
import sys
from collections.abc import Sequence
from pathlib import Path
from typing import TextIO

from verify.claims.readings import readings, require_reading
from verify.claims.registry import CLAIMS, Claim
from verify.claims.registry import claims_named as claims_for
from verify.claims.user_claims import load_user_claim, user_claims
from verify.claims.verdict import CheckResult, Verdict
from verify.cli.exit_codes import EXIT_CLOCK, EXIT_ERROR, EXIT_FOUND, EXIT_OK
from verify.cli.progress import colour_on, progress, wanted
from verify.cli.proofs import recheck_proofs, write_proofs
from verify.cli.replay import replay_summary, summary_counts
from verify.cli.resumable import REPORT_HINT, Partial, Stop, locked, stoppable, writable
from verify.errors import Interrupted, UsageError
from verify.installation import name_clashes
from verify.model.model import Model
from verify.model.user_robograms import load_user_algorithm
from verify.project import counterexamples_dir, project_root, seed_counterexamples
from verify.verdicts.bounds import DEFAULT_BOUNDS, EXPLORE_STOPS, Bounds
from verify.verdicts.check import check_claim, cite_strongest
from verify.verdicts.clock import Clock
from verify.verdicts.every_reading import check_under, only_generic, user_model
from verify.verdicts.evidence import no_contradiction
from verify.verdicts.plans import stop_fractions
from verify.verdicts.report import load_results, write_report


def claims_named(names: Sequence[str]) -> list[Claim]:
    """The claims named on the command line, each once, in order."""
    out: list[Claim] = []
    for name in names:
        out.extend(c for c in claims_for(name) if c not in out)
    return out


#: ANSI colours of the verdicts on a terminal.
COLOURS = {
    Verdict.PROVED: "32",
    Verdict.PROVED_FOR_N: "36",
    Verdict.REFUTED: "31",
    Verdict.NOT_REFUTED: "33",
    Verdict.UNKNOWN: "35",
}


def result_line(r: CheckResult, colour: bool = False) -> str:
    variant = r.variant or "-"
    model = "" if r.model == "stated" else f"[{r.model}] "
    verdict = f"{r.verdict_text:<12}"
    if colour:
        verdict = f"\033[{COLOURS[r.verdict]}m{r.verdict_text}\033[0m" + " " * (12 - len(r.verdict_text))
    found = f" [found now by {r.found_by}]" if r.found_by else ""
    line = f"{r.claim:<24} {variant:<11} {verdict} {model}{r.method}: {r.evidence}{found}"
    if r.counterexample:  # where the finding is, and how to see it again
        line += f"\n    file {r.counterexample}: {r.command}"
    return line


def user_bounds(args: argparse.Namespace) -> Bounds:
    """The search bounds asked for on the command line (verify check --algorithm)."""
    stops = getattr(args, "stops", None)
    fractions = EXPLORE_STOPS if stops is None else () if stops == "none" else stop_fractions(stops.split(","))
    return Bounds(args.runs, args.rounds, args.events, args.max_depth, fractions)


def run_checks(
    claims: Sequence[Claim],
    args: argparse.Namespace,
    stdout: TextIO,
    stderr: TextIO | None = None,
    partial: Partial | None = None,
    stop: Stop | None = None,
) -> list[CheckResult]:
    """Check each claim (under each reading asked for), printing each result as it comes;
    ``partial`` keeps the finished claims (and gives those of an interrupted run)."""
    results: list[CheckResult] = []
    algorithm = getattr(args, "algorithm", None)
    if algorithm:
        only_generic(claims, "with --algorithm")
        load_user_algorithm(algorithm)
        model: Model | None = user_model(
            args.scheduler, args.n, tuple(args.k) if args.k else None, args.agreement, args.rigid, args.delta
        )
        folder = Path(args.dir) if args.dir else Path("findings")
        bounds = user_bounds(args)
    else:
        model = None
        folder = Path(args.dir) if args.dir else counterexamples_dir()
        bounds = DEFAULT_BOUNDS
    every_reading = getattr(args, "every_reading", False)
    reading = getattr(args, "model", None)
    if reading == "stated":  # the paper's own model: the plain check
        reading = None
    if reading:
        for c in claims:
            require_reading(c, str(reading))
    plan = [
        (c, [n for n in readings(c) if n != "stated"] if every_reading else [str(reading)] if reading else [])
        for c in claims
    ]
    units = sum(len(others) + (not reading) for _, others in plan)
    colour = not args.json and colour_on(stdout)
    err = stderr or sys.stderr
    with progress(err, wanted(args, err), single=True) as report:
        done = 0
        for c, others in plan:
            kept = partial.done.get(c.id) if partial is not None else None
            if kept is not None:
                found = kept
                done += len(others) + (not reading)
            else:
                if stop is not None:
                    stop.check()
                clock = Clock.start(args.budget)  # one cap for the claim: every variant and reading
                if reading:  # only that reading: the stated check is not run
                    found = []
                else:
                    report(f"checking {c.id}", done, units)
                    found = check_claim(c, clock, args.seed, folder, algorithm=algorithm, model=model, bounds=bounds)
                    done += 1
                variants = [r.variant for r in found] if found else list(c.variants or (None,))
                extra = []
                for n in others:
                    if stop is not None:
                        stop.check()
                    report(f"checking {c.id} under {n}", done, units)
                    extra += [check_under(c, v, n, clock, args.seed, folder) for v in variants]
                    done += 1
                found = ([] if reading else found) + extra
                if not algorithm:  # a file saved for one cell may be the strongest of another
                    found = cite_strongest(c, found, folder)
                    no_contradiction(c, found, folder)  # nor may it refute a cell proved (an internal error)
                if stop is not None:
                    stop.check()  # an interrupt swallowed on the way: keep nothing it may have cut short
                if partial is not None:
                    partial.add(c.id, found)
            for r in found:
                results.append(r)
                report.say(json.dumps(r.to_json()) if args.json else result_line(r, colour), stdout)
        report("checked", units, units)
    return results


def verdict_code(results: Sequence[CheckResult], strict: bool, allow_clock: bool = True) -> int:
    """The exit code of checked verdicts: EXIT_CLOCK when a clock cut one short (unless
    ``allow_clock``), EXIT_FOUND when one is refuted and ``strict``, else EXIT_OK."""
    if not allow_clock and any(r.cut_short_by is not None for r in results):
        return EXIT_CLOCK
    if strict and any(r.verdict is Verdict.REFUTED for r in results):
        return EXIT_FOUND
    return EXIT_OK


def clock_note(results: Sequence[CheckResult], allow_clock: bool) -> str | None:
    """The line that says how many verdicts a clock cut short, or None."""
    cut = sum(r.cut_short_by is not None for r in results)
    if not cut:
        return None
    what = "verdict was" if cut == 1 else "verdicts were"
    tail = "" if allow_clock else " (exit code 4; --allow-clock accepts that)"
    return f"{cut} {what} cut short by the clock before the work bounds{tail}"


def named_and_yours(args: argparse.Namespace) -> list[Claim]:
    """The claims named on the command line, then those of yours given with --claim."""
    named = claims_named(args.claims) if args.claims else []
    return named + user_claims([load_user_claim(spec) for spec in getattr(args, "claim", [])])


def refuse_model_options(args: argparse.Namespace) -> None:
    """Without --algorithm, a model or bound option that was changed from its default
    (``args.robogram_defaults``, kept by the parser) is an error: the paper's claims are
    checked under the paper's model (or a named reading, --model)."""
    if getattr(args, "algorithm", None):
        return
    for name, default in getattr(args, "robogram_defaults", {}).items():
        if getattr(args, name) != default:
            flag = "--" + name.replace("_", "-")
            raise UsageError(
                f"{flag} sets the model or the bounds for a robogram of yours (--algorithm MODULE:FUNCTION); "
                "the paper's claims are checked under the paper's model, or a reading of it (--model)"
            )


def cmd_check(args: argparse.Namespace, stdout: TextIO, stderr: TextIO) -> int:
    refuse_model_options(args)
    if args.recheck:
        if args.claims:
            raise UsageError("--recheck DIR re-runs the proof files in DIR: name no claim with it")
        return recheck_proofs(Path(args.recheck), stderr if args.json else stdout)
    claims = named_and_yours(args)
    if not claims:
        raise UsageError(
            "name at least one claim (`verify list` shows them), --claim MODULE:FUNCTION, or --recheck DIR"
        )
    results = run_checks(claims, args, stdout, stderr)
    if args.proof_dir:
        write_proofs(claims, results, Path(args.proof_dir), stderr if args.json else stdout)  # --json: notes
    note = clock_note(results, args.allow_clock)
    if note is not None:
        print(f"verify: {note}", file=stderr)
    return verdict_code(results, args.strict, args.allow_clock)


def cmd_all(args: argparse.Namespace, stdout: TextIO, stderr: TextIO) -> int:
    folder = Path(args.dir) if args.dir else counterexamples_dir()
    # the report goes to the project folder, or --report; with only --dir, nowhere
    target = Path(args.report) if args.report else None if args.dir else project_root()
    keep = target if target is not None else folder
    seeding = not args.dir and not folder.exists()
    writable(project_root() if seeding else folder)  # new findings are saved here
    writable(keep)
    notes = stderr if args.json else stdout  # with --json stdout holds only JSON objects
    for clash in name_clashes():
        print(f"verify: warning: {clash}", file=stderr)
    with locked(keep), stoppable() as stop:
        if seeding:
            seeded = seed_counterexamples()
            if seeded:
                print(f"Started {folder} with the {seeded} findings that come with the toolkit", file=notes)
        if not folder.is_dir():
            raise UsageError(f"no such folder: {folder}")
        partial = Partial(keep, {"budget": args.budget, "seed": args.seed, "dir": str(folder.resolve())})
        if args.resume:
            partial.load()
        else:
            partial.save()  # from the start, so that even a run stopped at once can be resumed
        replays = replay_summary(folder, stdout, as_json=args.json)
        cap = "every search to its work bound" if args.budget is None else f"at most {args.budget:g} s per claim"
        print(f"Checking {len(CLAIMS)} claims ({cap}, seed {args.seed})", file=notes)
        args.every_reading = True
        try:
            results = run_checks(CLAIMS, args, stdout, stderr, partial, stop)
        except KeyboardInterrupt:
            raise Interrupted(
                f"interrupted: {len(partial.done)} of {len(CLAIMS)} claims finished, kept in {partial.path}; "
                "`verify all --resume` checks the rest"
            ) from None
        if target is not None:
            write_report(results, target)
            print(f"Wrote {target / 'paper_checks.md'}", file=notes)
        partial.remove()
    counts = {v: sum(r.verdict is v for r in results) for v in Verdict}
    note = clock_note(results, args.allow_clock)
    if args.json:
        summary = {
            "replays": summary_counts(replays),
            "verdicts": {v.value: n for v, n in counts.items()},
            "cut_short": note,
            "report": None if target is None else str(target / "paper_checks.md"),
        }
        print(json.dumps({"summary": summary}), file=stdout)
    else:
        print("Verdicts: " + ", ".join(f"{v.value} {n}" for v, n in counts.items()), file=stdout)
        if note is not None:
            print(f"Cut short: {note}", file=stdout)
    if any(not r.valid for r in replays):
        return EXIT_ERROR
    return verdict_code(results, args.strict, args.allow_clock)


def cmd_report(args: argparse.Namespace, stdout: TextIO, stderr: TextIO) -> int:
    target = Path(args.report) if args.report else project_root()
    try:
        results = load_results(target)
    except (OSError, ValueError, KeyError) as e:
        raise UsageError(f"no stored results to report ({e}); run `verify all` first") from None
    writable(target, REPORT_HINT)
    with locked(target):  # the lock of verify all: never two writers of one report
        write_report(results, target)
    print(f"Wrote {target / 'paper_checks.md'} from {len(results)} stored results", file=stdout)
    return EXIT_OK
