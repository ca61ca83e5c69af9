"""Limit checks against hand calculations (pure translations and a pure turn about z).

The test cells hold the wing at three points whose centroid is the centre of mass, so for
a translation (no rotation, no moment) the minimum-norm forces are equal shares:
f_i = m_B (X'' - g) / N. Along one axis the quintic gives the peaks
|v| = 15/8 d/T at T/2 and |a| = 10/sqrt(3) d/T^2 at T (1/2 -+ sqrt(3)/6). The rate
(7.5 Hz over 2 s) puts no sample at those times, so only the refinement between samples
finds the exact values.
"""
from __future__ import annotations

import json
import math

import numpy as np
import pytest
from cells import cell_dict, make_cell, positioner

from wingalign.check.limits import CheckStatus, check_cell, check_run
from wingalign.core.simulate import simulate_numpy

ATTACH = ((1000.0, 0.0, 0.0), (-500.0, 866.0254, 0.0), (-500.0, -866.0254, 0.0))  # centroid at the origin
T, RATE, D = 2.0, 7.5, 0.1  # s, Hz, m
S1, S2 = 0.5 - math.sqrt(3) / 6, 0.5 + math.sqrt(3) / 6
A_PK = 10 / math.sqrt(3) * D / T**2
V_PK = 15 / 8 * D / T
M = (110.0, 250.0, 35.0)
MB, G0, N = 500.0, 9.81, 3
K = 0.005 / (2 * math.pi)  # lead 5 mm, direct drive on x


def cell(*, move=(D * 1e3, 0, 0), turn=0.0, friction=(0.02, 0.02, 0.0), rotor=(5e-5, 5e-5, 1e-3), **per_positioner):
    P = [positioner(f"P{i + 1}", r, masses_kg=M, friction=friction, rotor_inertia_kg_mm2=rotor, **per_positioner) for i, r in enumerate(ATTACH)]
    start = (0.0, 0.0, 0.0, 0.0, 0.0, -turn)
    target = (*move, 0.0, 0.0, turn)
    return make_cell(cell_dict(P, start=start, target=target, duration=T, rate=RATE))


def entry(res, pos, axis, q):
    return res.margins[pos][axis][q]


def both(value, **make):
    """(result with the limit 1 % below the value, result with it 1 % above)."""
    out = []
    for f in (0.99, 1.01):
        out.append(check_cell(cell(**{k: v(f) for k, v in make.items()}))[0])
    return out


def assert_peak(res, pos, axis, q, value, time):
    e = entry(res, pos, axis, q)
    assert e["value"] == pytest.approx(value, rel=1e-9)
    if time is not None:
        assert any(abs(e["time"] - t) < 1e-6 for t in np.atleast_1d(time)), (e["time"], time)


def test_speed_peak_between_samples_breaks_and_meets():
    broken, ok = both(V_PK, max_speed=lambda f: [f"{V_PK * f!r} m/s"] * 3)
    for res in (broken, ok):
        assert_peak(res, "P1", "x", "speed", V_PK, T / 2)
    assert not broken.feasible and broken.status == CheckStatus.LIMIT_BROKEN
    v = [d for d in broken.violations if d["quantity"] == "speed"]
    assert {(d["positioner"], d["axis"]) for d in v} == {("P1", "x"), ("P2", "x"), ("P3", "x")}
    assert v[0]["worst"] == pytest.approx(V_PK, rel=1e-9) and v[0]["limit"] == pytest.approx(0.99 * V_PK)
    assert ok.feasible and ok.status == CheckStatus.WITHIN_LIMITS
    assert entry(ok, "P1", "x", "speed")["margin_pct"] == pytest.approx(100 * (1 - 1 / 1.01), rel=1e-7)
    # the samples alone miss the peak: refinement is what finds it
    raw = check_run(simulate_numpy(cell(max_speed=[f"{V_PK * 0.9999!r} m/s"] * 3)), refine=False)
    assert raw.feasible


def test_accel_peak():
    broken, ok = both(A_PK, max_accel=lambda f: [f"{A_PK * f!r} m/s^2"] * 3)
    for res in (broken, ok):
        assert_peak(res, "P2", "x", "accel", A_PK, (S1 * T, S2 * T))
    assert not broken.feasible and ok.feasible


