"""Aligning to the part the wing joins: the join file's checks, sessions on the virtual
cell whose mating part is off its nominal (and drifting), the records, ``align --join
--json`` as a user runs it.

Independent references: the virtual cell's true wing posture and the mating part's true
posture (which the session never sees): the wing must end where the mating part says
(its nominal carried with the part's true error), not at the nominal target, and the
characteristics computed from those true postures must lie in their zones.
"""
from __future__ import annotations

import json
import subprocess
import sys

import numpy as np
import pytest
from paths import REPO
from sqlalchemy import select

from wingalign.core.rotations import euler313_to_matrix
from wingalign.metrology.joinfit import mapped_nominal
from wingalign.metrology.pointfile import read_points
from wingalign.metrology.zones import characteristic_deviation
from wingalign.model.joinfile import JoinError, load_join as read_join_file
from wingalign.session import models as m
from wingalign.session.connect import SimSettings, make_link, make_source
from wingalign.session.join import attach_mating, load_join
from wingalign.session.loop import align
from wingalign.session.recorder import DatabaseRecorder, MemoryRecorder
from wingalign.session.records import open_records
from wingalign.session.resume import session_info, setup_from_session
from wingalign.session.steps import PlanOptions, Setup
from wingalign.session.tolerance import Tolerance

CELL = REPO / "cells" / "paper-2009-limits.toml"
NOMINAL_FILE = REPO / "examples" / "wing-nominal.csv"
JOIN = REPO / "examples" / "join.toml"
NOMINAL = read_points(NOMINAL_FILE)
START = (3e-3, -2e-3, 2.5e-3, 0.0035, -0.0026, 0.0017)
#: the issue's case: 2 mm and 1 mrad off
ERROR = np.array([2e-3, 1e-3, -1.5e-3, 0.5e-3, 0.3e-3, -0.8e-3])
EXE = [sys.executable, "-c", "from wingalign.cli import main; main()"]


def _session(cell, recorder, *, error=ERROR, drift=None, seed=3, method="tolerance", max_iterations=4):
    join = load_join(JOIN, NOMINAL, method=method)
    setup = Setup(cell=cell, nominal=NOMINAL, target=np.zeros(6), tolerance=Tolerance(1e-4), plan=PlanOptions(duration=3.0),
                  max_iterations=max_iterations, join=join)
    sim = SimSettings(seed=seed, start_posture=START, mating_error=tuple(error), mating_drift=None if drift is None else tuple(drift))
    link, vc = make_link("sim", cell, sim)
    attach_mating(vc, join, sim.mating_error, sim.mating_drift)
    recorder.begin_session(session_info(setup, operator="tester", tracker="sim", controller="sim", settings={"sim": sim.to_dict()}))
    out = align(setup, make_source("sim", vc), link, recorder, approve=lambda p, mm: "tester", controller="sim")
    return out, vc, join, setup


def _true_characteristics(vc, join):
    U = vc.posture
    R_J, X_J = vc.mating.pose(vc.mating.measurements - 1)
    return characteristic_deviation(euler313_to_matrix(U[3:]), U[:3], R_J, X_J, join.P, join.Mp, join.offset)


