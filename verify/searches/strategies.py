"""Hypothesis strategies for exact configurations and whole executions.

Public, so that users' own property tests can draw the same degenerate cases the search
uses: lattice points of Q(sqrt3), equilateral, isosceles, 120-degree, 30-60-90 and
Pythagorean (3-4-5, 5-12-13, 8-15-17) triangles with centroids or rectangles, collinear
sets, co-located robots, and plain rational points; and, given ``constants`` (exact
numbers such as ``sqrt(2)``), points with coordinates in their field. An execution
strategy draws every adversary choice (views, each robot's frame from the model's frame
group, stops, among them the stop at exactly delta travelled, choices, and under ASYNC
which robot acts next) from the data, so Hypothesis shrinks a failing execution to few
robots, few steps, the global axes and small coordinates.

>>> from hypothesis import given
>>> from verify.strategies import configurations
>>> @given(configurations(n=4))
... def test_four_robots(config):
...     assert len(config) == 4
"""

from __future__ import annotations

from collections.abc import Sequence
from fractions import Fraction
from typing import Any

from hypothesis import strategies as st

from algorithms.field import SQRT3, QSqrt3, exact
from algorithms.geometry import Point, Similarity
from algorithms.registry import get_algorithm
from verify.model.asynchrony import ZERO, AsyncState, Cycle, End, Look, MoveTo, apply_event, initial_state, may_end
from verify.model.generators import PYTHAGOREAN
from verify.model.model import Model
from verify.model.semantics import ONE, ORIGIN, Move, Step, look, to_global
from verify.model.trace import Trace
from verify.model.views import legal_views
from verify.searches.choices import adjoins, delta_stop, in_q_sqrt3

__all__ = [
    "FRAMES",
    "async_executions",
    "configurations",
    "executions",
    "exact_numbers",
    "frames",
    "lattice_points",
    "points",
    "similarities",
]

_small = st.fractions(min_value=-12, max_value=12, max_denominator=4)


def exact_numbers(rational_only: bool = False, constants: Sequence[object] = ()) -> st.SearchStrategy[QSqrt3]:
    """Elements a + b*sqrt3 of Q(sqrt3) with small rational parts (b = 0 if asked); with
    ``constants``, also a + b*c for each constant c (QSqrt3 or Algebraic values)."""
    if rational_only:
        base = _small.map(exact)
    else:
        base = st.builds(lambda a, b: exact(a) + exact(b) * SQRT3, _small, st.one_of(st.just(Fraction(0)), _small))
    if not constants:
        return base
    mixed = st.builds(lambda a, b, c: exact(a) + b * c, _small, _small.filter(bool), st.sampled_from(list(constants)))
    return st.one_of(base, mixed)


def lattice_points(span: int = 5) -> st.SearchStrategy[Point]:
    """Points of the triangular lattice i*(1, 0) + j*(1/2, sqrt3/2)."""
    return st.builds(
        lambda i, j: Point(exact(i) + exact(j) / 2, SQRT3 * j / 2),
        st.integers(-span, span),
        st.integers(-span, span),
    )


def points(constants: Sequence[object] = ()) -> st.SearchStrategy[Point]:
    """Lattice points, rational points and points with sqrt3 coordinates; with
    ``constants``, also points with coordinates a + b*c in their field."""
    options = [
        lattice_points(),
        st.builds(Point, exact_numbers(True), exact_numbers(True)),
        st.builds(Point, exact_numbers(), exact_numbers()),
    ]
    if constants:
        options.append(st.builds(Point, exact_numbers(True, constants), exact_numbers(True, constants)))
    return st.one_of(*options)


def _linear(y_axis: bool) -> st.SearchStrategy[Similarity]:
    """The linear part of a similarity: a 30-degree or Pythagorean rotation, maybe
    mirrored, scaled; with ``y_axis``, a positive scale, maybe mirrored in x."""
    scale = st.fractions(min_value=Fraction(1, 8), max_value=8, max_denominator=8).map(exact)
    if y_axis:
        return st.builds(lambda s, mirror: Similarity.linear(-s if mirror else s, 0, mirror), scale, st.booleans())

    def build(k: int, pyth: tuple[int, int, int] | None, s: QSqrt3, mirror: bool) -> Similarity:
        if pyth is None:
            r = Similarity.rotation(k)
            ma, mb = r.ma, r.mb
        else:
            a, b, c = pyth
            ma, mb = exact(Fraction(a, c)), exact(Fraction(b, c))
        return Similarity.linear(ma * s, mb * s, mirror)

    return st.builds(
        build,
        st.integers(0, 11),
        st.none() | st.sampled_from([(3, 4, 5), (5, 12, 13), (-8, 15, 17)]),
        scale,
        st.booleans(),
    )


