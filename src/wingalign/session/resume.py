"""A session's inputs as recorded, and back: what ``--resume`` continues from.

:func:`session_info` is the row ``begin_session`` records (the cell file's text and hash,
the nominal points, target, tolerance, options); :func:`setup_from_session` rebuilds the
:class:`~wingalign.session.steps.Setup` from it, and :func:`resume_point` says where the
loop goes on (the next iteration number, the moves already made, the encoder positions
last recorded).
"""
from __future__ import annotations

import hashlib
from pathlib import Path

import numpy as np

from wingalign.metrology.pointfile import PointSet
from wingalign.session.estimate import MoveUncertainty
from wingalign.session.steps import FitOptions, PlanOptions, Setup
from wingalign.session.tolerance import Tolerance

__all__ = ["session_info", "setup_from_session", "resume_point", "cell_text"]


def cell_text(cell) -> tuple[str, str | None]:
    """(text of the cell file, its path): the file the cell was loaded from (the built-in
    paper case's own copy when it has no path)."""
    from wingalign.model.cell import builtin_cell_path

    src = Path(cell.source) if cell.source else builtin_cell_path()
    if not src.is_file():
        src = builtin_cell_path()
    return src.read_text(encoding="utf-8"), str(src)


def session_info(setup: Setup, *, operator: str, tracker: str, controller: str, settings: dict) -> dict:
    """The ``sessions`` row of a new session (see :class:`wingalign.session.models.Session`)."""
    from wingalign._version import __version__

    text, source = cell_text(setup.cell)
    nom = setup.nominal
    return {
        "cell_name": setup.cell.name, "cell_source": source, "cell_text": text,
        "cell_sha256": hashlib.sha256(text.encode("utf-8")).hexdigest(), "software_version": __version__, "operator": operator,
        "target": np.asarray(setup.target, dtype=float), "tolerance": setup.tolerance.to_dict(),
        "max_iterations": int(setup.max_iterations),
        "nominal": {"names": list(nom.names), "xyz": nom.xyz, "sigma": nom.sigma, "source": nom.source, "unit": nom.unit,
                    "read": nom.description},
        "tracker": tracker, "controller": controller,
        "settings": {**settings, "fit": setup.fit.to_dict(), "plan": setup.plan.to_dict(),
                     "max_measurements": int(setup.max_measurements), "move_uncertainty": setup.move.to_dict(),
                     **({} if setup.join is None else {"join": setup.join.to_dict()})},
    }


def setup_from_session(row) -> Setup:
    """The :class:`Setup` a recorded session was run with (its cell from the recorded text)."""
    import tomllib

    from wingalign.model.cell import parse_cell

    cell = parse_cell(tomllib.loads(row.cell_text), source=row.cell_source or f"session {row.id}")
    n = row.nominal
    sig = None if n.get("sigma") is None else np.array(n["sigma"], dtype=float)
    nominal = PointSet(names=tuple(n["names"]), xyz=np.array(n["xyz"], dtype=float), sigma=sig,
                       lines=tuple(range(2, 2 + len(n["names"]))), source=n.get("source", "nominal"), unit=n.get("unit", "mm"))
    tol = Tolerance(**row.tolerance)
    s = row.settings or {}
    join = None
    if s.get("join"):
        from wingalign.session.join import join_from_dict

        join = join_from_dict(s["join"], nominal)
    return Setup(cell=cell, nominal=nominal, target=np.array(row.target, dtype=float), tolerance=tol,
                 fit=FitOptions(**s.get("fit", {})), plan=PlanOptions(**s.get("plan", {})), max_iterations=row.max_iterations,
                 max_measurements=int(s.get("max_measurements", Setup.max_measurements)),
                 move=MoveUncertainty(**s.get("move_uncertainty", {})), join=join)


def resume_point(row) -> dict:
    """{"first_number": next iteration number, "moves_done": executions sent so far,
    "last_joint": {"P1.x": m} the encoders last recorded (or None), "measurements_done":
    tracker uses so far (they count towards max_measurements)}."""
    its = list(row.iterations)
    moves = sum(len(it.executions) for it in its)
    last = None
    for it in its:
        if it.joint_before:
            last = it.joint_before
        for ex in it.executions:
            if ex.completed is not None and ex.final_joint:
                last = ex.final_joint
    return {"first_number": (its[-1].number + 1) if its else 0, "moves_done": moves, "last_joint": last,
            "measurements_done": sum(len(it.measurements) for it in its)}
