"""The session page's pictures, read from the records: the deviation figures
(:mod:`wingalign.station.deviation`) and the live move panel with its history
(:mod:`wingalign.station.livefig`): the recorded feedback of the last execution, or the
feed of the move running now.
"""
from __future__ import annotations

import functools
import tomllib

import numpy as np

from wingalign.session import models as m

__all__ = ["deviation_of", "zones_of", "live_of", "cell_of"]


@functools.lru_cache(maxsize=8)
def cell_of(text: str, source: str):
    """The recorded cell (its file's text) parsed."""
    from wingalign.model.cell import parse_cell

    return parse_cell(tomllib.loads(text), source=source)


def _vectors(fit: m.FitRecord | None) -> dict | None:
    if fit is None:
        return None
    return ((fit.detail or {}).get("deviation") or {}).get("vectors")


def deviation_of(records, session_id: int) -> dict:
    """The deviation figures of a session ({} before any fit): before the first move (the
    first measurement) and after the last (the last measurement, when a move came between)."""
    from wingalign.station.deviation import deviation_figures

    with records.session() as s:
        row = s.get(m.Session, session_id)
        if row is None:
            return {}
        fits = [f for it in row.iterations for f in it.fits]
        moved = any(it.executions for it in row.iterations)
        nominal, target, tol = row.nominal or {}, list(row.target), float(row.tolerance["position"])
        before = _vectors(fits[0]) if fits else None
        after = _vectors(fits[-1]) if moved and len(fits) > 1 else None
    names, xyz = nominal.get("names") or [], nominal.get("xyz")
    if not names or xyz is None:
        return {}
    return deviation_figures(names, xyz, target, tol, before, after)


def zones_of(detail: dict) -> dict:
    """The picture of the key characteristics in their zones (a session with a join; {} otherwise),
    from every measurement on record (:mod:`wingalign.station.zonefig`)."""
    from wingalign.station.zonefig import zone_figure

    return zone_figure([(z["iteration"], z["characteristics"]) for z in detail.get("zones") or []])


def live_of(records, session_id: int, job) -> dict | None:
    """The live panel of a session: None unless a move runs or one is on record; else
    {panel (livefig.panel), history, running, cup margin}."""
    from wingalign.station import livefig

    running = job is not None and job.running
    with records.session() as s:
        row = s.get(m.Session, session_id)
        if row is None:
            return None
        its = [it for it in row.iterations if it.executions]
        if not its and not running:
            return None
        it = its[-1] if its else row.iterations[-1]
        ex = it.executions[-1] if it.executions else None
        text, source, start = row.cell_text, row.cell_source or row.cell_name, it.joint_before
        fb = None if ex is None or ex.feedback_file_id is None else s.get(m.File, ex.feedback_file_id)
        fb_path = None if fb is None else records.resolve(fb.path)
        cup = None if ex is None else ex.min_cup_margin
        plans = [pl for pl in it.plans] or [pl for i2 in row.iterations for pl in i2.plans]
        plan_start = list(plans[-1].start) if plans else None
        plan_target = list(plans[-1].target) if plans else None
    try:
        cell = cell_of(text, source)
    except Exception:  # noqa: BLE001 - a recorded cell this version cannot read: no panel layout, said so
        return {"error": "the recorded cell file cannot be read by this version: no live panel"}
    axes = livefig.axis_names(cell)
    planned = planned_end = None
    if plan_start is not None:  # before the first sample: where the plan starts the axes (and ends them: the scale)
        from wingalign.core.kinematics import joint_positions

        joints = lambda u: dict(zip(axes, (float(v) for v in np.ravel(joint_positions(cell, np.asarray(u, float))))))  # noqa: E731
        planned, planned_end = joints(plan_start), joints(plan_target)
    if running:
        samples = [e[1] for e in job.since(0)]
        start = start or (samples[0]["joint"] if samples else planned)
        history = livefig.backlog(samples, axes, livefig.start_vector(axes, start))
        source_text = "this move, as it runs"
    elif fb_path is not None and fb_path.is_file():
        import pyarrow.parquet as pq

        table = pq.read_table(fb_path)
        start = start or livefig.first_joints(table, axes) or planned
        history = livefig.recorded(table, len(axes), livefig.start_vector(axes, start))
        source_text = "the recorded feedback of the last move"
    else:
        history, source_text = livefig.backlog([], axes), "no feedback was recorded"
    if planned_end is not None and planned is not None and start is not None:  # the plan's displacement, from where the move started
        planned_end = {a: start[a] + planned_end[a] - planned[a] if start.get(a) is not None else None for a in axes}
    return {"panel": livefig.panel(cell, start, planned_end), "history": history, "running": running, "source": source_text,
            "cup_margin": cup}
