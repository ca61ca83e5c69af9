"""``wingalign measure``, ``fk`` and ``plan``: the posture from laser-tracker points or
joint readings, and the move from the measured posture to a target.

Lengths on the command line (``--lock z=...``, ``--target-posture``, ``--threshold``)
are plain numbers in ``--unit`` (default mm) or strings with a unit ("1.2 m"); angles are
rad unless a unit is given ("0.5 deg"). Outputs are SI (m, rad) in JSON, mm / mrad in the
tables.
"""
from __future__ import annotations

import json
from pathlib import Path
from typing import Optional, Tuple

import numpy as np
import typer
from rich.table import Table

from wingalign.model.errors import InputError
from wingalign.cli.common import CellArg, DistributionOpt, DurationOpt, RateOpt, app, console, err_console, handles_input_errors, load_cell_arg

__all__ = ["measure_cmd", "fk_cmd", "plan_cmd", "measure_files", "measurement_dict", "parse_lock", "parse_posture"]

_LENGTH_DOF = ("x", "y", "z")


# ---------------------------------------------------------------------------
# Parsing command-line values
# ---------------------------------------------------------------------------


def _value(text: str, kind: str, unit: str, what: str) -> float:
    """A number (in ``unit`` for lengths, rad for angles) or a string with its own unit."""
    from wingalign.model.units import UnitError, to_si

    s = text.strip()
    try:
        x = float(s)
    except ValueError:
        try:
            return to_si(s, kind)
        except UnitError as exc:
            raise InputError(f"{what} = {text!r}: {exc}") from None
    if not np.isfinite(x):
        raise InputError(f"{what} = {text!r}: not a finite number")
    if kind == "length":
        from wingalign.metrology.pointfile import length_unit

        return x * length_unit(unit)
    return x


def parse_lock(text: Optional[str], unit: str = "mm") -> dict:
    """``"z,theta"`` or ``"z=0.5,theta=-0.022"`` -> {dof: SI value} (unlisted value: 0)."""
    from wingalign.metrology.fit import DOF

    if not text:
        return {}
    out = {}
    for item in text.split(","):
        item = item.strip()
        if not item:
            continue
        name, _, val = item.partition("=")
        name = name.strip().lower()
        if name not in DOF:
            raise InputError(f"--lock {item!r}: unknown degree of freedom {name!r} (choose from {', '.join(DOF)})")
        if name in out:
            raise InputError(f"--lock: {name!r} given twice")
        kind = "length" if name in _LENGTH_DOF else "angle"
        out[name] = _value(val, kind, unit, f"--lock {name}") if val.strip() else 0.0
    return out


def parse_posture(text: str, unit: str = "mm") -> np.ndarray:
    """``"x,y,z,phi,theta,psi"`` (lengths in ``unit``, angles in rad) -> (6,) SI posture."""
    parts = [p for p in text.split(",")]
    if len(parts) != 6:
        raise InputError(f"--target-posture {text!r}: expected 6 comma-separated values x,y,z,phi,theta,psi, got {len(parts)}")
    names = ("x", "y", "z", "phi", "theta", "psi")
    return np.array([_value(p, "length" if i < 3 else "angle", unit, f"--target-posture {names[i]}") for i, p in enumerate(parts)])


# ---------------------------------------------------------------------------
# The measurement (shared by measure and plan)
# ---------------------------------------------------------------------------


