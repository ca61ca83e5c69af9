"""Temperature compensation: nominal points at 20 degC grown by 1 + cte (T - 20 degC)."""
import numpy as np
import pytest
from scipy.optimize import least_squares
from scipy.spatial.transform import Rotation

from wingalign.core.rotations import euler313_to_matrix
from wingalign.metrology.fit import fit_points
from wingalign.metrology.thermal import fit_scale, implied_temperature, scaled_fit, thermal_scale
from wingalign.model.errors import InputError

CTE = 23.1e-6  # aluminium, 1/K
#: the examples' wing points ({M}, m): up to 1.9 m from the wing frame's origin
P = np.array([[0.62, 1.75, 1.235], [-0.54, 1.68, 1.29], [0.70, 0.42, 1.18], [-0.61, 0.38, 1.32],
              [0.65, -0.90, 1.15], [-0.58, -1.02, 1.26], [0.54, -1.85, 1.09], [-0.45, -1.78, 1.205]])
NAMES = [f"ERS{i + 1}" for i in range(8)]
U = np.array([0.05, 0.06, -0.035, 0.025, -0.022, 0.005])
SIGMA = 10e-6  # m, per coordinate


def measured(T, seed=0, sigma=SIGMA):
    s = 1 + CTE * (T - 293.15)
    rng = np.random.default_rng(seed)
    return (s * P) @ euler313_to_matrix(U[3:]).T + U[:3] + rng.normal(scale=sigma, size=P.shape)


def test_thermal_scale_is_iso1():
    assert thermal_scale(CTE, 293.15) == 1.0
    assert thermal_scale(CTE, 298.15) == pytest.approx(1 + 5 * CTE, rel=1e-15)
    assert implied_temperature(1 + 5 * CTE, CTE) == pytest.approx(298.15, abs=1e-9)
    with pytest.raises(InputError, match="not a thermal expansion"):
        thermal_scale(23.1, 298.15)  # a cte in ppm/K given as 1/K


def test_a_wing_5K_warm_fits_to_noise_with_compensation_and_not_without():
    Q = measured(298.15)
    cov = np.broadcast_to(np.eye(3) * SIGMA**2, (8, 3, 3))
    rigid = fit_points(NAMES, P, Q, cov)
    comp = scaled_fit(NAMES, P, Q, cov, scale=thermal_scale(CTE, 298.15))
    assert rigid.max > 5e-5 and rigid.variance_factor > 20  # 0.2 mm of growth spread into every residual
    assert comp.rms < 2.5 * SIGMA * np.sqrt(3) and comp.variance_factor < 3  # noise only (chi^2/dof ~ 1)
    assert np.abs(comp.X - U[:3]).max() < 5 * SIGMA


def test_fitted_scale_matches_an_independent_solver_and_its_sigma_the_scatter():
    Q = measured(298.15, seed=1)
    sf = fit_scale(NAMES, P, Q)

    def resid(p):
        return (Q - (p[6] * P) @ Rotation.from_rotvec(p[3:6]).as_matrix().T - p[:3]).ravel()

    ref = least_squares(resid, np.r_[U[:3], Rotation.from_matrix(euler313_to_matrix(U[3:])).as_rotvec(), 1.0], xtol=1e-15, ftol=1e-15)
    assert sf.scale == pytest.approx(ref.x[6], abs=1e-11)
    assert np.abs(sf.fit.X - ref.x[:3]).max() < 1e-9
    # the scale's sigma against the scatter of 200 noisy draws (known sigmas: no variance factor)
    cov = np.broadcast_to(np.eye(3) * SIGMA**2, (8, 3, 3))
    draws = [fit_scale(NAMES, P, measured(298.15, seed=10 + i), cov) for i in range(200)]
    scales = np.array([d.scale for d in draws])
    assert np.std(scales) == pytest.approx(draws[0].sigma, rel=0.15)
    assert abs(scales.mean() - (1 + 5 * CTE)) < 4 * draws[0].sigma / np.sqrt(200)
    T = implied_temperature(sf.scale, CTE)
    assert abs(T - 298.15) < 4 * sf.sigma / CTE  # the thermometer check: within its uncertainty


