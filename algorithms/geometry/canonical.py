"""Exact canonical forms of point multisets modulo similarity, in integers.

A configuration's coordinates are brought to one common denominator, which a similarity
class ignores, so each coordinate becomes an element p + q*sqrt3 of Z[sqrt3] held as the
integer pair (p, q). The normalising similarity of a candidate pair of points is applied
in Z[sqrt3] with one common denominator, and the result is divided by the gcd of all its
integers: a representation that depends only on the normalised values. The form is a
tuple of ints, cheap to hash, compare and store, where the same form built from QSqrt3
values costs a Fraction per hash and a sign test per comparison.

The candidate normalisations are those of :func:`verify.searches.explore.canonical_key`
(every ordered pair of points at the largest distance, in both handednesses; or, under
y-axis agreement, the lowest-leftmost point and the bounding box), so two configurations
get the same form exactly when a similarity of the group maps one onto the other with
multiplicities; the least candidate is taken in the order of the integer tuples, which is
as canonical as the numeric order and much cheaper.

A configuration with a coordinate outside Q(sqrt3) (an
:class:`~algorithms.algebraic.Algebraic` value) takes the generic path: the same candidate
normalisations computed with exact values. When they land in Q(sqrt3) (two robots
always do: the normalised pair is (0, 0), (1, 0)) the form is the integer one above, the
same as that of any similar configuration of Q(sqrt3); otherwise it is a :data:`FieldKey`,
the least candidate in the exact numeric order. Values, not a field's coordinates, make
that form, and equal values are equal and hash alike whatever field holds them, so the
form does not depend on how the coordinates' field was built.

>>> from algorithms.geometry.point import point
>>> square = [point(0, 0), point(1, 0), point(1, 1), point(0, 1)]
>>> turned = [point(2, 3), point(4, 5), point(2, 7), point(0, 5)]
>>> similarity_key(square) == similarity_key(turned)
True
>>> similarity_key(square, "y-axis") == similarity_key(turned, "y-axis")
False
"""

from __future__ import annotations

import math
from collections.abc import Sequence
from fractions import Fraction
from typing import Any

from algorithms.field import QSqrt3, integer_sign
from algorithms.geometry.point import Point

__all__ = ["FieldKey", "IntKey", "SimilarityKey", "Size", "similarity_key", "sized_key"]

#: (denominator, ((x_p, x_q, y_p, y_q, count), ...)): the normalised points
#: (x_p + x_q*sqrt3) / denominator, (y_p + y_q*sqrt3) / denominator, with multiplicities.
IntKey = tuple[int, tuple[tuple[int, int, int, int, int], ...]]
#: ("field", ((x, y, count), ...)): normalised points with a coordinate outside Q(sqrt3),
#: as exact values (QSqrt3 or Algebraic) in increasing order, with multiplicities.
FieldKey = tuple[str, tuple[tuple[Any, Any, int], ...]]
#: The canonical form: an IntKey whenever the normalised points lie in Q(sqrt3).
SimilarityKey = IntKey | FieldKey
#: A squared diameter: (p, q, d) for (p + q*sqrt3) / d in lowest terms, or the exact
#: value itself when it lies outside Q(sqrt3).
Size = tuple[int, int, int] | Any

_Z = tuple[int, int]  # p + q*sqrt3


def _integral(config: Sequence[Point]) -> tuple[dict[tuple[int, int, int, int], int], int]:
    """The distinct points over one common denominator, with their counts; and the
    denominator."""
    parts = [(p.x.integers(), p.y.integers()) for p in config]
    den = math.lcm(*(d for xy in parts for _, _, d in xy))
    counts: dict[tuple[int, int, int, int], int] = {}
    for (xp, xq, xd), (yp, yq, yd) in parts:
        fx = den // xd
        fy = den // yd
        k = (xp * fx, xq * fx, yp * fy, yq * fy)
        counts[k] = counts.get(k, 0) + 1
    return counts, den