def measure_files(nominal, measured, *, unit="mm", lock=None, k=3.0, reject=False, max_reject=1, frame=None,
                  allow_missing=False, reference=None):
    """Read the point files and fit the posture. Returns (fit, registration or None, pairs, mon_pairs)."""
    from wingalign.metrology import fit as metrology
    from wingalign.metrology.pointfile import pair_points, read_points

    nom = read_points(nominal, unit)
    meas = read_points(measured, unit)
    pairs = pair_points(nom, meas, allow_missing=allow_missing)
    kw = dict(nominal_cov=pairs.nominal_cov, lock=lock, k=k, reject=reject, max_reject=max_reject, reference=reference)
    if frame is None:
        fit = metrology.fit_points(pairs.names, pairs.nominal, pairs.measured, pairs.cov, **kw)
        return fit, None, pairs, None
    mn = read_points(frame[0], unit)
    mm = read_points(frame[1], unit)
    mpairs = pair_points(mn, mm, allow_missing=allow_missing)
    reg = metrology.register(mpairs.names, mpairs.nominal, mpairs.measured, mpairs.cov, k=k, reject=reject, max_reject=max_reject)
    fit = metrology.registered_fit(reg, pairs.names, pairs.nominal, pairs.measured, pairs.cov, **kw)
    return fit, reg, pairs, mpairs


def _fit_block(fit) -> dict:
    return {
        "rms": fit.rms,
        "max": fit.max,
        "residuals": {n: float(d) for n, d in zip(fit.names, fit.distance)},
        "residual_vectors": {n: e for n, e in zip(fit.names, fit.residual)},
        "normalized": {n: (None if not np.isfinite(z) else float(z)) for n, z in zip(fit.names, fit.normalized)},
        "flagged": list(fit.flagged),
        "rejected": list(fit.rejected),
        "rejected_residuals": {n: d for n, (d, _) in fit.rejected_at.items()},
        "rejected_scores": {n: z for n, (_, z) in fit.rejected_at.items()},
        "points": list(fit.names),
        "sigma_source": fit.sigma_source,
        "variance_factor": fit.variance_factor,
        "dof": fit.dof,
        "condition": fit.condition,
        "notes": list(fit.notes),
    }


def measurement_dict(fit, reg=None, pairs=None, mpairs=None, *, files=None, unit="mm") -> dict:
    """The JSON object of ``measure --json`` (SI: m, rad)."""
    from wingalign.metrology.fit import COVARIANCE_ORDER, euler313_covariance

    d = {
        "position": fit.X,
        "euler313": fit.euler313,
        "quaternion": fit.quaternion,
        "posture": fit.U,
        **_fit_block(fit),
        "k": fit.k,
        "covariance": fit.covariance,
        "covariance_order": list(COVARIANCE_ORDER),
        "covariance_frame": "{F}: x, y, z the position of the {M} origin (m); rx, ry, rz a small rotation about "
                            "the {F} axes (rad), R = exp([r]x) R_fit",
        "covariance_euler313": euler313_covariance(fit.R, fit.covariance),
        "std": np.sqrt(np.clip(np.diag(fit.covariance), 0, None)),
        "locked": fit.lock,
        "missing": {"nominal_only": list(pairs.nominal_only) if pairs else [], "measured_only": list(pairs.measured_only) if pairs else []},
        "unit": unit,
        "files": files or {},
        "registration": None,
    }
    if reg is not None:
        mf = reg.monuments
        from wingalign.metrology.fit import small_euler313
        from wingalign.core.rotations import matrix_to_quaternion

        d["registration"] = {
            "position": reg.X,
            "euler313": small_euler313(reg.R),
            "quaternion": matrix_to_quaternion(reg.R),
            "covariance": reg.covariance,
            "frame": "the tracker frame {T} in {F}: position of its origin, rotation {T} -> {F}; residuals in {T}",
            **_fit_block(mf),
            "missing": {"nominal_only": list(mpairs.nominal_only), "measured_only": list(mpairs.measured_only)} if mpairs else {},
        }
    return d


def _json_text(obj) -> str:
    from wingalign.io.jsonplain import to_plain

    return json.dumps(to_plain(obj), indent=1, allow_nan=False)


def _input_files(nominal, measured, frame) -> dict:
    """The "files" entry of the measurement JSON: the point files given, as str."""
    files = {"nominal": str(nominal), "measured": str(measured)}
    if frame:
        files.update(monuments_nominal=str(frame[0]), monuments_measured=str(frame[1]))
    return files


