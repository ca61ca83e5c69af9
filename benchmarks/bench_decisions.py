"""Benchmark of the session's decisions against the truth (issue 20: know when the wing is done).

Run:  .venv/bin/python benchmarks/bench_decisions.py [--runs 1000] [--workers 2] [--json FILE] [--only 0.06]

On ``cells/paper-2009-limits.toml`` with the default study (virtual tracker at 15 um +
6 um/m taken as 2 sigma, calibration errors 0.1 mm / 0.1 mrad, start within 2 mm / 1 mrad
of the target; ``--max-measurements`` 8), for each case

    tolerance 0.1 mm, within 2 correcting moves:  target >= 99 % shown, <= 3 tracker uses a run
    tolerance 0.06 mm, within 3 correcting moves: target >= 95 % shown, <= 5 tracker uses a run

(and false accepts, shown in tolerance but truly out of it from the virtual cell's true
posture, at most 1 % of the runs in both), it runs ``--runs`` runs (default 1000) of
``wingalign study`` (the whole session: measure, estimate, decide, plan, check, execute
through the servo model) on a Dask LocalCluster and prints, with Wilson 95 % intervals:
the share shown in tolerance within the moves, truly in tolerance, false accepts and
rejects, moves and tracker uses per run, the wall time and the load average (the machine
is shared). Exit 0 when every target holds, 1 otherwise.
"""
from __future__ import annotations

import argparse
import dataclasses
import json
import os
import sys
import time
from pathlib import Path

import numpy as np

REPO = Path(__file__).resolve().parents[1]
CASES = ({"tolerance": 1e-4, "moves": 2, "shown": 0.99, "uses": 3.0},
         {"tolerance": 6e-5, "moves": 3, "shown": 0.95, "uses": 5.0})
FALSE_ACCEPTS = 0.01


def _load() -> str:
    return f"load {os.getloadavg()[0]:.1f} on {os.cpu_count()} cores"


def run_case(cell, case: dict, runs: int, workers: int, scheduler: str, seed: int) -> dict:
    from wingalign.study import runner
    from wingalign.study.spec import StudySpec
    from wingalign.study.summary import decisions, wilson

    spec = dataclasses.replace(StudySpec(), tolerance=case["tolerance"], max_iterations=case["moves"])
    t0 = time.perf_counter()
    table = runner.run_study(cell, spec, seed, range(runs), scheduler=scheduler, workers=workers)
    wall = time.perf_counter() - t0
    d = decisions(table)
    shown = np.asarray(table["in_tolerance"], bool) & (np.asarray(table["iterations"]) <= case["moves"])
    k = int(shown.sum())
    lo, hi = wilson(k, runs)
    errors = sum(1 for e in table["error"] if e)
    out = {"tolerance_mm": case["tolerance"] * 1e3, "runs": runs, "within_moves": case["moves"],
           "shown_within_moves": {"runs": k, "probability": k / runs, "ci_low": lo, "ci_high": hi}, **d, "errors": errors,
           "wall_s": wall, "load": _load(),
           "stop_reasons": sorted({str(r)[:120] for r, s in zip(table["stop_reason"], table["stopped"]) if s})[:5]}
    out["targets"] = {"shown": k / runs >= case["shown"], "uses": d["measurements_per_run"] <= case["uses"],
                      "false_accepts": d["false_accepts"]["probability"] <= FALSE_ACCEPTS}
    return out


def linear_case(cell, case: dict, runs: int, seed: int) -> dict:
    """The same decisions (wingalign.session.decide, .estimate, .tolerance) on a linear model
    of the loop, no servo: the true posture delta x, each reading x + N(0, C1) (C1: the fit
    covariance of the study's points from the tracker's model at the target), each move
    x - m + N(0, (2 um)^2) per axis (the virtual cell's measured move error). Fast: a check
    of the rule itself with many runs."""
    from wingalign.core.rotations import euler313_to_matrix, rotvec_to_matrix
    from wingalign.metrology.conformity import point_jacobians
    from wingalign.session.decide import expected_covariance, step_after
    from wingalign.session.estimate import first, predict_move, update
    from wingalign.session.steps import Measured, Setup, judge_estimate
    from wingalign.session.tolerance import Tolerance
    from wingalign.study.draw import study_cell, tracker_station
    from wingalign.study.runner import _nominal_points
    from wingalign.study.spec import StudySpec
    from wingalign.study.summary import wilson
    from wingalign.virtual.tracker import TrackerSpec, points_in_cell

    spec = dataclasses.replace(StudySpec(), tolerance=case["tolerance"], max_iterations=case["moves"])
    c = study_cell(cell, spec)
    nom = _nominal_points(c, spec)
    target = np.asarray(c.move.target, float)
    setup = Setup(cell=c, nominal=nom, target=target, tolerance=Tolerance(spec.tolerance), max_iterations=spec.max_iterations,
                  max_measurements=spec.max_measurements)
    C1 = expected_covariance(setup, TrackerSpec(station=tracker_station(c, spec)).sigma(points_in_cell(nom.xyz, target)))
    R_t = euler313_to_matrix(target[3:])
    J = point_jacobians(nom.xyz @ R_t.T)

    @dataclasses.dataclass
    class _Fit:
        R: np.ndarray
        X: np.ndarray
        covariance: np.ndarray

    rng = np.random.default_rng(seed)
    shown = truly = fa = 0
    uses, moves = [], []
    for _ in range(runs):
        x = np.concatenate([rng.uniform(-1, 1, 3) * spec.start_half_range[:3], rng.uniform(-1, 1, 3) * spec.start_half_range[3:]])
        est, n, mv = None, 0, 0
        while True:
            z = x + rng.multivariate_normal(np.zeros(6), C1)
            fit = _Fit(rotvec_to_matrix(z[3:]) @ R_t, target[:3] + z[:3], C1)
            est = first(fit, target, "m") if est is None else update(est, fit, target, "m")
            n += 1
            meas = Measured(reading=None, fit=fit, deviation=judge_estimate(setup, est), posture=None, estimate=est)
            step = step_after(setup, meas, measurements=n, moves=mv)
            if step.action in ("done", "stop"):
                break
            if step.action == "move":
                x = x - est.mean + rng.normal(size=6) * 2e-6
                est = predict_move(est, est.mean, np.zeros(6), setup.move, "move")
                mv += 1
        ok = bool(np.linalg.norm(np.einsum("kij,j->ki", J, x), axis=1).max() <= spec.tolerance)
        s = step.action == "done" and mv <= case["moves"]
        shown, truly, fa = shown + s, truly + ok, fa + (s and not ok)
        uses.append(n)
        moves.append(mv)
    return {"tolerance_mm": case["tolerance"] * 1e3, "runs": runs, "shown": shown / runs, "shown_ci": wilson(shown, runs),
            "truly": truly / runs, "false_accepts": fa, "false_accepts_ci": wilson(fa, runs), "measurements_per_run": float(np.mean(uses)),
            "moves_per_run": float(np.mean(moves))}


