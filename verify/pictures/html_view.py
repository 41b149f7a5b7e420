"""A self-contained HTML page of an execution: inline SVG drawn by inline script.

The page needs nothing from the network: the execution is embedded as JSON (floats to
place marks, exact numbers as text for the tooltips), and a slider chooses the state
drawn. Every robot is an SVG circle with the id ``robot-I``; hovering a robot or a
destination shows its exact coordinates.
"""

from __future__ import annotations

import html
import json
import re
from typing import Any

from algorithms.field import format_number
from algorithms.geometry.point import Point
from verify.pictures.scene import Execution, Segment, caption

__all__ = ["page_data", "render_html"]


def _pt(p: Point) -> list[Any]:
    return [float(p.x), float(p.y), f"({format_number(p.x)}, {format_number(p.y)})"]


def _seg(s: Segment) -> list[float]:
    return [float(s.a.x), float(s.a.y), float(s.b.x), float(s.b.y)]


def page_data(execution: Execution) -> dict[str, Any]:
    """What the page's script draws, as JSON-ready values."""
    model = execution.trace.model
    variant = f" ({execution.trace.variant})" if execution.trace.variant else ""
    frames = []
    for f in execution.frames:
        looks = [
            {
                "robot": look.robot,
                "seen": list(look.seen),
                "dest": _pt(look.dest),
                "stop": _pt(look.stop_at) if look.stop_at != look.dest else None,
                "go": [_seg(s) for s in look.go_lines],
                "top": format_number(look.top) if look.top is not None else None,
                "apex": look.apex is not None,
            }
            for look in f.looks
        ]
        levels = [[float(y), format_number(y)] for y in execution.levels(f.index)] if execution.golines else []
        frames.append(
            {
                "caption": caption(execution, f.index),
                "repeated": f.repeated,
                "pos": [_pt(p) for p in f.positions],
                "looks": looks,
                "cycles": [{"robot": i, "seg": _seg(s), "dest": _pt(s.b)} for i, s in f.cycles],
                "levels": levels,
            }
        )
    loop = execution.loop
    return {
        "title": execution.title,
        "subtitle": f"{execution.trace.algorithm}{variant}, {model.scheduler.upper()}, n = {model.n}, "
        f"k = {model.k[0]}..{model.k[1]}",
        "unit": execution.unit,
        "n": execution.n,
        "bounds": list(execution.bounds),
        "loopFrom": loop.to if loop is not None and loop.valid else None,
        "extremal": [_seg(s) for s in execution.extremal],
        "extremalT": _pt(execution.extremal_t) if execution.extremal_t is not None else None,
        "frames": frames,
    }


def _json_for_script(data: Any) -> str:
    # Inside <script>, "<", ">" and "&" are escaped so no text can close the element.
    text = json.dumps(data, ensure_ascii=True, allow_nan=False)
    return text.replace("<", "\\u003c").replace(">", "\\u003e").replace("&", "\\u0026")


def render_html(execution: Execution, start: int = 0) -> str:
    """The page, starting at state ``start``."""
    data = page_data(execution)
    data["start"] = start
    fill = {"@TITLE@": html.escape(execution.title), "@DATA@": _json_for_script(data), "@SCRIPT@": _SCRIPT}
    # one pass: a placeholder inside the data (a title, say) is not expanded again
    return re.sub("@TITLE@|@DATA@|@SCRIPT@", lambda m: fill[m.group(0)], _TEMPLATE)


_TEMPLATE = """<!DOCTYPE html>
<html lang="en">
<head>
<meta charset="utf-8">
<title>@TITLE@</title>
<style>
body { font-family: sans-serif; margin: 1em; color: #222; }
h1 { font-size: 1.1em; margin: 0; }
#subtitle, #caption { font-size: 0.85em; color: #444; white-space: pre-line; }
#controls { margin: 0.5em 0; }
#controls input[type=range] { width: 420px; vertical-align: middle; }
#tip { position: fixed; pointer-events: none; background: #ffffe8; border: 1px solid #999;
       padding: 2px 6px; font: 12px monospace; display: none; }
svg { border: 1px solid #ddd; background: #fff; }
.legend { font-size: 0.8em; color: #444; }
</style>
</head>
<body>
<h1 id="title"></h1>
<div id="subtitle"></div>
<div id="controls">
<button id="prev" type="button">&#9664;</button>
<input id="step" type="range" min="0" max="0" value="0" aria-label="state">
<button id="next" type="button">&#9654;</button>
<button id="play" type="button">play</button>
<span id="step-label"></span>
</div>
<div id="caption"></div>
<svg id="view" xmlns="http://www.w3.org/2000/svg" width="640" height="640" viewBox="0 0 640 640"></svg>
<div class="legend">Circles: robots (hover for exact coordinates); arrows: whom each robot saw in its Look;
crosses and dashed lines: computed destinations (bar: where the move stops); thin lines: trajectories, hollow
circles: final positions; orange band: the repeated part of a loop. Algorithm 2: grey lines are the robots'
horizontal levels (top and bottom darker), green dotted lines the Go-lines, blue dashed lines the extremal
lines of the initial configuration, meeting at T.</div>
<div id="tip"></div>
<script type="application/json" id="execution-data">@DATA@</script>
<script>
@SCRIPT@
</script>
</body>
</html>
"""

