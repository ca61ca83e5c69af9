"""Set-point programs: what the planning station hands the positioners' controller.

A :class:`SetpointProgram` is a planned (and checked) move as the controller's
interpolator sees it: for each of the 3N axes ("P1.x", "P1.y", ... in cell order), at
every servo period, the position, speed and acceleration set-points and the motor-torque
feed-forward of the inverse dynamics (split into its friction-free part and its Coulomb
part, which the drives shape to vanish at standstill). It is the plan of
:func:`wingalign.servo.inputs.servo_plan` (the move of ``run.cell`` simulated at the servo
rate, minimum-norm forces), so the controller's drives track exactly what ``wingalign
servo`` simulates.

The start-offset rule (:meth:`SetpointProgram.start_at`): a correction planned in the
nominal model starts at IK(measured posture), which differs from the encoders by the
calibration errors. The program is shifted, axis by axis, by a constant so that it
starts at the actual joint positions when the largest difference is within
``max_start_offset`` (1 mm by default; the shift is kept in :attr:`shift`), and refused
beyond (:class:`StartOffsetError`).

Arrays are time-leading, (T, 3N) = (sample, axis), SI units.
"""
from __future__ import annotations

import hashlib
from dataclasses import dataclass, field, replace

import numpy as np

from wingalign.model.errors import InputError

__all__ = ["SetpointProgram", "ProgramError", "StartOffsetError", "MAX_START_OFFSET", "axis_names"]

#: largest start offset (m) the link shifts a program by (beyond: refused)
MAX_START_OFFSET = 1e-3


class ProgramError(InputError):
    """A set-point program that cannot be used (names the axis, sample or value)."""


class StartOffsetError(ProgramError):
    """The program starts too far from the actual joint positions."""


def axis_names(names) -> tuple[str, ...]:
    """("P1.x", "P1.y", "P1.z", "P2.x", ...) of positioner names, cell order."""
    return tuple(f"{n}.{a}" for n in names for a in "xyz")


