"""Layers point one way: algorithms (pure) <- verify. Nothing evaluates input as code."""

from __future__ import annotations

import ast
from pathlib import Path

import pytest

ROOT = Path(__file__).resolve().parent.parent
FORBIDDEN_IN_ALGORITHMS = {"verify", "hypothesis", "z3", "sympy", "numpy", "random", "tests"}


def imports(path: Path) -> set[str]:
    tree = ast.parse(path.read_text())
    out = set()
    for node in ast.walk(tree):
        if isinstance(node, ast.Import):
            out.update(a.name.split(".")[0] for a in node.names)
        elif isinstance(node, ast.ImportFrom) and node.module and node.level == 0:
            out.add(node.module.split(".")[0])
    return out


@pytest.mark.parametrize("path", sorted((ROOT / "algorithms").rglob("*.py")), ids=lambda p: p.name)
def test_algorithms_import_nothing_above_them(path):
    assert not imports(path) & FORBIDDEN_IN_ALGORITHMS


@pytest.mark.parametrize(
    "path",
    sorted((ROOT / "verify").rglob("*.py")) + sorted((ROOT / "algorithms").rglob("*.py")),
    ids=lambda p: p.name,
)
def test_no_code_evaluation(path):
    tree = ast.parse(path.read_text())
    names = {n.id for n in ast.walk(tree) if isinstance(n, ast.Name)}
    attrs = {n.attr for n in ast.walk(tree) if isinstance(n, ast.Attribute)}
    assert not names & {"eval", "exec", "compile", "sympify", "__import__"}
    assert not attrs & {"eval", "exec", "sympify", "literal_eval"}
    assert "tests" not in imports(path)
