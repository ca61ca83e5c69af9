"""The plan's figures and report, rebuilt from the records (the cell file's text and the
plan's start, target and parameters): the same pipeline that planned it, so the plots
show what was checked. The rebuilt set-points' SHA-256 is compared with the recorded
plan hash; a difference is shown on the page, never hidden.
"""
from __future__ import annotations

import threading
import tomllib

import numpy as np

__all__ = ["PlanRuns", "figures_of"]


class PlanRuns:
    """Rebuilt runs of recorded plans, cached by plan id (a few; they are large)."""

    def __init__(self, keep: int = 4):
        self.keep = keep
        self._runs: dict[int, object] = {}
        self._lock = threading.Lock()

    def run(self, plan: dict, cell_text: str, source: str):
        """The :class:`~wingalign.core.simulate.Run` of a recorded plan (dict of
        :meth:`wingalign.station.service.Service.detail`)."""
        with self._lock:
            hit = self._runs.get(plan["id"])
        if hit is not None:
            return hit
        run = _rebuild(plan, cell_text, source)
        with self._lock:
            self._runs[plan["id"]] = run
            while len(self._runs) > self.keep:
                self._runs.pop(next(iter(self._runs)))
        return run


def _rebuild(plan: dict, cell_text: str, source: str):
    from wingalign.core.simulate import simulate
    from wingalign.model.cell import parse_cell

    cell = parse_cell(tomllib.loads(cell_text), source=source)
    p = plan["parameters"]
    moves = {k: p[k] for k in ("duration", "rate", "path") if p.get(k) is not None}
    cell = cell.with_move(start=np.asarray(plan["start"], float), target=np.asarray(plan["target"], float), **moves)
    return simulate(cell, distribution=p.get("distribution") or "min-norm")


def figures_of(run) -> dict:
    """{name: plotly figure dict}: the 3D view of the cell and the per-axis plots, each axis on
    its own data's scale with its limits drawn (or written at the edge when off the scale)."""
    from wingalign.report import figures as rf

    return {"scene": rf.scene_figure(run, frames=40),
            **{q: rf.axis_figure(run, q, max_points=600, scale="data") for q in ("displacement", "force", "torque")}}
