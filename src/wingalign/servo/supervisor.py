"""Supervisor of the servo simulation: its limits, its states and what it reports; the cup checks.

The supervisor itself runs in the compiled kernel (:mod:`wingalign.servo.kernel`): it
watches the following errors (``servo.max_following_error``), the internal force
(:func:`internal_force_limit`), the cups' vacuum switches and the held cups' margins
(the cup conditions of ``check`` with their safety factor: a trip before a cup slips);
when one trips, it stops all
axes along the planned path within ``servo.stop_time`` (state run -> stopping -> stopped).
This module fills its settings for the kernel, decodes the events the kernel reports,
and checks the cup limits (hold, press, slip) over a run.
"""
from __future__ import annotations

import numpy as np

from wingalign.servo import kernel as K

__all__ = ["STATES", "REASONS", "VACUUM_SWITCH_DELAY", "STANDSTILL_SPEED", "supervisor_settings", "decode_events", "cup_margins", "cup_report",
           "internal_force_limit", "NO_CUP_INTERNAL_FORCE"]

#: supervisor states, by code
STATES = ("run", "stopping", "stopped")
#: why the supervisor stopped the cell, by code
REASONS = (None, "following_error", "internal_force", "vacuum_lost", "estop", "cup_margin")
#: internal-force limit of a cell without cups (nothing to derive it from), N
NO_CUP_INTERNAL_FORCE = 5000.0
#: delay of a cup's vacuum switch, s (a released cup is seen this long after)
VACUUM_SWITCH_DELAY = 0.02
#: all axes slower than this: standstill, m/s
STANDSTILL_SPEED = 1e-5


def internal_force_limit(cell) -> float:
    """The supervisor's internal-force limit, N: ``servo.max_internal_force`` when the cell
    file sets it; else derived from the cups' no-slip capacity: the least, over the cups
    with a friction coefficient, of mu (f_n + vacuum_hold) / safety_factor - abs(f_t) at
    the static load of the move's start (the tangential force an internal force could
    still add to one cup before its slip margin is used up); a cell without such cups:
    :data:`NO_CUP_INTERNAL_FORCE`."""
    v = cell.servo.max_internal_force
    if v is not None and np.isfinite(v):
        return float(v)
    c = cell.contact
    if not (c.present & np.isfinite(c.static_friction)).any():
        return NO_CUP_INTERNAL_FORCE
    from wingalign.core import distribution, dynamics, trajectory

    U = np.asarray(cell.move.start, dtype=float)
    motion = trajectory.plan(U, U, 1.0, np.array([0.0]))
    F = distribution.min_norm_forces(dynamics.wrench_matrix(cell), dynamics.required_wrench(cell, motion))[0]
    _, _, slip = cup_margins(cell, F)
    return float(np.nanmin(slip))


def supervisor_settings(servo, *, supervisor: bool, vacuum_delay: float, standstill_speed: float, feedforward: bool, estop_at: float,
                        max_internal_force: float | None = None) -> np.ndarray:
    """The kernel's ``supervisor`` (SUP_SLOTS,) from the cell's servo settings.

    supervisor: False disables the limit checks (infinite limits, no cup-margin trip).
    estop_at: time of the e-stop, s (inf: none). max_internal_force: N, the limit
    (:func:`internal_force_limit`; default ``servo.max_internal_force``).
    """
    params = np.zeros(K.SUP_SLOTS)
    params[K.SUP_MAX_FOLLOWING_ERROR] = servo.max_following_error if supervisor else np.inf
    fi = servo.max_internal_force if max_internal_force is None else max_internal_force
    params[K.SUP_MAX_INTERNAL_FORCE] = fi if supervisor else np.inf
    params[K.SUP_CUP_MARGIN] = 1.0 if supervisor else 0.0
    params[K.SUP_STOP_TIME] = servo.stop_time
    params[K.SUP_VACUUM_DELAY] = vacuum_delay if supervisor else np.inf
    params[K.SUP_STANDSTILL_SPEED] = standstill_speed
    params[K.SUP_FEEDFORWARD] = 1.0 if feedforward else 0.0
    params[K.SUP_ESTOP_AT] = estop_at
    return params


def time_or_none(v):
    """float(v), or None when v is None or not finite."""
    return None if v is None or not np.isfinite(v) else float(v)