def test_the_wing_follows_the_mating_part_into_every_zone(limits_cell, tmp_path):
    rec = open_records(tmp_path / "w.db")
    out, vc, join, setup = _session(limits_cell, DatabaseRecorder(rec))
    assert (out.outcome, out.exit_code) == ("in_tolerance", 0)
    assert out.moves >= 1
    # where the wing should be: its nominal carried with the mating part's TRUE error
    R_J, X_J = vc.mating.pose(0)
    Rn = euler313_to_matrix(join.spec.mating_posture[3:])
    R_want, X_want = mapped_nominal(R_J, X_J, Rn, join.spec.mating_posture[:3], np.eye(3), np.zeros(3))
    U = vc.posture
    at = NOMINAL.xyz @ euler313_to_matrix(U[3:]).T + U[:3]
    want = NOMINAL.xyz @ R_want.T + X_want
    off = dict(zip(NOMINAL.names, np.linalg.norm(at - want, axis=1)))
    # the characteristics' points (the root) within 50 um of where the part puts them; the tip,
    # 4 m out, carries the mating fit's rotation uncertainty times that lever (docs/join.md)
    assert max(off[c.wing_point] for c in join.spec.characteristics) < 0.05e-3, off
    assert max(off.values()) < 0.3e-3, off
    assert np.linalg.norm(at - NOMINAL.xyz, axis=1).min() > 2e-3  # and millimetres away from the nominal target
    # the true characteristics are in their zones
    d = _true_characteristics(vc, join)
    assert (np.abs(d) <= join.zone).all(), d
    # the last measurement's estimate agrees with the truth to a few sigma
    z = out.last.joined.zones
    assert (np.abs(z.deviation - d) <= 5 * z.sigma + 1e-6).all()
    assert z.in_tolerance and (z.confidence >= 0.95).all()
    # the records: one mating fit per measurement, its characteristics, the target it gave
    with rec.session() as s:
        mfs = s.scalars(select(m.MatingFit).order_by(m.MatingFit.id)).all()
        assert len(mfs) == len(out.iterations)
        assert [c.name for c in mfs[-1].characteristics] == ["KC1", "KC2", "KC3"]
        assert mfs[-1].characteristics[0].deviation == pytest.approx(z.deviation[0].tolist())
        plan = s.scalars(select(m.Plan)).first()
        assert plan.target == pytest.approx(mfs[0].target)  # the correction went to the join's target
        assert mfs[0].moved is None and mfs[-1].moved is not None
    from wingalign.session.query import show_session

    shown = show_session(rec, 1, full=False)
    assert shown["final_posture"] == pytest.approx(out.last.fit.U.tolist())
    assert [c["name"] for c in shown["key_characteristics"]] == ["KC1", "KC2", "KC3"]
    # a resumed session rebuilds the same join from its records
    with rec.session() as s:
        again = setup_from_session(s.get(m.Session, 1))
    np.testing.assert_array_equal(again.join.P, join.P)
    assert again.join.method == "tolerance" and again.join.names == join.names
    rec.close()


def test_a_drifting_mating_part_is_seen_and_followed(limits_cell):
    """0.15 mm per measurement along x: more than the KC zones leave once the wing has moved
    to where the part was; each iteration re-measures the part, the records show it moving,
    and the wing ends in the zones of where the part is at the last measurement."""
    drift = np.array([0.15e-3, 0.0, 0.0, 0.0, 0.0, 0.0])
    rec = MemoryRecorder()
    out, vc, join, _ = _session(limits_cell, rec, drift=drift, max_iterations=5)
    joined = [it["joined"] for it in rec.iterations if "joined" in it]
    assert len(joined) >= 2
    moved = [j.moved["vector"][0] for j in joined[1:]]
    assert np.allclose(moved, 0.15e-3, atol=0.05e-3)  # the session saw it move (noise: tens of um)
    # the targets follow it
    root = NOMINAL.xyz[NOMINAL.names.index("ERS7")]  # a characteristic's wing point, where the targets put it
    xs = [(euler313_to_matrix(j.posture[3:]) @ root + j.posture[:3])[0] for j in joined]
    assert xs[-1] - xs[0] == pytest.approx(0.15e-3 * (len(joined) - 1), abs=0.06e-3)
    if out.outcome == "in_tolerance":
        d = _true_characteristics(vc, join)
        assert (np.abs(d) <= join.zone).all()
    else:
        assert out.outcome == "not_reached"


def test_least_squares_gives_the_same_target_when_the_offsets_agree(limits_cell):
    """The example's offsets agree with the nominal placement: both fits put the wing at the
    mating part's carried nominal (objective ~ 0) from the same reading."""
    from wingalign.session.join import judge_join, _subset
    from wingalign.virtual.cell import VirtualCell

    wing = NOMINAL
    a = load_join(JOIN, wing, method="tolerance")
    b = load_join(JOIN, wing, method="least-squares")
    vc = VirtualCell(limits_cell, seed=2, start_posture=START)
    attach_mating(vc, a, ERROR)
    ps = vc.measure(wing)
    mp = vc.mating.measure(vc.tracker)
    setups = [Setup(cell=limits_cell, nominal=wing, target=np.zeros(6), tolerance=Tolerance(1e-4), join=j) for j in (a, b)]
    ra = judge_join(setups[0], ps, mp)[2]
    rb = judge_join(setups[1], ps, mp)[2]
    np.testing.assert_allclose(ra.posture, rb.posture, atol=1e-9)
    assert ra.target.objective < 1e-6 and rb.target.method == "least-squares"
    assert _subset(ps, ["ERS1"]).names == ("ERS1",)


def _write(tmp_path, text, points=None):
    (tmp_path / "m.csv").write_text(points or (REPO / "examples" / "mating-nominal.csv").read_text())
    p = tmp_path / "j.toml"
    p.write_text(text)
    return p


