"""The station's words and pictures as pure functions: the one mapping of states to words,
the answer, the web messages, the deviation picture (arrows = the stated factor times the
recorded vectors, names escaped), the live panel's limits, the trend figure."""
from __future__ import annotations

import json

import numpy as np
import pytest

from wingalign.station import answer as aw
from wingalign.station.deviation import deviation_figures, exaggeration, target_points
from wingalign.station.forms import read_new_session, web_message


def test_states_in_words_from_one_mapping():
    assert aw.state_words("in_tolerance") == "In tolerance"
    assert aw.state_words("awaiting_approval") == "Waiting for approval"
    assert aw.state_words("stopped", "the move stopped: stop pressed by otto") == "Stopped by the operator (otto)"
    assert aw.state_words("stopped", "no live view watched the move for 5 s").startswith("Stopped: nobody was watching")
    assert aw.move_words({"ended_at": 1, "completed": False, "stop_reason": "stop pressed by viewer"}) == "Stopped by the operator (viewer)"
    assert aw.move_words({"ended_at": 1, "completed": True}) == "Completed"
    assert aw.move_words({"ended_at": None}) == "Running"
    for state in aw.STATE_WORDS:  # every state has words and no internal name shows through
        assert "_" not in aw.state_words(state)
    for step in (*aw.STEP_WORDS, "in_tolerance", "not_reached", "measure: tracker"):  # an iteration's step
        assert "_" not in aw.step_words(step) and aw.step_words(step)[0].isupper()
    assert aw.step_words("in_tolerance") == "In tolerance" and aw.step_words(None) == "-"
    assert aw.reason_words("following_error: P2.z") == "the following error of P2.z"
    assert aw.reason_words("client: internal_force") == "the station's supervision: the internal force"
    assert aw.state_words("stopped", "watchdog") == "Stopped: the controller's watchdog (no heartbeat)"
    assert aw.move_words({"ended_at": 1, "completed": False, "stop_reason": "vacuum_lost: P1"}) == "Stopped: the lost vacuum of P1"


def test_the_verdict_after_the_move_in_words():
    ex = {"ended_at": 1, "completed": True}
    fit = {"deviation_max": 4.1e-5, "in_tolerance": True, "confidence": 0.99}
    d = {"execution": ex, "fit": fit, "tolerance": {"position": 1e-4}, "outcome": "in_tolerance", "iterations": [{"fit": fit}]}
    assert aw.move_verdict(d) == {"kind": "ok", "text": "In tolerance after the move: largest deviation 0.041 mm, 0.059 mm inside "
                                                          "the 0.100 mm tolerance."}
    far = dict(fit, deviation_max=3.5e-4, in_tolerance=False)
    v = aw.move_verdict(dict(d, fit=far, outcome=None, iterations=[{"fit": far}]))
    assert v["kind"] == "bad" and v["text"].startswith("Not in tolerance after the move: largest deviation 0.350 mm, 0.250 mm beyond")
    stopped = aw.move_verdict(dict(d, outcome="stopped", fit=None, execution={"ended_at": 1, "completed": False,
                                                                              "stop_reason": "the move stopped: stop pressed by otto"}))
    assert stopped == {"kind": "bad", "text": "Stopped by the operator (otto)."}
    assert aw.move_verdict(dict(d, execution={"ended_at": None})) is None


def _detail(dev, conf, ok, state, tol=1e-4):
    return {"state": state, "fit": {"deviation_max": dev, "in_tolerance": ok, "confidence": conf},
            "tolerance": {"position": tol, "confidence": 0.95}, "plan": {"approved_by": "anna"}}


def test_the_answer_says_by_how_much_with_what_confidence_and_what_next():
    a = aw.answer(_detail(4.1e-5, 0.992, True, "in_tolerance"))
    assert a["headline"] == "In tolerance" and a["kind"] == "ok"
    assert a["by"] == "largest deviation 0.041 mm, 0.059 mm inside the 0.100 mm tolerance"
    assert a["confidence"] == "99.2 % confidence that every point is within (95 % required)"
    b = aw.answer(_detail(3.5e-4, 0.0, False, "approved"))
    assert b["headline"] == "Not in tolerance" and b["kind"] == "bad"
    assert b["by"] == "largest deviation 0.350 mm, 0.250 mm beyond the 0.100 mm tolerance"
    assert b["next"] == "Next: an operator starts the move (approved by anna)."
    c = aw.answer({**_detail(3.5e-4, 0.0, False, "stopped"), "execution": {"stop_reason": "stop pressed by otto"}})
    assert c["headline"] == "Stopped by the operator (otto)"


