"""Rotations: Euler-313 angles, rotation matrices, quaternions, skew matrices.

Our default is:

* a rotation matrix ``R`` maps wing-frame {M} components to cell-frame {F}
  components: ``v_F = R @ v_M``;
* Euler-313 angles are ``(phi, theta, psi)`` with ``R = Rz(psi) @ Rx(theta) @ Rz(phi)``
  (SPEC.md), i.e. scipy's intrinsic ``"ZXZ"`` sequence with angles ``(psi, theta, phi)``;
* quaternions are scalar-last ``(x, y, z, w)``, as in scipy.

Euler angles are an input/output format only: they are singular at ``theta = 0``
(the paper's target), where only ``phi + psi`` is defined. Everything inside the
package works on rotation matrices. What people read is the fixed-axis angles
``(rx, ry, rz)`` about the cell's x, y, z axes, ``R = Rz(rz) @ Ry(ry) @ Rx(rx)`` (scipy's
extrinsic ``"xyz"``, as SpatialAnalyzer and PolyWorks show an orientation): singular
only at ``ry = ±90 deg``, far from a level wing, and tiny for a tiny rotation.

All functions broadcast over leading batch dimensions: an argument of shape
``(..., 3)`` gives a result of shape ``(..., 3, 3)`` and so on.
"""
from __future__ import annotations

import numpy as np

__all__ = [
    "wrap_angle",
    "euler313_to_matrix",
    "matrix_to_euler313",
    "euler313_rates_to_body_omega",
    "euler313_body_omega_dot",
    "euler313_rate_matrix",
    "skew",
    "matrix_to_quaternion",
    "quaternion_to_matrix",
    "rotvec_to_matrix",
    "matrix_to_rotvec",
    "rz",
    "matrix_to_rxyz",
    "rxyz_to_matrix",
]


def rz(gamma):
    """Rotation about the vertical z axis.

    gamma: (...,) rad.  Returns (..., 3, 3), dimensionless.
    """
    g = np.asarray(gamma, dtype=float)
    c, s = np.cos(g), np.sin(g)
    o, z = np.ones_like(g), np.zeros_like(g)
    return np.stack([np.stack([c, -s, z], -1), np.stack([s, c, z], -1), np.stack([z, z, o], -1)], -2)


def euler313_to_matrix(angles):
    """Rotation matrix of Euler-313 angles.

    angles: (..., 3) rad, ``(phi, theta, psi)``.
    Returns R: (..., 3, 3), maps {M} components to {F}; ``R = Rz(psi) Rx(theta) Rz(phi)``.
    """
    a = np.asarray(angles, dtype=float)
    if a.shape[-1:] != (3,):
        raise ValueError(f"euler313_to_matrix: angles must have shape (..., 3), got {a.shape}")
    cf, sf = np.cos(a[..., 0]), np.sin(a[..., 0])
    ct, st = np.cos(a[..., 1]), np.sin(a[..., 1])
    cp, sp = np.cos(a[..., 2]), np.sin(a[..., 2])
    R = np.empty(a.shape[:-1] + (3, 3))
    R[..., 0, 0] = cp * cf - sp * ct * sf
    R[..., 0, 1] = -cp * sf - sp * ct * cf
    R[..., 0, 2] = sp * st
    R[..., 1, 0] = sp * cf + cp * ct * sf
    R[..., 1, 1] = -sp * sf + cp * ct * cf
    R[..., 1, 2] = -cp * st
    R[..., 2, 0] = st * sf
    R[..., 2, 1] = st * cf
    R[..., 2, 2] = ct
    return R