@dataclass(frozen=True)
class SetpointProgram:
    """The set-points of one move.

    axes: 3N names "P1.x", ... (cell order). period: s, the servo period of the samples.
    t: (T,) s from 0. position (T, 3N) m, velocity (T, 3N) m/s, acceleration (T, 3N) m/s^2:
    the joint set-points. torque (T, 3N) N m: motor-torque feed-forward without Coulomb
    friction; friction_torque (T, 3N) N m: the Coulomb part. cell_name: the cell planned
    for. plan_hash: SHA-256 (hex) of the set-points as planned (before any shift).
    shift: (3N,) m, the start offset added to ``position`` (zeros if none).
    """

    axes: tuple
    period: float
    t: np.ndarray
    position: np.ndarray
    velocity: np.ndarray
    acceleration: np.ndarray
    torque: np.ndarray
    friction_torque: np.ndarray
    cell_name: str = ""
    plan_hash: str = ""
    shift: np.ndarray = field(default=None)

    def __post_init__(self):
        n = len(self.axes)
        T = len(self.t)
        for nm in ("position", "velocity", "acceleration", "torque", "friction_torque"):
            a = np.ascontiguousarray(getattr(self, nm), dtype=float)
            if a.shape != (T, n):
                raise ProgramError(f"set-point program: {nm} has shape {a.shape}, expected ({T}, {n}) (samples, axes)")
            bad = np.argwhere(~np.isfinite(a))
            if bad.size:
                k, j = bad[0]
                raise ProgramError(f"set-point program: {nm} of {self.axes[j]} at sample {k} is {a[k, j]!r}, not finite")
            a.setflags(write=False)
            object.__setattr__(self, nm, a)
        if T < 2 or not (np.isfinite(self.period) and self.period > 0):
            raise ProgramError(f"set-point program: {T} samples at period {self.period!r} s; expected at least 2 samples and a positive period")
        object.__setattr__(self, "t", np.arange(T) * float(self.period))
        object.__setattr__(self, "axes", tuple(str(a) for a in self.axes))
        sh = np.zeros(n) if self.shift is None else np.asarray(self.shift, dtype=float)
        object.__setattr__(self, "shift", sh)
        if not self.plan_hash:
            object.__setattr__(self, "plan_hash", self.content_hash())

    # ------------------------------------------------------------------ building
    @classmethod
    def from_run(cls, run, *, check_samples: bool = True) -> "SetpointProgram":
        """The program of a planned :class:`~wingalign.core.simulate.Run`: its cell's move
        simulated at the servo rate (``servo_plan``). With ``check_samples`` the re-planned
        joints are compared with the run's at the run's own samples (ProgramError if they
        differ by more than 1 nm: the run is not the plan of its cell's move)."""
        cell = run.cell
        prog = cls.from_cell(cell)
        if check_samples:
            Ts = prog.period
            idx = np.rint(np.asarray(run.t) / Ts).astype(int)
            if np.abs(idx * Ts - run.t).max() > 1e-9 or idx.max() >= len(prog.t):
                raise ProgramError(f"run of {cell.name!r}: its samples do not fall on the servo period {Ts:g} s")
            d = np.abs(prog.position[idx] - np.asarray(run.joint).reshape(len(run.t), -1)).max()
            if d > 1e-9:
                raise ProgramError(f"run of {cell.name!r}: its joints differ from its move re-planned at the servo rate by {d:.3g} m")
        return prog

    @classmethod
    def from_cell(cls, cell) -> "SetpointProgram":
        """The program of the cell's move (``cell.move``) at the servo period."""
        from wingalign.servo.inputs import servo_plan

        Ts = float(cell.servo.period)
        run, run_nf = servo_plan(cell, Ts)
        T = len(run.t)
        flat = lambda a: np.asarray(a).reshape(T, -1)  # noqa: E731
        return cls(
            axes=axis_names(cell.names), period=Ts, t=run.t, position=flat(run.joint), velocity=flat(run.velocity),
            acceleration=flat(run.acceleration), torque=flat(run_nf.torque), friction_torque=flat(run.torque - run_nf.torque),
            cell_name=cell.name,
        )

    # ------------------------------------------------------------------ properties
    @property
    def n_samples(self) -> int:
        return len(self.t)

    @property
    def duration(self) -> float:
        return float(self.t[-1])

    def content_hash(self) -> str:
        """SHA-256 (hex) of the axes, the period and every set-point array (float64, little-endian)."""
        h = hashlib.sha256()
        h.update(("|".join(self.axes) + f"|{float(self.period)!r}").encode())
        for nm in ("position", "velocity", "acceleration", "torque", "friction_torque"):
            h.update(np.ascontiguousarray(getattr(self, nm), dtype="<f8").tobytes())
        return h.hexdigest()

    def joint(self, k: int = 0) -> np.ndarray:
        """Sample k of the positions as (N, 3) m."""
        return self.position[k].reshape(-1, 3)

    # ------------------------------------------------------------------ the start-offset rule
    def start_offset(self, actual) -> np.ndarray:
        """actual (3N,) or (N, 3) joint positions, m, minus the first set-point: (3N,) m."""
        a = np.asarray(actual, dtype=float).reshape(-1)
        if a.shape != (len(self.axes),):
            raise ProgramError(f"actual joint positions: {a.size} values for {len(self.axes)} axes")
        return a - self.position[0]

    def start_at(self, actual, max_start_offset: float = MAX_START_OFFSET) -> "SetpointProgram":
        """The program shifted to start at ``actual`` (3N,) m, if every axis's offset is
        within ``max_start_offset`` m; StartOffsetError naming the worst axis otherwise."""
        d = self.start_offset(actual)
        j = int(np.argmax(np.abs(d)))
        if abs(d[j]) > max_start_offset:
            raise StartOffsetError(
                f"the program starts {d[j] * 1e3:+.3f} mm from the actual position of {self.axes[j]} "
                f"(limit {max_start_offset * 1e3:g} mm): re-measure and re-plan from where the wing is"
            )
        return self.shifted(d)

    def shifted(self, offset) -> "SetpointProgram":
        """The program with ``offset`` (3N,) m added to every position set-point (the plan
        hash is kept; :attr:`shift` accumulates)."""
        off = np.asarray(offset, dtype=float).reshape(-1)
        return replace(self, position=self.position + off[None, :], shift=self.shift + off)

    def check_axes(self, axes) -> None:
        """ProgramError unless the program's axes are ``axes`` (names and order)."""
        axes = tuple(axes)
        if tuple(self.axes) != axes:
            extra = [a for a in self.axes if a not in axes]
            missing = [a for a in axes if a not in self.axes]
            what = (f"axes {', '.join(extra)} are not in the cell" if extra else "") + ("; " if extra and missing else "") + (f"axes {', '.join(missing)} are missing" if missing else "")
            raise ProgramError(f"the program is for axes {', '.join(self.axes)} but the cell has {', '.join(axes)}" + (f" ({what})" if what else " (another order)"))

    # ------------------------------------------------------------------ the servo plan
    def servo_plan(self):
        """(run, run_nofriction) views for :func:`wingalign.servo.inputs.build_inputs` (its
        ``plan`` argument): t, joint, velocity, acceleration, torque (N, 3 per sample),
        contact_force (zeros: the virtual cell sets its own initial state)."""
        T = self.n_samples
        shape = (T, len(self.axes) // 3, 3)
        tnf = self.torque.reshape(shape)
        run = _PlanView(t=self.t, joint=self.position.reshape(shape), velocity=self.velocity.reshape(shape),
                        acceleration=self.acceleration.reshape(shape), torque=tnf + self.friction_torque.reshape(shape),
                        contact_force=np.zeros(shape))
        return run, replace(run, torque=tnf)


@dataclass(frozen=True)
class _PlanView:
    """The fields of a Run that the servo's plan table reads (see SetpointProgram.servo_plan)."""

    t: np.ndarray
    joint: np.ndarray
    velocity: np.ndarray
    acceleration: np.ndarray
    torque: np.ndarray
    contact_force: np.ndarray
