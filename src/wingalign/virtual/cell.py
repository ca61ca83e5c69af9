"""A virtual cell: the wing on the true cell, moved by the servo model from its actual state.

:class:`VirtualCell` keeps the state of a cell that is not the cell file's drawing (its
true geometry, :func:`~wingalign.virtual.geometry.true_cell`): the joint positions, the
wing's pose on its contact springs, their speeds. A move is a
:class:`~wingalign.execute.program.SetpointProgram` run forward through the servo model
(:class:`~wingalign.servo.stepper.ServoStepper`: the same axes, gains, faults,
supervisor and contact model as ``wingalign servo``) on the *true* geometry, starting
from the actual state; when the move ends (completed or stopped) its final state is the
cell's. Between moves the cell is held still (not simulated). The virtual tracker
measures the wing at its true posture.

With zero calibration errors, the cell's own move and no earlier move, a move gives the
rows of ``wingalign servo`` for the same cell and seed.
"""
from __future__ import annotations

import numpy as np

from wingalign.core import distribution, dynamics, kinematics, trajectory
from wingalign.core.rotations import matrix_to_euler313
from wingalign.metrology.pointfile import PointSet
from wingalign.servo.faults import parse_faults
from wingalign.servo.inputs import build_inputs, initial_wing_pose
from wingalign.servo.stepper import ServoStepper
from wingalign.virtual.geometry import CalibrationErrors, true_cell, warm_wing
from wingalign.virtual.tracker import TrackerSpec, VirtualTracker

__all__ = ["VirtualCell", "static_contact_forces"]

#: seconds simulated after a program's last set-point for a stop to finish (x stop_time)
STOP_TAIL_FACTOR = 2.0


def static_contact_forces(cell, posture) -> np.ndarray:
    """Minimum-norm contact forces holding the wing still at ``posture`` (6,): (N, 3) N on
    the wing in {F} (the inverse dynamics of a wing at rest)."""
    U = np.asarray(posture, dtype=float)
    motion = trajectory.plan(U, U, 1.0, np.array([0.0]))
    W = dynamics.wrench_matrix(cell)
    F_wing = distribution.min_norm_forces(W, dynamics.required_wrench(cell, motion))
    return np.einsum("tij,tnj->tni", motion.R, F_wing)[0]


def wing_scale(cell, part_temperature) -> float:
    """The growth of the cell's wing at ``part_temperature`` (K; None: 1). A temperature
    away from 20 degC needs the cell's ``[wing] cte`` (InputError)."""
    from wingalign.metrology.thermal import REFERENCE_TEMPERATURE, thermal_scale
    from wingalign.model.errors import InputError

    if part_temperature is None or part_temperature == REFERENCE_TEMPERATURE:
        return 1.0
    if cell.cte is None:
        raise InputError(f"a virtual wing at {part_temperature - 273.15:.4g} degC: the cell file gives no [wing] cte "
                         "(e.g. cte = \"23.1e-6 1/K\")")
    return thermal_scale(cell.cte, part_temperature)