def test_web_messages_have_no_server_paths_and_no_command_line_advice():
    m = web_message("/tmp/wingalign-upload-abc123/m.csv: the nominal spread (rms ... both read in --unit mm): "
                    "a rigid move keeps the spread, so the units (or the files) do not match; convert one file or fix --unit")
    assert "/tmp" not in m and "--" not in m and m.startswith("m.csv:") and "choose the right unit" in m
    assert web_message("--unit 'kg': not a unit of length") == "the unit 'kg': not a unit of length"
    assert "--" not in web_message("3 names missing: fix the names or pass --allow-missing to fit the 5 common points")


def test_the_new_session_form_reads_each_field_in_words():
    form, errors = read_new_session({"cell": "c", "x": "1", "y": "2", "z": "abc", "phi": "0", "theta": "0", "psi": "0",
                                     "tolerance": "-1", "angle_tolerance": ""})
    assert form is None and errors == {"z": "'abc' is not a number", "tolerance": "must be more than 0 (got -1)"}
    form, errors = read_new_session({"cell": "c", "x": "1", "y": "2", "z": "3", "phi": "0", "theta": "90", "psi": "0",
                                     "tolerance": "0.1", "angle_tolerance": "0.05", "unit": "mm"})
    assert form is None and set(errors) == {"theta", "angle_tolerance"}  # a bare non-zero angle: refused, both readings shown
    assert "'90 deg' is" in errors["theta"] and "'90 rad' is" in errors["theta"], errors
    form, errors = read_new_session({"cell": "c", "x": "1", "y": "2", "z": "3", "phi": "0", "theta": "90 deg", "psi": "0",
                                     "tolerance": "0.1", "angle_tolerance": "0.05 deg", "unit": "mm"})
    assert errors == {} and form.target_mm_deg == (1, 2, 3, 0, 90, 0) and abs(form.angle_tolerance_deg - 0.05) < 1e-12


def test_exaggeration_is_a_round_factor_within_the_fraction():
    assert exaggeration(2.0, 1e-4) == 2000.0  # 0.15 * 2 / 1e-4 = 3000 -> 2000
    assert exaggeration(2.0, 5e-5) == 5000.0  # 6000 -> 5000
    assert exaggeration(2.0, 3e-1) == 1.0      # 1.0 exactly
    assert exaggeration(1.0, 0.0) == 1.0


def test_the_arrows_are_the_recorded_vectors_times_the_stated_factor_and_names_are_escaped():
    names = ["A", "<b>B</b>", "C&D"]
    nominal = np.array([[0.0, 0.0, 0.0], [1.0, 0.0, 0.0], [0.0, 2.0, 0.5]])
    target = [0.1, 0.2, 0.3, 0.0, 0.0, 0.0]
    before = {"A": [1e-4, 0, 0], "<b>B</b>": [0, -2e-4, 1e-4], "C&D": [5e-5, 5e-5, 0]}
    after = {n: [v / 10 for v in vec] for n, vec in before.items()}
    figs = deviation_figures(names, nominal, target, 1.5e-4, before, after)
    views = figs["deviation-views"]
    scale, scale_after = views["layout"]["meta"]["scales"]
    assert scale_after == 10 * scale  # each measurement its own round factor (after: ten times smaller)
    assert f"before the move × {scale:g}; after the move × {scale_after:g}" in views["layout"]["title"]["text"]
    P = target_points(nominal, target)
    assert np.allclose(P, nominal + [0.1, 0.2, 0.3])  # identity rotation: a shift
    arrows = [a for a in views["layout"]["annotations"] if a.get("showarrow")]
    assert len(arrows) == 2 * 2 * 3  # two views, before and after, three points
    top_before = arrows[:3]
    side_after = arrows[9:12]
    for a, n in zip(side_after, names):  # the after row: its own factor, the x-z components
        e = np.array(after[n])
        assert a["x"] - a["ax"] == pytest.approx(scale_after * e[0] * 1e3) and a["y"] - a["ay"] == pytest.approx(scale_after * e[2] * 1e3)
    for a, n in zip(top_before, names):
        e = np.array(before[n])
        assert a["ax"] == pytest.approx(P[names.index(n), 0] * 1e3)
        assert a["x"] - a["ax"] == pytest.approx(scale * e[0] * 1e3) and a["y"] - a["ay"] == pytest.approx(scale * e[1] * 1e3)
    assert arrows[1]["arrowcolor"] == "#c00000" and arrows[0]["arrowcolor"] != "#c00000"  # |B| 0.22 mm > 0.15 mm
    text = json.dumps(figs)
    assert "<b>B</b>" not in text and "&lt;b&gt;B&lt;/b&gt;" in text and "C&amp;D" in text
    bars = figs["deviation-bars"]["data"]
    assert bars[0]["y"] == pytest.approx([0.1, np.hypot(2e-4, 1e-4) * 1e3, np.hypot(5e-5, 5e-5) * 1e3])
    assert bars[0]["text"] == ["", "over", ""] and bars[-1]["y"] == [0.15, 0.15]
    assert figs["deviation-bars"]["layout"]["yaxis"].get("type") != "log"  # 0.007 .. 0.22 mm: within 50x
    far = deviation_figures(names, nominal, target, 1.5e-4, before, {n: [v / 1000 for v in vec] for n, vec in before.items()})
    assert far["deviation-bars"]["layout"]["yaxis"]["type"] == "log"
    assert "log scale" in far["deviation-bars"]["layout"]["yaxis"]["title"]["text"]


