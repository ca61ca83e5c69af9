"""A warm wing in the virtual cell: its points really are grown by 1 + cte (T - 20 degC)
(the physics, not noise), its tracker reports the part temperature with a stated error,
and a session compensates it (references: the true points' distances, which the fit
never sees; the virtual wing's true posture; the records)."""
from __future__ import annotations

import math
from dataclasses import replace

import numpy as np
import pytest
from paths import REPO
from sqlalchemy import select

from wingalign.core.rotations import euler313_to_matrix
from wingalign.metrology.pointfile import read_points
from wingalign.session import models as m
from wingalign.session.connect import SimSettings, make_link, make_source, make_virtual_cell
from wingalign.session.loop import align
from wingalign.session.recorder import DatabaseRecorder
from wingalign.session.records import open_records
from wingalign.session.resume import session_info
from wingalign.session.steps import FitOptions, PlanOptions, Setup, fit_and_judge
from wingalign.session.tolerance import Tolerance

CTE = 23.1e-6
START = (3e-3, -2e-3, 2.5e-3, math.radians(0.2), math.radians(-0.15), math.radians(0.1))
NOMINAL = read_points(REPO / "examples" / "wing-nominal.csv")
WARM = 298.15  # K, 5 K above the nominal points' 20 degC


@pytest.fixture
def warm_cell(limits_cell):
    return limits_cell.replace(cte=CTE)


def _pairwise(X):
    i, j = np.triu_indices(len(X), 1)
    return np.linalg.norm(X[i] - X[j], axis=1)


def test_the_virtual_wings_points_really_grow_and_the_tracker_reports_its_temperature(warm_cell):
    vc = make_virtual_cell(warm_cell, SimSettings(seed=5, noise=(0.0, 0.0), start_posture=START, part_temperature=WARM))
    ps = vc.measure(NOMINAL)
    ratio = _pairwise(ps.xyz) / _pairwise(NOMINAL.xyz)
    assert ratio == pytest.approx(1 + CTE * 5, abs=1e-12)  # distances between the points, not the fit: the physics
    sigma = vc.tracker.spec.thermometer_sigma
    assert 0 < abs(ps.part_temperature - WARM) < 4 * sigma  # read with the probe's stated error
    cold = make_virtual_cell(warm_cell, SimSettings(seed=5, noise=(0.0, 0.0), start_posture=START)).measure(NOMINAL)
    assert _pairwise(cold.xyz) / _pairwise(NOMINAL.xyz) == pytest.approx(1.0, abs=1e-12) and cold.part_temperature is None


def test_a_warm_wing_fits_to_noise_with_compensation_and_not_without(warm_cell):
    vc = make_virtual_cell(warm_cell, SimSettings(seed=6, start_posture=START, part_temperature=WARM))
    ps = vc.measure(NOMINAL)
    setup = Setup(cell=warm_cell, nominal=NOMINAL, target=np.zeros(6), tolerance=Tolerance(1e-4))
    comp, _ = fit_and_judge(setup, ps)  # the tracker's reported temperature, the cell's cte
    rigid, _ = fit_and_judge(replace(setup, fit=FitOptions(part_temperature=293.15)), ps)  # told it is at 20 degC
    assert comp.thermal.scale == pytest.approx(1 + CTE * 5, abs=CTE * 1.0)
    assert comp.variance_factor < 3 and not comp.flagged  # noise only
    assert rigid.variance_factor > 10 and rigid.flagged  # 0.2 mm of growth spread into the residuals
    fitted, _ = fit_and_judge(replace(setup, fit=FitOptions(fit_scale=True)), ps)
    th = fitted.thermal
    assert abs(th.implied_temperature - WARM) < 4 * th.implied_sigma  # the thermometer check


def test_a_session_on_a_warm_virtual_wing_reaches_0_1_mm_within_two_moves_and_records_the_scale(warm_cell, tmp_path):
    sim = SimSettings(seed=7, start_posture=START, part_temperature=WARM)
    setup = Setup(cell=warm_cell, nominal=NOMINAL, target=np.zeros(6), tolerance=Tolerance(1e-4), plan=PlanOptions(duration=3.0))
    link, vc = make_link("sim", warm_cell, sim)
    with open_records(tmp_path / "w.db") as rec:
        recorder = DatabaseRecorder(rec)
        recorder.begin_session(session_info(setup, operator="tester", tracker="sim", controller="sim", settings={"sim": sim.to_dict()}))
        out = align(setup, make_source("sim", vc), link, recorder, approve=lambda p, mm: "tester", controller="sim")
        assert out.outcome == "in_tolerance" and 1 <= out.moves <= 2, out.reason
        # the true warm wing (which the session never sees) is in tolerance too
        U = vc.posture
        s = vc.scale
        true = (s * NOMINAL.xyz) @ euler313_to_matrix(U[3:]).T + U[:3]
        assert np.linalg.norm(true - s * NOMINAL.xyz, axis=1).max() < 1e-4
        with rec.session() as db:
            details = [f.detail for f in db.scalars(select(m.FitRecord))]
        assert details and all(d["thermal"]["scale"] == pytest.approx(1 + CTE * 5, abs=CTE) for d in details)
        assert all(abs(d["thermal"]["part_temperature"] - WARM) < 1.0 and "part temperature line" in d["thermal"]["source"] for d in details)


def test_align_refuses_a_warm_wing_without_a_cte_before_the_database_opens(tmp_path):
    from typer.testing import CliRunner

    from wingalign.cli import app

    db = tmp_path / "w.db"
    base = ["align", str(REPO / "cells" / "paper-2009-limits.toml"), "--nominal", str(REPO / "examples" / "wing-nominal.csv"), "--db", str(db)]
    for extra, msg in ((["--sim-part-temperature", "25 degC"], "gives no [wing] cte"), (["--part-temperature", "25 degC"], "gives no [wing] cte"),
                       (["--sim-part-temperature", "25"], "not a temperature")):
        r = CliRunner().invoke(app, base + extra)
        assert r.exit_code == 2 and msg in r.output and "Traceback" not in r.output, (extra, r.output)
    assert not db.exists()