def _warn_measurement(fit, reg, pairs, mpairs) -> None:
    """Warnings of a measurement on stderr: points in one file only, outliers, rejections, notes."""
    _warn_missing(mpairs, "monuments: ")
    _warn_missing(pairs)
    if reg is not None:
        _warn_fit(reg.monuments, "monument ")
    _warn_fit(fit)


def _warn_fit(fit, label="") -> None:
    for n, z, dist in zip(fit.names, fit.normalized, fit.distance):
        if np.isfinite(z) and z > fit.k:
            err_console.print(
                f"[yellow]warning:[/] {label}point {n!r}: residual {dist * 1e3:.4f} mm is a {z:.1f}-sigma deviation "
                f"(> k = {fit.k:g}){'' if fit.rejected else '; --reject drops the worst such point and refits'}",
                highlight=False, soft_wrap=True)
    for n in fit.rejected:
        d, z = fit.rejected_at[n]
        err_console.print(f"[yellow]rejected:[/] {label}point {n!r} (residual {d * 1e3:.4f} mm, a {z:.1f}-sigma deviation, "
                          f"before it was dropped)", highlight=False, soft_wrap=True)
    for note in fit.notes:
        err_console.print(f"[yellow]note:[/] {label}{note}", highlight=False, soft_wrap=True)
    if fit.sigma_source == "residuals" and fit.dof <= 0:
        err_console.print(f"[yellow]note:[/] {label}no redundancy (dof = {fit.dof}): the covariance cannot be estimated from residuals", highlight=False)


def _warn_missing(pairs, label=""):
    if pairs is not None and (pairs.nominal_only or pairs.measured_only):
        err_console.print(f"[yellow]warning:[/] {label}fitted {len(pairs.names)} common points; in one file only: "
                          f"{', '.join(pairs.nominal_only + pairs.measured_only)}", highlight=False, soft_wrap=True)


def _residual_table(fit, title) -> Table:
    tab = Table(title=title)
    for col in ("point", "dx (mm)", "dy (mm)", "dz (mm)", "|e| (mm)", "score (sigma)", ""):
        tab.add_column(col, justify="right")
    for n, e, dist, z in zip(fit.names, fit.residual, fit.distance, fit.normalized):
        tab.add_row(n, *(f"{v * 1e3:+.4f}" for v in e), f"{dist * 1e3:.4f}", "-" if not np.isfinite(z) else f"{z:.2f}",
                    "OUTLIER" if n in fit.flagged else "")
    return tab


def _print_fit(fit, reg=None) -> None:
    if reg is not None:
        mf = reg.monuments
        console.print(_residual_table(mf, "tracker registration: monument residuals ({T})"))
        console.print(f"tracker origin in {{F}}: {np.array2string(reg.X * 1e3, precision=3)} mm; "
                      f"rms {mf.rms * 1e3:.4f} mm, max {mf.max * 1e3:.4f} mm", highlight=False)
    console.print(_residual_table(fit, "wing points: residuals ({F})"))
    std = np.sqrt(np.clip(np.diag(fit.covariance), 0, None))
    ang = fit.euler313
    console.print(f"position X: {np.array2string(fit.X * 1e3, precision=4)} mm  (1-sigma {np.array2string(std[:3] * 1e3, precision=4)} mm)", highlight=False)
    console.print(f"Euler 313 (phi, theta, psi): {np.array2string(ang, precision=6)} rad", highlight=False)
    console.print(f"quaternion (x, y, z, w): {np.array2string(fit.quaternion, precision=8)}; "
                  f"rotation 1-sigma about {{F}} x, y, z: {np.array2string(std[3:] * 1e3, precision=4)} mrad", highlight=False)
    console.print(f"rms {fit.rms * 1e3:.4f} mm, max {fit.max * 1e3:.4f} mm over {len(fit.names)} points; "
                  f"sigmas from {fit.sigma_source}" + (f", variance factor {fit.variance_factor:.3g}" if fit.sigma_source == "file" else ""),
                  highlight=False)
    if fit.lock:
        console.print("locked: " + ", ".join(f"{n} = {v:g}" for n, v in fit.lock.items()) + " (SI)", highlight=False)


