"""A finding replayed once more in a fresh process, before it is cited.

``verify replay --json FILE`` runs in a new Python interpreter that shares nothing with this
one but the import path: no module state, no robogram that remembers earlier calls, no
registration made here. A search's finding (:func:`verify.verdicts.evidence.confirm`) and a
synthesized lasso (:mod:`verify.verdicts.lasso`) are cited only if that process agrees.
"""

from __future__ import annotations

import json
import subprocess
import sys
from pathlib import Path

from verify.claims.breaks import EVENTUAL
from verify.claims.registry import USER_CLAIMS
from verify.model.contract import importable
from verify.processes import fresh_environment

__all__ = ["fresh_replay"]

#: A guard against a hung process only: a one-file replay takes a second or two.
GUARD = 600


def fresh_replay(path: Path, claim: str, algorithm: str | None = None) -> tuple[bool | None, str]:
    """``verify replay --json FILE`` in a fresh Python process: True if the file is valid,
    its loop (if it has one) valid (and never gathering, for a claim of the "eventually"
    family), and ``claim`` among what it breaks;
    False, and why, otherwise; None when the robogram cannot be loaded in another process
    (a function registered in this one under a name that is no importable ``module:function``)."""
    cmd = [sys.executable, "-m", "verify", "replay", "--json", str(path)]
    if algorithm is not None:
        if ":" not in algorithm or not importable(algorithm):
            return None, f"the robogram {algorithm} is registered in this process only"
        cmd += ["--algorithm", algorithm]
    if claim in USER_CLAIMS:
        cmd += ["--claim", claim]
    env = fresh_environment()
    try:
        done = subprocess.run(cmd, capture_output=True, text=True, env=env, timeout=GUARD, check=False)
    except (OSError, subprocess.TimeoutExpired) as e:
        return False, f"the fresh replay did not finish ({type(e).__name__})"
    lines = [ln for ln in done.stdout.splitlines() if ln.strip()]
    if not lines:
        why = (done.stderr.strip().splitlines() or [f"exit code {done.returncode}"])[-1]
        if algorithm is not None and "import" in why:
            return None, why
        return False, why
    try:
        data = json.loads(lines[-1])
    except json.JSONDecodeError:
        return False, f"the fresh replay printed no JSON result: {lines[-1][:200]}"
    loop = data.get("loop")
    broken = {v.get("claim") for v in data.get("violations", [])}
    if not data.get("valid"):
        return False, f"invalid in a fresh process: {data.get('error')}"
    if loop is not None and not loop.get("valid"):
        return False, "the loop is not valid in a fresh process"
    if loop is not None and claim in EVENTUAL and not loop.get("never_gathers"):
        return False, "the loop is not a never-gathering loop in a fresh process"
    if claim not in broken:
        return False, f"in a fresh process the file does not break {claim}"
    return True, "replayed again in a fresh process"