BASE = '''[mating]
name = "box"
points = "m.csv"
[[characteristic]]
name = "KC1"
wing_point = "ERS7"
mating_point = "J1"
tolerance = ["0.2 mm", "0.2 mm", "0.05 mm"]
[[characteristic]]
name = "KC2"
wing_point = "ERS8"
mating_point = "J2"
tolerance = ["0.2 mm", "0.2 mm", "0.05 mm"]
[[characteristic]]
name = "KC3"
wing_point = "ERS5"
mating_point = "J3"
offset = ["0 mm", "950 mm", "0 mm"]
tolerance = ["0.2 mm", "0.2 mm", "0.05 mm"]
'''


@pytest.mark.parametrize("change, message", [
    (('tolerance = ["0.2 mm", "0.2 mm", "0.05 mm"]\n[[characteristic]]\nname = "KC2"',
      'tolerance = ["0.2 mm", "-0.2 mm", "0.05 mm"]\n[[characteristic]]\nname = "KC2"'),
     "characteristic[0] (KC1).tolerance = ['0.2 mm', '-0.2 mm', '0.05 mm']: every half-width must be positive"),
    (('offset = ["0 mm", "950 mm", "0 mm"]', 'offset = ["0 mm", "950 kg", "0 mm"]'), "characteristic[2] (KC3).offset[1] = '950 kg': '950 kg' is not a length"),
    (('wing_point = "ERS8"', 'wing_point = "ERS9"'), "characteristic[1] (KC2).wing_point = 'ERS9': not a point of the wing's nominal file"),
    (('mating_point = "J3"', 'mating_point = "J9"'), "characteristic[2] (KC3).mating_point = 'J9': not a point of the mating part's file"),
    (('name = "KC2"', 'name = "kc1"'), "characteristic[1].name = 'kc1': the same name as characteristic[0] (KC1) ignoring case"),
    (('name = "box"', 'name = "box"\ncolour = "red"'), "mating.colour: unknown key (value 'red')"),
    (('points = "m.csv"', 'points = "nowhere.csv"'), "mating.points = "),
    (('[[characteristic]]\nname = "KC3"', '[[xcharacteristic]]\nname = "KC3"'), "xcharacteristic: unknown key"),
])
def test_every_key_of_the_join_file_is_checked(tmp_path, change, message):
    old, new = change
    assert old in BASE
    p = _write(tmp_path, BASE.replace(old, new, 1))
    with pytest.raises(JoinError) as e:
        load_join(p, NOMINAL)
    assert str(e.value).startswith(f"{p}: ") and message in str(e.value), str(e.value)


def test_too_few_characteristics_and_clashing_names(tmp_path):
    two = BASE.split('[[characteristic]]\nname = "KC3"')[0]
    with pytest.raises(JoinError, match="fix only 5 of the wing's 6 degrees of freedom"):
        load_join(_write(tmp_path, two), NOMINAL)
    pts = "name,x,y,z\nERS1,0,0,0\nJ1,1,0,0\nJ2,0,1,0\nJ3,0,0,1\n"
    with pytest.raises(JoinError, match="points named as the wing's .*ERS1"):
        load_join(_write(tmp_path, BASE, pts), NOMINAL)
    spec = read_join_file(JOIN)
    assert spec.characteristics[2].offset[1] == pytest.approx(0.95) and spec.mating_posture[1] == pytest.approx(-2.2)


def _cli(*args, timeout=600):
    return subprocess.run([*EXE, *map(str, args)], capture_output=True, text=True, timeout=timeout)


def test_align_join_json_as_a_user_runs_it(tmp_path):
    db = tmp_path / "w.db"
    r = _cli("align", CELL, "--nominal", NOMINAL_FILE, "--join", JOIN, "--db", db, "--json",
             "--sim-mating-error", "2 mm,1 mm,-1.5 mm,0.5 mrad,0.3 mrad,-0.8 mrad",
             "--sim-start-posture", "3,-2,2.5,0.2 deg,-0.15 deg,0.1 deg", "--duration", "3", "--sim-seed", "5")
    assert r.returncode == 0, r.stderr
    d = json.loads(r.stdout)
    assert d["outcome"] == "in_tolerance"
    assert len(d["final_posture"]) == 6 and d["final_posture"][0] > 2e-3  # follows the part, not the nominal 0
    kc = d["key_characteristics"]
    assert [c["name"] for c in kc] == ["KC1", "KC2", "KC3"]
    for c in kc:
        assert set(c) >= {"name", "deviation", "zone", "in_zone", "confidence"}
        assert c["in_zone"] and c["confidence"] >= 0.95
        assert all(abs(v) <= z for v, z in zip(c["deviation"], c["zone"]))
    shown = _cli("sessions", "show", "1", "--db", db)
    assert shown.returncode == 0 and "key characteristics" in shown.stdout and "KC3" in shown.stdout


