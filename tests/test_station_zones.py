"""The station's deviation picture per zone (issue 25's station part): each key
characteristic's deviation inside its box zone, before and after each move, from the
records of a join session on the virtual cell; user-supplied names escaped.

Independent references: the recorded deviations and half-widths themselves (d_i / z_i
computed here), the records' own in-zone verdicts."""
from __future__ import annotations

import json

import numpy as np
import pytest
from station_kit import client, log_in, make_records, record_join_session

from wingalign.station.app import create_app
from wingalign.station.settings import StationSettings
from wingalign.station.zonefig import zone_figure


def _kc(name, d, z, ok=None):
    d, z = np.asarray(d, float) * 1e-3, np.asarray(z, float) * 1e-3
    return {"name": name, "deviation": d.tolist(), "zone": z.tolist(), "in_zone": bool(np.all(np.abs(d) <= z)) if ok is None else ok}


def test_the_zone_figure_normalises_by_the_half_width_and_marks_what_is_out():
    before = [_kc("KC1", [0.5, -0.1, 0.02], [0.2, 0.2, 0.1]), _kc("<b>KC2</b>", [0.0, 0.3, -0.01], [0.2, 0.5, 0.05])]
    after = [_kc("KC1", [0.05, -0.02, 0.01], [0.2, 0.2, 0.1]), _kc("<b>KC2</b>", [0.01, 0.1, -0.06], [0.2, 0.5, 0.05])]
    f = zone_figure([(0, before), (1, after)])
    meta = f["layout"]["meta"]
    assert meta["labels"] == ["before the first move", "after move 1"]
    assert meta["names"] == ["KC1", "&lt;b&gt;KC2&lt;/b&gt;"]
    for s, kcs in enumerate((before, after)):
        want = [[c["deviation"][a] / c["zone"][a] for a in range(3)] for c in kcs]
        assert np.array(meta["normalised"][s]) == pytest.approx(np.array(want))
    markers = [d for d in f["data"] if d["mode"] == "markers+text"]
    assert len(markers) == 2 * 3  # a trace per measurement per axis of {J}
    legend = [d["name"] for d in f["data"] if d.get("showlegend", True)]
    assert legend == ["before the first move", "after move 1", "out of the zone", "zone (± half-width)"]
    for tr in markers:
        out = [abs(x) > 1 for x in tr["x"]]
        assert tr["marker"]["symbol"] == ["x" if o else "circle" for o in out]  # never colour alone
        assert [c == "#c00000" for c in tr["marker"]["color"]] == out  # red only out of the zone
    # the zones: a box [-1, 1] per characteristic per axis; the range shows the worst point (2.5 half-widths), not clipped
    boxes = [s for s in f["layout"]["shapes"] if s["type"] == "rect"]
    assert len(boxes) == 3 * 2 and all((b["x0"], b["x1"]) == (-1, 1) for b in boxes)
    assert f["layout"]["xaxis"]["range"][1] >= 2.5 and f["layout"]["xaxis3"]["range"][1] >= 1.2
    # the last measurement's verdict beside the name; the raw name never enters the figure
    assert f["layout"]["yaxis"]["ticktext"] == ["KC1", "&lt;b&gt;KC2&lt;/b&gt; ✖ out of zone"]
    assert "<b>KC2</b>" not in json.dumps(f)
    assert zone_figure([]) == {} and zone_figure([(0, [])]) == {}
    # 30 half-widths out (a mating part 2 mm off, a 0.1 mm zone): at the edge, pointing out, its value written
    far = zone_figure([(0, [_kc("KC1", [-3.0, 0.0, 0.0], [0.1, 0.2, 0.1])]), (1, [_kc("KC1", [0.05, 0.0, 0.0], [0.1, 0.2, 0.1])])])
    tr = [d for d in far["data"] if d["mode"] == "markers+text"][0]
    r = far["layout"]["xaxis"]["range"]
    assert tr["marker"]["symbol"] == ["triangle-left"] and tr["text"] == ["30×"] and r[0] <= tr["x"][0] < -3.0
    assert r[1] - r[0] < 10  # the zone stays readable
    assert far["layout"]["meta"]["normalised"][0][0][0] == pytest.approx(-30.0)  # the true value kept


@pytest.fixture(scope="module")
def join_station(tmp_path_factory):
    tmp = tmp_path_factory.mktemp("zones")
    records = make_records(tmp)
    sid = record_join_session(records, tmp, rename={"KC1": "KC<b>1</b>"})
    app = create_app(records, StationSettings())
    yield app, records, sid
    records.close()


def test_the_session_page_shows_each_characteristic_in_its_zone_before_and_after(join_station):
    app, records, sid = join_station
    c = client(app)
    log_in(c, "viewer")
    d = c.get(f"/api/sessions/{sid}").json()
    zones = d["zones"]
    assert [z["iteration"] for z in zones][0] == 0 and len(zones) >= 2  # before the first move, after each move
    assert [k["name"] for k in zones[0]["characteristics"]] == ["KC<b>1</b>", "KC2", "KC3"]
    assert all(k["in_zone"] for k in zones[-1]["characteristics"]) and d["outcome"] == "in_tolerance"
    assert not all(k["in_zone"] for k in zones[0]["characteristics"])  # the mating part 2 mm off: out before the move
    assert zones[-1]["characteristics"] == d["key_characteristics"]
    page = c.get(f"/sessions/{sid}")
    assert page.status_code == 200
    html = page.text
    assert 'id="fig-zones"' in html and 'id="zones-note"' in html and "before the first move" in html
    blob = html.split('id="fig-data-zones">', 1)[1].split("</script>", 1)[0]
    fig = json.loads(blob)
    assert fig["layout"]["meta"]["names"][0] == "KC&lt;b&gt;1&lt;/b&gt;" and "<b>1</b>" not in blob
    n = len(zones)
    assert fig["layout"]["meta"]["labels"] == ["before the first move", *(f"after move {z['iteration']}" for z in zones[1:])]
    got = np.array(fig["layout"]["meta"]["normalised"][n - 1])
    want = np.array([[k["deviation"][a] / k["zone"][a] for a in range(3)] for k in zones[-1]["characteristics"]])
    assert got == pytest.approx(want) and np.abs(got).max() <= 1.0
    assert "KC<b>1</b>" not in html  # the table escapes it too
