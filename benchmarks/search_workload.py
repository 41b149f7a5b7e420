"""One exhaustive-search workload, run by benchmarks/bench_search.py in a child process
against one checkout of the toolkit (today's, or a baseline's in a git worktree).

Usage: ``PYTHONPATH=CHECKOUT python benchmarks/search_workload.py JOB.json OUT.json``.
The job gives the algorithm, the model, the depth, the stop fractions and the starting
configurations as exact number strings; the result holds the time of a timed pass, the
rounds applied and classes reached per start, each finding as its trace file, and every
configuration the search reached (from a second, recording pass), for the parent to
compare in one canonical form. Written against the parts of the API that both the
baseline and today's code have: ``explore`` and ``Model``, under their old or new
module paths.
"""

from __future__ import annotations

import inspect
import json
import sys
import time
from pathlib import Path
from typing import Any


def _modules() -> tuple[Any, Any, Any, Any]:
    import algorithms.field as field

    try:
        import verify.model.model as model_mod
        import verify.model.trace as trace_mod
        import verify.searches.explore as explore_mod
    except ImportError:  # the baseline's flat layout
        import verify.explore as explore_mod  # type: ignore[no-redef]
        import verify.trace as trace_mod  # type: ignore[no-redef]

        import verify.model as model_mod  # type: ignore[no-redef]
    return field, model_mod, explore_mod, trace_mod


def main() -> None:
    job = json.loads(Path(sys.argv[1]).read_text())
    field, model_mod, explore_mod, trace_mod = _modules()
    root = Path(job["checkout"]).resolve()
    if not Path(explore_mod.__file__).resolve().is_relative_to(root):
        raise SystemExit(f"imported {explore_mod.__file__}, not the checkout {root}")
    from algorithms.geometry import Point

    num = field.parse_number
    m = job["model"]
    model = model_mod.Model(
        m["scheduler"], m["n"], tuple(m["k"]), m["rigid"], num(m["delta"]), m["agreement"], m["view_rule"]
    )
    starts = [tuple(Point(num(x), num(y)) for x, y in c) for c in job["starts"]]
    stops = tuple(num(f) for f in job["stops"])
    explore = explore_mod.explore

    def run(visit: Any = None) -> list[Any]:
        outs = []
        for start in starts:
            kwargs = {"stops": stops}
            if visit is not None:
                kwargs["visit"] = visit
            outs.append(explore(job["algorithm"], None, model, start, job["depth"], time.monotonic() + 3600, **kwargs))
        return outs

    t0 = time.perf_counter()
    outs = run()
    seconds = time.perf_counter() - t0

    reached: list[Any] = []

    def record(config: Any) -> None:
        reached.append([[field.format_number(p.x), field.format_number(p.y)] for p in config])

    if "visit" in inspect.signature(explore).parameters:
        run(record)
    else:  # the baseline keys every configuration it reaches: record them there
        key = explore_mod.canonical_key

        def keyed(config: Any, agreement: str = "none") -> Any:
            record(config)
            return key(config, agreement)

        explore_mod.canonical_key = keyed
        run()
    result = {
        "seconds": seconds,
        "rounds": [o.states for o in outs],
        "classes": [o.distinct for o in outs],
        "findings": [trace_mod.encode_trace(o.found) if o.found is not None else None for o in outs],
        "reached": reached,
    }
    Path(sys.argv[2]).write_text(json.dumps(result))


if __name__ == "__main__":
    main()
