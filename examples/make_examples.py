"""Generate the example point and joint files of ``docs/sections/measure-and-plan.md``.

The wing sits at the paper's start posture U0 = [50 mm, 60 mm, -35 mm, 0.025, -0.022,
0.005 rad] (cells/paper-2009.toml); the laser tracker reads the points with the noise
given in each file's sigma columns. Run from the repository root:

    .venv/bin/python examples/make_examples.py

Files written (mm): wing-nominal.csv ({M}), wing-measured.csv ({F}, sigma),
wing-measured-outlier.csv (one point off by 0.4 mm), wing-target.csv (the nominal
points at the target posture U = 0), monuments-nominal.csv ({F}),
monuments-measured.csv and wing-measured-tracker.csv (tracker frame {T}, sx,sy,sz),
joints.csv (joint readings along the paper's move, one row corrupted),
calibration-measurements.csv (``wingalign calibrate``'s input: the virtual tracker's
readings of a true paper cell, 0.2 mm / 0.002 deg off the drawing, at 12 planned
configurations: balls alone and the wing's ERS points).
"""
from __future__ import annotations

from pathlib import Path

import numpy as np

from wingalign.model.cell import load_cell
from wingalign.core.kinematics import joint_positions
from wingalign.core.rotations import euler313_to_matrix, rz

HERE = Path(__file__).resolve().parent

U0 = np.array([0.050, 0.060, -0.035, 0.025, -0.022, 0.005])
#: ERS points / tooling balls on the wing, in {M}, m
ERS = {
    "ERS1": [0.620, 1.750, 1.235],
    "ERS2": [-0.540, 1.680, 1.290],
    "ERS3": [0.700, 0.420, 1.180],
    "ERS4": [-0.610, 0.380, 1.320],
    "ERS5": [0.650, -0.900, 1.150],
    "ERS6": [-0.580, -1.020, 1.260],
    "ERS7": [0.540, -1.850, 1.090],
    "ERS8": [-0.450, -1.780, 1.205],
}
#: floor monuments (some on columns), in {F}, m
MONUMENTS = {
    "MON1": [-3.000, -3.500, 0.000],
    "MON2": [3.200, -3.400, 0.002],
    "MON3": [3.100, 3.600, -0.001],
    "MON4": [-2.900, 3.500, 0.001],
    "MON5": [0.000, -4.200, 1.500],
    "MON6": [-4.100, 0.100, 0.800],
}
SIGMA_F = 0.025e-3  # wing points in {F}, isotropic, m
SIGMA_T = np.array([0.015e-3, 0.015e-3, 0.010e-3])  # tracker readings, per axis of {T}, m
TRACKER_X = np.array([3.500, -2.500, 1.200])  # tracker origin in {F}, m
TRACKER_R = rz(np.deg2rad(35.0)) @ euler313_to_matrix([0.0, 0.8e-3, 0.3])  # {T} -> {F}


def write(out, name, names, xyz, sigma=None, header_sigma=None, comment=""):
    with open(Path(out) / name, "w") as fh:
        if comment:
            fh.write(f"# {comment}\n")
        cols = "name,x,y,z" + ("" if header_sigma is None else "," + header_sigma)
        fh.write(cols + "\n")
        for i, n in enumerate(names):
            vals = [f"{v * 1e3:.4f}" for v in xyz[i]]
            if sigma is not None:
                vals += [f"{s * 1e3:.4f}" for s in np.atleast_1d(sigma[i])]
            fh.write(",".join([n] + vals) + "\n")


