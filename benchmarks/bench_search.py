"""Search throughput on this machine: exhaustive rounds and canonical states per second
(Algorithm 1, modulo similarity), random and Hypothesis executions per second.

Run: ``python benchmarks/bench_search.py [--seconds S]``.
"""

from __future__ import annotations

import argparse
import random
import sys
import time
from pathlib import Path

sys.path.insert(0, str(Path(__file__).resolve().parent.parent))

from verify.model.generators import configuration  # noqa: E402
from verify.model.model import Model  # noqa: E402
from verify.searches.explore import explore  # noqa: E402
from verify.searches.hypothesis_search import hypothesis_search  # noqa: E402
from verify.searches.random_search import random_search  # noqa: E402


def main() -> None:
    ap = argparse.ArgumentParser(description=__doc__.splitlines()[0])
    ap.add_argument("--seconds", type=float, default=10.0)
    args = ap.parse_args()

    rng = random.Random(7)
    model = Model("fsync", 4, (2, 2), True, None)
    t0 = time.perf_counter()
    rounds = distinct = 0
    while time.perf_counter() - t0 < args.seconds:
        out = explore("gather42", None, model, configuration(rng, 4), 4, time.monotonic() + args.seconds)
        rounds += out.states
        distinct += out.distinct
    t = time.perf_counter() - t0
    print(f"exhaustive (Algorithm 1, depth 4): {rounds / t:.0f} rounds/s, {distinct / t:.0f} canonical states/s")

    for alg, claim in (("gather42", "hull"), ("golines", "lemma-7/bounded")):
        t0 = time.perf_counter()
        out = random_search(claim, alg, None, args.seconds, 0, max_runs=10**6)
        t = time.perf_counter() - t0
        per = "10 rounds" if alg == "gather42" else "120 events"
        print(f"random search ({alg}, {per} each): {out.stats['runs'] / t:.1f} executions/s")
        t0 = time.perf_counter()
        h = hypothesis_search(claim, alg, None, args.seconds, 0, max_examples=300)
        t = time.perf_counter() - t0
        print(f"Hypothesis search ({alg}): {int(h.stats['examples']) / t:.1f} executions/s")  # type: ignore[call-overload]


if __name__ == "__main__":
    main()
