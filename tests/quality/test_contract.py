"""The robogram contract (verify/model/contract.py): order and state, refused before any verdict."""

from __future__ import annotations

import pytest

from algorithms import Point
from tests.contract_robograms import middle_of_three, remembers, to_the_centroid
from tests.test_custom import run
from verify.errors import UsageError
from verify.model.contract import check_contract, sample_observations

MIDDLE = "tests.contract_robograms:middle_of_three"
REMEMBERS = "tests.contract_robograms:remembers"
CENTROID = "tests.contract_robograms:to_the_centroid"


def test_an_order_a_reversed_list_keeps_is_still_caught():
    with pytest.raises(UsageError, match="depends on the order of the robots it sees"):
        check_contract(MIDDLE, middle_of_three, [3], MIDDLE)
    # shown one or two points it is a function of the set: the model decides what it may be shown
    assert "every order" in check_contract(MIDDLE, middle_of_three, [1, 2], MIDDLE)


def test_state_a_repeated_call_does_not_show_is_caught_by_a_fresh_interpreter():
    with pytest.raises(UsageError, match="keeps state between calls.*fresh interpreter"):
        check_contract(REMEMBERS, remembers, [1, 2], REMEMBERS)


def test_a_robogram_that_keeps_the_contract_passes_and_says_what_was_checked():
    words = check_contract(CENTROID, to_the_centroid, [1, 2, 3], CENTROID)
    assert "every order of the points seen" in words and "fresh interpreter" in words
    local = check_contract("here:centroid", lambda own, others, v=None: to_the_centroid(own, others), [2], None)
    assert "registered in this process only" in local


def test_the_sample_has_the_shapes_the_searches_use():
    sample = sample_observations([2])
    assert all(len(others) == 2 for _, others in sample)
    coordinates = [c for own, others in sample for p in (own, *others) for c in (p.x, p.y)]
    assert any(c.b for c in coordinates)  # Q(sqrt3)
    assert any(c.a.denominator > 10**6 for c in coordinates)  # large denominators
    assert any(own in others for own, others in sample)  # co-located


@pytest.mark.parametrize("robogram,why", [(MIDDLE, "depends on the order"), (REMEMBERS, "keeps state")])
def test_check_and_search_refuse_before_any_verdict(tmp_path, monkeypatch, robogram, why):
    monkeypatch.chdir(tmp_path)
    model = ["--n", "4", "--k", "1", "3"]
    for command in ("check", "search"):
        code, out, err = run(command, "generic/hull", "--algorithm", robogram, *model, "--dir", "mine")
        assert code == 2 and why in err and len(err.strip().splitlines()) == 1, (command, err)
        assert "proved" not in out and "refuted" not in out
    assert not (tmp_path / "mine").exists()


def test_point_is_the_kernel_s():
    assert Point is __import__("algorithms").Point
