"""``wingalign measure``, ``fk`` and ``plan``: the posture from laser-tracker points or
joint readings, and the move from the measured posture to a target.

Lengths on the command line (``--lock z=...``, ``--target-posture``, ``--threshold``)
are plain numbers in ``--unit`` (default mm) or strings with a unit ("1.2 m"); angles carry
their unit ("0.5 deg", "2 mrad", "10 arcsec"): a bare non-zero angle is refused. Outputs are SI (m, rad) in JSON, mm and degrees in
the tables. Each command ends with its verdict (wingalign.check.verdict) as its exit code.
"""
from __future__ import annotations

import json
from pathlib import Path
from typing import Optional, Tuple

import typer
from rich.markup import escape

from wingalign.cli.runs import parse_lock, parse_max_rms, parse_posture, parse_value as _value  # noqa: F401 (parse_lock, parse_posture: part of this module's API)
from wingalign.cli.common import (out_path, AllowUncheckedOpt, JsonOpt, CellArg, DistributionChoice, DistributionOpt, DurationOpt, ForceOpt, MarginOpt, PathChoice,
                                  RateOpt, app, check_distribution, choice, console, err_console, finish, handles_input_errors, load_cell_arg,
                                  parse_margin_opt)
from wingalign.model.errors import InputError

__all__ = ["measure_cmd", "fk_cmd", "plan_cmd", "measure_files", "measurement_dict", "parse_lock", "parse_posture"]

_REEXPORTED = ("input_files", "measure_files", "measurement_dict")  # wingalign.metrology.measurement's, loaded on first use


def __getattr__(name: str):
    if name in _REEXPORTED:
        from wingalign.metrology import measurement

        return getattr(measurement, name)
    raise AttributeError(f"module {__name__!r} has no attribute {name!r}")




# ---------------------------------------------------------------------------
# Parsing command-line values
# ---------------------------------------------------------------------------




# ---------------------------------------------------------------------------
# Printing (the computation is in wingalign.metrology.measurement and .joints)
# ---------------------------------------------------------------------------


def _json_text(obj) -> str:
    from wingalign.io.jsonplain import to_plain

    return json.dumps(to_plain(obj), indent=1, allow_nan=False)


def _warn_measurement(fit, reg, pairs, mpairs) -> None:
    """Warnings of a measurement on stderr: how each file was read, points in one file only,
    outliers, rejections, notes."""
    for pp in (mpairs, pairs):
        for src, how in (pp.read if pp is not None else ()):
            err_console.print(f"read {escape(src)}: {escape(how)}", highlight=False, soft_wrap=True)
    _warn_missing(mpairs, "monuments: ")
    _warn_missing(pairs)
    if reg is not None:
        _warn_fit(reg.monuments, "monument ")
    _warn_fit(fit)


def _warn_fit(fit, label="") -> None:
    import numpy as np

    for n, z, dist in zip(fit.names, fit.normalized, fit.distance):
        if np.isfinite(z) and z > fit.k:
            err_console.print(
                f"[yellow]warning:[/] {escape(label)}point {escape(repr(n))}: residual {dist * 1e3:.4f} mm is a {z:.1f}-sigma deviation "
                f"(> k = {fit.k:g}){'' if fit.rejected else '; --reject drops the worst such point and refits'}",
                highlight=False, soft_wrap=True)
    for n in fit.rejected:
        d, z = fit.rejected_at[n]
        err_console.print(f"[yellow]rejected:[/] {escape(label)}point {escape(repr(n))} (residual {d * 1e3:.4f} mm, a {z:.1f}-sigma deviation, "
                          f"before it was dropped)", highlight=False, soft_wrap=True)
    for note in fit.notes:
        err_console.print(f"[yellow]note:[/] {escape(label)}{escape(note)}", highlight=False, soft_wrap=True)
    if fit.sigma_source == "residuals" and fit.dof <= 0:
        err_console.print(f"[yellow]note:[/] {label}no redundancy (dof = {fit.dof}): the covariance cannot be estimated from residuals", highlight=False)


def _warn_missing(pairs, label=""):
    if pairs is not None and (pairs.nominal_only or pairs.measured_only):
        err_console.print(f"[yellow]warning:[/] {label}fitted {len(pairs.names)} common points; in one file only: "
                          f"{escape(', '.join(pairs.nominal_only + pairs.measured_only))}", highlight=False, soft_wrap=True)


