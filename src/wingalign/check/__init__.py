"""wingalign.check: is a planned move allowed?

Limit checks with their margins (one home for "broken"), the optimal force
distribution (a QP per sample, DAQP) and the fastest feasible duration. May import
:mod:`wingalign.model`, :mod:`wingalign.core` and :mod:`wingalign.io.jsonplain`.

Importing it registers the "optimal" distribution with
:func:`wingalign.core.registry.register_distribution` (``import wingalign`` registers it by
path, loaded on first use), so ``simulate(cell, distribution="optimal")`` works while core
never imports check.
"""
from wingalign.check import optimal as _optimal  # noqa: F401  (registers "optimal")
