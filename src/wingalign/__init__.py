"""wingalign: plan, check and simulate the posture alignment of a wing held by N
three-axis positioners (an N-PPPS redundantly actuated parallel mechanism).

Quick start::

    import wingalign
    cell = wingalign.load_cell(None)          # the built-in paper-2009 case
    run = wingalign.simulate(cell, rate=1000)  # arrays (T, N, 3), SI units

Many different moves of one cell at once (the compiled kernel, vectorised across moves)::

    batch = wingalign.simulate_many(cell, starts, targets, durations, samples=201)
    # starts, targets: (M, 6) postures; durations: (M,) s; batch.torque: (M, T, N, 3) N m

Every public name is imported on first use: ``import wingalign`` loads no numpy, and
``simulate_many`` (:func:`wingalign.core.kernel.simulate_many`) the first time it is asked
for (the kernel needs numba).
"""
from __future__ import annotations

from wingalign._version import __version__
from wingalign.core.registry import register_distribution
from wingalign.model.errors import InputError

__all__ = ["Cell", "CellError", "InputError", "Run", "load_cell", "simulate", "simulate_many", "__version__"]

# "optimal" by its path: simulate(cell, distribution="optimal") imports wingalign.check.optimal
# on first use (importing wingalign.check registers the function itself)
register_distribution("optimal", "wingalign.check.optimal:simulate_optimal")

#: public names loaded on first use, with their home module: ``import wingalign`` (and the
#: command line's ``--help``) loads neither numpy nor numba until a name is asked for
_LAZY = {
    "Cell": "wingalign.model.cell",
    "CellError": "wingalign.model.cell",
    "load_cell": "wingalign.model.cell",
    "Run": "wingalign.core.run",
    "simulate": "wingalign.core.simulate",
    "simulate_many": "wingalign.core.kernel",
}


def __getattr__(name: str):
    home = _LAZY.get(name)
    if home is None:
        raise AttributeError(f"module {__name__!r} has no attribute {name!r}")
    import importlib

    value = getattr(importlib.import_module(home), name)
    globals()[name] = value  # later look-ups skip this function
    return value


def __dir__():
    return sorted(set(globals()) | set(_LAZY))
