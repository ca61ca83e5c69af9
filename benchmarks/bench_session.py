"""Benchmark of the alignment session (issue 11 targets: one iteration's computing, fit +
plan + check, well under 1 s for the paper's cell; the database adds little).

Run:  .venv/bin/python benchmarks/bench_session.py

Every figure is the minimum and the median of repeated calls in one process after a
warm-up (run the script several times and take the medians: the machine is shared), for the paper's cell with limits (cells/paper-2009-limits.toml), its eight ERS
points (examples/wing-nominal.csv) measured by the virtual tracker with calibration
errors 0.2 mm / 0.002 deg, and a 5 s correction from a start 3 mm / 0.2 deg off:

  * anchor: the paper's inverse pipeline (simulate_numpy of the cell's own 20 s move at
    100 Hz), measured in the same run: the other figures are also given as ratios to it,
    which carry from one machine (or one load) to another better than seconds;
  * fit: pairing, the weighted fit with covariance and outlier scores, the deviation of
    every target point and its confidence (4000 draws);
  * plan + check: the move, every limit at every sample and the peaks between samples
    refined (check_cell), and the set-point program at the servo rate with its hash;
  * the records of one iteration: every recorder call of an iteration (measurement with
    its raw file, fit, plan, approval, execution with its feedback as Parquet and its
    journal), into SQLite (WAL, synchronous=FULL: an fsync per step) and into memory.
"""
from __future__ import annotations

import math
import sys
import tempfile
from pathlib import Path
from types import SimpleNamespace

import numpy as np

REPO = Path(__file__).resolve().parents[1]
sys.path.insert(0, str(Path(__file__).resolve().parent))
from _timing import timeit  # noqa: E402

from wingalign.core.simulate import simulate_numpy  # noqa: E402
from wingalign.metrology.pointfile import read_points  # noqa: E402
from wingalign.model.cell import load_cell  # noqa: E402
from wingalign.session.connect import SimSettings, make_link, make_source  # noqa: E402
from wingalign.session.recorder import DatabaseRecorder, MemoryRecorder  # noqa: E402
from wingalign.session.records import open_records  # noqa: E402
from wingalign.session.resume import session_info  # noqa: E402
from wingalign.session.steps import Measured, PlanOptions, Setup, fit_and_judge, plan_correction  # noqa: E402
from wingalign.session.tolerance import Tolerance  # noqa: E402

START = (3e-3, -2e-3, 2.5e-3, math.radians(0.2), math.radians(-0.15), math.radians(0.1))


ANCHOR_MEDIAN = [1.0]


def row(label, med, mn, anchor, target=None):
    t = "" if target is None else f"   target < {target:g} s: {'ok' if med < target else 'MISSED'}"
    print(f"  {label:<44s} median {med * 1e3:8.2f} ms  min {mn * 1e3:8.2f} ms  = {med / ANCHOR_MEDIAN[0]:6.3f} x anchor "
          f"(median), {mn / anchor:6.3f} (min){t}")


def one_iteration_records(recorder, number, reading, fit, dev, planned, record):
    it = recorder.begin_iteration(number, {"P1.x": 0.0})
    mid = recorder.measurement(it, reading)
    fid = recorder.fit(it, mid, fit, dev)
    pid = recorder.plan(it, fid, planned)
    recorder.approval(pid, "bench")
    eid = recorder.begin_execution(it, pid, "sim", "bench")
    if hasattr(recorder, "journal_path"):
        p = recorder.journal_path(eid)
        p.write_text('{"event": "command", "command": "load"}\n')
    recorder.end_execution(eid, record)
    recorder.end_iteration(it, "executed")


def main() -> None:
    cell = load_cell(REPO / "cells" / "paper-2009-limits.toml")
    nominal = read_points(REPO / "examples" / "wing-nominal.csv")
    setup = Setup(cell=cell, nominal=nominal, target=np.zeros(6), tolerance=Tolerance(1e-4), plan=PlanOptions(duration=5.0))
    link, vc = make_link("sim", cell, SimSettings(seed=1, start_posture=START))
    reading = make_source("sim", vc).measure(nominal)

    ANCHOR_MEDIAN[0], anchor_min = timeit(lambda: simulate_numpy(cell), 9)
    print(f"anchor: simulate_numpy of the paper's 20 s move at 100 Hz: median {ANCHOR_MEDIAN[0] * 1e3:.2f} ms, min "
          f"{anchor_min * 1e3:.2f} ms")

    fit_med, fit_min = timeit(lambda: fit_and_judge(setup, reading.points), 20)
    fit, dev = fit_and_judge(setup, reading.points)
    U = np.concatenate([fit.X, fit.euler313])
    measured = Measured(reading=reading, fit=fit, deviation=dev, posture=U)
    plan_med, plan_min = timeit(lambda: plan_correction(setup, measured), 9)
    planned = plan_correction(setup, measured)
    print("one iteration's computing (paper's cell, 8 points, 5 s correction)")
    row("fit + deviation + confidence", fit_med, fit_min, anchor_min)
    row("plan + check (+ set-point program)", plan_med, plan_min, anchor_min)
    row("total", fit_med + plan_med, fit_min + plan_min, anchor_min, target=1.0)
    # where the plan's time goes: the check with and without the refinement between samples, the program
    from wingalign.check import limits
    from wingalign.execute.program import SetpointProgram

    run = planned.run
    row("  of which: check, refined (Brent)", *timeit(lambda: limits.check_run(run), 9), anchor_min)
    row("  of which: check, samples only", *timeit(lambda: limits.check_run(run, refine=False), 9), anchor_min)
    row("  of which: set-point program", *timeit(lambda: SetpointProgram.from_cell(planned.cell), 9), anchor_min)
    calls = []
    orig = limits._pipeline_margins
    limits._pipeline_margins = lambda r, x: calls.append(len(x)) or orig(r, x)
    limits.check_run(run)
    limits._pipeline_margins = orig
    print(f"  refinement: {len(calls)} pipeline evaluations ({sum(calls)} trial times) for one check")

    record = link.execute(planned.program, record=None)
    print(f"records of one iteration ({len(record.feedback['t'])} feedback samples, {len(record.commands)} commands)")
    with tempfile.TemporaryDirectory() as tmp:
        rec = open_records(Path(tmp) / "bench.db")
        db = DatabaseRecorder(rec)
        db.begin_session(session_info(setup, operator="bench", tracker="sim", controller="sim", settings={}))
        n = [0]

        def db_iteration():
            one_iteration_records(db, n[0], reading, fit, dev, planned, record)
            n[0] += 1

        mem = MemoryRecorder()
        mem.begin_session({})
        db_med, db_min = timeit(db_iteration, 10)
        mem_med, mem_min = timeit(lambda: one_iteration_records(mem, 0, reading, fit, dev, planned, record), 10)
        row("SQLite (WAL, fsync per step)", db_med, db_min, anchor_min)
        row("in memory", mem_med, mem_min, anchor_min)
        print(f"  database overhead per iteration: median {(db_med - mem_med) * 1e3:.1f} ms = "
              f"{100 * (db_med - mem_med) / (fit_med + plan_med):.0f} % of the iteration's computing (median)")
        rec.close()


if __name__ == "__main__":
    main()
