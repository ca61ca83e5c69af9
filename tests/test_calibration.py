"""Calibration of a cell (wingalign.study.calibration, calplan, calfile; `wingalign calibrate`).

Errors are planted in a synthetic cell (the virtual cell's true geometry), the tracker's
measurements of it are simulated with noise, and the identification must recover the
planted values within its stated uncertainty: the coverage of the 1- and 2-sigma
intervals and the Mahalanobis distance are checked over many trials. Data that cannot
identify a parameter must flag it instead of giving a number.
"""
from __future__ import annotations

import tomllib

import numpy as np
import pytest
from cells import make_cell, paper_dict, square_cell_dict, to_toml, write_cell
from paths import PAPER_CELL
from typer.testing import CliRunner

from wingalign.cli import app
from wingalign.core.kinematics import forward_kinematics, joint_positions
from wingalign.model.cell import load_cell, parse_cell
from wingalign.study import calfile, calplan
from wingalign.study import calibration as cal

ERS = np.array([[1.0, 1.0, 1.0], [-1.0, 1.2, 1.1], [0.5, -1.4, 1.0], [0.0, 0.0, 1.5], [0.2, 0.3, 0.9]])
SIGMA = 1e-5


def planted(cell, rng, position=1e-3, angle=1e-3):
    """The cell with base origins, ball centres and yaws drawn about the file's."""
    try:
        from wingalign.virtual import CalibrationErrors, true_cell
    except ImportError:  # before issue 10 lands: the same draw, written out
        N = cell.n
        return cell.replace(base_origin=cell.base_origin + rng.standard_normal((N, 3)) * position,
                            attach=cell.attach + rng.standard_normal((N, 3)) * position,
                            base_yaw=cell.base_yaw + rng.standard_normal(N) * angle)
    return true_cell(cell, CalibrationErrors(position=position, angle=angle), rng)


def truth(c):
    return cal.pack(c.base_origin, c.base_yaw, c.attach)


@pytest.fixture(scope="module")
def paper():
    return load_cell(PAPER_CELL)


@pytest.fixture(scope="module")
def design(paper):
    p = calplan.plan(paper, configs=12, wing_points=ERS, span=0.2, sigma=SIGMA)
    return p.joint, [k for k, kd in enumerate(p.kind) if kd == "wing"]


def test_exact_data_recovers_the_planted_geometry(paper, design):
    joint, wing = design
    true = planted(paper, np.random.default_rng(3))
    m = cal.synthetic(true, joint, ers_nominal=ERS, wing_configs=wing, sigma=SIGMA, rng=None)
    res = cal.calibrate(paper, m)
    ok = res.identified
    assert ok[[7 * i + k for i in range(3) for k in range(4)]].all()  # every b_i, gamma_i
    # exact up to the curvature of the null space (the corrected cell is the minimum-norm
    # one, not the true one, along the directions nothing sees): below 1% of a sigma
    assert (np.abs(res.estimate[ok] - truth(true)[ok]) < 0.01 * res.sigma[ok]).all()
    assert res.chi2 < 1e-2
    # the ball centres are seen only through the posture: the corrected cell puts the wing
    # where the true cell does, at postures it was not calibrated at
    U = np.array([[0.03, -0.02, 0.01, 0.02, -0.01, 0.015], [-0.02, 0.01, 0.0, -0.01, 0.02, 0.0]])
    jt = joint_positions(paper, U)
    before = forward_kinematics(true, jt).U - forward_kinematics(paper, jt).U
    after = forward_kinematics(true, jt).U - forward_kinematics(res.cell, jt).U
    assert np.abs(before).max() > 1e-4
    assert np.abs(after).max() < 1e-6


