"""The z3 terms of a lasso pattern: positions, each robot's move, the closing similarity.

A configuration is one pair of z3 terms per block of its coincidence pattern (robots on
one point share them); C0's first block is the origin and its second the normalised point
of the frame-fixing case. An active robot's move (:meth:`Encoding.moves`) is its view's
positions as offsets in its frame (mirrored: x negated), the branch conditions of its
robogram's path on them (:func:`verify.proofs.paths_z3.condition_z3`), and where it ends:
its destination brought back to global axes, or a point lam of the way there. The closing
similarity (:meth:`Encoding.similarity`) is S of the model's frame group, and
:meth:`Encoding.lands` says ``C_k[robot_map[i]] = S(C0[i])`` for one robot, so that each
robot's closing equation can join the query of its own choice. Each constraint carries
whether it is a disequality, which the solver child first leaves out (nlsat finds them
hard). :meth:`Encoding.script` writes a conjunction as
SMT-LIB 2 text, each constraint's text computed once and never simplified, so one pattern
always gives one text.
"""

from __future__ import annotations

import itertools
import re
from collections.abc import Mapping, Sequence
from dataclasses import dataclass
from fractions import Fraction
from typing import Any

from verify.model.model import Model
from verify.proofs.lasso_patterns import Choice, views
from verify.proofs.paths_z3 import condition_z3, constant_facts, path_polys, sqrt3_facts, to_z3
from verify.proofs.symbolic import Path

__all__ = ["Constraint", "Encoding", "Move", "Positions"]

#: A z3 formula, and whether it is a disequality the solver may first leave out.
Constraint = tuple[Any, bool]
#: A configuration: the (x, y) z3 terms of each block.
Positions = Mapping[int, tuple[Any, Any]]
#: The names of the variables the encoding declares (sqrt3 and the robogram's constants too).
_VARIABLE = re.compile(r"sqrt3|theta[0-9]+|[xy][0-9]+_[0-9]+|lam[0-9]+_[0-9]+|s|tx|ty|ma|mb")


@dataclass(frozen=True, slots=True)
class Move:
    """An active robot's choice, its constraints, where it ends, and its own variables."""

    choice: Choice
    constraints: tuple[Constraint, ...]
    end: tuple[Any, Any]
    names: tuple[str, ...]


