"""``wingalign check``: is the planned move safe for the machine and the wing?

The exit code is the verdict's (:mod:`wingalign.check.verdict`): 0 if every checked
limit holds (with ``--margin`` to spare), 1 if any is broken, if nothing was checked
(unless ``--allow-unchecked``) or, with ``--fastest``, if no duration meets them; 2 for
bad input.
"""
from __future__ import annotations

import functools
from pathlib import Path
from typing import Optional

import typer
from rich.table import Table

from wingalign.cli.common import (out_path, DistributionChoice, PathChoice, AllowUncheckedOpt, ForceOpt, CellArg, DistributionOpt, DurationOpt, JsonOpt, MarginOpt, PathOpt, RateOpt, app,
                                  check_distribution, console, esc, finish, handles_input_errors, load_cell_arg, parse_margin_opt,
                                  step_progress)
from wingalign.cli.runs import apply_move_options

__all__ = ["check_cmd", "print_check", "DISPLAY"]

#: quantity -> (display unit, factor from SI)
@functools.lru_cache(maxsize=1)
def _display() -> dict:
    from wingalign.check.limits import QUANTITIES
    from wingalign.model.display import DISPLAY_UNITS

    return {**{q: DISPLAY_UNITS[si] for q, (_, si, _) in QUANTITIES.items()}, "qp_status": ("", 1.0)}


def __getattr__(name: str):
    if name == "DISPLAY":  # model.display's units (the verdict and the report show the same), built on first use
        return _display()
    raise AttributeError(f"module {__name__!r} has no attribute {name!r}")


def _fmt(x, q):
    if x is None or isinstance(x, str):
        return "—" if x is None else x
    from wingalign.model.display import format_display

    unit, f = _display().get(q, ("", 1.0))
    return format_display(x * f, unit, 5)


def print_check(res, *, limit_rows: int | None = None) -> None:
    """The terminal report of a :class:`~wingalign.check.limits.CheckResult`: worst margins first."""
    rows = []
    for pos, axes in res.margins.items():
        for axis, qs in axes.items():
            for q, e in qs.items():
                rows.append((e["margin_pct"], pos, axis, q, e))
    rows.sort(key=lambda r: r[0])
    margin = f", {100 * res.required_margin:g} % margin required" if res.required_margin else ""
    tab = Table(title=f"{esc(res.cell)}: check of the move ({res.distribution} distribution, {res.duration:.6g} s, {res.samples} samples{margin})")
    for col in ("axis", "quantity", "value", "limit", "unit", "margin %", "t (s)"):
        tab.add_column(col, justify="left" if col in ("axis", "quantity", "unit") else "right", no_wrap=True)
    shown = rows if limit_rows is None else rows[:limit_rows]
    for m, pos, axis, q, e in shown:
        style = "bold red" if m < 100 * res.required_margin - 1e-7 else ("yellow" if m < 100 * res.required_margin + 10 else "green")
        tab.add_row(esc(f"{pos}.{axis}"), q, _fmt(e["value"], q), _fmt(e["limit"], q), _display()[q][0], f"[{style}]{m:.4g}[/]",
                    "—" if e["time"] is None else f"{e['time']:.3f}")
    if rows:
        console.print(tab)
    if limit_rows is not None and len(rows) > limit_rows:
        console.print(f"({len(rows) - limit_rows} more rows: --all shows them)")
    for v in res.violations:
        if v["quantity"] == "qp_status":
            console.print(f"[bold red]the program failed[/] at t = {v['time']:.6g} s: {esc(str(v['worst']))}", soft_wrap=True)
    for n in res.notes:
        console.print(f"note: {esc(n)}", highlight=False, soft_wrap=True)
    if res.unchecked:
        groups = {}
        for u in res.unchecked:
            groups.setdefault(u["quantity"], set()).add(u["positioner"])
        txt = "; ".join(f"{q} ({', '.join(sorted(p))})" for q, p in groups.items())
        console.print(f"[dim]unchecked (no limit in the cell): {esc(txt)}[/]", highlight=False, soft_wrap=True)
    if res.feasible and res.margins:
        console.print("[bold green]FEASIBLE[/]: every checked limit holds" + (f" with {100 * res.required_margin:g} % margin" if res.required_margin else ""))
    elif not res.feasible:
        console.print(f"[bold red]LIMITS BROKEN[/]: {len(res.violations)} limit(s)")


