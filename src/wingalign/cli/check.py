"""``wingalign check``: is the planned move safe for the machine and the wing?

Exit 0 if every checked limit holds, 1 if any is broken (with ``--fastest``: 1 if no
duration meets them), 2 for bad input.
"""
from __future__ import annotations

import json
import math
from pathlib import Path
from typing import Optional

import typer

from wingalign.cli.common import CellArg, DurationOpt, PathOpt, RateOpt, app, console, fail, handles_input_errors, load_cell_arg
from wingalign.cli.runs import check_distribution, move_changes

__all__ = ["check_cmd", "print_check", "DISPLAY"]

#: quantity -> (display unit, factor from SI)
DISPLAY = {
    "stroke": ("mm", 1e3), "speed": ("mm/s", 1e3), "accel": ("mm/s²", 1e3), "force": ("N", 1.0), "torque": ("N m", 1.0),
    "rms_torque": ("N m", 1.0), "motor_speed": ("rpm", 60 / (2 * math.pi)), "hold": ("N", 1.0), "min_press": ("N", 1.0),
    "no_slip": ("N", 1.0), "qp_status": ("", 1.0),
}


def _fmt(x, q):
    if x is None or isinstance(x, str):
        return "—" if x is None else x
    unit, f = DISPLAY.get(q, ("", 1.0))
    return f"{x * f:.5g}"


def print_check(res, *, limit_rows: int | None = None) -> None:
    """The terminal report of a :class:`~wingalign.check.limits.CheckResult`: worst margins first."""
    rows = []
    for pos, axes in res.margins.items():
        for axis, qs in axes.items():
            for q, e in qs.items():
                rows.append((e["margin_pct"], pos, axis, q, e))
    rows.sort(key=lambda r: r[0])
    from rich.table import Table

    tab = Table(title=f"{res.cell}: check of the move ({res.distribution} distribution, {res.duration:.6g} s, {res.samples} samples)")
    for col in ("axis", "quantity", "value", "limit", "unit", "margin %", "t (s)"):
        tab.add_column(col, justify="left" if col in ("axis", "quantity", "unit") else "right", no_wrap=True)
    shown = rows if limit_rows is None else rows[:limit_rows]
    for m, pos, axis, q, e in shown:
        style = "bold red" if m < -1e-7 else ("yellow" if m < 10 else "green")
        tab.add_row(f"{pos}.{axis}", q, _fmt(e["value"], q), _fmt(e["limit"], q), DISPLAY[q][0], f"[{style}]{m:.4g}[/]",
                    "—" if e["time"] is None else f"{e['time']:.3f}")
    if rows:
        console.print(tab)
    if limit_rows is not None and len(rows) > limit_rows:
        console.print(f"({len(rows) - limit_rows} more rows: --all shows them)")
    for v in res.violations:
        if v["quantity"] == "qp_status":
            console.print(f"[bold red]the program failed[/] at t = {v['time']:.6g} s: {v['worst']}", soft_wrap=True)
    for n in res.notes:
        console.print(f"note: {n}", highlight=False, soft_wrap=True)
    if res.unchecked:
        groups = {}
        for u in res.unchecked:
            groups.setdefault(u["quantity"], set()).add(u["positioner"])
        txt = "; ".join(f"{q} ({', '.join(sorted(p))})" for q, p in groups.items())
        console.print(f"[dim]unchecked (no limit in the cell): {txt}[/]", highlight=False, soft_wrap=True)
    if res.feasible:
        console.print("[bold green]FEASIBLE[/]: every checked limit holds")
    else:
        console.print(f"[bold red]LIMITS BROKEN[/]: {len(res.violations)} limit(s)")