def test_fit_scale_refuses_locks_and_nonsense():
    with pytest.raises(InputError, match="--lock"):
        fit_scale(NAMES, P, measured(293.15), lock={"z": 0.0})
    with pytest.raises(InputError, match="not a thermally grown image"):
        fit_scale(NAMES, P, 1.5 * measured(293.15))


def test_measure_compensates_a_warm_wing_from_its_files_temperature():
    import json

    from paths import REPO
    from typer.testing import CliRunner

    from wingalign.cli import app

    nom, warm = REPO / "examples" / "wing-nominal.csv", REPO / "tests" / "data" / "pointfiles" / "warm-25degC.csv"

    def run(*a):
        return CliRunner().invoke(app, ["measure", str(nom), str(warm), *a])

    r = run("--json")
    assert r.exit_code == 1 and "part temperature 25 degC not used: no cte" in r.stderr  # 0.2 mm of growth: every point an outlier
    r = run("--json", "--cte", "23.1e-6 1/K")
    assert r.exit_code == 0, r.output
    d = json.loads(r.stdout)
    assert d["rms"] < 0.02e-3 and d["thermal"]["scale"] == pytest.approx(1 + 5 * CTE, rel=1e-15)
    assert d["thermal"]["part_temperature"] == pytest.approx(298.15)
    d = json.loads(run("--json", "--cte", "23.1e-6 1/K", "--fit-scale").stdout)
    th = d["thermal"]
    assert th["fitted"] and abs(th["implied_temperature"] - 298.15) < 3 * th["implied_sigma"] and th["implied_sigma"] < 0.5
    for args, msg in ((["--part-temperature", "25"], "not a temperature"), (["--cte", "23.1e-6 1/degC"], "per kelvin"),
                      (["--part-temperature", "25 degC"], "expansion coefficient is needed")):
        r = run(*args)
        assert r.exit_code == 2 and msg in r.output and "Traceback" not in r.output, (args, r.output)
    r = CliRunner().invoke(app, ["measure", str(nom), str(REPO / "examples" / "wing-measured.csv"), "--cte", "23.1e-6 1/K"])
    assert r.exit_code == 2 and "--cte needs the part temperature" in r.output


def test_plan_takes_the_cells_cte(tmp_path):
    from paths import REPO
    from typer.testing import CliRunner

    from wingalign.cli import app

    warm = REPO / "tests" / "data" / "pointfiles" / "warm-25degC.csv"
    nom = REPO / "examples" / "wing-nominal.csv"
    base = ["plan", "--measured", str(nom), str(warm), "--no-figures", "--allow-unchecked", "--rate", "5"]
    r = CliRunner().invoke(app, base + ["--out", str(tmp_path / "a"), "--part-temperature", "25 degC"])
    assert r.exit_code == 2 and "expansion coefficient is needed" in r.output and not (tmp_path / "a").exists()
    text = (REPO / "src" / "wingalign" / "data" / "paper-2009.toml").read_text()
    cell = tmp_path / "warm.toml"
    cell.write_text(text.replace('center_of_mass = ["0 mm", "0 mm", "0 mm"]', 'center_of_mass = ["0 mm", "0 mm", "0 mm"]\ncte = "23.1e-6 1/K"', 1))
    r = CliRunner().invoke(app, [base[0], str(cell), *base[1:], "--out", str(tmp_path / "b"), "--json"])
    assert r.exit_code == 0, r.output
    import json

    m = json.loads((tmp_path / "b" / "measurement.json").read_text())
    assert m["thermal"]["scale"] == pytest.approx(1 + 5 * CTE) and m["rms"] < 0.02e-3
