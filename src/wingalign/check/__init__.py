"""wingalign.check: is a planned move allowed?

Limit checks with their margins (one home for "broken"), the optimal force
distribution (a QP per sample, DAQP) and the fastest feasible duration. May import
:mod:`wingalign.model`, :mod:`wingalign.core` and :mod:`wingalign.io.jsonplain`.
"""