def test_axial_force_and_torque_with_friction():
    mu = 0.02
    m_eff = sum(M) + MB / N  # the x slide carries all three stages and its share of the wing
    F_pk = m_eff * (A_PK + mu * G0)  # at t1: accelerating and friction both against the motion
    tau_pk = K * F_pk + 5e-11 / K * A_PK
    broken, ok = both(F_pk, max_force=lambda f: [f"{F_pk * f!r} N", "1e5 N", "1e5 N"])
    for res in (broken, ok):
        assert_peak(res, "P3", "x", "force", F_pk, S1 * T)
    assert [d["quantity"] for d in broken.violations] == ["force"] * 3 and ok.feasible
    broken, ok = both(tau_pk, max_torque=lambda f: [f"{tau_pk * f!r} N*m", "10 N*m", "10 N*m"])
    for res in (broken, ok):
        assert_peak(res, "P1", "x", "torque", tau_pk, S1 * T)
    assert not broken.feasible and ok.feasible
    # the z axis carries the rod and the wing share at rest, a constant
    Fz = (M[2] + MB / N) * G0
    res = check_cell(cell(max_force=["1e5 N", "1e5 N", f"{Fz * 1.001!r} N"]))[0]
    assert entry(res, "P1", "z", "force")["value"] == pytest.approx(Fz, rel=1e-12) and res.feasible


def test_rms_torque_hand_integral():
    # no friction: tau = c1 a(t), and int_0^1 sigma''(s)^2 ds = 120/7 exactly
    c1 = K * (sum(M) + MB / N) + 5e-11 / K
    rms = c1 * D / T**2 * math.sqrt(120 / 7)
    for f, feasible in ((0.99, False), (1.01, True)):
        c = cell(friction=(0, 0, 0), max_rms_torque=[f"{rms * f!r} N*m", "10 N*m", "10 N*m"]).with_move(rate=500.0)
        res = check_cell(c)[0]
        e = entry(res, "P1", "x", "rms_torque")
        assert e["value"] == pytest.approx(rms, rel=2e-5) and e["time"] is None  # trapezoid at 500 Hz
        assert res.feasible is feasible


def test_motor_speed():
    w = V_PK / K
    broken, ok = both(w, max_motor_speed=lambda f: [f"{w * f * 60 / (2 * math.pi)!r} rpm", "1e4 rpm", "1e4 rpm"])
    for res in (broken, ok):
        assert_peak(res, "P1", "x", "motor_speed", w, T / 2)
    assert not broken.feasible and ok.feasible


def test_stroke_extremum_inside_the_move():
    # the wing turns about z from -0.2 to 0.2 rad: P1's x = cos(psi) peaks at 1 m at T/2
    def turning(hi_mm, lo="-2 m"):
        return cell(move=(0, 0, 0), turn=0.2, stroke=[[lo, f"{hi_mm} mm"], ["-2 m", "2 m"], ["-1 m", "1 m"]])

    c = turning(999.99)
    res = check_cell(c)[0]
    e = entry(res, "P1", "x", "stroke")
    assert e["value"] == pytest.approx(1.0, abs=1e-12) and e["time"] == pytest.approx(T / 2, abs=1e-6)
    assert e["limit"] == pytest.approx(0.99999) and not res.feasible
    assert e["margin_pct"] == pytest.approx(-100 * 1e-5 / 2.99999, rel=1e-6)  # over the stroke length
    assert [(d["positioner"], d["quantity"]) for d in res.violations] == [("P1", "stroke")]
    sampled = check_run(simulate_numpy(c), refine=False)
    assert sampled.feasible  # every sample is below 0.99999 m: only the refinement sees it
    ok = check_cell(turning(1000.01))[0]
    assert ok.feasible and entry(ok, "P1", "x", "stroke")["value"] == pytest.approx(1.0, abs=1e-12)
    # the lower end: P2's x = -0.5 cos(psi) - 0.866 sin(psi) is least at the end, psi = 0.2
    x_end = -0.5 * math.cos(0.2) - 0.8660254 * math.sin(0.2)
    lo = check_cell(turning(1000.01, lo=f"{x_end + 1e-6!r} m"))[0]
    e = entry(lo, "P2", "x", "stroke")
    assert e["value"] == pytest.approx(x_end, abs=1e-12) and e["time"] == pytest.approx(T) and not lo.feasible


