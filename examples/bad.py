"""Robograms that break the contract, for the tests of ``--algorithm``."""

from algorithms import Point


def floats(own, others, variant=None):
    return (Point(0.5, 0.5),)


def raises(own, others, variant=None):
    raise ValueError("no idea where to go")
