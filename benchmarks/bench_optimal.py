"""Benchmark of the optimal force distribution: QP solvers and the speed targets.

    .venv/bin/python benchmarks/bench_optimal.py [--repeat 5] [--json out.json]

Targets (issue 4): the paper's move at 100 Hz (2,001 QPs) in < 0.2 s, at 1 kHz (20,001)
in < 2 s, for the whole ``simulate_optimal`` (plan, IK, dynamics, QP build, solves,
torques). Two cells: ``paper-2009-limits`` (the cup limits never bind: 1 active-set
iteration per QP) and the same with P3's pad at mu = 0.01 (it binds at most samples).
Solvers compared on the same programs: DAQP (dual active set, dense; warm-started from
the previous sample or cold), clarabel (interior point) on the 16-face pyramid and on
the exact second-order cone. Times are the best of --repeat runs (wall clock).
"""
from __future__ import annotations

import argparse
import json
import platform
import sys
import tomllib
from pathlib import Path

import numpy as np

ROOT = Path(__file__).resolve().parents[1]
sys.path.insert(0, str(ROOT / "src"))
sys.path.insert(0, str(Path(__file__).resolve().parent))  # this folder: the shared _timing module
from _timing import best  # noqa: E402

from wingalign.core import dynamics, kinematics, trajectory  # noqa: E402
from wingalign.model.cell import load_cell, parse_cell  # noqa: E402
from wingalign.check.limits import check_cell  # noqa: E402
from wingalign.check.optimal import build_qp, simulate_optimal  # noqa: E402
from wingalign.check.qp_solve import _solve_clarabel, _solve_daqp  # noqa: E402


def cells():
    limits = load_cell(ROOT / "cells" / "paper-2009-limits.toml")
    d = tomllib.loads((ROOT / "cells" / "paper-2009-limits.toml").read_text())
    d["positioner"][2]["contact"] = {"normal": [0, 0, 1], "static_friction": 0.01, "safety_factor": 2.0}
    d["cell"]["name"] = "paper-2009-limits, P3 pad mu=0.01"
    return [limits, parse_cell(d, source="<bench>")]


def programs(cell, rate, cone="pyramid"):
    motion = trajectory.plan_move(cell.move, rate)
    jm = kinematics.inverse_kinematics(cell, motion)
    P = dynamics.required_wrench(cell, motion)
    return build_qp(cell, motion.R, jm.velocity, jm.acceleration, P, cone=cone)