def _residual_table(fit, title) -> Table:
    import numpy as np
    from rich.table import Table

    tab = Table(title=title)
    for col in ("point", "dx (mm)", "dy (mm)", "dz (mm)", "|e| (mm)", "score (sigma)", ""):
        tab.add_column(col, justify="right")
    for n, e, dist, z in zip(fit.names, fit.residual, fit.distance, fit.normalized):
        tab.add_row(escape(n), *(f"{v * 1e3:+.4f}" for v in e), f"{dist * 1e3:.4f}", "-" if not np.isfinite(z) else f"{z:.2f}",
                    "OUTLIER" if n in fit.flagged else "")
    return tab


def _print_fit(fit, reg=None) -> None:
    import numpy as np

    if reg is not None:
        mf = reg.monuments
        console.print(_residual_table(mf, "tracker registration: monument residuals ({T})"))
        console.print(f"tracker origin in {{F}}: {np.array2string(reg.X * 1e3, precision=3)} mm; "
                      f"rms {mf.rms * 1e3:.4f} mm, max {mf.max * 1e3:.4f} mm", highlight=False)
    console.print(_residual_table(fit, "wing points: residuals ({F})"))
    from wingalign.model.display import format_angles, format_mm, format_number

    std = np.sqrt(np.clip(np.diag(fit.covariance), 0, None))
    console.print(f"position X: {format_mm(fit.X)}  (1-sigma {format_mm(std[:3])})", highlight=False)
    console.print(f"orientation about {{F}} x, y, z: {format_angles(fit.rxyz)}  (1-sigma {format_angles(std[3:])})", highlight=False)
    console.print(f"quaternion (x, y, z, w): {', '.join(format_number(v, 9) for v in fit.quaternion)}; Euler 313 (phi, theta, psi) in --json",
                  highlight=False)
    console.print(f"rms {fit.rms * 1e3:.4f} mm, max {fit.max * 1e3:.4f} mm over {len(fit.names)} points; "
                  f"sigmas from {fit.sigma_source}" + (f", variance factor {fit.variance_factor:.3g}" if fit.sigma_source == "file" else ""),
                  highlight=False)
    if fit.thermal is not None:
        console.print(f"temperature: {fit.thermal.describe()}", highlight=False)
    if fit.lock:
        console.print("locked: " + ", ".join(f"{n} = {v:g}" for n, v in fit.lock.items()) + " (SI)", highlight=False)


# ---------------------------------------------------------------------------
# Commands
# ---------------------------------------------------------------------------

_UNIT = typer.Option("mm", "--unit", help="Length unit of plain numbers on the command line and of point files that do not state theirs.")
_NOMUNIT = typer.Option(None, "--nominal-unit", help="Length unit of the nominal point file (default: the file's own '# Units:' or header unit, else --unit).")
_MEASUNIT = typer.Option(None, "--measured-unit", help="Length unit of the measured point files (default: the file's own, else --unit).")
_LOCK = typer.Option(None, "--lock", help="Locked DOF: x,y,z,rx,ry,rz or phi,theta,psi, e.g. 'z,theta' or 'z=0,theta=-0.022' (value default 0).")
_REJECT = typer.Option(False, "--reject", help="Drop the worst point scoring above k sigma and refit.")
_MAXREJ = typer.Option(1, "--max-reject", min=0, help="With --reject: at most this many points are dropped (one at a time).")
_K = typer.Option(3.0, "--k", help="Outlier threshold, in sigmas.")
_FRAME = typer.Option(None, "--frame", help="MONUMENTS_NOMINAL.csv MONUMENTS_MEASURED.csv: register the tracker to the floor monuments first.")
_MISSING = typer.Option(False, "--allow-missing", help="Fit the common points when some names are in one file only.")
_CTE = typer.Option(None, "--cte", help="The wing's linear expansion coefficient with its unit ('23.1e-6 1/K', aluminium): nominal points are at 20 degC.")
_PARTT = typer.Option(None, "--part-temperature", help="The wing's temperature with its unit ('25 degC'); default the measured file's '# part temperature:' line.")
_FITSCALE = typer.Option(False, "--fit-scale", help="Fit the scale of the nominal points too, with its uncertainty, and report the temperature it implies.")
_MAXRMS = typer.Option("1 mm", "--max-rms", help="Largest acceptable fit rms (plain number: --unit); above it the verdict is NO-GO. 'none': no gate.")


