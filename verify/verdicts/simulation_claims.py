"""Verdicts on the statements of the paper's simulation section (Section 7).

The (4,2) statements are checked on exact runs of our reproduction of the experiment
(verify/reproduce.py, the paper's parameters where it gives them and ours where it does
not), decided exactly round by round: they are observations on the runs we made, so
they are at best *not refuted*. The (N,K) statements are about step counts of float-mode
sweeps (``verify reproduce``, about five minutes, results in ``reproduction/``): floats
never decide a verdict, so those statements stay *unknown*, and the evidence says what
our sweep shows next to what the paper says.
"""

from __future__ import annotations

import csv
from fractions import Fraction

from algorithms.registry import get_algorithm
from verify.claims.properties import horizontal_width
from verify.claims.registry import Claim
from verify.claims.verdict import CheckResult, Verdict
from verify.experiments.simulation import hull_area, simulate_steps
from verify.experiments.summary import horizontal_agrees, vertical_agrees
from verify.experiments.sweep import FULL, collinear_start, model42, noncollinear_start
from verify.model.semantics import is_gathered
from verify.project import bundled, reproduction_dir

__all__ = ["RUNS_42", "check_simulation_claim"]

RUNS_42 = 20  # exact (4,2) runs per statement, seeds 0..RUNS_42-1


def _check_42(claim: Claim, cmd: str) -> CheckResult:
    gather = get_algorithm("gather42")
    model = model42(FULL.delta)
    collinear = claim.id == "sim-42-collinear"
    measure = horizontal_width if collinear else hull_area
    rounds = falls = flat = grows = 0
    gathered = 0
    for seed in range(RUNS_42):
        start = collinear_start(seed, FULL.side) if collinear else noncollinear_start(seed, FULL.side)
        run = simulate_steps(gather, None, model, start, FULL.rounds42, seed, "exact", stop_when=is_gathered)
        assert run.states is not None
        values = [measure(c) for c in run.states]
        gathered += is_gathered(run.states[-1])
        for before, after in zip(values, values[1:], strict=False):
            rounds += 1
            if after < before:  # type: ignore[operator]
                falls += 1
            elif after == before == 0:  # degenerate already (collinear hull): nothing left to fall
                flat += 1
            else:  # a positive measure that does not fall breaks "decreases"
                grows += 1
    what = "horizontal span" if collinear else "convex hull area"
    evidence = (
        f"{RUNS_42} exact runs of our reproduction (seeds 0..{RUNS_42 - 1}, {rounds} rounds, {gathered} gathered): "
        f"the {what} fell in {falls} rounds, stayed at 0 in {flat}, and failed to fall from a positive value in "
        f"{grows} (decided exactly; parameters the paper leaves open: docs/simulation.md)"
    )
    verdict = Verdict.NOT_REFUTED if grows == 0 else Verdict.UNKNOWN
    if grows:
        evidence += "; our runs do not show the statement, but they are not the paper's runs"
    stats = {"runs": RUNS_42, "rounds": rounds, "falls": falls, "flat_at_zero": flat, "not_falling": grows}
    return CheckResult(claim.id, None, verdict, "exact simulation (bounded)", evidence, cmd, None, stats)


def _averages(variant: str, column: str) -> list[tuple[int, float]]:
    """Means per N from the committed sweep (reproduction/averages.csv), parsed strictly."""
    path = reproduction_dir() / "averages.csv"
    if not path.exists():  # an installed toolkit: the sweep that comes with it
        path = bundled("reproduction/averages.csv") or path
    with path.open(newline="") as f:
        rows = list(csv.DictReader(f))
    out = []
    for row in rows:
        if row.get("variant") == variant and row.get(column) not in (None, ""):
            out.append((int(row["n"]), float(Fraction(row[column]))))
    return out


def _check_nk(claim: Claim, variant: str | None, cmd: str) -> CheckResult:
    v = variant or "pseudocode"
    try:
        if claim.id == "sim-nk-horizontal":
            points = _averages(v, "horizontal_5")
            shows = horizontal_agrees(points) if points else ""
        else:
            points = _averages(v, "vertical_17")
            shows = vertical_agrees(points) if points else ""
    except (OSError, KeyError, ValueError, ZeroDivisionError) as e:
        points, shows = [], f"no readable sweep ({type(e).__name__}: {e})"
    if not points:
        evidence = f"the sweep has not been run: `verify reproduce` writes reproduction/averages.csv {shows}"
    else:
        lo, hi = min(m for _, m in points), max(m for _, m in points)
        evidence = (
            f"our float-mode sweep (reproduction/summary.md; N = {points[0][0]}..{points[-1][0]}): means from "
            f"{lo:.0f} to {hi:.0f} steps; does that match the statement? {shows}. Floats never decide a verdict, "
            "and the paper leaves the start area and delta open, which scale every step count"
        )
    return CheckResult(
        claim.id, variant, Verdict.UNKNOWN, "float simulation (screening)", evidence, "verify reproduce", None, {}
    )


def check_simulation_claim(claim: Claim, variant: str | None, cmd: str) -> CheckResult:
    if claim.id.startswith("sim-42"):
        r = _check_42(claim, cmd)
        return CheckResult(r.claim, variant, r.verdict, r.method, r.evidence, r.command, None, r.stats)
    return _check_nk(claim, variant, cmd)