def _print_fastest(fr, cell_arg, distribution) -> None:
    if fr.status == "UNBOUNDED":
        console.print("fastest: no checked limit depends on the duration (set max_speed, max_accel, max_force, max_torque, ...)", soft_wrap=True)
        return
    if fr.status == "NO_DURATION":
        what = esc(", ".join(f"{v['positioner']} {v['axis']} {v['quantity']}" for v in fr.broken_at_rest[:5]))
        console.print(f"[bold red]fastest: no duration meets the limits[/]: broken even at standstill: {what}", highlight=False, soft_wrap=True)
        from wingalign.check.limits import FORCE_QUANTITIES

        if distribution == "min-norm" and any(v["quantity"] in FORCE_QUANTITIES for v in fr.broken_at_rest):
            console.print("the internal forces may save it: try --distribution optimal", soft_wrap=True)
        return
    t = fr.tightest
    console.print(f"[bold]fastest duration: {fr.duration:.6f} s[/] (root {fr.exact:.10g} s; binding: {esc(t['positioner'])} {t['axis']} "
                  f"{t['quantity']}, margin {t['margin_pct']:.2g} %)", highlight=False, soft_wrap=True)
    if fr.per_limit:
        from rich.table import Table

        tab = Table(title="the duration each limit alone allows (largest first)")
        for col in ("positioner", "axis", "quantity", "duration (s)"):
            tab.add_column(col, justify="right" if col.startswith("duration") else "left")
        for d in fr.per_limit[:8]:
            tab.add_row(esc(d["positioner"]), d["axis"], d["quantity"], "any" if d["duration_s"] == 0 else f"{d['duration_s']:.6g}")
        console.print(tab)
    cell_txt = f" {cell_arg}" if cell_arg else ""
    dist = "" if distribution == "min-norm" else f" --distribution {distribution}"
    mtxt = f" --margin {100 * fr.required_margin:g}%" if fr.required_margin else ""
    console.print(esc(f"use it: wingalign simulate{cell_txt} --duration {fr.duration:.6f}{dist}{mtxt} --out DIR"), highlight=False, soft_wrap=True)


@app.command("check")
@handles_input_errors
def check_cmd(
    cell: Optional[Path] = CellArg,
    json_out: bool = JsonOpt,
    distribution: DistributionChoice = DistributionOpt,
    fastest: bool = typer.Option(False, "--fastest", help="Find the shortest duration that meets every limit (with --margin), and check the move at it."),
    out: Optional[Path] = typer.Option(None, "--out", "-o", parser=out_path, help="Also write the checked move's results folder (simulate's files + check.json)."),
    rate: Optional[float] = RateOpt,
    duration: Optional[str] = DurationOpt,
    path: Optional[PathChoice] = PathOpt,
    margin: Optional[str] = MarginOpt,
    allow_unchecked: bool = AllowUncheckedOpt,
    all_rows: bool = typer.Option(False, "--all", help="Show every margin (default: the 25 worst)."),
    force: bool = ForceOpt,
):
    """Check the move against every limit of the cell: strokes, speeds, forces, torques, cups."""
    from wingalign.check.limits import check_cell
    from wingalign.check.verdict import Finding, combine

    distribution = check_distribution(distribution)
    req = parse_margin_opt(margin)
    if out is not None:
        from wingalign.io.results import claim

        claim(out, force=force)
    c = load_cell_arg(cell)
    c = apply_move_options(c, rate=rate, duration=duration, path=path, distribution=distribution)
    fr = None
    if fastest:
        from wingalign.check.fastest import fastest_duration  # scipy.optimize: about 0.3 s of imports, only when asked

        with step_progress("fastest duration") as tell:
            fr = fastest_duration(c, distribution=distribution, margin=req, progress=lambda n, what: tell(f"{what} (check {n})"))
        if fr.status == "FOUND":
            c = c.with_move(duration=fr.duration)
    with step_progress("check") as tell:
        tell(f"simulating and checking {c.move.samples} samples")
        res, run = check_cell(c, distribution=distribution, margin=req)
    doc = res.to_dict()
    findings = res.verdict_findings()
    if fr is not None:
        doc["fastest"] = fr.to_dict()
        if fr.status == "FOUND":
            doc["fastest"]["command"] = f"wingalign simulate{' ' + str(cell) if cell else ''} --duration {fr.duration:.6f}" + (
                "" if distribution == "min-norm" else f" --distribution {distribution}") + (f" --margin {margin}" if req else "")
        elif fr.status == "NO_DURATION":
            findings.append(Finding("limits", False, "fastest: no duration meets the limits (broken even at standstill)"))
    verdict = combine(findings, allow_unchecked=allow_unchecked)
    doc["verdict"] = verdict.to_dict()
    if out is not None:
        from wingalign.io.results import write_json, write_run

        write_run(run, out, extra_files=lambda tmp: write_json(tmp / "check.json", doc), extra_summary={"verdict": doc["verdict"]}, force=force)
    if not json_out:
        print_check(res, limit_rows=None if all_rows else 25)
        if fr is not None:
            _print_fastest(fr, cell, distribution)
        if out is not None:
            console.print(f"wrote {esc(str(out))}/", highlight=False)
    finish(verdict, doc if json_out else None)