@pytest.mark.parametrize("wing_on", [True, False])
def test_coverage_over_many_trials(paper, design, wing_on):
    """The stated sigmas are right: over trials, z = (estimate - truth) / sigma is N(0, 1)."""
    joint, wing = design
    trials = 80 if wing_on else 200
    rng = np.random.default_rng(11)
    z, d2, k_used = [], [], None
    for _ in range(trials):
        true = planted(paper, rng)
        m = cal.synthetic(true, joint, ers_nominal=ERS if wing_on else None, wing_configs=wing if wing_on else (),
                          ball_configs=[k for k in range(len(joint)) if k not in wing], sigma=SIGMA, rng=rng)
        res = cal.calibrate(paper, m)
        ok = res.identified
        e = res.estimate[ok] - truth(true)[ok]
        z.append(e / res.sigma[ok])
        d2.append(e @ np.linalg.solve(res.cov[np.ix_(ok, ok)], e))
        k_used = ok.sum()
    z = np.concatenate(z)
    assert k_used == 12  # b (3) and gamma per positioner
    assert 0.63 <= np.mean(np.abs(z) < 1) <= 0.73, np.mean(np.abs(z) < 1)
    assert 0.93 <= np.mean(np.abs(z) < 2) <= 0.975
    # Mahalanobis distance: chi^2 with k dof, mean k, sd sqrt(2k / trials)
    assert abs(np.mean(d2) - k_used) < 4 * np.sqrt(2 * k_used / trials)


def test_ball_centres_unidentified_without_the_wing(paper, design):
    joint, wing = design
    true = planted(paper, np.random.default_rng(5))
    m = cal.synthetic(true, joint, sigma=SIGMA, rng=np.random.default_rng(6), ball_configs=range(len(joint)))
    res = cal.calibrate(paper, m)
    assert res.unidentified == [f"{n}.attach.{a}" for n in paper.names for a in "xyz"]
    assert np.isnan(res.estimate[~res.identified]).all() and np.isnan(res.sigma[~res.identified]).all()
    np.testing.assert_allclose(res.cell.attach, paper.attach, atol=1e-12)  # nothing measured, nothing changed


def test_yaw_unidentified_when_a_positioner_never_moves_sideways(paper):
    """One joint configuration: each ball seen at one place, b_i and gamma_i confounded."""
    j0 = joint_positions(paper, np.zeros(6))
    joint = j0[None] + np.array([[0, 0, 0], [0, 0, 0.05], [0, 0, -0.05]])[:, None, :]
    true = planted(paper, np.random.default_rng(7))
    res = cal.calibrate(paper, cal.synthetic(true, joint, sigma=SIGMA, rng=np.random.default_rng(8)))
    flagged = set(res.unidentified)
    for n in paper.names:
        assert f"{n}.base.yaw" in flagged
        assert f"{n}.base.origin.z" not in flagged  # the vertical axis still pins b_z


def test_translation_only_wing_confounds_base_and_ball_centre(paper):
    """The wing only translates and no ball is measured: b_i + R r_i is all the data see."""
    U = np.array([[dx, dy, dz, 0, 0, 0] for dx in (-0.03, 0.03) for dy in (-0.03, 0.03) for dz in (-0.02, 0.02)])
    joint = joint_positions(paper, U)
    true = planted(paper, np.random.default_rng(9))
    m = cal.synthetic(true, joint, ers_nominal=ERS, wing_configs=range(len(U)), sigma=SIGMA, rng=np.random.default_rng(10))
    res = cal.calibrate(paper, m)
    flagged = set(res.unidentified)
    assert {f"{n}.base.origin.{a}" for n in paper.names for a in "xyz"} <= flagged


def test_plan_stays_within_strokes_and_identifies_bases():
    d = square_cell_dict()
    home = joint_positions(parse_cell(d), np.zeros(6))
    for p, h in zip(d["positioner"], home):
        p["stroke"] = [[f"{float(v - 0.08) * 1e3!r} mm", f"{float(v + 0.12) * 1e3!r} mm"] for v in h]
    cell = parse_cell(d, source="<square>")
    pl = calplan.plan(cell, configs=10, wing_points=ERS * 1.5, sigma=SIGMA)
    st = cell.limits.stroke
    assert ((pl.joint >= st[..., 0] - 1e-12) & (pl.joint <= st[..., 1] + 1e-12)).all()
    assert pl.range_source == "stroke"
    assert {"ball", "wing"} == set(pl.kind)
    bases = [7 * i + k for i in range(cell.n) for k in range(4)]
    assert pl.identified[bases].all() and (pl.sigma[bases] < 1e-4).all()
    # the plan is better conditioned than as many random configurations inside the strokes
    rng = np.random.default_rng(0)
    rand = st[..., 0] + rng.random((10, 1, 3)) * (st[..., 1] - st[..., 0])
    r = cal.identifiability(cal._jacobian(truth(cell), cal.synthetic(cell, rand, sigma=SIGMA)))
    assert np.nanmax(pl.sigma[bases]) < np.sqrt(np.diag(r.cov))[bases].max()


