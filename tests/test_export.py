"""`wingalign export`: the files reproduce the plan when re-interpolated (within 1 um).

The reference is the program's own set-points at every servo tick (1 kHz); the files are
read back by a parser of their format, not by the writer."""
from __future__ import annotations

import numpy as np
import pytest
from controller_proc import LIMITS, WINGALIGN, run

from wingalign.execute.export import export_program, read_gcode, read_pvt, reinterpolate_gcode, reinterpolate_pvt

program = pytest.fixture(lambda limits_program: limits_program, name="program", scope="session")


@pytest.mark.parametrize("fmt", ["csv", "parquet"])
@pytest.mark.parametrize("period", [None, 0.01])
def test_pvt_files_reinterpolate_to_the_plan(tmp_path, program, fmt, period):
    files = export_program(program, tmp_path, fmt, period=period)
    assert [f.name for f in files] == [f"{a}.{fmt}" for a in program.axes]
    for j, f in enumerate(files):
        pvt = read_pvt(f)
        x = reinterpolate_pvt(pvt, program.t)
        assert np.abs(x - program.position[:, j]).max() < 1e-6
        assert pvt["t_s"][-1] == pytest.approx(program.duration)


@pytest.mark.parametrize("period", [None, 0.01])
def test_gcode_reinterpolates_to_the_plan(tmp_path, program, period):
    files = export_program(program, tmp_path, "gcode", period=period)
    assert [f.name for f in files] == ["P1.nc", "P2.nc", "P3.nc"]
    text = files[0].read_text()
    assert "G21 G90 G94" in text and text.rstrip().endswith("M30")
    blocks = [ln for ln in text.splitlines() if ln.startswith(("G01", "G04"))]
    assert len(blocks) == (program.n_samples - 1) // (1 if period is None else 10)
    for i, f in enumerate(files):
        tb, xyz = read_gcode(f)
        assert tb[-1] == pytest.approx(program.duration, abs=1e-6)  # the feeds give the timing
        x = reinterpolate_gcode(tb, xyz, program.t)
        assert np.abs(x - program.position[:, 3 * i : 3 * i + 3]).max() < 1e-6


def test_export_command(tmp_path):
    out = tmp_path / "g"
    r = run([*WINGALIGN, "export", str(LIMITS), "--out", str(out), "--format", "gcode", "--period", "0.01"])
    assert r.returncode == 0, r.stderr
    assert sorted(p.name for p in out.iterdir()) == ["P1.nc", "P2.nc", "P3.nc", "check.json", "manifest.json"]  # manifest.json: every results folder names its inputs and files (issue 14)
    r = run([*WINGALIGN, "export", str(LIMITS), "--out", str(tmp_path / "bad"), "--format", "dxf"])
    assert r.returncode == 2 and "dxf" in r.stderr and not (tmp_path / "bad").exists()
    r = run([*WINGALIGN, "export", str(LIMITS), "--out", str(tmp_path / "p"), "--period", "0.0015"])
    assert r.returncode == 2 and "multiple" in r.stderr and not (tmp_path / "p").exists()
    r = run([*WINGALIGN, "export", str(LIMITS), "--out", str(tmp_path / "fast"), "--duration", "4"])
    assert r.returncode == 1 and "nothing was exported" in r.stderr and not (tmp_path / "fast").exists()