def test_the_live_panel_carries_the_cells_limits():
    from wingalign.model.cell import load_cell
    from wingalign.servo.supervisor import internal_force_limit
    from wingalign.station.livefig import backlog, panel
    from paths import REPO

    cell = load_cell(REPO / "cells" / "paper-2009-limits.toml")
    start = {f"{n}.{a}": 0.5 for n in cell.names for a in "xyz"}
    p = panel(cell, start)
    assert p["limits"]["internal_force_n"] == pytest.approx(internal_force_limit(cell))
    assert p["limits"]["following_error_um"] == pytest.approx(cell.servo.max_following_error * 1e6)
    lo, hi = np.asarray(cell.limits.stroke)[0, 0]
    assert p["limits"]["stroke_mm"]["P1.x"] == pytest.approx([(lo - 0.5) * 1e3, (hi - 0.5) * 1e3])
    shapes = p["layout_safety"]["shapes"]
    assert [s["y0"] for s in shapes] == pytest.approx([p["limits"]["following_error_um"], p["limits"]["internal_force_n"], 0.0])
    assert "µm" in p["layout_safety"]["yaxis"]["title"]["text"] and "(N)" in p["layout_safety"]["yaxis2"]["title"]["text"]
    assert "least cup margin (N)" == p["layout_safety"]["yaxis3"]["title"]["text"]
    assert "cup margin" in p["traces_safety"][2]["name"] and p["limits"]["cup_margin_n"] == 0.0
    assert all(p["layout_axes"][f"yaxis{k}"].get("matches") is None for k in ["", *map(str, range(2, 10))])  # own scales
    # the stroke limits as dashed lines, displacement from the start, on each axis's own y axis
    strokes = [(sh["yref"], sh["y0"]) for sh in p["layout_axes"]["shapes"]]
    assert ("y", pytest.approx((lo - 0.5) * 1e3)) in strokes and ("y", pytest.approx((hi - 0.5) * 1e3)) in strokes
    assert len(strokes) == 2 * len(p["axes"]) and p["layout_axes"]["showlegend"]
    # no planned move: the limits hundreds of mm away are off the scale and said at the edge, not squashing the plot
    r = p["ranges_mm"]["P1.x"]
    assert r[1] - r[0] < 5.0
    notes = [a["text"] for a in p["layout_axes"]["annotations"] if "off the scale" in a["text"]]
    assert len(notes) == 2 * len(p["axes"]) and any(f"{(hi - 0.5) * 1e3:+.0f} mm" in t for t in notes)
    # a planned 7 mm move: its own scale (not the stroke's), the limits still off it and said so
    end = dict(start, **{"P1.x": 0.507})
    q = panel(cell, start, end)
    r = q["ranges_mm"]["P1.x"]
    assert r[0] < 0.0 and 7.0 < r[1] < 10.0
    near = panel(cell, {**start, "P1.x": hi - 0.004}, {**start, "P1.x": hi - 0.001})  # 1 mm from the upper end: drawn in view
    r = near["ranges_mm"]["P1.x"]
    assert -1.0 < r[0] < 0.0 and r[1] > 4.0  # the planned +3 mm and the upper limit at +4 mm in view
    edge = [a["text"] for a in near["layout_axes"]["annotations"] if a["yref"] == "y domain" and "off the scale" in a["text"]]
    assert len(edge) == 1 and "lower stroke limit" in edge[0]  # only the far (lower) end is off the scale
    axes = p["axes"]
    samples = [{"t": t, "joint": {a: 0.5 + 0.001 * t for a in axes}, "following_error": {a: 2e-6 for a in axes},
                "internal_force": 10.0 * t, "cup_margin": 400.0 - 5 * t} for t in (0.0, 1.0, 2.0)]
    h = backlog(samples, axes)
    assert h["disp_mm"][0] == pytest.approx([0.0, 1.0, 2.0]) and h["ferr_um"] == pytest.approx([2.0] * 3)
    assert h["force_n"] == [0.0, 10.0, 20.0] and h["cup_n"] == [400.0, 395.0, 390.0]


