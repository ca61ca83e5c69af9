"""``wingalign servo``: simulate the move through the servo drives, with faults and a supervisor."""
from __future__ import annotations

import contextlib
import math

from pathlib import Path
from typing import List, Optional

import typer

from wingalign.cli.common import figures_beside, out_path, step_progress, CellArg, DurationOpt, ForceOpt, JsonOpt, app, console, err_console, esc, fail, finish, handles_input_errors, load_cell_arg

#: bounds on the servo work (refused with the option's name, before any work)
MAX_MONTE_CARLO = 100_000
MAX_SUBSTEPS = 64
#: axis-steps (periods x substeps x positioners x runs) above which a command is refused: about an hour at ~3e6 axis-steps/s
MAX_SERVO_WORK = 1e10
#: recorded bytes per servo period and positioner (about 30 float64 per axis)
SERVO_BYTES_PER_TICK_POSITIONER = 3 * 30 * 8 * 2

__all__ = ["servo_cmd", "print_servo"]


def _t(v):
    return "-" if v is None else f"{v:.3f} s"


def print_servo(run) -> None:
    """Rich summary: per-axis peaks, then the supervisor's story."""
    from rich.table import Table

    s = run.summary()
    cell = run.cell
    tab = Table(title=f"{esc(cell.name)}: servo simulation, {s['duration_s']:g} s at {s['period_s'] * 1e3:g} ms ({'feed-forward on' if s['feedforward'] else 'no feed-forward'})")
    for col in ("axis", "peak following error (µm)", "peak torque (N mm)", "kp (1/s)", "kv (N s/m)", "ki (N/m)"):
        tab.add_column(col, justify="right")
    for i, name in enumerate(cell.names):
        for k, a in enumerate("xyz"):
            key = f"{name}.{a}"
            g = s["gains"][key]
            tab.add_row(esc(key), f"{s['max_following_error_per_axis'][key] * 1e6:.3f}", f"{s['max_torque'][key] * 1e3:.3f}", f"{g['kp_1_s']:.4g}", f"{g['kv_N_s_m']:.4g}", f"{g['ki_N_m']:.4g}")
    console.print(tab)
    lim = s["limits"]
    console.print(f"peak following error {s['max_following_error'] * 1e6:.3f} µm ({s['max_following_error_axis']} at {s['max_following_error_time']:.3f} s; limit {lim['max_following_error_m'] * 1e6:g} µm)", highlight=False)
    console.print(f"peak internal force {s['max_internal_force']:.4g} N (at {s['max_internal_force_time']:.3f} s; limit {lim['max_internal_force_N']:g} N)", highlight=False)
    console.print(f"peak wing pose error {s['max_pose_error'] * 1e6:.3f} µm; contact forces within {s['max_contact_force_deviation_N']:.3g} N of the inverse dynamics", highlight=False)
    console.print(f"torque saturation: {s['torque_saturation']} ({s['saturated_samples']} saturated axis-samples)", highlight=False)
    if s["faults"]:
        console.print("faults: " + ", ".join(f["spec"] for f in s["faults"]), highlight=False)
    if s["detected_at"] is None:
        console.print("supervisor: no limit crossed, the cell ran to the end" + ("" if s["supervisor"] else " (supervisor off)"), highlight=False)
    else:
        console.print(
            f"supervisor: [bold]{s['detection_reason']}[/] ({s['detection_target']}): fault {_t(s['fault_at'])} -> detected {_t(s['detected_at'])} -> stopped {_t(s['stopped_at'])}"
            + (f" ({s['stopped_by']})" if s["stopped_by"] else ""),
            highlight=False,
        )
    cup = s["cup_check"]
    if not cup["checked"]:
        console.print(f"cups: {cup.get('note', 'unchecked')}", highlight=False)
    elif cup["broken"]:
        fb = cup["first_break"]
        console.print(f"[bold red]cup limit broken[/]: {fb['positioner']} {fb['condition']} at {fb['time_s']:.3f} s", highlight=False)
    else:
        console.print("cups: every cup limit held", highlight=False)


def print_monte_carlo(mc) -> None:
    from rich.table import Table

    s = mc.summary()
    tab = Table(title=f"{mc.runs} Monte Carlo runs")
    for col in ("quantity", "mean", "p50", "p95", "max"):
        tab.add_column(col, justify="right")
    for label, key, scale in (("peak following error (µm)", "max_following_error_m", 1e6), ("peak internal force (N)", "max_internal_force_N", 1.0)):
        d = s[key]
        tab.add_row(label, *(f"{d[q] * scale:.4g}" for q in ("mean", "p50", "p95", "max")))
    console.print(tab)
    console.print(f"runs stopped by the supervisor: {s['runs_stopped_by_supervisor']} {s['stop_reasons'] or ''}; runs with a cup limit broken: {s['runs_with_cup_limit_broken']}", highlight=False)


