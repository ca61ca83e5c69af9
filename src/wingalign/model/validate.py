"""The physics checks of a cell: one home for what makes a cell usable.

:func:`problems` walks a built :class:`~wingalign.model.cell.Cell` (SI arrays) and yields
a :class:`Problem` per broken rule, in a fixed order (positioners, wing, positioner
values, attachments, limits, cups, servo, move). Both the file loader
(:func:`wingalign.model.cell.parse_cell`, which quotes the file's own spelling of the
value) and :meth:`Cell.validate` (called by ``Cell.replace`` and ``Cell.with_move``,
which quotes the SI value) report the first one.
"""
from __future__ import annotations

from dataclasses import dataclass
from typing import Any, Iterator

import numpy as np

__all__ = ["Problem", "problems", "PATHS"]

#: the move paths the planner knows
PATHS = ("euler313", "geodesic")
_POSITIVE_LIMITS = ("max_speed", "max_accel", "max_force", "max_torque", "max_rms_torque", "max_motor_speed")
_SERVO_POSITIVE = ("period", "contact_stiffness", "bandwidth", "max_following_error", "max_internal_force", "stop_time")


@dataclass(frozen=True)
class Problem:
    """One broken rule.

    path: where the value sits in a cell file, e.g. ("positioner", 1, "lead", 0).
    key: that path as the messages print it (``positioner[1] (P2).lead[0]``).
    value: the value as the cell holds it (SI). why: the rule, in words.
    quote_file: False when the message must quote ``value`` even for a file (a value the
    loader derived, e.g. the list of names). message: a whole message instead of
    "key = value: why".
    """

    path: tuple
    key: str
    value: Any
    why: str
    quote_file: bool = True
    message: str | None = None


def _pkey(cell, i: int, rest: str) -> str:
    return f"positioner[{i}] ({cell.names[i]}).{rest}"


def _each(cell, attr: str, a, ok, why: str, prefix: tuple = ()) -> Iterator[Problem]:
    """The first (i, k) of an (N, 3) array ``a`` where ``ok`` is False."""
    bad = np.argwhere(~ok(np.asarray(a, dtype=float)))
    if bad.size:
        i, k = (int(x) for x in bad[0])
        dotted = ".".join((*prefix, attr))
        yield Problem(("positioner", i, *prefix, attr, k), _pkey(cell, i, f"{dotted}[{k}]"), float(a[i][k]), why)


def _finite(a):
    return np.isfinite(a)


def _positive(a):
    return a > 0


def _nonneg(a):
    return a >= 0


def problems(cell) -> Iterator[Problem]:
    """Every broken rule of ``cell``, first the ones that make the rest meaningless."""
    names = list(cell.names)
    N = len(names)
    if N < 3:
        yield Problem(("positioner",), "positioner", names, f"a cell needs at least 3 positioners, got {N}", quote_file=False)
        return
    from wingalign.model.plausible import NAME

    folded = [nm.casefold() for nm in names]
    for i, nm in enumerate(names):
        if not NAME.fullmatch(nm):
            yield Problem(("positioner", i, "name"), f"positioner[{i}].name", nm,
                          "a positioner name is a letter followed by letters, digits or '-', at most 32 characters "
                          "(it becomes CSV columns, axis labels and fault targets)")
        elif folded.index(folded[i]) != i:
            j = folded.index(folded[i])
            yield Problem(("positioner", i, "name"), _pkey(cell, i, "name"), nm, f"the same name as positioner[{j}] ({names[j]}) ignoring case")
    yield from _wing(cell)
    for attr, ok, why in (("masses", _nonneg, "masses must be zero or positive"), ("lead", _positive, "lead must be positive"),
                          ("reduction", _positive, "reduction must be positive"), ("rotor_inertia", _nonneg, "rotor_inertia must be >= 0"),
                          ("friction", _nonneg, "friction must be >= 0"), ("torque_weight", _positive, "torque_weight must be positive"),
                          ("attach", _finite, "not finite")):
        yield from _each(cell, attr, getattr(cell, attr), ok, why)
    yield from _each(cell, "origin", cell.base_origin, _finite, "not finite", prefix=("base",))
    bad = np.flatnonzero(~np.isfinite(np.asarray(cell.base_yaw, dtype=float)))
    if bad.size:
        i = int(bad[0])
        yield Problem(("positioner", i, "base", "yaw"), _pkey(cell, i, "base.yaw"), float(cell.base_yaw[i]), "not finite")
    yield from _attachments(cell)
    yield from _limits(cell)
    yield from _contact(cell)
    yield from _servo(cell)
    move = getattr(cell, "move", None)
    if move is not None:
        yield from move_problems(move)


def _wing(cell) -> Iterator[Problem]:
    if not cell.gravity >= 0:
        yield Problem(("cell", "gravity"), "cell.gravity", cell.gravity, "gravity g0 must be >= 0")
    if not (np.isfinite(cell.mass) and cell.mass > 0):
        yield Problem(("wing", "mass"), "wing.mass", cell.mass, "mass must be positive")
    com = np.asarray(cell.com, dtype=float)
    if com.shape != (3,) or not np.isfinite(com).all():
        yield Problem(("wing", "center_of_mass"), "wing.center_of_mass", com.tolist(), "must be 3 finite coordinates")
    I = np.asarray(cell.inertia, dtype=float)
    key, path = "wing.inertia", ("wing", "inertia")
    if I.shape != (3, 3) or not np.isfinite(I).all():
        yield Problem(path, key, I.tolist(), "inertia must be a finite 3 x 3 matrix")
        return
    if not np.allclose(I, I.T, rtol=1e-9, atol=1e-12 * max(1.0, np.abs(I).max())):
        yield Problem(path, key, I.tolist(), "inertia must be symmetric")
        return
    ev = np.linalg.eigvalsh(I)
    # relative: a zero principal moment in turned axes comes out of eigvalsh as +-1e-14
    if ev.min() <= 1e-9 * np.abs(ev).max():
        yield Problem(path, key, I.tolist(), f"inertia must be positive definite (eigenvalues {ev.tolist()})")
    elif ev[0] + ev[1] < ev[2] * (1 - 1e-9):
        yield Problem(path, key, I.tolist(), f"principal moments {ev.tolist()} break the triangle inequality: no rigid body has them")


