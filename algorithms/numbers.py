"""Which numbers a robogram computes with: the exact field, or floats for screening.

The algorithms use +, -, *, / by an int and comparisons on coordinates, and a few
constants (sqrt3). A :class:`Numbers` value carries those constants, so the same
robogram code runs exactly (the default, the only mode that decides anything) or over
Python floats (fast screening and plots), chosen explicitly by the caller.

>>> EXACT.sqrt3 * EXACT.sqrt3 == 3
True
>>> round(FLOAT.sqrt3 ** 2, 12)
3.0
"""

from __future__ import annotations

import math
from dataclasses import dataclass
from typing import Any

from algorithms.field import SQRT3

__all__ = ["EXACT", "FLOAT", "Numbers"]


@dataclass(frozen=True, slots=True)
class Numbers:
    """A number kind: its name and the constants the algorithms need in it."""

    name: str
    sqrt3: Any
    inv_sqrt3: Any

    @property
    def is_exact(self) -> bool:
        return self.name == "exact"


#: Q(sqrt3), decided exactly.
EXACT = Numbers("exact", SQRT3, SQRT3 / 3)
#: Python floats: never for a verdict.
FLOAT = Numbers("float", math.sqrt(3), 1 / math.sqrt(3))