def main(argv=None):
    ap = argparse.ArgumentParser(description=__doc__.splitlines()[0])
    ap.add_argument("--repeat", type=int, default=5)
    ap.add_argument("--json", type=Path, default=None)
    ap.add_argument("--clarabel-samples", type=int, default=2001, help="QPs given to clarabel (it is slow)")
    args = ap.parse_args(argv)
    res = {"python": platform.python_version(), "machine": platform.machine(), "processor": platform.processor(), "rows": []}
    print(f"python {res['python']} on {res['machine']}; best of {args.repeat}\n")
    print(f"{'cell':38s} {'rate':>6s} {'QPs':>6s} {'stage':34s} {'time (s)':>9s} {'us/QP':>7s} {'max |dF| vs daqp (N)':>20s}")
    for cell in cells():
        for rate in (100.0, 1000.0):
            n = cell.move.samples if rate == cell.move.rate else int(round(cell.move.duration * rate)) + 1
            t_full, run = best(lambda: simulate_optimal(cell, rate), args.repeat)
            sol = run.optimal
            active = int((sol.lam > 1e-12).any(axis=1).sum())
            rows = [("simulate_optimal (all stages)", t_full, None)]
            t_build, qp = best(lambda: programs(cell, rate), args.repeat)
            rows.append(("  build the programs (vectorised)", t_build, None))
            t_warm, (zw, _, st, _) = best(lambda: _solve_daqp(qp, warm=True), args.repeat)
            rows.append(("  daqp, warm start", t_warm, 0.0))
            t_cold, (zc, _, _, _) = best(lambda: _solve_daqp(qp, warm=False), args.repeat)
            rows.append(("  daqp, cold", t_cold, np.abs(qp.forces(zc) - qp.forces(zw)).max()))
            if rate == 100.0:
                k = min(args.clarabel_samples, n)
                sub = _slice(qp, k)
                t_cl, (zcl, _, stc, _) = best(lambda: _solve_clarabel(sub), 1)
                ok = (stc == 1) & (st[:k] == 1)
                d = np.abs(sub.forces(zcl)[ok] - qp.forces(zw)[:k][ok]).max()
                rows.append((f"  clarabel, pyramid ({k} QPs)", t_cl * n / k, d))
                qpx = _slice(programs(cell, rate, cone="exact"), k)
                t_cx, (zx, _, _, _) = best(lambda: _solve_clarabel(qpx), 1)
                # a different program (the exact cone is larger than the pyramid): |dF| is the pyramid's effect
                rows.append((f"  clarabel, exact cone ({k} QPs)", t_cx * n / k, np.abs(qpx.forces(zx) - qp.forces(zw)[:k]).max()))
            for stage, t, d in rows:
                ds = "" if d is None else f"{d:.2e}"
                print(f"{cell.name:38s} {rate:6.0f} {n:6d} {stage:34s} {t:9.4f} {1e6 * t / n:7.1f} {ds:>20s}")
                res["rows"].append({"cell": cell.name, "rate_Hz": rate, "qps": n, "stage": stage.strip(), "time_s": t,
                                    "us_per_qp": 1e6 * t / n, "max_dF_vs_daqp_N": d, "samples_with_active_limits": active})
            print(f"{'':38s} {'':6s} {'':6s} samples with an active limit: {active} of {n}")
    # the check itself (min-norm and optimal), on the paper's move at 100 Hz
    c = load_cell(ROOT / "cells" / "paper-2009-limits.toml")
    for dist in ("min-norm", "optimal"):
        t, _ = best(lambda: check_cell(c, distribution=dist), args.repeat)
        print(f"{'check_cell ' + dist:38s} {100:6.0f} {c.move.samples:6d} {'simulate + check + refinement':34s} {t:9.4f}")
        res["rows"].append({"cell": c.name, "rate_Hz": 100.0, "stage": f"check_cell {dist}", "time_s": t})
    share = daqp_share(c, args.repeat)
    print(f"{'check_cell optimal: DAQP share':38s} {100:6.0f} {c.move.samples:6d} "
          f"check {share['check_s']:.4f} s, of it in daqp.solve {share['in_daqp_s']:.4f} s ({100 * share['share']:.1f} %) over "
          f"{share['programs']} programs; anchor: a bare daqp.solve loop on the same programs {share['bare_s']:.4f} s")
    res["daqp_share"] = share
    if args.json:
        args.json.write_text(json.dumps(res, indent=1))


def daqp_share(cell, repeat: int) -> dict:
    """How much of ``check_cell(cell, distribution="optimal")`` is DAQP's own solve.

    Every daqp.solve call the check makes (the move's samples and the refinement between
    them) is timed and its programs kept; the anchor is a bare loop of daqp.solve over
    exactly those programs, timed in the same run (best of ``repeat``)."""
    import time

    import daqp

    real = daqp.solve
    calls, spent = [], [0.0]

    def timed_solve(*a, **kw):
        t0 = time.perf_counter()
        out = real(*a, **kw)
        spent[0] += time.perf_counter() - t0
        calls.append((a, kw))
        return out

    best_check, best_in = np.inf, np.inf
    for _ in range(repeat):
        calls.clear()
        spent[0] = 0.0
        daqp.solve = timed_solve
        try:
            t0 = time.perf_counter()
            check_cell(cell, distribution="optimal")
            total = time.perf_counter() - t0
        finally:
            daqp.solve = real
        if total < best_check:
            best_check, best_in = total, spent[0]
    programs = list(calls)

    def bare():
        for a, kw in programs:
            real(*a, **kw)

    t_bare, _ = best(bare, repeat)
    return {"check_s": best_check, "in_daqp_s": best_in, "share": best_in / best_check, "programs": len(programs), "bare_s": t_bare}


def _slice(qp, k):
    import dataclasses

    return dataclasses.replace(qp, H=qp.H[:k], f=qp.f[:k], A=qp.A[:k], b=qp.b[:k], rownorm=qp.rownorm[:k], F0=qp.F0[:k],
                               scale=qp.scale[:k], soc_c=qp.soc_c[:k], G=qp.G[:k], d=qp.d[:k], M=qp.M[:k], e=qp.e[:k])


if __name__ == "__main__":
    main()
