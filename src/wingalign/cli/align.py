"""``wingalign align``: measure, correct and re-measure until the wing is in tolerance, on record.

Parsing and printing only; the loop is :mod:`wingalign.session`.
"""
from __future__ import annotations

import getpass
import math
import os
from pathlib import Path
from typing import Optional

import typer
from rich.live import Live
from rich.markup import escape
from rich.table import Table

from wingalign.cli.common import (CellArg, DistributionChoice, JsonOpt, PathChoice, app, choice, console, err_console, finish, handles_input_errors,
                                  json_mode, load_cell_arg)
from wingalign.cli.runs import duration_value, parse_lock, parse_max_rms, parse_posture, parse_value as _value
from wingalign.model.errors import InputError

__all__ = ["align_cmd", "parse_tolerance", "parse_errors", "parse_noise", "parse_move_sigma"]


def parse_tolerance(text: str, unit: str, confidence: float, stop: float = 0.99):
    """``"0.05 mm"`` or ``"0.05 mm, 0.01 deg"`` -> Tolerance (position m, angle rad or None;
    confidence, and the stop level of :mod:`wingalign.session.decide`)."""
    from wingalign.session.tolerance import Tolerance

    parts = [p.strip() for p in text.split(",") if p.strip()]
    if not 1 <= len(parts) <= 2:
        raise InputError(f"--tolerance {text!r}: expected a length, optionally then an angle ('0.05 mm' or '0.05 mm, 0.01 deg')")
    from wingalign.model.bounds import bounded, bounded_or_none

    pos = _value(parts[0], "length", unit, "--tolerance position")
    ang = _value(parts[1], "angle", unit, "--tolerance angle") if len(parts) == 2 else None
    pos = bounded("tolerance.position", pos, "--tolerance", shown=parts[0])
    ang = bounded_or_none("tolerance.angle", ang, "--tolerance angle", shown=parts[-1])
    confidence = bounded("confidence", confidence, "--confidence")
    if not confidence <= stop < 1:
        raise InputError(f"--stop-confidence {stop!r}: a probability from --confidence ({confidence:g}) up to, not including, 1")
    return Tolerance(position=pos, angle=ang, confidence=confidence, stop=stop)


def parse_errors(text: str, unit: str) -> tuple:
    """``--sim-errors "0.2 mm, 0.002 deg"`` (or "0") -> (position m, angle rad)."""
    parts = [p.strip() for p in text.split(",") if p.strip()]
    if parts == ["0"]:
        return (0.0, 0.0)
    if len(parts) != 2:
        raise InputError(f"--sim-errors {text!r}: expected 'POSITION, ANGLE' sigmas (e.g. '0.2 mm, 0.002 deg') or 0")
    pos, ang = _value(parts[0], "length", unit, "--sim-errors position"), _value(parts[1], "angle", unit, "--sim-errors angle")
    if pos < 0 or ang < 0:
        raise InputError(f"--sim-errors {text!r}: sigmas must be >= 0")
    return (pos, ang)


def parse_noise(text: str, unit: str) -> tuple:
    """``--sim-noise "15 um, 6 um"`` (MPE constant, MPE per metre of range; or "0") -> (m, m/m)."""
    parts = [p.strip() for p in text.split(",") if p.strip()]
    if parts == ["0"]:
        return (0.0, 0.0)
    if len(parts) != 2:
        raise InputError(f"--sim-noise {text!r}: expected 'CONSTANT, PER_METRE' of the tracker's MPE (e.g. '15 um, 6 um' "
                         "meaning 15 um + 6 um per metre of range) or 0")
    a, b = (_value(p, "length", unit, "--sim-noise") for p in parts)
    if a < 0 or b < 0:
        raise InputError(f"--sim-noise {text!r}: must be >= 0")
    return (a, b)


def parse_move_sigma(text: str, unit: str):
    """``--move-sigma "3 um, 3 urad, 0.2 %"`` (position, angle, fraction of the move; 1 sigma
    per axis) -> :class:`~wingalign.session.estimate.MoveUncertainty`."""
    from wingalign.session.estimate import MoveUncertainty

    parts = [p.strip() for p in text.split(",") if p.strip()]
    if len(parts) != 3:
        raise InputError(f"--move-sigma {text!r}: expected 'POSITION, ANGLE, FRACTION' (1 sigma per axis of a correcting "
                         "move, e.g. '3 um, 3 urad, 0.2 %')")
    pos, ang = _value(parts[0], "length", unit, "--move-sigma position"), _value(parts[1], "angle", unit, "--move-sigma angle")
    frac_text = parts[2]
    try:
        frac = float(frac_text[:-1]) / 100.0 if frac_text.endswith("%") else float(frac_text)
    except ValueError:
        raise InputError(f"--move-sigma {text!r}: the fraction {frac_text!r} is not a number (e.g. '0.2 %' or 0.002)") from None
    if not all(math.isfinite(v) and v >= 0 for v in (pos, ang, frac)):
        raise InputError(f"--move-sigma {text!r}: sigmas and fraction must be finite and >= 0")
    return MoveUncertainty(position=pos, angle=ang, fraction=frac)


