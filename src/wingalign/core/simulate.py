"""The inverse pipeline: plan -> inverse kinematics -> wing dynamics -> distribution -> torques.

``simulate(cell)`` returns a :class:`Run` whose arrays are time-leading, (T, N, 3) =
(time, positioner, axis x/y/z of the positioner), SI units.
"""
from __future__ import annotations

import numpy as np

from wingalign.core import actuators, distribution, dynamics, kinematics, trajectory
from wingalign.core.kinematics import to_joint
from wingalign.core.registry import distribution_function, distributions, register_distribution
from wingalign.core.run import COLUMN_QUANTITIES, ForceSolution, Run
from wingalign.model.cell import Cell

__all__ = ["Run", "simulate", "simulate_numpy", "run_from_forces", "register_distribution", "distributions", "COLUMN_QUANTITIES",
           "ENGINES", "AUTO_NUMPY_MAX", "pick_engine"]

ENGINES = ("numba", "numpy", "auto")
#: engine="auto" runs the numpy reference up to this many positioner-samples (samples x N).
#: Loading numba and the compiled kernel from its disk cache costs about 0.8 s of CPU in a
#: fresh process, the numpy pipeline about 0.7 us per positioner-sample: below this size
#: (about 0.2 s of numpy) a single run is done before numba would have loaded
#: (benchmarks/bench_commands.py, docs/performance.md).
AUTO_NUMPY_MAX = 250_000


def pick_engine(cell: Cell, rate: float | None = None) -> str:
    """The engine ``engine="auto"`` runs for ``cell`` at ``rate`` (Hz; None: the cell's):
    "numpy" up to :data:`AUTO_NUMPY_MAX` positioner-samples, else "numba". By size only, so
    the same call gives the same bits in any process (the engines differ by roundoff)."""
    samples = cell.move.samples if rate is None else int(round(cell.move.duration * rate)) + 1
    return "numpy" if samples * cell.n <= AUTO_NUMPY_MAX else "numba"


def run_from_forces(cell: Cell, motion: trajectory.WingMotion, jm: kinematics.JointMotion, P, F_wing, *, distribution_name="min-norm",
                    W=None, friction=True, optimal: ForceSolution | None = None) -> Run:
    """Assemble a :class:`Run` from planned motion, joint motion and contact forces in {M}.

    P: (T, 6) required wrench; F_wing: (T, N, 3) contact forces in {M}, N. optimal: the
    distribution's solution when it is not min-norm (kept on ``Run.optimal``).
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
        friction=bool(friction),  # checks re-evaluate with the same model
        engine="numpy",
        optimal=optimal,
    )


def simulate_numpy(cell: Cell, rate: float | None = None, *, friction: bool = True) -> Run:
    """The reference pipeline in plain numpy (the oracle of the compiled kernel)."""
    motion = trajectory.plan_move(cell.move, rate)
    jm = kinematics.inverse_kinematics(cell, motion)
    W = dynamics.wrench_matrix(cell)
    P = dynamics.required_wrench(cell, motion)
    F_wing = distribution.min_norm_forces(W, P)
    return run_from_forces(cell, motion, jm, P, F_wing, W=W, friction=friction)


def simulate(cell: Cell, rate: float | None = None, *, distribution: str = "min-norm", friction: bool = True, engine: str = "numba") -> Run:
    """Plan the cell's move and solve inverse kinematics and dynamics at every sample.

    cell: a :class:`~wingalign.model.cell.Cell`. rate: samples per second, Hz (default the
    cell's ``move.rate``). distribution: "min-norm" (the paper, F = W+ P) or a registered
    one (:func:`register_distribution`): "optimal", the torque-minimising QP with cup
    limits that :mod:`wingalign.check.optimal` registers.
    engine: for "min-norm", "numba" (the fused compiled kernel, :mod:`wingalign.core.kernel`),
    "numpy" (the reference pipeline :func:`simulate_numpy`; equal to roundoff) or "auto"
    (:func:`pick_engine`: numpy for small runs, where loading the compiled kernel would
    cost more than the run; what the commands use). ``Run.engine`` says which ran.
    """
    if engine not in ENGINES:
        raise ValueError(f"simulate: engine must be one of {ENGINES}, got {engine!r}")
    if distribution == "min-norm":
        if engine == "auto":
            engine = pick_engine(cell, rate)
        if engine == "numba":
            from wingalign.core.kernel import run_kernel

            return run_kernel(cell, rate, friction=friction)
        return simulate_numpy(cell, rate, friction=friction)
    registered = distribution_function(distribution)
    if registered is not None:
        return registered(cell, rate, friction=friction)
    names = " or ".join(repr(n) for n in distributions())
    raise ValueError(f"simulate: distribution must be {names}, got {distribution!r}")