# ---------------------------------------------------------------------------
# Commands
# ---------------------------------------------------------------------------

_UNIT = typer.Option("mm", "--unit", help="Length unit of the point files and of plain numbers on the command line.")
_LOCK = typer.Option(None, "--lock", help="Locked DOF: x,y,z,rx,ry,rz or phi,theta,psi, e.g. 'z,theta' or 'z=0,theta=-0.022' (value default 0).")
_REJECT = typer.Option(False, "--reject", help="Drop the worst point scoring above k sigma and refit.")
_MAXREJ = typer.Option(1, "--max-reject", min=0, help="With --reject: at most this many points are dropped (one at a time).")
_K = typer.Option(3.0, "--k", help="Outlier threshold, in sigmas.")
_FRAME = typer.Option(None, "--frame", help="MONUMENTS_NOMINAL.csv MONUMENTS_MEASURED.csv: register the tracker to the floor monuments first.")
_MISSING = typer.Option(False, "--allow-missing", help="Fit the common points when some names are in one file only.")
_JSON = typer.Option(False, "--json", help="Print one JSON object (SI units) on stdout.")


@app.command("measure")
@handles_input_errors
def measure_cmd(
    nominal: Path = typer.Argument(..., help="Nominal points in the wing frame {M} (CSV name,x,y,z[,sigma|sx,sy,sz])."),
    measured: Path = typer.Argument(..., help="Measured points in {F} (or in the tracker frame with --frame)."),
    unit: str = _UNIT,
    as_json: bool = _JSON,
    lock: Optional[str] = _LOCK,
    reject: bool = _REJECT,
    max_reject: int = _MAXREJ,
    k: float = _K,
    frame: Optional[Tuple[Path, Path]] = _FRAME,
    allow_missing: bool = _MISSING,
):
    """The wing posture from laser-tracker points: weighted rigid fit, residuals, covariance."""
    locks = parse_lock(lock, unit)
    fit, reg, pairs, mpairs = measure_files(nominal, measured, unit=unit, lock=locks, k=k, reject=reject,
                                            max_reject=max_reject, frame=frame, allow_missing=allow_missing)
    _warn_measurement(fit, reg, pairs, mpairs)
    if as_json:
        files = _input_files(nominal, measured, frame)
        typer.echo(_json_text(measurement_dict(fit, reg, pairs, mpairs, files=files, unit=unit)))
    else:
        _print_fit(fit, reg)