_UNIT = typer.Option("mm", "--unit", help="Length unit of the point files and of plain numbers on the command line.")
_LOCK = typer.Option(None, "--lock", help="Locked DOF of the fit, as 'wingalign measure --lock'.")
_REJECT = typer.Option(False, "--reject", help="Drop the worst point scoring above k sigma and refit.")
_MAXREJ = typer.Option(1, "--max-reject", min=0, help="With --reject: at most this many points are dropped.")
_K = typer.Option(3.0, "--k", help="Outlier threshold, in sigmas.")
_MISSING = typer.Option(False, "--allow-missing", help="Fit the common points when some names are in one file only.")


class _Display:
    """The live view of the iterations (deviation shrinking) and the current move."""

    def __init__(self, live: bool):
        self.rows: list = []
        self.status = ""
        self.live = Live(self._table(), console=console, refresh_per_second=4, transient=False) if live else None

    def _table(self) -> Table:
        t = Table(title="alignment session" + (f": {escape(self.status)}" if self.status else ""))
        from wingalign.model.display import angle_unit

        for c in ("iteration", "why measured", "largest deviation (mm)", f"angle ({angle_unit()})", "confidence", "in tolerance",
                  "next", "plan", "move"):
            t.add_column(c, justify="right")
        for r in self.rows:
            t.add_row(*[escape(str(v)) for v in r])
        return t

    def event(self, kind: str, info: dict) -> None:
        from wingalign.model.display import format_angle

        if kind == "measuring" and info.get("waiting_for"):
            self.status = f"iteration {info['number']}: waiting for {info['waiting_for']}"
            if self.live is None:
                console.print(escape(self.status), highlight=False, soft_wrap=True)
        elif kind == "measured":
            ps = info["measured"].reading.points
            if info["measured"].reading.source != "virtual tracker" and ps.description:  # how the tracker's file was read
                err_console.print(f"read {escape(str(info['measured'].reading.source))}: {escape(ps.description)}", highlight=False, soft_wrap=True)
            d = info["measured"].deviation
            self.rows.append([info["number"], info["measured"].reason, f"{d.max * 1e3:.4f}", format_angle(d.angle, with_unit=False),
                              f"{d.confidence:.3f}", "yes" if d.in_tolerance else "no", info["step"].words, "", ""])
            self.status = f"iteration {info['number']} measured"
        elif kind == "planned":
            planned = info["planned"]
            self.rows[-1][7] = planned.decision.label
            self.status = f"iteration {info['number']} planned: {planned.decision.headline()}"
        elif kind == "executing":
            self.rows[-1][8] = "moving"
            self.status = f"iteration {info['number']}: moving"
        elif kind == "executed":
            rec = info["record"]
            self.rows[-1][8] = "done" if rec.completed else f"stopped: {rec.stop_reason}"
        elif kind == "feasibility":
            feas = info["feasibility"]
            (console if feas.ok else err_console).print(escape(feas.words), highlight=False, soft_wrap=True)
        elif kind == "refused":
            err_console.print(f"[yellow]refused:[/] {escape(info['message'])}", highlight=False, soft_wrap=True)
        if self.live is not None:
            self.live.update(self._table())
        elif kind == "measured":
            r = self.rows[-1]
            j = info["measured"].joined
            seen = "" if j is None else (f"; {escape(j.name)} measured too" + ("" if j.moved is None else
                                         f", moved {j.moved['translation'] * 1e3:.4f} mm since the last measurement")
                                      + ("" if j.estimate is None else "; it moved: its estimate starts again" if j.estimate.reset
                                         else f" (its estimate of {j.estimate.still} readings)"))
            console.print(f"iteration {r[0]} (measured {escape(r[1])}): largest deviation {r[2]} mm, confidence {r[4]}, "
                          f"in tolerance {r[5]}; next: {escape(r[6])}{seen}", highlight=False)
        elif kind == "executed":
            console.print(f"iteration {self.rows[-1][0]}: move {escape(str(self.rows[-1][8]))}", highlight=False)

    def __enter__(self):
        if self.live is not None:
            self.live.__enter__()
        return self

    def __exit__(self, *exc):
        if self.live is not None:
            self.live.__exit__(*exc)


