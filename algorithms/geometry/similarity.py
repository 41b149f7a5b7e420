"""Exact similarities of the plane: z -> m*z + t or z -> m*conj(z) + t.

A similarity is written with complex notation over Q(sqrt3): ``m = ma + i*mb`` (nonzero)
is the rotation-and-scale part, ``mirror`` applies the reflection y -> -y first, and
``t`` is the translation. Rotations by multiples of 30 degrees and rational Pythagorean
rotations all have m in Q(sqrt3)[i], so every similarity the adversary may use is exact.

>>> r = Similarity.rotation(3)           # 90 degrees
>>> r.apply(point(1, 0))
Point(x=QSqrt3('0'), y=QSqrt3('1'))
"""

from __future__ import annotations

from dataclasses import dataclass

from algorithms.errors import GeometryError
from algorithms.field import SQRT3, QSqrt3, exact
from algorithms.geometry.point import Point, point

__all__ = ["Similarity"]

_HALF = exact(1) / 2
# cos and sin of k * 30 degrees, k = 0..11, exactly.
_COS_SIN_30 = [
    (exact(1), exact(0)),
    (SQRT3 / 2, _HALF),
    (_HALF, SQRT3 / 2),
    (exact(0), exact(1)),
]
for _k in range(4, 12):
    _c, _s = _COS_SIN_30[_k - 3]
    _COS_SIN_30.append((-_s, _c))  # rotate by another 90 degrees


@dataclass(frozen=True, slots=True)
class Similarity:
    """z -> m * (conj(z) if mirror else z) + t, with m = ma + i*mb nonzero."""

    ma: QSqrt3
    mb: QSqrt3
    mirror: bool
    tx: QSqrt3
    ty: QSqrt3

    def __post_init__(self) -> None:
        for name in ("ma", "mb", "tx", "ty"):
            object.__setattr__(self, name, exact(getattr(self, name)))
        if not (self.ma or self.mb):
            raise GeometryError("a similarity needs a nonzero linear part (ma, mb)")

    # -- constructors ----------------------------------------------------------------
    @classmethod
    def identity(cls) -> Similarity:
        return cls(exact(1), exact(0), False, exact(0), exact(0))

    @classmethod
    def rotation(cls, k30: int) -> Similarity:
        """Rotation about the origin by k * 30 degrees."""
        c, s = _COS_SIN_30[k30 % 12]
        return cls(c, s, False, exact(0), exact(0))

    @classmethod
    def linear(cls, ma: object, mb: object, mirror: bool = False) -> Similarity:
        return cls(exact(ma), exact(mb), mirror, exact(0), exact(0))

    @classmethod
    def translation(cls, tx: object, ty: object) -> Similarity:
        return cls(exact(1), exact(0), False, exact(tx), exact(ty))

    @classmethod
    def scaling(cls, s: object) -> Similarity:
        s = exact(s)
        if s <= 0:
            raise GeometryError(f"a scaling factor must be positive, got {s}")
        return cls(s, exact(0), False, exact(0), exact(0))

    @classmethod
    def reflection(cls) -> Similarity:
        """The reflection (x, y) -> (x, -y)."""
        return cls(exact(1), exact(0), True, exact(0), exact(0))

    @classmethod
    def mapping(cls, p1: Point, p2: Point, q1: Point, q2: Point, mirror: bool) -> Similarity:
        """The unique similarity of the given handedness sending p1 -> q1 and p2 -> q2."""
        if p1 == p2:
            raise GeometryError("mapping needs two distinct source points")
        ux, uy = p2.x - p1.x, p2.y - p1.y
        if mirror:
            uy = -uy
        vx, vy = q2.x - q1.x, q2.y - q1.y
        n = ux * ux + uy * uy
        # m = v / u = v * conj(u) / |u|^2
        ma = (vx * ux + vy * uy) / n
        mb = (vy * ux - vx * uy) / n
        if not (ma or mb):
            raise GeometryError("mapping two distinct points onto one point is not a similarity")
        lin = cls(ma, mb, mirror, exact(0), exact(0))
        img = lin.apply(p1)
        return cls(ma, mb, mirror, q1.x - img.x, q1.y - img.y)

    # -- use -------------------------------------------------------------------------
    def apply(self, p: Point) -> Point:
        x, y = p.x, p.y
        if self.mirror:
            y = -y
        return Point(self.ma * x - self.mb * y + self.tx, self.mb * x + self.ma * y + self.ty)

    def inverse(self) -> Similarity:
        n = self.ma * self.ma + self.mb * self.mb
        # z' = (w - t) / m, then conj if mirrored: z = conj((w - t) * conj(m)) / n
        ia, ib = self.ma / n, -self.mb / n
        if self.mirror:
            # conj((w - t) * (ia + i ib)) = conj(w - t) * (ia - i ib)
            lin = Similarity(ia, -ib, True, exact(0), exact(0))
        else:
            lin = Similarity(ia, ib, False, exact(0), exact(0))
        t = lin.apply(point(self.tx, self.ty))
        return Similarity(lin.ma, lin.mb, lin.mirror, -t.x, -t.y)

    def compose(self, inner: Similarity) -> Similarity:
        """self o inner: apply ``inner`` first."""
        a, b = inner.ma, inner.mb
        if self.mirror:
            b = -b  # conj(m_inner * z') = conj(m_inner) * conj(z')
        ma = self.ma * a - self.mb * b
        mb = self.ma * b + self.mb * a
        t = self.apply(point(inner.tx, inner.ty))
        return Similarity(ma, mb, self.mirror != inner.mirror, t.x, t.y)

    def scale2(self) -> QSqrt3:
        """The square of the scale factor, |m|^2."""
        return self.ma * self.ma + self.mb * self.mb

    def preserves_y_axis(self) -> bool:
        """True when the image of the y direction is the y direction (x may be mirrored)."""
        if self.mirror:
            return not self.mb and self.ma < 0
        return not self.mb and self.ma > 0

    def with_origin_at(self, p: Point) -> Similarity:
        """Same linear part, translated so that p maps to the origin."""
        lin = Similarity(self.ma, self.mb, self.mirror, exact(0), exact(0))
        img = lin.apply(p)
        return Similarity(self.ma, self.mb, self.mirror, -img.x, -img.y)
