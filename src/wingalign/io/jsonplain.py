"""Plain-JSON form of nested results: numpy arrays and scalars to Python lists and numbers,
non-finite floats to None (JSON null; plotly.js reads null as a gap).

Shared by the JSON writers (results.write_json, checks.CheckResult.to_json,
fastest.FastestResult.to_dict, the report page's embedded data). Imports numpy only.
"""
from __future__ import annotations

import numpy as np

__all__ = ["to_plain"]


def to_plain(o):
    """``o`` with dict keys as str, tuples and arrays as lists, numpy scalars as Python
    bool/int/float and NaN/inf as None, recursively; any other value as is."""
    if isinstance(o, dict):
        return {str(k): to_plain(v) for k, v in o.items()}
    if isinstance(o, (list, tuple)):
        return [to_plain(v) for v in o]
    if isinstance(o, np.ndarray):
        return to_plain(o.tolist())
    if isinstance(o, (float, np.floating)):
        v = float(o)
        return v if np.isfinite(v) else None
    if isinstance(o, np.integer):
        return int(o)
    if isinstance(o, np.bool_):
        return bool(o)
    return o
