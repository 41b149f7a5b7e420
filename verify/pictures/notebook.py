"""Executions, traces and replay results shown inline in Jupyter: the HTML viewer of
``verify show`` in an iframe.

:func:`notebook_html` is the HTML a notebook shows for an object; :func:`register_formatters`
tells a running IPython to use it for :class:`~verify.pictures.scene.Execution`,
:class:`~verify.model.trace.Trace` and :class:`~verify.claims.replay.ReplayResult` (the
lower wings know nothing of pictures, so the display is registered from here). Outside
IPython nothing happens.
"""

from __future__ import annotations

import html
import sys
from typing import Any

from verify.claims.replay import ReplayResult
from verify.model.trace import Trace
from verify.pictures.html_view import render_html
from verify.pictures.scene import Execution, build_execution

__all__ = ["notebook_html", "register_formatters"]

#: Height of the inline viewer, in pixels (the page: title, slider, a 520-pixel drawing, caption).
HEIGHT = 760


def notebook_html(obj: Execution | Trace | ReplayResult) -> str:
    """The viewer's page in an iframe (``srcdoc``: its script runs in its own document).

    >>> from verify.model.trace_reader import load_trace
    >>> page = notebook_html(load_trace("counterexamples/theorem-1-8e985c382cef.json"))
    >>> page.startswith("<iframe") and "srcdoc=" in page
    True
    """
    if isinstance(obj, ReplayResult):
        if obj.trace is None or not obj.valid:
            return f"<pre>{html.escape(obj.file)}: INVALID: {html.escape(str(obj.error))}</pre>"
        execution = build_execution(obj.trace, obj.file)
    elif isinstance(obj, Trace):
        execution = build_execution(obj)
    else:
        execution = obj
    page = render_html(execution)
    return (
        f'<iframe srcdoc="{html.escape(page, quote=True)}" style="width: 100%; height: {HEIGHT}px; '
        f'border: 0;" title="{html.escape(execution.title, quote=True)}"></iframe>'
    )


def _formatter(obj: Any) -> str:
    return notebook_html(obj)


def register_formatters() -> bool:
    """Register the inline viewer with a running IPython; False when there is none."""
    ipython = sys.modules.get("IPython")
    shell = ipython.get_ipython() if ipython is not None else None  # type: ignore[attr-defined]
    if shell is None:
        return False
    formatter = shell.display_formatter.formatters["text/html"]
    for cls in (Execution, Trace, ReplayResult):
        formatter.for_type(cls, _formatter)
    return True