def similarities(y_axis: bool = False) -> st.SearchStrategy[Similarity]:
    """Exact similarities: 30-degree or Pythagorean rotations, mirrors, scalings, translations.
    With ``y_axis``, only those keeping the y direction (positive scale, x mirror)."""
    return st.builds(lambda m, t: Similarity(m.ma, m.mb, m.mirror, t.x, t.y), _linear(y_axis), points())


#: The frames a drawn robot may be given besides the global axes (the linear part; the
#: origin is the robot's own position): mirrors, rotations by 30, 90 and 180 degrees and by
#: the Pythagorean angle of 3-4-5, scalings, and mirrored ones; each kept where the model's
#: agreement admits it. Small exact entries keep the numbers a robot computes with small
#: (frames drawn with scales of up to 8 and their denominators made the search three times
#: slower on Algorithm 1).
FRAMES: tuple[Similarity, ...] = (
    Similarity.reflection(),
    Similarity.rotation(3),
    Similarity.linear(-1, 0, True),  # the mirror in x
    Similarity.linear(3, 4),  # the 3-4-5 rotation, scaled by 5
    Similarity.rotation(1),
    Similarity.linear(2, 0),
    Similarity.linear(Fraction(-1, 3), 0, True),  # mirrored in x, scaled by 1/3
    Similarity.linear(-4, 3, True),
    Similarity.rotation(6),
    Similarity.linear(SQRT3 / 2, Fraction(-1, 2), True),
)


def frames(model: Model) -> st.SearchStrategy[Similarity | None]:
    """A robot's frame under ``model``: the global axes (None, to which Hypothesis shrinks),
    or one of :data:`FRAMES` that the model's agreement admits (any, with no agreement;
    under ``y-axis`` agreement a positive scale, maybe mirrored in x)."""
    return st.one_of(st.none(), st.sampled_from([f for f in FRAMES if model.admits_frame(f)]))


_SHAPES = (
    "free",
    "lattice",
    "collinear",
    "equilateral+centre",
    "isosceles",
    "120-degree",
    "co-located",
    "pythagorean",
    "30-60-90",
)


def _right_triangle(draw: Any, a: QSqrt3, b: QSqrt3) -> list[Point]:
    """A right triangle with legs a and b (right angle at the origin), and maybe the
    fourth corner of its rectangle (every three of whose corners are such a triangle)."""
    base = [Point(exact(0), exact(0)), Point(a, exact(0)), Point(exact(0), b)]
    if draw(st.booleans()):
        base.append(Point(a, b))
    return base


@st.composite
def configurations(
    draw: Any, n: int = 4, y_axis: bool = False, shapes: tuple[str, ...] = _SHAPES, constants: Sequence[object] = ()
) -> tuple[Point, ...]:
    """n labelled robots in a degenerate-biased shape, placed by a random exact similarity;
    free points also in the field of ``constants``, if given."""
    shape = draw(st.sampled_from(shapes))
    if shape == "lattice":
        base = draw(st.lists(lattice_points(), min_size=n, max_size=n))
    elif shape == "collinear":
        xs = draw(st.lists(exact_numbers(True, constants), min_size=n, max_size=n))
        base = [Point(x, exact(0)) for x in xs]
    elif shape == "equilateral+centre":
        base = [
            Point(exact(0), exact(0)),
            Point(exact(2), exact(0)),
            Point(exact(1), SQRT3),
            Point(exact(1), SQRT3 / 3),
        ]
    elif shape == "isosceles":
        h = draw(exact_numbers(True).filter(bool))
        base = [Point(exact(0), h), Point(exact(-1), exact(0)), Point(exact(1), exact(0))]
    elif shape == "120-degree":
        base = [Point(exact(0), exact(1)), Point(-SQRT3, exact(0)), Point(SQRT3, exact(0))]
    elif shape == "pythagorean":
        a, b, _ = draw(st.sampled_from(PYTHAGOREAN))
        base = _right_triangle(draw, exact(a), exact(b))
    elif shape == "30-60-90":  # legs 1 and sqrt3, hypotenuse 2
        base = _right_triangle(draw, SQRT3, exact(1))
    elif shape == "co-located":
        p = draw(points(constants))
        base = [p, p]
    else:
        base = draw(st.lists(points(constants), min_size=n, max_size=n))
    while len(base) < n:
        base.append(draw(st.one_of(points(constants), st.sampled_from(base))))
    s = draw(similarities(y_axis))
    return tuple(draw(st.permutations([s.apply(p) for p in base[:n]])))


#: The fractions of the way a drawn non-rigid move may stop at, the destination first (to
#: which Hypothesis shrinks).
_STOPS = (ONE, exact(Fraction(1, 2)), exact(Fraction(1, 4)), exact(Fraction(3, 4)))


