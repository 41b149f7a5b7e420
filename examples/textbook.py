"""Textbook robograms for the gallery of docs/examples.md.

Each takes what a robot sees, in its own frame (its position ``own`` and the distinct other
positions ``others``), and returns the tuple of destinations it may take, in the same frame.
"""

from __future__ import annotations

from collections.abc import Sequence

from algorithms import Point
from algorithms.geometry import midpoint


def to_midpoint(own: Point, others: Sequence[Point], variant: str | None = None) -> tuple[Point, ...]:
    """Rendezvous of two robots: go to the midpoint of yourself and the other robot (the
    nearest point of the lowest-leftmost of several, so that the rule is a function of what
    is seen)."""
    if not others:
        return (own,)
    other = min(others, key=lambda p: ((p.x - own.x) ** 2 + (p.y - own.y) ** 2, p.y, p.x))
    return (midpoint(own, other),)


def go_down(own: Point, others: Sequence[Point], variant: str | None = None) -> tuple[Point, ...]:
    """Rendezvous that trusts the y axis: go to the other robot if it is lower than you, stay
    if it is higher, meet it half way if it is level (the lowest of several, then the
    leftmost)."""
    if not others:
        return (own,)
    other = min(others, key=lambda p: (p.y, p.x))
    if other.y < own.y:
        return (other,)
    if other.y > own.y:
        return (own,)
    return (midpoint(own, other),)
