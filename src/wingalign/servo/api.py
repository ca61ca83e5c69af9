"""Servo simulation: 3N PID-driven axes holding one rigid wing through stiff contacts.

The plant, the drives and the supervisor are simulated at the cell's servo period (1 ms
by default) by the compiled kernel :mod:`wingalign.servo.kernel`; this module is the
public face of the servo simulation: it gathers, from the modules that do the work, the
names a user needs.

* Axes: motor rotor inertia J, ball screw (lead l, reduction eta), the carriage masses of
  SPEC.md (x moves m1+m2+m3, y moves m2+m3, z moves m3), regularised Coulomb friction
  ``mu |N| tanh(v / v_s)`` (v_s = ``friction_speed``, 0.1 mm/s by default) plus viscous
  friction, torque saturation at the motor's peak torque (``limits.max_torque``; none if
  the cell gives none, said in the summary), an encoder of the cell's resolution.
* Drives: cascaded position P + velocity PI per axis, with velocity and torque
  feed-forward from the inverse dynamics (:func:`wingalign.core.simulate.simulate` at the
  servo rate; switchable). Gains from the cell, NaN ones tuned by :func:`tune_gains`.
* Wing: rigid 6-DOF body joined to each end-effector by a 3D spring-damper
  (``servo.contact_stiffness``, ``servo.contact_damping``).
* Supervisor: following-error and internal-force limits (``servo.max_following_error``,
  ``servo.max_internal_force``) and the cups' vacuum switches; when one trips, a
  controlled stop of all axes along the planned path within ``servo.stop_time``
  (state run -> stopping -> stopped).
* Faults: :mod:`wingalign.servo.faults`.

Where each part lives:

* :mod:`wingalign.servo.axes`: axis inertia, :class:`Gains`, :func:`tune_gains`,
  :func:`resolve_gains`, :class:`ServoError`.
* :mod:`wingalign.servo.inputs`: the kernel's input arrays, :func:`build_inputs`,
  :class:`ServoInputs`, the initial equilibrium of the wing.
* :mod:`wingalign.servo.supervisor`: states, stop reasons, the supervisor's settings and
  events, the cup checks (:func:`cup_margins`).
* :mod:`wingalign.servo.run`: :func:`simulate_servo`, :func:`run_inputs`,
  :func:`step_response`, :class:`ServoRun` and its summary (servo.json).
* :mod:`wingalign.servo.montecarlo`: :func:`monte_carlo`, :class:`MonteCarlo`.
* :mod:`wingalign.io.servo_output`: :func:`write_servo`, :func:`write_monte_carlo`.

Arrays are time-leading, (T, N, 3) = (servo tick, positioner, axis), SI units.
"""
from __future__ import annotations

from wingalign.servo.axes import TUNING_DAMPING, TUNING_INTEGRAL, Gains, ServoError, axis_inertia, check_gains, resolve_gains, tune_gains  # noqa: F401
from wingalign.servo.faults import Fault  # noqa: F401
from wingalign.servo.inputs import FRICTION_SPEED, ServoInputs, build_inputs, initial_wing_pose, servo_plan  # noqa: F401
from wingalign.servo.montecarlo import MonteCarlo, monte_carlo  # noqa: F401
from wingalign.io.servo_output import write_monte_carlo, write_monte_carlo_files, write_servo, write_servo_files  # noqa: F401
from wingalign.servo.run import ServoDiverged, ServoRun, run_inputs, simulate_servo, step_response, warm_up  # noqa: F401
from wingalign.servo.supervisor import REASONS, STANDSTILL_SPEED, STATES, VACUUM_SWITCH_DELAY, cup_margins  # noqa: F401

__all__ = [
    "Fault",
    "Gains",
    "ServoInputs",
    "ServoRun",
    "ServoDiverged",
    "MonteCarlo",
    "axis_inertia",
    "tune_gains",
    "resolve_gains",
    "build_inputs",
    "simulate_servo",
    "step_response",
    "run_inputs",
    "warm_up",
    "cup_margins",
    "monte_carlo",
    "write_servo",
    "write_monte_carlo",
    "STATES",
    "REASONS",
    "FRICTION_SPEED",
    "VACUUM_SWITCH_DELAY",
    "STANDSTILL_SPEED",
    "TUNING_DAMPING",
    "TUNING_INTEGRAL",
]
# also importable from here, as before the split (not in __all__): ServoError,
# initial_wing_pose, write_servo_files, write_monte_carlo_files; and the new
# check_gains, servo_plan