def _print_fastest(fr, cell_arg, distribution) -> None:
    if fr.status == "UNBOUNDED":
        console.print("fastest: no checked limit depends on the duration (set max_speed, max_accel, max_force, max_torque, ...)", soft_wrap=True)
        return
    if fr.status == "NO_DURATION":
        what = ", ".join(f"{v['positioner']} {v['axis']} {v['quantity']}" for v in fr.broken_at_rest[:5])
        console.print(f"[bold red]fastest: no duration meets the limits[/]: broken even at standstill: {what}", highlight=False, soft_wrap=True)
        from wingalign.check.limits import FORCE_QUANTITIES

        if distribution == "min-norm" and any(v["quantity"] in FORCE_QUANTITIES for v in fr.broken_at_rest):
            console.print("the internal forces may save it: try --distribution optimal", soft_wrap=True)
        return
    t = fr.tightest
    console.print(f"[bold]fastest duration: {fr.duration:.6f} s[/] (root {fr.exact:.10g} s; binding: {t['positioner']} {t['axis']} "
                  f"{t['quantity']}, margin {t['margin_pct']:.2g} %)", highlight=False, soft_wrap=True)
    if fr.per_limit:
        from rich.table import Table

        tab = Table(title="the duration each limit alone allows (largest first)")
        for col in ("positioner", "axis", "quantity", "duration (s)"):
            tab.add_column(col, justify="right" if col.startswith("duration") else "left")
        for d in fr.per_limit[:8]:
            tab.add_row(d["positioner"], d["axis"], d["quantity"], "any" if d["duration_s"] == 0 else f"{d['duration_s']:.6g}")
        console.print(tab)
    cell_txt = f" {cell_arg}" if cell_arg else ""
    dist = "" if distribution == "min-norm" else f" --distribution {distribution}"
    console.print(f"use it: wingalign simulate{cell_txt} --duration {fr.duration:.6f}{dist} --out DIR", highlight=False, soft_wrap=True)


@app.command("check")
@handles_input_errors
def check_cmd(
    cell: Optional[Path] = CellArg,
    json_out: bool = typer.Option(False, "--json", help="Print the result as JSON: {feasible, violations, margins, ...}."),
    distribution: str = typer.Option("min-norm", "--distribution", help="Force distribution: min-norm (the paper) or optimal (QP)."),
    fastest: bool = typer.Option(False, "--fastest", help="Find the shortest duration that meets every limit, and check the move at it."),
    out: Optional[Path] = typer.Option(None, "--out", "-o", help="Also write the checked move's results folder (simulate's files + check.json)."),
    rate: Optional[float] = RateOpt,
    duration: Optional[float] = DurationOpt,
    path: Optional[str] = PathOpt,
    all_rows: bool = typer.Option(False, "--all", help="Show every margin (default: the 25 worst)."),
):
    """Check the move against every limit of the cell: strokes, speeds, forces, torques, cups."""
    check_distribution(distribution)
    changes = move_changes(rate=rate, duration=duration, path=path)  # bad options refused before the math loads
    from wingalign.check.fastest import fastest_duration
    from wingalign.check.limits import check_cell

    c = load_cell_arg(cell)
    c = c.with_move(**changes) if changes else c
    fr = None
    if fastest:
        fr = fastest_duration(c, distribution=distribution)
        if fr.status == "FOUND":
            c = c.with_move(duration=fr.duration)
    res, run = check_cell(c, distribution=distribution)
    doc = res.to_dict()
    if fr is not None:
        doc["fastest"] = fr.to_dict()
        if fr.status == "FOUND":
            doc["fastest"]["command"] = f"wingalign simulate{' ' + str(cell) if cell else ''} --duration {fr.duration:.6f}" + (
                "" if distribution == "min-norm" else f" --distribution {distribution}")
    if out is not None:
        from wingalign.io.results import write_json, write_run

        write_run(run, out, extra_files=lambda tmp: write_json(tmp / "check.json", doc))
    if json_out:
        typer.echo(json.dumps(doc, indent=1, allow_nan=False))
    else:
        print_check(res, limit_rows=None if all_rows else 25)
        if fr is not None:
            _print_fastest(fr, cell, distribution)
        if out is not None:
            console.print(f"wrote {out}/")
    ok = (fr.status in ("FOUND", "UNBOUNDED") and res.feasible) if fr is not None else res.feasible
    raise typer.Exit(0 if ok else 1)
