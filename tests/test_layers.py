"""Layers point one way: algorithms (pure) <- verify, and inside verify each wing imports only
the wings below it, with no circle between modules. Nothing evaluates input as code."""

from __future__ import annotations

import ast
from pathlib import Path

import pytest

ROOT = Path(__file__).resolve().parent.parent
FORBIDDEN_IN_ALGORITHMS = {"verify", "hypothesis", "z3", "sympy", "numpy", "random", "tests"}

#: The wings of verify/, lowest first: a module may import its own wing and those before it.
WINGS = ("model", "claims", "searches", "proofs", "pictures", "experiments", "verdicts", "scale", "cli")
#: Modules at the top of verify/ that every wing may use; they import no wing.
SHARED = {"errors", "files", "installation", "processes", "project", "version"}
#: The public façade, which re-exports from the wings.
FACADE = {"__init__", "__main__"}


def imports(path: Path) -> set[str]:
    tree = ast.parse(path.read_text())
    out = set()
    for node in ast.walk(tree):
        if isinstance(node, ast.Import):
            out.update(a.name.split(".")[0] for a in node.names)
        elif isinstance(node, ast.ImportFrom) and node.module and node.level == 0:
            out.add(node.module.split(".")[0])
    return out


def module_name(package: Path, path: Path) -> str:
    parts = path.relative_to(package.parent).with_suffix("").parts
    return ".".join(parts[:-1] if parts[-1] == "__init__" else parts)


def verify_imports(package: Path, path: Path) -> set[str]:
    """The modules of ``package`` that ``path`` imports, at any depth of the file (lazy imports too)."""
    name = package.name
    known = {module_name(package, p) for p in package.rglob("*.py")}
    out = set()
    for node in ast.walk(ast.parse(path.read_text())):
        if isinstance(node, ast.Import):
            targets = [a.name for a in node.names]
        elif isinstance(node, ast.ImportFrom) and node.module and node.level == 0:
            # "from pkg.wing import module" names a module; "from pkg.wing.module import x" a name
            targets = [f"{node.module}.{a.name}" for a in node.names if f"{node.module}.{a.name}" in known]
            targets = targets or [node.module]
        else:
            continue
        out.update(t for t in targets if t == name or t.startswith(name + "."))
    return out


def wing_of(module: str) -> str:
    """The wing (or shared module, or façade) a dotted module name belongs to."""
    parts = module.split(".")
    return parts[1] if len(parts) > 1 else "__init__"


def layer_problems(package: Path) -> list[str]:
    """Every import that points up the wings or out of a shared module, and every module in a circle."""
    problems = []
    graph: dict[str, set[str]] = {}
    for path in sorted(package.rglob("*.py")):
        me = module_name(package, path)
        mine = wing_of(me)
        deps = verify_imports(package, path) - {me}
        graph[me] = deps
        for dep in sorted(deps):
            theirs = wing_of(dep)
            if mine in FACADE:
                continue
            if mine in SHARED:
                if theirs not in SHARED:
                    problems.append(f"{me} (shared) imports {dep}")
            elif mine not in WINGS:
                problems.append(f"{me} is in no wing")
            elif theirs in SHARED or theirs in WINGS and WINGS.index(theirs) <= WINGS.index(mine):
                continue
            else:
                problems.append(f"{me} ({mine}) imports {dep} ({theirs}), which is not below it")
    problems += [f"import circle: {' -> '.join(c)}" for c in circles(graph)]
    return problems


def circles(graph: dict[str, set[str]]) -> list[list[str]]:
    """One cycle per strongly connected component of more than one module (Tarjan)."""
    index: dict[str, int] = {}
    low: dict[str, int] = {}
    stack: list[str] = []
    on: set[str] = set()
    out: list[list[str]] = []

    def visit(v: str) -> None:
        index[v] = low[v] = len(index)
        stack.append(v)
        on.add(v)
        for w in sorted(graph.get(v, ())):
            # a package's __init__ is imported with its modules; only module-to-module edges count
            if w not in graph:
                continue
            if w not in index:
                visit(w)
                low[v] = min(low[v], low[w])
            elif w in on:
                low[v] = min(low[v], index[w])
        if low[v] == index[v]:
            comp = []
            while True:
                w = stack.pop()
                on.discard(w)
                comp.append(w)
                if w == v:
                    break
            if len(comp) > 1:
                out.append(sorted(comp))

    for v in sorted(graph):
        if v not in index:
            visit(v)
    return out


