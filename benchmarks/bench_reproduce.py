"""Wall time of `verify reproduce` (the paper's Section 7) against its 10-minute target.

Runs :func:`verify.experiments.sweep.results` with the full configuration (two worker processes
for the float sweep) and prints the time of each part and the ratio to the target.
Nothing is written. Run: ``python benchmarks/bench_reproduce.py [--quick]``.
"""

from __future__ import annotations

import argparse
import sys
import time
from pathlib import Path

sys.path.insert(0, str(Path(__file__).resolve().parent.parent))

from verify.experiments.sweep import FULL, QUICK, results  # noqa: E402

TARGET_SECONDS = 600.0


def main() -> None:
    ap = argparse.ArgumentParser(description=__doc__.splitlines()[0])
    ap.add_argument("--quick", action="store_true", help="the tests' small configuration")
    args = ap.parse_args()
    ex = QUICK if args.quick else FULL
    t0 = time.perf_counter()
    res = results(ex)
    wall = time.perf_counter() - t0
    parts = ", ".join(f"{k} {v:.1f} s" for k, v in res.seconds.items())
    print(f"{ex.name} configuration, {ex.processes} process(es): {parts}")
    print(f"wall time {wall:.1f} s; target {TARGET_SECONDS:.0f} s; ratio {wall / TARGET_SECONDS:.2f}")


if __name__ == "__main__":
    main()