def _attachments(cell) -> Iterator[Problem]:
    """W = [I..I; [r_i]x..] has rank 6 iff the points r_i are not collinear."""
    r = np.asarray(cell.attach, dtype=float) - np.asarray(cell.com, dtype=float)
    if not np.isfinite(r).all():
        return  # reported above
    s = np.linalg.svd(r - r.mean(axis=0), compute_uv=False)
    if s[1] <= 1e-6 * max(s[0], 1e-12):
        value = np.round(r * 1e3, 3).tolist()
        yield Problem(("positioner", "*", "attach"), "positioner[*].attach", value, "collinear", quote_file=False,
                      message=f"positioner[*].attach = {value} mm: the attachment points are collinear "
                              f"(singular values {s.tolist()} m); W loses rank and the cell cannot hold a wing")


def _limits(cell) -> Iterator[Problem]:
    lim = cell.limits
    for key in _POSITIVE_LIMITS:
        a = np.asarray(getattr(lim, key), dtype=float)
        yield from _each(cell, key, a, lambda x: np.isnan(x) | (x > 0), "a limit must be positive")
    st = np.asarray(lim.stroke, dtype=float)
    bad = np.argwhere(~(np.isnan(st).all(axis=2) | (st[..., 0] < st[..., 1])))
    if bad.size:
        i, k = (int(x) for x in bad[0])
        yield Problem(("positioner", i, "stroke", k), _pkey(cell, i, f"stroke[{k}]"), st[i, k].tolist(), "stroke must be [lo, hi] with lo < hi")


def _contact(cell) -> Iterator[Problem]:
    c = cell.contact
    for i in np.flatnonzero(np.asarray(c.present, dtype=bool)):
        i = int(i)
        key, path = _pkey(cell, i, "contact"), ("positioner", i, "contact")
        norm = float(np.linalg.norm(c.normal[i]))
        if not norm >= 1e-9:
            yield Problem((*path, "normal"), key + ".normal", np.asarray(c.normal[i]).tolist(), "the normal must be a non-zero vector")
        elif abs(norm - 1.0) > 1e-9:
            yield Problem((*path, "normal"), key + ".normal", np.asarray(c.normal[i]).tolist(), "the normal must be a unit vector", quote_file=False)
        for attr, ok, why in (("static_friction", lambda v: np.isnan(v) or v >= 0, "must be >= 0"),
                              ("vacuum_hold", lambda v: v >= 0, "must be >= 0 (the force the cup can pull with)"),
                              ("min_press", lambda v: np.isnan(v) or v >= 0, "must be >= 0 (the least compression wanted)"),
                              ("safety_factor", lambda v: v >= 1, "must be >= 1 (below 1 credits the cup with more than it holds)")):
            v = float(getattr(c, attr)[i])
            if not ok(v):
                yield Problem((*path, attr), f"{key}.{attr}", v, why)


def _servo(cell) -> Iterator[Problem]:
    s = cell.servo
    for key in _SERVO_POSITIVE:
        v = getattr(s, key)
        if key == "max_internal_force" and np.isnan(v):  # not set: derived from the cups by the servo
            continue
        if not v > 0:
            yield Problem(("servo", key), f"servo.{key}", v, "must be positive")
    if not s.contact_damping >= 0:
        yield Problem(("servo", "contact_damping"), "servo.contact_damping", s.contact_damping, "must be >= 0")
    for attr, ok, why in (("kp", lambda x: np.isnan(x) | (x > 0), "must be positive"), ("kv", lambda x: np.isnan(x) | (x > 0), "must be positive"),
                          ("ki", lambda x: np.isnan(x) | (x >= 0), "must be >= 0"), ("viscous", _nonneg, "must be >= 0"),
                          ("encoder_resolution", _positive, "must be positive")):
        yield from _each(cell, attr, getattr(s, attr), ok, why, prefix=("servo",))


def move_problems(move) -> Iterator[Problem]:
    """The broken rules of a :class:`~wingalign.model.cell.Move`."""
    for attr, key in (("start", "from"), ("target", "to")):
        a = np.asarray(getattr(move, attr), dtype=float)
        if a.shape != (6,) or not np.isfinite(a).all():
            yield Problem(("move", key), f"move.{key}", a.tolist(), "a posture is 6 finite numbers [px, py, pz, phi, theta, psi]")
    if not (np.isfinite(move.duration) and move.duration > 0):
        yield Problem(("move", "duration"), "move.duration", move.duration, "duration must be positive")
    if not (np.isfinite(move.rate) and move.rate > 0):
        yield Problem(("move", "rate"), "move.rate", move.rate, "rate must be positive")
    if move.profile != "quintic":
        yield Problem(("move", "profile"), "move.profile", move.profile, "the only profile is 'quintic'")
    if move.path not in PATHS:
        yield Problem(("move", "path"), "move.path", move.path, f"path must be one of {list(PATHS)}")