def test_every_wing_imports_only_the_wings_below_it_and_no_module_is_in_a_circle():
    assert layer_problems(ROOT / "verify") == []


def test_every_module_of_verify_lies_in_a_wing_or_is_shared():
    for path in (ROOT / "verify").rglob("*.py"):
        me = module_name(ROOT / "verify", path)
        assert wing_of(me) in (*WINGS, *SHARED, *FACADE), me
    assert {p.name for p in (ROOT / "verify").iterdir() if p.is_dir() and p.name != "__pycache__"} == set(WINGS)


def _plant(tmp_path: Path, files: dict[str, str]) -> Path:
    package = tmp_path / "verify"
    for rel, text in files.items():
        p = package / rel
        p.parent.mkdir(parents=True, exist_ok=True)
        p.write_text(text)
    return package


def test_a_planted_upward_import_is_found(tmp_path):
    package = _plant(
        tmp_path,
        {
            "__init__.py": "",
            "errors.py": "",
            "model/__init__.py": "",
            "model/semantics.py": "def f():\n    from verify.searches.explore import explore\n",
            "searches/__init__.py": "",
            "searches/explore.py": "from verify.model.semantics import f\nexplore = f\n",
        },
    )
    problems = layer_problems(package)
    upward = "verify.model.semantics (model) imports verify.searches.explore (searches), which is not below it"
    assert upward in problems
    assert "import circle: verify.model.semantics -> verify.searches.explore" in problems


def test_a_shared_module_that_imports_a_wing_is_found(tmp_path):
    files = {"errors.py": "from verify.model import trace\n", "model/__init__.py": "", "model/trace.py": ""}
    package = _plant(tmp_path, files)
    assert layer_problems(package) == ["verify.errors (shared) imports verify.model.trace"]


def test_a_clean_tree_has_no_problems(tmp_path):
    package = _plant(
        tmp_path,
        {
            "errors.py": "",
            "model/__init__.py": "",
            "model/a.py": "from verify.errors import X\n",
            "cli/__init__.py": "",
            "cli/main.py": "from verify.model.a import X\nfrom verify import errors\n",
        },
    )
    assert layer_problems(package) == []


@pytest.mark.parametrize("path", sorted((ROOT / "algorithms").rglob("*.py")), ids=lambda p: p.name)
def test_algorithms_import_nothing_above_them(path):
    assert not imports(path) & FORBIDDEN_IN_ALGORITHMS


@pytest.mark.parametrize(
    "path",
    sorted((ROOT / "verify").rglob("*.py")) + sorted((ROOT / "algorithms").rglob("*.py")),
    ids=lambda p: str(p.relative_to(ROOT)),
)
def test_no_code_evaluation(path):
    tree = ast.parse(path.read_text())
    names = {n.id for n in ast.walk(tree) if isinstance(n, ast.Name)}
    attrs = {n.attr for n in ast.walk(tree) if isinstance(n, ast.Attribute)}
    assert not names & {"eval", "exec", "compile", "sympify", "__import__"}
    assert not attrs & {"eval", "exec", "sympify", "literal_eval"}
    assert "tests" not in imports(path)


def test_no_module_is_over_400_lines_unless_its_docstring_says_why():
    for path in (ROOT / "verify").rglob("*.py"):
        lines = path.read_text().count("\n")
        doc = ast.get_docstring(ast.parse(path.read_text())) or ""
        assert lines <= 400 or "over 400 lines" in doc, f"{path.relative_to(ROOT)}: {lines} lines"
