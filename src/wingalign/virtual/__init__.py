"""wingalign.virtual: a virtual cell to drive, and a virtual laser tracker to measure it.

* :mod:`wingalign.virtual.geometry`: :class:`CalibrationErrors`, :func:`true_cell` (the
  cell file's geometry with drawn errors).
* :mod:`wingalign.virtual.tracker`: :class:`TrackerSpec`, :class:`VirtualTracker`
  (ASME B89.4.19-style noise, dropout; measures a :class:`~wingalign.metrology.pointfile.PointSet`).
* :mod:`wingalign.virtual.cell`: :class:`VirtualCell`, the wing on the true cell, moved
  by the servo model (:mod:`wingalign.servo.stepper`) from its actual state.

May import model, core, metrology, check and servo; never I/O servers, plotting, rich or typer.
"""
from __future__ import annotations

from wingalign.virtual.geometry import CalibrationErrors, true_cell  # noqa: F401
from wingalign.virtual.tracker import TrackerSpec, VirtualTracker  # noqa: F401


def __getattr__(name: str):
    # VirtualCell needs the compiled servo kernel (numba): loaded on first use
    if name == "VirtualCell":
        from wingalign.virtual.cell import VirtualCell

        return VirtualCell
    raise AttributeError(f"module {__name__!r} has no attribute {name!r}")


__all__ = ["CalibrationErrors", "true_cell", "TrackerSpec", "VirtualTracker", "VirtualCell"]
