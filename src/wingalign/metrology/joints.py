"""The posture from joint readings (forward kinematics), row by row, with rigidity faults.

:func:`postures_from_joints` is what ``wingalign fk`` computes: for every row of joint
readings the wing posture, each positioner's rigidity residual, whether it exceeds the
threshold, and, with N >= 4, the one positioner without which the others are rigid.
"""
from __future__ import annotations

from dataclasses import dataclass

import numpy as np

from wingalign.core.kinematics import forward_kinematics, from_joint, rigid_fit
from wingalign.core.rotations import matrix_to_euler313

__all__ = ["JointPostures", "postures_from_joints", "suspect_positioner"]


@dataclass(frozen=True)
class JointPostures:
    """R rows of joint readings of a cell of N positioners.

    U: (R, 6) postures (m, rad), Euler angles continuous row to row (each row's branch and
    phi at theta = 0 from the previous; the first from the cell's move start).
    residual: (R, N) rigidity residual of each positioner, m. rms, worst: (R,) m.
    flagged: (R,) bool, worst > threshold. suspects: R names or None. threshold: m.
    """

    U: np.ndarray
    residual: np.ndarray
    rms: np.ndarray
    worst: np.ndarray
    flagged: np.ndarray
    suspects: list
    threshold: float

    def largest_at(self, names, i: int) -> str:
        """The positioner with row ``i``'s largest residual."""
        return names[int(np.argmax(self.residual[i]))]

    def record(self, cell, lines, t=None) -> dict:
        """The ``fk --json`` object (SI): cell, threshold, one entry per row, faulty lines.

        lines: (R,) line numbers of the rows in their file; t: (R,) s or None.
        """
        names = cell.names
        rows = []
        for i, ln in enumerate(lines):
            rows.append({
                "line": ln,
                **({"t": float(t[i])} if t is not None else {}),
                "posture": self.U[i],
                "residual": {n: float(r) for n, r in zip(names, self.residual[i])},
                "rms": float(self.rms[i]),
                "max": float(self.worst[i]),
                "largest_at": self.largest_at(names, i),
                "fault": bool(self.flagged[i]),
                "suspect": self.suspects[i],
            })
        return {"cell": cell.name, "threshold": self.threshold, "rows": rows,
                "faults": [int(ln) for ln, f in zip(lines, self.flagged) if f]}


def postures_from_joints(cell, joint, threshold: float) -> JointPostures:
    """joint: (R, N, 3) joint readings, m. threshold: rigidity residual (m) that flags a row."""
    fk = forward_kinematics(cell, joint)
    ang = np.empty((len(fk.R), 3))
    ref = cell.move.start[3:]
    for i, R in enumerate(fk.R):
        ang[i] = matrix_to_euler313(R, reference=ref)
        ref = ang[i]
    worst = fk.residual.max(-1)
    flagged = worst > threshold
    suspects = [suspect_positioner(cell, joint[i], threshold) if flagged[i] else None for i in range(len(ang))]
    return JointPostures(U=np.concatenate([fk.X, ang], axis=1), residual=fk.residual, rms=fk.rms, worst=worst,
                         flagged=flagged, suspects=suspects, threshold=float(threshold))


def suspect_positioner(c, joint, thr):
    """The one positioner without which the others are rigid (N >= 4), else None.

    joint: (N, 3) one row, m. With N = 3 removing a positioner leaves 2 points, which are
    always rigid: no positioner can be singled out.
    """
    if c.n < 4:
        return None
    q = from_joint(c, joint)
    hits = []
    for i in range(c.n):
        keep = np.arange(c.n) != i
        R, X = rigid_fit(c.attach[keep], q[keep])
        if np.linalg.norm(c.attach[keep] @ R.T + X - q[keep], axis=-1).max() <= thr:
            hits.append(c.names[i])
    return hits[0] if len(hits) == 1 else None