def _stop(draw: Any, own: Point, dest: Point, model: Model, at_delta: bool) -> QSqrt3:
    """Where a move stops: with ``at_delta``, at exactly delta travelled
    (:func:`verify.searches.choices.delta_stop`) when that is short of the destination;
    else its destination or a fraction of the way that travels at least delta."""
    if model.rigid:
        return ONE
    at = delta_stop(own, dest, model) if at_delta else None
    if at is not None:
        return at
    lam = draw(st.sampled_from(_STOPS))
    dx, dy = dest.x - own.x, dest.y - own.y
    delta = model.delta
    assert delta is not None
    return lam if lam * lam * (dx * dx + dy * dy) >= delta * delta else ONE


@st.composite
def executions(
    draw: Any,
    algorithm: str,
    model: Model,
    variant: str | None = None,
    max_rounds: int = 8,
    initial: st.SearchStrategy[tuple[Point, ...]] | None = None,
) -> Trace:
    """A round-based (FSYNC or SSYNC) execution with every adversary choice drawn; under a
    non-rigid model one robot of one round (drawn, or none, to which Hypothesis shrinks) may
    stop at exactly delta travelled, from a configuration in Q(sqrt3): such a stop adjoins a
    square root, and an execution adjoins one at most (several would make fields too large
    to compute in)."""
    alg = get_algorithm(algorithm)
    config = draw(initial if initial is not None else configurations(model.n, model.agreement == "y-axis"))
    start = config
    steps = []
    rounds = draw(st.integers(1, max_rounds))
    robot = st.tuples(st.integers(0, rounds - 1), st.integers(0, len(config) - 1))
    at_delta = None if model.rigid else draw(st.none() | robot)
    for r in range(rounds):
        n = len(config)
        active = (
            list(range(n))
            if model.scheduler == "fsync"
            else draw(st.lists(st.integers(0, n - 1), min_size=1, max_size=n, unique=True).map(sorted))
        )
        moves: list[Move] = []
        new = list(config)
        for i in active:
            view = draw(st.sampled_from(list(legal_views(config, i, model))))
            frame = draw(frames(model))
            options = alg.destinations(ORIGIN, look(config, i, view, frame), variant)
            choice = draw(st.integers(0, len(options) - 1)) if len(options) > 1 else None
            own = config[i]
            dest = to_global(own, options[choice or 0], frame)
            stop = _stop(draw, own, dest, model, at_delta == (r, i) and in_q_sqrt3(config))
            moves.append(Move(i, view, stop, frame, choice))
            new[i] = dest if stop == 1 else Point(own.x + stop * (dest.x - own.x), own.y + stop * (dest.y - own.y))
        steps.append(Step(tuple(moves)))
        config = tuple(new)  # the choices are legal by construction; replay checks them again
    return Trace(algorithm, variant, model, start, tuple(steps))


@st.composite
def async_executions(
    draw: Any,
    algorithm: str,
    model: Model,
    variant: str | None = None,
    max_events: int = 60,
    initial: st.SearchStrategy[tuple[Point, ...]] | None = None,
) -> Trace:
    """An ASYNC execution: which robot acts, and each Look, advance and End, drawn."""
    alg = get_algorithm(algorithm)
    config = draw(initial if initial is not None else configurations(model.n, model.agreement == "y-axis"))
    state = initial_state(config)
    events: list[Look | MoveTo | End] = []
    adjoined = False  # as in executions: one square root at most
    for _ in range(draw(st.integers(max(1, max_events // 2), max_events))):
        i = draw(st.integers(0, model.n - 1))
        cycle = state.cycles[i]
        if cycle is None:
            view = draw(st.sampled_from(list(legal_views(state.positions, i, model))))
            frame = draw(frames(model))
            options = alg.destinations(ORIGIN, look(state.positions, i, view, frame), variant)
            choice = draw(st.integers(0, len(options) - 1)) if len(options) > 1 else None
            events.append(Look(i, view, frame, choice))
            opened = list(state.cycles)  # legal by construction; replay checks it again
            opened[i] = Cycle(state.positions[i], to_global(state.positions[i], options[choice or 0], frame), ZERO)
            state = AsyncState(state.positions, tuple(opened))
            continue
        event: MoveTo | End
        if cycle.lam == 1 or (may_end(cycle, model) and draw(st.booleans())):
            event = End(i)
        else:
            ahead = [exact(Fraction(k, 4)) for k in (1, 2, 3, 4) if exact(Fraction(k, 4)) > cycle.lam]
            fresh = not adjoined and in_q_sqrt3(state.positions)
            at = delta_stop(cycle.start, cycle.dest, model) if fresh else None
            if at is not None and at > cycle.lam and at not in ahead:  # exactly delta travelled
                ahead.append(at)
            event = MoveTo(i, draw(st.sampled_from(ahead)))
            adjoined = adjoined or adjoins(event.to)
        state = apply_event(state, event, alg, variant, model)
        events.append(event)
    return Trace(algorithm, variant, model, config, (), events=tuple(events))
