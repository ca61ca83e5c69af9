"""Whole commands, as a user runs them, against the bare scientific imports (issue 15).

Run:  .venv/bin/python benchmarks/bench_commands.py [--rounds 5] [--no-cold] [--only simulate,servo]

Each command is a fresh subprocess of the console script (``wingalign ...``, next to this
interpreter) timed from start to exit, wall clock. The anchor is a fresh
``python -c "import numpy, scipy, matplotlib.pyplot"`` measured in the same rounds: every
round runs the anchor and then each command once, so a change of the machine's load hits
both. Printed per command: the median wall time over the rounds, the anchor's median, the
ratio and its target; the CPU time (user + sys of the child, its drawing process included:
the command waits for it) beside it, steadier than wall time when other jobs share the cores.
``--figure-worker 0`` draws the figures in the command's process (report.worker).

Warm: numba's on-disk cache of the compiled kernels exists (a run before the rounds fills
it). Cold: the first run of ``simulate`` and of ``servo`` with an empty cache
(``NUMBA_CACHE_DIR`` a new folder), i.e. the compile time a fresh install pays once.
"""
from __future__ import annotations

import argparse
import os
import resource
import statistics
import subprocess
import sys
import tempfile
import time
from pathlib import Path

ROOT = Path(__file__).resolve().parents[1]
EX = ROOT / "examples"
ANCHOR = [sys.executable, "-c", "import numpy, scipy, matplotlib.pyplot"]


SCRIPT = Path(sys.executable).with_name("wingalign")  # the console script next to this interpreter


def cli(*args) -> list[str]:
    return [str(SCRIPT), *map(str, args)]


#: a command that wrote its results exits 0 (go) or 1 (no-go: e.g. the paper's cell sets no limit to check)
GO_NOGO = {0, 1}


def commands(out: Path) -> list[tuple[str, list[str], float, set[int]]]:
    """(label, argv, target ratio to the anchor, accepted exit codes)."""
    return [
        ("simulate --out X", cli("simulate", "--out", out / "simulate"), 2.0, GO_NOGO),
        ("simulate --report --out X", cli("simulate", "--report", "--out", out / "simulate-report"), 2.5, GO_NOGO),
        ("report --out X", cli("report", "--out", out / "report"), 2.5, GO_NOGO),
        ("servo --out X", cli("servo", "--out", out / "servo"), 2.5, GO_NOGO),
        ("check --out X", cli("check", "--out", out / "check"), 2.0, GO_NOGO),
        ("check --distribution optimal --out X", cli("check", "--distribution", "optimal", "--out", out / "optimal"), 2.0, GO_NOGO),
        ("plan --measured ... --target ... --out X", cli("plan", "--measured", EX / "wing-nominal.csv", EX / "wing-measured.csv",
                                                         "--target", EX / "wing-target.csv", "--out", out / "plan"), 2.0, GO_NOGO),
        ("--help", cli("--help"), None, {0}),
        ("simulate --rate -1 (refused)", cli("simulate", "--rate", "-1", "--out", out / "refused"), None, {2}),
        ("servo --tail -2 (refused)", cli("servo", "--tail", "-2", "--out", out / "refused"), None, {2}),
    ]


def timed(argv, env=None, ok=frozenset({0})):
    """(wall s, cpu s) of one subprocess run; raises if its exit code is not in ``ok``."""
    before = resource.getrusage(resource.RUSAGE_CHILDREN)
    t0 = time.perf_counter()
    p = subprocess.run(argv, env=env, cwd=ROOT, stdout=subprocess.DEVNULL, stderr=subprocess.PIPE, text=True)
    wall = time.perf_counter() - t0
    after = resource.getrusage(resource.RUSAGE_CHILDREN)
    if p.returncode not in ok:
        raise RuntimeError(f"{' '.join(argv[1:])}: exit {p.returncode}\n{p.stderr[-2000:]}")
    return wall, (after.ru_utime - before.ru_utime) + (after.ru_stime - before.ru_stime)


