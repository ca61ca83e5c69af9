"""The virtual cell: true geometry, virtual tracker, point files, the stepped servo.

Checks against things the virtual cell does not compute itself: sample statistics of the
drawn errors and of the tracker noise against the stated sigmas, the point-file reader,
the one-shot servo kernel (``simulate_servo``), the static equilibrium of the wing, and
the kinematics of a controlled stop (the path time advances by stop_time / 2).
"""
from __future__ import annotations

import numpy as np
import pytest

from wingalign.core import kinematics
from wingalign.execute.program import SetpointProgram
from wingalign.metrology.pointfile import PointFileError, PointSet, read_points, write_points
from wingalign.servo.api import simulate_servo
from wingalign.servo.inputs import build_inputs
from wingalign.servo.run import run_inputs
from wingalign.servo.stepper import ServoStepper
from wingalign.virtual import CalibrationErrors, TrackerSpec, VirtualCell, VirtualTracker, true_cell

# the paper's cell with limits and cups, and its program: conftest's limits_cell / limits_program
cell = pytest.fixture(lambda limits_cell: limits_cell, name="cell", scope="session")
program = pytest.fixture(lambda limits_program: limits_program, name="program", scope="session")


def test_true_cell_errors_have_the_stated_sigmas(cell):
    e = CalibrationErrors(position=2e-4, angle=np.deg2rad(0.002))
    assert true_cell(cell, CalibrationErrors(), np.random.default_rng(1)) is cell
    draws = [true_cell(cell, e, np.random.default_rng(s)) for s in range(400)]
    d_origin = np.array([c.base_origin - cell.base_origin for c in draws]).ravel()
    d_attach = np.array([c.attach - cell.attach for c in draws]).ravel()
    d_yaw = np.array([c.base_yaw - cell.base_yaw for c in draws]).ravel()
    for d, sig in ((d_origin, e.position), (d_attach, e.position), (d_yaw, e.angle)):
        assert abs(d.std() / sig - 1) < 0.06  # 3600 or 1200 draws: ~2-3 % standard error
        assert abs(d.mean()) < 4 * sig / np.sqrt(d.size)
    again = true_cell(cell, e, np.random.default_rng(7))
    assert np.array_equal(again.attach, true_cell(cell, e, np.random.default_rng(7)).attach)
    assert np.array_equal(again.masses, cell.masses) and again.move == cell.move


def test_calibration_errors_refuse_bad_sigmas():
    with pytest.raises(ValueError, match="position"):
        CalibrationErrors(position=-1.0)
    with pytest.raises(ValueError, match="angle"):
        CalibrationErrors(angle=float("nan"))


def test_tracker_noise_follows_the_mpe_as_two_sigma():
    spec = TrackerSpec(station=(0.0, 0.0, 0.0))
    tr = VirtualTracker(spec, np.random.default_rng(3))
    ranges = np.array([1.0, 5.0, 20.0])
    pts = np.array([[r, 0.0, 0.0] for r in ranges])
    zero = np.zeros(6)
    samples = np.array([tr.measure(["a", "b", "c"], pts, zero).xyz - pts for _ in range(3000)])  # (3000, 3, 3)
    expected = (15e-6 + 6e-6 * ranges) / 2
    got = samples.std(axis=0)  # per point, per coordinate
    assert np.allclose(got / expected[:, None], 1.0, atol=0.05)
    # the file's sigma is the same number, so the fit weighs each point by it
    ps = tr.measure(["a", "b", "c"], pts, zero)
    assert np.allclose(ps.sigma, expected[:, None])


def test_tracker_dropout_and_posture():
    spec = TrackerSpec(dropout=0.3, mpe_constant=0.0, mpe_per_metre=0.0)
    tr = VirtualTracker(spec, np.random.default_rng(5))
    names = [f"T{k}" for k in range(50)]
    P = np.random.default_rng(0).uniform(-1, 1, (50, 3))
    U = np.array([0.05, -0.02, 0.01, 0.1, -0.05, 0.2])
    kept = 0
    for _ in range(100):
        ps = tr.measure(names, P, U)
        kept += len(ps)
        idx = [names.index(n) for n in ps.names]
        R, X = kinematics.rigid_fit(P[idx], ps.xyz)  # the noiseless points are the wing moved rigidly
        assert np.allclose(R @ P[idx].T + X[:, None], ps.xyz.T, atol=1e-12)
    assert abs(kept / 5000 - 0.7) < 0.03  # binomial sd 0.0065
    with pytest.raises(ValueError, match="dropout"):
        TrackerSpec(dropout=1.0)


def test_point_file_round_trip_with_awkward_names(tmp_path):
    ps = PointSet(names=("A,1", '#B', 'say "C"', "D"), xyz=np.array([[1.0, 2.0, 3.0], [0.1, 0.2, 0.3], [-1e-7, 5.0, 1e3], [1 / 3, 2 / 3, 1.0]]),
                  sigma=np.full((4, 3), 2.5e-5), lines=(2, 3, 4, 5), source="x", unit="m")
    p = write_points(tmp_path / "m.csv", ps, "mm", comment="virtual tracker\nseed 0")
    back = read_points(p, "mm")
    assert back.names == ps.names
    assert np.allclose(back.xyz, ps.xyz, rtol=1e-15, atol=1e-18) and np.allclose(back.sigma, ps.sigma, rtol=1e-15)
    with pytest.raises(PointFileError, match="line break"):
        write_points(tmp_path / "bad.csv", PointSet(("a\nb",), np.zeros((1, 3)), None, (2,), "x", "m"))


