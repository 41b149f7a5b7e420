"""The evidence behind a refutation: committed findings replayed, new findings confirmed and saved."""

from __future__ import annotations

import dataclasses
import functools
import os
from collections.abc import Iterable
from pathlib import Path
from typing import Any

from verify.claims.readings import MODEL_VARIANTS, model_variant
from verify.claims.registry import USER_CLAIMS, Claim
from verify.claims.replay import replay_file, replay_trace
from verify.claims.verdict import CheckResult, Verdict
from verify.errors import ToolkitError
from verify.files import trace_files
from verify.model.trace import Trace
from verify.project import counterexamples_dir, findings_to_read, relative, seed_counterexamples
from verify.searches.findings import finding_name, save_finding
from verify.verdicts.fresh import fresh_replay
from verify.verdicts.strongest import cached_trace, read_cached, replay_command, reread, strongest

PROVED = (Verdict.PROVED, Verdict.PROVED_FOR_N)


class Contradiction(RuntimeError):
    """A claim proved while a file refutes it where the proof applies: one of the two is
    wrong, a bug of the toolkit (an internal error, exit code 3), never a verdict."""


@dataclasses.dataclass(frozen=True, slots=True)
class Scope:
    """The executions a proof covers, as far as a file can fall outside them: at most
    ``max_n`` robots (None: any number), under ``schedulers`` (None: any)."""

    max_n: int | None = None
    schedulers: tuple[str, ...] | None = None


def proof_scope(result: CheckResult, scope: Scope | None = None) -> Scope:
    """The scope of ``result``'s proof: ``scope`` when given, else N <= B for a proof for
    N <= B (the others cover every execution of their claim's model)."""
    if scope is not None:
        return scope
    max_n = result.stats.get("max_n") if result.verdict is Verdict.PROVED_FOR_N else None
    return Scope(int(max_n) if max_n is not None else None)


def refuting_file(
    claim: Claim, result: CheckResult, folder: Path, algorithm: str | None = None, scope: Scope | None = None
) -> tuple[str, str] | None:
    """A file of ``folder`` (or of the findings read for it) that breaks the claim under
    ``result``'s cell (variant, reading) within the proof's scope, with what it breaks:
    (path, detail), or None. ``algorithm``: a robogram of yours (its files replay under
    their own model; the paper's under the cell's reading)."""
    bounds = proof_scope(result, scope)
    for p in trace_files(findings_to_read(folder)):
        path = str(p)
        trace = cached_trace(path)
        if trace is None or trace.algorithm != (algorithm or claim.algorithm):
            continue
        if bounds.max_n is not None and trace.model.n > bounds.max_n:
            continue
        if bounds.schedulers is not None and trace.model.scheduler not in bounds.schedulers:
            continue
        if algorithm is not None:
            detail = _own_replay(path).get(claim.id)
        else:
            variant = result.variant if result.variant is not None else (claim.variants or (None,))[0]
            here = reread(path, variant, result.model)
            broken = here.broken.get(claim.id) if here is not None else None
            detail = None if broken is None else f"{broken[1]} ({here.unit if here else 'step'} {broken[0]})"
        if detail is not None:
            return relative(p), detail
    return None


def unrefuted(
    claim: Claim, result: CheckResult, folder: Path, algorithm: str | None = None, scope: Scope | None = None
) -> CheckResult:
    """``result``, after making sure that a proof is refuted by no file of ``folder`` where
    it applies: such a pair is raised as a :class:`Contradiction` naming both."""
    if result.verdict not in PROVED:
        return result
    found = refuting_file(claim, result, folder, algorithm, scope)
    if found is not None:
        where = f"{result.variant or '-'}, {result.model}"
        flag = f" --algorithm {algorithm}" if algorithm else ""
        raise Contradiction(
            f"{claim.id} ({where}) is {result.verdict_text} by {result.method} (`{result.command}`), "
            f"but the file {found[0]} refutes it: {found[1]} (`verify replay{flag} {found[0]}`); "
            "one of the two is wrong: please report it"
        )
    return result


def no_contradiction(
    claim: Claim, results: Iterable[CheckResult], folder: Path, algorithm: str | None = None, scope: Scope | None = None
) -> None:
    """Every proof of ``results`` checked against the files of ``folder`` (:func:`unrefuted`)."""
    for r in results:
        unrefuted(claim, r, folder, algorithm, scope)


def _own_replay(path: str) -> dict[str, str]:
    """The claims a file of a robogram of yours breaks under its own model, with where."""
    st = os.stat(path)
    return _own(path, st.st_size, st.st_mtime_ns)


@functools.lru_cache(maxsize=1024)
def _own(path: str, size: int, mtime_ns: int) -> dict[str, str]:
    trace = read_cached(path, size, mtime_ns)
    try:
        result = replay_trace(trace) if trace is not None else None
    except ToolkitError:
        return {}
    if result is None or not result.valid:
        return {}
    out: dict[str, str] = {}
    for v in result.violations:
        out.setdefault(v.claim, f"{v.detail} ({'event' if trace and trace.events is not None else 'step'} {v.step})")
    return out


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
    """Replay a finding exactly; save it (unless ``save`` is false) and replay the file;
    a new file (or any file of a robogram of yours) once more in a fresh process
    (:func:`verify.verdicts.fresh.fresh_replay`). A file that fails either replay is not
    cited, and a new one is removed."""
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
    new = not (folder / finding_name(trace)).exists()
    path = save_finding(trace, folder)
    again = [v for v in replay_file(path).violations if v.claim == claim.id]
    fresh: bool | None = None
    if again and (new or user_algorithm is not None):  # what this process alone might believe
        fresh, why = fresh_replay(path, claim.id, user_algorithm)
        if fresh is False:
            again = []
    if not again:
        if new:
            path.unlink()  # not a finding after all: do not leave it to be cited
        failed = "does not replay the violation" if fresh is None else f"fails a fresh replay ({why})"
        return CheckResult(
            claim.id,
            variant,
            Verdict.UNKNOWN,
            method,
            f"the saved file {relative(path)} {failed}",
            cmd,
            None,
            stats,
        )
    if fresh:
        method += " and in a fresh process" if method.endswith("replayed") else ", replayed in a fresh process"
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
