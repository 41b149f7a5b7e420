"""Checking a claim: the method it names, an honest verdict, and the evidence for it.

Verdicts: ``proved`` (an exact decision procedure covered the whole claim), ``refuted``
(a counterexample file under ``counterexamples/`` that replays exactly and shows the
violation), ``not-refuted`` (a bounded search found nothing; the evidence says what was
searched) and ``unknown`` (a solver gave up, or the claim has no checker yet).
"""

from __future__ import annotations

import dataclasses
import enum
import functools
from dataclasses import dataclass, field
from pathlib import Path
from typing import Any

from algorithms.field import exact
from verify.claims import Claim
from verify.errors import UsageError
from verify.exhaustive import collinear_same_destination
from verify.findings import save_finding
from verify.model import Model
from verify.replay import ReplayResult, replay_file
from verify.search import random_search
from verify.smt import lemma2, lemma4_scalene

__all__ = ["DEFAULT_BUDGET", "CheckResult", "Verdict", "check_claim"]

DEFAULT_BUDGET = 5.0  # seconds at most per bounded search (200 seeded runs)
ROOT = Path(__file__).resolve().parent.parent
COUNTEREXAMPLES = ROOT / "counterexamples"


class Verdict(enum.Enum):
    PROVED = "proved"
    REFUTED = "refuted"
    NOT_REFUTED = "not-refuted"
    UNKNOWN = "unknown"


@dataclass(frozen=True, slots=True)
class CheckResult:
    """The verdict on one claim under one variant of its algorithm."""

    claim: str
    variant: str | None
    verdict: Verdict
    method: str
    evidence: str
    command: str
    counterexample: str | None = None
    stats: dict[str, Any] = field(default_factory=dict)

    def to_json(self) -> dict[str, Any]:
        return {
            "claim": self.claim,
            "variant": self.variant,
            "verdict": self.verdict.value,
            "method": self.method,
            "evidence": self.evidence,
            "command": self.command,
            "counterexample": self.counterexample,
            "stats": self.stats,
        }

    @classmethod
    def from_json(cls, d: dict[str, Any]) -> CheckResult:
        return cls(
            d["claim"],
            d["variant"],
            Verdict(d["verdict"]),
            d["method"],
            d["evidence"],
            d["command"],
            d.get("counterexample"),
            d.get("stats", {}),
        )


@functools.lru_cache(maxsize=4)
def _replayed(folder: str) -> tuple[tuple[str, ReplayResult, str | None, str, str | None], ...]:
    """Every committed counterexample, replayed once: (path, result, variant, algorithm, claim)."""
    from verify.trace import read_trace

    out = []
    for path in sorted(Path(folder).glob("*.json")):
        result = replay_file(path)
        if result.valid:
            trace = read_trace(path)
            out.append((str(path), result, trace.variant, trace.algorithm, trace.claim))
    return tuple(out)


def _rel(path: str | Path) -> str:
    p = Path(path).resolve()
    try:
        return str(p.relative_to(ROOT))
    except ValueError:
        return str(p)


def _committed(claim: Claim, variant: str | None, folder: Path) -> CheckResult | None:
    default = variant in (None, "pseudocode")
    # files made for this claim first, then any other file that happens to break it
    files = sorted(_replayed(str(folder)), key=lambda f: f[4] != claim.id)
    for path, result, trace_variant, alg, _ in files:
        if alg != claim.algorithm or (trace_variant in (None, "pseudocode")) != default:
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
                f"verify replay {_rel(path)}",
                _rel(path),
            )
    return None


def _default_model() -> Model:
    return Model("fsync", 4, (2, 2), False, exact(1) / 10)


def check_claim(
    claim: Claim,
    budget: float = DEFAULT_BUDGET,
    seed: int = 0,
    folder: Path = COUNTEREXAMPLES,
    save: bool = True,
    algorithm: str | None = None,
    model: Model | None = None,
) -> list[CheckResult]:
    """Check ``claim`` under each variant it names (once if it names none).

    ``algorithm`` and ``model``: a user's robogram, checked against a generic claim by
    random search under that model.
    """
    if claim.algorithm == "*":
        if algorithm is None or model is None:
            raise UsageError(f"{claim.id} is checked for your own robogram: pass --algorithm module:function")
        cmd = f"verify check {claim.id} --algorithm {algorithm} {_model_flags(model)} --seed {seed}"
        return [_search(claim, algorithm, None, budget, seed, folder, save, model, cmd)]
    return [_check(claim, v, budget, seed, folder, save) for v in (claim.variants or (None,))]