def _approver(mode_approve: bool, operator: str, to_stderr: bool = False):
    """approve(planned, measured) -> name or None: asks on the terminal when ``mode_approve``
    (on stderr with ``to_stderr``: --json keeps stdout for the JSON document)."""
    def approve(planned, measured):
        if not mode_approve:
            return operator
        tight = planned.check.tightest or {}
        out = err_console if to_stderr else console
        out.print(f"plan: move {measured.deviation.max * 1e3:.4f} mm worst point to the target in "
                      f"{planned.parameters['duration']:g} s; tightest margin "
                      f"{tight.get('margin_pct', float('nan')):.1f} % ({escape(str(tight.get('positioner', '-')))} "
                      f"{escape(str(tight.get('quantity', '-')))})", highlight=False)
        out.print(f"verdict: [bold]{escape(planned.decision.headline())}[/]", highlight=False, soft_wrap=True)
        return operator if typer.confirm("send this move to the controller?", default=False, err=to_stderr) else None
    return approve


def _sim_settings(unit, seed, errors, noise, start, faults, speed):
    from wingalign.session.connect import SimSettings

    sp = None if start is None else tuple(parse_posture(start, unit).tolist())
    return SimSettings(seed=seed, errors=parse_errors(errors, unit), noise=parse_noise(noise, unit), start_posture=sp,
                       faults=tuple(f for f in (faults or []) if f and f != "none"), speed=math.inf if speed <= 0 else speed)


