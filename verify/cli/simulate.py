"""``verify simulate`` and ``verify reproduce``: the paper's simulator and its Section 7."""

from __future__ import annotations

import argparse
from pathlib import Path
from typing import TextIO

from verify.cli.exit_codes import EXIT_OK
from verify.errors import TraceFormatError, UsageError
from verify.files import dumps, write_atomic
from verify.model.execution import run_steps
from verify.model.gathering import stays_gathered
from verify.model.limits import MAX_STEPS, replay_limit_problem
from verify.model.trace import Trace, encode_trace
from verify.model.user_robograms import load_user_algorithm
from verify.project import make_folder, reproduction_dir


def cmd_simulate(args: argparse.Namespace, stdout: TextIO, stderr: TextIO) -> int:
    from verify.cli.progress import progress, wanted
    from verify.experiments.runs import run_events, run_rounds, simulation_setup
    from verify.experiments.simulation import float_run_json

    if ":" in args.algorithm:  # a robogram of yours
        if args.float:
            raise UsageError("float mode runs the paper's algorithms only; a robogram of yours runs exactly")
        load_user_algorithm(args.algorithm)
    setup = simulation_setup(
        args.algorithm,
        args.variant,
        args.n,
        tuple(args.k) if args.k else None,
        args.scheduler,
        bool(args.rigid),
        args.delta,
        args.agreement,
        args.view_rule,
        args.start,
        args.side,
        args.seed,
    )
    alg, model, initial = setup.algorithm, setup.model, setup.initial
    mode = "float" if args.float else "exact"
    if args.out and not args.force and Path(args.out).exists():  # before the run; the write checks again
        raise UsageError(f"{args.out} exists; pass --force to replace it")
    if args.out and mode == "exact":  # refuse now what verify replay could not read
        events = model.scheduler == "async"
        problem = replay_limit_problem(model.n, args.steps) if events else None
        if args.steps > MAX_STEPS:
            problem = f"{args.steps} steps are more than the {MAX_STEPS:,} a trace file may hold"
        if problem:
            raise UsageError(f"a trace of this run could not be replayed ({problem}); ask for fewer --steps")
    if model.scheduler == "async":
        if mode == "float":
            raise UsageError("float mode runs rounds (--scheduler fsync or ssync); ASYNC events run exactly")
        trace: Trace | None = run_events(setup, args.steps, args.seed)
        assert trace is not None and trace.states is not None
        last, count, unit, data = (trace.states or (initial,))[-1], len(trace.events or ()), "events", None
    else:
        with progress(stderr, wanted(args, stderr)) as report:
            run = run_rounds(setup, args.steps, args.seed, mode, on_step=lambda t: report("simulate", t, args.steps))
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
        f"gathered: {run_steps(trace).gathered[-1] if trace is not None else stays_gathered(last, alg, args.variant)}",
        file=stdout,
    )
    if args.out:
        text = (dumps(encode_trace(trace) if trace is not None else data) + "\n").encode("utf-8")
        if trace is not None:
            moves = len(trace.events) if trace.events is not None else sum(len(s.moves) for s in trace.steps)
            problem = replay_limit_problem(model.n, moves, len(text), text.count(b"[") + text.count(b"{"))
            if problem:
                raise UsageError(f"not written: verify replay could not read it ({problem}); ask for fewer --steps")
        try:
            write_atomic(args.out, lambda fh: fh.write(text), overwrite=args.force)
        except FileExistsError:
            raise UsageError(f"{args.out} exists; pass --force to replace it") from None
        except TraceFormatError as e:
            raise UsageError(f"cannot write {args.out}: {e}") from None
        if trace is not None:
            flag = f"--algorithm {args.algorithm} " if ":" in args.algorithm else ""
            print(f"trace written to {args.out} (verify replay {flag}{args.out})", file=stdout)
        else:
            print(f"float run written to {args.out} (not a trace: verify replay refuses it)", file=stdout)
    return EXIT_OK


def cmd_reproduce(args: argparse.Namespace, stdout: TextIO, stderr: TextIO) -> int:
    import dataclasses

    from verify.cli.progress import progress, wanted
    from verify.experiments.reproduce import write_outputs
    from verify.experiments.sweep import FULL, QUICK, results

    ex = QUICK if args.quick else FULL
    if args.processes is not None:
        if args.processes < 1:
            raise UsageError(f"--processes must be at least 1, got {args.processes}")
        ex = dataclasses.replace(ex, processes=args.processes)
    if args.out:
        out = Path(args.out)
    elif args.quick:  # a smaller experiment never replaces the committed results
        out = make_folder(None, "verify-reproduce-quick-")  # the umask's permissions, as mkdir gives
    else:
        out = reproduction_dir()
    if out.exists() and not out.is_dir():
        raise UsageError(f"{out} exists and is not a folder")
    with progress(stderr, wanted(args, stderr)) as report:
        res = results(ex, report)
    try:
        written = write_outputs(res, out)
    except OSError as e:
        raise UsageError(f"cannot write into {out}: {e}") from None
    total = sum(res.seconds.values())
    print(
        f"Reproduced Section 7 ({ex.name} configuration) in {total:.1f} s; wrote {len(written)} files to {out}:",
        file=stdout,
    )
    for p in written:
        print(f"  {p.name}", file=stdout)
    return EXIT_OK
