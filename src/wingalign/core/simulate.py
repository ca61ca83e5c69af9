"""The inverse pipeline: plan -> inverse kinematics -> wing dynamics -> distribution -> torques.

``simulate(cell)`` returns a :class:`Run` whose arrays are time-leading, (T, N, 3) =
(time, positioner, axis x/y/z of the positioner), SI units.
"""
from __future__ import annotations

from dataclasses import dataclass, field

import numpy as np

from wingalign.core import actuators, distribution, dynamics, kinematics, trajectory
from wingalign.core.kinematics import to_joint

__all__ = ["Run", "simulate", "simulate_numpy", "run_from_forces", "COLUMN_QUANTITIES"]

#: per-axis quantities in trajectory.csv, in column order, with the Run attribute each reads
COLUMN_QUANTITIES = (("q", "joint"), ("s", "displacement"), ("v", "velocity"), ("a", "acceleration"), ("force", "force"), ("torque", "torque"))


@dataclass(frozen=True)
class Run:
    """Result of the inverse pipeline over T samples for a cell of N positioners.

    t: (T,) s. U: (T, 6) posture (m, rad), Euler 313.
    joint, displacement: (T, N, 3) m, positioner axes. velocity: (T, N, 3) m/s.
    acceleration: (T, N, 3) m/s^2. force: (T, N, 3) axial actuator force, N.
    torque: (T, N, 3) motor torque, N m.
    contact_force: (T, N, 3) force of each end-effector on the wing in {F}, N.
    contact_force_wing: (T, N, 3) the same in {M} (f_i of the paper), N.
    internal_force: (T,) magnitude of the null-space part of the contact forces, N.
    wrench: (T, 6) P, the required wrench in {M} about the centre of mass (N, N m).
    distribution: "min-norm" or "optimal".
    """

    cell: object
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
    motion: object = field(default=None, repr=False)
    extra: dict = field(default_factory=dict, repr=False)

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


def run_from_forces(cell, motion, jm, P, F_wing, *, distribution_name="min-norm", W=None, friction=True, extra=None) -> Run:
    """Assemble a :class:`Run` from planned motion, joint motion and contact forces in {M}.

    P: (T, 6) required wrench; F_wing: (T, N, 3) contact forces in {M}, N.
    """
    W = dynamics.wrench_matrix(cell) if W is None else W
    h_F = np.einsum("tij,tnj->tni", motion.R, F_wing)  # force on the wing in {F}
    h = to_joint(cell, h_F, vector=True)
    Fa = actuators.axis_forces(cell, h, jm.velocity, jm.acceleration, friction=friction)
    tau = actuators.motor_torques(cell, Fa, jm.acceleration)
    return Run(
        cell=cell,
        t=motion.t,
        U=motion.U,
        joint=jm.joint,
        displacement=jm.displacement,
        velocity=jm.velocity,
        acceleration=jm.acceleration,
        force=Fa,
        torque=tau,
        contact_force=h_F,
        contact_force_wing=F_wing,
        internal_force=distribution.internal_magnitude(W, F_wing),
        wrench=P,
        distribution=distribution_name,
        motion=motion,
        extra={"friction": bool(friction), **(extra or {})},  # checks re-evaluate with the same model
    )


def simulate_numpy(cell, rate: float | None = None, *, friction: bool = True) -> Run:
    """The reference pipeline in plain numpy (the oracle of the compiled kernel)."""
    motion = trajectory.plan_move(cell.move, rate)
    jm = kinematics.inverse_kinematics(cell, motion)
    W = dynamics.wrench_matrix(cell)
    P = dynamics.required_wrench(cell, motion)
    F_wing = distribution.min_norm_forces(W, P)
    return run_from_forces(cell, motion, jm, P, F_wing, W=W, friction=friction)


def simulate(cell, rate: float | None = None, *, distribution: str = "min-norm", friction: bool = True, engine: str = "numba") -> Run:
    """Plan the cell's move and solve inverse kinematics and dynamics at every sample.

    cell: a :class:`~wingalign.model.cell.Cell`. rate: samples per second, Hz (default the
    cell's ``move.rate``). distribution: "min-norm" (the paper, F = W+ P) or "optimal"
    (torque-minimising QP with cup limits, see :mod:`wingalign.check.optimal`).
    engine: for "min-norm", "numba" (the fused compiled kernel, :mod:`wingalign.core.kernel`)
    or "numpy" (the reference pipeline :func:`simulate_numpy`); equal to roundoff.
    """
    if engine not in ("numba", "numpy"):
        raise ValueError(f"simulate: engine must be 'numba' or 'numpy', got {engine!r}")
    if distribution == "min-norm":
        if engine == "numba":
            from wingalign.core.kernel import run_kernel

            return run_kernel(cell, rate, friction=friction)
        return simulate_numpy(cell, rate, friction=friction)
    if distribution == "optimal":
        from wingalign.check.optimal import simulate_optimal

        return simulate_optimal(cell, rate, friction=friction)
    raise ValueError(f"simulate: distribution must be 'min-norm' or 'optimal', got {distribution!r}")
