"""wingalign.check: is a planned move allowed?

Limit checks with their margins (one home for "broken") and their refinement between
samples (`refine`: many Brent minimisations at once), the optimal force
distribution (a QP per sample, DAQP) and the fastest feasible duration. May import
:mod:`wingalign.model`, :mod:`wingalign.core` and :mod:`wingalign.io.jsonplain`.

The "optimal" distribution is registered with
:func:`wingalign.core.registry.register_distribution` by ``import wingalign``, by path
(``wingalign.check.optimal:simulate_optimal``, loaded on first use), so
``simulate(cell, distribution="optimal")`` works while core never imports check, and
importing this package loads no numpy (the command line's ``--help`` stays light).
"""
