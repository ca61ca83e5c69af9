"""Locked degrees of freedom of a rigid fit, and the Euler-313 branch of a fitted rotation.

A fit has 6 parameters, [x, y, z] (the origin of the source frame in the target frame, m)
and three rotation parameters, rad. Which three depends on the locks (:data:`DOF`):

- no rotation lock ("local"): the rotation is updated on SO(3), R <- exp([a]x) R;
- rx, ry, rz locked ("rotvec"): R = exp([r]x), r the rotation vector ({F} axes);
- phi, theta or psi locked ("euler"): R = Rz(phi) Rx(theta) Rz(psi) (Euler-313).

:class:`LockModel` maps the parameters to (R, X) and to the perturbation 6-vector
``delta = [x, a]`` of the covariances (see :mod:`wingalign.metrology.fit`). Used by the
solvers (:mod:`wingalign.metrology.solve`) and the covariances
(:mod:`wingalign.metrology.stats`). SI units throughout.
"""
from __future__ import annotations

from dataclasses import dataclass

import numpy as np

from wingalign.model.errors import InputError
from wingalign.core.rotations import (
    euler313_rate_matrix,
    euler313_to_matrix,
    matrix_to_euler313,
    matrix_to_rotvec,
    rotvec_to_matrix,
    skew,
    wrap_angle,
)

__all__ = [
    "DOF",
    "EULER_LOCK_MIN_SIN",
    "LockModel",
    "lock_model",
    "constrain",
    "at_posture",
    "check_euler",
    "closest_euler313",
    "small_euler313",
    "wrap_angle",
    "wrap_angles",
]

#: names of the lockable degrees of freedom. x, y, z: the origin of the source frame in
#: the target frame. rx, ry, rz: components of the rotation vector of R (axis * angle,
#: {F} axes; for a small rotation, the rotation about each {F} axis). phi, theta, psi:
#: the Euler-313 angles. Rotation locks of the two kinds cannot be mixed.
DOF = ("x", "y", "z", "rx", "ry", "rz", "phi", "theta", "psi")
#: locking phi or psi needs |sin(theta)| above this (near theta = 0 only phi + psi exists)
EULER_LOCK_MIN_SIN = 1e-3

_ROTVEC = ("rx", "ry", "rz")
_EULER = ("phi", "theta", "psi")


# ---------------------------------------------------------------------------
# Euler-313 branches
# ---------------------------------------------------------------------------


def wrap_angles(a):
    """Euler-313 angles (3,) rad with phi and psi wrapped to [-pi, pi) (a copy)."""
    a = np.array(a, dtype=float)
    a[0], a[2] = wrap_angle(a[0]), wrap_angle(a[2])
    return a


def closest_euler313(R, reference):
    """Euler-313 angles of R on the branch (sign of theta, 2 pi turns) closest to a reference.

    R: (..., 3, 3); reference: (..., 3) rad. At theta = 0 exactly, phi = reference phi.
    Returns (..., 3) rad. (Use this to start an euler313 path near its target.)
    """
    ref = np.asarray(reference, dtype=float)
    a = matrix_to_euler313(R, reference=ref)  # theta sign from the reference's sign
    b = a + np.array([np.pi, 0.0, np.pi])
    b[..., 1] = -a[..., 1]
    b[..., 0] = ref[..., 0] + wrap_angle(b[..., 0] - ref[..., 0])
    b[..., 2] = ref[..., 2] + wrap_angle(b[..., 2] - ref[..., 2])
    da = ((a - ref) ** 2).sum(-1)
    db = ((b - ref) ** 2).sum(-1)
    singular = np.hypot(np.asarray(R)[..., 0, 2], np.asarray(R)[..., 1, 2]) < 1e-12
    use_b = (db < da) & ~singular
    return np.where(use_b[..., None], b, a)


def small_euler313(R):
    """Euler-313 angles of R with phi^2 + psi^2 smallest (the readable branch for a
    near-level wing: U0 of the paper comes out as typed). R (..., 3, 3) -> (..., 3) rad."""
    return closest_euler313(R, np.zeros(np.shape(R)[:-2] + (3,)))


