"""What ``import verify`` and the light commands load: no search engine or solver they do not
use (a structural check of the imports, in a fresh interpreter; benchmarks/bench_start.py
measures the time)."""

from __future__ import annotations

import importlib
import json
import os
import subprocess
import sys
import textwrap
from pathlib import Path

import pytest

import verify

ROOT = Path(__file__).resolve().parent.parent
FIG10 = ROOT / "counterexamples" / "theorem-1-8e985c382cef.json"
#: What only the searches and proofs need (Hypothesis and the SMT solvers).
HEAVY = ("hypothesis", "z3", "cvc5")


def loaded_after(code: str) -> dict[str, object]:
    """Run ``code`` in a fresh interpreter; which of HEAVY it left in ``sys.modules``, and
    what it printed to ``result``."""
    script = textwrap.dedent(
        f"""
        import io, json, sys
        result = None
        {textwrap.indent(textwrap.dedent(code), "        ").strip()}
        heavy = sorted(m for m in sys.modules if m.split(".")[0] in {HEAVY!r})
        print(json.dumps({{"heavy": sorted({{m.split(".")[0] for m in heavy}}), "result": result}}))
        """
    )
    env = {**os.environ, "PYTHONPATH": str(ROOT)}
    done = subprocess.run(
        [sys.executable, "-c", script], cwd=ROOT, capture_output=True, text=True, timeout=120, env=env, check=False
    )
    assert done.returncode == 0, done.stderr
    return json.loads(done.stdout.strip().splitlines()[-1])


@pytest.mark.parametrize(
    "argv",
    [["--version"], ["--help"], ["list"], ["replay", str(FIG10)], ["replay", "--json", str(FIG10)]],
    ids=["version", "help", "list", "replay", "replay-json"],
)
def test_the_light_commands_load_no_search_engine_or_solver(argv):
    out = loaded_after(
        f"""
        from verify.cli.main import main
        result = main({argv!r}, io.StringIO(), io.StringIO())
        """
    )
    assert out == {"heavy": [], "result": 0}


def test_import_verify_loads_nothing_until_a_name_is_used():
    out = loaded_after(
        """
        import verify
        before = sorted(m for m in sys.modules if m.startswith("verify."))
        trace = verify.load_trace("counterexamples/theorem-1-8e985c382cef.json")
        result = [before, verify.replay(trace).valid]
        """
    )
    before, valid = out["result"]
    assert before == [] and valid is True and out["heavy"] == []


def test_a_search_command_still_gets_its_engine():
    """The other side: asking for verify.check loads what it needs, on first use."""
    out = loaded_after(
        """
        import verify
        result = verify.check.__module__
        """
    )
    assert out["result"] == "verify.verdicts.every_reading" and "hypothesis" in out["heavy"]


def test_every_public_name_has_one_home_and_is_importable_from_it():
    names = set(verify.__all__)
    assert set(verify._HOME) == names
    for name, home in verify._HOME.items():
        assert getattr(verify, name) is getattr(importlib.import_module(home), name)
    assert set(verify.__all__) <= set(dir(verify))
    with pytest.raises(AttributeError, match="has no attribute 'no_such_name'"):
        verify.no_such_name  # noqa: B018
