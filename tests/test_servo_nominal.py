"""The paper's nominal move through the servo drives: tracking, internal force, convergence
of the contact forces to the inverse dynamics', and the supervisor staying quiet."""
from __future__ import annotations

import json

import numpy as np
import pytest
from cells import cell_dict, make_cell, paper_dict
from paths import PAPER_VECTORS

from wingalign.check import limits as checks
from wingalign.servo.api import build_inputs, cup_margins, run_inputs


@pytest.fixture(scope="module")
def paper_run():
    cell = make_cell(paper_dict())
    return run_inputs(build_inputs(cell))


def test_paper_move_tracks_to_a_micrometre(paper_run):
    """Stated figures for the 20 s move with the default (tuned, 10 Hz, feed-forward) drives:
    following error < 1 um (measured 0.3 um; the encoder count is 4.8 nm on x, y), internal
    force < 1 N (0.16 N), no supervisor action."""
    r = paper_run
    assert np.abs(r.following_error).max() < 1e-6
    assert r.internal_force.max() < 1.0
    assert (r.state == 0).all() and r.events["detected_at"] is None and r.events["stopped_at"] is None
    s = r.summary()
    assert s["saturated_samples"] == 0 and s["torque_saturation"].startswith("none")


def test_contact_forces_converge_to_inverse_dynamics(paper_run):
    """f(t) - f_ID(t) (wingalign.simulate's min-norm forces) stays below 0.5 N of ~2300 N and
    the wing ends where the plan ends, up to the static sag |f| / K of its springs."""
    r = paper_run
    plan = r.inputs.plan_run
    dev = np.linalg.norm(r.contact_force - plan.contact_force, axis=-1)
    assert dev.max() < 0.5
    assert dev[-200:].max() < 0.3
    sag = np.linalg.norm(plan.contact_force, axis=-1).max(1) / r.cell.servo.contact_stiffness  # (T,)
    assert np.abs(r.pose_error - sag).max() < 2e-6  # pose error is the sag (46 um) to 2 um


def test_final_displacements_match_shared_vectors(paper_run):
    """The axes end where SPEC.md's computed check values say (vectors/paper-2009.json)."""
    want = np.array(json.loads(PAPER_VECTORS.read_text())["final_displacement_mm"]) * 1e-3
    got = paper_run.joint_measured[-1] - paper_run.joint_measured[0]
    np.testing.assert_allclose(got, want, rtol=0, atol=1e-6)


def test_without_feedforward_the_axes_lag_but_hold():
    """Feed-forward off: the position loop alone lags by v / kp (mm), the integral carries
    the load; still stable, still under the limits, and the forces still converge."""
    cell = make_cell(duration=10.0)
    r = run_inputs(build_inputs(cell, feedforward=False))
    run = r.inputs.plan_run
    vpk = np.abs(run.velocity).max()
    kp = r.inputs.gains.kp.max()
    err = np.abs(r.following_error).max()
    assert 0.5 * vpk / kp < err < 1.5 * vpk / kp
    assert r.events["detected_at"] is None
    dev_end = np.linalg.norm(r.contact_force[-1] - run.contact_force[-1], axis=-1).max()
    assert dev_end < 20.0
    with_ff = run_inputs(build_inputs(cell))
    assert np.abs(with_ff.following_error).max() < 0.01 * err


def _cup_cell(**kw):
    d = cell_dict(**kw)
    for p in d["positioner"]:
        p["contact"] = {"normal": [0.0, 0.0, 1.0], "static_friction": 0.3, "vacuum_hold": "1500 N", "safety_factor": 2.0}
    return make_cell(d)


def test_cup_margins_agree_with_the_check_module():
    """cup_margins (N) and checks.evaluate_margins (relative) are the same conditions: same
    sign everywhere, and the same force values, on random forces."""
    cell = _cup_cell()
    rng = np.random.default_rng(3)
    F = rng.normal(0, 800, (200, 3, 3))
    hold, press, slip = cup_margins(cell, F)
    T = F.shape[0]
    z = np.zeros((T, 3, 3))
    m = checks.evaluate_margins(cell, z, z, z, z, z, F)
    np.testing.assert_array_equal(np.sign(hold), np.sign(m["hold"][2]))
    np.testing.assert_array_equal(np.sign(slip), np.sign(m["no_slip"][2]))
    np.testing.assert_allclose(slip, m["no_slip"][1] - m["no_slip"][0], atol=1e-9)
    assert np.isnan(press).all()  # no min_press in this cell: unchecked


def test_nominal_move_keeps_the_cups():
    cell = _cup_cell(duration=4.0)
    r = run_inputs(build_inputs(cell))
    assert r.cup["checked"] and not r.cup["broken"]
    assert r.summary()["cup_limit_broken"] is False
    # the kernel's running minima equal the python margins over the recorded forces
    hold, press, slip = cup_margins(cell, r.contact_force_wing)
    np.testing.assert_allclose(r.stats["cupmin"][:, 0], hold.min(0), rtol=1e-9)
    np.testing.assert_allclose(r.stats["cupmin"][:, 2], slip.min(0), rtol=1e-9)
