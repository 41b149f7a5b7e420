"""Adversary choices the exhaustive and Hypothesis searches add to views and fractions:
robots' frames of the model's group, and the stop at exactly delta travelled.

A frame is a similarity's linear part (the robot's origin is its own position), of the
model's frame group (:meth:`verify.model.model.Model.admits_frame`). The exhaustive search
tries a few probe frames per robot (:data:`PROBE_FRAMES`) and keeps one only where it
gives another global destination, so a robogram that its frame group leaves invariant gets
no more choices. A stop at exactly delta is the fraction delta / |move|, exact: a square
root, which :func:`algorithms.algebraic.sqrt` adjoins when the distance is not in the
field; the searches adjoin one at most per execution (:func:`adjoins`), since fields with
several would be too large to compute in.
"""

from __future__ import annotations

from collections.abc import Callable, Sequence

from algorithms.algebraic import sqrt
from algorithms.field import QSqrt3, format_number
from algorithms.geometry import Point, Similarity
from algorithms.registry import AlgorithmSpec
from verify.model.model import Model
from verify.model.semantics import ORIGIN, to_global

__all__ = [
    "PROBE_FRAMES",
    "FrameChoice",
    "adjoins",
    "delta_stop",
    "frame_choices",
    "frame_words",
    "in_q_sqrt3",
    "memoised",
    "probe_frames",
]

#: The frames the exhaustive adversary gives a robot besides the global axes, named, for
#: each agreement: for ``none`` the mirror (y -> -y), the rotation by 90 degrees and the
#: Pythagorean rotation z -> (3 + 4i) z (by atan(4/3), scaled by 5); for ``y-axis`` only
#: maps keeping the y direction, the mirror in x and the scale by 5. Each is exact, with
#: integer entries (the local coordinates stay as small as the global ones).
PROBE_FRAMES: dict[str, tuple[tuple[str, Similarity], ...]] = {
    "none": (
        ("the mirror image", Similarity.reflection()),
        ("a 90-degree rotation", Similarity.rotation(3)),
        ("the 3-4-5 rotation scaled by 5", Similarity.linear(3, 4)),
    ),
    "y-axis": (
        ("the mirror in x", Similarity.linear(-1, 0, True)),
        ("the scale by 5", Similarity.linear(5, 0)),
    ),
}


def probe_frames(model: Model) -> tuple[Similarity | None, ...]:
    """The frames a robot may be given in the exhaustive search: the global axes (None)
    first, then the probe frames of the model's agreement that it admits."""
    named = PROBE_FRAMES.get(model.agreement, ())
    return (None, *(f for _, f in named if model.admits_frame(f)))


def frame_words(model: Model, frames: Sequence[Similarity | None] | None = None) -> str:
    """What the frames of an exhaustive search were, in words (``frames``: those it was
    given; default: :func:`probe_frames`)."""
    frames = probe_frames(model) if frames is None else tuple(frames)
    names = {f: name for named in PROBE_FRAMES.values() for name, f in named}
    given = [f for f in frames if f is not None]
    if not given:
        return "global axes"
    words = [
        names.get(f) or f"the frame z -> ({format_number(f.ma)} + {format_number(f.mb)}i) z" + " mirrored" * f.mirror
        for f in given
    ]
    listed = ", ".join(words[:-1]) + " or " + words[-1] if len(words) > 1 else words[0]
    return f"each robot's frame the global axes or {listed} (a frame kept where it gives another destination)"


def delta_stop(own: Point, dest: Point, model: Model) -> QSqrt3 | None:
    """The fraction of the way from ``own`` to ``dest`` at which a non-rigid move has
    travelled exactly delta, when that is short of the destination (else None): delta /
    |dest - own|, exact (:func:`algorithms.algebraic.sqrt` extends the field when the
    distance is not in it)."""
    if model.rigid or model.delta is None:
        return None
    dx, dy = dest.x - own.x, dest.y - own.y
    travel2 = dx * dx + dy * dy
    if travel2 <= model.delta * model.delta:  # type: ignore[operator]
        return None
    return model.delta / sqrt(travel2)  # type: ignore[no-any-return]


def in_q_sqrt3(points: Sequence[Point]) -> bool:
    """Every coordinate lies in Q(sqrt3) (is a QSqrt3 value)."""
    return all(type(p.x) is QSqrt3 and type(p.y) is QSqrt3 for p in points)


def adjoins(stop: object) -> bool:
    """A stop outside Q(sqrt3) (exactly delta travelled, where the distance is not in the
    field): from a configuration in Q(sqrt3) its robot ends outside it."""
    return type(stop) is not QSqrt3


#: What a robot may do with one observation: (its frame, which allowed destination, the
#: destination as an offset from the robot in global axes).
FrameChoice = tuple[Similarity | None, int | None, Point]


def frame_choices(
    seen: tuple[Point, ...], frames: Sequence[Similarity | None], alg: AlgorithmSpec, variant: str | None
) -> tuple[FrameChoice, ...]:
    """The destinations of an observation ``seen`` (offsets from the robot, global axes)
    under each of ``frames`` in turn (None: the global axes), each frame's destination kept
    only where no earlier frame gave it: a robogram that the frames leave invariant gets the
    global axes' choices and no more."""
    out: list[FrameChoice] = []
    offered: set[Point] = set()  # the offsets the earlier frames gave
    for frame in frames:
        local = seen if frame is None else tuple(_into(frame, p) for p in seen)
        options = alg.destinations(ORIGIN, local, variant)
        ends = [d if frame is None else to_global(ORIGIN, d, frame) for d in options]
        for c, d in enumerate(ends):
            if d not in offered:
                out.append((frame, None if len(options) == 1 else c, d))
        offered.update(ends)
    return tuple(out)


def _into(frame: Similarity, p: Point) -> Point:
    """An offset from the robot in the frame's axes (as :func:`verify.model.semantics.look`
    expresses what the robot sees)."""
    ma, mb = frame.ma, frame.mb
    if frame.mirror:
        return Point(ma * p.x + mb * p.y, mb * p.x - ma * p.y)
    return Point(ma * p.x - mb * p.y, mb * p.x + ma * p.y)


#: Observations whose choices one search remembers at most (then it starts afresh).
MEMO_SIZE = 200_000


def memoised(
    frames: Sequence[Similarity | None], alg: AlgorithmSpec, variant: str | None
) -> Callable[[tuple[Point, ...]], tuple[FrameChoice, ...]]:
    """:func:`frame_choices`, remembered per observation: a robot that did not move, or
    moved with those it sees, observes the same offsets again in the sibling rounds of a
    search, and the frames then cost nothing more. The robograms are pure (the contract of
    verify/model/contract.py), so a remembered answer is the answer."""
    memo: dict[tuple[Point, ...], tuple[FrameChoice, ...]] = {}

    def choices(seen: tuple[Point, ...]) -> tuple[FrameChoice, ...]:
        got = memo.get(seen)
        if got is None:
            if len(memo) >= MEMO_SIZE:
                memo.clear()
            got = memo[seen] = frame_choices(seen, frames, alg, variant)
        return got

    return choices