@app.command("align")
@handles_input_errors
def align_cmd(
    cell: Optional[Path] = CellArg,
    nominal: Optional[Path] = typer.Option(None, "--nominal", help="Nominal points of the wing in {M} (point file); the target points."),
    target_posture: Optional[str] = typer.Option(None, "--target-posture", help="Target posture 'x,y,z,phi,theta,psi' (lengths in --unit, angles with their unit: '0,0,0,0.02 deg,0,0'). Default: the cell's move target."),
    db: Optional[str] = typer.Option(None, "--db", help="Records database: a SQLite file (or sqlite:///PATH) or postgresql://USER@HOST:PORT/DB. Default: wingalign.db beside the cell."),
    tracker: str = typer.Option("sim", "--tracker", help="'sim' (the virtual tracker) or the folder a real tracker drops its point files into."),
    tracker_timeout: float = typer.Option(600.0, "--tracker-timeout", help="Seconds to wait for a new point file in the tracker folder."),
    controller: str = typer.Option("sim", "--controller", help="'sim' (the virtual cell, in process) or an OPC UA endpoint opc.tcp://host:port."),
    user: Optional[str] = typer.Option(None, "--user", help="OPC UA user name."),
    password_env: str = typer.Option("WINGALIGN_PASSWORD", "--password-env", help="Environment variable holding the OPC UA password."),
    security: Optional[Path] = typer.Option(None, "--security", help="Folder of 'wingalign controller --make-certificates' (Basic256Sha256 Sign & Encrypt)."),
    sim_start_posture: Optional[str] = typer.Option(None, "--sim-start-posture", help="The virtual wing's true start posture, six values in the units of --target-posture. Default: the cell's move start."),
    sim_seed: int = typer.Option(0, "--sim-seed", help="Seed of the virtual cell's calibration errors and tracker noise."),
    sim_errors: str = typer.Option("0.2 mm, 0.002 deg", "--sim-errors", help="Calibration sigmas of the virtual cell: 'POSITION, ANGLE', or 0."),
    sim_noise: str = typer.Option("15 um, 6 um", "--sim-noise", help="Virtual tracker MPE: 'CONSTANT, PER_METRE' (ASME B89.4.19 style, MPE = 2 sigma), or 0."),
    sim_fault: Optional[list[str]] = typer.Option(None, "--sim-fault", help="Servo fault of the virtual cell on every move (as 'wingalign servo --fault'), repeatable; 'none' clears the recorded ones on --resume."),
    sim_speed: float = typer.Option(0.0, "--sim-speed", help="Simulated seconds per wall second (0: as fast as possible)."),
    join: Optional[Path] = typer.Option(None, "--join", help="Join file (TOML, docs/join.md): align to the mating part measured each iteration, its key characteristics each in its zone (instead of --target-posture)."),
    join_fit: str = typer.Option("tolerance", "--join-fit", help="The wing's target from the characteristics: 'tolerance' (minimise the largest normalised zone deviation) or 'least-squares' (weighted by the zones)."),
    sim_mating_error: Optional[str] = typer.Option(None, "--sim-mating-error", help="The virtual mating part's error from its nominal: 'x,y,z,rx,ry,rz' (translation, then a rotation vector; lengths in --unit, angles with their unit: '0.5 mrad')."),
    sim_mating_drift: Optional[str] = typer.Option(None, "--sim-mating-drift", help="The virtual mating part's drift per measurement, six values as --sim-mating-error."),
    margin: Optional[str] = typer.Option(None, "--margin", help="Margin every limit of a correction must keep, e.g. '10%' (as 'check --margin'; default 0 %).", show_default=False),
    max_rms: str = typer.Option("1 mm", "--max-rms", help="Largest fit rms from which a correction may be planned (plain number: --unit); above it the plan's verdict is NO-GO. 'none': no gate."),
    tolerance: str = typer.Option("0.1 mm", "--tolerance", help="Tolerance on the position of every target point, optionally then an angle: '0.05 mm' or '0.05 mm, 0.01 deg'."),
    confidence: float = typer.Option(0.95, "--confidence", help="Probability (from the fit's covariance) with which the wing must be shown in tolerance."),
    max_iterations: int = typer.Option(5, "--max-iterations", min=0, help="Most correcting moves."),
    stop_confidence: float = typer.Option(0.99, "--stop-confidence", help="While measurements are left, the session stops only at this probability; between --confidence and it, it measures again to confirm (equal to --confidence: stop at the first look that passes)."),
    max_measurements: int = typer.Option(10, "--max-measurements", min=1, help="Most tracker uses (every measurement counts: the first, after a move, to confirm, to average)."),
    move_sigma: str = typer.Option("3 um, 3 urad, 0.2 %", "--move-sigma", help="Stated 1-sigma error of a correcting move per axis: 'POSITION, ANGLE, FRACTION of the move' (servo positioning, calibration)."),
    approve: Optional[bool] = typer.Option(None, "--approve/--yes", help="Ask before each move, showing the plan's verdict (default for a real controller), or not (default for sim)."),
    operator: Optional[str] = typer.Option(None, "--operator", help="Operator name recorded (default: the login name)."),
    resume: Optional[int] = typer.Option(None, "--resume", help="Continue session ID (it measures first: the wing may have moved)."),
    duration: Optional[str] = typer.Option(None, "--duration", help="Duration of a correcting move: seconds or a time with its unit ('90 s'); default the cell's move.duration."),
    rate: Optional[float] = typer.Option(None, "--rate", help="Samples per second of the check (default the cell's move.rate)."),
    path: PathChoice = typer.Option("geodesic", "--path", help="Orientation path of a correction: geodesic or euler313."),
    distribution: DistributionChoice = typer.Option("min-norm", "--distribution", help="Force distribution checked: min-norm or optimal."),
    unit: str = _UNIT,
    nominal_unit: Optional[str] = typer.Option(None, "--nominal-unit", help="Length unit of the nominal point file (default: the file's own '# Units:' line or header, else --unit)."),
    measured_unit: Optional[str] = typer.Option(None, "--measured-unit", help="Length unit of the tracker folder's files (default: each file's own, else --unit)."),
    lock: Optional[str] = _LOCK,
    reject: bool = _REJECT,
    max_reject: int = _MAXREJ,
    k: float = _K,
    allow_missing: bool = _MISSING,
    as_json: bool = JsonOpt,
    part_temperature: Optional[str] = typer.Option(None, "--part-temperature", help="The wing's temperature with its unit ('25 degC'), with the cell's [wing] cte; default each measured file's '# part temperature:' line."),
    fit_scale: bool = typer.Option(False, "--fit-scale", help="Fit the scale of the nominal points at each measurement (and report the temperature it implies)."),
    sim_part_temperature: Optional[str] = typer.Option(None, "--sim-part-temperature", help="The virtual wing's temperature ('25 degC'; default 20 degC): it is grown by the cell's [wing] cte and the virtual tracker reports it."),
):
    """Measure, fit, plan, check, execute and re-measure until the wing is in tolerance; every step on record.

    Exit 0 in tolerance; 1 not reached within --max-iterations, or stopped; 2 bad input; 3 link lost.
    --json: the session as recorded ('sessions show' without the measurements) with the verdict.
    """
    from wingalign.session.connect import parse_db
    from wingalign.session.records import open_records

    json_mode(as_json)
    if db is None:
        db = (Path(cell).parent if cell is not None else Path.cwd()) / "wingalign.db"
    shown = parse_db(db).shown  # a bad --db is refused before anything else
    password = _password(password_env, user)
    if resume is not None:
        with open_records(db) as rec:
            code = _resume(rec, resume, approve=approve, operator=operator, sim_fault=sim_fault, user=user, password=password,
                           tracker_timeout=tracker_timeout, security=security, as_json=as_json)
            _end(rec, resume, code, as_json)
    if nominal is None:
        raise InputError("--nominal NOMINAL.csv is required (the wing's points in {M}), unless --resume")
    # everything is read and checked before the database is opened: bad input leaves nothing behind
    setup, sim = _new_setup(cell, nominal, target_posture, tolerance, confidence, max_iterations, duration, rate, path,
                            distribution, unit, lock, reject, max_reject, k, allow_missing, controller, sim_start_posture, sim_seed,
                            sim_errors, sim_noise, sim_fault, sim_speed, margin, max_rms,
                            join=(join, join_fit, sim_mating_error, sim_mating_drift), max_measurements=max_measurements,
                            move_sigma=move_sigma, stop_confidence=stop_confidence, part_temperature=part_temperature,
                            fit_scale=fit_scale, sim_part_temperature=sim_part_temperature, nominal_unit=nominal_unit)
    if measured_unit is not None:
        from wingalign.metrology.pointfile import length_unit

        length_unit(measured_unit)  # refused before anything is connected or opened
    if tracker == "sim" and sim is not None and setup.join is None:
        _can_show(setup, sim)  # the virtual tracker's model is known: refused before the database opens
    link, vc = _connect(setup, controller, tracker, sim, user, password, security, as_json=as_json, db=shown)
    tracker = tracker if tracker == "sim" else str(Path(tracker).resolve())  # recorded so: --resume from anywhere
    source = _source(tracker, vc, measured_unit or unit, tracker_timeout)
    with open_records(db) as rec:
        code, sid = _new(rec, setup, sim, link, source, tracker, tracker_timeout, controller, user, approve, operator, unit, as_json,
                         measured_unit=measured_unit)
        _end(rec, sid, code, as_json)