def _left_jacobian(r):
    """Left Jacobian of SO(3): exp(r + dr) = exp([J_l(r) dr]x) exp(r). r (..., 3) -> (..., 3, 3)."""
    th = np.linalg.norm(r, axis=-1)[..., None, None]
    K = skew(r)
    small = th < 1e-5
    ths = np.where(small, 1.0, th)
    b = np.where(small, 0.5 - th**2 / 24, (1 - np.cos(ths)) / ths**2)
    c = np.where(small, 1.0 / 6 - th**2 / 120, (ths - np.sin(ths)) / ths**3)
    return np.eye(3) + b * K + c * (K @ K)


# ---------------------------------------------------------------------------
# The parametrisation
# ---------------------------------------------------------------------------


@dataclass(frozen=True)
class LockModel:
    """How the 6 fit parameters map to (R, X).

    kind: "local" (no rotation lock: rotation updated on SO(3), position free or locked),
      "rotvec" (p = [X, r], R = exp([r]x)) or "euler" (p = [X, phi, theta, psi]).
    fixed: (6,) bool, parameters held. values: (6,) their values (SI).
    """

    kind: str
    fixed: np.ndarray
    values: np.ndarray
    user_phi_psi: bool = False  # phi or psi locked by the user (needs theta away from 0)

    @property
    def free(self) -> np.ndarray:
        return ~self.fixed

    @property
    def n_free(self) -> int:
        return int(self.free.sum())

    def rotation(self, prot):
        if self.kind == "rotvec":
            return rotvec_to_matrix(prot)
        return euler313_to_matrix(prot)

    def tangent(self, prot, R):
        """T (..., 6, 6): delta = T dp (delta in COVARIANCE_ORDER)."""
        shape = R.shape[:-2]
        T = np.zeros(shape + (6, 6))
        T[..., :3, :3] = np.eye(3)
        if self.kind == "local":
            T[..., 3:, 3:] = np.eye(3)
        elif self.kind == "rotvec":
            T[..., 3:, 3:] = _left_jacobian(prot)
        else:  # euler: omega in {F} = R E rates
            T[..., 3:, 3:] = R @ euler313_rate_matrix(prot)
        return T

    def params(self, R, reference):
        """Rotation parameters of R (..., 3): rotation vector or Euler angles near reference."""
        if self.kind == "rotvec":
            # r and its equivalent r (1 - 2 pi / |r|) (the same rotation the long way
            # round): start from the one nearer the locked components
            r = matrix_to_rotvec(R)
            th = np.linalg.norm(r, axis=-1, keepdims=True)
            alt = r * (1.0 - 2.0 * np.pi / np.where(th > 0, th, 1.0))
            mask = self.fixed[3:]
            gap = lambda v: (((v - self.values[3:]) * mask) ** 2).sum(-1, keepdims=True)  # noqa: E731
            return np.where((th > 0) & (gap(alt) < gap(r)), alt, r)
        if self.kind == "euler":
            return closest_euler313(R, np.broadcast_to(reference, R.shape[:-2] + (3,)))
        return np.zeros(R.shape[:-2] + (3,))

    def reduce(self, H, g, R, prot):
        """Normal equations in delta -> in the free parameters.

        H: (S, 6, 6), g: (S, 6) in :data:`COVARIANCE_ORDER`; R (S, 3, 3), prot (S, 3) the
        current parameters. Returns Hf (S, n, n), gf (S, n), n the free parameters.
        """
        T = self.tangent(prot, R)
        free = self.free
        Hf = (np.swapaxes(T, -1, -2) @ H @ T)[:, free][:, :, free]
        gf = np.einsum("sji,sj->si", T, g)[:, free]
        return Hf, gf

    def retract(self, R, X, prot, step):
        """The posture after a parameter step (S, 6) (zero in the fixed parameters).

        R (S, 3, 3), X (S, 3) m, prot (S, 3) rad (or None when local). Returns (R, X, prot).
        """
        X = X + step[:, :3]
        if self.kind == "local":
            return rotvec_to_matrix(step[:, 3:]) @ R, X, prot
        prot = prot + step[:, 3:]
        return self.rotation(prot), X, prot


