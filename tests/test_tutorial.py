"""The tutorial notebook runs from start to end, and replay results and executions display as the viewer."""

from __future__ import annotations

from pathlib import Path

import pytest

nbformat = pytest.importorskip("nbformat")
nbclient = pytest.importorskip("nbclient")

ROOT = Path(__file__).resolve().parent.parent
NOTEBOOK = ROOT / "docs" / "tutorial.ipynb"


def test_the_tutorial_runs_and_shows_executions_inline():
    nb = nbformat.read(NOTEBOOK, as_version=4)
    assert all(not c.get("outputs") for c in nb.cells if c.cell_type == "code"), "commit the notebook without outputs"
    where = {"metadata": {"path": str(ROOT / "docs")}}  # Jupyter runs a notebook in its own folder
    nbclient.NotebookClient(nb, timeout=300, kernel_name="python3", resources=where).execute()
    outputs = [o for c in nb.cells if c.cell_type == "code" for o in c.outputs]
    assert not [o for o in outputs if o.output_type == "error"]
    shown = {c.source.strip(): c.outputs for c in nb.cells if c.cell_type == "code"}
    for cell in ("result", "verify.show(run)"):
        [out] = shown[cell]
        page = out["data"]["text/html"]
        assert page.startswith("<iframe srcdoc=") and "&lt;svg id=&quot;view&quot;" in page