_max_rms = parse_max_rms


def _measure_findings(fit, reg, max_rms):
    from wingalign.check.verdict import from_measurement

    out = [] if reg is None else from_measurement(reg.monuments, label="monument ")
    return out + from_measurement(fit, max_rms=max_rms)


@app.command("measure")
@handles_input_errors
def measure_cmd(
    nominal: Path = typer.Argument(..., help="Nominal points in the wing frame {M} (CSV name,x,y,z[,sigma|sx,sy,sz])."),
    measured: Path = typer.Argument(..., help="Measured points in {F} (or in the tracker frame with --frame)."),
    unit: str = _UNIT,
    nominal_unit: Optional[str] = _NOMUNIT,
    measured_unit: Optional[str] = _MEASUNIT,
    as_json: bool = JsonOpt,
    lock: Optional[str] = _LOCK,
    reject: bool = _REJECT,
    max_reject: int = _MAXREJ,
    k: float = _K,
    frame: Optional[Tuple[Path, Path]] = _FRAME,
    allow_missing: bool = _MISSING,
    max_rms: str = _MAXRMS,
    cte: Optional[str] = _CTE,
    part_temperature: Optional[str] = _PARTT,
    fit_scale: bool = _FITSCALE,
):
    """The wing posture from laser-tracker points: weighted rigid fit, residuals, covariance, verdict (outliers, --max-rms)."""
    from wingalign.check.verdict import combine
    from wingalign.metrology.measurement import input_files, measure_files, measurement_dict

    locks = parse_lock(lock, unit)
    gate = _max_rms(max_rms, unit)
    fit, reg, pairs, mpairs = measure_files(nominal, measured, unit=unit, lock=locks, k=k, reject=reject, max_reject=max_reject, frame=frame,
                                            allow_missing=allow_missing, nominal_unit=nominal_unit, measured_unit=measured_unit,
                                            thermal=thermal_option(cte, part_temperature, fit_scale))
    _note_inputs(nominal, measured, frame)
    _warn_measurement(fit, reg, pairs, mpairs)
    verdict = combine(_measure_findings(fit, reg, gate))
    if as_json:
        files = input_files(nominal, measured, frame)
        finish(verdict, measurement_dict(fit, reg, pairs, mpairs, files=files, unit=unit))
    _print_fit(fit, reg)
    finish(verdict)


def thermal_option(cte: Optional[str], part_temperature: Optional[str], fit_scale: bool, *, cell_cte=None, cell_source="the cell file"):
    """The ``thermal`` argument of measure_files from --cte (or the cell's [wing] cte),
    --part-temperature and --fit-scale: a function of the pairs (the measured file may
    carry the part temperature) printing its notes. InputError for a bad value."""
    from wingalign.metrology.thermal import thermal_request
    from wingalign.model.units import UnitError, to_si

    def value(text, kind, opt):
        try:
            return to_si(text.strip(), kind)
        except UnitError as exc:
            raise InputError(f"{opt} = {text!r}: {exc}") from None

    c = value(cte, "expansion", "--cte") if cte is not None else cell_cte
    c_src = "--cte" if cte is not None else f"{cell_source}'s [wing] cte"
    T = value(part_temperature, "temperature", "--part-temperature") if part_temperature is not None else None
    if T is not None and not T > 0:
        raise InputError(f"--part-temperature = {part_temperature!r}: below absolute zero")

    def decide(pairs):
        src = f"{pairs.read[1][0]}'s part temperature line" if pairs.read else "the measured file"
        req, notes = thermal_request(cte=c, cte_source=c_src, temperature=T, file_temperature=pairs.part_temperature, file_source=src,
                                     fit=fit_scale)
        for note in notes:
            err_console.print(f"[yellow]note:[/] {escape(note)}", highlight=False, soft_wrap=True)
        return req

    return decide


def _note_inputs(*files) -> None:
    from wingalign.io.folder import note_input

    for f in files:
        for g in (f if isinstance(f, (tuple, list)) else (f,)):
            note_input(g)


