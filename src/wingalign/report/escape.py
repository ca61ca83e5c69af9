"""Escaping user-supplied names (cell, positioners, points, faults) for each renderer.

Names reach four renderers, each with its own markup: the page's HTML (:func:`html`),
plotly's labels, which render a subset of HTML (:func:`plotly`), matplotlib's mathtext,
where ``$`` starts a formula (:func:`mpl`), and JSON inside a ``<script>`` element, where
``</script>`` or ``<!--`` would end or derail it (:func:`script_json`). The terminal's
(rich markup) is :func:`rich.markup.escape`, used by :mod:`wingalign.cli`.
"""
from __future__ import annotations

import html as _html
import json

__all__ = ["html", "plotly", "mpl", "script_json"]


def html(text) -> str:
    """Text for HTML content or attributes: & < > " ' escaped."""
    return _html.escape(str(text), quote=True)


def plotly(text) -> str:
    """Text for a plotly name, title, text or hover label (plotly renders <b>, <a href>,
    <span style> ... in them): & < > as entities, which plotly shows literally, and
    ``%{`` (a hovertemplate field) broken."""
    return _html.escape(str(text), quote=False).replace("%{", "%\u200b{")


def mpl(text) -> str:
    """Text for a matplotlib title, label or legend: ``$`` escaped (no mathtext)."""
    return str(text).replace("$", r"\$")


def script_json(obj) -> str:
    """JSON text safe inside ``<script type="application/json">``: <, >, & and the line
    separators U+2028/9 as \\u escapes (the same JSON value)."""
    text = json.dumps(obj, separators=(",", ":"), allow_nan=False)
    for c, e in (("<", "\\u003c"), (">", "\\u003e"), ("&", "\\u0026"), ("\u2028", "\\u2028"), ("\u2029", "\\u2029")):
        text = text.replace(c, e)
    return text
