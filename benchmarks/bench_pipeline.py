"""Benchmark of the inverse pipeline: the numpy reference against the fused numba kernel.

Run:  .venv/bin/python benchmarks/bench_pipeline.py   (or `make bench`)

Every figure is the median of repeated calls in one process, the first call (JIT / cache
load, warm-up) excluded. The machine's cores may be shared: the minimum is printed too.
Measures, for the paper's case at 1 kHz (20,001 samples):
  * the numpy pipeline (simulate_numpy) and the kernel (serial / threaded / simulate());
  * the kernel's per-sample rate, and its compute with the outputs already allocated;
  * for scale, the cost of writing all the outputs once (allocate + fill; into reused
    heap memory, as in repeated calls, and into fresh pages);
  * the geodesic path;
  * 10,000 different moves of 201 samples (simulate_many);
  * peak memory (tracemalloc) at 10k and 100k samples: linear in samples;
  * the first-call cost (JIT compile with an empty cache; load from the disk cache),
    in fresh subprocesses.
"""
from __future__ import annotations

import mmap
import os
import subprocess
import sys
import tempfile
import tracemalloc
from pathlib import Path

import numba
import numpy as np

import wingalign
from wingalign.core import kernel, trajectory
from wingalign.core.simulate import simulate, simulate_numpy

sys.path.insert(0, str(Path(__file__).resolve().parent))  # this folder: the shared _timing module
from _timing import timeit  # noqa: E402


def row(label, med, mn, extra=""):
    print(f"  {label:<52s} {med * 1e3:10.3f} {mn * 1e3:10.3f}   {extra}")


def prealloc_args(cell, rate):
    """The kernel's arguments with every output preallocated (compute-only timing)."""
    move = cell.move
    t = trajectory.sample_times(move.duration, rate)
    _, Wp, body, pos = kernel._cell_constants(cell)
    move_row = kernel._move_rows(move.start[None], move.target[None], np.array([move.duration]), move.path == "geodesic")[0]
    views = kernel._output_views(len(t), cell.n)
    return (t, move_row, body, pos, Wp, move.path == "geodesic", True, *(views[name] for name in kernel._OUTPUTS))


def cpu_median(f, repeat: int) -> float:
    """Median CPU seconds (time.process_time) of f() over ``repeat`` calls after one excluded."""
    import time

    f()
    ts = []
    for _ in range(repeat):
        t0 = time.process_time()
        f()
        ts.append(time.process_time() - t0)
    return float(np.median(ts))


def output_bytes_per_sample(n: int) -> int:
    # t, U, Ud, Udd, P (6 each), R (9), omega, omegad (3 each), internal, 8 x (N, 3)
    return 8 * (1 + 4 * 6 + 9 + 2 * 3 + 1 + 8 * 3 * n)


def peak_memory(f):
    tracemalloc.start()
    tracemalloc.reset_peak()
    r = f()
    _, peak = tracemalloc.get_traced_memory()
    tracemalloc.stop()
    del r
    return peak


def first_call_cost(code: str, cache_dir: str | None) -> float:
    """Seconds of `code` (after the imports) in a fresh process; cache_dir: NUMBA_CACHE_DIR
    (an empty folder = cold compile) or None (the package's __pycache__)."""
    prog = (
        "import time, wingalign, wingalign.core.kernel as k\n"
        "cell = wingalign.load_cell(None)\n"
        f"t0 = time.perf_counter()\n{code}\nprint(time.perf_counter() - t0)"
    )
    env = dict(os.environ)
    if cache_dir is not None:
        env["NUMBA_CACHE_DIR"] = cache_dir
    out = subprocess.run([sys.executable, "-c", prog], env=env, capture_output=True, text=True, check=True).stdout
    return float(out.split()[-1])


