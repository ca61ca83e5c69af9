"""The paper's case (SPEC.md, "The paper's case"): the shared cell file as is, the
packaged copy, the Fig. 4 axis ranges and the check vectors.

Matching the vectors only shows that our reading of the paper is the one SPEC.md
computed them with; the physical evidence is in test_dynamics / test_kinematics.
"""
from __future__ import annotations

import dataclasses
import json
import tomllib

import numpy as np
import pytest
from paths import PAPER_CELL, PAPER_VECTORS

import wingalign
from wingalign.model.cell import builtin_cell_path


@pytest.fixture(scope="module")
def cell():
    return wingalign.load_cell(PAPER_CELL)


@pytest.fixture(scope="module")
def run(cell):
    return wingalign.simulate(cell)


@pytest.fixture(scope="module")
def vectors():
    return json.loads(PAPER_VECTORS.read_text())


def test_shared_file_loads_as_is(cell):
    assert cell.name == "paper-2009" and cell.n == 3 and cell.names == ("P1", "P2", "P3")
    np.testing.assert_allclose(cell.attach, [[0.5, 1.1, 1.2], [-0.45, 1.32, 1.25], [0.25, -1.5, 1.1]], rtol=1e-15)
    np.testing.assert_allclose(cell.inertia, np.diag([780.0, 750.0, 830.0]))
    assert cell.mass == 500.0 and cell.gravity == 9.81
    np.testing.assert_allclose(cell.masses, [[110.0, 250.0, 35.0]] * 3)
    np.testing.assert_allclose(cell.lead, 0.005, rtol=1e-15)
    np.testing.assert_allclose(cell.reduction, [[1.0, 1.0, 0.02]] * 3)
    np.testing.assert_allclose(cell.rotor_inertia, [[5e-11, 5e-11, 1e-9]] * 3, rtol=1e-12)  # kg mm^2 as printed
    np.testing.assert_allclose(cell.friction, [[0.02, 0.02, 0.0]] * 3)
    np.testing.assert_allclose(cell.move.start, [0.05, 0.06, -0.035, 0.025, -0.022, 0.005], rtol=1e-15)
    np.testing.assert_array_equal(cell.move.target, 0.0)
    assert cell.move.duration == 20.0 and cell.move.rate == 100.0 and cell.move.samples == 2001


def test_builtin_cell_has_the_same_keys_and_values_as_the_shared_file(cell):
    with open(PAPER_CELL, "rb") as fh:
        shared = tomllib.load(fh)
    with open(builtin_cell_path(), "rb") as fh:
        packaged = tomllib.load(fh)
    assert packaged == shared
    builtin = wingalign.load_cell(None)
    for f in dataclasses.fields(builtin):
        if f.name in ("source", "sha256", "raw"):
            continue
        a, b = getattr(builtin, f.name), getattr(cell, f.name)
        if dataclasses.is_dataclass(a):
            for g in dataclasses.fields(a):
                np.testing.assert_array_equal(getattr(a, g.name), getattr(b, g.name), err_msg=f"{f.name}.{g.name}")
        else:
            np.testing.assert_array_equal(a, b, err_msg=f.name)


# Fig. 4's axis ranges (mm) per positioner and axis, from SPEC.md
FIG4_MM = {
    "P1": [(-40, 0), (-100, 0), (0, 100)],
    "P2": [(-40, 0), (-100, 0), (0, 100)],
    "P3": [(-100, 0), (-100, 0), (0, 10)],
}


def test_displacements_stay_inside_fig4_axis_ranges(run):
    """Each displacement stays inside its Fig. 4 plot range widened by 1 % of the range's
    width at either end. Why the margin: the check vectors computed from SPEC.md (and
    we) give P1's y axis a final displacement of -100.63 mm, 0.6 % past the figure's
    -100 mm axis end; a plot axis is not a bound, and the paper's curve ends at the edge."""
    S = run.displacement * 1e3
    for i, name in enumerate(run.cell.names):
        for k in range(3):
            lo, hi = FIG4_MM[name][k]
            pad = 0.01 * (hi - lo)
            assert lo - pad <= S[:, i, k].min() and S[:, i, k].max() <= hi + pad, (name, "xyz"[k], S[:, i, k].min(), S[:, i, k].max())
    # the fact that needs the margin (if this changes, the margin can go)
    assert -100.7 < S[-1, 0, 1] < -100.0


def test_matches_the_check_vectors(cell, run, vectors):
    """To the printed precision (4 decimals): |ours - printed| <= 0.5e-4 (+ rounding)."""
    tol = 0.5e-4 + 1e-9
    np.testing.assert_allclose(run.displacement[-1] * 1e3, vectors["final_displacement_mm"], rtol=0, atol=tol)
    np.testing.assert_allclose(run.contact_force_wing[0], vectors["contact_force_t0_wing_frame_N"], rtol=0, atol=tol)
    k10 = int(np.flatnonzero(np.isclose(run.t, 10.0))[0])
    np.testing.assert_allclose(run.torque[k10] * 1e3, vectors["torque_t10_Nmm"], rtol=0, atol=tol)
    assert abs(np.abs(run.velocity).max() * 1e3 - vectors["peak_speed_mm_s"]) <= tol