def _password(password_env: str, user: Optional[str]) -> Optional[str]:
    """The OPC UA password from the environment variable ``password_env``; an unset one is
    bad input (exit 2) when ``--user`` needs it, not a lost link."""
    password = os.environ.get(password_env)
    if user is not None and password is None:
        raise InputError(f"--password-env {password_env}: the environment variable is not set (the OPC UA password of --user {user!r})")
    return password


def _end(rec, sid, code: int, as_json: bool):
    """End with the one verdict line of the session as recorded (also with -q), its exit
    code ``code``; with --json, the session as recorded with its verdict instead."""
    from wingalign.check.verdict import session_verdict
    from wingalign.session.query import show_session

    d = show_session(rec, sid, full=False)
    verdict = session_verdict(d["outcome"], d["stop_reason"], code)
    finish(verdict, {**d, "records": str(rec.url)} if as_json else None)


def _new_setup(cell_arg, nominal, target_posture, tolerance, confidence, max_iterations, duration, rate, path, distribution, unit,
               lock, reject, max_reject, k, allow_missing, controller, sim_start, seed, errors, noise, faults, speed, margin=None,
               max_rms="1 mm", join=(None, "tolerance", None, None), max_measurements=10, move_sigma="3 um, 3 urad, 0.2 %",
               stop_confidence=0.99, *, part_temperature=None, fit_scale=False, sim_part_temperature=None, nominal_unit=None):
    """(Setup, SimSettings or None) from the command line; InputError for anything wrong.
    join: (--join, --join-fit, --sim-mating-error, --sim-mating-drift)."""
    import numpy as np

    from wingalign.check.verdict import parse_margin, require_samples
    from wingalign.metrology.pointfile import read_points
    from wingalign.session.steps import FitOptions, PlanOptions, Setup

    from wingalign.model.bounds import bounded, bounded_or_none

    c = load_cell_arg(cell_arg)
    max_iterations = bounded("max_iterations", max_iterations, "--max-iterations")
    max_reject = bounded("max_reject", max_reject, "--max-reject")
    rate = bounded_or_none("rate", rate, "--rate")
    bounded("sim_speed", speed, "--sim-speed")
    if controller != "sim":
        from wingalign.execute.serve import check_endpoint

        check_endpoint(controller, option="--controller")
    path, distribution, duration = choice(path), choice(distribution), duration_value(duration)
    if path not in ("geodesic", "euler313"):
        raise InputError(f"--path {path!r}: geodesic or euler313")
    if distribution not in ("min-norm", "optimal"):
        raise InputError(f"--distribution {distribution!r}: min-norm or optimal")
    if duration is not None and not duration > 0:
        raise InputError(f"--duration {duration!r}: must be a positive number of seconds")
    if rate is not None and not rate > 0:
        raise InputError(f"--rate {rate!r}: must be a positive number of samples per second")
    require_samples(int(round((c.move.duration if duration is None else duration) * (c.move.rate if rate is None else rate))) + 1,
                    "a correcting move")  # refused before the database opens (a session would record it refused)
    nom = read_points(nominal, nominal_unit, default=unit, option="--nominal-unit" if nominal_unit else "--unit")
    target = parse_posture(target_posture, unit) if target_posture else np.array(c.move.target, dtype=float)
    tol = parse_tolerance(tolerance, unit, confidence, stop_confidence)
    setup = Setup(cell=c, nominal=nom, target=target, tolerance=tol,
                  fit=FitOptions(lock=parse_lock(lock, unit), k=k, reject=reject, max_reject=max_reject, allow_missing=allow_missing,
                                 max_rms=parse_max_rms(max_rms, unit), part_temperature=_temperature(part_temperature, "--part-temperature", c),
                                 fit_scale=fit_scale),
                  plan=PlanOptions(duration=duration, rate=rate, path=path, distribution=distribution, margin=parse_margin(margin)),
                  max_iterations=max_iterations, max_measurements=int(max_measurements), move=parse_move_sigma(move_sigma, unit),
                  join=_join(join, target_posture, nom, unit))
    sim = _sim_settings(unit, seed, errors, noise, sim_start, faults, speed) if controller == "sim" else None
    if sim is not None and setup.join is not None:
        from dataclasses import replace

        sim = replace(sim, **{k: None if v is None else tuple(parse_six(v, unit, f"--sim-{k.replace('_', '-')}").tolist())
                              for k, v in (("mating_error", join[2]), ("mating_drift", join[3]))})
    elif join[2] is not None or join[3] is not None:
        raise InputError("--sim-mating-error and --sim-mating-drift place the virtual cell's mating part: they need --join and "
                         "--controller sim")
    if sim_part_temperature is not None:
        if sim is None:
            raise InputError("--sim-part-temperature is the virtual wing's: it needs --controller sim")
        from dataclasses import replace

        from wingalign.virtual.cell import wing_scale

        sim = replace(sim, part_temperature=_temperature(sim_part_temperature, "--sim-part-temperature", c))
        wing_scale(c, sim.part_temperature)  # refused now (no cte) rather than once the database is open
    if sim is not None and sim.faults:
        from wingalign.servo.faults import parse_faults

        parse_faults(sim.faults, c.names)
    return setup, sim


