"""The solver process of the lasso synthesis: one query in, one answer and model out.

:mod:`verify.proofs.lasso_synthesis` builds each query as SMT-LIB 2 text (declarations
and assertions) and asks :class:`SolverChild`, which keeps one child process running this
file as a script (it imports only z3 and cvc5, never the toolkit) and talks to it by one
JSON line each way. Each query gets fresh solvers in the child:

1. z3's complete procedure for nonlinear real arithmetic (the ``qfnra`` tactic, nlsat)
   within ``z3_rlimit`` in all, first without the query's disequalities (the ones the
   request lists as ``soft``: nlsat finds them hard, and a weaker query that is unsat
   settles it), then with those the last model broke added, until a model meets them all;
2. if z3 answers unknown, cvc5 (``nl-cov``) within ``cvc5_rlimit``, asked by a request
   of its own with a short guard of its own.

Both limits count the solvers' own steps, not seconds, so one query gets one answer on
any machine. The parent also keeps a wall-clock guard per query (cvc5 can run past its
limit on a hard query): a child that has not answered by then is killed and restarted,
and the query counts as ``killed`` (unknown), which the synthesis reports apart.

A model comes back as plain data per requested variable: ``["q", p, q]`` for the rational
p/q, ``["z3-root", coefficients, index]`` for z3's index-th real root (1-based) of an
integer polynomial (constant term first), ``["cvc5-root", coefficients, lo, hi]`` for
cvc5's root of a rational polynomial in an interval. Nothing here is trusted: the parent
turns these into exact numbers (:mod:`verify.proofs.lasso_values`) and replays what it
builds from them.
"""

from __future__ import annotations

import json
import os
import select
import subprocess
import sys
from dataclasses import dataclass, field
from fractions import Fraction
from typing import Any

__all__ = ["Answer", "SolverChild"]


# -- the child ----------------------------------------------------------------------
def _z3_values(z3: Any, model: Any, names: list[str]) -> dict[str, list[Any]]:
    out: dict[str, list[Any]] = {}
    for name in names:
        v = model.evaluate(z3.Real(name), model_completion=True)
        if z3.is_rational_value(v):
            out[name] = ["q", str(v.numerator_as_long()), str(v.denominator_as_long())]
        elif z3.is_algebraic_value(v):
            out[name] = ["z3-root", [str(c) for c in v.poly()], v.index()]
        else:  # pragma: no cover - z3 gives rationals or algebraic numbers for reals
            out[name] = ["?", str(v)]
    return out


_TACTIC: list[Any] = []


def _fresh_solver(z3: Any, rlimit: int) -> Any:
    """A fresh solver of z3's tactic for nonlinear real arithmetic (nlsat, complete), the
    tactic built once (building it per query costs more than most queries)."""
    if not _TACTIC:
        _TACTIC.append(z3.Tactic("qfnra"))
    solver = _TACTIC[0].solver()
    solver.set("rlimit", rlimit)
    return solver


def _rlimit_count(z3: Any, solver: Any) -> int:
    stats = solver.statistics()
    return int(stats.get_key_value("rlimit count")) if "rlimit count" in list(stats.keys()) else 0


def _solve_z3(text: str, soft: set[int], names: list[str], rlimit: int) -> tuple[str, dict[str, list[Any]] | None, int]:
    """nlsat on the query without its disequalities, then with those the last model broke
    added, until a model meets them all or the query is unsat: nlsat finds the
    disequalities hard, and usually only a few of them matter. The resource limit bounds
    the whole loop (each check gets what the earlier ones left); the work returned is what
    the checks used, in z3's resource units."""
    import z3

    assertions = list(z3.parse_smt2_string(text))
    active = [a for i, a in enumerate(assertions) if i not in soft]
    waiting = [assertions[i] for i in sorted(soft)]
    left = rlimit
    while left > 0:
        solver = _fresh_solver(z3, left)
        solver.add(*active)
        before = _rlimit_count(z3, solver)  # z3's count is the process's, so take the difference
        answer = solver.check()
        left -= max(1, _rlimit_count(z3, solver) - before)
        if answer != z3.sat:
            return ("unsat" if answer == z3.unsat else "unknown"), None, rlimit - left
        m = solver.model()
        broken = [a for a in waiting if not z3.is_true(m.evaluate(a, model_completion=True))]
        if not broken:
            return "sat", _z3_values(z3, m, names), rlimit - left
        active += broken
        waiting = [a for a in waiting if not any(a is b for b in broken)]
    return "unknown", None, rlimit