def main(out=HERE) -> None:
    """Write the example files into folder ``out`` (default: this folder)."""
    rng = np.random.default_rng(2011)
    names = list(ERS)
    P = np.array([ERS[n] for n in names])
    R0 = euler313_to_matrix(U0[3:])
    QF = P @ R0.T + U0[:3]

    write(out, "wing-nominal.csv", names, P, comment="ERS points of the wing, wing frame {M}, mm")
    calibration(out)
    meas = QF + SIGMA_F * rng.standard_normal(QF.shape)
    write(out, "wing-measured.csv", names, meas, np.full(len(names), SIGMA_F), "sigma",
          "ERS points measured in the cell frame {F}, mm; wing at the paper's U0")
    bad = meas.copy()
    bad[names.index("ERS5")] += np.array([0.25e-3, -0.20e-3, 0.25e-3])  # 0.4 mm off
    write(out, "wing-measured-outlier.csv", names, bad, np.full(len(names), SIGMA_F), "sigma",
          "as wing-measured.csv, with ERS5 disturbed by 0.4 mm (a knocked target)")
    write(out, "wing-target.csv", names, P, comment="where the ERS points must be in {F}: the design posture U = 0")

    mnames = list(MONUMENTS)
    M = np.array([MONUMENTS[n] for n in mnames])
    write(out, "monuments-nominal.csv", mnames, M, comment="floor monuments, cell frame {F}, mm")

    def to_tracker(qF):  # {F} -> {T}
        return (qF - TRACKER_X) @ TRACKER_R

    sT = np.tile(SIGMA_T, (len(mnames), 1))
    write(out, "monuments-measured.csv", mnames, to_tracker(M) + SIGMA_T * rng.standard_normal(M.shape), sT, "sx,sy,sz",
          "floor monuments read by the tracker, tracker frame {T}, mm")
    sW = np.tile(SIGMA_T, (len(names), 1))
    write(out, "wing-measured-tracker.csv", names, to_tracker(QF) + SIGMA_T * rng.standard_normal(QF.shape), sW, "sx,sy,sz",
          "ERS points read by the tracker, tracker frame {T}, mm; wing at the paper's U0")

    cell = load_cell(None)
    t = np.array([0.0, 5.0, 10.0, 15.0, 20.0])
    s = t / cell.move.duration
    sig = s**3 * (10 - 15 * s + 6 * s**2)
    U = U0 + sig[:, None] * (cell.move.target - U0)  # the paper's euler313 quintic
    J = joint_positions(cell, U) + 1e-6 * rng.standard_normal((len(t), cell.n, 3))  # 1 um encoder noise
    J[3, 1, 0] += 0.5e-3  # line of t = 15 s: P2's x reading 0.5 mm off
    with open(Path(out) / "joints.csv", "w") as fh:
        fh.write("# joint readings of the paper cell along its move, mm; the t = 15 s row has P2_x 0.5 mm off\n")
        fh.write("t," + ",".join(f"{n}_{a}" for n in cell.names for a in "xyz") + "\n")
        for i in range(len(t)):
            fh.write(f"{t[i]:g}," + ",".join(f"{v * 1e3:.4f}" for v in J[i].ravel()) + "\n")


def calibration(out=HERE) -> None:
    """calibration-measurements.csv: the virtual cell's measurements for ``wingalign calibrate``."""
    from wingalign.study.calfile import write_measurements
    from wingalign.study.calrun import design, measure_true_cell
    from wingalign.virtual import CalibrationErrors, TrackerSpec, VirtualTracker, true_cell

    cell = load_cell(None)
    names = list(ERS)
    P = np.array([ERS[n] for n in names])
    spec = TrackerSpec()
    pl = design(cell, P, float(spec.sigma(np.zeros((1, 3)))[0]), configs=12, span=0.2, seed=0)
    true = true_cell(cell, CalibrationErrors(position=2e-4, angle=np.radians(0.002)), np.random.default_rng(3))
    meas = measure_true_cell(true, cell, pl, P, names, VirtualTracker(spec, np.random.default_rng(2012)))
    write_measurements(meas, Path(out) / "calibration-measurements.csv",
                       comment="virtual tracker readings of the paper cell (true geometry: 0.2 mm, 0.002 deg off the drawing, seed 3)")


if __name__ == "__main__":
    import sys

    main(sys.argv[1] if len(sys.argv) > 1 else HERE)