def _reduced(den: int, rows: list[tuple[int, int, int, int, int]]) -> IntKey:
    """The candidate in lowest terms with a positive denominator, its points sorted."""
    g = den
    for a, b, c, d, _ in rows:
        g = math.gcd(g, a, b, c, d)
    if den < 0:
        g = -g
    return den // g, tuple(sorted((a // g, b // g, c // g, d // g, n) for a, b, c, d, n in rows))


def _less(a: _Z, b: _Z) -> bool:
    return integer_sign(a[0] - b[0], a[1] - b[1]) < 0


def similarity_key(config: Sequence[Point], agreement: str = "none") -> SimilarityKey:
    """The canonical form of ``config`` modulo similarity (agreement ``none``: rotations,
    reflections, scalings, translations; ``y-axis``: those keeping the y direction) and
    relabelling: integers when the normalised points lie in Q(sqrt3)."""
    return _keyed(config, agreement, False)[0]


def sized_key(config: Sequence[Point], agreement: str = "none") -> tuple[SimilarityKey, Size]:
    """:func:`similarity_key` and the squared diameter, (p, q, d) in lowest terms for
    (p + q*sqrt3) / d (the exact value when it lies outside Q(sqrt3)): the form of a
    configuration up to the frame group but its size."""
    key, size = _keyed(config, agreement, True)
    assert size is not None
    return key, size


