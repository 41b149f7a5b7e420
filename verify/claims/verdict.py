"""Verdicts: a named outcome per claim and reading, with its evidence and the command that re-checks it.

``proved`` (an exact decision procedure covered the whole claim), ``refuted`` (a counterexample
file that replays exactly and shows the violation), ``not-refuted`` (a bounded search found
nothing; the evidence says what was searched) and ``unknown`` (a solver gave up, or the claim
has no checker yet).

A not-refuted or unknown verdict that a clock cut short (``verify check --budget``, or a
guard against a hung process) is not the verdict its work bounds give: ``cut_short_by`` says
which clock, and the verdict's text says so ("not-refuted, cut short by the clock (--budget
1 s)"), as the report does.
"""

from __future__ import annotations

import dataclasses
import enum
from dataclasses import dataclass, field
from typing import Any


class Verdict(enum.Enum):
    PROVED = "proved"
    #: Proved for every number of robots up to a bound (``stats["max_n"]``), not beyond:
    #: shown as "proved for N <= B", never as plain proved.
    PROVED_FOR_N = "proved-for-n"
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
    #: The reading of the model the verdict is under (docs/model.md); "stated" = the paper's.
    model: str = "stated"
    #: For a refutation: every (variant, reading) of the claim its file breaks, each
    #: re-checked by replay under that reading (verify/verdicts/strongest.py).
    refutes: tuple[tuple[str | None, str], ...] = ()
    #: When this run's search found the file: which search (shown on the command line,
    #: never stored, so a report is the same whether the file was found now or committed).
    found_by: str | None = field(default=None, compare=False)
    #: Which clock stopped a search or proof of this verdict before its work bound
    #: ("--budget 1 s", or "a hang guard"); None: every step ran to its work bound, or the
    #: verdict (a refutation, a proof) does not depend on what was cut.
    cut_short_by: str | None = None

    @property
    def verdict_text(self) -> str:
        """The verdict as a reader sees it ("proved for N <= 4" for a bounded proof;
        "not-refuted, cut short by the clock (--budget 1 s)" for one the clock cut short)."""
        if self.verdict is Verdict.PROVED_FOR_N:
            text = f"proved for N <= {self.stats.get('max_n', '?')}"
        else:
            text = self.verdict.value
        if self.cut_short_by is not None:
            text += f", cut short by the clock ({self.cut_short_by})"
        return text

    def to_json(self) -> dict[str, Any]:
        return {
            "claim": self.claim,
            "variant": self.variant,
            "model": self.model,
            "verdict": self.verdict.value,
            "method": self.method,
            "evidence": self.evidence,
            "command": self.command,
            "counterexample": self.counterexample,
            "stats": self.stats,
            "refutes": [list(c) for c in self.refutes],
            **({"cut_short_by": self.cut_short_by} if self.cut_short_by is not None else {}),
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
            d.get("model", "stated"),
            tuple((v, r) for v, r in d.get("refutes", [])),
            cut_short_by=d.get("cut_short_by"),
        )


def combined(results: list[CheckResult]) -> CheckResult:
    """One verdict from several bounded methods: the first refutation, else all the evidence
    (cut short by the clock when one of them was)."""
    for r in results:
        if r.verdict is not Verdict.NOT_REFUTED:
            return r
    first = results[0]
    return dataclasses.replace(
        first,
        cut_short_by=next((r.cut_short_by for r in results if r.cut_short_by is not None), None),
        method=" + ".join(r.method.replace(" (bounded)", "") for r in results) + " (bounded)",
        # an already combined result keeps its own labels
        evidence="; ".join(
            r.evidence if " + " in r.method else f"{r.method.replace(' (bounded)', '')}: {r.evidence}" for r in results
        ),
        stats={k: v for r in results for k, v in (r.stats if " + " in r.method else {r.method: r.stats}).items()},
    )