@pytest.mark.parametrize("extra, message", [
    (["--join", JOIN, "--target-posture", "0,0,0,0,0,0"], "--join and --target-posture: give one"),
    (["--sim-mating-error", "2 mm,1 mm"], "need --join"),
    (["--join", JOIN, "--sim-mating-error", "2 mm,1 mm"], "--sim-mating-error '2 mm,1 mm': expected six values"),
    (["--join", JOIN, "--join-fit", "minimax"], "--join-fit 'minimax': one of tolerance, least-squares"),
])
def test_bad_join_options_exit_2_and_write_nothing(tmp_path, extra, message):
    db = tmp_path / "w.db"
    r = _cli("align", CELL, "--nominal", NOMINAL_FILE, "--db", db, *extra)
    assert r.returncode == 2, (r.stdout, r.stderr)
    assert message in " ".join(r.stderr.split()), r.stderr
    assert "Traceback" not in r.stderr and not db.exists()


def test_the_station_shows_each_characteristic_in_its_zone_escaped(limits_cell, tmp_path):
    """The station's session page: a small table of the last measurement's characteristics;
    names from the join file are escaped."""
    import html

    from station_kit import CELLS, client, log_in, make_records
    from wingalign.station.app import create_app
    from wingalign.station.settings import StationSettings

    (tmp_path / "mating-nominal.csv").write_text((REPO / "examples" / "mating-nominal.csv").read_text())
    text = JOIN.read_text().replace('name = "KC1"', 'name = "<i>KC1</i>"').replace('name = "center-box"', 'name = "box<script>x</script>"')
    jf = tmp_path / "join.toml"
    jf.write_text(text)
    records = make_records(tmp_path)
    join = load_join(jf, NOMINAL)
    setup = Setup(cell=limits_cell, nominal=NOMINAL, target=np.zeros(6), tolerance=Tolerance(1e-4), plan=PlanOptions(duration=3.0),
                  max_iterations=0, join=join)
    sim = SimSettings(seed=1, start_posture=START, mating_error=tuple(ERROR))
    link, vc = make_link("sim", limits_cell, sim)
    attach_mating(vc, join, sim.mating_error)
    recorder = DatabaseRecorder(records)
    recorder.begin_session(session_info(setup, operator="tester", tracker="sim", controller="sim", settings={"sim": sim.to_dict()}))
    out = align(setup, make_source("sim", vc), link, recorder, approve=lambda p, mm: "tester", controller="sim")
    assert out.outcome == "not_reached"  # no move allowed: measured once, the wing millimetres off
    app = create_app(records, StationSettings(cells=CELLS, speed=50.0, deadman=30.0, start_grace=30.0))
    try:
        c = client(app)
        log_in(c, "viewer")
        page = c.get(f"/sessions/{recorder.session_id}").text
    finally:
        app.state.station.moves.shutdown()
        records.close()
    section = page.split('id="key-characteristics"')[1].split("</section>")[0]
    assert "&lt;i&gt;KC1&lt;/i&gt;" in section and "<i>KC1" not in section
    assert "box&lt;script&gt;" in section and "<script>x" not in page
    assert section.count('class="bad"') >= 1 and "KC3" in section  # millimetres off: outside the zones


