"""Recorded sessions with known numbers (a real SQLite records file, rows written through
the records' own models) for the history tests: the trend, the filters, the cell page."""
from __future__ import annotations

import datetime as dt

from wingalign.session import models as m

T0 = dt.datetime(2026, 12, 1, 8, 0, tzinfo=dt.timezone.utc)


def add_session(records, cell: str, day: int, deviations_mm, *, moves: int | None = None, outcome: str = "in_tolerance",
                virtual: bool = False, hours: float = 1.0) -> int:
    """A session of ``cell`` started ``day`` days after T0, one iteration per measured
    deviation (mm, the last one is what the session left), a move between measurements
    (``moves`` executions in all, default one fewer than the measurements); its id."""
    started = T0 + dt.timedelta(days=day)
    moves = len(deviations_mm) - 1 if moves is None else moves
    with records.session() as s, s.begin():
        row = m.Session(cell_name=cell, cell_source=None, cell_text="", cell_sha256="0" * 64, software_version="test",
                        operator="anna", started_at=started, ended_at=started + dt.timedelta(hours=hours), outcome=outcome,
                        target=[0.0] * 6, tolerance={"position": 1e-4, "angle": None, "confidence": 0.95}, max_iterations=5,
                        nominal={"names": []}, tracker="sim" if virtual else "/srv/tracker",
                        controller="sim" if virtual else "opc.tcp://cell:4840", settings={})
        s.add(row)
        s.flush()
        for k, d in enumerate(deviations_mm):
            it = m.Iteration(session_id=row.id, number=k, started_at=started, step="done", deviation_max=d * 1e-3,
                             in_tolerance=d < 0.1, confidence=0.99)
            s.add(it)
            s.flush()
            s.add(m.Measurement(iteration_id=it.id, at=started, source="test", unit="mm"))
            if k < moves:
                plan = m.Plan(iteration_id=it.id, at=started, start=[0.0] * 6, target=[0.0] * 6, parameters={}, plan_hash="0" * 64,
                              verdict="go", violations=[], check={})
                s.add(plan)
                s.flush()
                s.add(m.Execution(iteration_id=it.id, plan_id=plan.id, started_at=started, ended_at=started, controller=row.controller,
                                  completed=True, detail={}))
        return row.id
