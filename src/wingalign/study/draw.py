"""What one run of a study draws, from the study's seed and the run's index.

Run i of a study with seed S draws from ``numpy.random.SeedSequence(S, spawn_key=(i,))``,
which is ``SeedSequence(S).spawn(n)[i]`` for any n > i: a run can be redone alone, and
the draws do not depend on how runs are batched or where they execute. From it, in this
order: the virtual cell's seed (its calibration errors, tracker noise and e-stop order),
the friction factors (N, 3), the gain factors (3, N, 3) of kp, kv, ki, and the start
posture offset (6,) (about the cell's move target, or its start: the study file's
``start.about``); with a join, last, the mating part's error (6,) (``join.error`` sigmas).
"""
from __future__ import annotations

import dataclasses
from dataclasses import dataclass

import numpy as np

from wingalign.core.kinematics import joint_positions

__all__ = ["RunDraw", "draw", "seed_sequence", "study_cell", "default_points", "tracker_station"]


def seed_sequence(seed: int, index: int) -> np.random.SeedSequence:
    """The seed sequence of run ``index`` of a study seeded ``seed``."""
    return np.random.SeedSequence(int(seed), spawn_key=(int(index),))


@dataclass(frozen=True)
class RunDraw:
    """One run's draws.

    index: run index. seed: the study seed. cell_seed: the virtual cell's seed (int).
    friction: (N, 3) factors on the friction coefficients. gains: (3, N, 3) factors on
    kp, kv, ki. start: (6,) the true start posture (m, rad), drawn about ``move.target`` (or
    ``move.start``, the study's ``start_about``). physics: the cell as built
    (friction and gains drawn; the virtual cell adds the geometry errors). mating_error:
    (6,) the mating part's error (a study with a join), else None.
    part_temperature: K, the wing's (drawn last: the other draws are those of a study
    without a temperature spread).
    """

    index: int
    seed: int
    cell_seed: int
    friction: np.ndarray
    gains: np.ndarray
    start: np.ndarray
    physics: object
    mating_error: np.ndarray | None = None
    part_temperature: float = 293.15


def draw(cell, spec, seed: int, index: int) -> RunDraw:
    """The draws of run ``index`` (cell: the study's nominal cell, see :func:`study_cell`)."""
    from wingalign.servo.axes import resolve_gains

    rng = np.random.default_rng(seed_sequence(seed, index))
    cell_seed = int(rng.integers(0, 2**63 - 1))
    N = cell.n
    f = np.exp(spec.friction_spread * rng.standard_normal((N, 3)))
    g = np.exp(spec.gain_spread * rng.standard_normal((3, N, 3)))
    about = cell.move.target if spec.start_about == "target" else cell.move.start
    start = np.asarray(about, float) + rng.uniform(-1.0, 1.0, 6) * np.asarray(spec.start_half_range, float)
    gains = resolve_gains(cell)
    servo = dataclasses.replace(cell.servo, kp=_ro(gains.kp * g[0]), kv=_ro(gains.kv * g[1]), ki=_ro(gains.ki * g[2]))
    physics = cell.replace(friction=cell.friction * f, servo=servo)
    mating = None if spec.join_file is None else rng.standard_normal(6) * np.asarray(spec.mating_error, float)
    T = float(spec.part_temperature + spec.part_temperature_spread * rng.standard_normal()) if spec.part_temperature_spread else float(spec.part_temperature)
    return RunDraw(index=int(index), seed=int(seed), cell_seed=cell_seed, friction=f, gains=g, start=start, physics=physics,
                   mating_error=mating, part_temperature=T)


def _ro(a):
    a = np.array(a, dtype=float)
    a.setflags(write=False)
    return a


def study_cell(cell, spec):
    """The cell with the study's swept cell parameters applied: ``layout.spacing`` scales
    the ball centres' and base origins' horizontal distances from their centroids;
    ``move.duration`` sets the move duration."""
    c = cell
    if spec.spacing is not None:
        s = np.array([spec.spacing, spec.spacing, 1.0])
        a, b = c.attach, c.base_origin
        c = c.replace(attach=a.mean(0) + (a - a.mean(0)) * s, base_origin=b.mean(0) + (b - b.mean(0)) * s)
    if spec.duration is not None:
        c = c.with_move(duration=spec.duration)
    return c


def tracker_station(cell, spec) -> tuple:
    """The tracker station, m in {F}: the study's, or (``tracker.distance``) moved along its
    line of sight to that range from the ball centres' centroid at the move target."""
    st = np.asarray(spec.station, float)
    if spec.distance is None:
        return tuple(st)
    from wingalign.core.kinematics import from_joint

    centre = from_joint(cell, joint_positions(cell, cell.move.target)).mean(0)
    d = st - centre
    n = np.linalg.norm(d)
    if n == 0:
        d, n = np.array([0.0, -1.0, 0.0]), 1.0
    return tuple(centre + d / n * spec.distance)


def default_points(cell):
    """(names, (E, 3) m in {M}): a target 150 mm above each ball centre and one above
    their centroid (the wing's reference points when the study file gives none)."""
    up = np.array([0.0, 0.0, 0.15])
    pts = np.concatenate([cell.attach + up, cell.attach.mean(0, keepdims=True) + up])
    names = tuple(f"T{n}" for n in cell.names) + ("TC",)
    return names, pts