class Encoding:
    """The terms of one search: the model, the robogram's paths per number of positions
    seen, the frames and stops searched; the facts every query includes (sqrt3, the
    robogram's constants)."""

    def __init__(self, model: Model, paths: Mapping[int, Sequence[Path]], frames: str, stops: str) -> None:
        import z3

        self.z3, self.model, self.paths, self.frames, self.stops = z3, model, paths, frames, stops
        self.r3, r3_facts = sqrt3_facts(z3)
        consts = constant_facts(z3, path_polys(p for ps in paths.values() for p in ps))
        self.facts: list[Constraint] = [(f, False) for f in (*r3_facts, *consts)]
        self._texts: dict[int, tuple[Any, str, frozenset[str]]] = {}

    def q(self, v: int | Fraction) -> Any:
        v = Fraction(v)
        return self.z3.RealVal(v) if v.denominator == 1 else self.z3.Q(v.numerator, v.denominator)

    def normalisations(self) -> list[tuple[str, tuple[Any, Any], list[str]]]:
        """The frame-fixing cases for the first robot off robot 0's point: a label, its
        position, its free coordinates; those with fewer free coordinates first."""
        x = self.z3.Real("x0_1")
        one, zero = self.q(1), self.q(0)
        if self.model.agreement == "y-axis":  # the direction of y is kept: four cases
            return [
                ("(1, 0)", (one, zero), []),
                ("(-1, 0)", (-one, zero), []),
                ("y = 1", (x, one), ["x0_1"]),
                ("y = -1", (x, -one), ["x0_1"]),
            ]
        return [("(1, 0)", (one, zero), [])]

    def start(self, p0: Sequence[int], spot: tuple[Any, Any]) -> tuple[dict[int, tuple[Any, Any]], list[str]]:
        """C0's block positions (block 0 at the origin, block 1 at ``spot``) and the names
        of the other blocks' free coordinates."""
        pos: dict[int, tuple[Any, Any]] = {0: (self.q(0), self.q(0)), 1: spot}
        free = []
        for b in range(2, max(p0) + 1):
            pos[b] = (self.z3.Real(f"x0_{b}"), self.z3.Real(f"y0_{b}"))
            free += [f"x0_{b}", f"y0_{b}"]
        return pos, free

    def fresh(self, t: int, partition: Sequence[int]) -> dict[int, tuple[Any, Any]]:
        """New variables for the blocks of the configuration after round t - 1."""
        return {b: (self.z3.Real(f"x{t}_{b}"), self.z3.Real(f"y{t}_{b}")) for b in range(max(partition) + 1)}

    def distinct(self, pos: Positions) -> list[Constraint]:
        """The blocks are pairwise distinct points."""
        z3 = self.z3
        return [
            (z3.Or(pos[a][0] != pos[b][0], pos[a][1] != pos[b][1]), True)
            for a, b in itertools.combinations(sorted(pos), 2)
        ]

    def moves(self, t: int, partition: Sequence[int], pos: Positions, robot: int) -> list[Move]:
        """Every choice of an active robot in round t, with its constraints and end point."""
        z3 = self.z3
        own = partition[robot]
        ox, oy = pos[own]
        out = []
        for view in views(partition, robot, self.model):
            near: list[Constraint] = []
            if self.model.view_rule == "distance":  # no hidden position strictly nearer
                hidden = [b for b in set(partition) if b != own and b not in view.blocks]
                for b, h in itertools.product(view.seen, hidden):
                    d_b = (pos[b][0] - ox) ** 2 + (pos[b][1] - oy) ** 2
                    d_h = (pos[h][0] - ox) ** 2 + (pos[h][1] - oy) ** 2
                    near.append((d_h >= d_b, False))
            for mirrored in (False, True) if self.frames == "mirrored" else (False,):
                values: list[Any] = []
                for b in view.seen:
                    dx, dy = pos[b][0] - ox, pos[b][1] - oy
                    values += [-dx if mirrored else dx, dy]
                values = values or [self.q(0)]  # the one unused variable of the 0-point input
                for pi, path in enumerate(self.paths[len(view.seen)]):
                    conds = [
                        (condition_z3(c, values, self.r3), c.relation == "==" and not c.holds) for c in path.conditions
                    ]
                    for ci, dest in enumerate(path.destinations):
                        lx, ly = to_z3(dest.x, values, self.r3), to_z3(dest.y, values, self.r3)  # type: ignore[arg-type]
                        gx, gy = ox + (-lx if mirrored else lx), oy + ly
                        for short in (False, True) if self.stops == "short" else (False,):
                            ch = Choice(view, mirrored, pi, ci, len(path.destinations), short)
                            if not short:
                                out.append(Move(ch, (*near, *conds), (gx, gy), ()))
                                continue
                            name = f"lam{t}_{robot}"
                            lam = z3.Real(name)
                            bounds = [(lam > 0, False), (lam < 1, False), (z3.Or(gx != ox, gy != oy), True)]
                            end = (ox + lam * (gx - ox), oy + lam * (gy - oy))
                            out.append(Move(ch, (*near, *conds, *bounds), end, (name,)))
        return out

    def closing(
        self,
        p0: Sequence[int],
        pos0: Positions,
        ends: Sequence[tuple[Any, Any]],
        robot_map: Sequence[int],
        mirror: bool,
        short: bool,
    ) -> tuple[list[Constraint], list[str]]:
        """``ends[robot_map[i]] = S(C0[i])`` for every robot i, S of the frame group (y-axis:
        (x, y) -> (±s x + tx, s y + ty), s > 0; otherwise z -> m z + t or m conj(z) + t), S
        not shrinking when a stop is short; and the names of S's unknowns."""
        z3 = self.z3
        out: list[Constraint] = []
        tx, ty = z3.Real("tx"), z3.Real("ty")
        if self.model.agreement == "y-axis":
            s = z3.Real("s")
            out.append((s >= 1 if short else s > 0, False))
            for i, b in enumerate(p0):
                x, y = pos0[b]
                fx, fy = ends[robot_map[i]]
                out += [(fx == (-s if mirror else s) * x + tx, False), (fy == s * y + ty, False)]
            return out, ["s", "tx", "ty"]
        ma, mb = z3.Real("ma"), z3.Real("mb")
        norm = ma * ma + mb * mb
        out.append((norm >= 1 if short else norm > 0, False))
        for i, b in enumerate(p0):
            x, y = pos0[b]
            y = -y if mirror else y
            fx, fy = ends[robot_map[i]]
            out += [(fx == ma * x - mb * y + tx, False), (fy == mb * x + ma * y + ty, False)]
        return out, ["ma", "mb", "tx", "ty"]

    def similarity(self, mirror: bool) -> tuple[Any, list[Constraint], list[str]]:
        """The closing similarity S of the frame group (y-axis: (x, y) -> (±s x + tx, s y + ty),
        s > 0; otherwise z -> m z + t or m conj(z) + t, m nonzero): a function applying it to
        a point's terms, the constraint that it is a similarity, and its unknowns' names."""
        z3 = self.z3
        tx, ty = z3.Real("tx"), z3.Real("ty")
        if self.model.agreement == "y-axis":
            s = z3.Real("s")
            sx = -s if mirror else s

            def apply_y(p: tuple[Any, Any]) -> tuple[Any, Any]:
                return sx * p[0] + tx, s * p[1] + ty

            return apply_y, [(s > 0, False)], ["s", "tx", "ty"]
        ma, mb = z3.Real("ma"), z3.Real("mb")

        def apply(p: tuple[Any, Any]) -> tuple[Any, Any]:
            x, y = p[0], -p[1] if mirror else p[1]
            return ma * x - mb * y + tx, mb * x + ma * y + ty

        return apply, [(ma * ma + mb * mb > 0, False)], ["ma", "mb", "tx", "ty"]

    def not_shrinking(self) -> Constraint:
        """S does not shrink (a short stop repeated for ever must keep travelling delta)."""
        if self.model.agreement == "y-axis":
            return (self.z3.Real("s") >= 1, False)
        ma, mb = self.z3.Real("ma"), self.z3.Real("mb")
        return (ma * ma + mb * mb >= 1, False)

    @staticmethod
    def lands(end: tuple[Any, Any], image: tuple[Any, Any]) -> list[Constraint]:
        """A robot's end point is its role's image under S: one closing equation per axis."""
        return [(end[0] == image[0], False), (end[1] == image[1], False)]

    def script(self, constraints: Sequence[Constraint], names: Sequence[str]) -> tuple[str, list[int]]:
        """SMT-LIB 2 declarations and assertions of the conjunction, and the indices of its
        disequalities."""
        texts, soft, declared = [], [], set(names)
        for i, (c, is_soft) in enumerate(constraints):
            text, variables = self._text(c)
            texts.append(f"(assert {text})")
            declared |= variables
            if is_soft:
                soft.append(i)
        return "".join(f"(declare-fun {v} () Real)\n" for v in sorted(declared)) + "\n".join(texts) + "\n", soft

    def _text(self, c: Any) -> tuple[str, frozenset[str]]:
        """A constraint's SMT-LIB text and its variables, computed once per term."""
        hit = self._texts.get(id(c))
        if hit is None or hit[0] is not c:
            text = c.sexpr()
            tokens = set(text.replace("(", " ").replace(")", " ").split())
            hit = (c, text, frozenset(t for t in tokens if _VARIABLE.fullmatch(t)))
            self._texts[id(c)] = hit
        return hit[1], hit[2]
