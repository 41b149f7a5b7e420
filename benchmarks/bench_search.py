"""Search throughput on this machine, against a baseline revision in the same run.

Run: ``python benchmarks/bench_search.py [--baseline REV] [--starts N] [--seconds S]``.

The exhaustive search (``verify.searches.explore``) plays one fixed workload per
algorithm with today's code and with the baseline's (checked out into a temporary git
worktree, default 13c2dd0): the same starting configurations, depth, model and stop
fractions. Each side runs in its own child process (benchmarks/search_workload.py). The
two must reach the same set of configurations (compared in one exact canonical form
modulo the model's frame group), apply the same number of rounds and find the same
executions; the line of each algorithm then gives the ratio of canonical states per
second. Then today's random and Hypothesis searches, in executions per second.
"""

from __future__ import annotations

import argparse
import json
import os
import random
import subprocess
import sys
import tempfile
import time
from fractions import Fraction
from pathlib import Path
from typing import Any

ROOT = Path(__file__).resolve().parent.parent
sys.path.insert(0, str(ROOT))

from algorithms.field import exact, format_number, parse_number  # noqa: E402
from algorithms.geometry import Point  # noqa: E402
from algorithms.geometry.canonical import similarity_key  # noqa: E402
from verify.model.generators import SHAPES, configuration  # noqa: E402

BASELINE = "13c2dd0"

#: name, algorithm, model, depth, stop fractions, and the seed of the starts
WORKLOADS: tuple[tuple[str, str, dict[str, Any], int, tuple[str, ...], str], ...] = (
    (
        "Algorithm 1, FSYNC, rigid moves",
        "gather42",
        {"scheduler": "fsync", "n": 4, "k": [2, 2], "rigid": True, "agreement": "none"},
        6,
        (),
        "bench/gather42/rigid",
    ),
    (
        "Algorithm 1, FSYNC, stops at 1/2",
        "gather42",
        {"scheduler": "fsync", "n": 4, "k": [2, 2], "rigid": False, "agreement": "none"},
        2,
        ("1/2",),
        "bench/gather42/stops",
    ),
    (
        "Algorithm 2, SSYNC rounds, y-axis agreement",
        "golines",
        {"scheduler": "ssync", "n": 4, "k": [1, 2], "rigid": True, "agreement": "y-axis"},
        3,
        (),
        "bench/golines/rigid",
    ),
)


def _job(
    checkout: Path, algorithm: str, model: dict[str, Any], depth: int, stops: tuple[str, ...], starts: list[Any]
) -> dict[str, Any]:
    full = {"delta": "1/10", "view_rule": "others", **model}
    return {
        "checkout": str(checkout),
        "algorithm": algorithm,
        "model": full,
        "depth": depth,
        "stops": list(stops),
        "starts": starts,
    }


def _run(checkout: Path, job: dict[str, Any], tmp: Path, tag: str) -> dict[str, Any]:
    job_file, out_file = tmp / f"{tag}-job.json", tmp / f"{tag}-out.json"
    job_file.write_text(json.dumps(job))
    env = {**os.environ, "PYTHONPATH": str(checkout)}
    subprocess.run(
        [sys.executable, str(ROOT / "benchmarks" / "search_workload.py"), str(job_file), str(out_file)],
        check=True,
        env=env,
        cwd=tmp,
    )
    result: dict[str, Any] = json.loads(out_file.read_text())
    return result


def _classes(reached: list[Any], agreement: str) -> set[object]:
    return {similarity_key(tuple(Point(parse_number(x), parse_number(y)) for x, y in c), agreement) for c in reached}


def _complete(result: dict[str, Any]) -> list[int | None]:
    """Rounds applied per start, for the searches that ended without a finding."""
    return [r if f is None else None for r, f in zip(result["rounds"], result["findings"], strict=True)]


def _finding(data: dict[str, Any] | None) -> object:
    return None if data is None else (data.get("initial"), data.get("steps"), data.get("loop"))


def _starts(
    algorithm: str, model: dict[str, Any], depth: int, stops: tuple[str, ...], seed: str, count: int, max_rounds: int
) -> list[Any]:
    """Generated starting configurations whose whole search tree (to the depth) has more
    than one round and at most ``max_rounds``: the workload is complete on both sides,
    so both must reach exactly the same configurations."""
    from verify.model.model import Model
    from verify.searches.explore import explore

    full = {"delta": "1/10", "view_rule": "others", **model}
    m = Model(
        full["scheduler"],
        full["n"],
        tuple(full["k"]),
        full["rigid"],
        parse_number(full["delta"]),
        full["agreement"],
        full["view_rule"],
    )
    fractions = tuple(parse_number(f) for f in stops)
    rng = random.Random(seed)
    chosen = []
    for _ in range(50 * count):
        start = configuration(rng, 4, SHAPES)
        out = explore(
            algorithm, None, m, start, depth, time.monotonic() + 600, stops=fractions, max_states=max_rounds + 1
        )
        if 1 < out.states <= max_rounds:
            chosen.append([[format_number(p.x), format_number(p.y)] for p in start])
            if len(chosen) == count:
                break
    return chosen


