"""The results type of the inverse pipeline, :class:`Run`, and its peaks summary.

Its own module so that every producer (the numpy pipeline :mod:`wingalign.core.simulate`,
the compiled kernel :mod:`wingalign.core.kernel`, the optimal distribution
:mod:`wingalign.check.optimal`) and every reader (checks, report, io) imports it from
one place without importing each other.
"""
from __future__ import annotations

from dataclasses import dataclass, field
from types import MappingProxyType
from typing import Mapping, Protocol

import numpy as np

from wingalign.core.trajectory import WingMotion
from wingalign.model.cell import Cell

__all__ = ["Run", "ForceSolution", "COLUMN_QUANTITIES", "ENGINES", "summary"]

#: per-axis quantities in trajectory.csv, in column order, with the Run attribute each reads
COLUMN_QUANTITIES = (("q", "joint"), ("s", "displacement"), ("v", "velocity"), ("a", "acceleration"), ("force", "force"), ("torque", "torque"))
#: what computed a Run: the plain-numpy reference pipeline or the fused numba kernel
ENGINES = ("numpy", "numba")


class ForceSolution(Protocol):
    """What a distribution other than min-norm leaves on a :class:`Run` (``Run.optimal``).

    :class:`wingalign.check.optimal.OptimalForces` is the one the package makes.
    F, min_norm, relaxed: (T, N, 3) contact forces on the wing in {M}, N (the solution,
    NaN where unsolved; the min-norm forces W+ P; the least-violating forces where
    unsolved, NaN elsewhere). status: (T,) int, 1 where solved. solver, cone: names;
    faces: facets of the friction pyramid.
    """

    F: np.ndarray
    min_norm: np.ndarray
    relaxed: np.ndarray
    status: np.ndarray
    solver: str
    cone: str
    faces: int

    def info(self) -> dict:
        """How it was solved, for summary.json (plain values)."""
        ...


@dataclass(frozen=True)
class Run:
    """Result of the inverse pipeline over T samples for a cell of N positioners.

    cell: the :class:`~wingalign.model.cell.Cell` whose move was run.
    t: (T,) s. U: (T, 6) posture (m, rad), Euler 313.
    joint, displacement: (T, N, 3) m, positioner axes. velocity: (T, N, 3) m/s.
    acceleration: (T, N, 3) m/s^2. force: (T, N, 3) axial actuator force, N.
    torque: (T, N, 3) motor torque, N m.
    contact_force: (T, N, 3) force of each end-effector on the wing in {F}, N.
    contact_force_wing: (T, N, 3) the same in {M} (f_i of the paper), N.
    internal_force: (T,) magnitude of the null-space part of the contact forces, N.
    wrench: (T, 6) P, the required wrench in {M} about the centre of mass (N, N m).
    distribution: "min-norm" or "optimal".
    motion: the planned :class:`~wingalign.core.trajectory.WingMotion` of the wing.
    friction: whether Coulomb friction was in the actuator model (the checks re-evaluate
    with the same model). engine: "numpy" or "numba" (:data:`ENGINES`).
    optimal: the optimal distribution's solution (:class:`ForceSolution`), None for min-norm.
    """

    cell: Cell
    t: np.ndarray
    U: np.ndarray
    joint: np.ndarray
    displacement: np.ndarray
    velocity: np.ndarray
    acceleration: np.ndarray
    force: np.ndarray
    torque: np.ndarray
    contact_force: np.ndarray
    contact_force_wing: np.ndarray
    internal_force: np.ndarray
    wrench: np.ndarray
    distribution: str = "min-norm"
    motion: WingMotion | None = field(default=None, repr=False)
    friction: bool = True
    engine: str = "numpy"
    optimal: ForceSolution | None = field(default=None, repr=False)

    @property
    def extra(self) -> Mapping:
        """Read-only view of the typed fields under their former ``extra`` keys
        ("friction", "engine", "optimal" when set): kept for scripts written against it."""
        d = {"friction": self.friction, "engine": self.engine}
        if self.optimal is not None:
            d["optimal"] = self.optimal
        return MappingProxyType(d)

    @property
    def columns(self) -> list[str]:
        """Column names of :meth:`to_table`, in the trajectory.csv order."""
        cols = ["t", "px", "py", "pz", "phi", "theta", "psi"]
        for name in self.cell.names:
            for ax in "xyz":
                cols += [f"{name}_{ax}_{suffix}" for suffix, _ in COLUMN_QUANTITIES]
        for name in self.cell.names:
            cols += [f"{name}_fx", f"{name}_fy", f"{name}_fz"]
        cols.append("internal")
        return cols

    def to_table(self) -> tuple[list[str], np.ndarray]:
        """(column names, (T, C) array) in SI, the layout of trajectory.csv."""
        T, N = self.joint.shape[:2]
        per_axis = np.stack([getattr(self, attr) for _, attr in COLUMN_QUANTITIES], axis=-1)  # (T, N, 3, 6)
        data = np.concatenate(
            [self.t[:, None], self.U, per_axis.reshape(T, -1), self.contact_force.reshape(T, -1), self.internal_force[:, None]], axis=1
        )
        return self.columns, data

    def to_frame(self):
        """The table as a pandas DataFrame (needs pandas installed)."""
        try:
            import pandas as pd
        except ImportError as exc:  # pragma: no cover - depends on the environment
            raise ImportError("Run.to_frame needs pandas: pip install pandas (or use Run.to_table())") from exc
        cols, data = self.to_table()
        return pd.DataFrame(data, columns=cols)