def matrix_to_euler313(R, *, reference=None):
    """Euler-313 angles of a rotation matrix, robust at and near ``theta = 0``.

    R: (..., 3, 3) rotation matrices.
    reference: optional (..., 3) rad; where the angles are (nearly) singular, phi is
      taken from ``reference`` and psi carries the rest of ``phi + psi`` (this keeps a
      sampled path continuous). Without it, phi = 0 at an exact singularity.
    Returns (..., 3) rad ``(phi, theta, psi)`` with theta in [0, pi] ... or, when a
    reference is given, the branch (theta sign) closest to the reference.

    theta = arccos(R22) is ill-conditioned near 0, so it is computed as
    ``atan2(sqrt(R02^2 + R12^2), R22)``, which is accurate to machine precision there.
    """
    R = np.asarray(R, dtype=float)
    st = np.hypot(R[..., 0, 2], R[..., 1, 2])
    theta = np.arctan2(st, R[..., 2, 2])
    phi = np.arctan2(R[..., 2, 0], R[..., 2, 1])
    psi = np.arctan2(R[..., 0, 2], -R[..., 1, 2])
    # phi + psi from the upper-left block, defined even at theta = 0 (when theta < pi/2):
    # R00 + R11 = (1 + ct) cos(phi+psi), R10 - R01 = (1 + ct) sin(phi+psi)
    total = np.arctan2(R[..., 1, 0] - R[..., 0, 1], R[..., 0, 0] + R[..., 1, 1])
    if reference is not None:
        ref = np.broadcast_to(np.asarray(reference, dtype=float), theta.shape + (3,))
        # choose the branch of theta's sign closest to the reference
        neg = ref[..., 1] < 0
        theta = np.where(neg, -theta, theta)
        phi = np.where(neg, phi + np.pi, phi)
        psi = np.where(neg, psi + np.pi, psi)
    # phi = atan2(R20, R21) is as good as R's entries allow (error ~ |dR| / sin(theta)),
    # and any phi (with psi carrying phi + psi) reproduces R to 2 sin(theta): so only for
    # sin(theta) < 5e-13 is phi taken from the reference (or 0), keeping R exact to 1e-12
    singular = st < 5e-13
    if reference is not None:
        phi = np.where(singular, ref[..., 0], phi)
    else:
        phi = np.where(singular, 0.0, phi)
    # near theta = 0 only phi + psi is well conditioned, near theta = pi only psi - phi:
    # R00 - R11 = (1 - ct) cos(psi - phi), R10 + R01 = (1 - ct) sin(psi - phi)
    diff = np.arctan2(R[..., 1, 0] + R[..., 0, 1], R[..., 0, 0] - R[..., 1, 1])
    near = st < 1e-2
    psi = np.where(near & (R[..., 2, 2] > 0), total - phi, np.where(near, phi + diff, psi))
    phi = wrap_angle(phi)
    psi = wrap_angle(psi)
    if reference is not None:
        phi = ref[..., 0] + wrap_angle(phi - ref[..., 0])
        psi = ref[..., 2] + wrap_angle(psi - ref[..., 2])
    return np.stack([phi, theta, psi], -1)


def wrap_angle(a):
    """Angles (...) rad wrapped to [-pi, pi) (one home: trajectory and metrology use it)."""
    return (a + np.pi) % (2 * np.pi) - np.pi


def euler313_rate_matrix(angles):
    """Matrix E with body angular velocity ``omega = E @ [phi', theta', psi']`` (Eq. 19).

    angles: (..., 3) rad. Returns E: (..., 3, 3), omega in {M}, rad/s per rad/s.
    """
    a = np.asarray(angles, dtype=float)
    cf, sf = np.cos(a[..., 0]), np.sin(a[..., 0])
    ct, st = np.cos(a[..., 1]), np.sin(a[..., 1])
    E = np.zeros(a.shape[:-1] + (3, 3))
    E[..., 0, 1] = cf
    E[..., 0, 2] = st * sf
    E[..., 1, 1] = -sf
    E[..., 1, 2] = st * cf
    E[..., 2, 0] = 1.0
    E[..., 2, 2] = ct
    return E


def euler313_rates_to_body_omega(angles, rates):
    """Body angular velocity of Euler-313 rates (the paper's Eq. 19).

    angles: (..., 3) rad; rates: (..., 3) rad/s. Returns omega: (..., 3) rad/s in {M}.
    """
    a = np.asarray(angles, dtype=float)
    d = np.asarray(rates, dtype=float)
    cf, sf = np.cos(a[..., 0]), np.sin(a[..., 0])
    ct, st = np.cos(a[..., 1]), np.sin(a[..., 1])
    return np.stack(
        [
            d[..., 2] * st * sf + d[..., 1] * cf,
            d[..., 2] * st * cf - d[..., 1] * sf,
            d[..., 2] * ct + d[..., 0],
        ],
        -1,
    )


