"""Faults: parsing, and each scenario against the supervisor and the coupling.

Each scenario must (a) make the supervisor stop the cell (run -> stopping -> stopped), so
the test fails without a supervisor, and (b) load the wing with an internal force far
above the nominal run's, so it fails without the stiff coupling of wing and axes.
The runs are 4 s moves of the paper's cell with supervisor limits tightened in its
[servo] table (1 kN, 0.5 mm) so the slow faults trip inside the short run.
"""
from __future__ import annotations

import dataclasses

import numpy as np
import pytest
from cells import cell_dict, make_cell

from wingalign.model.errors import InputError
from wingalign.servo import kernel as K
from wingalign.servo.api import build_inputs, run_inputs, simulate_servo
from wingalign.servo.faults import FaultError, parse_fault, parse_faults

NAMES = ("P1", "P2", "P3")


# ---------------------------------------------------------------------------
# parsing
# ---------------------------------------------------------------------------


@pytest.mark.parametrize(
    "spec, kind, pos, axis, value, unit, at",
    [
        ("P2.z:stall@5s", "stall", 1, 2, None, None, 5.0),
        ("P1.x:lag=0.5mm", "lag", 0, 0, 5e-4, "length", 0.0),
        ("P1.x:lag=0.3s@2s", "lag", 0, 0, 0.3, "time", 2.0),
        ("P3.y:offset=0.2mm", "offset", 2, 1, 2e-4, "length", 0.0),
        ("P3.y:offset=-20um@1500ms", "offset", 2, 1, -2e-5, "length", 1.5),
        ("P1:release@8s", "release", 0, None, None, None, 8.0),
        ("estop@12s", "estop", None, None, 0.02, "time", 12.0),
        ("estop=30ms@12", "estop", None, None, 0.03, "time", 12.0),
        (" P2.Z : stall @ 5 s ", "stall", 1, 2, None, None, 5.0),
    ],
)
def test_parse_valid(spec, kind, pos, axis, value, unit, at):
    f = parse_fault(spec, NAMES, duration=20.0)
    assert (f.kind, f.positioner, f.axis, f.value_unit) == (kind, pos, axis, unit)
    assert f.at == pytest.approx(at)
    if value is None:
        assert f.value is None
    else:
        assert f.value == pytest.approx(value)


@pytest.mark.parametrize(
    "spec, words",
    [
        ("P9.z:stall@5s", "no positioner named 'P9'"),
        ("P2.w:stall@5s", "axis 'w' of P2 must be x, y or z"),
        ("P2.z:stall", "needs a start time"),
        ("P2.z:jam@5s", "unknown fault kind 'jam'"),
        ("P1.x:lag", "needs a value"),
        ("P1.x:lag=abc", "lag = 'abc' is not a length or time"),
        ("P1.x:lag=5kg", "lag = '5kg' is not a length or time"),
        ("P1.x:lag=-1mm", "must be positive"),
        ("P1.x:offset=0mm", "must be non-zero"),
        ("P1:stall@1s", "stall needs an axis"),
        ("P1.x:release@1s", "without an axis"),
        ("P1.x:estop@1s", "takes no target"),
        ("estop@-1s", "must be >= 0"),
        ("estop@100s", "after the end of the simulation (20 s)"),
        ("estop@5kg", "is not a time"),
        ("P2.z:stall=3mm@1s", "takes no value"),
        ("stall@1s", "needs a target axis"),
        ("", "empty fault spec"),
        ("P1.x:lag=@1s", "empty value"),
    ],
)
def test_parse_errors_name_the_spec_and_the_value(spec, words):
    with pytest.raises(FaultError) as ei:
        parse_fault(spec, NAMES, duration=20.0)
    msg = str(ei.value)
    assert words in msg
    assert repr(spec) in msg  # the message quotes the spec
    assert isinstance(ei.value, InputError)


def test_parse_duplicates_and_the_lag_of_a_still_axis():
    with pytest.raises(FaultError, match="a second stall fault on P2.z"):
        parse_faults(["P2.z:stall@1s", "P2.z:stall@2s"], NAMES)
    assert len(parse_faults(["P2.z:stall@1s", "P2.y:stall@2s", "estop@3s"], NAMES)) == 3
    cell = make_cell(duration=2.0, start=(50.0, 0.0, 0.0, 0.0, 0.0, 0.0))  # only x moves
    with pytest.raises(InputError, match="does not move in this plan"):
        build_inputs(cell, ["P1.y:lag=0.5mm"])
    build_inputs(cell, ["P1.y:lag=0.2s"])  # a delay is fine


