"""What ``verify show`` writes: a picture of an execution, in the format its path names.

PNG, SVG and GIF are drawn by :mod:`verify.pictures.drawing`, HTML by
:mod:`verify.pictures.html_view`, both from the exact :class:`~verify.pictures.scene.Execution`.
"""

from __future__ import annotations

import os
from collections.abc import Callable
from pathlib import Path
from typing import BinaryIO

from verify.claims.replay import ReplayResult
from verify.errors import UsageError
from verify.files import write_atomic as write_file_atomic
from verify.model.trace import Trace
from verify.pictures.scene import MAX_FRAMES, Execution, build_execution, load_execution

#: Output formats, chosen by the suffix of the output path.
FORMATS = ("png", "svg", "gif", "html")


def write_atomic(path: str | os.PathLike[str], write: Callable[[BinaryIO], object], overwrite: bool = True) -> None:
    """Write a picture atomically (verify.files.write_atomic), into a folder that exists;
    without ``overwrite`` an existing file is kept (FileExistsError)."""
    p = Path(path)
    folder = p.parent if str(p.parent) else Path(".")
    if not folder.is_dir():
        raise UsageError(f"no such folder: {folder}")
    write_file_atomic(p, write, overwrite)


def output_format(path: str | os.PathLike[str]) -> str:
    """The format named by the suffix of ``path`` (UsageError for any other)."""
    suffix = Path(path).suffix.lower().lstrip(".")
    if suffix not in FORMATS:
        got = f"'.{suffix}'" if suffix else "no suffix"
        raise UsageError(
            f"cannot tell the picture format from {got}; use one of " + ", ".join(f".{f}" for f in FORMATS)
        )
    return suffix


def write_picture(
    execution: Execution, path: str | os.PathLike[str], step: int | None = None, overwrite: bool = True
) -> str:
    """Draw ``execution`` to ``path`` in the format of its suffix; returns the format.
    Without ``overwrite`` an existing file is kept (FileExistsError).

    PNG and SVG show one state (``step``, default 0: the initial configuration with the
    first step's views and destinations) over the whole trajectories; GIF and HTML show
    every state (``step`` is then the one the HTML slider starts at).
    """
    fmt = output_format(path)
    last = len(execution.frames) - 1
    if step is not None and not 0 <= step <= last:
        raise UsageError(f"--step {step} is outside 0..{last} (the states of this execution)")
    if fmt in ("gif", "html") and len(execution.frames) > MAX_FRAMES:
        raise UsageError(
            f"{len(execution.frames)} states are more than the {MAX_FRAMES} an animation holds; "
            "draw one state as .png or .svg with --step"
        )
    if fmt == "html":
        from verify.pictures.html_view import render_html

        text = render_html(execution, step or 0).encode("utf-8")
        write_atomic(path, lambda fh: fh.write(text), overwrite)
    else:
        from verify.pictures import drawing

        if fmt == "gif":
            write_atomic(path, lambda fh: drawing.write_gif(execution, fh), overwrite)
        else:
            write_atomic(path, lambda fh: drawing.write_still(execution, step or 0, fh, fmt), overwrite)
    return fmt


def show(
    source: Trace | ReplayResult | str | os.PathLike[str],
    out: str | os.PathLike[str] | None = None,
    step: int | None = None,
) -> Execution:
    """An execution ready to draw; written to ``out`` (``.png``, ``.svg``, ``.gif`` or
    ``.html``) when given, as ``verify show`` writes it.

    ``source``: a trace, a replay result or a trace file. The trace is validated and
    re-executed exactly first. In Jupyter the returned execution displays itself as the
    HTML viewer (a step slider, exact coordinates on hover).

    >>> execution = show("counterexamples/theorem-1-8e985c382cef.json")
    >>> len(execution.frames), execution.unit, execution.loop.never_gathers
    (2, 'step', True)
    """
    if isinstance(source, ReplayResult):
        if source.trace is None or not source.valid:
            raise UsageError(f"{source.file}: not a valid trace: {source.error}")
        execution = build_execution(source.trace, source.file)
    elif isinstance(source, Trace):
        execution = build_execution(source)
    else:
        execution = load_execution(source)
    if out is not None:
        write_picture(execution, out, step)
    return execution
