"""``verify replay``: validate and re-execute trace files exactly."""

from __future__ import annotations

import argparse
import json
from collections.abc import Sequence
from pathlib import Path
from typing import TextIO

from algorithms.algebraic import Algebraic
from algorithms.field import format_number
from verify.claims.replay import ReplayResult, read_for_replay, replay_file, replay_trace
from verify.cli.exit_codes import EXIT_ERROR, EXIT_FOUND, EXIT_OK
from verify.errors import ToolkitError, UsageError, excerpt
from verify.files import trace_files
from verify.model.user_robograms import load_user_algorithm


def describe(r: ReplayResult) -> str:
    if not r.valid:
        return f"{r.file}: INVALID: {excerpt(str(r.error))}"
    parts = [f"{r.steps} {r.unit}{'s' if r.steps != 1 else ''}"]
    if r.gathered_at is not None:
        parts.append(f"gathered after {r.unit} {r.gathered_at}")
    elif r.met_at is not None:
        parts.append(f"not gathered (the robots meet after {r.unit} {r.met_at} but do not stay together)")
    else:
        parts.append("not gathered")
    if r.loop is not None:
        if r.loop.valid:
            scale2 = r.loop.scale2
            assert scale2 is not None
            s = f"loop to {r.unit} {r.loop.to} valid (similarity with scale^2 {_scale_text(scale2)})"
            if r.loop.never_gathers:
                s += ": an infinite execution that never gathers"
            parts.append(s)
        else:
            parts.append(f"loop INVALID: {excerpt(str(r.loop.reason))}")
    if r.violations:
        parts.append("breaks " + ", ".join(_first_breaks(r)))
    if r.expect_met is not None:
        parts.append("expectation met" if r.expect_met else "EXPECTATION NOT MET")
    return f"{r.file}: valid; " + "; ".join(parts)


def _scale_text(scale2: object) -> str:
    """|S|^2 exactly, with its value to 6 digits when it lies outside Q(sqrt3) (its text
    is then a polynomial in the trace's generators; the float is for the reader only)."""
    text = excerpt(format_number(scale2))  # type: ignore[arg-type]
    return text if type(scale2) is not Algebraic else f"{text} ~ {float(scale2):.6g}"


def _first_breaks(r: ReplayResult) -> list[str]:
    """Each broken claim once, where it first breaks (a pass of the cycle beyond the record)."""
    out: dict[str, str] = {}
    for v in r.violations:
        if v.claim not in out:
            where = f" at {r.unit} {v.step}" if v.step is not None else ""
            if v.cycle is not None and v.cycle[0] > 1:
                where += f" (pass {v.cycle[0]} of the cycle)"
            out[v.claim] = v.claim + where
    return list(out.values())


def exit_code(results: Sequence[ReplayResult]) -> int:
    if any(not r.valid for r in results):
        return EXIT_ERROR
    if any(r.expect_met is False for r in results):
        return EXIT_FOUND
    return EXIT_OK


def cmd_replay(args: argparse.Namespace, stdout: TextIO, stderr: TextIO) -> int:
    if args.algorithm:
        load_user_algorithm(args.algorithm)
    if args.claim:  # imported only when asked for, as the readings below: replay starts light
        from verify.claims.user_claims import load_user_claim

        for spec in args.claim:
            load_user_claim(spec)
    files = named_files(args.files)
    results = [_replay(f, args.variant, args.model) for f in files]
    for r in results:
        if args.json:
            print(json.dumps(_json(r)), file=stdout)
        else:
            print(describe(r), file=stdout if r.valid else stderr)
    if any(Path(name).is_dir() for name in args.files):
        if args.json:  # the summary line as a last object: stdout holds only JSON objects
            print(json.dumps({"summary": summary_counts(results)}), file=stdout)
        else:
            print(summary_line(results), file=stdout)
    return exit_code(results)


def named_files(names: Sequence[str]) -> list[Path]:
    """The files to replay: each name, a folder standing for its trace files. A folder
    without one is a UsageError (exit code 2) before any file is replayed. Only regular
    files are read (verify/model/trace_reader.py), so a FIFO or a device named here, or
    named *.json in a folder, is an invalid file, never a wait."""
    files: list[Path] = []
    for name in names:
        path = Path(name)
        if not path.is_dir():
            files.append(path)
            continue
        found = trace_files(path)
        if not found:
            raise UsageError(f"{excerpt(name, 200)}: no trace file in this folder (a trace file is named *.json)")
        files.extend(found)
    return files


def _json(r: ReplayResult) -> dict[str, object]:
    """``verify replay --json``'s object for one file, its messages (why the file or its loop
    is invalid) kept short; the numbers themselves are in ``states``."""
    out = r.to_json()
    if out["error"] is not None:
        out["error"] = excerpt(str(out["error"]))
    loop = out["loop"]
    if isinstance(loop, dict) and loop.get("reason") is not None:
        loop["reason"] = excerpt(str(loop["reason"]))
    return out


def _replay(path: Path, variant: str | None, reading: str | None) -> ReplayResult:
    """Replay one file, under another variant or reading of the model when asked."""
    if variant is None and reading is None:
        return replay_file(path)
    try:
        trace = read_for_replay(path)
    except ToolkitError as e:
        return ReplayResult(str(path), False, str(e))
    from verify.claims.reinterpret import as_reading

    moved = as_reading(trace, variant, reading)  # a UsageError (unknown name) ends the command
    if moved is None:
        return ReplayResult(str(path), False, f"an ASYNC execution has no rounds: it cannot be replayed as {reading}")
    return replay_trace(moved, str(path))


def summary_counts(results: Sequence[ReplayResult]) -> dict[str, int]:
    """The counts of the summary line: files, valid ones, non-gathering infinite executions
    and expectations not met."""
    return {
        "files": len(results),
        "valid": sum(r.valid for r in results),
        "never_gathers": sum(bool(r.loop and r.loop.valid and r.loop.never_gathers) for r in results),
        "expectations_not_met": sum(r.expect_met is False for r in results),
    }


def summary_line(results: Sequence[ReplayResult]) -> str:
    n = summary_counts(results)
    return (
        f"Summary: {n['valid']}/{n['files']} valid, {n['never_gathers']} non-gathering infinite "
        f"execution(s), {n['expectations_not_met']} expectation(s) not met"
    )


def replay_summary(folder: Path, stdout: TextIO, as_json: bool = False) -> list[ReplayResult]:
    """Replay every file of ``folder``: one line each and a summary line, or with ``as_json``
    one object each (as ``verify replay --json``'s), the caller summing them up."""
    files = trace_files(folder)
    results = [replay_file(f) for f in files]
    if as_json:
        for r in results:
            print(json.dumps(_json(r)), file=stdout, flush=True)
        return results
    print(f"Replaying {len(files)} counterexample file(s) in {folder}", file=stdout)
    for r in results:
        print("  " + describe(r).replace(str(folder) + "/", ""), file=stdout)
    print(summary_line(results), file=stdout)
    return results
