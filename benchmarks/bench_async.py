"""One exact ASYNC run of Algorithm 2: N = 49 robots, a random adversary, 10,000 events.

Prints the time per event (simulation, and exact replay of the recorded trace) and how
the size of the exact coordinates grows over the run: the bits of the largest numerator
or denominator among all coordinates, sampled every 1,000 events. The random adversary
advances robots only to fractions k/4 of their segments, which keeps that growth in
check; every Go-line construction stays in Q(sqrt3).

Run: ``python benchmarks/bench_async.py [--n 49] [--events 10000] [--seed 1]``.
"""

from __future__ import annotations

import argparse
import random
import sys
import time
from fractions import Fraction
from pathlib import Path

sys.path.insert(0, str(Path(__file__).resolve().parent.parent))

from algorithms.field import QSqrt3, exact  # noqa: E402
from algorithms.geometry import point  # noqa: E402
from algorithms.registry import get_algorithm  # noqa: E402
from verify.claims.replay import replay_trace  # noqa: E402
from verify.model.adversary import random_event  # noqa: E402
from verify.model.asynchrony import apply_event, initial_state  # noqa: E402
from verify.model.model import Model  # noqa: E402
from verify.model.trace import Trace  # noqa: E402


def bits(x: QSqrt3) -> int:
    """Bits of the largest integer in x's reduced form a + b*sqrt3."""
    a, b = x.a, x.b
    return max(
        abs(a.numerator).bit_length(),
        a.denominator.bit_length(),
        abs(b.numerator).bit_length(),
        b.denominator.bit_length(),
    )


def main() -> None:
    ap = argparse.ArgumentParser(description=__doc__.splitlines()[0])
    ap.add_argument("--n", type=int, default=49)
    ap.add_argument("--events", type=int, default=10_000)
    ap.add_argument("--seed", type=int, default=1)
    args = ap.parse_args()

    rng = random.Random(args.seed)
    n = args.n
    initial = tuple(point(Fraction(rng.randint(0, 1000), 10), Fraction(rng.randint(0, 1000), 10)) for _ in range(n))
    model = Model("async", n, (1, n - 2), False, exact(1) / 10, "y-axis")
    alg = get_algorithm("golines")

    state = initial_state(initial)
    events, growth = [], []
    t0 = time.perf_counter()
    for k in range(1, args.events + 1):
        e = random_event(state, model, alg, None, rng)
        state = apply_event(state, e, alg, None, model)
        events.append(e)
        if k % 1000 == 0 or k == args.events:
            growth.append((k, max(bits(c) for p in state.positions for c in p)))
    t_sim = time.perf_counter() - t0

    trace = Trace(alg.id, None, model, initial, (), events=tuple(events))
    t0 = time.perf_counter()
    result = replay_trace(trace)
    t_replay = time.perf_counter() - t0
    assert result.valid, result.error

    xs = [float(p.x) for p in state.positions]
    ys = [float(p.y) for p in state.positions]
    print(f"N = {n}, K in [1, {n - 2}], {args.events} events, seed {args.seed}")
    print(
        f"simulate: {t_sim / args.events * 1e6:.0f} us/event; exact replay: {t_replay / args.events * 1e6:.0f} us/event"
    )
    print("largest coefficient (bits) after k events: " + ", ".join(f"{k}: {b}" for k, b in growth))
    print(
        f"final horizontal width {max(xs) - min(xs):.3g}, vertical span {max(ys) - min(ys):.3g}, "
        f"gathered: {result.gathered_at is not None}"
    )


if __name__ == "__main__":
    main()
