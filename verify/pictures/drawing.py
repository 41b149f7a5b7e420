"""PNG, SVG and GIF pictures of an execution, drawn with matplotlib (Agg, no display).

Coordinates are exact numbers converted to float here only to place marks on the page;
nothing drawn feeds back into a decision. Each robot's marker is an SVG group with the
id ``robot-I``, so a picture can be inspected (and tested) by robot.
"""

from __future__ import annotations

import io
import textwrap
from typing import Any, BinaryIO

from matplotlib.axes import Axes
from matplotlib.backends.backend_agg import FigureCanvasAgg
from matplotlib.figure import Figure
from matplotlib.lines import Line2D
from PIL import Image

from algorithms.geometry.point import Point
from verify.pictures.scene import Execution, caption

__all__ = ["draw_frame", "robot_colour", "write_gif", "write_still"]

_PALETTE = (
    "#1f77b4",
    "#d62728",
    "#2ca02c",
    "#9467bd",
    "#ff7f0e",
    "#8c564b",
    "#e377c2",
    "#17becf",
    "#bcbd22",
    "#7f7f7f",
)
LOOP_COLOUR = "#ffb000"
GO_COLOUR = "#00a000"
EXTREMAL_COLOUR = "#3050ff"
#: Robot labels are written only up to this many robots (beyond, they would hide the picture).
LABEL_LIMIT = 24
GIF_MS_PER_FRAME = 700


def robot_colour(i: int) -> str:
    return _PALETTE[i % len(_PALETTE)]


def _xy(p: Point) -> tuple[float, float]:
    return float(p.x), float(p.y)


def _golines_overlay(ax: Axes, execution: Execution, index: int) -> list[Any]:
    handles: list[Any] = []
    levels = execution.levels(index)
    for y in levels:
        ax.axhline(float(y), color="#b0b0b0", lw=0.6, zorder=1)
    ax.axhline(float(levels[-1]), color="#606060", lw=1.2, ls="-", zorder=1)
    ax.axhline(float(levels[0]), color="#606060", lw=1.2, ls="-", zorder=1)
    handles.append(Line2D([], [], color="#606060", lw=1.2, label="horizontal levels (top, bottom darker)"))
    for s in execution.extremal:
        (xa, ya), (xb, yb) = _xy(s.a), _xy(s.b)
        ax.plot([xa, xb], [ya, yb], color=EXTREMAL_COLOUR, lw=1.2, ls="--", zorder=1)
    if execution.extremal_t is not None:
        tx, ty = _xy(execution.extremal_t)
        ax.plot([tx], [ty], marker="*", ms=12, color=EXTREMAL_COLOUR, zorder=3, ls="none")
        ax.annotate("T", (tx, ty), textcoords="offset points", xytext=(6, 4), color=EXTREMAL_COLOUR)
        handles.append(
            Line2D([], [], color=EXTREMAL_COLOUR, ls="--", marker="*", label="extremal lines of state 0, meeting at T")
        )
    if any(look.go_lines for look in execution.frames[index].looks):
        handles.append(Line2D([], [], color=GO_COLOUR, ls=":", lw=1.5, label="Go-lines up to the topmost line seen"))
    return handles


