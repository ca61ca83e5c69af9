"""Figures of the servo simulation (matplotlib, Agg). Never imported by the math modules.

Lines are thinned to their min/max envelope per pixel column and the grids have fixed
margins, as in :mod:`wingalign.report.plots`.
"""
from __future__ import annotations

from pathlib import Path

from wingalign.report.escape import mpl as _M

import numpy as np

from wingalign.report.plots import _mpl, axis_grids, draw_series, figure_grid, save
from wingalign.report.ticks import draw_ticks, null_ticks, place_axis_labels

__all__ = ["overview_figure", "overview_data", "overview_from", "servo_figure_calls", "servo_figure_prepare", "SERVO_DPI", "monte_carlo_figure"]


def _events(ax, events):
    for key, color, label in (("fault_at", "C3", "fault"), ("detected_at", "C1", "detected"), ("stopped_at", "C2", "stopped")):
        v = events.get(key)
        if v is not None:
            ax.axvline(v, color=color, ls=":", lw=1.2, label=label)


def overview_data(run) -> dict:
    """What :func:`overview_from` draws, as plain values: t (T,) s, following_error
    (T, N, 3) m, contact_force and plan_contact_force (T, N) N (magnitudes), internal_force
    (T,) N, pose_error (T,) m, state (T,), the limits, names, events and the title."""
    from wingalign.servo.supervisor import internal_force_limit

    cell = run.cell
    faults = ", ".join(f.spec for f in run.inputs.faults) or "no fault"
    ev = run.events
    return dict(t=run.t, names=list(cell.names), following_error=run.following_error, max_following_error=cell.servo.max_following_error,
                contact_force=np.linalg.norm(run.contact_force, axis=-1), plan_contact_force=np.linalg.norm(run.plan_contact_force(), axis=-1),
                internal_force=run.internal_force, internal_force_limit=internal_force_limit(cell), pose_error=run.pose_error,
                state=run.state, events={k: ev.get(k) for k in ("fault_at", "detected_at", "stopped_at")},
                title=f"{cell.name}: servo simulation ({faults}); stop: {ev['reason'] or 'none'}")


def overview_figure(run, path: Path) -> None:
    """Following errors, contact forces, internal force and pose error against time."""
    overview_from(overview_data(run), path)


def overview_from(d: dict, path: Path) -> None:
    """The overview figure of :func:`overview_data`'s values ``d``, written to ``path``."""
    t, names = d["t"], d["names"]
    fig, axs = figure_grid(4, 1, **_OVERVIEW_GRID)
    axs = axs[:, 0]
    ax = axs[0]
    fe = d["following_error"]
    for i, name in enumerate(names):
        for k, a in enumerate("xyz"):
            draw_series(ax, t, fe[:, i, k] * 1e6, lw=1, label=_M(f"{name}.{a}"))
    ax.axhline(d["max_following_error"] * 1e6, color="C3", ls="--", lw=1)
    ax.axhline(-d["max_following_error"] * 1e6, color="C3", ls="--", lw=1)
    lim = np.nanmax(np.abs(fe)) * 1e6
    ax.set_ylim(-1.3 * max(lim, 1e-3), 1.3 * max(lim, 1e-3))
    ax.set_ylabel("following error (µm)")
    ax.legend(ncol=9, fontsize=7, loc="upper left")
    ax = axs[1]
    fmag, plan = d["contact_force"], d["plan_contact_force"]
    for i, name in enumerate(names):
        draw_series(ax, t, fmag[:, i], lw=1.2, color=f"C{i}", label=_M(f"{name} |f|"))
        draw_series(ax, t, plan[:, i], lw=0.8, ls="--", color=f"C{i}", alpha=0.7)
    ax.set_ylabel("contact force (N)")
    ax.legend(fontsize=7, loc="upper left", title="dashed: inverse dynamics", title_fontsize=7)
    ax = axs[2]
    draw_series(ax, t, d["internal_force"], color="C4", lw=1.2, label="internal (null space)")
    ax.axhline(d["internal_force_limit"], color="C3", ls="--", lw=1, label="limit")
    ax.set_ylabel("internal force (N)")
    ax.legend(fontsize=7, loc="upper left")
    ax = axs[3]
    draw_series(ax, t, d["pose_error"] * 1e6, color="C5", lw=1.2)
    ax.set_ylabel("wing pose error (µm)")
    ax.set_xlabel("time (s)")
    stop = d["state"] > 0
    for a in axs:
        _events(a, d["events"])
        null_ticks(a)  # light ticks (report.ticks), drawn once the views are final
        place_axis_labels(a)
        draw_ticks(a, xlabels=a is axs[-1], fontsize=9)
        if stop.any():
            a.axvspan(t[np.argmax(stop)], t[-1], color="0.85", alpha=0.4, lw=0)
    fig.suptitle(_M(d["title"]))
    save(fig, path)


