"""``wingalign calibrate``: base origins, yaws and ball centres of a cell from tracker
measurements (writes the corrected cell file), or ``--plan``: the joint configurations
to measure. The computation is :mod:`wingalign.study.calibration` / ``calplan``."""
from __future__ import annotations

import json
import math
import os
import tempfile
from pathlib import Path
from typing import Optional

import typer
from rich.markup import escape

from wingalign.cli.common import out_path, CellArg, app, console, err_console, handles_input_errors, load_cell_arg
from wingalign.model.errors import InputError

__all__ = ["calibrate_cmd"]


def _write_atomic(path: Path, text: str) -> None:
    """Write a file completely or not at all (temporary sibling, then rename)."""
    path = Path(path)
    path.parent.mkdir(parents=True, exist_ok=True)
    fd, tmp = tempfile.mkstemp(prefix=f".{path.name}.tmp-", dir=path.parent)
    try:
        with os.fdopen(fd, "w") as fh:
            fh.write(text)
        umask = os.umask(0)
        os.umask(umask)
        os.chmod(tmp, 0o666 & ~umask)
        os.replace(tmp, path)
    except BaseException:
        Path(tmp).unlink(missing_ok=True)
        raise


def _json_text(obj) -> str:
    from wingalign.io.jsonplain import to_plain

    return json.dumps(to_plain(obj), indent=1, allow_nan=False) + "\n"


def _length(text: Optional[str], unit: str, what: str) -> Optional[float]:
    """A positive length: a plain number in ``unit`` or a string with its unit ("0.2 m")."""
    if text is None:
        return None
    from wingalign.metrology.pointfile import length_unit
    from wingalign.model.units import UnitError, to_si

    try:
        v = float(text) * length_unit(unit)
    except ValueError:
        try:
            v = to_si(text, "length")
        except UnitError as exc:
            raise InputError(f"{what} = {text!r}: {exc}") from None
    if not (math.isfinite(v) and v > 0):
        raise InputError(f"{what} = {text!r}: must be a positive length")
    return v


def _cell_text(cell) -> str:
    from wingalign.model.cell import builtin_cell_path

    return Path(cell.source or builtin_cell_path()).read_text(encoding="utf-8")


@app.command("calibrate")
@handles_input_errors
def calibrate_cmd(
    cell: Optional[Path] = CellArg,
    measurements: Optional[Path] = typer.Option(None, "--measurements", "-m", help="Measurements CSV (see docs/study.md): config,point,x,y,z[,sigma],<P>_x,_y,_z..."),
    out: Path = typer.Option(..., "--out", "-o", parser=out_path, help="The corrected cell file (TOML) to write; with --plan: the configurations CSV."),
    nominal: Optional[Path] = typer.Option(None, "--nominal", help="Point file of the wing's reference points in {M} (rows that name them: the wing on the balls)."),
    unit: str = typer.Option("mm", "--unit", help="Length unit of columns without [unit], of the point file and of plain numbers here."),
    report: Optional[Path] = typer.Option(None, "--json", help="Also write the identification (estimates, sigmas, correlations, residuals; SI) to this JSON file."),
    plan_mode: bool = typer.Option(False, "--plan", help="Propose joint configurations (within the strokes) instead of identifying."),
    configs: int = typer.Option(12, "--configs", help="--plan: how many configurations."),
    no_ball: bool = typer.Option(False, "--no-ball", help="--plan: no ball-centre configurations (only the wing on the balls; needs --nominal)."),
    sigma: str = typer.Option("0.01 mm", "--sigma", help="--plan: the tracker's 1-sigma per coordinate."),
    span: Optional[str] = typer.Option(None, "--span", help="--plan: joint range about the move target's joints for axes without a stroke."),
    shift: str = typer.Option("50 mm", "--shift", help="--plan: wing configurations within this translation of the move target."),
    tilt: str = typer.Option("0.03 rad", "--tilt", help="--plan: ... and this rotation about each axis, an angle with its unit ('1.7 deg')."),
    seed: int = typer.Option(0, "--seed", help="--plan: seed of the candidate draws."),
):
    """Identify base origins, yaws and ball centres from tracker measurements (writes the corrected cell), or --plan the configurations to measure."""
    from wingalign.metrology.pointfile import read_points

    c = load_cell_arg(cell)
    nom = read_points(nominal, default=unit) if nominal is not None else None
    if plan_mode:
        if measurements is not None:
            raise InputError("--plan proposes configurations: give it no --measurements")
        _plan(c, out, nom, unit, configs, not no_ball, _length(sigma, unit, "--sigma"), _length(span, unit, "--span"),
              _length(shift, unit, "--shift"), _angle(tilt), seed, report)
        return
    if measurements is None:
        raise InputError("calibrate: give --measurements FILE (or --plan)")
    _identify(c, measurements, out, nom, unit, report)


