"""The wing's target posture from key characteristics: a fit to tolerance, or weighted
least squares.

Given the mating part's fitted posture (R_J, X_J) and K key characteristics (wing points
P ({M}), mating points Mp ({J}), offsets and half-widths t ({J}); deviations d_k of
:func:`wingalign.metrology.zones.characteristic_deviation`), find the wing posture (R, X)

- ``"tolerance"`` (the fit to tolerance): minimising the largest normalised deviation
  ``s = max_{k,i} |d_k,i| / t_k,i``. The rotation is linearised about the current
  estimate, R = exp([a]x) R0, X = X0 + x, d_k ~ d0_k + R_J^T [I, -[R0 p_k]x] [x, a], and
  the linear program

      min s   subject to   -s t_k,i <= d0_k,i + A_k,i [x, a] <= s t_k,i

  (7 variables, 6K rows; scipy's HiGHS, :func:`scipy.optimize.linprog`) is solved, the
  posture updated, and the program solved again about it until the step is below
  1e-12 m / rad (two or three rounds: the rotations are milliradians). s <= 1 means
  every characteristic can be in its zone.
- ``"least-squares"``: minimising sum (d_k,i / t_k,i)^2 (each component weighted by its
  zone), Gauss-Newton with the same linearisation.

The characteristics must fix all six degrees of freedom of the wing (the stacked A has
rank 6: three characteristics whose wing points are not collinear do): :func:`dof_fixed`.
SI units (m, rad).
"""
from __future__ import annotations

from dataclasses import dataclass

import numpy as np

from wingalign.core.rotations import rotvec_to_matrix, skew
from wingalign.metrology.zones import characteristic_deviation, normalised

__all__ = ["JoinTarget", "fit_to_tolerance", "fit_least_squares", "target_posture", "dof_fixed", "METHODS", "mapped_nominal"]

METHODS = ("tolerance", "least-squares")
#: a step of the iteration below this (m, rad) ends it
STEP_TOL = 1e-12
MAX_ROUNDS = 50
#: trust region of one linear program: translation (m) and rotation (rad) per round
TRUST = (0.5, 0.1)


@dataclass(frozen=True)
class JoinTarget:
    """The wing's target posture. R: (3, 3); X: (3,) m, {M} in {F}. method: "tolerance"
    or "least-squares". objective: the largest normalised deviation at (R, X) (<= 1:
    every characteristic can be in its zone). rounds: linearisations solved. status: the
    solver's message of the last round."""

    R: np.ndarray
    X: np.ndarray
    method: str
    objective: float
    rounds: int
    status: str


def _rows(R0, R_J, P, t):
    """A_k,i / t_k,i: (3K, 6) the linearised deviation per unit of zone."""
    rp = np.asarray(P, dtype=float) @ R0.T
    A = R_J.T @ np.concatenate([np.broadcast_to(np.eye(3), (len(rp), 3, 3)), -skew(rp)], axis=-1)  # (K, 3, 6)
    return (A / np.asarray(t, dtype=float)[..., None]).reshape(-1, 6)


def dof_fixed(R_J, R0, P, t) -> int:
    """The number of the wing's degrees of freedom the characteristics fix (rank of the
    linearised deviations, 0-6) at the wing rotation R0."""
    return int(np.linalg.matrix_rank(_rows(np.asarray(R0, dtype=float), np.asarray(R_J, dtype=float), P, t), tol=1e-9))


def _step(delta, R, X):
    return rotvec_to_matrix(delta[3:]) @ R, X + delta[:3]


def _lp_step(d0, G):
    """min s s.t. |d0 + G delta| <= s (componentwise, normalised). Returns (delta, status)."""
    from scipy.optimize import linprog

    n = len(d0)
    c = np.zeros(7)
    c[6] = 1.0
    A_ub = np.block([[G, -np.ones((n, 1))], [-G, -np.ones((n, 1))]])
    b_ub = np.concatenate([-d0, d0])
    bounds = [(-TRUST[0], TRUST[0])] * 3 + [(-TRUST[1], TRUST[1])] * 3 + [(0, None)]
    res = linprog(c, A_ub=A_ub, b_ub=b_ub, bounds=bounds, method="highs")
    if res.status != 0:
        raise ArithmeticError(f"the fit to tolerance's linear program failed: {res.message}")
    return res.x[:6], str(res.message)


def _ls_step(d0, G):
    delta, *_ = np.linalg.lstsq(G, -d0, rcond=None)
    return delta, "least squares"


def _iterate(step, R_J, X_J, P, Mp, offset, t, R0, X0, method) -> JoinTarget:
    R_J, X_J = np.asarray(R_J, dtype=float), np.asarray(X_J, dtype=float)
    t = np.asarray(t, dtype=float)
    R, X = np.asarray(R0, dtype=float), np.asarray(X0, dtype=float)
    status = ""
    for rounds in range(1, MAX_ROUNDS + 1):
        d0 = (characteristic_deviation(R, X, R_J, X_J, P, Mp, offset) / t).ravel()
        delta, status = step(d0, _rows(R, R_J, P, t))
        R, X = _step(delta, R, X)
        if np.abs(delta[:3]).max() < STEP_TOL and np.abs(delta[3:]).max() < STEP_TOL:
            break
    d = characteristic_deviation(R, X, R_J, X_J, P, Mp, offset)
    return JoinTarget(R=R, X=X, method=method, objective=float(normalised(d, t).max()), rounds=rounds, status=status)


def fit_to_tolerance(R_J, X_J, P, Mp, offset, t, R0, X0) -> JoinTarget:
    """The posture minimising the largest normalised deviation (see the module text),
    iterated from (R0, X0). R_J (3, 3), X_J (3,) m: the mating part in {F}; P, Mp,
    offset, t: (K, 3) as :func:`wingalign.metrology.zones.characteristic_deviation`."""
    return _iterate(_lp_step, R_J, X_J, P, Mp, offset, t, R0, X0, "tolerance")


def fit_least_squares(R_J, X_J, P, Mp, offset, t, R0, X0) -> JoinTarget:
    """The posture minimising sum (d_k,i / t_k,i)^2, Gauss-Newton from (R0, X0)."""
    return _iterate(_ls_step, R_J, X_J, P, Mp, offset, t, R0, X0, "least-squares")


def mapped_nominal(R_J, X_J, R_Jn, X_Jn, R_Wn, X_Wn):
    """The wing's nominal posture (R_Wn, X_Wn) carried with the mating part from its
    nominal (R_Jn, X_Jn) to where it is (R_J, X_J): (R, X) = T_J T_Jn^-1 T_Wn, the start
    of the fits (and their answer when the offsets agree with the nominal placement)."""
    R = R_J @ R_Jn.T @ R_Wn
    X = R_J @ (R_Jn.T @ (X_Wn - X_Jn)) + X_J
    return R, X


def target_posture(method: str, R_J, X_J, P, Mp, offset, t, R0, X0) -> JoinTarget:
    """:func:`fit_to_tolerance` or :func:`fit_least_squares` by ``method`` (:data:`METHODS`)."""
    if method == "tolerance":
        return fit_to_tolerance(R_J, X_J, P, Mp, offset, t, R0, X0)
    if method == "least-squares":
        return fit_least_squares(R_J, X_J, P, Mp, offset, t, R0, X0)
    raise ValueError(f"join fit {method!r}: one of {', '.join(METHODS)}")
