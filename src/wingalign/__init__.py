"""wingalign: plan, check and simulate the posture alignment of a wing held by N
three-axis positioners (an N-PPPS redundantly actuated parallel mechanism).

Quick start::

    import wingalign
    cell = wingalign.load_cell(None)          # the built-in paper-2009 case
    run = wingalign.simulate(cell, rate=1000)  # arrays (T, N, 3), SI units

Many different moves of one cell at once (the compiled kernel, vectorised across moves)::

    batch = wingalign.simulate_many(cell, starts, targets, durations, samples=201)
    # starts, targets: (M, 6) postures; durations: (M,) s; batch.torque: (M, T, N, 3) N m

``simulate_many`` is :func:`wingalign.core.kernel.simulate_many`, imported on first use (the
kernel needs numba, which ``import wingalign`` does not load).
"""
from __future__ import annotations

from wingalign.model.cell import Cell, CellError, load_cell
from wingalign.model.errors import InputError
from wingalign.core.run import Run
from wingalign.core.simulate import simulate
import wingalign.check  # noqa: E402,F401  registers the "optimal" distribution of simulate()

from wingalign._version import __version__  # noqa: E402

__all__ = ["Cell", "CellError", "InputError", "Run", "load_cell", "simulate", "simulate_many", "__version__"]


def __getattr__(name: str):
    # lazy: wingalign.simulate_many imports the numba kernel only when first asked for
    if name == "simulate_many":
        from wingalign.core.kernel import simulate_many

        globals()[name] = simulate_many  # later look-ups skip this function
        return simulate_many
    raise AttributeError(f"module {__name__!r} has no attribute {name!r}")


def __dir__():
    return sorted(set(globals()) | {"simulate_many"})