def cups(**kw):
    return {"contact": kw}


def test_cup_hold_from_above():
    # cups on the upper skin (normal into the wing = -z): each carries a pull m_B (g0 + a_z) / N
    pull = MB * (G0 + A_PK) / N
    sf = 2.0
    for f, feasible in ((0.99, False), (1.01, True)):
        c = cell(move=(0, 0, D * 1e3), **cups(normal=[0, 0, -1], vacuum_hold=f"{pull * sf * f!r} N", safety_factor=sf))
        res = check_cell(c)[0]
        e = entry(res, "P2", "contact", "hold")
        assert e["value"] == pytest.approx(-pull, rel=1e-9) and e["time"] == pytest.approx(S1 * T, abs=1e-6)
        assert e["limit"] == pytest.approx(-pull * f, rel=1e-12)
        assert res.feasible is feasible
        if not feasible:
            assert {(d["axis"], d["quantity"]) for d in res.violations} == {("contact", "hold")}


def test_min_press_from_below():
    press = MB * (G0 - A_PK) / N  # least compression while decelerating upwards
    for f, feasible in ((1.01, False), (0.99, True)):
        res = check_cell(cell(move=(0, 0, D * 1e3), **cups(vacuum_hold="0 N", min_press=f"{press * f!r} N")))[0]
        e = entry(res, "P1", "contact", "min_press")
        assert e["value"] == pytest.approx(press, rel=1e-9) and e["time"] == pytest.approx(S2 * T, abs=1e-6)
        assert res.feasible is feasible


def test_no_slip():
    ft = MB * A_PK / N
    mu, H, sf = 0.3, 200.0, 2.0
    cap = mu * (MB * G0 / N + H) / sf
    # choose the acceleration through the move length so that |f_t| = cap x f
    for f, feasible in ((1.01, False), (0.99, True)):
        d = D * cap * f / ft
        res = check_cell(cell(move=(d * 1e3, 0, 0), **cups(static_friction=mu, vacuum_hold=f"{H} N", safety_factor=sf)))[0]
        e = entry(res, "P3", "contact", "no_slip")
        assert e["value"] == pytest.approx(cap * f, rel=1e-9) and e["limit"] == pytest.approx(cap, rel=1e-12)
        assert any(abs(e["time"] - s * T) < 1e-6 for s in (S1, S2))
        assert res.feasible is feasible


def test_unchecked_and_json():
    c = cell(max_speed=["1 m/s", "1 m/s", "1 m/s"])
    res = check_cell(c)[0]
    keys = {(u["positioner"], u["axis"], u["quantity"]) for u in res.unchecked}
    assert ("P1", "x", "speed") not in keys and ("P1", "x", "torque") in keys and ("P3", "contact", "no_slip") in keys
    assert len(res.unchecked) == 3 * (6 * 3 + 3)  # every other limit of every positioner
    d = json.loads(res.to_json())
    assert d["feasible"] is True and d["violations"] == [] and set(d["margins"]["P1"]["x"]) == {"speed"}
    nothing = check_cell(cell())[0]
    assert nothing.feasible and nothing.margins == {} and "nothing was checked" in nothing.notes[0]


def test_safety_factor_default_and_validation():
    from wingalign.model.cell import CellError

    c = cell(**cups(static_friction=0.3))
    assert c.contact.safety_factor[0] == 2.0 and c.contact.vacuum_hold[0] == 0.0
    with pytest.raises(CellError, match=r"positioner\[0\] \(P1\)\.contact\.safety_factor = 0\.5: must be >= 1"):
        cell(**cups(safety_factor=0.5))
    with pytest.raises(CellError, match=r"contact\.min_press = '-5 N': must be >= 0"):
        cell(**cups(min_press="-5 N"))