def main() -> None:
    cell = wingalign.load_cell(None)
    rate = 1000.0
    T = cell.with_move(rate=rate).move.samples
    N = cell.n
    threads = numba.get_num_threads()
    print(f"wingalign inverse pipeline, paper case, {T} samples (1 kHz x 20 s), N = {N}; "
          f"numba {numba.__version__} ({threads} threads), numpy {np.__version__}")
    print(f"  load average at start: {os.getloadavg()[0]:.2f} on {os.cpu_count()} cores (other processes skew the medians)")
    kernel.warm_up()
    print(f"  {'':<52s} {'median ms':>10s} {'min ms':>10s}")

    # CPU time first: on a shared machine it does not count the time other processes hold
    # the core, so this ratio is the steadier one (both engines run on one thread)
    cpu_numpy = cpu_median(lambda: simulate_numpy(cell, rate), 15)
    cpu_kernel = cpu_median(lambda: kernel.run_kernel(cell, rate, parallel=False), 200)
    print(f"  median CPU time: numpy reference {cpu_numpy * 1e3:.2f} ms, kernel serial {cpu_kernel * 1e3:.3f} ms: "
          f"the kernel is {cpu_numpy / cpu_kernel:.1f}x the numpy version (target >= 20x)")
    med, mn = timeit(lambda: simulate_numpy(cell, rate), 15)
    row("numpy reference (simulate_numpy)", med, mn, f"{T / med / 1e6:.2f} M samples/s")
    numpy_med = med
    res = {}
    for label, par in (("kernel serial (run_kernel, parallel=False)", False), (f"kernel threaded ({threads} threads)", True)):
        med, mn = timeit(lambda: kernel.run_kernel(cell, rate, parallel=par), 200)
        res[par] = med
        row(label, med, mn, f"{T / med / 1e6:.2f} M samples/s, {med / T * 1e9:.0f} ns/sample")
    med, mn = timeit(lambda: simulate(cell, rate), 200)
    row("simulate(cell, 1000) (default: kernel, serial)", med, mn, f"{numpy_med / med:.0f}x faster than the numpy path")

    args = prealloc_args(cell, rate)
    med, mn = timeit(lambda: kernel._samples(0, T, *args), 200)
    row("kernel serial compute only (outputs preallocated)", med, mn)
    med, mn = timeit(lambda: kernel._drive_parallel(threads, *args), 200)
    row("kernel threaded compute only (outputs preallocated)", med, mn)

    nbytes = output_bytes_per_sample(N) * T

    def write_block():
        b = np.empty(nbytes // 8)
        b.fill(1.0)
        return b

    med, mn = timeit(write_block, 200)
    row("for scale: allocate + write all outputs once (1 block)", med, mn, f"{nbytes / 1e6:.1f} MB, heap memory reused")

    def write_fresh():
        mm = mmap.mmap(-1, nbytes)  # new anonymous pages: every page faults on first write
        b = np.frombuffer(mm, dtype=float)
        b.fill(1.0)
        del b
        mm.close()

    med, mn = timeit(write_fresh, 50)
    row("for scale: the same into fresh pages (mmap)", med, mn, "(the first call's situation)")

    geo = cell.with_move(path="geodesic")
    med, mn = timeit(lambda: simulate_numpy(geo, rate), 15)
    row("geodesic path: numpy reference", med, mn)
    med, mn = timeit(lambda: kernel.run_kernel(geo, rate, parallel=False), 100)
    row("geodesic path: kernel serial", med, mn, "(Euler-313 output via the numpy helper)")

    # many moves
    M, S = 10_000, 201
    rng = np.random.default_rng(0)
    starts = np.concatenate([rng.uniform(-0.08, 0.08, (M, 3)), rng.uniform(-0.05, 0.05, (M, 3))], axis=1)
    targets = np.concatenate([rng.uniform(-0.08, 0.08, (M, 3)), rng.uniform(-0.05, 0.05, (M, 3))], axis=1)
    durations = rng.uniform(5.0, 30.0, M)
    print(f"  {M} different moves x {S} samples ({M * S / 1e6:.2f} M samples), simulate_many:")
    for outputs in (("torque",), ("joint", "force", "torque")):
        for par in (False, True):
            med, mn = timeit(lambda: kernel.simulate_many(cell, starts, targets, durations, S, outputs=outputs, parallel=par), 5)
            mb = len(outputs) * M * S * N * 3 * 8 / 1e6
            row(f"  outputs={'+'.join(outputs)}, {'threaded' if par else 'serial'}", med, mn,
                f"{M * S / med / 1e6:.2f} M samples/s, returns {mb:.0f} MB")

    # memory
    print("  peak traced memory of one call (tracemalloc), kernel vs numpy:")
    peaks = {}
    for samples in (10_001, 100_001):
        r = (samples - 1) / cell.move.duration
        pk = peak_memory(lambda: kernel.run_kernel(cell, r, parallel=False))
        pn = peak_memory(lambda: simulate_numpy(cell, r))
        peaks[samples] = (pk, pn)
        print(f"    {samples:>7d} samples: kernel {pk / 1e6:8.1f} MB ({pk / samples:6.0f} B/sample; outputs "
              f"{output_bytes_per_sample(N)} B/sample), numpy {pn / 1e6:8.1f} MB ({pn / samples:6.0f} B/sample)")
    ratio = peaks[100_001][0] / peaks[10_001][0]
    print(f"    kernel peak ratio 100k / 10k samples: {ratio:.2f} (linear: 10.0)")

    # first-call cost
    first = {}
    for label, code in (("simulate(cell)", "wingalign.simulate(cell)"), ("every kernel signature (warm_up)", "k.warm_up()")):
        with tempfile.TemporaryDirectory() as d:
            cold = first_call_cost(code, d)
        warm = first_call_cost(code, None)
        first[label] = (cold, warm)
        print(f"  first call of {label} in a fresh process: {cold:.2f} s with an empty cache (JIT compile), "
              f"{warm:.2f} s from the disk cache")
    print(f"  load average at end: {os.getloadavg()[0]:.2f}")
    print(f"  target: <= 4 ms for {T} samples -> serial {res[False] * 1e3:.2f} ms, threaded {res[True] * 1e3:.2f} ms")


if __name__ == "__main__":
    main()
