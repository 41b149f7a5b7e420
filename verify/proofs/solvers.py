"""Two independent SMT solvers behind one small interface: an SMT-LIB 2 query in, a status out.

A proof here is a list of queries, each a complete SMT-LIB 2 script (with a comment that
says which case of the proof it covers) whose ``check-sat`` must answer ``unsat``. Each
query is given to z3 and to cvc5 (its nonlinear arithmetic has a complete procedure,
``nl-cov``), each with a fresh solver; a query one of them leaves ``unknown`` is decided
by the other alone, and the verdict says so. The scripts are plain text, so anyone can
run any SMT solver on them (``verify check CLAIM --proof-dir DIR`` writes them).
"""

from __future__ import annotations

import os
import select
import signal
from collections.abc import Sequence
from dataclasses import dataclass
from typing import Any

from verify.errors import ToolkitError
from verify.processes import quiet_child

__all__ = ["SOLVERS", "Decision", "decide", "decide_all", "decide_within", "summary"]

SOLVERS = ("z3", "cvc5")


def _z3(text: str, seconds: float, rlimit: int | None = None) -> str:
    try:
        import z3
    except ImportError:  # pragma: no cover - depends on the installation
        raise ToolkitError("z3 is not installed: pip install z3-solver") from None
    solver = z3.Solver()
    if rlimit is not None:
        solver.set("rlimit", rlimit)
    else:
        solver.set("timeout", max(1, int(seconds * 1000)))
    solver.from_string(text)
    return str(solver.check())


def _cvc5(text: str, seconds: float, rlimit: int | None = None) -> str:
    try:
        import cvc5
    except ImportError:  # pragma: no cover - depends on the installation
        raise ToolkitError("cvc5 is not installed: pip install cvc5") from None
    tm = cvc5.TermManager()
    solver = cvc5.Solver(tm)
    if rlimit is not None:  # deterministic units: the same answer on any machine
        solver.setOption("rlimit-per", str(rlimit))
    else:
        solver.setOption("tlimit-per", str(max(1, int(seconds * 1000))))
    if "QF_NRA" in text:
        solver.setOption("nl-cov", "true")
    symbols = cvc5.SymbolManager(tm)
    parser = cvc5.InputParser(solver, symbols)
    parser.setStringInput(cvc5.InputLanguage.SMT_LIB_2_6, text, "query")
    answer = "unknown"
    while True:
        command = parser.nextCommand()
        if command.isNull():
            break
        out: Any = command.invoke(solver, symbols)
        if str(out).strip():
            answer = str(out).strip()
    return answer if answer in ("sat", "unsat") else "unknown"


def decide(text: str, solver: str, seconds: float = 60.0, rlimit: int | None = None) -> str:
    """``sat``, ``unsat`` or ``unknown``: one solver's answer to one SMT-LIB 2 query, within
    ``seconds`` or, when given, the solver's own deterministic resource limit ``rlimit``."""
    if solver == "z3":
        return _z3(text, seconds, rlimit)
    if solver == "cvc5":
        return _cvc5(text, seconds, rlimit)
    raise ToolkitError(f"no solver {solver!r} (solvers: {', '.join(SOLVERS)})")


def decide_within(text: str, solver: str, seconds: float, rlimit: int | None = None) -> str:
    """:func:`decide` in a forked child process killed after ``seconds``: a solver may run
    past its own limits (cvc5's nonlinear procedure can ignore its resource limit), and an
    answer not given in time is ``unknown``. Without ``os.fork``, in this process."""
    if not hasattr(os, "fork"):  # pragma: no cover - depends on the platform
        return decide(text, solver, seconds, rlimit)
    read, write = os.pipe()
    pid = os.fork()
    if pid == 0:  # the child: answer, then leave without running any cleanup of the parent's
        try:
            quiet_child()
            os.close(read)
            os.write(write, decide(text, solver, seconds, rlimit).encode())
        finally:
            os._exit(0)
    os.close(write)
    answer = ""
    try:
        ready, _, _ = select.select([read], [], [], seconds)
        if ready:
            answer = os.read(read, 16).decode()
    finally:
        os.close(read)
        if not answer:
            os.kill(pid, signal.SIGKILL)
        os.waitpid(pid, 0)
    return answer if answer in ("sat", "unsat") else "unknown"


@dataclass(frozen=True, slots=True)
class Decision:
    """Both solvers' answers to one query."""

    answers: dict[str, str]

    @property
    def unsat(self) -> bool:
        """Decided unsat by some solver and sat by none."""
        values = set(self.answers.values())
        return "unsat" in values and "sat" not in values

    @property
    def by(self) -> list[str]:
        return [s for s, a in self.answers.items() if a == "unsat"]


def decide_all(texts: Sequence[str], seconds: float = 60.0) -> list[Decision]:
    """Every query by every solver (a fresh solver each time)."""
    return [Decision({s: decide(t, s, seconds) for s in SOLVERS}) for t in texts]


def summary(decisions: Sequence[Decision]) -> str:
    """In words: how many queries each solver decided unsat, and which only one decided."""
    n = len(decisions)
    parts = [f"{s} {sum(d.answers[s] == 'unsat' for d in decisions)} of {n} unsat" for s in SOLVERS]
    alone = {s: [k + 1 for k, d in enumerate(decisions) if d.unsat and d.by == [s]] for s in SOLVERS}
    for s, ks in alone.items():
        if ks:
            parts.append(f"queries {', '.join(map(str, ks))} decided by {s} alone")
    return "; ".join(parts)