def _pct(r: dict) -> str:
    return f"{100 * r['probability']:.1f} % [{100 * r['ci_low']:.1f}, {100 * r['ci_high']:.1f}]"


def main(argv=None) -> int:
    ap = argparse.ArgumentParser(description=__doc__.splitlines()[0])
    ap.add_argument("--runs", type=int, default=1000, help="runs per case (the issue asks for at least 1000)")
    ap.add_argument("--workers", type=int, default=os.cpu_count() or 1)
    ap.add_argument("--scheduler", default="local", help="local (a LocalCluster) or serial")
    ap.add_argument("--seed", type=int, default=0)
    ap.add_argument("--json", type=Path, default=None, help="write the figures to this file too")
    ap.add_argument("--linear", action="store_true", help="the linear model of the loop only (fast; see linear_case)")
    ap.add_argument("--only", type=float, default=None, help="run only the case of this tolerance, mm (0.1 or 0.06)")
    a = ap.parse_args(argv)
    from wingalign import load_cell

    cell = load_cell(REPO / "cells" / "paper-2009-limits.toml")
    results, ok = [], True
    for case in CASES:
        if a.only is not None and abs(case["tolerance"] * 1e3 - a.only) > 1e-9:
            continue
        if a.linear:
            r = linear_case(cell, case, a.runs, a.seed)
            results.append(r)
            ok &= r["shown"] >= case["shown"] and r["measurements_per_run"] <= case["uses"] and r["false_accepts"] <= FALSE_ACCEPTS * a.runs
            print(f"linear model, tolerance {r['tolerance_mm']:g} mm, {a.runs} runs: shown within {case['moves']} moves "
                  f"{100 * r['shown']:.1f} % [{100 * r['shown_ci'][0]:.1f}, {100 * r['shown_ci'][1]:.1f}], truly in "
                  f"{100 * r['truly']:.1f} %, false accepts {r['false_accepts']} [{100 * r['false_accepts_ci'][0]:.1f}, "
                  f"{100 * r['false_accepts_ci'][1]:.1f}] %, {r['moves_per_run']:.2f} moves, {r['measurements_per_run']:.2f} "
                  "tracker uses per run", flush=True)
            continue
        r = run_case(cell, case, a.runs, a.workers, a.scheduler, a.seed)
        results.append(r)
        ok &= all(r["targets"].values())
        print(f"tolerance {r['tolerance_mm']:g} mm, {a.runs} runs ({r['wall_s']:.0f} s, {r['load']}):", flush=True)
        print(f"  shown in tolerance within {case['moves']} moves {_pct(r['shown_within_moves'])} (target >= "
              f"{100 * case['shown']:g} %); truly in tolerance {_pct(r['truly_in_tolerance'])}")
        print(f"  false accepts {r['false_accepts']['runs']}: {_pct(r['false_accepts'])} of runs (target <= 1 %); "
              f"false rejects {r['false_rejects']['runs']}: {_pct(r['false_rejects'])}")
        print(f"  per run: {r['moves_per_run']:.2f} moves, {r['measurements_per_run']:.2f} tracker uses (target <= "
              f"{case['uses']:g}); errors {r['errors']}; targets {r['targets']}")
        for s in r["stop_reasons"]:
            print(f"  stopped: {s}")
    if a.json is not None:
        a.json.write_text(json.dumps(results, indent=1) + "\n", encoding="utf-8")
    print("every target met" if ok else "a target was missed")
    return 0 if ok else 1


if __name__ == "__main__":
    sys.exit(main())
