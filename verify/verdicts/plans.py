"""The plans of ``verify search`` and ``verify check``: the lasso search's budget, and stop fractions."""

from __future__ import annotations

import dataclasses
from collections.abc import Sequence
from fractions import Fraction

from algorithms.field import NumberFormatError, QSqrt3, exact, parse_number
from verify.errors import UsageError
from verify.verdicts.lasso import CHECK_PLAN, LassoPlan

__all__ = ["search_plan", "stop_fractions"]


def search_plan(budget: float, **given: object) -> LassoPlan:
    """The lasso search of ``verify search``: the check's plan with cvc5 on z3's unknowns
    (300,000 units), no bound on z3's work but the queries', and ``budget`` seconds at
    most; ``given``: LassoPlan fields or LassoBudget fields to change."""
    fields = {f.name for f in dataclasses.fields(LassoPlan)}
    base = dataclasses.replace(
        CHECK_PLAN.budget, cvc5_rlimit=300_000, max_queries=100_000, max_work=None, guard_seconds=120.0, seconds=budget
    )
    spent = dataclasses.replace(base, **{k: v for k, v in given.items() if k not in fields})  # type: ignore[arg-type]
    return dataclasses.replace(CHECK_PLAN, budget=spent, **{k: v for k, v in given.items() if k in fields})  # type: ignore[arg-type]


def stop_fractions(stops: Sequence[str | int | Fraction | QSqrt3]) -> tuple[QSqrt3, ...]:
    """Stop fractions strictly between 0 and 1, each once, largest first (numbers as text are
    parsed by the strict grammar of trace files)."""
    out = set()
    for s in stops:
        try:
            f = parse_number(s.strip()) if isinstance(s, str) else exact(s)
        except (NumberFormatError, TypeError) as e:
            raise UsageError(f"a stop fraction is a number such as 1/2, got {s!r} ({e})") from None
        if not exact(0) < f < exact(1):
            raise UsageError(f"stop fractions lie strictly between 0 and 1, got {s!r}")
        out.add(f)
    return tuple(sorted(out, reverse=True))
