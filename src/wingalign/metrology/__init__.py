"""wingalign.metrology: from laser-tracker points to the wing's posture.

Point files (reading), the rigid fit with weights, locked DOF and outlier rejection,
its statistics (covariance, Monte Carlo), registration. May import
:mod:`wingalign.model` and :mod:`wingalign.core`.
"""
