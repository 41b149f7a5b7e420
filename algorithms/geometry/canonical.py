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

from algorithms.field import integer_sign
from algorithms.geometry.point import Point

__all__ = ["IntKey", "similarity_key", "sized_key"]

#: (denominator, ((x_p, x_q, y_p, y_q, count), ...)): the normalised points
#: (x_p + x_q*sqrt3) / denominator, (y_p + y_q*sqrt3) / denominator, with multiplicities.
IntKey = tuple[int, tuple[tuple[int, int, int, int, int], ...]]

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


def similarity_key(config: Sequence[Point], agreement: str = "none") -> IntKey:
    """The canonical form of ``config`` modulo similarity (agreement ``none``: rotations,
    reflections, scalings, translations; ``y-axis``: those keeping the y direction) and
    relabelling, as integers."""
    return _keyed(config, agreement, False)[0]


def sized_key(config: Sequence[Point], agreement: str = "none") -> tuple[IntKey, tuple[int, int, int]]:
    """:func:`similarity_key` and the squared diameter, (p, q, d) in lowest terms for
    (p + q*sqrt3) / d: the form of a configuration up to the frame group but its size."""
    key, size = _keyed(config, agreement, True)
    assert size is not None
    return key, size


def _keyed(config: Sequence[Point], agreement: str, sized: bool) -> tuple[IntKey, tuple[int, int, int] | None]:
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
