"""Benchmark of ``wingalign study`` (issue 13: a study of a few thousand runs finishes in
minutes here; the Dask batch size keeps the per-task overhead small).

Run:  .venv/bin/python benchmarks/bench_study.py [--runs 2000] [--workers 2]

Measured, in one process (the machine's cores may be shared: minimum and median):
  * the Dask anchor: the round trip of an empty task on a LocalCluster of --workers
    processes (submit, schedule, run, gather), per task, from 400 tasks at once;
  * one run serially (draw, virtual cell, the whole session: measure, fit, plan, check,
    execute through the servo model, again until in tolerance), after a warm-up run;
  * the study of --runs runs on the LocalCluster with the default batching, with its
    wall time, seconds per run and the overhead share (tasks x anchor / wall), and its
    ratio to the anchor measured in the same run: study wall per run x workers / one
    serial run's wall (1.0: the cluster costs nothing over running the runs one by one
    on each core; the machine's load moves both, the ratio much less);
  * the load average (1 min) beside every figure: the machine is shared.
  * --calibration N: the same N runs (0.3 mm / 0.3 mrad calibration errors) planned with
    the cell file and with each virtual cell calibrated first: moves until in tolerance,
    P(in tolerance after 1, 2, 3 moves), stops.
"""
from __future__ import annotations

import argparse
import os
import sys
import time
from pathlib import Path

import numpy as np

sys.path.insert(0, str(Path(__file__).resolve().parent))
from _timing import timeit  # noqa: E402


def _load() -> str:
    return f"[load {os.getloadavg()[0]:.1f} on {os.cpu_count()} cores]"


def _empty(cell, spec, seed, indices):
    return [{"index": i} for i in indices]


def dask_overhead(workers: int, tasks: int = 400) -> float:
    from distributed import Client, LocalCluster, wait

    with LocalCluster(n_workers=workers, threads_per_worker=1, processes=True, dashboard_address=":0", silence_logs=40) as cl, Client(cl) as c:
        wait([c.submit(_empty, None, None, 0, [i], pure=False) for i in range(20)])  # warm
        t0 = time.perf_counter()
        futs = [c.submit(_empty, None, None, 0, [i], pure=False) for i in range(tasks)]
        c.gather(futs)
        return (time.perf_counter() - t0) / tasks


def calibration_effect(cell, runs: int, workers: int) -> None:
    """The same true cells planned with the cell file and calibrated first: moves until in
    tolerance (a run that never gets there counts max + 1), stops, P(tolerance)."""
    import dataclasses

    from wingalign.study import runner
    from wingalign.study.spec import StudySpec

    base = StudySpec(position=3e-4, angle=3e-4, max_iterations=3)
    out = {}
    for label, spec in (("cell file", base), ("calibrated", dataclasses.replace(base, calibrate=True))):
        t0 = time.perf_counter()
        t = runner.run_study(cell, spec, 11, range(runs), scheduler="local", workers=workers)
        it = np.array(t["iterations"], float)
        ok = np.array(t["in_tolerance"], bool)
        moves = np.where(ok, it, base.max_iterations + 1)
        out[label] = moves
        print(f"  {label:>10s}: {runs} runs (0.3 mm, 0.3 mrad errors), moves to tolerance mean {moves.mean():.2f}"
              f" (max + 1 = {base.max_iterations + 1} when never), P(tol after 1) {np.mean(ok & (it <= 1)):.2f},"
              f" after 2 {np.mean(ok & (it <= 2)):.2f}, after 3 {np.mean(ok & (it <= 3)):.2f}; stopped {int(np.sum(t['stopped']))}"
              f" ({time.perf_counter() - t0:.0f} s) {_load()}")
    d = out["cell file"] - out["calibrated"]
    print(f"  paired: calibration saves {d.mean():.2f} moves per run (sd {d.std(ddof=1):.2f}; fewer in {np.mean(d > 0) * 100:.0f} %"
          f" of runs, more in {np.mean(d < 0) * 100:.0f} %)")


def main():
    ap = argparse.ArgumentParser()
    ap.add_argument("--runs", type=int, default=2000)
    ap.add_argument("--workers", type=int, default=2)
    ap.add_argument("--serial-runs", type=int, default=5)
    ap.add_argument("--calibration", type=int, default=0, help="runs of the calibrated-vs-nominal comparison (0: skip)")
    ap.add_argument("--skip-study", action="store_true")
    a = ap.parse_args()
    from wingalign.model.cell import load_cell
    from wingalign.study import runner
    from wingalign.study.draw import study_cell
    from wingalign.study.spec import StudySpec

    # the paper's cell with its limits: the session sends no move that nothing checked
    cell = load_cell(Path(__file__).resolve().parents[1] / "cells" / "paper-2009-limits.toml")
    spec = StudySpec()
    ov = dask_overhead(a.workers)
    print(f"Dask empty-task round trip (LocalCluster, {a.workers} workers): {ov * 1e3:.2f} ms per task {_load()}")
    c = study_cell(cell, spec)
    t0 = time.perf_counter()
    runner.run_one(c, spec, 0, 0)
    print(f"first run (imports, numba cache load): {time.perf_counter() - t0:.2f} s")
    i = [1]

    def one():
        runner.run_one(c, spec, 0, i[0])
        i[0] += 1

    c0 = time.process_time()
    med, mn = timeit(one, a.serial_runs, warm=0)
    cpu = (time.process_time() - c0) / a.serial_runs
    print(f"one run serially: wall median {med:.3f} s, min {mn:.3f} s; CPU {cpu:.3f} s per run (the cost on an idle core)"
          f"  (Dask share at 25 runs per task: {ov / (25 * med) * 100:.3f} %, at 1 run per task: {ov / med * 100:.2f} %) {_load()}")
    print(f"  load average now {os.getloadavg()[0]:.1f} on {os.cpu_count()} cores: {a.runs} runs on {a.workers} idle cores would take"
          f" ~{a.runs * cpu / a.workers / 60:.1f} min")
    if a.calibration:
        calibration_effect(cell, a.calibration, a.workers)
    if a.skip_study:
        return
    done = []
    t0 = time.perf_counter()
    table = runner.run_study(cell, spec, 0, range(a.runs), scheduler="local", workers=a.workers,
                             progress=lambda d, n: done.append(d))
    wall = time.perf_counter() - t0
    tasks = len(runner.batches(range(a.runs), a.workers))
    ok = np.asarray(table["in_tolerance"]).mean()
    print(f"study of {a.runs} runs on {a.workers} workers: {wall:.1f} s wall ({wall / 60:.2f} min), {wall / a.runs * 1e3:.1f} ms per run,"
          f" {tasks} tasks, Dask overhead ~{tasks * ov / wall * 100:.3f} % of the wall time; {ok * 100:.1f} % in tolerance;"
          f" {sum(1 for e in table['error'] if e)} errors {_load()}")
    print(f"  speed-up over serial: {a.runs * med / wall:.2f}x on {a.workers} workers; ratio to the anchor (wall per run x workers"
          f" / one serial run): {wall / a.runs * a.workers / med:.2f}; mean correcting moves {np.mean(table['iterations']):.2f};"
          f" stopped {int(np.sum(table['stopped']))}")


if __name__ == "__main__":
    main()