def parse_six(text: str, unit: str, option: str):
    """``"2 mm,1 mm,-1.5 mm,0.5 mrad,0.3 mrad,-0.8 mrad"`` (a translation, then a rotation
    vector) -> (6,) m, rad; plain lengths in ``unit``; an angle needs its unit (a bare non-zero
    angle is refused showing both readings: model.units.angle_value)."""
    import numpy as np

    parts = [p.strip() for p in text.split(",")]
    if len(parts) != 6 or not all(parts):
        raise InputError(f"{option} {text!r}: expected six values 'x,y,z,rx,ry,rz' (a translation, then a rotation vector), "
                         "e.g. '2 mm,1 mm,-1.5 mm,0.5 mrad,0.3 mrad,-0.8 mrad'")
    return np.array([_value(p, "length" if i < 3 else "angle", unit, option) for i, p in enumerate(parts)])


def _join(join, target_posture, nominal, unit):
    """The session's :class:`~wingalign.session.join.Join` of --join (None without)."""
    path, method = join[0], choice(join[1])
    if path is None:
        if method != "tolerance":
            raise InputError("--join-fit chooses how the target comes from a join file: it needs --join")
        return None
    if target_posture:
        raise InputError("--join and --target-posture: give one (with --join the target comes from the mating part, measured "
                         "each iteration; the wing's nominal is the cell's [move] to)")
    from wingalign.session.join import load_join

    return load_join(path, nominal, unit=unit, method=method)


def _temperature(text, option, cell):
    """A temperature option with its unit -> K (None for None); a part temperature needs the cell's cte."""
    from wingalign.model.units import UnitError, to_si

    if text is None:
        return None
    try:
        T = to_si(text.strip(), "temperature")
    except UnitError as exc:
        raise InputError(f"{option} = {text!r}: {exc} (e.g. '25 degC')") from None
    if not T > 0:
        raise InputError(f"{option} = {text!r}: below absolute zero")
    if option == "--part-temperature" and cell.cte is None:
        raise InputError(f"{option} {text}: the cell file gives no [wing] cte (e.g. cte = \"23.1e-6 1/K\") to compensate with")
    return T


def _can_show(setup, sim) -> None:
    """InputError (exit 2, nothing written) when the virtual tracker's model says the
    tolerance cannot be shown within --max-measurements (wingalign.session.decide)."""
    from wingalign.session.decide import expected_covariance, feasibility
    from wingalign.virtual.tracker import TrackerSpec, points_in_cell

    spec = TrackerSpec(mpe_constant=sim.noise[0], mpe_per_metre=sim.noise[1])
    sigma = spec.sigma(points_in_cell(setup.nominal.xyz, setup.target))
    if not (sigma > 0).all():
        return  # a noiseless tracker: the fit's sigma comes from its residuals, known only after measuring
    feas = feasibility(setup, expected_covariance(setup, sigma), setup.max_measurements, setup.move)
    if not feas.ok:
        raise InputError(feas.words)


def _connect(setup, controller, tracker, sim, user, password, security=None, *, as_json=False, db=None):
    from wingalign.execute.link import LinkLost
    from wingalign.session.connect import make_link

    if tracker == "sim" and controller != "sim":
        raise InputError("--tracker sim measures the virtual cell: it needs --controller sim (give the folder a real tracker writes into)")
    try:
        link, vc = make_link(controller, setup.cell, sim, user=user, password=password, security=security)
        _attach(vc, setup, sim)
        return link, vc
    except LinkLost as exc:
        err_console.print(f"[bold red]link lost:[/] {escape(str(exc))}", highlight=False, soft_wrap=True)
        if as_json:  # no session was begun
            from wingalign.check.verdict import combine, link_lost

            finish(combine(link_lost(str(exc))), {"id": None, "outcome": None, "controller": controller, "records": str(db)})
        raise typer.Exit(3) from None