def _model_flags(m: Model) -> str:
    return f"--scheduler {m.scheduler} --n {m.n} --k {m.k[0]} {m.k[1]} --agreement {m.agreement}"


def _check(claim: Claim, variant: str | None, budget: float, seed: int, folder: Path, save: bool) -> CheckResult:
    cmd = f"verify check {claim.id}"
    if claim.method.startswith("smt:"):
        prover = lemma2 if claim.method == "smt:lemma-2" else lemma4_scalene
        out = prover(max(budget, 60.0))
        stats = {"queries": out.queries}
        if out.status == "proved":
            split = "choice of the longest side of each of the 4 triangles"
            if claim.method != "smt:lemma-2":
                split += " and of the triangle each robot is shown"
            return CheckResult(
                claim.id,
                variant,
                Verdict.PROVED,
                "z3, complete case split",
                f"every {split} that would break the claim is unsat over the six squared distances taken as "
                f"free positive reals (a relaxation of every configuration of 4 points): {out.queries} "
                "queries, each unsat",
                cmd,
                None,
                stats,
            )
        return CheckResult(
            claim.id,
            variant,
            Verdict.UNKNOWN,
            "z3, complete case split",
            f"z3: {out.detail}",
            cmd,
            None,
            stats,
        )
    if claim.method == "exhaustive:collinear":
        ex = collinear_same_destination(_default_model(), variant)
        stats = {"cases": ex.cases}
        if ex.holds:
            return CheckResult(
                claim.id,
                variant,
                Verdict.PROVED,
                "exhaustive enumeration",
                ex.detail + " (the collinear branch depends only on the order of the points)",
                cmd,
                None,
                stats,
            )
        assert ex.counterexample is not None
        path = save_finding(dataclasses.replace(ex.counterexample, claim=claim.id), folder) if save else None
        return CheckResult(
            claim.id,
            variant,
            Verdict.REFUTED,
            "exhaustive enumeration",
            ex.detail,
            f"verify replay {_rel(path)}" if path else cmd,
            _rel(path) if path else None,
            stats,
        )
    if claim.method == "simulation":
        return CheckResult(
            claim.id,
            variant,
            Verdict.UNKNOWN,
            "simulation (not yet implemented)",
            "a statement about the paper's experiments; they are not reproduced yet",
            cmd,
        )
    committed = _committed(claim, variant, folder)
    if committed is not None:
        return committed
    return _search(claim, claim.algorithm or "", variant, budget, seed, folder, save, None, cmd + f" --seed {seed}")


def _search(
    claim: Claim,
    alg: str,
    variant: str | None,
    budget: float,
    seed: int,
    folder: Path,
    save: bool,
    model: Model | None,
    cmd: str,
) -> CheckResult:
    found = random_search(claim.id, alg, variant, budget, seed, model=model)
    if found.found is not None and save:
        folder.mkdir(parents=True, exist_ok=True)
        path = save_finding(found.found, folder)
        _replayed.cache_clear()
        result = replay_file(path) if model is not None else None
        if model is not None and result is not None and result.valid:
            hit = next(v for v in result.violations if v.claim == claim.id)
            return CheckResult(
                claim.id,
                variant,
                Verdict.REFUTED,
                "random search, counterexample replayed",
                hit.detail,
                f"verify replay --algorithm {alg} {_rel(path)}",
                _rel(path),
                found.stats,
            )
        committed = _committed(claim, variant, folder) if model is None else None
        if committed is not None:
            return CheckResult(
                committed.claim,
                variant,
                Verdict.REFUTED,
                "random search, counterexample replayed",
                committed.evidence,
                committed.command,
                committed.counterexample,
                found.stats,
            )
        return CheckResult(
            claim.id,
            variant,
            Verdict.UNKNOWN,
            "random search",
            f"a violation was found but its saved file {_rel(path)} does not replay it",
            cmd,
        )
    s = found.stats
    unit = "rounds" if "rounds" in s else "events"
    return CheckResult(
        claim.id,
        variant,
        Verdict.NOT_REFUTED,
        "random search (bounded)",
        f"no violation in {s['runs']} random executions ({s[unit]} {unit}, {s['per_run']} each, seed {seed}"
        + ("; the time budget ran out first" if s["budget_exhausted"] else "")
        + f"); {s['gathered_runs']} of them gathered"
        + (
            ". A random run refutes an eventual property only through a loop, which it does not look for"
            if claim.id in _EVENTUAL
            else ""
        ),
        cmd,
        None,
        s,
    )


_EVENTUAL = {"lemma-1/gathers", "theorem-1", "theorem-2", "lemma-9", "lemma-6", "generic/gathers"}
