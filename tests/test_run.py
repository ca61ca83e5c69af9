"""The Run results type: typed fields, one per thing the pipeline records."""
from __future__ import annotations

import dataclasses

import numpy as np
import pytest

import wingalign
from wingalign.core.dynamics import wrench_matrix
from wingalign.core.run import Run, summary
from wingalign.core.simulate import distributions, simulate


@pytest.fixture(scope="module")
def cell():
    return wingalign.load_cell(None).with_move(duration=2.0, rate=50.0)


def test_min_norm_run_records_engine_friction_and_motion(cell):
    run = simulate(cell, engine="numpy", friction=False)
    assert isinstance(run, Run) and run.cell is cell
    assert run.engine == "numpy" and run.friction is False and run.optimal is None
    np.testing.assert_array_equal(run.motion.t, run.t)
    assert dict(run.extra) == {"friction": False, "engine": "numpy"}
    with pytest.raises(TypeError):
        run.extra["friction"] = True  # a read-only view of the typed fields
    with pytest.raises(dataclasses.FrozenInstanceError):
        run.friction = True


def test_optimal_run_carries_its_solution(cell):
    assert "optimal" in distributions()  # registered by wingalign.check, core never imports it
    run = wingalign.simulate(cell, distribution="optimal")
    assert run.distribution == "optimal" and run.optimal is run.extra["optimal"]
    info = run.optimal.info()
    assert info["solver"] == "daqp" and info["status"] == {"SOLVED": len(run.t)}
    # the forces on the Run are the solution's, and they carry the wrench: W F = P
    np.testing.assert_array_equal(run.contact_force_wing, run.optimal.F)
    W = wrench_matrix(cell)
    np.testing.assert_allclose(run.contact_force_wing.reshape(len(run.t), -1) @ W.T, run.wrench, atol=1e-6 * np.abs(run.wrench).max())


def test_unknown_distribution_names_the_known_ones(cell):
    with pytest.raises(ValueError, match="'min-norm' or 'optimal'"):
        simulate(cell, distribution="maximal")


def test_summary_peaks_are_the_arrays_peaks(cell):
    run = simulate(cell)
    s = summary(run)
    k = int(np.argmax(np.abs(run.torque[:, 1, 2])))
    ax = s["axes"][f"{cell.names[1]}.z"]
    assert ax["peak_torque_Nm"] == abs(run.torque[k, 1, 2]) and ax["peak_torque_time_s"] == run.t[k]
    assert s["samples"] == len(run.t) == 101
