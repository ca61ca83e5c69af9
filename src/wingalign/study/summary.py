"""Statistics of a study: tolerance probabilities with confidence intervals, quantiles,
the worst runs. Input: the runs' table (dict of equal-length columns, see
:mod:`wingalign.study.runner`)."""
from __future__ import annotations

import math

import numpy as np
from scipy.stats import norm

__all__ = ["wilson", "summarize", "decisions", "headline", "QUANTILES", "KEPT"]

QUANTILES = (0.0, 0.05, 0.25, 0.5, 0.75, 0.95, 0.99, 1.0)
#: the numeric columns whose quantiles are reported (plus every peak_torque_* column)
KEPT = ("iterations", "measurements", "final_deviation_m", "measured_deviation_m", "tolerance_floor_m", "peak_internal_force_N", "min_cup_margin", "max_following_error_m")


def wilson(k: int, n: int, confidence: float = 0.95) -> tuple[float, float]:
    """Wilson score interval of a binomial proportion k / n (n > 0)."""
    if n <= 0:
        return (math.nan, math.nan)
    z = float(norm.ppf(0.5 + confidence / 2))
    p = k / n
    den = 1 + z * z / n
    c = (p + z * z / (2 * n)) / den
    h = z * math.sqrt(p * (1 - p) / n + z * z / (4 * n * n)) / den
    return (max(0.0, c - h), min(1.0, c + h))


def _quantiles(x) -> dict | None:
    x = np.asarray(x, float)
    x = x[np.isfinite(x)]
    if x.size == 0:
        return None
    return {f"q{int(round(q * 100)):02d}": float(np.quantile(x, q)) for q in QUANTILES} | {"mean": float(x.mean()), "std": float(x.std(ddof=1)) if x.size > 1 else 0.0, "count": int(x.size)}


def _rate(k: int, n: int, confidence: float) -> dict:
    lo, hi = wilson(k, n, confidence)
    return {"runs": int(k), "of": int(n), "probability": k / n if n else math.nan, "ci_low": lo, "ci_high": hi}


def decisions(table: dict, confidence: float = 0.95) -> dict:
    """What the sessions concluded against where the wings truly are, with Wilson intervals.

    shown: runs that ended shown in tolerance (``in_tolerance``); truly: runs whose wing is
    truly within the tolerance at the end (``true_in_tolerance``); false_accepts: shown in
    but truly out, as a fraction of all runs and of the runs shown in; false_rejects: truly
    in but not shown, of all runs and of the truly-in runs; refused: runs the session
    refused because the tolerance cannot be shown (``outcome`` "refused": the tolerance
    below the run's ``tolerance_floor_m``), and tolerance_floor_m: the median floor (m;
    None without the column). moves_per_run, measurements_per_run: means (tracker uses:
    every measurement of the session)."""
    n = len(table["index"])
    shown = np.asarray(table["in_tolerance"], bool)
    truly = np.asarray(table.get("true_in_tolerance", [False] * n), bool)
    fa, fr = int((shown & ~truly).sum()), int((~shown & truly).sum())
    meas = np.asarray(table.get("measurements", [0] * n), float)
    refused = int(sum(1 for o in table.get("outcome", [""] * n) if o == "refused"))
    floors = np.asarray(table.get("tolerance_floor_m", [math.nan] * n), float)
    return {
        "shown_in_tolerance": _rate(int(shown.sum()), n, confidence),
        "truly_in_tolerance": _rate(int(truly.sum()), n, confidence),
        "false_accepts": _rate(fa, n, confidence),
        "false_accepts_of_shown": _rate(fa, int(shown.sum()), confidence),
        "false_rejects": _rate(fr, n, confidence),
        "false_rejects_of_truly_in": _rate(fr, int(truly.sum()), confidence),
        "moves_per_run": float(np.mean(np.asarray(table["iterations"], float))) if n else math.nan,
        "measurements_per_run": float(np.mean(meas)) if n else math.nan,
        "refused": _rate(refused, n, confidence),
        "tolerance_floor_m": float(np.nanmedian(floors)) if np.isfinite(floors).any() else None,
    }


def headline(d: dict) -> str:
    """The one line a study prints: shown vs truly in tolerance, false accepts and rejects."""
    def pct(r):
        return f"{100 * r['probability']:.1f} % [{100 * r['ci_low']:.1f}, {100 * r['ci_high']:.1f}]"

    line = (f"shown in tolerance {pct(d['shown_in_tolerance'])}; truly in tolerance {pct(d['truly_in_tolerance'])}; "
            f"false accepts {d['false_accepts']['runs']} ({pct(d['false_accepts'])}); false rejects "
            f"{d['false_rejects']['runs']} ({pct(d['false_rejects'])}); per run {d['moves_per_run']:.2f} moves, "
            f"{d['measurements_per_run']:.2f} tracker uses")
    ref, fl = d.get("refused"), d.get("tolerance_floor_m")
    if ref and ref["runs"]:
        at = f" (floor {fl * 1e3:.4f} mm)" if fl is not None else ""
        line += f"; refused {ref['runs']} of {ref['of']}: the tolerance cannot be shown{at}"
    return line


def summarize(table: dict, *, max_iterations: int, worst: int = 10, confidence: float = 0.95) -> dict:
    """study.json's content: P(shown in tolerance after k moves) for k = 1..max with
    Wilson intervals, the decisions against the truth (:func:`decisions`), quantiles of
    every kept quantity, stop reasons, the worst runs."""
    n = len(table["index"])
    ok = np.asarray(table["in_tolerance"], bool)
    it = np.asarray(table["iterations"], float)
    prob = []
    for k in range(1, max(max_iterations, 3) + 1):
        hits = int((ok & (it <= k)).sum())
        lo, hi = wilson(hits, n, confidence)
        prob.append({"iterations": k, "runs_in_tolerance": hits, "probability": hits / n if n else math.nan, "ci_low": lo, "ci_high": hi})
    cols = [c for c in KEPT if c in table] + sorted(c for c in table if c.startswith("peak_torque_"))
    reasons = {}
    for r, s in zip(table["stop_reason"], table["stopped"]):
        if s:
            reasons[str(r)] = reasons.get(str(r), 0) + 1
    dev = np.asarray(table["final_deviation_m"], float)
    # worst: not in tolerance first (most iterations), then the largest final deviation
    key = sorted(range(n), key=lambda i: (bool(ok[i]), -it[i], -np.nan_to_num(dev[i], nan=np.inf)))
    worst_runs = [{"index": int(table["index"][i]), "seed": int(table["seed"][i]), "cell_seed": int(table["cell_seed"][i]),
                   "in_tolerance": bool(ok[i]), "iterations": int(it[i]), "final_deviation_m": _f(dev[i]),
                   "stopped": bool(table["stopped"][i]), "stop_reason": table["stop_reason"][i], "error": table["error"][i]}
                  for i in key[:worst]]
    return {
        "runs": n,
        "confidence": confidence,
        "interval": "Wilson score",
        "tolerance_probability": prob,
        "decisions": decisions(table, confidence),
        "quantiles": {c: _quantiles(table[c]) for c in cols},
        "stopped_runs": int(np.asarray(table["stopped"], bool).sum()),
        "stop_reasons": reasons,
        "errors": int(sum(1 for e in table["error"] if e)),
        "worst_runs": worst_runs,
        "redo": "wingalign study CELL --seed SEED --only INDEX redoes one run alone",
    }


def _f(x):
    return None if not np.isfinite(x) else float(x)
