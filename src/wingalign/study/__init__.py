"""wingalign.study: calibration of a cell from tracker measurements, and Monte Carlo
studies of the whole alignment session (Dask).

``calibration`` (identification model, least squares, identifiability), ``calplan``
(well-conditioned joint configurations), ``calfile`` (the measurements file and the
corrected cell file); ``spec``, ``draw``, ``runner``, ``summary`` (the study: TOML study
file, per-run draws, Dask batches, statistics) and ``figures`` (matplotlib, loaded only
when figures are written). May import model, core, metrology, check, servo, virtual,
session and io; never typer or rich.
"""
from __future__ import annotations