def lock_model(lock) -> LockModel:
    """Build the parametrisation of a lock dict {dof name: value (m or rad)}."""
    lock = dict(lock or {})
    for name in lock:
        if name not in DOF:
            raise InputError(f"lock {name!r}: unknown degree of freedom (choose from {', '.join(DOF)})")
        v = lock[name]
        if not np.isfinite(v):
            raise InputError(f"lock {name} = {v!r}: must be a finite number")
    rv = [n for n in lock if n in _ROTVEC]
    eu = [n for n in lock if n in _EULER]
    if rv and eu:
        raise InputError(
            f"lock {','.join(rv + eu)}: rotation-vector locks (rx, ry, rz) and Euler-angle locks "
            f"(phi, theta, psi) cannot be mixed"
        )
    kind = "rotvec" if rv else "euler" if eu else "local"
    names = ("x", "y", "z") + (_ROTVEC if kind != "euler" else _EULER)
    fixed = np.array([n in lock for n in names])
    values = np.array([float(lock.get(n, 0.0)) for n in names])
    return LockModel(kind, fixed, values, kind == "euler" and bool(fixed[3] or fixed[5]))


def constrain(model, R, X, reference):
    """Impose the locked values on a start (R, X) (S leading).

    Returns (model, R, X, prot): the model may hold phi as well when theta is locked near
    0 (only phi + psi is determined there: phi is held at the start's value, psi fitted).
    """
    ref = np.zeros(3) if reference is None else np.asarray(reference, dtype=float).copy()
    if model.kind == "euler":
        ref = np.where(model.fixed[3:], model.values[3:], ref)
    prot = model.params(R, ref)
    X = np.where(model.fixed[:3], model.values[:3], X)
    if model.kind != "local":
        prot = np.where(model.fixed[3:], model.values[3:], prot)
        if model.kind == "euler" and model.fixed[4] and abs(np.sin(model.values[4])) < EULER_LOCK_MIN_SIN:
            if model.user_phi_psi:
                raise InputError(
                    f"lock theta = {model.values[4]:.3g} with phi/psi: ill-defined, near theta = 0 only "
                    f"phi + psi exists; lock rz (rotation about the {{F}} z axis) instead"
                )
            fixed = model.fixed.copy()
            values = model.values.copy()
            fixed[3] = True
            values[3] = float(np.mean(prot[..., 0]))
            prot = prot.copy()
            prot[..., 0] = values[3]
            model = LockModel(model.kind, fixed, values, False)
        R = model.rotation(prot)
    return model, R, X, prot


def at_posture(model, R, X):
    """The parametrisation at a fitted posture R (3, 3), X (3,) m.

    Returns (model, prot): the model as :func:`constrain` leaves it, and the rotation
    parameters (3,) rad (Euler angles on the branch nearest the smallest phi, psi), or
    None for a fit without rotation lock.
    """
    if model.kind == "local":
        return model, None
    ref = small_euler313(R) if model.kind == "euler" else None
    model, _, _, prot = constrain(model, R[None], X[None], ref)
    return model, prot[0]


def check_euler(model, prot):
    """A user lock of phi or psi is only meaningful away from theta = 0."""
    if not model.user_phi_psi or prot is None:
        return
    th = np.asarray(prot)[..., 1]
    if np.any(np.abs(np.sin(th)) < EULER_LOCK_MIN_SIN):
        raise InputError(
            f"lock phi/psi: ill-defined near theta = 0 (fitted theta = {float(np.min(np.abs(th))):.3g} rad, "
            f"|sin(theta)| < {EULER_LOCK_MIN_SIN}): only phi + psi exists there; lock rz (rotation "
            f"about the {{F}} z axis) instead, or lock theta"
        )
