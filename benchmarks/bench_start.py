"""CPU seconds the light commands take to start, against baselines measured in the same run.

Each command runs in a fresh interpreter, several times; its CPU time (user + system) is
read from ``resource.getrusage(RUSAGE_CHILDREN)`` around the child, so the clock of a busy
machine does not enter, and the median is kept. The baselines are an empty interpreter,
``import algorithms`` (the exact kernel every command needs) and the eager import of the whole
package (every public name of ``verify``, which ``import verify`` did before its names were
imported on first use); each command is printed with its ratio to ``import algorithms`` and to
the eager import. ``verify --version``, ``verify list`` and ``verify replay`` of a small file
should stay under 0.3 s (README, Speed); tests/test_start.py checks what they import.

Run: ``python benchmarks/bench_start.py [--repeat N]``.
"""

from __future__ import annotations

import argparse
import os
import resource
import statistics
import subprocess
import sys
from pathlib import Path

ROOT = Path(__file__).resolve().parent.parent
FIG10 = "counterexamples/theorem-1-8e985c382cef.json"

BASELINES = {
    "python -c pass": ["-c", "pass"],
    "import algorithms": ["-c", "import algorithms"],
    "eager import of verify": ["-c", "import verify\nfor name in verify.__all__: getattr(verify, name)"],
}
COMMANDS = {
    "verify --version": ["-m", "verify", "--version"],
    "verify list": ["-m", "verify", "list"],
    f"verify replay {Path(FIG10).name}": ["-m", "verify", "replay", FIG10],
}


def cpu_seconds(args: list[str]) -> float:
    """User + system CPU seconds of one run of ``python ARGS`` in the repository's folder."""
    env = {**os.environ, "PYTHONPATH": str(ROOT)}
    before = resource.getrusage(resource.RUSAGE_CHILDREN)
    subprocess.run([sys.executable, *args], cwd=ROOT, env=env, check=True, capture_output=True)
    after = resource.getrusage(resource.RUSAGE_CHILDREN)
    return (after.ru_utime - before.ru_utime) + (after.ru_stime - before.ru_stime)


def median_seconds(args: list[str], repeat: int) -> float:
    return statistics.median(cpu_seconds(args) for _ in range(repeat))


def main() -> None:
    parser = argparse.ArgumentParser(description=__doc__.splitlines()[0])
    parser.add_argument("--repeat", type=int, default=5, help="runs of each command (default 5; the median is kept)")
    args = parser.parse_args()
    cpu_seconds(BASELINES["import algorithms"])  # warm the file cache and the bytecode
    base = {name: median_seconds(argv, args.repeat) for name, argv in BASELINES.items()}
    light, eager = base["import algorithms"], base["eager import of verify"]
    print(f"CPU seconds (user + system), median of {args.repeat} fresh interpreters each")
    print(f"{'':<44} {'seconds':>8} {'/ algorithms':>13} {'/ eager':>8}")
    for name, seconds in base.items():
        print(f"{name:<44} {seconds:8.3f} {seconds / light:13.2f} {seconds / eager:8.2f}")
    for name, argv in COMMANDS.items():
        seconds = median_seconds(argv, args.repeat)
        print(f"{name:<44} {seconds:8.3f} {seconds / light:13.2f} {seconds / eager:8.2f}")


if __name__ == "__main__":
    main()