def cold_runs(out: Path) -> None:
    """First runs with an empty numba cache: the compile time, against the anchor."""
    print("\ncold first runs (empty NUMBA_CACHE_DIR: every kernel the command uses is compiled):")
    for label, argv in (("simulate --out X", cli("simulate", "--out", out / "cold-sim")), ("servo --out X", cli("servo", "--out", out / "cold-servo"))):
        with tempfile.TemporaryDirectory() as cache:
            env = dict(os.environ, NUMBA_CACHE_DIR=cache)
            a0 = timed(ANCHOR)
            cold = timed(argv, env, ok=GO_NOGO)
            warm = timed([*argv, "--force"], env, ok=GO_NOGO)  # the same cache, now filled (the same folder: --force)
            a1 = timed(ANCHOR)
        anchor = (a0[0] + a1[0]) / 2
        print(f"  {label:<40s} cold {cold[0]:7.2f} s wall ({cold[1]:6.2f} s cpu), then warm {warm[0]:5.2f} s; "
              f"anchor {anchor:.2f} s: compile about {cold[0] - warm[0]:.1f} s")


def main() -> None:
    ap = argparse.ArgumentParser(description=__doc__.split("\n\n")[0])
    ap.add_argument("--rounds", type=int, default=5)
    ap.add_argument("--no-cold", action="store_true", help="skip the cold-cache first runs (they compile for a minute or more)")
    ap.add_argument("--cold-only", action="store_true", help="only the cold-cache first runs")
    ap.add_argument("--only", default="", help="comma-separated words; run only the commands whose label contains one")
    ap.add_argument("--figure-worker", choices=("auto", "0", "1"), default="auto",
                    help="the commands' drawing process (report.worker): auto = as a user gets it (started when a core is free), "
                         "0 = figures drawn in the command's process, 1 = always started")
    args = ap.parse_args()
    if args.figure_worker == "auto":
        os.environ.pop("WINGALIGN_FIGURE_WORKER", None)
    else:
        os.environ["WINGALIGN_FIGURE_WORKER"] = args.figure_worker
    with tempfile.TemporaryDirectory() as tmp:
        out = Path(tmp)
        if args.cold_only:
            cold_runs(out)
            return
        words = args.only.split(",") if args.only else None

        def round_commands(k):  # every run writes a new folder (a results folder is one run)
            cmds = commands(out / f"round{k}")
            return [c for c in cmds if any(w in c[0] for w in words)] if words else cmds

        cmds = round_commands("warm")
        print(f"wingalign whole commands, {args.rounds} rounds, python {sys.version.split()[0]}, "
              f"load average {os.getloadavg()[0]:.2f} on {os.cpu_count()} cores, drawing process: {args.figure_worker}")
        for _, argv, _, ok in cmds:  # warm numba's cache and the OS file cache
            timed(argv, ok=ok)
        anchor, res = [], {c[0]: [] for c in cmds}
        for k in range(args.rounds):
            anchor.append(timed(ANCHOR))
            for label, argv, _, ok in round_commands(k):
                res[label].append(timed(argv, ok=ok))
        a_wall = statistics.median(w for w, _ in anchor)
        a_cpu = statistics.median(c for _, c in anchor)
        print(f"anchor `import numpy, scipy, matplotlib.pyplot`: median {a_wall:.2f} s wall, {a_cpu:.2f} s cpu")
        print(f"  {'command':<42s} {'wall s':>7s} {'x anchor':>8s} {'target':>7s} {'cpu s':>7s} {'x anchor':>8s}   met (wall / cpu)")
        for label, _, target, _ in cmds:
            w = statistics.median(x for x, _ in res[label])
            c = statistics.median(x for _, x in res[label])
            tgt = f"{target:.1f}x" if target else "0.5 s"
            met_w = (w / a_wall <= target) if target else (w <= 0.5)
            met_c = (c / a_cpu <= target) if target else (c <= 0.5)
            print(f"  {label:<42s} {w:7.2f} {w / a_wall:8.2f} {tgt:>7s} {c:7.2f} {c / a_cpu:8.2f}   "
                  f"{'ok' if met_w else 'OVER'} / {'ok' if met_c else 'OVER'}")
        print(f"load average at end: {os.getloadavg()[0]:.2f}")
        if not args.no_cold:
            cold_runs(out)


if __name__ == "__main__":
    main()