@app.command("fk")
@handles_input_errors
def fk_cmd(
    cell: Path = typer.Argument(..., help="Cell file (TOML)."),
    joints: Path = typer.Argument(..., help="Joint readings: one row of 3N values per line (P1 x, y, z, P2 ...), optional header."),
    unit: str = _UNIT,
    threshold: str = typer.Option("0.1 mm", "--threshold", help="Rigidity residual above which a row is flagged (plain number: --unit)."),
    as_json: bool = JsonOpt,
):
    """The posture from joint readings, with each row's rigidity residual (exit 1 if a row is flagged)."""
    import numpy as np
    from rich.table import Table

    from wingalign.metrology.joints import postures_from_joints
    from wingalign.metrology.pointfile import read_joint_rows

    c = load_cell_arg(cell)
    thr = _value(threshold, "length", unit, "--threshold")
    if not thr > 0:
        raise InputError(f"--threshold = {threshold!r}: must be a positive length")
    rows = read_joint_rows(joints, c.names, unit)
    jp = postures_from_joints(c, rows.joint, thr)
    U, worst, flagged, suspects = jp.U, jp.worst, jp.flagged, jp.suspects
    out = jp.record(c, rows.lines, rows.t)
    from wingalign.check.verdict import Finding, combine

    if flagged.any():
        findings = [Finding("rigidity", False, f"line {rows.lines[i]}: rigidity residual {worst[i] * 1e3:.4g} mm > {thr * 1e3:g} mm "
                            "(probable positioner fault)") for i in np.flatnonzero(flagged)]
    else:
        findings = [Finding("rigidity", True, f"{len(U)} rows rigid within {thr * 1e3:g} mm")]
    verdict = combine(findings)
    if not as_json:
        tab = Table(title=escape(f"{c.name}: posture from joint readings ({joints})"))
        from wingalign.core.rotations import euler313_to_matrix, matrix_to_rxyz
        from wingalign.model.display import angle_unit, format_angle

        rxyz = matrix_to_rxyz(euler313_to_matrix(U[:, 3:]))
        for col in ("line", "X (mm)", f"rx, ry, rz ({angle_unit()})", "rms (mm)", "max (mm)", ""):
            tab.add_column(col, justify="right")
        for i, ln in enumerate(rows.lines):
            tab.add_row(str(ln), ", ".join(f"{v * 1e3:.3f}" for v in U[i, :3]), ", ".join(format_angle(v, with_unit=False) for v in rxyz[i]),
                        f"{jp.rms[i] * 1e3:.4f}", f"{worst[i] * 1e3:.4f}", "FAULT?" if flagged[i] else "")
        console.print(tab)
    for i in np.flatnonzero(flagged):
        who = escape(f"suspect {suspects[i]} (the others are rigid without it)" if suspects[i]
               else f"largest residual at {jp.largest_at(c.names, i)}" + (
                   "; with 3 positioners the faulty one cannot be singled out" if c.n == 3 else ""))
        err_console.print(
            f"[yellow]warning:[/] {escape(str(joints))}: line {rows.lines[i]}: rigidity residual {worst[i] * 1e3:.4f} mm > {thr * 1e3:g} mm: "
            f"probable positioner fault ({who})", highlight=False, soft_wrap=True)
    finish(verdict, out if as_json else None)