@app.command("fk")
@handles_input_errors
def fk_cmd(
    cell: Path = typer.Argument(..., help="Cell file (TOML)."),
    joints: Path = typer.Argument(..., help="Joint readings: one row of 3N values per line (P1 x, y, z, P2 ...), optional header."),
    unit: str = _UNIT,
    threshold: str = typer.Option("0.1 mm", "--threshold", help="Rigidity residual above which a row is flagged (plain number: --unit)."),
    as_json: bool = _JSON,
):
    """The posture from joint readings, with each row's rigidity residual (exit 1 if a row is flagged)."""
    from wingalign.core.kinematics import forward_kinematics
    from wingalign.metrology.pointfile import read_joint_rows
    from wingalign.core.rotations import matrix_to_euler313

    c = load_cell_arg(cell)
    thr = _value(threshold, "length", unit, "--threshold")
    if not thr > 0:
        raise InputError(f"--threshold = {threshold!r}: must be a positive length")
    rows = read_joint_rows(joints, c.names, unit)
    fk = forward_kinematics(c, rows.joint)
    # Euler output continuous row to row: each row's branch and phi at theta = 0 from the previous
    ang = np.empty((len(fk.R), 3))
    ref = c.move.start[3:]
    for i, R in enumerate(fk.R):
        ang[i] = matrix_to_euler313(R, reference=ref)
        ref = ang[i]
    U = np.concatenate([fk.X, ang], axis=1)
    worst = fk.residual.max(-1)
    flagged = worst > thr
    suspects = [_suspect(c, rows.joint[i], thr) if flagged[i] else None for i in range(len(U))]
    out = {
        "cell": c.name,
        "threshold": thr,
        "rows": [
            {
                "line": ln,
                **({"t": float(rows.t[i])} if rows.t is not None else {}),
                "posture": U[i],
                "residual": {n: float(r) for n, r in zip(c.names, fk.residual[i])},
                "rms": float(fk.rms[i]),
                "max": float(worst[i]),
                "largest_at": c.names[int(np.argmax(fk.residual[i]))],
                "fault": bool(flagged[i]),
                "suspect": suspects[i],
            }
            for i, ln in enumerate(rows.lines)
        ],
        "faults": [int(ln) for ln, f in zip(rows.lines, flagged) if f],
    }
    if as_json:
        typer.echo(_json_text(out))
    else:
        tab = Table(title=f"{c.name}: posture from joint readings ({joints})")
        for col in ("line", "X (mm)", "phi, theta, psi (mrad)", "rms (mm)", "max (mm)", ""):
            tab.add_column(col, justify="right")
        for i, ln in enumerate(rows.lines):
            tab.add_row(str(ln), ", ".join(f"{v * 1e3:.3f}" for v in U[i, :3]), ", ".join(f"{v * 1e3:.3f}" for v in U[i, 3:]),
                        f"{fk.rms[i] * 1e3:.4f}", f"{worst[i] * 1e3:.4f}", "FAULT?" if flagged[i] else "")
        console.print(tab)
    for i in np.flatnonzero(flagged):
        who = (f"suspect {suspects[i]} (the others are rigid without it)" if suspects[i]
               else f"largest residual at {c.names[int(np.argmax(fk.residual[i]))]}" + (
                   "; with 3 positioners the faulty one cannot be singled out" if c.n == 3 else ""))
        err_console.print(
            f"[yellow]warning:[/] {joints}: line {rows.lines[i]}: rigidity residual {worst[i] * 1e3:.4f} mm > {thr * 1e3:g} mm: "
            f"probable positioner fault ({who})", highlight=False, soft_wrap=True)
    if flagged.any():
        raise typer.Exit(1)


def _suspect(c, joint, thr):
    """The one positioner without which the others are rigid (N >= 4), else None.

    joint: (N, 3) one row, m. With N = 3 removing a positioner leaves 2 points, which are
    always rigid: no positioner can be singled out.
    """
    from wingalign.core.kinematics import from_joint, rigid_fit

    if c.n < 4:
        return None
    q = from_joint(c, joint)
    hits = []
    for i in range(c.n):
        keep = np.arange(c.n) != i
        R, X = rigid_fit(c.attach[keep], q[keep])
        if np.linalg.norm(c.attach[keep] @ R.T + X - q[keep], axis=-1).max() <= thr:
            hits.append(c.names[i])
    return hits[0] if len(hits) == 1 else None