# ---------------------------------------------------------------------------
# scenarios
# ---------------------------------------------------------------------------

LIMITS = {"max_internal_force": "1000 N", "max_following_error": "0.5 mm", "stop_time": "0.2 s"}


def _cell(contact=False):
    d = cell_dict(duration=4.0)
    d["servo"] = dict(LIMITS)
    if contact:
        for p in d["positioner"]:
            p["contact"] = {"normal": [0.0, 0.0, 1.0], "static_friction": 0.3, "vacuum_hold": "800 N", "safety_factor": 2.0}
    return make_cell(d)


@pytest.fixture(scope="module")
def setup():
    cell = _cell()
    base = build_inputs(cell)
    plan = (base.plan_run, base.plan_run_nofriction)
    nominal = run_inputs(base)
    return cell, plan, nominal


SCENARIOS = [
    ("P2.z:stall@1s", "following_error"),
    ("P1.x:lag=0.5mm", "internal_force"),
    ("P3.y:offset=0.2mm", "internal_force"),
    ("P1:release@1s", "vacuum_lost"),
    ("estop@1.5s", "estop"),
]


def test_nominal_run_is_quiet(setup):
    cell, plan, nominal = setup
    assert nominal.events["detected_at"] is None
    assert nominal.internal_force.max() < 1.0
    assert np.abs(nominal.following_error).max() < 2e-6


@pytest.mark.parametrize("spec, reason", SCENARIOS)
def test_fault_is_detected_and_the_cell_stops(setup, spec, reason):
    cell, plan, nominal = setup
    r = simulate_servo(cell, [spec], plan=plan)
    ev = r.events
    fault_at = r.inputs.faults[0].at
    # the supervisor acted, for the expected reason, in order fault -> detection -> standstill
    assert ev["reason"] == reason
    assert ev["fault_at"] == pytest.approx(fault_at)
    assert fault_at <= ev["detected_at"] <= ev["stopped_at"]
    names = [int(s) for s in r.state]
    first_stop, first_stopped = names.index(1), names.index(2)
    assert 0 < first_stop < first_stopped and r.state[-1] == 2 and (np.diff(r.state) >= 0).all()
    assert r.t[first_stop] == pytest.approx(ev["detected_at"]) and r.t[first_stopped] == pytest.approx(ev["stopped_at"])
    if reason == "estop":
        spread = r.inputs.faults[0].value
        assert ev["stopped_at"] - ev["detected_at"] <= spread + 1e-9
    else:
        assert ev["stopped_at"] - ev["detected_at"] >= cell.servo.stop_time - 1e-9  # a controlled stop takes its ramp
    # category-1 stop: after standstill the brakes hold, the drives are off
    k = first_stopped + 1
    assert np.all(r.torque[k:] == 0.0)
    assert np.ptp(r.joint_measured[k:], axis=0).max() == 0.0
    # the coupling: a fault loads the wing far beyond the nominal run
    assert r.internal_force.max() > 100 * nominal.internal_force.max()
    s = r.summary()
    assert s["detection_reason"] == reason and s["detected_at"] == ev["detected_at"]
    assert s["detection_delay_s"] == pytest.approx(ev["detected_at"] - fault_at)


@pytest.mark.parametrize("spec", ["P2.z:stall@1s", "P1.x:lag=0.5mm", "P3.y:offset=0.2mm"])
def test_supervisor_limits_the_damage(setup, spec):
    """Without the supervisor the fight goes on: the internal force ends far higher."""
    cell, plan, nominal = setup
    with_sup = simulate_servo(cell, [spec], plan=plan)
    without = simulate_servo(cell, [spec], plan=plan, supervisor=False)
    assert (without.state == 0).all() and without.events["detected_at"] is None
    assert without.internal_force[-1] > 1.5 * with_sup.internal_force[-1]
    assert without.internal_force.max() > with_sup.internal_force.max()


def test_lag_is_seen_by_internal_force_not_following_error(setup):
    """A 0.5 mm lag stays under the 0.5 mm following-error limit as the CNC sees it (the wing
    drags the lagging axis along), yet loads the wing: only the force limit catches it."""
    cell, plan, _ = setup
    r = simulate_servo(cell, ["P1.x:lag=0.5mm"], plan=plan, supervisor=False)
    assert np.abs(r.following_error).max() < cell.servo.max_following_error
    assert r.internal_force.max() > cell.servo.max_internal_force