def euler313_body_omega_dot(angles, rates, accels):
    """Time derivative of the body angular velocity (the paper's Eq. 20).

    angles (..., 3) rad, rates (..., 3) rad/s, accels (..., 3) rad/s^2.
    Returns omega' (..., 3) rad/s^2 in {M}.
    """
    a = np.asarray(angles, dtype=float)
    d = np.asarray(rates, dtype=float)
    dd = np.asarray(accels, dtype=float)
    cf, sf = np.cos(a[..., 0]), np.sin(a[..., 0])
    ct, st = np.cos(a[..., 1]), np.sin(a[..., 1])
    fd, td, pd = d[..., 0], d[..., 1], d[..., 2]
    return np.stack(
        [
            dd[..., 2] * st * sf + pd * (td * ct * sf + fd * st * cf) + dd[..., 1] * cf - td * fd * sf,
            dd[..., 2] * st * cf + pd * (td * ct * cf - fd * st * sf) - dd[..., 1] * sf - td * fd * cf,
            dd[..., 2] * ct - pd * td * st + dd[..., 0],
        ],
        -1,
    )


def skew(v):
    """Cross-product matrix: ``skew(a) @ b == cross(a, b)``.

    v: (..., 3). Returns (..., 3, 3).
    """
    v = np.asarray(v, dtype=float)
    S = np.zeros(v.shape[:-1] + (3, 3))
    S[..., 0, 1], S[..., 0, 2] = -v[..., 2], v[..., 1]
    S[..., 1, 0], S[..., 1, 2] = v[..., 2], -v[..., 0]
    S[..., 2, 0], S[..., 2, 1] = -v[..., 1], v[..., 0]
    return S


def matrix_to_quaternion(R):
    """Unit quaternion (x, y, z, w) of rotation matrices, w >= 0.

    R: (..., 3, 3). Returns (..., 4). Shepperd's method (the one scipy's
    ``Rotation.from_matrix`` uses for a rotation matrix): the quaternion is built from the
    largest of w^2, x^2, y^2, z^2, so no division by a small number. numpy only: no
    scipy.spatial import, which costs a command about 0.1 s (``tests/test_rotations.py``
    checks it against scipy).
    """
    R = np.asarray(R, dtype=float)
    M = R.reshape(-1, 3, 3)
    d = np.stack([M[:, 0, 0], M[:, 1, 1], M[:, 2, 2], M[:, 0, 0] + M[:, 1, 1] + M[:, 2, 2]], axis=-1)  # (K, 4)
    pick = d.argmax(-1)
    q = np.empty((len(M), 4))
    for i in range(3):  # the largest is x, y or z (index i)
        j, k = (i + 1) % 3, (i + 2) % 3
        s = pick == i
        m = M[s]
        q[s, i] = 1 - d[s, 3] + 2 * m[:, i, i]
        q[s, j] = m[:, j, i] + m[:, i, j]
        q[s, k] = m[:, k, i] + m[:, i, k]
        q[s, 3] = m[:, k, j] - m[:, j, k]
    s = pick == 3  # the largest is w
    m = M[s]
    q[s, 0] = m[:, 2, 1] - m[:, 1, 2]
    q[s, 1] = m[:, 0, 2] - m[:, 2, 0]
    q[s, 2] = m[:, 1, 0] - m[:, 0, 1]
    q[s, 3] = 1 + d[s, 3]
    q /= np.linalg.norm(q, axis=-1, keepdims=True)
    q = np.where(q[:, 3:4] < 0, -q, q)
    return q.reshape(R.shape[:-2] + (4,))


