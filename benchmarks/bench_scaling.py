"""Cost of the compiled inverse pipeline against the number of positioners N (issue 15).

Run:  .venv/bin/python benchmarks/bench_scaling.py [--samples 2001] [--repeat 30]

For N = 8, 16, 32, 64, 128 positioners spread around a wing (the cells of the test suite's
factory, ``tests/cells.py``), the serial kernel's time (median CPU time and least wall
time over ``--repeat`` calls, the first excluded) divided by N x samples: the time per
positioner per sample. The
target: at N = 128 within 2x of N = 8. The numpy reference is timed beside it (its
per-positioner cost at the same N) as the anchor of the same run. Every kernel step is
O(1) or O(N) per sample (the min-norm internal force is zero by construction, see
:mod:`wingalign.core.kernel`), so the ratio stays near 1; it was 9x with the old
null-space form (3N x (3N - 6) per sample).
"""
from __future__ import annotations

import argparse
import math
import os
import statistics
import sys
import time
from pathlib import Path

HERE = Path(__file__).resolve().parent
sys.path.insert(0, str(HERE.parent / "tests"))  # the test suite's cell factory
from cells import cell_dict, make_cell, positioner  # noqa: E402

from wingalign.core import kernel  # noqa: E402
from wingalign.core.simulate import simulate_numpy  # noqa: E402


def ring_cell(n: int, samples: int):
    """N positioners on an ellipse under a 12 m x 4 m wing, bases yawed, the paper's move."""
    P = []
    for i in range(n):
        a = 2 * math.pi * i / n
        attach = (6000.0 * math.cos(a), 2000.0 * math.sin(a), 1000.0 + 100.0 * math.sin(3 * a))
        P.append(positioner(f"P{i + 1}", attach, origin_mm=(attach[0] * 0.9, attach[1] * 0.9, 0.0), yaw_deg=math.degrees(a)))
    duration = 20.0
    return make_cell(cell_dict(P, name=f"ring-{n}", mass_kg=50.0 * n, duration=duration, rate=(samples - 1) / duration))


def cpu_and_wall(f, repeat: int):
    """(median CPU s, min wall s) of f() over ``repeat`` calls after one excluded call. The
    serial kernel's CPU time does not count the time other processes hold the core, so
    it is the steadier figure on a shared machine; the least wall time is the other."""
    f()
    cpu, wall = [], []
    for _ in range(repeat):
        c0, w0 = time.process_time(), time.perf_counter()
        f()
        cpu.append(time.process_time() - c0)
        wall.append(time.perf_counter() - w0)
    return statistics.median(cpu), min(wall)


def main() -> None:
    ap = argparse.ArgumentParser(description=__doc__.split("\n\n")[0])
    ap.add_argument("--samples", type=int, default=2001)
    ap.add_argument("--repeat", type=int, default=30)
    args = ap.parse_args()
    T = args.samples
    print(f"compiled inverse pipeline vs N, {T} samples per run, serial kernel; median CPU time and least wall time of "
          f"{args.repeat} calls; load average {os.getloadavg()[0]:.2f} on {os.cpu_count()} cores")
    print(f"  {'N':>4s} {'kernel cpu ms':>13s} {'ns/(pos*sample)':>16s} {'x N=8':>6s} {'min wall ms':>11s} {'x N=8':>6s}"
          f" {'numpy cpu ms':>12s} {'ns/(pos*sample)':>16s} {'numpy/kernel':>12s}")
    base = {}
    for n in (8, 16, 32, 64, 128):
        cell = ring_cell(n, T)
        assert cell.n == n and cell.move.samples == T
        kc, kw = cpu_and_wall(lambda: kernel.run_kernel(cell), args.repeat)
        nc, _ = cpu_and_wall(lambda: simulate_numpy(cell), max(3, args.repeat // 5))
        per_k, per_w, per_n = (x / (n * T) * 1e9 for x in (kc, kw, nc))
        base.setdefault("k", per_k)
        base.setdefault("w", per_w)
        print(f"  {n:4d} {kc * 1e3:13.3f} {per_k:16.2f} {per_k / base['k']:6.2f} {kw * 1e3:11.3f} {per_w / base['w']:6.2f}"
              f" {nc * 1e3:12.2f} {per_n:16.2f} {nc / kc:12.1f}")
    print(f"  target: kernel time per positioner per sample at N = 128 within 2x of N = 8; load average at end {os.getloadavg()[0]:.2f}")


if __name__ == "__main__":
    main()
