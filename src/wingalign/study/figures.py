"""Figures of a study (matplotlib, Agg): histograms of the kept quantities and the
probability of tolerance against iterations. Every user-supplied name (cell, positioner,
swept key) goes through :func:`mathtext_escape` so that ``$`` or ``_`` in it is drawn as
written, never read as mathtext."""
from __future__ import annotations

from pathlib import Path

import numpy as np

__all__ = ["mathtext_escape", "histograms", "tolerance_figure", "sweep_figure", "write_figures"]

_HISTS = (("final_deviation_m", "final deviation (true posture)", 1e3, "mm"),
          ("peak_internal_force_N", "peak internal force", 1.0, "N"),
          ("min_cup_margin", "minimum cup margin", 1.0, "N"),
          ("iterations", "correcting moves", 1.0, ""),
          ("max_following_error_m", "largest following error", 1e3, "mm"))


def mathtext_escape(text) -> str:
    """``text`` safe for a matplotlib label: ``$`` escaped (no mathtext), ``\\`` doubled."""
    return str(text).replace("\\", "\\\\").replace("$", r"\$")


def _plt():
    import matplotlib

    matplotlib.use("Agg", force=True)
    import matplotlib.pyplot as plt

    return plt


def histograms(table: dict, title: str, path: Path, tolerance: float | None = None) -> None:
    """One panel per kept quantity, plus the largest peak torque of each axis."""
    plt = _plt()
    torque_cols = sorted(c for c in table if c.startswith("peak_torque_"))
    from wingalign.model.display import DISPLAY_UNITS

    tu, tf = DISPLAY_UNITS["N*m"]  # the motor torque's display unit (N mm, the paper's and the report's)
    panels = [p for p in _HISTS if p[0] in table] + ([("__torque__", "peak motor torque, each axis", tf, tu)] if torque_cols else [])
    cols = 3
    rows = int(np.ceil(len(panels) / cols))
    fig, axes = plt.subplots(rows, cols, figsize=(4.2 * cols, 3.2 * rows), squeeze=False)
    for ax, (key, label, scale, unit) in zip(axes.ravel(), panels):
        if key == "__torque__":
            names = [mathtext_escape(c.removeprefix("peak_torque_").removesuffix("_Nm")) for c in torque_cols]
            data = [np.asarray(table[c], float) * scale for c in torque_cols]
            ax.boxplot([d[np.isfinite(d)] for d in data])
            ax.set_xticks(np.arange(1, len(names) + 1), names)
            ax.tick_params(axis="x", labelrotation=90, labelsize=7)
        else:
            x = np.asarray(table[key], float) * scale
            x = x[np.isfinite(x)]
            if x.size:
                discrete = key == "iterations"
                bins = np.arange(x.min() - 0.5, x.max() + 1.5) if discrete else min(50, max(5, int(np.sqrt(x.size))))
                ax.hist(x, bins=bins, color="C0")
            else:
                ax.text(0.5, 0.5, "no values", ha="center", va="center", transform=ax.transAxes)
            if key == "final_deviation_m" and tolerance is not None:
                ax.axvline(tolerance * 1e3, color="C3", ls="--", label="tolerance")
                ax.legend(fontsize=7)
        ax.set_title(label, fontsize=9)
        ax.set_xlabel(unit, fontsize=8)
    for ax in axes.ravel()[len(panels):]:
        ax.set_visible(False)
    fig.suptitle(mathtext_escape(title))
    fig.tight_layout()
    fig.savefig(path, dpi=110)
    plt.close(fig)


def tolerance_figure(summary: dict, title: str, path: Path) -> None:
    """P(in tolerance after k moves) with its confidence interval, k = 1, 2, 3..."""
    plt = _plt()
    tp = summary["tolerance_probability"]
    k = np.array([p["iterations"] for p in tp])
    p = np.array([p["probability"] for p in tp])
    lo = np.array([q["ci_low"] for q in tp])
    hi = np.array([q["ci_high"] for q in tp])
    fig, ax = plt.subplots(figsize=(5, 3.5))
    ax.errorbar(k, p, yerr=[np.maximum(p - lo, 0), np.maximum(hi - p, 0)], marker="o", capsize=4)
    ax.set_xticks(k)
    ax.set_ylim(-0.02, 1.02)
    ax.set_xlabel("correcting moves")
    ax.set_ylabel("P(in tolerance)")
    ax.set_title(mathtext_escape(f"{title} ({summary['runs']} runs, {int(summary['confidence'] * 100)} % Wilson interval)"), fontsize=9)
    ax.grid(alpha=0.3)
    fig.tight_layout()
    fig.savefig(path, dpi=110)
    plt.close(fig)


def sweep_figure(points: list, keys: list, title: str, path: Path) -> None:
    """P(in tolerance after 1 and after the most moves) against the first swept key
    (one line per value of the second key, if any)."""
    plt = _plt()
    fig, axes = plt.subplots(1, 2, figsize=(10, 3.6))
    k0 = keys[0]
    groups = {}
    for pt in points:
        label = "" if len(keys) == 1 else f"{keys[1]} = {pt['values'][keys[1]]:g}"
        groups.setdefault(label, []).append(pt)
    for ax, which in zip(axes, (0, -1)):
        for label, pts in groups.items():
            pts = sorted(pts, key=lambda q: q["values"][k0])
            x = [q["values"][k0] for q in pts]
            tp = [q["summary"]["tolerance_probability"][which] for q in pts]
            y = np.array([t["probability"] for t in tp])
            lo = np.array([t["ci_low"] for t in tp])
            hi = np.array([t["ci_high"] for t in tp])
            ax.errorbar(x, y, yerr=[np.maximum(y - lo, 0), np.maximum(hi - y, 0)], marker="o", capsize=3, label=mathtext_escape(label) or None)
        moves = points[0]["summary"]["tolerance_probability"][which]["iterations"]
        ax.set_title(f"P(in tolerance) after {moves} move{'s' if moves > 1 else ''}", fontsize=9)
        ax.set_xlabel(mathtext_escape(f"{k0} (SI)"))
        ax.set_ylim(-0.02, 1.02)
        ax.grid(alpha=0.3)
        if len(groups) > 1:
            ax.legend(fontsize=7)
    fig.suptitle(mathtext_escape(title))
    fig.tight_layout()
    fig.savefig(path, dpi=110)
    plt.close(fig)


def write_figures(folder: Path, table: dict, summary: dict, title: str, tolerance: float) -> list[str]:
    """histograms.png and tolerance.png into ``folder``; returns the file names."""
    histograms(table, title, folder / "histograms.png", tolerance)
    tolerance_figure(summary, title, folder / "tolerance.png")
    return ["histograms.png", "tolerance.png"]