def compare(baseline: Path, starts_per: int, max_rounds: int, tmp: Path) -> bool:
    """Run each workload on both checkouts; print one line per algorithm. True when the
    two agree on every workload."""
    agree = True
    for name, algorithm, model, depth, stops, seed in WORKLOADS:
        starts = _starts(algorithm, model, depth, stops, seed, starts_per, max_rounds)
        now = _run(ROOT, _job(ROOT, algorithm, model, depth, stops, starts), tmp, "now")
        then = _run(baseline, _job(baseline, algorithm, model, depth, stops, starts), tmp, "then")
        differences = [
            what
            for what, differs in (
                (
                    "reached configurations",
                    _classes(now["reached"], model["agreement"]) != _classes(then["reached"], model["agreement"]),
                ),
                # a search that ends at a finding counts the rounds of its last node in its own order
                ("rounds applied", _complete(now) != _complete(then)),
                ("classes per start", now["classes"] != then["classes"]),
                ("findings", [_finding(f) for f in now["findings"]] != [_finding(f) for f in then["findings"]]),
            )
            if differs
        ]
        same = not differences
        agree = agree and same
        classes = sum(now["classes"])
        rate_now, rate_then = classes / now["seconds"], classes / then["seconds"]
        found = sum(f is not None for f in now["findings"])
        print(
            f"{name}: {rate_now / rate_then:.1f}x canonical states per second "
            f"({rate_now:.0f}/s against {rate_then:.0f}/s; {classes} classes, {sum(now['rounds'])} rounds, "
            f"{found} finding(s), depth {depth}, {starts_per} starts): "
            + ("identical state sets and findings" if same else "DIFFERENT " + ", ".join(differences))
        )
    return agree


def searches(seconds: float) -> None:
    """Today's random and Hypothesis searches, in executions per second."""
    from verify.searches.hypothesis_search import hypothesis_search
    from verify.searches.random_search import random_search

    for alg, claim in (("gather42", "hull"), ("golines", "lemma-7/bounded")):
        t0 = time.perf_counter()
        out = random_search(claim, alg, None, seconds, 0, max_runs=10**6)
        t = time.perf_counter() - t0
        per = "10 rounds" if alg == "gather42" else "120 events"
        print(f"random search ({alg}, {per} each): {out.stats['runs'] / t:.1f} executions/s")
        t0 = time.perf_counter()
        h = hypothesis_search(claim, alg, None, seconds, 0, max_examples=300)
        t = time.perf_counter() - t0
        print(f"Hypothesis search ({alg}): {int(h.stats['examples']) / t:.1f} executions/s")  # type: ignore[call-overload]


def main() -> None:
    ap = argparse.ArgumentParser(description=__doc__.splitlines()[0])
    ap.add_argument("--baseline", default=BASELINE, help=f"git revision to compare with (default {BASELINE})")
    ap.add_argument("--starts", type=int, default=6, help="starting configurations per workload")
    ap.add_argument("--max-rounds", type=int, default=20000, help="largest search tree of a start, in rounds")
    ap.add_argument("--seconds", type=float, default=10.0, help="seconds for each random and Hypothesis search")
    ap.add_argument("--no-random", action="store_true", help="only the exhaustive search comparison")
    args = ap.parse_args()
    with tempfile.TemporaryDirectory(prefix="bench-search-") as tmp_name:
        tmp = Path(tmp_name)
        worktree = tmp / "baseline"
        subprocess.run(
            ["git", "-C", str(ROOT), "worktree", "add", "--detach", "--quiet", str(worktree), args.baseline], check=True
        )
        try:
            agree = compare(worktree, args.starts, args.max_rounds, tmp)
        finally:
            subprocess.run(["git", "-C", str(ROOT), "worktree", "remove", "--force", str(worktree)], check=False)
    if not args.no_random:
        searches(args.seconds)
    if not agree:
        sys.exit(1)


if __name__ == "__main__":
    exact(Fraction(0))  # the kernel loads before any timing
    main()
