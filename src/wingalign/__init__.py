"""wingalign: plan, check and simulate the posture alignment of a wing held by N
three-axis positioners (an N-PPPS redundantly actuated parallel mechanism).

Quick start::

    import wingalign
    cell = wingalign.load_cell(None)          # the built-in paper-2009 case
    run = wingalign.simulate(cell, rate=1000)  # arrays (T, N, 3), SI units
"""
from __future__ import annotations

from .cell import Cell, CellError, load_cell
from .errors import InputError
from .simulate import Run, simulate

__version__ = "0.1.0"

__all__ = ["Cell", "CellError", "InputError", "Run", "load_cell", "simulate", "__version__"]
