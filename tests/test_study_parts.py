"""The study's parts that do not run a session: the study file, the per-run draws, the
batching, the statistics, the figures' escaping."""
from __future__ import annotations

import numpy as np
import pytest
from paths import PAPER_CELL
from scipy.stats import binom

from wingalign.model.cell import load_cell
from wingalign.study import draw as drawmod
from wingalign.study.figures import mathtext_escape
from wingalign.study.runner import batches
from wingalign.study.spec import StudyFileError, StudySpec, parse_spec, parse_sweep, with_value
from wingalign.study.summary import summarize, wilson


@pytest.fixture(scope="module")
def paper():
    return load_cell(PAPER_CELL)


def test_spec_units_and_defaults():
    s = parse_spec({"calibration": {"position": "0.5 mm", "angle": "0.2 mrad"}, "study": {"tolerance": "50 um", "max_iterations": 4},
                    "start": {"half_range": ["1 mm", "2 mm", "3 mm", "1 mrad", "2 mrad", "0.1 deg"]}})
    assert s.position == pytest.approx(5e-4) and s.angle == pytest.approx(2e-4) and s.tolerance == pytest.approx(5e-5)
    assert s.max_iterations == 4
    np.testing.assert_allclose(s.start_half_range, [1e-3, 2e-3, 3e-3, 1e-3, 2e-3, np.radians(0.1)])
    assert s.friction_spread == StudySpec().friction_spread


@pytest.mark.parametrize("data, message", [
    ({"calibration": {"position": "0.5 kg"}}, "calibration.position"),
    ({"calibration": {"sigma": 1}}, "unknown key"),
    ({"tracker2": {}}, "unknown table"),
    ({"study": {"max_iterations": 0}}, "whole number >= 1"),
    ({"friction": {"spread": -0.1}}, "must be >= 0"),
    ({"start": {"half_range": ["1 mm"]}}, "expected 6 values"),
    ({"tracker": {"dropout": 1.0}}, "below 1"),
])
def test_bad_study_files(data, message):
    with pytest.raises(StudyFileError, match=message):
        parse_spec(data, source="s.toml")


def test_sweep_parsing():
    assert parse_sweep("tracker.distance=3 m, 6 m,9000 mm") == ("tracker.distance", [3.0, 6.0, 9.0])
    assert parse_sweep("study.max_iterations=1,2")[1] == [1, 2]
    for bad in ("tracker.nothing=1", "calibration.position", "friction.spread=0.1,0.1"):
        with pytest.raises(StudyFileError):
            parse_sweep(bad)
    assert with_value(StudySpec(), "layout.spacing", 1.2).spacing == 1.2


def test_a_run_draws_the_same_alone_or_among_others(paper):
    spec = StudySpec()
    children = np.random.SeedSequence(7).spawn(40)
    a = drawmod.draw(paper, spec, 7, 31)
    b = np.random.default_rng(children[31])
    assert a.cell_seed == int(b.integers(0, 2**63 - 1))
    again = drawmod.draw(paper, spec, 7, 31)
    np.testing.assert_array_equal(a.friction, again.friction)
    np.testing.assert_array_equal(a.start, again.start)
    other = drawmod.draw(paper, spec, 7, 30)
    assert other.cell_seed != a.cell_seed and not np.array_equal(other.start, a.start)


def test_draw_distributions(paper):
    spec = StudySpec(friction_spread=0.3, gain_spread=0.1, start_half_range=(0.01, 0.0, 0.0, 0.0, 0.0, 0.002))
    d = [drawmod.draw(paper, spec, 1, i) for i in range(400)]
    lf = np.log(np.array([x.friction for x in d]))
    assert abs(lf.std() - 0.3) < 0.02 and abs(lf.mean()) < 0.02
    off = np.array([x.start for x in d]) - paper.move.target  # drawn about the target (start.about)
    assert np.abs(off[:, 0]).max() <= 0.01 and np.abs(off[:, 0]).max() > 0.009
    assert np.all(off[:, 1:5] == 0)
    # the physics cell carries the drawn friction and gains; the geometry is the nominal one
    x = d[0]
    np.testing.assert_allclose(x.physics.friction, paper.friction * x.friction)
    from wingalign.servo.axes import resolve_gains

    np.testing.assert_allclose(resolve_gains(x.physics).kv, resolve_gains(paper).kv * x.gains[1])
    np.testing.assert_array_equal(x.physics.attach, paper.attach)