class VirtualCell:
    """The wing on the true cell.

    cell: the cell file's :class:`~wingalign.model.cell.Cell` (the nominal model).
    seed: draws the calibration errors, the tracker's noise (its own stream) and the
    e-stop brake order. errors: :class:`CalibrationErrors` sigmas. start_posture: (6,) the
    wing's true posture at the start (default the cell's ``move.start``): the joints are
    the true cell's inverse kinematics of it and the wing rests there on its springs.
    faults: servo fault specs applied to every move (times from the move's start).
    tracker: :class:`TrackerSpec`. part_temperature: the wing's temperature, K (None: the
    20 degC of its drawing): the wing is grown by 1 + cte (T - 20 degC) (the cell's
    ``[wing] cte``) about its frame's origin, ball centres included
    (:func:`~wingalign.virtual.geometry.warm_wing`), and the tracker reports T with its
    thermometer's error.
    """

    def __init__(self, cell, *, seed: int = 0, errors: CalibrationErrors = CalibrationErrors(), start_posture=None, faults=(),
                 tracker: TrackerSpec = TrackerSpec(), part_temperature: float | None = None):
        self.cell = cell
        self.seed = int(seed)
        self.errors = errors
        self.part_temperature = None if part_temperature is None else float(part_temperature)
        self.scale = wing_scale(cell, self.part_temperature)
        self.true_cell = warm_wing(true_cell(cell, errors, np.random.default_rng(self.seed)), self.scale)
        self._thermometer = np.random.default_rng([self.seed, 2])
        self.tracker = VirtualTracker(tracker, np.random.default_rng([self.seed, 1]))
        self.faults = parse_faults(faults, cell.names)
        U0 = np.array(cell.move.start if start_posture is None else start_posture, dtype=float)
        if U0.shape != (6,) or not np.isfinite(U0).all():
            raise ValueError(f"start_posture = {start_posture!r}: expected 6 finite numbers (m, rad)")
        self._angles_ref = U0[3:]
        tc = self.true_cell
        j0 = kinematics.joint_positions(tc, U0)
        R0, Xc0 = initial_wing_pose(tc, j0, static_contact_forces(tc, U0), tc.servo.contact_stiffness)
        N = cell.n
        self._x = np.concatenate([j0.ravel(), Xc0, np.zeros(3)])
        self._v = np.zeros(3 * N + 6)
        self._R = np.array(R0, dtype=float)
        self._integ = None  # drive integrators carried from a completed move (drives on)
        self.moves = 0
        self.active: ServoStepper | None = None
        self.mating = None  # the part the wing joins (wingalign.virtual.mating.MatingPart), when a session has one

    # ------------------------------------------------------------------ state
    @property
    def names(self):
        return self.cell.names

    @property
    def joint(self) -> np.ndarray:
        """Actual joint positions (N, 3) m (true, not quantised)."""
        x = self.active.x if self.active is not None else self._x
        return x[: 3 * self.cell.n].reshape(-1, 3).copy()

    def encoders(self) -> np.ndarray:
        """What the encoders read now, (N, 3) m: the last recorded row of a move, else the
        joints quantised to the encoder resolution."""
        if self.active is not None and self.active.tick > 0:
            return self.active.row()["act_pos"]
        res = self.cell.servo.encoder_resolution
        return res * np.floor(self.joint / res + 0.5)

    def wing_pose(self):
        """(R (3, 3), Xc (3,) m): the wing's rotation and centre of mass in {F} now."""
        if self.active is not None:
            o = 3 * self.cell.n
            return self.active.R.copy(), self.active.x[o : o + 3].copy()
        o = 3 * self.cell.n
        return self._R.copy(), self._x[o : o + 3].copy()

    @property
    def posture(self) -> np.ndarray:
        """The wing's true posture now, (6,) (m, rad; {M}'s origin in {F}, Euler 313)."""
        R, Xc = self.wing_pose()
        X = Xc - R @ self.true_cell.com
        ang = matrix_to_euler313(R, reference=self._angles_ref)
        return np.concatenate([X, ang])

    def measure(self, nominal: PointSet) -> PointSet:
        """The virtual tracker's measurement of the nominal points (in {M}) on the wing now."""
        return self.tracker.measure_set(nominal, self.posture, scale=self.scale, part_temperature=self.part_temperature,
                                        thermometer=self._thermometer)

    # ------------------------------------------------------------------ moves
    def prepare_move(self, program, *, faults=None):
        """The servo inputs of ``program`` (a SetpointProgram for this cell's axes, at its
        servo period) on the true cell, ``faults`` (default the cell's) with times from the
        move's start. The heavy part of a start; the initial state is set by :meth:`start_move`."""
        from wingalign.execute.program import ProgramError, axis_names

        program.check_axes(axis_names(self.cell.names))
        Ts = float(self.true_cell.servo.period)
        if abs(program.period - Ts) > 1e-12 * Ts:
            raise ProgramError(f"the program's period is {program.period:g} s; this controller interpolates at its servo period {Ts:g} s")
        tc = self.true_cell.with_move(duration=program.duration)
        tail = STOP_TAIL_FACTOR * tc.servo.stop_time + 5 * Ts
        fl = self.faults if faults is None else faults
        return build_inputs(tc, fl, plan=program.servo_plan(), tail=tail, seed=self.seed)

    def start_move(self, program, *, faults=None, prepared=None) -> ServoStepper:
        """A :class:`ServoStepper` running ``program`` from the actual state (``prepared``:
        the inputs of :meth:`prepare_move`, else made now). Call :meth:`end_move` when the
        stepper is finished (or abandoned)."""
        if self.active is not None:
            raise RuntimeError("a move is already running on the virtual cell")
        inp = self.prepare_move(program, faults=faults) if prepared is None else prepared
        inp.position0[:] = self._x
        inp.rotation0[:] = self._R
        if self._integ is not None:
            inp.integrator0[:] = self._integ
        self.active = ServoStepper(inp, v0=self._v)
        return self.active

    def end_move(self) -> None:
        """Adopt the running move's state as the cell's (the axes hold still from here)."""
        st = self.active
        if st is None:
            return
        self._x = st.x.copy()
        self._v = st.v.copy()
        self._R = st.R.copy()
        self._integ = st.integrator.copy() if st.completed else None
        self.active = None
        self._angles_ref = self.posture[3:]
        self.moves += 1
