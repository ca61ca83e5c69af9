"""Static figures (matplotlib, Agg): the paper's Fig. 4 (displacements) and Fig. 5 (torques).

Never imported by the math modules.
"""
from __future__ import annotations

from pathlib import Path

import numpy as np

__all__ = ["axis_grid", "displacement_figure", "torque_figure"]


def _mpl():
    import matplotlib

    matplotlib.use("Agg", force=True)
    import matplotlib.pyplot as plt

    return plt


def axis_grid(t, values, names, *, title: str, ylabel: str, path: Path, limits=None, color="C0"):
    """An N x 3 grid (positioner rows, axis columns) of time series.

    t: (T,) s. values: (T, N, 3) in display units. limits: optional (N, 3, 2) lines to
    draw (NaN = none).
    """
    plt = _mpl()
    T, N, _ = values.shape
    fig, axs = plt.subplots(N, 3, figsize=(11, 2.3 * N + 0.8), sharex=True, squeeze=False)
    for i in range(N):
        for k, ax_name in enumerate("xyz"):
            ax = axs[i, k]
            ax.plot(t, values[:, i, k], color=color, lw=1.4)
            if limits is not None:
                for b in limits[i, k]:
                    if np.isfinite(b):
                        ax.axhline(b, color="C3", ls="--", lw=1)
            ax.set_title(f"{names[i]} {ax_name} axis", fontsize=9)
            ax.grid(True, alpha=0.3)
            if k == 0:
                ax.set_ylabel(ylabel, fontsize=8)
            if i == N - 1:
                ax.set_xlabel("time (s)", fontsize=8)
            ax.tick_params(labelsize=7)
    fig.suptitle(title)
    fig.tight_layout()
    fig.savefig(path, dpi=110)
    plt.close(fig)


def displacement_figure(run, path: Path) -> None:
    """Joint displacements S(t) in mm, like the paper's Fig. 4."""
    axis_grid(
        run.t,
        run.displacement * 1e3,
        run.cell.names,
        title=f"{run.cell.name}: joint displacement from the start",
        ylabel="displacement (mm)",
        path=path,
    )


def torque_figure(run, path: Path) -> None:
    """Motor torques in N mm, like the paper's Fig. 5."""
    limits = None
    mt = run.cell.limits.max_torque
    if np.isfinite(mt).any():
        limits = np.stack([-mt, mt], axis=-1) * 1e3
    axis_grid(
        run.t,
        run.torque * 1e3,
        run.cell.names,
        title=f"{run.cell.name}: motor torque ({run.distribution} distribution)",
        ylabel="torque (N mm)",
        path=path,
        limits=limits,
        color="C1",
    )