def test_study_cell_parameters(paper):
    c = drawmod.study_cell(paper, StudySpec(spacing=2.0, duration=7.0))
    a = paper.attach
    np.testing.assert_allclose(c.attach[:, :2] - c.attach[:, :2].mean(0), 2 * (a[:, :2] - a[:, :2].mean(0)))
    np.testing.assert_allclose(c.attach[:, 2], a[:, 2])
    assert c.move.duration == 7.0
    st = np.array(drawmod.tracker_station(paper, StudySpec(distance=4.0)))
    from wingalign.core.kinematics import from_joint, joint_positions

    centre = from_joint(paper, joint_positions(paper, paper.move.target)).mean(0)
    assert np.linalg.norm(st - centre) == pytest.approx(4.0)


def test_batches_cover_every_run_once():
    b = batches(range(1000), workers=2)
    assert sum(b, []) == list(range(1000))
    assert max(len(x) for x in b) <= 25 and len(b) >= 8
    assert batches(range(5), workers=2) == [[0], [1], [2], [3], [4]]
    assert batches(range(5), workers=2, batch=2) == [[0, 1], [2, 3], [4]]


def test_wilson_interval():
    # closed forms: k = 0 gives [0, z^2 / (n + z^2)]
    z2 = 1.959963984540054**2
    lo, hi = wilson(0, 50)
    assert lo == pytest.approx(0, abs=1e-15) and hi == pytest.approx(z2 / (50 + z2))
    # coverage of the 95 % interval, exactly, by summing the binomial over k
    for n, p in ((40, 0.9), (200, 0.5), (1000, 0.97)):
        k = np.arange(n + 1)
        cover = sum(binom.pmf(i, n, p) for i in k if wilson(int(i), n)[0] <= p <= wilson(int(i), n)[1])
        assert 0.92 < cover < 0.98


def test_summary_probabilities():
    t = {"index": list(range(6)), "seed": [0] * 6, "cell_seed": list(range(6)), "in_tolerance": [True, True, True, False, True, False],
         "iterations": [0, 1, 2, 3, 1, 1], "final_deviation_m": [1e-5, 2e-5, 3e-5, 5e-4, 1e-5, 2e-4], "stopped": [False] * 5 + [True],
         "stop_reason": [""] * 5 + ["the move stopped"], "error": [""] * 6, "peak_torque_P1.x_Nm": [1, 2, 3, 4, 5, 6]}
    s = summarize(t, max_iterations=3)
    p = {q["iterations"]: q["runs_in_tolerance"] for q in s["tolerance_probability"]}
    assert p == {1: 3, 2: 4, 3: 4}
    assert [w["index"] for w in s["worst_runs"][:2]] == [3, 5]
    assert s["stop_reasons"] == {"the move stopped": 1}
    assert s["quantiles"]["peak_torque_P1.x_Nm"]["q100"] == 6


def test_mathtext_escape():
    import matplotlib

    matplotlib.use("Agg", force=True)
    import matplotlib.pyplot as plt

    fig, ax = plt.subplots()
    ax.set_title(mathtext_escape("cell $x_1$ \\alpha"))
    fig.canvas.draw()
    assert ax.title.get_text() == r"cell \$x_1\$ \\alpha"
    plt.close(fig)


def test_the_part_temperature_spread_of_a_study(paper):
    spec = parse_spec({"part": {"temperature": "25 degC", "temperature_spread": "2 K"}})
    assert spec.part_temperature == pytest.approx(298.15) and spec.part_temperature_spread == 2.0
    with pytest.raises(StudyFileError, match="temperature difference in kelvin"):
        parse_spec({"part": {"temperature_spread": "2 degC"}})  # an absolute temperature to pint: 275 K
    d = [drawmod.draw(paper, spec, 3, i) for i in range(400)]
    T = np.array([x.part_temperature for x in d])
    assert abs(T.mean() - 298.15) < 0.3 and abs(T.std() - 2.0) < 0.2
    # drawn last: the other draws are a study's without a temperature
    plain = drawmod.draw(paper, StudySpec(), 3, 5)
    np.testing.assert_array_equal(plain.start, d[5].start)
    assert plain.part_temperature == 293.15
