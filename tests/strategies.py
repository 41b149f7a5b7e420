"""Hypothesis strategies for exact numbers, points, frames and configurations."""

from __future__ import annotations

from fractions import Fraction

from hypothesis import strategies as st

from algorithms.field import SQRT3, QSqrt3, exact
from algorithms.geometry import Point, Similarity

small_fractions = st.fractions(min_value=-50, max_value=50, max_denominator=12)
fractions = st.one_of(small_fractions, st.fractions(max_denominator=10**6))


@st.composite
def qsqrt3(draw, parts=small_fractions, rational_only=False):
    a = draw(parts)
    b = Fraction(0) if rational_only else draw(st.one_of(st.just(Fraction(0)), parts))
    return QSqrt3(a, b)


nonzero_qsqrt3 = qsqrt3().filter(bool)


@st.composite
def lattice_points(draw, span=6):
    """Points of the triangular lattice i*(1, 0) + j*(1/2, sqrt3/2), scaled."""
    i = draw(st.integers(-span, span))
    j = draw(st.integers(-span, span))
    return Point(exact(i) + exact(j) / 2, SQRT3 * j / 2)


@st.composite
def points(draw):
    return draw(
        st.one_of(
            lattice_points(),
            st.builds(lambda x, y: Point(exact(x), exact(y)), small_fractions, small_fractions),
            st.builds(Point, qsqrt3(), qsqrt3()),
        )
    )


@st.composite
def similarities(draw):
    """Exact similarities: 30-degree or Pythagorean rotations, mirror, scale, translation."""
    if draw(st.booleans()):
        lin = Similarity.rotation(draw(st.integers(0, 11)))
        ma, mb = lin.ma, lin.mb
    else:
        a, b, c = draw(st.sampled_from([(3, 4, 5), (5, 12, 13), (8, 15, 17), (20, 21, 29)]))
        sa, sb = draw(st.sampled_from([1, -1])), draw(st.sampled_from([1, -1]))
        ma, mb = exact(Fraction(sa * a, c)), exact(Fraction(sb * b, c))
    s = exact(draw(st.fractions(min_value=Fraction(1, 20), max_value=20, max_denominator=20)))
    t = draw(points())
    return Similarity(ma * s, mb * s, draw(st.booleans()), t.x, t.y)


@st.composite
def triangle_with_shape(draw):
    """Three points of a chosen special shape, placed by a random similarity."""
    shape = draw(st.sampled_from(["equilateral", "iso120", "isosceles", "collinear", "random", "right"]))
    h = exact(draw(st.fractions(min_value=Fraction(1, 4), max_value=5, max_denominator=4)))
    if shape == "equilateral":
        tri = [Point(exact(0), exact(0)), Point(exact(2), exact(0)), Point(exact(1), SQRT3)]
    elif shape == "iso120":
        tri = [Point(exact(0), exact(1)), Point(-SQRT3, exact(0)), Point(SQRT3, exact(0))]
    elif shape == "isosceles":
        tri = [Point(exact(0), h), Point(exact(-1), exact(0)), Point(exact(1), exact(0))]
    elif shape == "collinear":
        xs = draw(st.lists(small_fractions, min_size=3, max_size=3, unique=True))
        tri = [Point(exact(x), exact(0)) for x in xs]
    elif shape == "right":
        tri = [Point(exact(0), exact(0)), Point(exact(3), exact(0)), Point(exact(0), exact(4))]
    else:
        tri = draw(st.lists(points(), min_size=3, max_size=3, unique=True))
    s = draw(similarities())
    out = [s.apply(p) for p in tri]
    return draw(st.permutations(out))


@st.composite
def configurations(draw, n=4):
    """n labelled robots, biased to degenerate shapes and co-located robots."""
    base = list(draw(triangle_with_shape()))
    while len(base) < n:
        choice = draw(st.sampled_from(["new", "copy", "centroid", "midpoint"]))
        if choice == "new":
            base.append(draw(points()))
        elif choice == "copy":
            base.append(draw(st.sampled_from(base)))
        elif choice == "centroid":
            a, b, c = base[:3]
            base.append(Point((a.x + b.x + c.x) / 3, (a.y + b.y + c.y) / 3))
        else:
            a, b = draw(st.sampled_from(base)), draw(st.sampled_from(base))
            base.append(Point((a.x + b.x) / 2, (a.y + b.y) / 2))
    return tuple(draw(st.permutations(base[:n])))
