"""Benchmark of the servo simulation (issue 5 targets: 20 s of the paper's cell at a 1 ms
servo period in under 1 s of wall time; 100 Monte Carlo runs in parallel, with a progress
bar).

Run:  .venv/bin/python benchmarks/bench_servo.py [--runs 100] [--workers N]

Every figure is the median (and minimum) of repeated calls in one process, after a
warm-up call (the first call also loads or compiles the numba kernel; its time is
printed apart). The machine's cores may be shared with other work: the minimum is the
better estimate of the cost, the median of what a user sees.

Measured:
  * the inputs (inverse dynamics at the servo rate, gains, initial equilibrium);
  * the kernel alone, 20,001 servo periods, 1 / 2 / 4 integrator steps per period;
  * inputs + kernel + shaping (simulate_servo), the user-facing figure, nominal and with
    a stall (finer steps after the jump);
  * writing servo.csv + servo.json (no figures) and with the figures;
  * 100 Monte Carlo runs (random gains, encoder offsets, friction) on all cores, with the
    rich progress bar of the command line;
  * the anchor: MuJoCo's own compiled rollout (``mujoco.rollout``, one thread) of the same
    multibody model (the MJCF of tests/test_servo_mujoco.py: three slide chains and the
    free wing) over the same simulated time, at the servo period and at 0.1 ms, open
    loop (no drives, no contact springs: the engine's cost of the plant alone, a floor).
"""
from __future__ import annotations

import argparse
import os
import sys
import tempfile
import time
from pathlib import Path

import numpy as np

import wingalign
from wingalign.servo import api as S

sys.path.insert(0, str(Path(__file__).resolve().parent))  # this folder: the shared _timing module
from _timing import timeit  # noqa: E402


def row(label, med, mn, target=None, sim=None):
    t = "" if target is None else f"   target < {target:g} s: {'ok' if mn < target else 'MISSED'}"
    rt = "" if sim is None else f"   ({sim / med:5.1f}x real time)"
    print(f"  {label:<52s} median {med:8.3f} s   min {mn:8.3f} s{rt}{t}")


def main() -> None:
    ap = argparse.ArgumentParser()
    ap.add_argument("--runs", type=int, default=100)
    ap.add_argument("--workers", type=int, default=None)
    ap.add_argument("--repeat", type=int, default=5)
    a = ap.parse_args()
    cell = wingalign.load_cell(None)
    T = cell.move.duration
    print(f"servo simulation of {cell.name}: {T:g} s at {cell.servo.period * 1e3:g} ms ({int(round(T / cell.servo.period)) + 1} servo periods), {os.cpu_count()} CPUs")

    t0 = time.perf_counter()
    inp = S.build_inputs(cell)
    S.run_inputs(inp)
    print(f"  first call (numba cache load or compile)               {time.perf_counter() - t0:8.3f} s")

    row("inputs (build_inputs)", *timeit(lambda: S.build_inputs(cell), a.repeat))
    plan = (inp.plan_run, inp.plan_run_nofriction)
    for ns in (1, 2, 4):
        ii = S.build_inputs(cell, substeps=ns, plan=plan)
        row(f"kernel, {ns} step(s) per servo period", *timeit(lambda: S.run_inputs(ii), a.repeat), sim=T)
    med, mn = timeit(lambda: S.simulate_servo(cell), a.repeat)
    row("simulate_servo, nominal (inputs + kernel + shaping)", med, mn, target=1.0, sim=T)
    med, mn = timeit(lambda: S.simulate_servo(cell, ["P2.z:stall@5s"], plan=plan), a.repeat)
    row("simulate_servo, P2.z:stall@5s", med, mn, target=1.0, sim=T)

    run = S.simulate_servo(cell, plan=plan)
    with tempfile.TemporaryDirectory() as tmp:
        n = iter(range(1000))  # a new folder per write (a results folder is one run)
        row("write servo.csv + servo.json", *timeit(lambda: S.write_servo(run, f"{tmp}/a{next(n)}", figures=False), 3))
        row("write servo.csv + servo.json + 3 figures", *timeit(lambda: S.write_servo(run, f"{tmp}/b{next(n)}", figures=True), 2))

    mujoco_anchor(cell, inp, T, a.repeat)

    from rich.progress import BarColumn, MofNCompleteColumn, Progress, TextColumn, TimeElapsedColumn, TimeRemainingColumn

    workers = a.workers or os.cpu_count()
    S.monte_carlo(cell, 2, plan=plan, workers=workers)  # warm the threads
    with Progress(TextColumn("Monte Carlo"), BarColumn(), MofNCompleteColumn(), TimeElapsedColumn(), TimeRemainingColumn()) as prog:
        task = prog.add_task("runs", total=a.runs)
        t0 = time.perf_counter()
        mc = S.monte_carlo(cell, a.runs, plan=plan, workers=workers, progress=lambda d, n: prog.update(task, completed=d))
        dt = time.perf_counter() - t0
    print(f"  {a.runs} Monte Carlo runs of {T:g} s on {workers} thread(s)              {dt:8.3f} s   ({dt / a.runs:.3f} s per run, {a.runs * T / dt:5.1f}x real time in total)")
    s = mc.summary()
    print(f"    peak following error over the runs: median {s['max_following_error_m']['p50'] * 1e6:.3f} um, max {s['max_following_error_m']['max'] * 1e6:.3f} um;"
          f" peak internal force: median {s['max_internal_force_N']['p50']:.1f} N, max {s['max_internal_force_N']['max']:.1f} N;"
          f" stopped by the supervisor: {s['runs_stopped_by_supervisor']}")


def mujoco_anchor(cell, inp, duration, repeat):
    """Time MuJoCo's compiled rollout of the cell's multibody model over ``duration`` s."""
    try:
        import mujoco
        from mujoco import rollout
    except ImportError:
        print("  MuJoCo anchor: mujoco not installed (the engines extra), skipped")
        return
    sys.path.insert(0, str(Path(__file__).resolve().parents[1] / "tests"))
    from test_servo_mujoco import mjcf  # the test's model of the same cell (one home for it)

    for dt in (inp.period, 1e-4):
        m = mujoco.MjModel.from_xml_string(mjcf(cell, inp, dt))
        d = mujoco.MjData(m)
        d.qpos[: 3 * cell.n] = inp.position0[: 3 * cell.n]
        mujoco.mj_forward(m, d)
        spec = mujoco.mjtState.mjSTATE_FULLPHYSICS
        x0 = np.empty(mujoco.mj_stateSize(m, spec))
        mujoco.mj_getState(m, d, x0, spec)
        nstep = int(round(duration / dt))
        ctrl = np.zeros((1, nstep, m.nu))
        med, mn = timeit(lambda: rollout.rollout(m, d, x0[None], ctrl, nstep=nstep), repeat)
        row(f"anchor: mujoco.rollout, {nstep} steps of {dt * 1e3:g} ms", med, mn, sim=duration)


if __name__ == "__main__":
    main()