def _attach(vc, setup, sim) -> None:
    """The virtual cell's mating part, when the session has a join."""
    if vc is not None and setup.join is not None:
        from wingalign.session.join import attach_mating

        attach_mating(vc, setup.join, sim.mating_error, sim.mating_drift)


def _source(tracker, vc, unit, timeout):
    from wingalign.session.connect import make_source

    from wingalign.model.bounds import bounded

    timeout = bounded("timeout", timeout, "--tracker-timeout")
    return make_source(tracker, vc, unit=unit, timeout=timeout)


def _new(rec, setup, sim, link, source, tracker, tracker_timeout, controller, user, approve, operator, unit, as_json=False, *,
         measured_unit=None) -> tuple:
    from wingalign.session.recorder import DatabaseRecorder
    from wingalign.session.resume import session_info

    who = operator or getpass.getuser()
    recorder = DatabaseRecorder(rec)
    settings = {"unit": unit, "sim": None if sim is None else sim.to_dict(), "tracker_timeout": tracker_timeout,
                "user": user, "approve": approve, **({} if measured_unit is None else {"measured_unit": measured_unit})}
    sid = recorder.begin_session(session_info(setup, operator=who, tracker=tracker, controller=controller, settings=settings))
    console.print(f"session {sid} in {escape(str(rec.url))}", highlight=False)
    err_console.print(f"read {escape(setup.nominal.source)}: {escape(setup.nominal.description)}", highlight=False, soft_wrap=True)
    ask = (controller != "sim") if approve is None else approve
    return _run(setup, source, link, recorder, ask, who, controller, {}, as_json), sid


def _resume(rec, sid, *, approve, operator, sim_fault, user, password, tracker_timeout, security=None, as_json=False) -> int:
    from wingalign.execute.link import LinkLost
    from wingalign.session.connect import SimSettings, make_link
    from wingalign.session.query import get_session
    from wingalign.session.recorder import DatabaseRecorder
    from wingalign.session.records import effective_outcome
    from wingalign.session.resume import resume_point, setup_from_session

    with rec.session() as s:
        row = get_session(s, sid)
        state = effective_outcome(row, rec)
        if state == "running":
            raise InputError(f"--resume {sid}: the session is running (process {row.owner_pid} on {row.owner_host})")
        if state == "in_tolerance":
            raise InputError(f"--resume {sid}: the session already ended in tolerance")
        setup = setup_from_session(row)
        settings = dict(row.settings or {})
        tracker, controller = row.tracker, row.controller
    recorder = DatabaseRecorder(rec)
    who = operator or getpass.getuser()
    row = recorder.resume_session(sid, who)
    with rec.session() as s:
        point = resume_point(get_session(s, sid))
    sim = None
    if controller == "sim":
        sim = SimSettings.from_dict(settings.get("sim") or {})
        if sim_fault:
            from dataclasses import replace

            sim = replace(sim, faults=tuple(f for f in sim_fault if f and f != "none"))
            recorder.event("sim_faults", who, {"faults": list(sim.faults)})
    from wingalign.session.connect import make_virtual_cell

    vc = make_virtual_cell(setup.cell, sim, last_joint=point["last_joint"]) if sim is not None else None
    try:
        link, vc = make_link(controller, setup.cell, sim, virtual_cell=vc, user=user or settings.get("user"), password=password,
                             security=security)
        _attach(vc, setup, sim)
    except LinkLost as exc:
        recorder.end_session("stopped", f"link lost: {exc}", 3)
        err_console.print(f"[bold red]link lost:[/] {escape(str(exc))}", highlight=False, soft_wrap=True)
        return 3
    source = _source(tracker, vc, settings.get("measured_unit") or settings.get("unit", "mm"), tracker_timeout)
    console.print(f"resuming session {sid} at iteration {point['first_number']} ({point['moves_done']} moves made); measuring first",
                  highlight=False)
    ask = (controller != "sim") if approve is None else approve
    return _run(setup, source, link, recorder, ask, who, controller, point, as_json)


class _Interrupt:
    """Ctrl-C: during a move, a controlled stop of the axes (the move ends stopped and is
    recorded); otherwise (measuring, planning, asking) the session stops at once."""

    def __init__(self):
        self.moving = False
        self.requested = False

    def __call__(self, signum, frame):
        if self.moving and not self.requested:
            self.requested = True
            return
        raise KeyboardInterrupt

    def event(self, kind, info):
        if kind == "executing":
            self.moving = True
        elif kind == "executed":
            self.moving = False


