"""``verify simulate`` and ``verify reproduce``: the paper's simulator and its Section 6."""

from __future__ import annotations

import argparse
from pathlib import Path
from typing import TextIO

from algorithms.errors import NumberFormatError
from algorithms.field import parse_number
from algorithms.registry import get_algorithm
from verify.cli.exit_codes import EXIT_OK
from verify.errors import ModelError, TraceFormatError, UsageError
from verify.files import write_json_atomic
from verify.model.model import Model
from verify.model.semantics import is_gathered
from verify.model.trace import Trace, encode_trace
from verify.project import reproduction_dir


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
    from verify.cli.progress import progress
    from verify.experiments.simulation import float_run_json, simulate_steps
    from verify.experiments.sweep import collinear_start, random_start
    from verify.model.adversary import simulate_async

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

    from verify.cli.progress import progress
    from verify.experiments.reproduce import write_outputs
    from verify.experiments.sweep import FULL, QUICK, results

    ex = QUICK if args.quick else FULL
    if args.processes is not None:
        if args.processes < 1:
            raise UsageError(f"--processes must be at least 1, got {args.processes}")
        ex = dataclasses.replace(ex, processes=args.processes)
    out = Path(args.out) if args.out else reproduction_dir()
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