def test_plan_without_strokes_needs_a_span(paper):
    with pytest.raises(Exception, match="no stroke.*--span"):
        calplan.plan(paper)


# ---------------------------------------------------------------------------
# The file and the command
# ---------------------------------------------------------------------------


def _write_case(tmp_path, paper, design, seed=1):
    joint, wing = design
    true = planted(paper, np.random.default_rng(seed))
    m = cal.synthetic(true, joint, ers_nominal=ERS, wing_configs=wing, names=[f"E{i + 1}" for i in range(len(ERS))],
                      sigma=SIGMA, rng=np.random.default_rng(seed + 1))
    meas = tmp_path / "meas.csv"
    calfile.write_measurements(m, meas, comment="synthetic")
    ers = tmp_path / "ers.csv"
    ers.write_text("name,x,y,z\n" + "".join(f"E{i + 1},{x * 1e3:.9f},{y * 1e3:.9f},{z * 1e3:.9f}\n" for i, (x, y, z) in enumerate(ERS)))
    return true, m, meas, ers


def test_file_round_trip(tmp_path, paper, design):
    _, m, meas, ers = _write_case(tmp_path, paper, design)
    from wingalign.metrology.pointfile import read_points

    back = calfile.read_measurements(meas, list(paper.names), nominal=read_points(ers))
    np.testing.assert_allclose(back.joint, m.joint, atol=1e-9)
    np.testing.assert_allclose(back.ball_xyz, m.ball_xyz, atol=1e-9)
    np.testing.assert_allclose(back.ers_xyz, m.ers_xyz, atol=1e-9)
    np.testing.assert_allclose(back.ers_nominal, m.ers_nominal, atol=1e-12)
    assert back.sigma_given


def test_units_in_the_header(tmp_path, paper):
    j0 = joint_positions(paper, np.zeros(6))
    rows_mm = "\n".join(f"C{k},{n},{(j0[i, 0] + dx) * 1e3:.9f},{j0[i, 1] * 1e3:.9f},{j0[i, 2] * 1e3:.9f}," +
                        ",".join(f"{v * 1e3:.9f}" for v in (j0 + [dx, 0, 0]).ravel())
                        for k, dx in enumerate((0.0, 0.05)) for i, n in enumerate(paper.names))
    head = ",".join(["config", "point", "x", "y", "z"] + [f"{n}_{a}" for n in paper.names for a in "xyz"])
    a = tmp_path / "mm.csv"
    a.write_text(head + "\n" + rows_mm + "\n")
    m_mm = calfile.read_measurements(a, list(paper.names))
    b = tmp_path / "m.csv"
    rows_m = "\n".join(",".join(f[:2] + [repr(float(v) / 1e3) for v in f[2:]]) for f in (r.split(",") for r in rows_mm.splitlines()))
    b.write_text(",".join(c if c in ("config", "point") else f"{c} [m]" for c in head.split(",")) + "\n" + rows_m + "\n")
    m_m = calfile.read_measurements(b, list(paper.names))
    np.testing.assert_allclose(m_m.ball_xyz, m_mm.ball_xyz, rtol=1e-12)
    np.testing.assert_allclose(m_m.joint, m_mm.joint, rtol=1e-12)
    assert not m_mm.sigma_given