def _keyed(config: Sequence[Point], agreement: str, sized: bool) -> tuple[SimilarityKey, Size | None]:
    if not all(type(p.x) is QSqrt3 and type(p.y) is QSqrt3 for p in config):
        return _keyed_values(config, agreement, sized)
    counts, den = _integral(config)
    if len(counts) == 1:
        return (1, ((0, 0, 0, 0, len(config)),)), (0, 0, 1) if sized else None
    pts = list(counts.items())
    if agreement == "y-axis" and not sized:
        return min(_normalised_y(pts, m) for m in (False, True)), None
    best: _Z = (0, 0)
    pairs: list[tuple[int, int]] = []
    for i in range(len(pts)):
        ax, bx, ay, by = pts[i][0]
        for j in range(i + 1, len(pts)):
            cx, dx, cy, dy = pts[j][0]
            ux, vx, uy, vy = cx - ax, dx - bx, cy - ay, dy - by
            d2 = (ux * ux + 3 * vx * vx + uy * uy + 3 * vy * vy, 2 * (ux * vx + uy * vy))
            if not pairs or _less(best, d2):
                best = d2
                pairs = [(i, j)]
            elif d2 == best:
                pairs.append((i, j))
    size = None
    if sized:
        d = den * den
        g = math.gcd(best[0], best[1], d)
        size = (best[0] // g, best[1] // g, d // g)
    if agreement == "y-axis":
        return min(_normalised_y(pts, m) for m in (False, True)), size
    out: list[IntKey] = []
    for i, j in pairs:
        out.extend(_normalised(pts, i, j))
        out.extend(_normalised(pts, j, i))
    return min(out), size


def _normalised(pts: list[tuple[tuple[int, int, int, int], int]], i: int, j: int) -> tuple[IntKey, IntKey]:
    """The points under the similarity sending point i to (0, 0) and point j to (1, 0),
    and its mirror image."""
    (ap, aq, bp, bq), _ = pts[i]
    (cp, cq, dp, dq), _ = pts[j]
    # u = pts[j] - pts[i] as a complex number with Z[sqrt3] parts (ux, uy)
    uxp, uxq, uyp, uyq = cp - ap, cq - aq, dp - bp, dq - bq
    # n = |u|^2 in Z[sqrt3]; dividing by n is multiplying by conj(n) / N, N = n * conj(n)
    np_ = uxp * uxp + 3 * uxq * uxq + uyp * uyp + 3 * uyq * uyq
    nq = 2 * (uxp * uxq + uyp * uyq)
    big_n = np_ * np_ - 3 * nq * nq
    rows = []
    mirrored = []
    for (xp, xq, yp, yq), count in pts:
        vxp, vxq, vyp, vyq = xp - ap, xq - aq, yp - bp, yq - bq
        # v * conj(u): re = vx*ux + vy*uy, im = vy*ux - vx*uy (products in Z[sqrt3])
        rp = vxp * uxp + 3 * vxq * uxq + vyp * uyp + 3 * vyq * uyq
        rq = vxp * uxq + vxq * uxp + vyp * uyq + vyq * uyp
        ip = vyp * uxp + 3 * vyq * uxq - vxp * uyp - 3 * vxq * uyq
        iq = vyp * uxq + vyq * uxp - vxp * uyq - vxq * uyp
        # times conj(n) = np_ - nq*sqrt3
        x0 = rp * np_ - 3 * rq * nq
        x1 = rq * np_ - rp * nq
        y0 = ip * np_ - 3 * iq * nq
        y1 = iq * np_ - ip * nq
        rows.append((x0, x1, y0, y1, count))
        mirrored.append((x0, x1, -y0, -y1, count))
    return _reduced(big_n, rows), _reduced(big_n, mirrored)


def _normalised_y(pts: list[tuple[tuple[int, int, int, int], int]], mirror: bool) -> IntKey:
    """Translate the lowest-leftmost point to the origin and divide by the bounding box's
    height (its width when the points lie on a horizontal line)."""
    s = -1 if mirror else 1
    cells = [((s * xp, s * xq), (yp, yq), n) for (xp, xq, yp, yq), n in pts]
    o = cells[0]
    lo_y = hi_y = o[1]
    lo_x = hi_x = o[0]
    for cell in cells[1:]:
        x, y = cell[0], cell[1]
        if _less(y, o[1]) or (y == o[1] and _less(x, o[0])):
            o = cell
        if _less(y, lo_y):
            lo_y = y
        if _less(hi_y, y):
            hi_y = y
        if _less(x, lo_x):
            lo_x = x
        if _less(hi_x, x):
            hi_x = x
    scale = (hi_y[0] - lo_y[0], hi_y[1] - lo_y[1])
    if scale == (0, 0):
        scale = (hi_x[0] - lo_x[0], hi_x[1] - lo_x[1])
    sp, sq = scale  # positive: the points are not all one
    big_n = sp * sp - 3 * sq * sq
    (ox0, ox1), (oy0, oy1), _ = o
    rows = []
    for (x0, x1), (y0, y1), n in cells:
        a, b, c, d = x0 - ox0, x1 - ox1, y0 - oy0, y1 - oy1
        rows.append((a * sp - 3 * b * sq, b * sp - a * sq, c * sp - 3 * d * sq, d * sp - c * sq, n))
    return _reduced(big_n, rows)


# -- the generic path: coordinates outside Q(sqrt3) ------------------------------------
_Row = tuple[Any, Any, int]  # an exact x, an exact y, a count


def _keyed_values(config: Sequence[Point], agreement: str, sized: bool) -> tuple[SimilarityKey, Size | None]:
    """:func:`_keyed` computed with exact values: the same candidates, the same least one
    when they lie in Q(sqrt3)."""
    counts: dict[tuple[Any, Any], int] = {}
    for p in config:
        counts[(p.x, p.y)] = counts.get((p.x, p.y), 0) + 1
    if len(counts) == 1:
        return (1, ((0, 0, 0, 0, len(config)),)), (0, 0, 1) if sized else None
    pts = [(x, y, n) for (x, y), n in counts.items()]
    size: Size | None = None
    pairs: list[tuple[int, int]] = []
    if sized or agreement != "y-axis":
        best: Any = None
        for i in range(len(pts)):
            for j in range(i + 1, len(pts)):
                ux, uy = pts[j][0] - pts[i][0], pts[j][1] - pts[i][1]
                d2 = ux * ux + uy * uy
                if best is None or best < d2:
                    best, pairs = d2, [(i, j)]
                elif d2 == best:
                    pairs.append((i, j))
        if type(best) is QSqrt3:
            bp, bq, bd = best.integers()
            g = math.gcd(bp, bq, bd)
            size = (bp // g, bq // g, bd // g)
        else:
            size = best
    if agreement == "y-axis":
        candidates = [_values_y(pts, m) for m in (False, True)]
    else:
        candidates = []
        for i, j in pairs:
            candidates.extend(_values(pts, i, j))
            candidates.extend(_values(pts, j, i))
    return _least(candidates), size


def _values(pts: list[_Row], i: int, j: int) -> tuple[list[_Row], list[_Row]]:
    """The points under the similarity sending point i to (0, 0) and point j to (1, 0),
    and its mirror image: v / u as complex numbers, v * conj(u) / |u|^2."""
    ax, ay, _ = pts[i]
    ux, uy = pts[j][0] - ax, pts[j][1] - ay
    n = ux * ux + uy * uy
    rows, mirrored = [], []
    for x, y, count in pts:
        vx, vy = x - ax, y - ay
        re, im = (vx * ux + vy * uy) / n, (vy * ux - vx * uy) / n
        rows.append((re, im, count))
        mirrored.append((re, -im, count))
    return rows, mirrored


def _values_y(pts: list[_Row], mirror: bool) -> list[_Row]:
    """Translate the lowest-leftmost point to the origin and divide by the bounding box's
    height (its width when the points lie on a horizontal line)."""
    cells = [(-x if mirror else x, y, n) for x, y, n in pts]
    ox, oy, _ = min(cells, key=lambda c: (c[1], c[0]))
    height = max(c[1] for c in cells) - min(c[1] for c in cells)
    scale = height if height else max(c[0] for c in cells) - min(c[0] for c in cells)
    return [((x - ox) / scale, (y - oy) / scale, n) for x, y, n in cells]


def _in_q_sqrt3(v: Any) -> Any:
    """v as a QSqrt3 when its value lies in Q(sqrt3) (a value of a bigger field may: its
    minimal polynomial then has degree 2 and a discriminant 3*q^2), else v itself."""
    if type(v) is QSqrt3:
        return v
    cs = [Fraction(int(c.p), int(c.q)) for c in v.minimal_polynomial().coeffs()]
    if len(cs) != 3:
        return v
    c0, b = cs[0], cs[1]  # x^2 + b*x + c0, roots -b/2 +- sqrt(b^2 - 4*c0)/2
    q2 = (b * b - 4 * c0) / 12  # (the sqrt3 coefficient)^2
    qn, qd = math.isqrt(q2.numerator), math.isqrt(q2.denominator)
    if qn * qn != q2.numerator or qd * qd != q2.denominator:
        return v
    for root in (QSqrt3(-b / 2, Fraction(qn, qd)), QSqrt3(-b / 2, -Fraction(qn, qd))):
        if root == v:
            return root
    return v  # pragma: no cover - one of the two roots is v


def _least(candidates: list[list[_Row]]) -> SimilarityKey:
    """The least candidate: as integers when every value lies in Q(sqrt3) (the candidates
    are similar copies of one another, so either all do or none), else in the exact
    numeric order."""
    candidates = [[(_in_q_sqrt3(x), _in_q_sqrt3(y), n) for x, y, n in rows] for rows in candidates]
    if all(type(v) is QSqrt3 for rows in candidates for x, y, _ in rows for v in (x, y)):
        out = []
        for rows in candidates:
            parts = [(x.integers(), y.integers(), n) for x, y, n in rows]
            den = math.lcm(*(d for xy, yy, _ in parts for _, _, d in (xy, yy)))
            ints = [
                (xp * (den // xd), xq * (den // xd), yp * (den // yd), yq * (den // yd), n)
                for (xp, xq, xd), (yp, yq, yd), n in parts
            ]
            out.append(_reduced(den, ints))
        return min(out)
    return "field", min(tuple(sorted(rows)) for rows in candidates)