def test_a_thinned_cup_margin_keeps_the_least():
    from wingalign.station.livefig import MAX_POINTS, backlog

    axes = ["P1.x"]
    n = 5 * MAX_POINTS
    cup = np.full(n, 300.0)
    cup[1234] = -12.0  # one sample breaks it: thinning must not hide it
    samples = [{"t": 0.01 * k, "joint": {"P1.x": 0.0}, "following_error": {"P1.x": 0.0}, "internal_force": 0.0,
                "cup_margin": float(cup[k])} for k in range(n)]
    h = backlog(samples, axes)
    assert len(h["cup_n"]) <= MAX_POINTS and min(h["cup_n"]) == -12.0


def test_the_plans_plots_on_their_own_scale_with_the_limits():
    from wingalign.core.simulate import simulate
    from wingalign.model.cell import load_cell
    from wingalign.report.figures import axis_figure
    from paths import REPO

    cell = load_cell(REPO / "cells" / "paper-2009-limits.toml")
    u = np.asarray(cell.move.start, float)
    run = simulate(cell.with_move(target=u + np.array([0.007, 0, 0, 0, 0, 0])))  # a 7 mm correction
    f = axis_figure(run, "displacement", scale="data")
    r = f["layout"]["yaxis"]["range"]
    moved = np.ptp(run.displacement[:, 0, 0]) * 1e3
    assert 6.0 < moved < 8.0 and r[1] - r[0] < 3 * moved  # readable: not the stroke's span
    limits = [d for d in f["data"] if d["name"] == "limit" and d.get("yaxis", "y") == "y"]
    assert len(limits) == 2  # both stroke limits still drawn (lines), and said at the edge since off the scale
    assert sum("off the scale" in a["text"] and a["yref"] == "y domain" for a in f["layout"]["annotations"]) == 2
    old = axis_figure(run, "displacement")
    assert "range" not in old["layout"]["yaxis"]  # the report's default is unchanged


def test_the_trend_figure_marks_the_rules_and_draws_the_limits():
    from wingalign.station.trendfig import trend_figures

    t = {"cell": "<i>c</i>", "limits": {"center": 1e-4, "ucl": 2e-4, "lcl": 0.0},
         "sessions": [{"id": i, "ended": "2026-12-01T00:00:00+00:00", "deviation_after": v, "moves": 1, "measurements": 2,
                       "virtual": False, "rules": r} for i, (v, r) in enumerate([(1e-4, []), (3e-4, [1])])]}
    f = trend_figures(t)
    chart = f["trend-chart"]
    assert [s["y0"] for s in chart["layout"]["shapes"]] == pytest.approx([0.1, 0.2, 0.0])
    assert chart["data"][0]["marker"]["symbol"] == ["circle", "x"]
    assert "one point beyond 3 sigma" in chart["data"][0]["hovertext"][1]
    assert "&lt;i&gt;c&lt;/i&gt;" in chart["layout"]["title"]["text"]
