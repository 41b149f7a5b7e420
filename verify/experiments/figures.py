"""The reproduction's figures, drawn with matplotlib (floats: pictures decide nothing)."""

from __future__ import annotations

import io
import math
from typing import TYPE_CHECKING, Any

import matplotlib

matplotlib.use("Agg")
import matplotlib.pyplot as plt  # noqa: E402

from algorithms.geometry.constructive import convex_hull  # noqa: E402

if TYPE_CHECKING:
    from verify.experiments.sweep import Results

__all__ = ["all_figures"]


def _png(fig: Any) -> bytes:
    buf = io.BytesIO()
    # Fixed metadata: the same numbers give the same bytes.
    fig.savefig(buf, format="png", dpi=100, metadata={"Software": None})
    plt.close(fig)
    return buf.getvalue()


def _collinear(res: Results) -> bytes:
    run = res.collinear
    fig, ax = plt.subplots(figsize=(6, 4))
    ax.plot(range(len(run.widths)), run.widths, label="horizontal span (max x - min x)")
    ax.plot(range(len(run.heights)), run.heights, label="vertical span (max y - min y)")
    ax.set_xlabel("synchronous round")
    ax.set_ylabel("span")
    ax.set_title("(4,2) FSYNC, Algorithm 1, collinear start (exact)")
    ax.legend()
    ax.grid(alpha=0.3)
    fig.tight_layout()
    return _png(fig)


def _area(res: Results) -> bytes:
    fig, ax = plt.subplots(figsize=(6, 4))
    ax.plot(range(len(res.areas)), res.areas, label="convex hull area")
    ax.set_xlabel("synchronous round")
    ax.set_ylabel("area")
    ax.set_title("(4,2) FSYNC, Algorithm 1, non-collinear start (exact)")
    ax.legend()
    ax.grid(alpha=0.3)
    fig.tight_layout()
    return _png(fig)


def _snapshots(res: Results) -> bytes:
    states = res.noncollinear.states
    assert states is not None
    last = len(states) - 1
    rounds = sorted({min(r, last) for r in (0, 15, 27)})
    fig, axes = plt.subplots(1, len(rounds), figsize=(4 * len(rounds), 4), squeeze=False)
    xs0 = [float(p.x) for p in states[0]]
    ys0 = [float(p.y) for p in states[0]]
    pad = 0.05 * max(max(xs0) - min(xs0), max(ys0) - min(ys0), 1e-9)
    for ax, r in zip(axes[0], rounds, strict=True):
        xs = [float(p.x) for p in states[r]]
        ys = [float(p.y) for p in states[r]]
        hull = convex_hull(states[r])
        if len(hull) >= 3:
            ax.fill([float(p.x) for p in hull], [float(p.y) for p in hull], alpha=0.2)
        ax.scatter(xs, ys, s=30)
        ax.set_xlim(min(xs0) - pad, max(xs0) + pad)
        ax.set_ylim(min(ys0) - pad, max(ys0) + pad)
        ax.set_aspect("equal")
        ax.set_title(f"round {r}")
    fig.suptitle("(4,2) FSYNC, non-collinear start")
    fig.tight_layout()
    return _png(fig)


def _convergence(res: Results, seeds: int) -> bytes:
    ex = res.experiment
    fig, ax = plt.subplots(figsize=(6.5, 4.2))
    for v in ex.variants:
        for which, style in (("horizontal", "-o"), ("vertical", "--s")):
            pts = [(n, res.average(v, n, which, seeds)[0]) for n in ex.ns]
            ns = [n for n, m in pts if m is not None]
            ms = [m for _, m in pts if m is not None]
            ax.plot(ns, ms, style, markersize=3, label=f"{which}, {v}")
    ax.set_xlabel("N (robots)")
    ax.set_ylabel(f"mean steps to < {float(ex.threshold):g}")
    ax.set_title(f"(N,K) Algorithm 2, K in [1, N-2], float mode: {seeds}-run averages")
    ax.legend(fontsize=8)
    ax.grid(alpha=0.3)
    fig.tight_layout()
    return _png(fig)


def _movement(res: Results) -> bytes:
    run = res.movement
    states = run.states
    assert states is not None
    last = len(states) - 1
    marks = [0, last // 3, last]
    x0 = [float(p.x) for p in states[0]]
    y0 = [float(p.y) for p in states[0]]
    # 60-degree lines up from the leftmost and rightmost robots, meeting at T.
    left, right = min(x0), max(x0)
    yl, yr = y0[x0.index(left)], y0[x0.index(right)]
    s3 = math.sqrt(3)
    # y = yl + s3 (x - left) and y = yr - s3 (x - right) meet at tx.
    tx = (yr - yl + s3 * (left + right)) / (2 * s3)
    ty = yl + s3 * (tx - left)
    tpx, tpy = paper_gathering_point(x0, y0)
    allx = [float(p.x) for c in states for p in c] + [tx, tpx]
    ally = [float(p.y) for c in states for p in c] + [ty, tpy]
    pad = 0.03 * max(max(allx) - min(allx), max(ally) - min(ally))
    fig, axes = plt.subplots(1, 3, figsize=(13, 5))
    for ax, m in zip(axes, marks, strict=True):
        for i in range(len(states[0])):
            ax.plot(
                [float(c[i].x) for c in states[: m + 1]],
                [float(c[i].y) for c in states[: m + 1]],
                lw=0.6,
                color="0.6",
            )
        ax.scatter([float(p.x) for p in states[m]], [float(p.y) for p in states[m]], s=12, color="k", zorder=3)
        ax.plot([left, tx, right], [yl, ty, yr], color="tab:blue", lw=1.2)
        ax.scatter([tpx], [tpy], marker="*", s=90, color="tab:red", zorder=4)
        ax.set_xlim(min(allx) - pad, max(allx) + pad)
        ax.set_ylim(min(ally) - pad, max(ally) + pad)
        ax.set_aspect("equal")
        ax.set_title(f"step {m}")
    fig.suptitle(
        f"(N,K) Algorithm 2, N = {run.model.n}, K in [1, {run.model.n - 2}] per activation (float mode)\n"
        "blue: 60-degree lines up from the leftmost and rightmost robots; red star: the point T of Theorem 2's proof"
    )
    fig.tight_layout()
    return _png(fig)


def paper_gathering_point(xs: list[float], ys: list[float]) -> tuple[float, float]:
    """T of the proof of Theorem 2: sqrt3/2 d above the top line, d the distance of its extreme robots."""
    top = max(ys)
    on_top = [x for x, y in zip(xs, ys, strict=True) if y == top]
    d = max(on_top) - min(on_top)
    return (max(on_top) + min(on_top)) / 2, top + math.sqrt(3) / 2 * d


def all_figures(res: Results) -> dict[str, bytes]:
    """File name -> PNG bytes."""
    ex = res.experiment
    return {
        "fsync42_collinear_span.png": _collinear(res),
        "fsync42_hull_area.png": _area(res),
        "fsync42_snapshots.png": _snapshots(res),
        f"nk_convergence_{ex.few_seeds}_runs.png": _convergence(res, ex.few_seeds),
        f"nk_convergence_{ex.seeds}_runs.png": _convergence(res, ex.seeds),
        f"nk_movement_n{run_n(res)}.png": _movement(res),
    }


def run_n(res: Results) -> int:
    return res.movement.model.n