_SCRIPT = r"""
"use strict";
(function () {
  const data = JSON.parse(document.getElementById("execution-data").textContent);
  const NS = "http://www.w3.org/2000/svg";
  const SIZE = 640;
  const PALETTE = ["#1f77b4", "#d62728", "#2ca02c", "#9467bd", "#ff7f0e",
                   "#8c564b", "#e377c2", "#17becf", "#bcbd22", "#7f7f7f"];
  const colour = (i) => PALETTE[i % PALETTE.length];
  const [x0, x1, y0, y1] = data.bounds;
  const sx = (x) => ((x - x0) / (x1 - x0)) * SIZE;
  const sy = (y) => SIZE - ((y - y0) / (y1 - y0)) * SIZE;
  const svg = document.getElementById("view");
  const tip = document.getElementById("tip");
  const slider = document.getElementById("step");
  const label = document.getElementById("step-label");
  const last = data.frames.length - 1;
  document.getElementById("title").textContent = data.title;
  document.getElementById("subtitle").textContent = data.subtitle;

  function el(name, attrs, parent) {
    const node = document.createElementNS(NS, name);
    for (const [k, v] of Object.entries(attrs)) node.setAttribute(k, String(v));
    if (parent) parent.appendChild(node);
    return node;
  }
  function hover(node, text) {
    el("title", {}, node).textContent = text;
    node.addEventListener("mousemove", (ev) => {
      tip.textContent = text;
      tip.style.left = ev.clientX + 12 + "px";
      tip.style.top = ev.clientY + 12 + "px";
      tip.style.display = "block";
    });
    node.addEventListener("mouseleave", () => { tip.style.display = "none"; });
  }
  function line(parent, x, y, u, v, attrs) {
    return el("line", Object.assign({x1: sx(x), y1: sy(y), x2: sx(u), y2: sy(v)}, attrs), parent);
  }
  function cross(parent, p, c, text) {
    const g = el("g", {"class": "destination"}, parent);
    const X = sx(p[0]), Y = sy(p[1]), r = 5;
    el("line", {x1: X - r, y1: Y - r, x2: X + r, y2: Y + r, stroke: c, "stroke-width": 2.5}, g);
    el("line", {x1: X - r, y1: Y + r, x2: X + r, y2: Y - r, stroke: c, "stroke-width": 2.5}, g);
    el("circle", {cx: X, cy: Y, r: 7, fill: "transparent"}, g);
    hover(g, text);
    return g;
  }

  const defs = el("defs", {}, svg);
  for (let i = 0; i < Math.min(data.n, PALETTE.length); i++) {
    const m = el("marker", {id: "arrow-" + i, viewBox: "0 0 10 10", refX: 10, refY: 5,
      markerWidth: 7, markerHeight: 7, orient: "auto-start-reverse"}, defs);
    el("path", {d: "M 0 0 L 10 5 L 0 10 z", fill: PALETTE[i]}, m);
  }
  // The parts that do not change with the step: extremal lines, trajectories, loop band.
  const fixed = el("g", {id: "fixed"}, svg);
  for (const s of data.extremal) {
    line(fixed, s[0], s[1], s[2], s[3], {stroke: "#3050ff", "stroke-width": 1.2, "stroke-dasharray": "6 4"});
  }
  if (data.extremalT) {
    const t = data.extremalT;
    const g = el("g", {id: "extremal-t"}, fixed);
    el("circle", {cx: sx(t[0]), cy: sy(t[1]), r: 5, fill: "#3050ff"}, g);
    el("text", {x: sx(t[0]) + 7, y: sy(t[1]) - 5, fill: "#3050ff", "font-size": 13}, g).textContent = "T";
    hover(g, "T, where the extremal lines of state 0 meet: " + t[2]);
  }
  for (let i = 0; i < data.n; i++) {
    const pts = data.frames.map((f) => sx(f.pos[i][0]) + "," + sy(f.pos[i][1]));
    if (data.loopFrom !== null) {
      el("polyline", {points: pts.slice(data.loopFrom).join(" "), fill: "none", stroke: "#ffb000",
        "stroke-opacity": 0.35, "stroke-width": 10, "stroke-linecap": "round", "stroke-linejoin": "round",
        "class": "loop-band"}, fixed);
    }
    el("polyline", {points: pts.join(" "), fill: "none", stroke: colour(i), "stroke-opacity": 0.45,
      "stroke-width": 1.2}, fixed);
    const end = data.frames[last].pos[i];
    const g = el("g", {}, fixed);
    el("circle", {cx: sx(end[0]), cy: sy(end[1]), r: 6, fill: "none", stroke: colour(i), "stroke-opacity": 0.6}, g);
    hover(g, "robot " + i + " at the end: " + end[2]);
  }
  const layer = el("g", {id: "state"}, svg);

  function draw(k) {
    const f = data.frames[k];
    while (layer.firstChild) layer.removeChild(layer.firstChild);
    for (const [y, exact] of f.levels) {
      const isEdge = y === f.levels[0][0] || y === f.levels[f.levels.length - 1][0];
      const g = el("g", {"class": "level"}, layer);
      line(g, x0, y, x1, y, {stroke: isEdge ? "#606060" : "#b0b0b0", "stroke-width": isEdge ? 1.4 : 0.8});
      line(g, x0, y, x1, y, {stroke: "transparent", "stroke-width": 6});
      hover(g, "horizontal level y = " + exact);
    }
    for (const c of f.cycles) {
      line(layer, c.seg[0], c.seg[1], c.seg[2], c.seg[3],
        {stroke: colour(c.robot), "stroke-dasharray": "5 4", "stroke-width": 1});
      cross(layer, c.dest, colour(c.robot), "robot " + c.robot + " is on its way to " + c.dest[2]);
    }
    for (const look of f.looks) {
      const c = colour(look.robot);
      const own = f.pos[look.robot];
      for (const j of look.seen) {
        const p = f.pos[j];
        const dx = sx(p[0]) - sx(own[0]), dy = sy(p[1]) - sy(own[1]);
        const len = Math.hypot(dx, dy) || 1, cut = Math.min(10, len / 3);
        el("line", {x1: sx(own[0]) + dx * cut / len, y1: sy(own[1]) + dy * cut / len,
          x2: sx(p[0]) - dx * cut / len, y2: sy(p[1]) - dy * cut / len, stroke: c, "stroke-width": 1.3,
          "stroke-opacity": 0.8, "marker-end": "url(#arrow-" + (look.robot % PALETTE.length) + ")",
          "class": "sight"}, layer);
      }
      for (const s of look.go) {
        line(layer, s[0], s[1], s[2], s[3], {stroke: "#00a000", "stroke-width": 1.6, "stroke-dasharray": "2 3",
          "class": "go-line"});
      }
      line(layer, own[0], own[1], look.dest[0], look.dest[1], {stroke: c, "stroke-width": 1.3,
        "stroke-dasharray": "6 3"});
      let text = "robot " + look.robot + " computes " + look.dest[2];
      if (look.top !== null) text += " (topmost line seen: y = " + look.top + ")";
      if (look.apex) text += " (the apex T of its equilateral triangle)";
      cross(layer, look.dest, c, text);
      if (look.stop) {
        const g = el("g", {}, layer);
        el("circle", {cx: sx(look.stop[0]), cy: sy(look.stop[1]), r: 3, fill: c}, g);
        hover(g, "robot " + look.robot + " stops at " + look.stop[2]);
      }
    }
    f.pos.forEach((p, i) => {
      const g = el("g", {}, layer);
      const circle = el("circle", {id: "robot-" + i, cx: sx(p[0]), cy: sy(p[1]), r: 8, fill: colour(i),
        stroke: "#000", "stroke-width": 0.8, "data-exact": p[2]}, g);
      if (data.n <= 24) {
        el("text", {x: sx(p[0]) - 4, y: sy(p[1]) - 11, "font-size": 12}, g).textContent = String(i);
      }
      hover(circle, "robot " + i + ": " + p[2]);
    });
    label.textContent = "state " + k + " of " + last + (f.repeated ? " (repeated part)" : "");
    document.getElementById("caption").textContent = f.caption;
  }

  slider.max = String(last);
  slider.value = String(data.start);
  slider.addEventListener("input", () => draw(Number(slider.value)));
  const go = (d) => {
    slider.value = String(Math.max(0, Math.min(last, Number(slider.value) + d)));
    draw(Number(slider.value));
  };
  document.getElementById("prev").addEventListener("click", () => go(-1));
  document.getElementById("next").addEventListener("click", () => go(1));
  let timer = null;
  document.getElementById("play").addEventListener("click", (ev) => {
    if (timer !== null) { clearInterval(timer); timer = null; ev.target.textContent = "play"; return; }
    ev.target.textContent = "pause";
    timer = setInterval(() => {
      const k = Number(slider.value) >= last ? 0 : Number(slider.value) + 1;
      slider.value = String(k);
      draw(k);
    }, 700);
  });
  draw(data.start);
})();
"""