def _sexpr(text: str) -> Any:
    """A parsed s-expression: nested lists of atoms."""
    tokens = text.replace("(", " ( ").replace(")", " ) ").split()
    stack: list[list[Any]] = [[]]
    for tok in tokens:
        if tok == "(":
            stack.append([])
        elif tok == ")":
            done = stack.pop()
            stack[-1].append(done)
        else:
            stack[-1].append(tok)
    return stack[0][0]


def _poly_of(term: Any, var: str, env: dict[str, list[Fraction]] | None = None) -> list[Fraction]:
    """A cvc5 polynomial term in one variable as coefficients (constant first)."""
    env = env or {}

    def add(a: list[Fraction], b: list[Fraction]) -> list[Fraction]:
        n = max(len(a), len(b))
        return [(a[i] if i < len(a) else 0) + (b[i] if i < len(b) else 0) for i in range(n)]  # type: ignore[misc]

    def mul(a: list[Fraction], b: list[Fraction]) -> list[Fraction]:
        out = [Fraction(0)] * (len(a) + len(b) - 1)
        for i, x in enumerate(a):
            for j, y in enumerate(b):
                out[i + j] += x * y
        return out

    if isinstance(term, str):
        if term == var:
            return [Fraction(0), Fraction(1)]
        if term in env:
            return env[term]
        return [Fraction(term)]
    head, *args = term
    if head == "let":
        inner = dict(env)
        for name, value in args[0]:
            inner[name] = _poly_of(value, var, env)
        return _poly_of(args[1], var, inner)
    parts = [_poly_of(a, var, env) for a in args]
    if head == "+":
        total = [Fraction(0)]
        for p in parts:
            total = add(total, p)
        return total
    if head == "*":
        total = [Fraction(1)]
        for p in parts:
            total = mul(total, p)
        return total
    if head == "-":
        if len(parts) == 1:
            return [-c for c in parts[0]]
        return add(parts[0], [-c for c in parts[1]])
    if head == "/":
        (a,), (b,) = parts
        return [a / b]
    raise ValueError(f"unexpected operator {head!r} in a cvc5 polynomial")  # pragma: no cover


def _solve_cvc5(text: str, names: list[str], rlimit: int) -> tuple[str, dict[str, list[Any]] | None]:
    import cvc5

    tm = cvc5.TermManager()
    solver = cvc5.Solver(tm)
    solver.setOption("produce-models", "true")
    solver.setOption("nl-cov", "true")
    solver.setOption("rlimit-per", str(rlimit))
    symbols = cvc5.SymbolManager(tm)
    parser = cvc5.InputParser(solver, symbols)
    script = "(set-logic QF_NRA)\n" + text + "\n(check-sat)\n"
    parser.setStringInput(cvc5.InputLanguage.SMT_LIB_2_6, script, "query")
    answer = "unknown"
    while True:
        command = parser.nextCommand()
        if command.isNull():
            break
        out = str(command.invoke(solver, symbols)).strip()
        if out:
            answer = out
    if answer != "sat":
        return ("unsat" if answer == "unsat" else "unknown"), None
    declared = {str(t): t for t in symbols.getDeclaredTerms()}
    values: dict[str, list[Any]] = {}
    z = tm.mkVar(tm.getRealSort(), "lasso_z")
    for name in names:
        if name not in declared:
            values[name] = ["q", "0", "1"]  # a variable the query does not constrain
            continue
        v = solver.getValue(declared[name])
        if v.isRealValue():
            q = Fraction(v.getRealValue())
            values[name] = ["q", str(q.numerator), str(q.denominator)]
        elif v.isRealAlgebraicNumber():
            coeffs = _poly_of(_sexpr(str(v.getRealAlgebraicNumberDefiningPolynomial(z))), "lasso_z")
            lo = Fraction(v.getRealAlgebraicNumberLowerBound().getRealValue())
            hi = Fraction(v.getRealAlgebraicNumberUpperBound().getRealValue())
            values[name] = ["cvc5-root", [str(c) for c in coeffs], str(lo), str(hi)]
        else:  # pragma: no cover
            values[name] = ["?", str(v)]
    return "sat", values


def answer_request(request: dict[str, Any]) -> dict[str, Any]:
    """Decide one request (see the module text) with the solver it names."""
    text, names = request["smt2"], request["names"]
    work = 0
    if request["solver"] == "z3":
        status, values, work = _solve_z3(text, set(request.get("soft", ())), names, int(request["rlimit"]))
    else:
        status, values = _solve_cvc5(text, names, int(request["rlimit"]))
    return {"status": status, "by": request["solver"] if status != "unknown" else None, "values": values, "work": work}


