"""The command line loads nothing heavy before it needs it (issue 15).

``wingalign --help``, ``COMMAND --help`` and the refusal of bad command-line options must
not import numpy, scipy, matplotlib, numba (nor pint, plotly): each is checked
in a fresh interpreter, which then reports the modules it holds.
"""
from __future__ import annotations

import json
import subprocess
import sys

import pytest

HEAVY = ("numpy", "scipy", "matplotlib", "numba", "pint", "plotly")  # (typer itself loads pydantic)

PROBE = """
import json, sys
from wingalign.cli import app
try:
    app(sys.argv[1:], standalone_mode=True)
except SystemExit as exc:
    code = exc.code
else:
    code = 0
print(json.dumps({"code": code, "heavy": [m for m in %r if m in sys.modules]}), file=sys.stderr)
""" % (HEAVY,)


def probe(*args):
    """(exit code, heavy modules loaded, stderr) of the CLI run with ``args`` in a fresh process."""
    p = subprocess.run([sys.executable, "-c", PROBE, *args], capture_output=True, text=True, timeout=120)
    report = json.loads(p.stderr.strip().splitlines()[-1])
    return report["code"], report["heavy"], p.stderr


@pytest.mark.parametrize("args", [["--help"], ["simulate", "--help"], ["servo", "--help"], ["check", "--help"], ["report", "--help"],
                                  ["measure", "--help"], ["plan", "--help"]])
def test_help_imports_nothing_heavy(args):
    code, heavy, _ = probe(*args)
    assert code == 0
    assert heavy == []


@pytest.mark.parametrize("args, message", [
    (["simulate", "--rate", "-1", "--out", "unused"], "--rate"),
    (["simulate", "--duration", "inf", "--out", "unused"], "--duration"),
    (["simulate", "--path", "spiral", "--out", "unused"], "--path"),
    (["simulate", "--distribution", "even", "--out", "unused"], "--distribution"),
    (["report", "--frames", "1", "--out", "unused"], "--frames"),
    (["check", "--distribution", "even"], "--distribution"),
    (["servo", "--tail", "-2", "--out", "unused"], "--tail"),
    (["servo", "--gain-spread", "1.5", "--out", "unused"], "--gain-spread"),
])
def test_bad_options_are_refused_before_the_math_loads(args, message, tmp_path):
    code, heavy, err = probe(*args)
    assert code == 2
    assert message in err
    assert heavy == []
    assert not (tmp_path / "unused").exists()