def quaternion_to_matrix(q):
    """Rotation matrices of quaternions (x, y, z, w); normalised first.

    q: (..., 4). Returns (..., 3, 3).
    """
    q = np.asarray(q, dtype=float)
    x, y, z, w = np.moveaxis(q / np.linalg.norm(q, axis=-1, keepdims=True), -1, 0)
    return np.stack([
        np.stack([1 - 2 * (y * y + z * z), 2 * (x * y - z * w), 2 * (x * z + y * w)], -1),
        np.stack([2 * (x * y + z * w), 1 - 2 * (x * x + z * z), 2 * (y * z - x * w)], -1),
        np.stack([2 * (x * z - y * w), 2 * (y * z + x * w), 1 - 2 * (x * x + y * y)], -1),
    ], -2)


def rotvec_to_matrix(v):
    """Rotation of a rotation vector (axis * angle), Rodrigues' formula.

    v: (..., 3) rad. Returns (..., 3, 3).
    """
    v = np.asarray(v, dtype=float)
    th = np.linalg.norm(v, axis=-1)[..., None, None]
    K = skew(v)
    small = th < 1e-8
    ths = np.where(small, 1.0, th)
    a = np.where(small, 1.0 - th**2 / 6, np.sin(ths) / ths)
    b = np.where(small, 0.5 - th**2 / 24, (1 - np.cos(ths)) / ths**2)
    return np.eye(3) + a * K + b * (K @ K)


def matrix_to_rotvec(R):
    """Rotation vector (axis * angle, angle in [0, pi]) of rotation matrices.

    R: (..., 3, 3). Returns (..., 3) rad. From :func:`matrix_to_quaternion` (w >= 0):
    angle = 2 atan2(|xyz|, w), with the series of angle / sin(angle / 2) near 0, as scipy's
    ``as_rotvec`` does.
    """
    R = np.asarray(R, dtype=float)
    q = matrix_to_quaternion(R).reshape(-1, 4)
    v, w = q[:, :3], q[:, 3]
    angle = 2 * np.arctan2(np.linalg.norm(v, axis=-1), w)
    small = angle <= 1e-3
    a2 = angle**2
    scale = np.where(small, 2 + a2 / 12 + 7 * a2 * a2 / 2880, angle / np.sin(np.where(small, 1.0, angle) / 2))
    return (scale[:, None] * v).reshape(R.shape[:-2] + (3,))


def rxyz_to_matrix(r):
    """Fixed-axis angles (rx, ry, rz) about {F} x, y, z -> rotation matrices.

    r: (..., 3) rad. Returns (..., 3, 3) ``Rz(rz) @ Ry(ry) @ Rx(rx)``."""
    r = np.asarray(r, dtype=float)
    cx, cy, cz = np.cos(r[..., 0]), np.cos(r[..., 1]), np.cos(r[..., 2])
    sx, sy, sz = np.sin(r[..., 0]), np.sin(r[..., 1]), np.sin(r[..., 2])
    R = np.empty(r.shape[:-1] + (3, 3))
    R[..., 0, 0], R[..., 0, 1], R[..., 0, 2] = cz * cy, cz * sy * sx - sz * cx, cz * sy * cx + sz * sx
    R[..., 1, 0], R[..., 1, 1], R[..., 1, 2] = sz * cy, sz * sy * sx + cz * cx, sz * sy * cx - cz * sx
    R[..., 2, 0], R[..., 2, 1], R[..., 2, 2] = -sy, cy * sx, cy * cx
    return R


def matrix_to_rxyz(R):
    """Rotation matrices -> fixed-axis angles (rx, ry, rz) about {F} x, y, z (see the module text).

    R: (..., 3, 3). Returns (..., 3) rad: rx, rz in (-pi, pi], ry in [-pi/2, pi/2]."""
    R = np.asarray(R, dtype=float)
    rx = np.arctan2(R[..., 2, 1], R[..., 2, 2])
    ry = np.arctan2(-R[..., 2, 0], np.hypot(R[..., 2, 1], R[..., 2, 2]))
    rz = np.arctan2(R[..., 1, 0], R[..., 0, 0])
    return np.stack([rx, ry, rz], axis=-1)