def _error_page(run, path: Path) -> dict:
    lim = run.cell.servo.max_following_error * 1e6
    return dict(values=run.following_error * 1e6, title=f"{run.cell.name}: following error (command - encoder)", ylabel="error (µm)", path=path,
                limits=np.broadcast_to(np.array([-lim, lim]), (run.cell.n, 3, 2)))


def _torque_page(run, path: Path) -> dict:
    cell, plan = run.cell, run.inputs.plan_run
    u = np.clip(np.round(run.path_time / run.inputs.period).astype(int), 0, len(plan.t) - 1)
    mt = cell.limits.max_torque
    return dict(values=run.torque * 1e3, title=f"{cell.name}: motor torque (dashed: inverse dynamics)", ylabel="torque (N mm)", path=path,
                limits=np.stack([-mt, mt], axis=-1) * 1e3, color="C1", reference=plan.torque[u] * 1e3)


#: the resolution of the servo figures, dots per inch
SERVO_DPI = 100
#: the overview's axes: 4 rows of one
_OVERVIEW_GRID = dict(row_height=2.55, dpi=SERVO_DPI)


def servo_figure_prepare(names) -> list:
    """The drawing calls that make servo.png's axes and servo_errors.png's and servo_torque.png's
    grid ahead (report.worker.prepare)."""
    return [("prepare_figure", (4, 1), dict(_OVERVIEW_GRID)), ("prepare_grid", (list(names), SERVO_DPI), {})]


def servo_figure_calls(run, folder: Path) -> list:
    """servo.png, servo_errors.png and servo_torque.png of ``run`` into ``folder`` as drawing
    calls of :mod:`wingalign.report.worker` (plain data)."""
    folder = Path(folder)
    pages = [_error_page(run, folder / "servo_errors.png"), _torque_page(run, folder / "servo_torque.png")]
    return [("servo_overview", (overview_data(run), folder / "servo.png"), {}),
            ("axis_grids", (run.t, list(run.cell.names), pages), {"dpi": SERVO_DPI})]


def monte_carlo_figure(mc, path: Path) -> None:
    """Histograms of the peak following error and peak internal force over the runs."""
    plt = _mpl()
    fe = mc.max_following_error.reshape(mc.runs, -1).max(1) * 1e6
    fi = mc.max_internal_force
    fig, axs = plt.subplots(1, 2, figsize=(11, 4))
    axs[0].hist(fe, bins=min(30, max(5, mc.runs // 3)), color="C0")
    axs[0].set_xlabel("peak following error (µm)")
    axs[1].hist(fi, bins=min(30, max(5, mc.runs // 3)), color="C4")
    axs[1].set_xlabel("peak internal force (N)")
    for a in axs:
        a.set_ylabel("runs")
        a.grid(True, alpha=0.3)
    st = mc.settings
    fig.suptitle(_M(f"{mc.cell.name}: {mc.runs} Monte Carlo runs (gains ±{st['gain_spread']:.0%}, offsets ±{st['offset_spread_m'] * 1e6:g} µm, friction ±{st['friction_spread']:.0%})"))
    fig.tight_layout()
    save(fig, path)