@pytest.mark.parametrize("edit, message", [
    (lambda t: t.replace("x [mm]", "x [kg]", 1), "not a unit of length"),
    (lambda t: t.replace(",P3_z [mm]", ""), "lacks P3_z"),
    (lambda t: t.replace("C1,P2,", "C1,P9,", 1), "'P9' is neither a positioner"),
    (lambda t: t.replace("C1,P2,", "C1,P1,", 1), "measured twice"),
    (lambda t: t.replace(",0.010000,", ",-0.010000,", 1), "sigma must be positive"),
    (lambda t: t.replace(",0.010000,", ",nan,", 1), "is not finite"),
    (lambda t: t.replace("C1,P2,", "C1,P\r2,", 1), "a carriage return inside the line"),  # csv.Error, named (pointfile._fields)
    (lambda t: t.replace("x [mm]", "x\r [mm]", 1), "line 2: not a CSV line"),  # the header (line 1 is a comment)
])
def test_bad_measurement_files_exit_2_and_write_nothing(tmp_path, paper, design, edit, message):
    _, _, meas, ers = _write_case(tmp_path, paper, design)
    meas.write_text(edit(meas.read_text()))
    out = tmp_path / "out.toml"
    r = CliRunner().invoke(app, ["calibrate", str(PAPER_CELL), "-m", str(meas), "--nominal", str(ers), "-o", str(out)])
    assert r.exit_code == 2, r.output
    assert message in " ".join(r.output.split())
    assert not out.exists()


def test_inconsistent_joint_readings_in_a_config(tmp_path, paper, design):
    _, _, meas, ers = _write_case(tmp_path, paper, design)
    lines = meas.read_text().splitlines()
    f = lines[3].split(",")
    f[-1] = repr(float(f[-1]) + 1.0)
    lines[3] = ",".join(f)
    meas.write_text("\n".join(lines) + "\n")
    r = CliRunner().invoke(app, ["calibrate", str(PAPER_CELL), "-m", str(meas), "--nominal", str(ers), "-o", str(tmp_path / "o.toml")])
    assert r.exit_code == 2 and "different from its line" in " ".join(r.output.split())


def test_cli_writes_the_corrected_cell_keeping_the_rest(tmp_path, paper, design):
    true, _, meas, ers = _write_case(tmp_path, paper, design)
    out, js = tmp_path / "calibrated.toml", tmp_path / "cal.json"
    r = CliRunner().invoke(app, ["calibrate", str(PAPER_CELL), "-m", str(meas), "--nominal", str(ers), "-o", str(out), "--json", str(js)])
    assert r.exit_code == 0, r.output
    text = out.read_text()
    assert "# rail friction coefficients" in text and "# end-effector centre r_i in {M}" in text  # comments kept
    new, old = tomllib.loads(text), paper_dict()
    for k in ("cell", "wing", "move"):
        assert new[k] == old[k]
    for pn, po in zip(new["positioner"], old["positioner"]):
        assert {k: v for k, v in pn.items() if k not in ("attach", "base")} == {k: v for k, v in po.items() if k not in ("attach", "base")}
    c = load_cell(out)
    import json

    d = json.loads(js.read_text())
    for i, n in enumerate(paper.names):
        for k, a in enumerate("xyz"):
            e = d["parameters"][f"{n}.base.origin.{a}"]
            assert abs(c.base_origin[i, k] - e["estimate"]) < 1e-7  # written to 0.1 um
            assert abs(e["estimate"] - true.base_origin[i, k]) < 5 * e["sigma"]
        assert d["parameters"][f"{n}.attach.x"]["estimate"] is None
    assert "unidentified" in text.splitlines()[1]
    assert "cannot identify" in " ".join(r.output.split())


def test_cli_plan(tmp_path):
    d = square_cell_dict()
    home = joint_positions(parse_cell(d), np.zeros(6))
    for p, h in zip(d["positioner"], home):
        p["stroke"] = [[f"{float(v - 0.1) * 1e3!r} mm", f"{float(v + 0.1) * 1e3!r} mm"] for v in h]
    cellf = write_cell(tmp_path, d, "sq.toml")
    out = tmp_path / "plan.csv"
    r = CliRunner().invoke(app, ["calibrate", str(cellf), "--plan", "--configs", "6", "-o", str(out), "--json", str(tmp_path / "p.json")])
    assert r.exit_code == 0, r.output
    rows = [ln for ln in out.read_text().splitlines() if not ln.startswith("#")]
    assert rows[0].startswith("config,kind,Q1_x [mm]") and len(rows) == 7
    r = CliRunner().invoke(app, ["calibrate", str(PAPER_CELL), "--plan", "-o", str(tmp_path / "p2.csv")])
    assert r.exit_code == 2 and "--span" in r.output
