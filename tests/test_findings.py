"""Findings are named by the canonical form of the execution: equivalent ones are saved once."""

from __future__ import annotations

import dataclasses
from pathlib import Path

import pytest

from algorithms.field import QSqrt3, exact
from algorithms.geometry import Point
from verify.claims.replay import replay_trace
from verify.model.trace_reader import read_trace
from verify.searches.findings import finding_name, save_finding

ROOT = Path(__file__).resolve().parent.parent
FILES = sorted((ROOT / "counterexamples").glob("*.json"))


@pytest.mark.parametrize("path", FILES, ids=lambda p: p.name)
def test_every_committed_finding_is_named_by_its_canonical_form(path):
    assert finding_name(read_trace(path)) == path.name


def _moved(trace, scale, dx, dy, mirror=False):
    """The same execution in another global frame (moves keep the robots' own axes: None)."""

    def f(p: Point) -> Point:
        x = -p.x if mirror else p.x
        return Point(x * scale + dx, p.y * scale + dy)

    return dataclasses.replace(trace, initial=tuple(f(p) for p in trace.initial), states=None)


def test_an_equivalent_execution_gets_the_same_name_and_is_not_saved_twice(tmp_path):
    trace = read_trace(ROOT / "counterexamples" / "theorem-1-8e985c382cef.json")
    assert all(m.frame is None for s in trace.steps for m in s.moves)
    first = save_finding(trace, tmp_path)
    other = _moved(trace, exact(3), exact(7), QSqrt3(0, 1), mirror=True)
    assert replay_trace(other).valid and other.initial != trace.initial
    assert save_finding(other, tmp_path) == first
    assert list(tmp_path.iterdir()) == [first]


def test_a_different_execution_gets_another_name():
    trace = read_trace(ROOT / "counterexamples" / "theorem-1-8e985c382cef.json")
    shorter = dataclasses.replace(trace, steps=trace.steps[:1], loop=None, expect=None, states=None)
    assert finding_name(shorter) != finding_name(trace)
    assert finding_name(dataclasses.replace(trace, claim="lemma-6")) != finding_name(trace)