def decode_events(inp, events) -> dict:
    """The kernel's ``events`` (EV_SLOTS,) as a dict: fault_at, detected_at, stopped_at (s or None),
    reason (of :data:`REASONS`), reason_target (axis, positioner or "cell"), diverged_at,
    stopped_by ("standstill", "timeout", "brakes" or None)."""
    names = inp.cell.names
    starts = [f.at for f in inp.faults]
    reason = REASONS[int(events[K.EV_REASON])] if np.isfinite(events[K.EV_REASON]) else None
    target = None
    if reason == "following_error":
        target = f"{names[int(events[K.EV_REASON_POSITIONER])]}.{'xyz'[int(events[K.EV_REASON_AXIS])]}"
    elif reason in ("vacuum_lost", "cup_margin"):
        target = names[int(events[K.EV_REASON_POSITIONER])]
    elif reason in ("internal_force", "estop"):
        target = "cell"
    return {
        "fault_at": (min(starts) if starts else None),
        "detected_at": time_or_none(events[K.EV_DETECTED_AT]),
        "stopped_at": time_or_none(events[K.EV_STOPPED_AT]),
        "reason": reason,
        "reason_target": target,
        "diverged_at": (float(events[K.EV_DIVERGED_AT]) if events[K.EV_DIVERGED_AT] > 0 else None),
        "stopped_by": (None if not np.isfinite(events[K.EV_STOPPED_AT]) else ("timeout" if events[K.EV_TIMED_OUT] > 0 else ("brakes" if reason == "estop" else "standstill"))),
    }


def cup_margins(cell, F_wing, released=None):
    """Cup margins of contact forces (the conditions of the check issue), N.

    F_wing: (..., N, 3) forces of the cups on the wing in {M}, N. released: optional
    (..., N) bool, the cup has lost its vacuum (its hold counts as 0).
    With f_n = f . n (n the cup normal into the wing) and f_t the tangential part:
    hold = f_n + vacuum_hold / safety_factor, press = f_n - min_press,
    slip = static_friction (f_n + vacuum_hold) / safety_factor - |f_t|; each >= 0 holds.
    Returns (hold, press, slip), each (..., N), NaN where the cell sets no such limit.
    """
    c = cell.contact
    F = np.asarray(F_wing, dtype=float)
    n = c.normal
    fn = np.einsum("...ni,ni->...n", F, n)
    ft = np.linalg.norm(F - fn[..., None] * n, axis=-1)
    rel = np.zeros(F.shape[:-1], dtype=bool) if released is None else np.broadcast_to(released, F.shape[:-1])
    present = c.present
    chk_hold = present & np.isfinite(c.vacuum_hold)
    hold_val = np.where(chk_hold, np.nan_to_num(c.vacuum_hold), 0.0)
    hold_val = np.where(rel, 0.0, hold_val)
    sf = np.where(np.isfinite(c.safety_factor), c.safety_factor, 1.0)
    hold = np.where(chk_hold | rel, fn + hold_val / sf, np.nan)
    press = np.where(present & np.isfinite(c.min_press), fn - np.nan_to_num(c.min_press), np.nan)
    slip = np.where(present & np.isfinite(c.static_friction), np.nan_to_num(c.static_friction) * (fn + hold_val) / sf - ft, np.nan)
    return hold, press, slip


def cup_report(cell, t, F_wing, released_at) -> dict:
    """Cup checks over a run: least margins, first breach per positioner.

    t: (T,) s. F_wing: (T, N, 3) forces of the cups on the wing in {M}, N.
    released_at: (N,) release times, s (inf: never released).
    """
    rel = t[:, None] >= released_at[None, :] - 1e-12
    hold, press, slip = cup_margins(cell, F_wing, rel)
    out = {"checked": bool(cell.contact.present.any() or np.isfinite(released_at).any()), "broken": False, "positioners": {}}
    if not out["checked"]:
        out["note"] = "unchecked: the cell gives no contact limits (positioner.contact)"
    first = None
    for i, name in enumerate(cell.names):
        d = {}
        for label, m in (("hold", hold[:, i]), ("press", press[:, i]), ("slip", slip[:, i])):
            if np.isnan(m).all():
                d[label] = None
                continue
            k = int(np.nanargmin(m))
            bad = np.flatnonzero(m < 0)
            d[label] = {"min_margin_N": float(m[k]), "min_margin_time_s": float(t[k]), "broken_at_s": (float(t[bad[0]]) if bad.size else None)}
            if bad.size:
                out["broken"] = True
                if first is None or t[bad[0]] < first[0]:
                    first = (float(t[bad[0]]), name, label)
        out["positioners"][name] = d
    out["first_break"] = None if first is None else {"time_s": first[0], "positioner": first[1], "condition": first[2]}
    return out
