"""Benchmark of the metrology fits (issue 3 targets: a 50-point fit < 1 ms; the
covariance by Monte Carlo with 10,000 samples < 1 s, vectorised).

Run:  .venv/bin/python benchmarks/bench_metrology.py

Every figure is the median (and minimum) of repeated calls in one process, after a
warm-up call. The machine's cores may be shared with other work: the minimum is the
better estimate of the cost, the median of what a user sees.

Measured, for 50 points around the paper's start posture with 25 um noise:
  * the closed-form fit (weighted Kabsch: solve_rigid with per-point weights);
  * the per-axis weighted fit (Kabsch start + Levenberg-Marquardt on SO(3) x R^3);
  * a locked fit (z and theta held);
  * the whole measurement (fit_points: fit, residuals, analytic covariance, outlier
    scores), with and without per-axis sigmas;
  * the Monte Carlo covariance, 10,000 samples: isotropic (batched Kabsch), per-axis
    and locked (batched Gauss-Newton on the weighted point moments, O(samples) per
    iteration).
"""
from __future__ import annotations

import sys
from pathlib import Path

import numpy as np

from wingalign.metrology import fit as m
from wingalign.core.rotations import euler313_to_matrix

sys.path.insert(0, str(Path(__file__).resolve().parent))  # this folder: the shared _timing module
from _timing import timeit  # noqa: E402

U0 = np.array([0.050, 0.060, -0.035, 0.025, -0.022, 0.005])


def row(label, med, mn, target=None):
    unit, k = ("ms", 1e3)
    t = "" if target is None else f"   target < {target * k:g} {unit}: {'ok' if mn < target else 'MISSED'}"
    print(f"  {label:<58s} median {med * k:9.3f} {unit}   min {mn * k:9.3f} {unit}{t}")


def main() -> None:
    rng = np.random.default_rng(1)
    K = 50
    P = np.column_stack([rng.uniform(-0.8, 0.8, K), rng.uniform(-2.0, 2.0, K), rng.uniform(1.0, 1.4, K)])
    R = euler313_to_matrix(U0[3:])
    names = [f"P{i}" for i in range(K)]
    sig_iso = np.full(K, 25e-6)
    sig_ax = rng.uniform(10e-6, 40e-6, (K, 3))
    Q = P @ R.T + U0[:3] + sig_ax * rng.standard_normal((K, 3))
    cov_iso, cov_ax = m.sigma_to_cov(sig_iso), m.sigma_to_cov(sig_ax)
    lock = {"z": U0[2], "theta": U0[4]}

    print(f"fit of {K} points (single fit)")
    row("solve_rigid, per-point weights (closed form)", *timeit(lambda: m.solve_rigid(P, Q, 1 / sig_iso**2), 300), 1e-3)
    row("solve_rigid, per-axis weights (Kabsch + LM)", *timeit(lambda: m.solve_rigid(P, Q, 1 / sig_ax**2), 200), 1e-3)
    row("solve_rigid, locked z, theta (LM)", *timeit(lambda: m.solve_rigid(P, Q, 1 / sig_ax**2, lock=lock), 200), 1e-3)
    row("fit_points, isotropic sigma (fit + covariance + outlier scores)", *timeit(lambda: m.fit_points(names, P, Q, cov_iso), 100))
    row("fit_points, per-axis sigmas", *timeit(lambda: m.fit_points(names, P, Q, cov_ax), 100))
    row("fit_points, no sigma (variance from residuals)", *timeit(lambda: m.fit_points(names, P, Q), 100))

    print("covariance by Monte Carlo, 10,000 samples (vectorised)")
    for label, cov, lk in (("isotropic (batched Kabsch)", cov_iso, None),
                           ("per-axis (batched moment Gauss-Newton)", cov_ax, None),
                           ("per-axis, locked z, theta (batched moment Gauss-Newton)", cov_ax, lock)):
        med, mn = timeit(lambda: m.monte_carlo_covariance(P, R, U0[:3], cov, samples=10000, lock=lk, rng=rng), 5)
        row(label, med, mn, 1.0)
    an = m.posture_covariance(P, R, U0[:3], 1 / sig_ax**2)
    mc = m.monte_carlo_covariance(P, R, U0[:3], cov_ax, samples=10000, rng=rng)
    s = np.sqrt(np.diag(an))
    print(f"  check: max |MC - analytic| / (s_i s_j) = {np.abs((mc - an) / np.outer(s, s)).max():.3f} (10,000 samples)")


if __name__ == "__main__":
    main()