def _peak(t, x):
    """(max |x|, time of it) over the leading time axis; x: (T, ...)."""
    a = np.abs(x)
    k = np.argmax(a, axis=0)
    return np.take_along_axis(a, k[None], 0)[0], t[k]


def summary(run: Run) -> dict:
    """Peaks of a :class:`Run`, SI units (the body of summary.json).

    Per axis: peak |force| and |torque| with their times, stroke used (max - min of the
    joint coordinate), joint range, peak |speed| and |acceleration| with times. Per
    positioner: peak contact-force magnitude with its time. Plus the peak internal force.
    """
    cell, t = run.cell, run.t
    fpk, ft = _peak(t, run.force)
    tpk, tt = _peak(t, run.torque)
    vpk, vt = _peak(t, run.velocity)
    apk, at = _peak(t, run.acceleration)
    lo, hi = run.joint.min(0), run.joint.max(0)
    cmag = np.linalg.norm(run.contact_force, axis=-1)
    axes = {}
    for i, name in enumerate(cell.names):
        for k, ax in enumerate("xyz"):
            axes[f"{name}.{ax}"] = {
                "positioner": name,
                "axis": ax,
                "peak_force_N": fpk[i, k],
                "peak_force_time_s": ft[i, k],
                "peak_torque_Nm": tpk[i, k],
                "peak_torque_time_s": tt[i, k],
                "stroke_used_m": hi[i, k] - lo[i, k],
                "joint_min_m": lo[i, k],
                "joint_max_m": hi[i, k],
                "final_displacement_m": run.displacement[-1, i, k],
                "peak_speed_m_s": vpk[i, k],
                "peak_speed_time_s": vt[i, k],
                "peak_accel_m_s2": apk[i, k],
                "peak_accel_time_s": at[i, k],
            }
    pos = {}
    for i, name in enumerate(cell.names):
        k = int(np.argmax(cmag[:, i]))
        pos[name] = {"peak_contact_force_N": cmag[k, i], "peak_contact_force_time_s": t[k], "contact_force_t0_N": run.contact_force[0, i]}
    ki = int(np.argmax(run.internal_force))
    return {
        "cell": cell.name,
        "distribution": run.distribution,
        "samples": len(t),
        "duration_s": t[-1] - t[0],
        "rate_Hz": (len(t) - 1) / (t[-1] - t[0]) if len(t) > 1 else None,
        "start": run.U[0],
        "target": run.U[-1],
        "path": getattr(cell.move, "path", "euler313"),
        "axes": axes,
        "positioners": pos,
        "peak_internal_force_N": run.internal_force[ki],
        "peak_internal_force_time_s": t[ki],
    }