def test_zones_no_posture_can_meet_stop_the_session_before_any_move(limits_cell, tmp_path):
    """KC3's offset 2 mm longer than the nominal placement gives: the fit to tolerance
    leaves more than a whole zone whatever the posture; the session stops, nothing moves."""
    (tmp_path / "mating-nominal.csv").write_text((REPO / "examples" / "mating-nominal.csv").read_text())
    jf = tmp_path / "join.toml"
    jf.write_text(JOIN.read_text().replace('offset = ["0 mm", "950 mm", "0 mm"]', 'offset = ["0 mm", "952 mm", "0 mm"]'))
    join = load_join(jf, NOMINAL)
    setup = Setup(cell=limits_cell, nominal=NOMINAL, target=np.zeros(6), tolerance=Tolerance(1e-4), plan=PlanOptions(duration=3.0),
                  join=join)
    sim = SimSettings(seed=1, start_posture=START, mating_error=tuple(ERROR))
    link, vc = make_link("sim", limits_cell, sim)
    attach_mating(vc, join, sim.mating_error)
    rec = MemoryRecorder()
    rec.begin_session({})
    out = align(setup, make_source("sim", vc), link, rec, approve=lambda p, mm: "tester", controller="sim")
    assert (out.outcome, out.exit_code, out.moves) == ("stopped", 1, 0)
    assert "no posture of the wing brings every key characteristic into its zone" in out.reason
    assert [p["kind"] for p in rec.problems] == ["zones_unreachable"]
    assert out.last.joined.target.objective > 1
    assert vc.moves == 0


def test_a_tracker_folder_file_holding_both_parts(limits_cell, tmp_path):
    """--tracker DIR with a join: one new file with the wing's and the mating part's points;
    a file with the wing's points only is refused (the mating part's named) and the wait goes on."""
    import threading
    import time

    from wingalign.metrology.pointfile import PointSet, write_points
    from wingalign.session.join import measure_join
    from wingalign.session.tracker import FolderSource
    from wingalign.virtual.cell import VirtualCell

    join = load_join(JOIN, NOMINAL)
    setup = Setup(cell=limits_cell, nominal=NOMINAL, target=np.zeros(6), tolerance=Tolerance(1e-4), join=join)
    vc = VirtualCell(limits_cell, seed=4, start_posture=START)
    attach_mating(vc, join, ERROR)
    a, b = vc.measure(NOMINAL), vc.mating.measure(vc.tracker)
    both = PointSet(names=a.names + b.names, xyz=np.concatenate([a.xyz, b.xyz]), sigma=np.concatenate([a.sigma, b.sigma]),
                    lines=(), source="t", unit="m")
    folder = tmp_path / "tracker"
    folder.mkdir()

    def drop():
        time.sleep(0.5)
        write_points(folder / "wing-only.csv", a, "mm")
        time.sleep(1.0)
        write_points(folder / "both.csv", both, "mm")

    refused = []
    th = threading.Thread(target=drop)
    th.start()
    meas = measure_join(setup, FolderSource(folder, timeout=30, poll=0.05, settle=0.2), on_refused=lambda k, msg, p: refused.append((k, msg)))
    th.join()
    assert [k for k, _ in refused] == ["other_points"] and "J1" in refused[0][1]
    assert meas.reading.source.endswith("both.csv")
    assert meas.joined.fit.names == join.mating.names and meas.fit.names == NOMINAL.names
    # the mating part's fit finds its true error (2 mm, 1 mrad) to tens of micrometres
    R_J, X_J = vc.mating.pose(0)
    assert np.linalg.norm(meas.joined.fit.X - X_J) < 0.1e-3


def test_resume_rebuilds_the_join_and_the_virtual_mating_part(tmp_path):
    """A join session resumed from its records (the CLI): the join and the virtual mating
    part (its recorded error) come back; the resumed measurement sees the part where the
    first one did."""
    db = tmp_path / "w.db"
    common = ["--sim-start-posture", "3,-2,2.5,0.2 deg,-0.15 deg,0.1 deg", "--duration", "3"]
    r = _cli("align", CELL, "--nominal", NOMINAL_FILE, "--join", JOIN, "--db", db, "--max-iterations", "0",
             "--sim-mating-error", "2 mm,1 mm,-1.5 mm,0.5 mrad,0.3 mrad,-0.8 mrad", *common)
    assert r.returncode == 1, r.stderr  # not reached: no move allowed
    r2 = _cli("align", "--db", db, "--resume", "1")
    assert r2.returncode == 1, r2.stderr
    rec = open_records(db)
    try:
        with rec.session() as s:
            mfs = s.scalars(select(m.MatingFit).order_by(m.MatingFit.id)).all()
            assert len(mfs) == 2
            assert np.linalg.norm(np.subtract(mfs[1].posture[:3], mfs[0].posture[:3])) < 0.1e-3
            assert np.subtract(mfs[0].posture[:3], [0.0, -2.2, 1.15]) == pytest.approx([2e-3, 1e-3, -1.5e-3], abs=0.1e-3)
            assert [c.name for c in mfs[1].characteristics] == ["KC1", "KC2", "KC3"]
    finally:
        rec.close()
