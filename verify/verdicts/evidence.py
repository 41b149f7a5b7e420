"""The evidence behind a refutation: committed findings replayed, new findings confirmed and saved."""

from __future__ import annotations

import dataclasses
from pathlib import Path
from typing import Any

from verify.claims.readings import MODEL_VARIANTS, model_variant
from verify.claims.registry import USER_CLAIMS, Claim
from verify.claims.replay import replay_file, replay_trace
from verify.claims.verdict import CheckResult, Verdict
from verify.model.trace import Trace
from verify.project import counterexamples_dir, findings_to_read, relative, seed_counterexamples
from verify.searches.findings import save_finding
from verify.verdicts.strongest import replay_command, strongest


def committed(claim: Claim, variant: str | None, folder: Path, model: str = "stated") -> CheckResult | None:
    """The strongest committed file refuting the claim under (variant, model), if any: every
    file of the claim's algorithm replayed under that reading, ranked (strongest.py)."""
    found = strongest(claim, variant, model, findings_to_read(folder))
    if found is None:
        return None
    where = f"{found.unit} {found.step}"
    method = "counterexample replayed exactly"
    if not found.own:
        method += " under this reading (a file of another reading, the same adversary choices)"
    return CheckResult(
        claim.id,
        variant,
        Verdict.REFUTED,
        method,
        f"{found.detail} ({where}); {found.reasons}",
        replay_command(claim, found),
        relative(found.path),
        model=model,
        refutes=found.refutes,
    )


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
    reading = model_variant(trace.algorithm, trace.model) if claim.algorithm in MODEL_VARIANTS else None
    if reading is not None:
        # cited as the committed files are: the strongest of them all, the new one included
        best = committed(claim, variant, folder, reading)
        if best is not None:
            return dataclasses.replace(best, found_by=method)
    flag = f"--algorithm {user_algorithm} " if user_algorithm else ""
    if claim.id in USER_CLAIMS:  # a claim of yours: replay imports it only when asked to
        flag += f"--claim {claim.id} "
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