def test_estop_brakes_every_axis_within_the_spread(setup):
    cell, plan, _ = setup
    r = simulate_servo(cell, ["estop=30ms@1.5s"], plan=plan, seed=4)
    dt = r.inputs.axis_faults[..., K.FAULT_BRAKE_DELAY]
    assert sorted(np.round(dt.ravel() * 1e3, 9)) == pytest.approx(np.linspace(0, 30, 9))
    assert r.events["stopped_at"] <= 1.5 + 0.03 + 1e-9
    # axes stop one after another: the spread itself strains the wing
    same = simulate_servo(cell, ["estop=0ms@1.5s"], plan=plan)
    assert r.internal_force.max() > 2 * same.internal_force.max()


def test_cup_limits_are_reported():
    """With cups in the cell: the nominal run keeps them; a stall without supervisor breaks
    one, and the report names the positioner, condition and time."""
    cell = _cup_cell = _cell(contact=True)
    base = build_inputs(cell)
    plan = (base.plan_run, base.plan_run_nofriction)
    assert run_inputs(base).cup["broken"] is False
    r = simulate_servo(cell, ["P2.z:stall@1s"], plan=plan, supervisor=False)
    assert r.cup["broken"] and r.summary()["cup_limit_broken"] is True
    fb = r.cup["first_break"]
    assert fb["positioner"] in NAMES and fb["condition"] in ("hold", "press", "slip") and fb["time_s"] > 1.0
    _ = _cup_cell


def test_supervisor_trips_before_a_cup_slips():
    """The paper's cell with cups (cells/paper-2009-limits.toml), no internal-force limit in
    the file: the limit is derived from the cups' no-slip capacity, and under lag and
    offset faults the supervisor stops the cell before any cup's slip margin (with its
    safety factor) is used up; without the supervisor the same faults break it."""
    from paths import REPO

    from wingalign.model.cell import load_cell
    from wingalign.servo.supervisor import cup_margins, internal_force_limit

    cell = load_cell(REPO / "cells" / "paper-2009-limits.toml")
    lim = internal_force_limit(cell)
    # independent: the least slip margin of the cups at the static min-norm forces of the start
    from wingalign.core.simulate import simulate

    F0 = simulate(cell.with_move(target=cell.move.start, duration=1.0), rate=10).contact_force_wing[0]
    assert lim == pytest.approx(np.nanmin(cup_margins(cell, F0)[2]), rel=1e-6) and 100 < lim < 5000
    base = build_inputs(cell)
    plan = (base.plan_run, base.plan_run_nofriction)
    for spec in ("P1.x:lag=0.5mm", "P3.y:offset=0.2mm"):
        free = simulate_servo(cell, [spec], plan=plan, supervisor=False)
        assert free.cup["broken"], spec
        r = simulate_servo(cell, [spec], plan=plan)
        assert r.events["reason"] in ("internal_force", "cup_margin") and not r.cup["broken"], spec
        assert r.events["detected_at"] < free.cup["first_break"]["time_s"], spec


def test_cup_margin_trip_names_the_positioner():
    """A cell whose internal-force limit is set high: the cup-margin trip alone catches the
    offset fault when the slip margin (with its safety factor) is used up, names the
    positioner, and the cup never slips."""
    from paths import REPO

    from wingalign.model.cell import load_cell

    cell = load_cell(REPO / "cells" / "paper-2009-limits.toml")
    cell = cell.replace(servo=dataclasses.replace(cell.servo, max_internal_force=1e6))
    r = simulate_servo(cell, ["P3.y:offset=0.2mm"])
    assert r.events["reason"] == "cup_margin" and r.events["reason_target"] in cell.names
    free = simulate_servo(cell, ["P3.y:offset=0.2mm"], supervisor=False)
    assert r.events["detected_at"] <= free.cup["first_break"]["time_s"] + cell.servo.period
    # the margins carry the safety factor (2): the trip comes before the cup would slip,
    # |f_t| <= mu (f_n + hold) without it, all along the stop
    c = cell.contact
    F = r.contact_force_wing
    fn = np.einsum("tni,ni->tn", F, c.normal)
    ft = np.linalg.norm(F - fn[..., None] * c.normal, axis=-1)
    assert (ft <= c.static_friction * (fn + c.vacuum_hold)).all()
    Ff = free.contact_force_wing
    fnf = np.einsum("tni,ni->tn", Ff, c.normal)
    assert (np.linalg.norm(Ff - fnf[..., None] * c.normal, axis=-1) > c.static_friction * (fnf + c.vacuum_hold)).any()  # without the trip it would