def _run(setup, source, link, recorder, ask, who, controller, point, as_json=False) -> int:
    import signal

    from wingalign.session.loop import align

    intr = _Interrupt()
    old = signal.signal(signal.SIGINT, intr)
    try:
        with _Display(console.is_terminal and not ask and not as_json) as disp:
            def on_event(kind, info):
                intr.event(kind, info)
                disp.event(kind, info)

            out = align(setup, source, link, recorder, approve=_approver(ask, who, as_json), controller=controller,
                        first_number=point.get("first_number", 0), moves_done=point.get("moves_done", 0),
                        measurements_done=point.get("measurements_done", 0), on_event=on_event,
                        should_stop=lambda: intr.requested)
    except KeyboardInterrupt:
        recorder.end_session("stopped", "interrupted by the operator (Ctrl-C)", 1)
        err_console.print("[bold red]stopped:[/] interrupted by the operator (Ctrl-C); the session is recorded as stopped "
                          "(--resume continues it)", highlight=False)
        return 1
    finally:
        signal.signal(signal.SIGINT, old)
        link.close()
    _final_table(out, setup)
    if out.exit_code:
        from wingalign.station.answer import state_words

        err_console.print(f"[bold red]{escape(state_words(out.outcome))}:[/] {escape(out.reason or '')}", highlight=False, soft_wrap=True)
    return out.exit_code


def _final_table(out, setup) -> None:
    from wingalign.station.answer import state_words

    t = Table(title=f"session result: {escape(state_words(out.outcome))} ({out.moves} correcting moves, {out.measurements} measurements)")
    from wingalign.model.display import angle_unit, format_angle

    for c in ("iteration", "why measured", "largest deviation (mm)", f"angle ({angle_unit()})", "confidence", "in tolerance", "next",
              "plan", "executed"):
        t.add_column(c, justify="right")
    for r in out.iterations:
        t.add_row(str(r["number"]), escape(str(r.get("measurement_reason", "-"))),
                  "-" if r.get("deviation_max") is None else f"{r['deviation_max'] * 1e3:.4f}",
                  "-" if r.get("angle") is None else format_angle(r["angle"], with_unit=False),
                  "-" if r.get("confidence") is None else f"{r['confidence']:.3f}", str(r.get("in_tolerance", "-")),
                  escape(str(r.get("next", "-"))), str(r["plan_verdict"] or "-"), str("-" if r["execution_completed"] is None else r["execution_completed"]))
    console.print(t)
    if out.last is not None:
        f, d = out.last.fit, out.last.deviation
        if out.last.joined is not None:
            console.print(f"last measurement: {len(f.names)} points, fit rms {f.rms * 1e3:.4f} mm (raw residuals), "
                          f"largest target-point deviation {d.max * 1e3:.4f} mm (from the target the mating part gives; the "
                          f"verdict is the zones'), in tolerance with confidence {d.confidence:.3f} (the least of the zones')",
                          highlight=False)
            _zones_table(out.last.joined)
        else:
            made = ", ".join(out.last.estimate.made_of) if out.last.estimate is not None else "the last measurement"
            console.print(f"last measurement: {len(f.names)} points, fit rms {f.rms * 1e3:.4f} mm (raw residuals); the estimate "
                          f"({escape(made)}): largest target-point deviation {d.max * 1e3:.4f} mm (tolerance "
                          f"{setup.tolerance.position * 1e3:g} mm), in tolerance with confidence {d.confidence:.3f}", highlight=False)


def _zones_table(joined) -> None:
    """The key characteristics of the last measurement, each in its zone (mm, {J})."""
    t = Table(title=f"key characteristics against {escape(joined.name)} (deviation and zone in mm, its frame {{J}})")
    for c in ("characteristic", "dx", "dy", "dz", "zone +-x, y, z", "used of zone", "in zone", "confidence"):
        t.add_column(c, justify="right")
    for c in joined.zones.to_list():
        d, z = (f"{v * 1e3:.4f}" for v in c["deviation"]), ", ".join(f"{v * 1e3:g}" for v in c["zone"])
        t.add_row(escape(c["name"]), *d, z, f"{c['normalised']:.2f}", "yes" if c["in_zone"] else "no", f"{c['confidence']:.3f}")
    console.print(t)
    moved = joined.moved
    console.print(f"{escape(joined.name)}: fit rms {joined.fit.rms * 1e3:.4f} mm; the wing's target from the characteristics "
                  f"({joined.target.method} fit, largest {joined.target.objective:.3f} of a zone)"
                  + ("" if moved is None else f"; it moved {moved['translation'] * 1e3:.4f} mm, {moved['rotation'] * 1e3:.4f} mrad "
                                              "since the previous measurement"), highlight=False)