def _die_with_parent() -> None:  # pragma: no cover - runs in the child process
    """Ask Linux to end this process when its parent ends (a solver deep in a query does
    not read its closed input); elsewhere the closed input ends it after the query."""
    try:
        import ctypes
        import signal

        ctypes.CDLL(None, use_errno=True).prctl(1, signal.SIGKILL)  # PR_SET_PDEATHSIG
    except (OSError, AttributeError):
        pass


def main() -> None:  # pragma: no cover - runs in the child process
    import signal

    # a script of its own (no import of the toolkit): verify.processes.quiet_child, inline
    signal.signal(signal.SIGINT, signal.SIG_IGN)  # Ctrl-C is the parent's; it stops us
    signal.signal(signal.SIGPIPE, signal.SIG_DFL)  # a parent gone: end without a traceback
    _die_with_parent()
    for line in sys.stdin:
        if not line.strip():
            continue
        try:
            reply = answer_request(json.loads(line))
        except Exception as e:  # reported to the parent, which counts it as unknown
            reply = {"status": "unknown", "by": None, "values": None, "error": f"{type(e).__name__}: {e}"}
        sys.stdout.write(json.dumps(reply) + "\n")
        sys.stdout.flush()


# -- the parent's side --------------------------------------------------------------
@dataclass(frozen=True, slots=True)
class Answer:
    """One query's outcome: sat, unsat, unknown or killed (the guard fired)."""

    status: str
    by: str | None = None
    values: dict[str, list[Any]] | None = None
    error: str | None = None
    #: z3's resource units spent on the query (deterministic)
    work: int = 0


@dataclass
class SolverChild:
    """A child process answering queries one at a time (restarted after a kill): z3
    within ``z3_rlimit``, then, on z3's unknown, cvc5 within ``cvc5_rlimit`` (0: never).
    ``guard_seconds`` and ``cvc5_guard_seconds`` bound the wall-clock time of each."""

    z3_rlimit: int
    cvc5_rlimit: int
    guard_seconds: float
    cvc5_guard_seconds: float = 2.0
    _proc: subprocess.Popen[str] | None = field(default=None, repr=False)

    def _start(self) -> subprocess.Popen[str]:
        if self._proc is None or self._proc.poll() is not None:
            self._proc = subprocess.Popen(
                [sys.executable, os.path.abspath(__file__)],
                stdin=subprocess.PIPE,
                stdout=subprocess.PIPE,
                text=True,
                bufsize=1,
                env=dict(os.environ, PYTHONHASHSEED="0"),
            )
        return self._proc

    def ask(self, smt2: str, soft: list[int], names: list[str]) -> Answer:
        """z3's answer, or cvc5's where z3 has none."""
        answer = self._ask("z3", smt2, soft, names, self.z3_rlimit, self.guard_seconds)
        if answer.status in ("unknown", "killed") and self.cvc5_rlimit:
            second = self._ask("cvc5", smt2, soft, names, self.cvc5_rlimit, self.cvc5_guard_seconds)
            if second.status in ("sat", "unsat") or answer.status != "killed":
                return Answer(second.status, second.by, second.values, second.error, answer.work)
        return answer

    def _ask(self, solver: str, smt2: str, soft: list[int], names: list[str], rlimit: int, guard: float) -> Answer:
        proc = self._start()
        request = {"solver": solver, "smt2": smt2, "soft": soft, "names": names, "rlimit": rlimit}
        assert proc.stdin is not None and proc.stdout is not None
        try:
            proc.stdin.write(json.dumps(request) + "\n")
            proc.stdin.flush()
        except BrokenPipeError:  # pragma: no cover - the child died between queries
            self.close()
            return Answer("killed", error="the solver process died")
        ready, _, _ = select.select([proc.stdout], [], [], guard)
        line = proc.stdout.readline() if ready else ""
        if not line:
            self.close()
            return Answer("killed", error=f"{solver} gave no answer within the guard of {guard} s")
        reply = json.loads(line)
        return Answer(reply["status"], reply.get("by"), reply.get("values"), reply.get("error"), reply.get("work", 0))

    def close(self) -> None:
        """End the child process (this object's own, by its handle)."""
        if self._proc is not None:
            if self._proc.poll() is None:
                self._proc.kill()
            self._proc.wait()
            for stream in (self._proc.stdin, self._proc.stdout):
                if stream is not None:
                    stream.close()
            self._proc = None

    def __enter__(self) -> SolverChild:
        return self

    def __exit__(self, *exc: object) -> None:
        self.close()


if __name__ == "__main__":  # pragma: no cover
    main()