def _identify(c, measurements, out, nom, unit, report):
    from wingalign.study.calfile import corrected_cell_text, read_measurements, result_dict
    from wingalign.study.calibration import RCOND, calibrate

    meas = read_measurements(measurements, list(c.names), nominal=nom, unit=unit)
    res = calibrate(c, meas)
    unid = res.unidentified
    note = (f"calibrated by wingalign calibrate from {Path(measurements).name} ({meas.rows} points, {len(meas.configs)} configurations)\n"
            + (f"unidentified (minimum-norm values, not measured): {', '.join(unid)}" if unid else "every base origin, yaw and ball centre identified"))
    text = corrected_cell_text(_cell_text(c), res, note=note)
    from wingalign.model.cell import parse_cell
    import tomllib

    parse_cell(tomllib.loads(text), source=str(out))  # the written file must load
    d = result_dict(res, meas)
    d.update(cell=c.name, measurements=str(measurements), out=str(out), rcond=RCOND)
    if report is not None:
        _write_atomic(report, _json_text(d))
    _write_atomic(out, text)
    _print_read(nom, (str(measurements), meas.description))
    _print_result(res, meas)
    if unid:
        err_console.print(f"[yellow]warning:[/] the data cannot identify {len(unid)} parameter(s): {escape(', '.join(unid))}; "
                          "no numbers are given for them (docs/study.md: a ball centre's error that deforms the ball set moves no posture, "
                          "so wing rows never see it; other gaps: plan configurations with --plan)", highlight=False, soft_wrap=True)
    if not res.converged:
        err_console.print("[yellow]warning:[/] the least-squares solver did not report convergence", highlight=False)


def _shown(label: str):
    """(format(value) -> text, its unit) of a calibration parameter: a yaw is an angle in the
    display unit (model.display), every other parameter a length in mm."""
    from wingalign.model.display import MM_DECIMALS, angle_unit, format_angle, format_number

    if label.endswith(".yaw"):
        return (lambda v: format_angle(v, with_unit=False)), angle_unit()
    return (lambda v: format_number(v * 1e3, MM_DECIMALS)), "mm"


def _units_title() -> str:
    from wingalign.model.display import angle_unit

    return f"lengths mm, yaws {angle_unit()}"


def _print_read(nom, *more) -> None:
    """How each file was read, on stderr, once the command has succeeded (an error is the
    first line of a refusal)."""
    for src, how in ([(nom.source, nom.description)] if nom is not None else []) + list(more):
        err_console.print(f"read {escape(src)}: {escape(how)}", highlight=False, soft_wrap=True)


def _print_result(res, meas):
    import numpy as np
    from rich.table import Table

    t = Table(title=f"calibration ({_units_title()}; correction = estimate - nominal)")
    for col in ("parameter", "nominal", "estimate", "correction", "1-sigma"):
        t.add_column(col, justify="left" if col == "parameter" else "right")
    for lab, n0, est, sd, ok in zip(res.labels, res.nominal, res.estimate, res.sigma, res.identified):
        f, u = _shown(lab)
        if ok:
            d = f(est - n0)
            t.add_row(escape(f"{lab} ({u})"), f(n0), f(est), d if d.startswith("-") or d == "0" else "+" + d, f(sd))
        else:
            t.add_row(escape(f"{lab} ({u})"), f(n0), "unidentified", "-", "-")
    console.print(t)
    r = np.concatenate([res.residual_ball, res.residual_ers])
    dist = np.linalg.norm(r, axis=1)
    console.print(f"{meas.rows} points in {len(meas.configs)} configurations; residual RMS {np.sqrt((dist**2).mean()) * 1e3:.4f} mm, "
                  f"max {dist.max() * 1e3:.4f} mm; chi2 {res.chi2:.1f} on {res.dof} dof; rank {res.rank} of {len(res.labels)}", highlight=False)


def _angle(text: str) -> float:
    from wingalign.cli.runs import parse_value

    return parse_value(text, "angle", "mm", "--tilt")


def _plan(c, out, nom, unit, configs, ball, sigma, span, shift, tilt, seed, report):
    from rich.table import Table

    from wingalign.study.calplan import plan

    p = plan(c, configs=configs, ball=ball, wing_points=None if nom is None else nom.xyz, sigma=sigma, span=span,
             shift=shift, tilt=tilt, seed=seed)
    head = ["config", "kind"] + [f"{n}_{a} [mm]" for n in c.names for a in "xyz"]
    lines = [f"# calibration configurations for cell {c.name} (wingalign calibrate --plan); joint ranges from the {p.range_source}s",
             ",".join(head)]
    for k, (j, kind) in enumerate(zip(p.joint, p.kind)):
        lines.append(",".join([f"C{k + 1}", kind] + [f"{v * 1e3:.4f}" for v in j.ravel()]))
    d = {"cell": c.name, "configs": [{"config": f"C{k + 1}", "kind": kd, "joint_m": j, "posture": (None if kd == "ball" else u)}
                                     for k, (j, kd, u) in enumerate(zip(p.joint, p.kind, p.posture))],
         "predicted_sigma": {lab: (float(s) if ok else None) for lab, s, ok in zip(p.labels, p.sigma, p.identified)},
         "unidentified": [lab for lab, ok in zip(p.labels, p.identified) if not ok],
         "relative_singular_values": p.singular, "tracker_sigma_m": sigma, "ranges_m": p.ranges, "range_source": p.range_source}
    if report is not None:
        _write_atomic(report, _json_text(d))
    _write_atomic(out, "\n".join(lines) + "\n")
    _print_read(nom)
    t = Table(title=f"{len(p.kind)} configurations: predicted 1-sigma ({_units_title()})")
    t.add_column("parameter")
    t.add_column("1-sigma", justify="right")
    for lab, s, ok in zip(p.labels, p.sigma, p.identified):
        f, u = _shown(lab)
        t.add_row(escape(f"{lab} ({u})"), f(s) if ok else "unidentified")
    console.print(t)
    console.print(f"wrote {escape(str(out))} ({sum(k == 'ball' for k in p.kind)} ball, {sum(k == 'wing' for k in p.kind)} wing configurations)", highlight=False)