@app.command("servo")
@handles_input_errors
def servo_cmd(
    cell: Optional[Path] = CellArg,
    out: Path = typer.Option(Path("out/servo"), "--out", "-o", parser=out_path, help="Results folder (written atomically)."),
    fault: List[str] = typer.Option([], "--fault", "-f", help="Fault, repeatable: P2.z:stall@5s, P1.x:lag=0.5mm, P3.y:offset=0.2mm, P1:release@8s, estop@12s."),
    monte_carlo: int = typer.Option(0, "--monte-carlo", help="Also run N simulations with random gains, encoder offsets and friction."),
    duration: Optional[str] = DurationOpt,
    feedforward: Optional[bool] = typer.Option(None, "--feedforward/--no-feedforward", help="Velocity and torque feed-forward (default: the cell's servo.feedforward)."),
    supervisor: bool = typer.Option(True, "--supervisor/--no-supervisor", help="Following-error, internal-force and vacuum supervision."),
    substeps: int = typer.Option(2, help="Integrator steps per servo period."),
    tail: float = typer.Option(0.0, help="Seconds simulated after the move's end."),
    seed: int = typer.Option(0, help="Seed of the e-stop brake order and of the Monte Carlo draws."),
    gain_spread: float = typer.Option(0.3, help="Monte Carlo: gains scaled by U[1-s, 1+s]."),
    offset_spread: float = typer.Option(5e-6, help="Monte Carlo: encoder offsets U[-s, s], m."),
    friction_spread: float = typer.Option(0.5, help="Monte Carlo: friction scaled by U[1-s, 1+s]."),
    figures: bool = typer.Option(True, help="Write servo.png, servo_errors.png, servo_torque.png (and monte_carlo.png)."),
    force: bool = ForceOpt,
    json_out: bool = JsonOpt,
):
    """Simulate the move through the 3N servo drives holding the wing on stiff contacts; with faults, a supervisor, Monte Carlo."""
    from wingalign.model.budget import require_count, require_memory

    # the options first, before the servo's compiled kernel loads: a refusal stays fast
    require_count(monte_carlo, "--monte-carlo", MAX_MONTE_CARLO)
    require_count(substeps, "--substeps", MAX_SUBSTEPS, minimum=1)
    if not math.isfinite(tail) or not 0 <= tail <= 3600:
        fail(f"--tail = {tail!r}: must be between 0 and 3600 seconds")
    for opt, v, hi in (("--gain-spread", gain_spread, 1.0), ("--friction-spread", friction_spread, 1.0), ("--offset-spread", offset_spread, math.inf)):
        if not (0 <= v < hi):
            fail(f"{opt} = {v!r}: must be in [0, {hi:g})" + ("" if hi < math.inf else " m"))
    figures_beside(figures)
    import numpy as np

    from wingalign.servo import api as S
    from wingalign.check.verdict import combine, from_servo
    from wingalign.cli.runs import apply_move_options
    from wingalign.io.results import claim

    claim(out, force=force)
    c = load_cell_arg(cell)
    c = apply_move_options(c, duration=duration)
    if figures:
        from wingalign.report import worker
        from wingalign.report.servo_plots import servo_figure_prepare

        worker.prepare(servo_figure_prepare(c.names))  # the figures' axes, made by the drawing process (if one runs) beside the servo run
    ticks = (c.move.duration + tail) / c.servo.period + 1
    require_memory(ticks * c.n * SERVO_BYTES_PER_TICK_POSITIONER, f"a servo run of {ticks:.4g} periods x {c.n} positioners",
                   "--duration or --tail (or the cell's servo.period)")
    work = ticks * substeps * c.n * max(monte_carlo, 1)
    if work > MAX_SERVO_WORK:
        fail(f"--monte-carlo {monte_carlo} x {ticks:.4g} periods x --substeps {substeps} x {c.n} positioners = {work:.3g} axis-steps, "
             f"more than {MAX_SERVO_WORK:.0e} (hours of computing): reduce --monte-carlo, --substeps or --duration")
    opts = dict(feedforward=feedforward, substeps=substeps, tail=tail, seed=seed, supervisor=supervisor)
    inp = S.build_inputs(c, fault, **opts)  # parses the faults first: a bad one exits 2 before any work
    with step_progress("servo") as tell, _refuse_divergence(c, fault):
        tell(f"{ticks:.0f} servo periods x {c.n} positioners")
        run = S.run_inputs(inp)
    mc = None
    if monte_carlo > 0:
        from rich.progress import BarColumn, MofNCompleteColumn, Progress, TextColumn, TimeElapsedColumn, TimeRemainingColumn

        with Progress(TextColumn("Monte Carlo"), BarColumn(), MofNCompleteColumn(), TimeElapsedColumn(), TimeRemainingColumn(), console=err_console,
                      transient=True, disable=not err_console.is_terminal) as prog:
            task = prog.add_task("runs", total=monte_carlo)
            with _refuse_divergence(c, fault):
                mc = S.monte_carlo(
                    c, monte_carlo, fault, gain_spread=gain_spread, offset_spread=offset_spread, friction_spread=friction_spread,
                    progress=lambda done, total: prog.update(task, completed=done), plan=(inp.plan_run, inp.plan_run_nofriction), **opts,
                )
    verdict = combine(from_servo(run.summary(), mc.summary() if mc is not None else None))
    S.write_servo(run, out, figures=figures, monte_carlo=mc, verdict=verdict.to_dict(), force=force)
    if not json_out:
        print_servo(run)
        if mc is not None:
            print_monte_carlo(mc)
        console.print(f"wrote {esc(str(out))}/", highlight=False)
    finish(verdict, {"out": str(out), "summary": run.summary(), "monte_carlo": mc.summary() if mc is not None else None} if json_out else None)


@contextlib.contextmanager
def _refuse_divergence(c, faults):
    """A servo run whose state became non-finite has no result: a refusal (exit 2, nothing
    written), never a verdict. Releasing every cup leaves the wing on contacts the model cannot hold."""
    from wingalign.servo.api import ServoDiverged

    try:
        yield
    except ServoDiverged as exc:
        released = {f.split(":", 1)[0] for f in (faults or []) if ":release@" in f}
        why = (f"; every cup is released ({', '.join('--fault ' + f for f in faults if ':release@' in f)}): nothing holds the wing"
               if released >= set(c.names) else "")
        advice = "" if why else "; reduce the cell's servo.period or gains, or add --substeps"
        fail(f"the servo simulation of {c.name!r} diverged at t = {exc.t:g} s (non-finite state){why}; nothing was judged or written{advice}")
