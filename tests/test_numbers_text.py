"""The strict text grammar of numbers and its canonical printer."""

from __future__ import annotations

from fractions import Fraction

import pytest
from hypothesis import given

from algorithms.errors import NumberFormatError
from algorithms.field import MAX_NUMBER_CHARS, SQRT3, QSqrt3, format_number, parse_number
from tests.strategies import fractions, qsqrt3


@pytest.mark.parametrize(
    "text, value, canonical",
    [
        ("0", QSqrt3(0), "0"),
        ("-7", QSqrt3(-7), "-7"),
        ("2/4", QSqrt3(Fraction(1, 2)), "1/2"),
        ("sqrt(3)", SQRT3, "sqrt(3)"),
        ("-sqrt(3)", -SQRT3, "-sqrt(3)"),
        ("2*sqrt(3)", 2 * SQRT3, "2*sqrt(3)"),
        ("sqrt(3)/3", SQRT3 / 3, "1/3*sqrt(3)"),
        ("-1/3*sqrt(3)", -SQRT3 / 3, "-1/3*sqrt(3)"),
        ("1/2 + 1/6*sqrt(3)", QSqrt3(Fraction(1, 2), Fraction(1, 6)), "1/2 + 1/6*sqrt(3)"),
        ("3-2*sqrt(3)", 3 - 2 * SQRT3, "3 - 2*sqrt(3)"),
        ("  1 +sqrt( 3 )/2 ", 1 + SQRT3 / 2, "1 + 1/2*sqrt(3)"),
        ("-1 - sqrt(3)", -1 - SQRT3, "-1 - sqrt(3)"),
        ("1/2*sqrt(3)/3", SQRT3 / 6, "1/6*sqrt(3)"),
        ("4 + 0*sqrt(3)", QSqrt3(4), "4"),
    ],
)
def test_accepted_forms(text, value, canonical):
    x = parse_number(text)
    assert x == value
    assert format_number(x) == canonical


@pytest.mark.parametrize(
    "text",
    [
        "",
        " ",
        "1.5",
        "1e3",
        "0x10",
        "1/0",
        "sqrt(3)/0",
        "--1",
        "+1",
        "1 + -sqrt(3)",
        "sqrt(3) + 1",
        "sqrt(2)",
        "sqrt(3)*2",
        "2sqrt(3)",
        "1/2/3",
        "1 + 2",
        "inf",
        "nan",
        "__import__('os')",
        "__import__('os').system('true')",
        "1; 2",
        "(1)",
        "1_000",
        "\u0661",
        "1\n",
        "Rational(1, 2)",
        "3 - 2*sqrt(3) + 1",
    ],
)
def test_rejected_forms(text):
    with pytest.raises(NumberFormatError):
        parse_number(text)


@pytest.mark.parametrize("value", [1, 0.5, None, [1], {"a": 1}, b"1"])
def test_non_strings_are_rejected(value):
    with pytest.raises(NumberFormatError, match="must be a string"):
        parse_number(value)


def test_length_is_bounded():
    with pytest.raises(NumberFormatError, match="too long"):
        parse_number("1" * 100_000)
    ok = "1" * (MAX_NUMBER_CHARS // 2)
    assert format_number(parse_number(ok)) == ok


@given(qsqrt3(fractions))
def test_round_trip(x):
    text = format_number(x)
    assert parse_number(text) == x
    assert format_number(parse_number(text)) == text
