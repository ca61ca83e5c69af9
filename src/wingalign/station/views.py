"""Formatting for the pages (Jinja2 filters): SI values shown in the shop's units."""
from __future__ import annotations

import datetime as dt
import json
import math

__all__ = ["FILTERS", "mm", "deg", "angle", "when", "tojson_script"]


def _finite(v) -> bool:
    return isinstance(v, (int, float)) and not isinstance(v, bool) and math.isfinite(v)


def mm(v, digits: int = 3) -> str:
    """m -> "1.234 mm" ("-" for None)."""
    return f"{v * 1e3:.{digits}f} mm" if _finite(v) else "-"


def um(v, digits: int = 1) -> str:
    return f"{v * 1e6:.{digits}f} µm" if _finite(v) else "-"


def deg(v, digits: int | None = None) -> str:
    """rad -> the angle in the display unit (model.display: deg unless WINGALIGN_ANGLE_UNIT
    says otherwise), at its rounding; ``digits`` is kept for old templates and ignored."""
    return angle(v)


def posture(U) -> str:
    """A posture (6,) (m, rad, Euler 313) as X mm and rx, ry, rz about the cell's axes (report.markup.posture_text)."""
    from wingalign.report.markup import posture_text

    if U is None or len(U) != 6:
        return "-"
    return posture_text(U)


def angle(v) -> str:
    """rad -> the angle in the display unit (model.display: the terminal's and the reports' too)."""
    from wingalign.model.display import format_angle

    return format_angle(v) if _finite(v) else "-"


def newton(v, digits: int = 1) -> str:
    return f"{v:.{digits}f} N" if _finite(v) else "-"


def pct(v, digits: int = 1) -> str:
    return f"{100 * v:.{digits}f} %" if _finite(v) else "-"


def when(v) -> str:
    """A UTC timestamp (datetime or ISO 8601 text) as "2026-12-16 03:10:05 UTC"."""
    if isinstance(v, str):
        try:
            v = dt.datetime.fromisoformat(v)
        except ValueError:
            return v
    if isinstance(v, dt.datetime):
        return v.astimezone(dt.timezone.utc).strftime("%Y-%m-%d %H:%M:%S UTC")
    return "-" if v is None else str(v)


def tojson_script(obj) -> str:
    """JSON for a ``<script type="application/json">`` block: ``<``, ``>``, ``&`` escaped
    so no data (a point name) can close the block. Marked safe by the template."""
    from markupsafe import Markup

    text = json.dumps(obj, allow_nan=False, default=str)
    return Markup(text.replace("<", "\\u003c").replace(">", "\\u003e").replace("&", "\\u0026"))


FILTERS = {"mm": mm, "um": um, "deg": deg, "angle": angle, "posture": posture, "newton": newton, "pct": pct, "when": when, "tojson_script": tojson_script}