@app.command("plan")
@handles_input_errors
def plan_cmd(
    cell: Optional[Path] = CellArg,
    measured: Tuple[Path, Path] = typer.Option(..., "--measured", help="NOMINAL.csv MEASURED.csv: the wing points, nominal ({M}) and measured."),
    target_posture: Optional[str] = typer.Option(None, "--target-posture", help="Target posture 'x,y,z,phi,theta,psi' (lengths in --unit, angles with their unit: '0,0,0,0.02 deg,0,0')."),
    target: Optional[Path] = typer.Option(None, "--target", help="Point file: where the nominal points must be in {F} at the end of the move."),
    out: Path = typer.Option(Path("out/plan"), "--out", "-o", parser=out_path, help="Results folder (written atomically)."),
    path: Optional[PathChoice] = typer.Option(None, "--path", help="Orientation path: geodesic (default for plans from measurements) or euler313."),
    distribution: DistributionChoice = DistributionOpt,
    rate: Optional[float] = RateOpt,
    duration: Optional[str] = DurationOpt,
    figures: bool = typer.Option(True, help="Write displacement.png and torque.png."),
    report: bool = typer.Option(False, "--report", help="Also write report.html (plots, 3D animation, summary, fit residuals)."),
    unit: str = _UNIT,
    nominal_unit: Optional[str] = _NOMUNIT,
    measured_unit: Optional[str] = _MEASUNIT,
    lock: Optional[str] = _LOCK,
    reject: bool = _REJECT,
    max_reject: int = _MAXREJ,
    k: float = _K,
    frame: Optional[Tuple[Path, Path]] = _FRAME,
    allow_missing: bool = _MISSING,
    max_rms: str = _MAXRMS,
    part_temperature: Optional[str] = _PARTT,
    fit_scale: bool = _FITSCALE,
    margin: Optional[str] = MarginOpt,
    allow_unchecked: bool = AllowUncheckedOpt,
    force: bool = ForceOpt,
    as_json: bool = JsonOpt,
):
    """Plan the move from the measured posture to a target, check it, and write everything simulate writes.

    The verdict covers the measurement (outliers, --max-rms) and every limit of the move."""
    from wingalign.cli.runs import apply_move_options, run_and_write
    from wingalign.io.results import claim, write_json
    import numpy as np

    from wingalign.metrology.measurement import TARGET_RIGID_TOL, fit_target, input_files, measure_files, plan_start

    distribution = check_distribution(distribution)
    path = choice(path)
    req = parse_margin_opt(margin)
    gate = _max_rms(max_rms, unit)
    claim(out, force=force)
    c = load_cell_arg(cell)
    if target_posture is not None and target is not None:
        raise InputError("give either --target-posture or --target, not both")
    locks = parse_lock(lock, unit)
    if target is not None:
        tfit, target_info = fit_target(measured[0], target, unit=unit, allow_missing=allow_missing)
        if tfit.max > TARGET_RIGID_TOL:
            err_console.print(f"[yellow]warning:[/] {escape(str(target))}: the target points are not a rigid image of the nominal points "
                              f"(max residual {tfit.max * 1e3:.3f} mm)", highlight=False)
    elif target_posture is not None:
        target_info = {"source": "--target-posture", "posture": parse_posture(target_posture, unit)}
    else:
        target_info = {"source": f"{c.source}: [move] to", "posture": np.array(c.move.target, dtype=float)}
    fit, reg, pairs, mpairs = measure_files(measured[0], measured[1], unit=unit, lock=locks, k=k, reject=reject, max_reject=max_reject,
                                            frame=frame, allow_missing=allow_missing, reference=np.asarray(target_info["posture"])[3:],
                                            nominal_unit=nominal_unit, measured_unit=measured_unit,
                                            thermal=thermal_option(None, part_temperature, fit_scale, cell_cte=c.cte, cell_source=str(c.source or "the cell")))
    _note_inputs(measured, frame or (), target)
    _warn_measurement(fit, reg, pairs, mpairs)
    ps = plan_start(fit, reg, pairs, mpairs, target_info, files=input_files(measured[0], measured[1], frame), unit=unit)
    if path is None:
        path = (c.raw.get("move", {}) or {}).get("path", "geodesic")
    c = c.with_move(start=ps.start, target=ps.target)
    c = apply_move_options(c, rate=rate, duration=duration, path=path, distribution=distribution)
    obj = {**ps.record, "path": c.move.path}

    def extra(tmp: Path) -> None:
        write_json(tmp / "measurement.json", obj)

    U0 = ps.start
    if not as_json:
        from wingalign.model.display import format_angles, format_mm

        console.print(f"measured posture: X = {format_mm(U0[:3])}, "
                      f"{format_angles(fit.rxyz)} (rms {fit.rms * 1e3:.4f} mm over {len(fit.names)} points); "
                      f"path {c.move.path}", highlight=False)
    _run, verdict, doc = run_and_write(c, out, distribution=distribution, figures=figures, extra_files=extra, extra_summary={"measurement": ps.summary},
                                       report=report, margin=req, findings=_measure_findings(fit, reg, gate), allow_unchecked=allow_unchecked,
                                       force=force, quiet=as_json)
    finish(verdict, doc if as_json else None)
