"""The public API: ``verify.__all__``, docs/api.md and the examples, which run as doctests."""

from __future__ import annotations

import doctest
import inspect
import re
from pathlib import Path

import pytest

import verify
from verify.claims.replay import replay_file
from verify.pictures.notebook import notebook_html, register_formatters

ROOT = Path(__file__).resolve().parent.parent
API_DOC = ROOT / "docs" / "api.md"
FIG10 = "counterexamples/theorem-1-8e985c382cef.json"


def documented_names() -> list[str]:
    return re.findall(r"^### `([A-Za-z_]+)`", API_DOC.read_text(), flags=re.M)


def test_docs_api_lists_exactly_the_public_names():
    names = documented_names()
    assert len(names) == len(set(names)), "a name is documented twice"
    assert sorted(names) == sorted(verify.__all__)


def test_every_public_name_is_importable_and_documented_in_help():
    for name in verify.__all__:
        obj = getattr(verify, name)
        if inspect.isfunction(obj) or inspect.isclass(obj):
            assert inspect.getdoc(obj), f"{name} has no docstring"
    # help(verify) lists the groups of the API in the package docstring
    doc = inspect.getdoc(verify) or ""
    for name in verify.__all__:
        if name not in ("__version__", "CLAIMS", "Robogram"):
            assert f"`{name}`" in doc, f"{name} is not in verify's docstring"


PUBLIC_FUNCTIONS = sorted(n for n in verify.__all__ if inspect.isfunction(getattr(verify, n)))


@pytest.mark.parametrize("name", PUBLIC_FUNCTIONS)
def test_every_public_function_has_an_example_that_runs(name, monkeypatch):
    monkeypatch.chdir(ROOT)  # the examples name committed files relative to the repository
    fn = getattr(verify, name)
    [test] = doctest.DocTestFinder(recurse=False).find(fn, name, globs=dict(vars(inspect.getmodule(fn))))
    assert test.examples, f"{name}'s docstring has no example"
    runner = doctest.DocTestRunner(optionflags=doctest.ELLIPSIS)
    runner.run(test)
    assert runner.failures == 0, f"{name}'s example fails (run pytest -s to see the diff)"


@pytest.mark.parametrize("where", ["package", "docs"])
def test_the_overview_examples_run(where, monkeypatch):
    monkeypatch.chdir(ROOT)
    if where == "package":
        results = doctest.testmod(verify, optionflags=doctest.ELLIPSIS)
    else:
        results = doctest.testfile(str(API_DOC), module_relative=False, optionflags=doctest.ELLIPSIS)
    assert results.attempted > 0 and results.failed == 0


def test_a_replay_result_shows_as_the_viewer_in_an_iframe(monkeypatch):
    monkeypatch.chdir(ROOT)
    page = notebook_html(replay_file(FIG10))
    assert page.startswith("<iframe srcdoc=") and "&lt;svg" not in page[:30]
    assert "Figure 10" in page  # the viewer's title: the trace's own
    invalid = notebook_html(replay_file("README.md"))
    assert invalid.startswith("<pre>") and "INVALID" in invalid


def test_formatters_are_registered_only_inside_ipython():
    assert register_formatters() is False  # no IPython shell in the test process


def test_register_robogram_accepts_functions_and_rejects_junk():
    def stay(own, others, variant=None):
        return (own,)

    assert verify.register_robogram(stay, "tests:stay") == "tests:stay"
    [r] = verify.check("generic/hull", algorithm=stay)
    assert r.verdict is verify.Verdict.PROVED
    with pytest.raises(verify.UsageError, match="a function or"):
        verify.register_robogram(42)  # type: ignore[arg-type]
    with pytest.raises(verify.UsageError, match="built-in"):
        verify.register_robogram(stay, "gather42")
    with pytest.raises(verify.UsageError, match="generic claims"):
        verify.check("lemma-3", algorithm=stay)


def test_check_and_search_reject_unknown_names_with_one_clear_error():
    with pytest.raises(verify.UsageError, match="unknown claim 'lema-2'"):
        verify.check("lema-2")
    with pytest.raises(verify.UsageError, match="no reading 'sync'"):
        verify.check("lemma-3", reading="sync")
    with pytest.raises(verify.UsageError, match="unknown method"):
        verify.search("lemma-3", method="bfs")
    with pytest.raises(verify.UsageError, match="strictly between 0 and 1"):
        verify.search("lemma-3", method="exhaustive", stops=["3/2"])


def test_no_public_name_shadows_a_wing_or_module_of_the_package():
    package = ROOT / "verify"
    modules = {p.stem for p in package.glob("*.py")} | {p.name for p in package.iterdir() if p.is_dir()}
    assert not set(verify.__all__) & modules


def test_check_refuses_arguments_it_would_otherwise_ignore():
    def stay(own, others, variant=None):
        return (own,)

    with pytest.raises(verify.UsageError, match="model= is the model of a robogram"):
        verify.check("lemma-3", model=verify.Model("fsync", 4, (2, 2), True, None))
    with pytest.raises(verify.UsageError, match="not a reading"):
        verify.check("generic/hull", algorithm=stay, reading="ssync")