def draw_frame(ax: Axes, execution: Execution, index: int) -> None:
    """Draw state ``index`` of ``execution`` into ``ax``."""
    frame = execution.frames[index]
    frames = execution.frames
    n = execution.n
    x0, x1, y0, y1 = execution.bounds
    ax.set_xlim(x0, x1)
    ax.set_ylim(y0, y1)
    ax.set_aspect("equal")
    ax.grid(True, color="#eeeeee", lw=0.5)
    handles: list[Any] = []
    if execution.golines:
        handles += _golines_overlay(ax, execution, index)
    # Trajectories over the whole execution; the repeated part of a loop highlighted.
    loop = execution.loop
    for i in range(n):
        xs = [float(f.positions[i].x) for f in frames]
        ys = [float(f.positions[i].y) for f in frames]
        ax.plot(xs, ys, color=robot_colour(i), lw=1.0, alpha=0.45, zorder=2)
        if loop is not None and loop.valid:
            ax.plot(
                xs[loop.to :], ys[loop.to :], color=LOOP_COLOUR, lw=7, alpha=0.35, zorder=1.5, solid_capstyle="round"
            )
        if index != len(frames) - 1:
            ax.plot(xs[-1:], ys[-1:], marker="o", ms=7, mfc="none", mec=robot_colour(i), alpha=0.6, zorder=2, ls="none")
    handles.append(Line2D([], [], color="#777777", lw=1.0, label="trajectories (hollow: final positions)"))
    if loop is not None and loop.valid:
        handles.append(Line2D([], [], color=LOOP_COLOUR, lw=7, alpha=0.35, label="repeated part of the loop"))
    # ASYNC: robots inside a cycle, on their way from where they looked to their destination.
    for i, seg in frame.cycles:
        (xa, ya), (xb, yb) = _xy(seg.a), _xy(seg.b)
        ax.plot([xa, xb], [ya, yb], color=robot_colour(i), lw=1, ls="--", alpha=0.8, zorder=3)
        ax.plot([xb], [yb], marker="x", ms=8, color=robot_colour(i), zorder=4, ls="none")
    # The Looks taken in this state: who saw whom, and the destination computed.
    for look in frame.looks:
        c = robot_colour(look.robot)
        ox, oy = _xy(look.own)
        for j in look.seen:
            tx, ty = _xy(frame.positions[j])
            ax.annotate(
                "",
                xy=(tx, ty),
                xytext=(ox, oy),
                arrowprops={"arrowstyle": "-|>", "color": c, "lw": 1.0, "alpha": 0.7, "shrinkA": 6, "shrinkB": 8},
                zorder=4,
            )
        for seg in look.go_lines:
            (xa, ya), (xb, yb) = _xy(seg.a), _xy(seg.b)
            ax.plot([xa, xb], [ya, yb], color=GO_COLOUR, ls=":", lw=1.5, zorder=3)
        dx, dy = _xy(look.dest)
        if look.dest != look.own:
            ax.plot([ox, dx], [oy, dy], color=c, ls="--", lw=1.2, zorder=3)
        ax.plot([dx], [dy], marker="x", ms=9, mew=2, color=c, zorder=5, ls="none")
        if look.stop_at != look.dest:
            sx, sy = _xy(look.stop_at)
            ax.plot([sx], [sy], marker="|", ms=10, mew=2, color=c, zorder=5, ls="none")
        if look.apex is not None:
            ax.annotate("apex T", (dx, dy), textcoords="offset points", xytext=(6, -12), color=c, fontsize=8)
    if frame.looks:
        handles.append(Line2D([], [], color="#555555", marker=">", lw=1, label="who saw whom (arrow: seen robot)"))
        handles.append(
            Line2D([], [], color="#555555", marker="x", ls="--", lw=1, label="computed destination (| = stop)")
        )
    for i, p in enumerate(frame.positions):
        px, py = _xy(p)
        ax.plot([px], [py], marker="o", ms=9, color=robot_colour(i), mec="black", mew=0.6, zorder=6, gid=f"robot-{i}")
        if n <= LABEL_LIMIT:
            ax.annotate(str(i), (px, py), textcoords="offset points", xytext=(-4, 7), fontsize=9, zorder=7)
    ax.legend(handles=handles, loc="upper center", bbox_to_anchor=(0.5, -0.04), ncol=2, fontsize=7, frameon=False)
    ax.set_title(caption(execution, index), fontsize=8, loc="left")


def _figure(execution: Execution, index: int) -> Figure:
    fig = Figure(figsize=(7.5, 9), dpi=100)
    FigureCanvasAgg(fig)
    title = "\n".join(textwrap.wrap(execution.title, 90)[:2])
    model = execution.trace.model
    variant = f" ({execution.trace.variant})" if execution.trace.variant else ""
    fig.suptitle(
        f"{title}\n{execution.trace.algorithm}{variant}, {model.scheduler.upper()}, n = {model.n}, "
        f"k = {model.k[0]}..{model.k[1]}",
        fontsize=9,
    )
    ax = fig.add_subplot(1, 1, 1)
    draw_frame(ax, execution, index)
    # A fixed layout (not tight_layout) so that every frame of a GIF has the same geometry.
    fig.subplots_adjust(left=0.08, right=0.97, top=0.85, bottom=0.15)
    return fig


def write_still(execution: Execution, index: int, fh: BinaryIO, fmt: str) -> None:
    """One state as PNG or SVG."""
    import matplotlib

    fig = _figure(execution, index)
    with matplotlib.rc_context({"svg.hashsalt": "verify-show", "svg.fonttype": "path"}):
        fig.savefig(fh, format=fmt, metadata={"Date": None} if fmt == "svg" else None)


def write_gif(execution: Execution, fh: BinaryIO) -> None:
    """Every state, one frame each, as an animated GIF."""
    images: list[Image.Image] = []
    for index in range(len(execution.frames)):
        fig = _figure(execution, index)
        buf = io.BytesIO()
        fig.savefig(buf, format="png")
        buf.seek(0)
        with Image.open(buf) as im:
            images.append(im.convert("RGB").convert("P", palette=Image.Palette.ADAPTIVE, colors=255))
    images[0].save(
        fh, format="GIF", save_all=True, append_images=images[1:], duration=GIF_MS_PER_FRAME, loop=0, optimize=False
    )