def test_virtual_cell_starts_at_rest_on_its_springs(cell):
    U0 = np.array([0.01, -0.02, 0.005, 0.01, 0.015, -0.01])
    vc = VirtualCell(cell, errors=CalibrationErrors(2e-4, 3e-5), seed=4, start_posture=U0)
    tc = vc.true_cell
    # the joints are the true cell's inverse kinematics of the start posture
    assert np.allclose(vc.joint, kinematics.joint_positions(tc, U0), atol=1e-15)
    # the wing sags under its weight: the springs carry m g, with no moment about the centre of mass
    R, Xc = vc.wing_pose()
    e = kinematics.from_joint(tc, vc.joint)
    f = tc.servo.contact_stiffness * (e - Xc - (tc.attach - tc.com) @ R.T)
    assert np.allclose(f.sum(0), [0, 0, tc.mass * tc.gravity], atol=1e-3)
    assert np.allclose(np.cross((tc.attach - tc.com) @ R.T, f).sum(0), 0, atol=1e-3)
    sag = tc.mass * tc.gravity / tc.n / tc.servo.contact_stiffness
    assert np.abs(vc.posture[:3] - U0[:3]).max() < 3 * sag


def test_virtual_cell_measured_by_its_tracker(cell, tmp_path):
    from wingalign.metrology.fit import fit_points, sigma_to_cov

    vc = VirtualCell(cell, seed=2)
    names = [f"ERS{k}" for k in range(8)]
    pts = np.random.default_rng(1).uniform([-2, -2, 0.8], [2, 2, 1.4], (8, 3))
    nominal = PointSet(tuple(names), pts, None, tuple(range(2, 10)), "nominal", "m")
    m = vc.measure(nominal)
    back = read_points(write_points(tmp_path / "meas.csv", m), "mm")
    fit = fit_points(back.names, nominal.xyz, back.xyz, sigma_to_cov(back.sigma))
    R_true = kinematics.forward_kinematics(cell, kinematics.joint_positions(cell, vc.posture)).R
    assert np.abs(fit.X - vc.posture[:3]).max() < 1e-4  # tracker noise ~25 um, 8 points
    assert np.abs(fit.R - R_true).max() < 1e-4
    assert 0.1 < fit.variance_factor < 3.0  # the file's sigmas describe the noise


def test_stepper_in_slices_equals_the_one_shot_kernel(cell):
    inp = build_inputs(cell, ["P2.z:stall@5s"])
    one = run_inputs(inp)
    st = ServoStepper(inp)
    sizes = np.random.default_rng(0).integers(1, 400, 200)
    k = 0
    while not st.finished:
        st.advance(int(sizes[k % len(sizes)]))
        k += 1
    v = st.run_view()
    n = st.tick
    assert st.state == "stopped" and st.reason() == "following_error" and st.reason_target() == "P2.z"
    assert np.array_equal(v.joint_measured, one.joint_measured[:n]) and np.array_equal(v.torque, one.torque[:n])
    assert v.events == one.events


def test_commanded_stop_decelerates_along_the_path(cell):
    inp = build_inputs(cell)
    st = ServoStepper(inp)
    st.advance(8000)
    assert st.request_stop("stop_command")
    assert not st.request_stop("again")  # already stopping
    t_req = st.tick * st.period
    st.run_to_end()
    v = st.run_view()
    assert st.state == "stopped" and st.reason() == "stop_command"
    stop_time = cell.servo.stop_time
    assert v.events["stopped_at"] <= t_req + 2 * stop_time + 1e-9
    # the path time advances by the integral of the smoothstep rate: stop_time / 2
    assert abs(v.path_time[-1] - (t_req + stop_time / 2)) < 2 * st.period
    # and the command stays on the plan: the last command is the plan at that path time
    plan_j = inp.plan_run.joint
    k = int(round(v.path_time[-1] / st.period))
    cmd = v.joint_measured[-1] + v.following_error[-1]
    assert np.abs(cmd - plan_j[k]).max() < 1e-6


def test_virtual_cell_move_matches_wingalign_servo(cell, program):
    vc = VirtualCell(cell)
    prog = program.start_at(vc.encoders().ravel())
    assert np.abs(prog.shift).max() < 1e-8  # ideal cell: only the encoder quantisation
    st = vc.start_move(prog)
    st.run_to_end()
    ref = simulate_servo(cell)
    v = st.run_view()
    assert st.completed and st.tick == len(ref.t)
    res = cell.servo.encoder_resolution.max()
    assert np.abs(v.following_error - ref.following_error).max() <= 2.5 * res
    assert np.abs(v.joint_measured - ref.joint_measured).max() <= 2.5 * res
    vc.end_move()
    assert vc.moves == 1 and vc.active is None
    # a second move from where the first ended: back to the start, from the actual state
    back = SetpointProgram.from_cell(cell.with_move(start=cell.move.target, target=cell.move.start))
    st2 = vc.start_move(back.start_at(vc.encoders().ravel()))
    st2.run_to_end()
    assert st2.completed
    vc.end_move()
    assert np.abs(vc.posture[:3] - cell.move.start[:3]).max() < 1e-4
