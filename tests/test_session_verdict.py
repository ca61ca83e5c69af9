"""The session's go/no-go is the one verdict of every command (wingalign.check.verdict).

Against ``wingalign plan`` run as a user runs it on the session's own recorded measurement
(the independent judge: the command's verdict, not the session's code), and for each
way a correction is not sent: a broken limit under a required margin, a measurement
outlier (re-measured, nothing moved), a check that refuses the move (too few samples).
"""
from __future__ import annotations

import dataclasses
import json
import math
import subprocess
import sys

import numpy as np
from paths import REPO
from sqlalchemy import select

from wingalign.metrology.pointfile import PointSet, read_points
from wingalign.session import models as m
from wingalign.session.connect import SimSettings, make_link, make_source
from wingalign.session.loop import align
from wingalign.session.recorder import DatabaseRecorder, MemoryRecorder
from wingalign.session.records import open_records
from wingalign.session.resume import session_info
from wingalign.session.steps import PlanOptions, Setup, measure_and_fit, plan_correction
from wingalign.session.tolerance import Tolerance

START = (3e-3, -2e-3, 2.5e-3, math.radians(0.2), math.radians(-0.15), math.radians(0.1))
NOM_FILE = REPO / "examples" / "wing-nominal.csv"
NOMINAL = read_points(NOM_FILE)
EXE = [sys.executable, "-c", "from wingalign.cli import main; main()"]


def _setup(cell, **plan):
    return Setup(cell=cell, nominal=NOMINAL, target=np.zeros(6), tolerance=Tolerance(1e-4), plan=PlanOptions(**{"duration": 3.0, **plan}))


def _one_plan(cell, setup, tmp_path, seed=3):
    link, vc = make_link("sim", cell, SimSettings(seed=seed, start_posture=START))
    rec = open_records(tmp_path / "w.db")
    r = DatabaseRecorder(rec)
    r.begin_session(session_info(setup, operator="t", tracker="sim", controller="sim", settings={}))
    it = r.begin_iteration(0, link.status().joint_dict())
    meas = measure_and_fit(setup, make_source("sim", vc), r, it)
    return rec, meas, plan_correction(setup, meas, r, it)


def _plan_cli(cell_path, raw, tmp_path, *extra):
    r = subprocess.run([*EXE, "plan", str(cell_path), "--measured", str(NOM_FILE), str(raw), "--target-posture", "0,0,0,0,0,0",
                        "--duration", "3", "--path", "geodesic", "--out", str(tmp_path / "plan"), "--json", "--force", *extra],
                       capture_output=True, text=True, timeout=300)
    assert r.returncode in (0, 1), r.stderr
    return r.returncode, json.loads(r.stdout)["verdict"]


def test_the_recorded_verdict_is_the_plan_commands_verdict(limits_cell, tmp_path):
    """A go and a no-go (10 % margin against the speed limits of a 0.3 s move): each as
    `wingalign plan` judges the same measurement file, and recorded in full on the plan."""
    cell_path = REPO / "cells" / "paper-2009-limits.toml"
    for label, setup, extra in (("GO", _setup(limits_cell), ()),
                                ("NO-GO", dataclasses.replace(_setup(limits_cell), plan=PlanOptions(duration=0.3, margin=0.9)),
                                 ("--margin", "90%"))):
        folder = tmp_path / label
        folder.mkdir()
        rec, meas, planned = _one_plan(limits_cell, setup, folder)
        raw = folder / "measured.csv"
        raw.write_bytes(meas.reading.raw)
        if label == "NO-GO":
            extra = (*extra, "--duration", "0.3")
        code, v = _plan_cli(cell_path, raw, folder, *extra)
        assert planned.decision.label == v["label"] == label and int(planned.decision.exit_code) == code == v["exit_code"]
        assert list(planned.decision.checked) == v["checked"] == ["measurement", "limits"]
        assert len(planned.decision.reasons) == len(v["reasons"])
        if label == "NO-GO":
            assert planned.program is None and all("90 % required" in r for r in v["reasons"])
            assert [r.split(":")[0] for r in planned.decision.reasons] == [r.split(":")[0] for r in v["reasons"]]
        with rec.session() as s:
            row = s.scalars(select(m.Plan)).one()
            assert row.verdict == label.lower() and row.decision == planned.decision.to_dict()
            if label == "NO-GO":
                assert s.scalars(select(m.Problem)).one().kind == "no_go" and s.scalars(select(m.Execution)).all() == []


class _OutlierOnce:
    """The virtual tracker, whose first reading has one point 1 mm off (a nest not seated)."""

    def __init__(self, source):
        self.source, self.readings = source, 0

    def measure(self, nominal, **kw):
        r = self.source.measure(nominal, **kw)
        self.readings += 1
        if self.readings == 1:
            xyz = r.points.xyz.copy()
            xyz[2, 2] += 1e-3
            p = r.points
            r = dataclasses.replace(r, points=PointSet(names=p.names, xyz=xyz, sigma=p.sigma, lines=p.lines, source=p.source, unit=p.unit))
        return r


def test_a_measurement_outlier_is_a_no_go_the_wing_is_measured_again_and_nothing_moved(limits_cell):
    link, vc = make_link("sim", limits_cell, SimSettings(seed=5, start_posture=START))
    rec = MemoryRecorder()
    rec.begin_session({})
    source = _OutlierOnce(make_source("sim", vc))
    before = vc.joint.copy()
    moved = []
    out = align(_setup(limits_cell), source, link, rec, approve=lambda p, mm: moved.append(vc.joint.copy()) or "t")
    assert out.outcome == "in_tolerance" and source.readings >= 3
    first = rec.iterations[0]
    assert first["plan"].verdict == "no-go" and first["step"] == "no-go: re-measure" and "execution" not in first
    d = first["plan"].decision
    assert d.reasons and all("outlier" in r for r in d.reasons) and "limits" in d.checked  # the limits held
    assert np.array_equal(moved[0], before)  # the first move sent came after the re-measurement
    # the second reading disagrees with the estimate made of the first (a point 1 mm off):
    # the consistency test starts the estimate afresh from it (wingalign.session.estimate)
    assert [p["kind"] for p in rec.problems] == ["no_go", "inconsistent"]
    assert rec.iterations[1]["estimate"]["reset"] and rec.iterations[1]["estimate"]["made_of"] == ["measurement 2"]


def test_a_correction_the_check_refuses_is_recorded_refused_and_not_sent(limits_cell, tmp_path):
    setup = _setup(limits_cell, duration=0.05)  # 6 samples at 100 Hz: too few to check (at least 11)
    link, vc = make_link("sim", limits_cell, SimSettings(seed=2, start_posture=START))
    rec = open_records(tmp_path / "w.db")
    r = DatabaseRecorder(rec)
    r.begin_session(session_info(setup, operator="t", tracker="sim", controller="sim", settings={}))
    before = vc.joint.copy()
    out = align(setup, make_source("sim", vc), link, r, approve=lambda p, mm: "t")
    assert (out.outcome, out.exit_code) == ("stopped", 1) and "REFUSED" in out.reason and "too few to check" in out.reason
    assert np.array_equal(vc.joint, before)
    with rec.session() as s:
        plan = s.scalars(select(m.Plan)).one()
        assert plan.verdict == "refused" and plan.decision["label"] == "REFUSED" and plan.decision["exit_code"] == 2
        assert s.scalars(select(m.Problem)).one().kind == "plan_refused"
        assert s.scalars(select(m.Execution)).all() == []
