"""The virtual controller seen by an OPC UA implementation that is not asyncua: node-opcua
(npm package node-opcua-client, installed in tests/js by `make js`), run as a separate
Node.js process against a real `wingalign controller` on loopback.

It browses the OPC 40502 types (CncInterfaceType, CncAxisListType, CncAxisType), reads
every axis's ActPos EngineeringUnits (UNECE) and EURange, subscribes to one ActPos while
`wingalign execute` moves the cell, and calls Stop as an HMI would: the move stops
(stop_command) and the execution records it. The reference values are the cell file's
strokes (read here with our loader) and UNECE's code for the metre, computed by hand.
"""
from __future__ import annotations

import json
import shutil
import subprocess
import time

import numpy as np
import pytest
from controller_proc import LIMITS, env, execute_cmd
from needs import missing
from paths import REPO

from wingalign.execute.opcua_link import OpcUaLink

JS = REPO / "tests" / "js"


@pytest.fixture
def node_client():
    node = shutil.which("node")
    if node is None:
        missing("Node.js (Debian's nodejs package)")
    if not (JS / "node_modules" / "node-opcua-client").is_dir():
        missing("node-opcua-client in tests/js/node_modules (make js: npm ci in tests/js)")
    return [node, str(JS / "cnc_client.mjs")]


def _wait_running(endpoint, timeout):
    deadline = time.monotonic() + timeout
    link = OpcUaLink(endpoint, connect_timeout=min(60.0, timeout))
    try:
        while link.status().state != "running":
            if time.monotonic() > deadline:
                raise TimeoutError("the controller did not start the move")
            time.sleep(0.05)
    finally:
        link.close()


def test_node_opcua_sees_the_cnc_types_units_ranges_and_stops_a_move(controller, node_client, tmp_path, limits_cell):
    ctl = controller("--speed", 1, "--watchdog", 2.0)
    out = tmp_path / "run"
    mover = subprocess.Popen(execute_cmd(ctl.endpoint, out), stdout=subprocess.PIPE, stderr=subprocess.PIPE, text=True, env=env())
    try:
        _wait_running(ctl.endpoint, 120)
        # node-opcua makes its client certificate on first use: in tmp_path, not in the home folder
        r = subprocess.run([*node_client, ctl.endpoint, "P2.z"], capture_output=True, text=True, timeout=150, cwd=JS,
                           env={**env(), "HOME": str(tmp_path), "XDG_CONFIG_HOME": str(tmp_path / "config")})
        assert r.returncode == 0, r.stderr
        rc = mover.wait(timeout=120)
    finally:
        if mover.poll() is None:
            mover.kill()
    d = json.loads(next(line for line in r.stdout.splitlines() if line.startswith('{"namespaces"')))  # node-opcua logs there too
    cnc, ours = d["namespaces"]["cnc"], d["namespaces"]["ours"]
    assert d["interface"] == {"ns": cnc, "name": "CncInterfaceType"} and d["axis_list"] == {"ns": cnc, "name": "CncAxisListType"}
    assert d["vendor"].startswith("wingalign")
    names = [f"{p}.{a}" for p in limits_cell.names for a in "xyz"]
    assert sorted(d["axes"]) == sorted(names)
    millimetre = (ord("M") << 16) | (ord("M") << 8) | ord("T")  # UNECE "MMT" as OPC 10000-8 packs it
    newton_metre = (ord("N") << 8) | ord("U")
    for j, name in enumerate(names):
        ax = d["axes"][name]
        i, k = divmod(j, 3)
        assert ax["type"] == {"ns": cnc, "name": "CncAxisType"}
        assert ax["unit"] == {"namespace": "http://www.opcfoundation.org/UA/units/un/cefact", "id": millimetre, "symbol": "mm"}
        assert ax["torque_unit"] == newton_metre
        assert ax["range"] == pytest.approx([1000 * x for x in limits_cell.limits.stroke[i, k]], abs=1e-9)  # the stroke, in mm
        assert ax["status"] == 1  # CncAxisStatus Moving (read during the move)
    assert d["state_before_stop"] == "running"
    seen = np.array(d["subscribed"], dtype=float)
    assert len(np.unique(seen)) >= 3, seen  # ActPos changed as the axis moved
    j = names.index("P2.z")
    lo, hi = 1000 * limits_cell.limits.stroke[divmod(j, 3)]
    assert np.all((seen >= lo) & (seen <= hi)), seen  # in mm, within the stroke (in metres all would sit near 0)
    assert ours != cnc
    assert d["stop"] == {"status": "Good", "answer": [""]}  # Stop accepted
    assert d["state_after_stop"] == "stopped" and d["stop_reason"] == "stop_command" and d["settled"]
    rec = json.loads((out / "execution.json").read_text())
    assert rc == 1 and not rec["completed"] and rec["stop_reason"] == "stop_command"
