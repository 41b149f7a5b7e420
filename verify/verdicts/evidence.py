"""The evidence behind a refutation: committed findings replayed, new findings confirmed and saved."""

from __future__ import annotations

import functools
from pathlib import Path
from typing import Any

from verify.claims.readings import model_variant
from verify.claims.registry import Claim
from verify.claims.replay import ReplayResult, replay_file, replay_trace
from verify.claims.verdict import CheckResult, Verdict
from verify.files import trace_files
from verify.model.trace import Trace
from verify.project import counterexamples_dir, findings_to_read, relative, seed_counterexamples
from verify.searches.findings import save_finding

#: A committed finding, replayed: (path, result, variant, algorithm, claim, model reading).
Replayed = tuple[str, ReplayResult, str | None, str, str | None, str | None]


def replayed_counterexamples(folder: str) -> tuple[Replayed, ...]:
    """Every committed counterexample of ``folder``, replayed:
    (path, result, variant, algorithm, claim, model variant). Each file is replayed once
    for as long as it is unchanged (size and modification time), so a finding saved during
    a run is seen at once and the others are not replayed again."""
    out = []
    for path in trace_files(folder):
        st = path.stat()
        entry = _replayed_file(str(path), st.st_size, st.st_mtime_ns)
        if entry is not None:
            out.append(entry)
    return tuple(out)


@functools.lru_cache(maxsize=4096)
def _replayed_file(path: str, size: int, mtime_ns: int) -> Replayed | None:
    result = replay_file(path)
    trace = result.trace
    if not result.valid or trace is None:
        return None
    return (path, result, trace.variant, trace.algorithm, trace.claim, model_variant(trace.algorithm, trace.model))


def committed(claim: Claim, variant: str | None, folder: Path, model: str = "stated") -> CheckResult | None:
    default = variant in (None, "pseudocode")
    # files made for this claim first, then any other file that happens to break it
    files = sorted(replayed_counterexamples(str(findings_to_read(folder))), key=lambda f: f[4] != claim.id)
    for path, result, trace_variant, alg, _, mv in files:
        if alg != claim.algorithm or (trace_variant in (None, "pseudocode")) != default or mv != model:
            continue
        if not default and trace_variant != variant:
            continue
        hits = [v for v in result.violations if v.claim == claim.id]
        if hits:
            where = f"{'event' if result.unit == 'event' else 'step'} {hits[0].step}"
            return CheckResult(
                claim.id,
                variant,
                Verdict.REFUTED,
                "counterexample replayed exactly",
                f"{hits[0].detail} ({where})",
                f"verify replay {relative(path)}",
                relative(path),
            )
    return None


def confirm(
    claim: Claim,
    variant: str | None,
    trace: Trace,
    folder: Path,
    save: bool,
    method: str,
    stats: dict[str, Any],
    cmd: str,
    user_algorithm: str | None = None,
) -> CheckResult:
    """Replay a finding exactly; save it (unless ``save`` is false) and replay the file."""
    hits = [v for v in replay_trace(trace).violations if v.claim == claim.id]
    if not hits:
        return CheckResult(
            claim.id,
            variant,
            Verdict.UNKNOWN,
            method,
            "the search reported a violation that exact replay does not confirm",
            cmd,
            None,
            stats,
        )
    if not save:
        return CheckResult(
            claim.id, variant, Verdict.REFUTED, method, hits[0].detail + " (not saved)", cmd, None, stats
        )
    if not folder.exists() and folder.resolve() == counterexamples_dir().resolve():
        seed_counterexamples()  # the findings that come with the toolkit first: saving one must not hide them
    folder.mkdir(parents=True, exist_ok=True)
    path = save_finding(trace, folder)
    again = [v for v in replay_file(path).violations if v.claim == claim.id]
    if not again:
        return CheckResult(
            claim.id,
            variant,
            Verdict.UNKNOWN,
            method,
            f"the saved file {relative(path)} does not replay the violation",
            cmd,
            None,
            stats,
        )
    flag = f"--algorithm {user_algorithm} " if user_algorithm else ""
    where = f" ({'event' if trace.events is not None else 'step'} {again[0].step})"
    return CheckResult(
        claim.id,
        variant,
        Verdict.REFUTED,
        method,
        again[0].detail + where,
        f"verify replay {flag}{relative(path)}",
        relative(path),
        stats,
    )
