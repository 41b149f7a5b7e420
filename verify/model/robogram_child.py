"""A fresh interpreter's answers of a robogram: run as a script by :mod:`verify.model.contract`.

It imports the robogram (``module:function``, from the folder it is started in or the
installed packages) and the exact number kernel only, never the toolkit's checks, reads
one JSON document from stdin (a list of observations, each ``[own, others]`` with points
as pairs of number texts) and writes one JSON list back: for each observation, in the
order given, the destinations as pairs of number texts, or ``["raised", NAME]``.
"""

from __future__ import annotations

import importlib
import json
import sys


def main() -> int:
    spec = sys.argv[1]
    sys.path.insert(0, sys.argv[2])  # the folder the robogram is imported from in the parent
    from algorithms.algebraic_text import canonical_text
    from algorithms.field import parse_number
    from algorithms.geometry.point import Point

    module_name, func_name = spec.split(":")
    fn = getattr(importlib.import_module(module_name), func_name)

    def point(pair: list[str]) -> Point:
        return Point(parse_number(pair[0]), parse_number(pair[1]))

    out: list[object] = []
    for own, others in json.load(sys.stdin):
        try:
            got = fn(point(own), tuple(point(p) for p in others), None)
        except Exception as e:  # the robogram's own failure is an answer like any other
            out.append(["raised", type(e).__name__])
            continue
        try:
            got = (got,) if isinstance(got, Point) else tuple(got)
            out.append(sorted({(canonical_text(p.x), canonical_text(p.y)) for p in got}))
        except Exception:  # not exact points: the parent's own check says so in its words
            out.append(["raised", "not exact points"])
    json.dump(out, sys.stdout)
    return 0


if __name__ == "__main__":
    sys.exit(main())