@app.command("plan")
@handles_input_errors
def plan_cmd(
    cell: Optional[Path] = CellArg,
    measured: Tuple[Path, Path] = typer.Option(..., "--measured", help="NOMINAL.csv MEASURED.csv: the wing points, nominal ({M}) and measured."),
    target_posture: Optional[str] = typer.Option(None, "--target-posture", help="Target posture 'x,y,z,phi,theta,psi' (lengths in --unit, angles in rad)."),
    target: Optional[Path] = typer.Option(None, "--target", help="Point file: where the nominal points must be in {F} at the end of the move."),
    out: Path = typer.Option(Path("out/plan"), "--out", "-o", help="Results folder (written atomically)."),
    path: Optional[str] = typer.Option(None, "--path", help="Orientation path: geodesic (default for plans from measurements) or euler313."),
    distribution: str = DistributionOpt,
    rate: Optional[float] = RateOpt,
    duration: Optional[float] = DurationOpt,
    figures: bool = typer.Option(True, help="Write displacement.png and torque.png."),
    report: bool = typer.Option(False, "--report", help="Also write report.html (plots, 3D animation, summary, fit residuals)."),
    unit: str = _UNIT,
    lock: Optional[str] = _LOCK,
    reject: bool = _REJECT,
    max_reject: int = _MAXREJ,
    k: float = _K,
    frame: Optional[Tuple[Path, Path]] = _FRAME,
    allow_missing: bool = _MISSING,
):
    """Plan the move from the measured posture to a target, then write everything simulate writes."""
    from wingalign.metrology import fit as metrology
    from wingalign.metrology.pointfile import pair_points, read_points
    from wingalign.io.results import write_json
    from wingalign.cli.runs import apply_move_options, run_and_write

    c = load_cell_arg(cell)
    if target_posture is not None and target is not None:
        raise InputError("give either --target-posture or --target, not both")
    locks = parse_lock(lock, unit)
    target_info: dict
    if target is not None:
        tnom = read_points(measured[0], unit)
        tgt = read_points(target, unit)
        tp = pair_points(tnom, tgt, allow_missing=allow_missing)
        tfit = metrology.fit_points(tp.names, tp.nominal, tp.measured, tp.cov)
        Uf = tfit.U
        target_info = {"source": str(target), "posture": Uf, "rms": tfit.rms, "max": tfit.max,
                       "residuals": {n: float(d) for n, d in zip(tfit.names, tfit.distance)}}
        if tfit.max > 1e-3:
            err_console.print(f"[yellow]warning:[/] {target}: the target points are not a rigid image of the nominal points "
                              f"(max residual {tfit.max * 1e3:.3f} mm)", highlight=False)
    elif target_posture is not None:
        Uf = parse_posture(target_posture, unit)
        target_info = {"source": "--target-posture", "posture": Uf}
    else:
        Uf = np.array(c.move.target, dtype=float)
        target_info = {"source": f"{c.source}: [move] to", "posture": Uf}
    fit, reg, pairs, mpairs = measure_files(measured[0], measured[1], unit=unit, lock=locks, k=k, reject=reject,
                                            max_reject=max_reject, frame=frame, allow_missing=allow_missing, reference=Uf[3:])
    _warn_measurement(fit, reg, pairs, mpairs)
    # start angles on the branch nearest the target's (an euler313 path then turns the short way)
    U0 = np.concatenate([fit.X, metrology.closest_euler313(fit.R, Uf[3:])])
    if path is None:
        path = (c.raw.get("move", {}) or {}).get("path", "geodesic")
    for arr in (U0, Uf):
        arr.setflags(write=False)
    c = c.with_move(start=U0, target=Uf)
    c = apply_move_options(c, rate=rate, duration=duration, path=path)
    obj = measurement_dict(fit, reg, pairs, mpairs, files=_input_files(measured[0], measured[1], frame), unit=unit)
    obj["start"] = U0
    obj["target"] = target_info
    obj["path"] = c.move.path

    def extra(tmp: Path) -> None:
        write_json(tmp / "measurement.json", obj)

    summary = {
        "measurement": {
            "file": "measurement.json",
            "points": len(fit.names),
            "rms_m": fit.rms,
            "max_m": fit.max,
            "flagged": list(fit.flagged),
            "rejected": list(fit.rejected),
            "start": U0,
            "target": Uf,
            "target_source": target_info["source"],
            "std": np.sqrt(np.clip(np.diag(fit.covariance), 0, None)),
            "registered": reg is not None,
        }
    }
    console.print(f"measured posture: X = {np.array2string(U0[:3] * 1e3, precision=4)} mm, "
                  f"Euler 313 = {np.array2string(U0[3:], precision=6)} rad (rms {fit.rms * 1e3:.4f} mm over {len(fit.names)} points); "
                  f"path {c.move.path}", highlight=False)
    run_and_write(c, out, distribution=distribution, figures=figures, extra_files=extra, extra_summary=summary, report=report)
