"""Running a study: one run (the whole alignment session on a virtual cell, no database),
batches of runs as Dask tasks, the table of results.

A run (:func:`run_one`): draw (:mod:`wingalign.study.draw`), build the virtual cell (the
drawn physics, calibration errors from the study's sigmas, the drawn start posture, the
study's tracker), align it with :func:`wingalign.session.loop.align` through an
in-process link and an in-memory recorder, every move approved (the study asks what the
process achieves, not what an operator decides), and keep one row:

=========================  =====================================================
``index``, ``seed``        the run and the study seed (redo: ``--only INDEX``)
``cell_seed``              the virtual cell's seed
``in_tolerance``           the session ended in tolerance: *shown* in tolerance
``true_in_tolerance``      the wing truly is in tolerance at the end (every
                           reference point within the tolerance of its target,
                           from the virtual cell's true posture)
``iterations``             correcting moves made (0: in tolerance as found)
``measurements``           tracker uses of the run (every measurement counts)
``final_deviation_m``      the largest distance of a reference point from its
                           target at the end, from the wing's *true* posture
``measured_deviation_m``   the same, as the last measurement judged it
``tolerance_floor_m``      the smallest tolerance the session could show at its
                           confidence with ``max_measurements`` (its floor test
                           after the first measurement; NaN with a join): a run
                           whose tolerance is below it is ``refused``
``peak_internal_force_N``  over every move (the controller's estimate)
``min_cup_margin``         the least cup margin over every move (NaN: unchecked)
``max_following_error_m``  over every move
``peak_torque_<axis>_Nm``  the largest |motor torque| of each axis over every move
``stopped``, ``stop_reason``  the session stopped (a limit, a stopped move, ...) and why
``outcome``                in_tolerance / not_reached / refused (the tolerance
                           cannot be shown) / stopped
``error``                  an exception's message (the run is kept, counted, not hidden)
``calibration_rank``       with ``calibration.calibrate``: the identified rank
``start_*``                the drawn start posture (m, rad)
``final_*``                the wing's true posture at the end (m, rad; NaN if the
                           run raised before the virtual cell stood)
``final_zone_fraction``    with a join: the largest |deviation| / half-width of the
                           key characteristics from the *true* postures of the wing
                           and the mating part at the end (<= 1: every one in its
                           zone); NaN without
``mating_*``               with a join: the mating part's drawn error (m, rad)
=========================  =====================================================

With a join (the study file's ``[join]``) the target is the mating part's: the
session measures it each iteration (:mod:`wingalign.session.join`); the
``final_deviation_m`` is then from the wing's nominal carried with the mating part's
true posture at its last measurement.

Batches (:func:`batches`): ``batch`` runs per Dask task; the default keeps at least
``TASKS_PER_WORKER`` tasks per worker (load balance, a progress bar that moves) and at
most ``MAX_BATCH`` runs per task; per-task overhead is measured in
``benchmarks/bench_study.py`` (docs/study.md). Rows are sorted by index: the table does not
depend on the order tasks finish in, nor on where they ran.
"""
from __future__ import annotations

import math
import os
import traceback
from pathlib import Path

import numpy as np

from wingalign.model.errors import InputError

from wingalign.study.draw import default_points, draw, study_cell, tracker_station

__all__ = ["run_one", "run_batch", "batches", "run_study", "columns", "TASKS_PER_WORKER", "MAX_BATCH", "START_COLUMNS",
           "FINAL_COLUMNS"]

TASKS_PER_WORKER = 4
MAX_BATCH = 25
START_COLUMNS = ("start_x", "start_y", "start_z", "start_phi", "start_theta", "start_psi")
FINAL_COLUMNS = tuple(c.replace("start_", "final_") for c in START_COLUMNS)
MATING_COLUMNS = ("mating_x", "mating_y", "mating_z", "mating_rx", "mating_ry", "mating_rz")


def columns(cell) -> list[str]:
    """The table's columns, in order."""
    axes = [f"{n}.{a}" for n in cell.names for a in "xyz"]
    return (["index", "seed", "cell_seed", "outcome", "in_tolerance", "true_in_tolerance", "iterations", "measurements",
             "final_deviation_m", "measured_deviation_m", "tolerance_floor_m",
             "peak_internal_force_N", "min_cup_margin", "max_following_error_m"] + [f"peak_torque_{a}_Nm" for a in axes]
            + ["stopped", "stop_reason", "error", "calibration_rank"] + list(START_COLUMNS) + list(FINAL_COLUMNS)
            + ["final_zone_fraction"] + list(MATING_COLUMNS))


def _nominal_points(cell, spec):
    from wingalign.metrology.pointfile import PointSet

    if spec.points is not None:
        names, pts = spec.point_names, np.asarray(spec.points, float)
    else:
        names, pts = default_points(cell)
    return PointSet(names=tuple(names), xyz=pts, sigma=None, lines=tuple(range(1, len(names) + 1)), source="<study points>", unit="mm")


def _true_deviation(vc, nominal, target) -> float:
    from wingalign.virtual.tracker import points_in_cell

    P = getattr(vc, "scale", 1.0) * nominal.xyz  # a warm wing's points as they are
    return float(np.linalg.norm(points_in_cell(P, vc.posture) - points_in_cell(P, target), axis=1).max())


def run_one(cell, spec, seed: int, index: int, *, true=None, model=None) -> dict:
    """One run of the study (cell: the nominal cell with the study's cell parameters).

    true: a given true geometry (a Cell whose base origins, yaws and ball centres the
    virtual cell takes) instead of one drawn from the study's calibration sigmas; the
    run's friction, gains, start and tracker noise are drawn as always. model: the cell
    the session plans with (e.g. the file ``wingalign calibrate`` wrote) instead of
    ``cell``. Both default to the study's own (what ``wingalign study`` runs)."""
    d = draw(cell, spec, seed, index)
    row = dict.fromkeys(columns(cell))
    row.update(index=int(index), seed=int(seed), cell_seed=d.cell_seed, stopped=False, stop_reason="", error="", measurements=0,
               true_in_tolerance=False,
               **{c: float(v) for c, v in zip(START_COLUMNS, d.start)}, **dict.fromkeys(FINAL_COLUMNS, math.nan),
               final_zone_fraction=math.nan, tolerance_floor_m=math.nan,
               **dict(zip(MATING_COLUMNS, [math.nan] * 6 if d.mating_error is None else map(float, d.mating_error))))
    records = []
    try:
        _session(cell, spec, d, row, records, true=true, model=model)
    except Exception as exc:  # noqa: BLE001 - a run that raises is a result to count, not to hide
        where = traceback.extract_tb(exc.__traceback__)[-1]
        row.update(outcome="error", in_tolerance=False, iterations=len(records), stopped=True, stop_reason="error",
                   measurements=row.get("measurements") or 0,
                   error=f"{type(exc).__name__}: {exc} (at {Path(where.filename).name}:{where.lineno})")
    _keep_records(row, cell, records)
    return row


def _session(cell, spec, d, row, records, *, true=None, model=None) -> None:
    """The virtual cell of draw ``d`` aligned by the session loop; fills ``row``; the
    execution records go into ``records`` as they come (true, model: see :func:`run_one`)."""
    from wingalign.execute.link import SimLink
    from wingalign.session.loop import align
    from wingalign.session.recorder import MemoryRecorder
    from wingalign.session.steps import PlanOptions, Setup
    from wingalign.session.tolerance import Tolerance
    from wingalign.session.tracker import VirtualSource
    from wingalign.virtual import CalibrationErrors, TrackerSpec, VirtualCell, VirtualTracker, true_cell

    tracker = TrackerSpec(station=tracker_station(cell, spec), mpe_constant=spec.mpe_constant, mpe_per_metre=spec.mpe_per_metre,
                          dropout=spec.dropout)
    # the true cell drawn as VirtualCell(physics, seed, errors) draws it, kept apart so that
    # the session may plan with another model (the calibrated cell)
    if true is None:
        true = true_cell(d.physics, CalibrationErrors(position=spec.position, angle=spec.angle), np.random.default_rng(d.cell_seed))
    else:
        true = d.physics.replace(base_origin=true.base_origin, base_yaw=true.base_yaw, attach=true.attach)
    vc = VirtualCell(true, seed=d.cell_seed, start_posture=d.start, tracker=tracker,
                     part_temperature=None if d.part_temperature == 293.15 else d.part_temperature)
    nominal = _nominal_points(cell, spec)
    target = np.asarray(cell.move.target, float)
    model = cell if model is None else model
    if spec.calibrate:
        from wingalign.study.calrun import calibrated_cell

        pl = _calibration_design(cell, spec, nominal)
        model, cres = calibrated_cell(cell, true, pl, nominal.xyz, nominal.names, VirtualTracker(tracker, np.random.default_rng([d.cell_seed, 2])))
        row["calibration_rank"] = cres.rank
    join = None
    if spec.join_file is not None:  # a fresh Join per run: it keeps the mating part's fits of this session
        from wingalign.session.join import attach_mating, load_join

        join = load_join(spec.join_file, nominal)
        attach_mating(vc, join, d.mating_error, spec.mating_drift)
    setup = Setup(cell=model, nominal=nominal, target=target, tolerance=Tolerance(position=spec.tolerance),
                  plan=PlanOptions(duration=spec.duration), max_iterations=spec.max_iterations,
                  max_measurements=spec.max_measurements, join=join)

    def on_event(kind, info):
        if kind == "executed":
            records.append(info["record"])
        elif kind == "measured":
            row["measurements"] = (row.get("measurements") or 0) + 1

    recorder = MemoryRecorder()
    recorder.begin_session({"study": True, "seed": row["seed"], "index": row["index"]})
    link = SimLink(vc)
    try:
        out = align(setup, VirtualSource(vc), link, recorder, approve=lambda planned, measured: "study", on_event=on_event)
    finally:
        link.close()
        if join is not None:
            target, row["final_zone_fraction"] = _true_join(vc, join, target)
        row["final_deviation_m"] = _true_deviation(vc, nominal, target)
        row["true_in_tolerance"] = bool(row["final_deviation_m"] <= spec.tolerance)
        row.update({c: float(v) for c, v in zip(FINAL_COLUMNS, vc.posture)})
    row.update(outcome=out.outcome, in_tolerance=out.outcome == "in_tolerance", iterations=int(out.moves),
               measurements=int(out.measurements),
               stopped=out.outcome in ("stopped", "refused"),
               stop_reason=(out.reason or "") if out.outcome in ("stopped", "refused") else "",
               measured_deviation_m=float(out.last.deviation.max) if out.last is not None else math.nan,
               tolerance_floor_m=float(out.feasibility.floor) if out.feasibility is not None else math.nan)


def _true_join(vc, join, nominal_target):
    """(the wing's true target (6,): its nominal carried with the mating part's true posture
    at its last measurement, the largest true |d| / t of the characteristics)."""
    from wingalign.core.rotations import euler313_to_matrix
    from wingalign.metrology.fit import closest_euler313
    from wingalign.metrology.joinfit import mapped_nominal
    from wingalign.metrology.zones import characteristic_deviation, normalised

    R_J, X_J = vc.mating.pose(max(vc.mating.measurements - 1, 0))
    Jn = join.spec.mating_posture
    R, X = mapped_nominal(R_J, X_J, euler313_to_matrix(Jn[3:]), Jn[:3], euler313_to_matrix(nominal_target[3:]), nominal_target[:3])
    U = vc.posture
    d = characteristic_deviation(euler313_to_matrix(U[3:]), U[:3], R_J, X_J, join.P, join.Mp, join.offset)
    return np.concatenate([X, closest_euler313(R, nominal_target[3:])]), float(normalised(d, join.zone).max())


_DESIGNS: dict = {}


def _calibration_design(cell, spec, nominal):
    """The calibration plan for this cell and study (computed once per process)."""
    from wingalign.study.calrun import design

    key = (cell.sha256, cell.name, spec.mpe_constant, spec.spacing, spec.distance, nominal.names)
    if key not in _DESIGNS:
        _DESIGNS[key] = design(cell, nominal.xyz, sigma=0.5 * (spec.mpe_constant + spec.mpe_per_metre * 6.0))
    return _DESIGNS[key]


def _keep_records(row, cell, records):
    axes = [f"{n}.{a}" for n in cell.names for a in "xyz"]
    row["peak_internal_force_N"] = max((r.peak_internal_force for r in records), default=0.0)
    margins = [r.min_cup_margin for r in records if r.min_cup_margin is not None]
    row["min_cup_margin"] = min(margins) if margins else math.nan
    row["max_following_error_m"] = max((r.max_following_error for r in records), default=0.0)
    peak = np.zeros(len(axes))
    for r in records:
        tq = np.asarray(r.feedback.get("act_torque", np.zeros((0, len(axes)))), float)
        if tq.size:
            peak = np.maximum(peak, np.abs(tq).max(axis=0))
    for a, v in zip(axes, peak):
        row[f"peak_torque_{a}_Nm"] = float(v)


def run_batch(cell, spec, seed: int, indices) -> list[dict]:
    """The runs ``indices`` in order (one Dask task)."""
    return [run_one(cell, spec, seed, int(i)) for i in indices]


def batches(indices, workers: int, batch: int | None = None) -> list[list[int]]:
    """Split run indices into tasks of ``batch`` runs (default: see the module text)."""
    idx = list(indices)
    if batch is None:
        batch = max(1, min(MAX_BATCH, math.ceil(len(idx) / (max(1, workers) * TASKS_PER_WORKER))))
    if batch < 1:
        raise ValueError(f"batch = {batch}: must be >= 1")
    return [idx[i:i + batch] for i in range(0, len(idx), batch)]


def _table(rows, cell) -> dict:
    rows = sorted(rows, key=lambda r: r["index"])
    return {c: [r[c] for r in rows] for c in columns(cell)}


class StudyIncomplete(Exception):
    """The study could not finish (its scheduler lost, a task failing after its retries):
    ``table`` holds the runs done (columns, sorted by index), ``reason`` why it stopped,
    ``total`` the runs asked for."""

    def __init__(self, table: dict, reason: str, total: int):
        super().__init__(reason)
        self.table, self.reason, self.total = table, reason, total


#: times Dask re-runs a task that raised (a worker lost mid-task is re-run on the others by
#: the scheduler itself, up to distributed.scheduler.allowed-failures times)
TASK_RETRIES = 2
#: default seconds to reach a remote scheduler (--connect-timeout)
CONNECT_TIMEOUT = 10.0


def _connect(scheduler: str, timeout: float):
    """A distributed.Client of the scheduler at ``scheduler``; InputError naming the address
    when it does not answer within ``timeout`` s."""
    from distributed import Client

    try:
        return Client(scheduler, timeout=timeout)
    except (OSError, TimeoutError) as exc:
        raise InputError(f"--scheduler {scheduler}: no Dask scheduler answered within {timeout:g} s "
                         f"({type(exc).__name__}); check the address and that the scheduler runs") from None


def run_study(cell, spec, seed: int, indices, *, scheduler: str = "local", workers: int | None = None, batch: int | None = None,
              progress=None, task=None, connect_timeout: float = CONNECT_TIMEOUT) -> dict:
    """Run the study's runs ``indices``; returns the table (dict of columns, sorted by index).

    cell: the cell file's cell (the study's cell parameters are applied here). scheduler:
    "serial" (in this process), "local" (a distributed.LocalCluster of ``workers``
    processes, default this machine's cores) or a scheduler address "tcp://HOST:8786".
    progress(done, total): called as runs finish. task: the batch function (default
    :func:`run_batch`; benchmarks pass a cheaper one to measure the overhead).
    connect_timeout: s to reach a remote scheduler (then InputError naming it). A task
    that raises is re-run (:data:`TASK_RETRIES`); a study that still cannot finish (the
    scheduler lost, a task failing every time) raises :class:`StudyIncomplete` with the
    runs done.
    """
    cell = study_cell(cell, spec)
    task = run_batch if task is None else task
    indices = list(indices)
    tell = progress or (lambda done, total: None)
    if scheduler == "serial":
        rows = []
        for b in batches(indices, 1, batch):
            rows += task(cell, spec, seed, b)
            tell(len(rows), len(indices))
        return _table(rows, cell)
    from distributed import Client, LocalCluster, as_completed

    cluster = None
    if scheduler == "local":
        n = workers or os.cpu_count() or 1
        cluster = LocalCluster(n_workers=n, threads_per_worker=1, processes=True, dashboard_address=":0", silence_logs=50)
        client = Client(cluster)
    else:
        client = _connect(scheduler, connect_timeout)
        n = len(client.scheduler_info().get("workers", {})) or 1
    rows = []
    try:
        cell_f = client.scatter(cell, broadcast=True)
        futs = [client.submit(task, cell_f, spec, seed, b, pure=False, retries=TASK_RETRIES) for b in batches(indices, n, batch)]
        for fut in as_completed(futs):
            try:
                rows += fut.result()
            except Exception as exc:  # noqa: BLE001 - the scheduler lost, a task failing after its retries: keep what is done
                raise StudyIncomplete(_table(rows, cell), f"{type(exc).__name__}: {exc}"[:300], len(indices)) from None
            tell(len(rows), len(indices))
        return _table(rows, cell)
    except StudyIncomplete:
        raise
    except (OSError, TimeoutError) as exc:  # the scheduler went away between the results
        raise StudyIncomplete(_table(rows, cell), f"{type(exc).__name__}: {exc}"[:300], len(indices)) from None
    finally:
        try:
            client.close(timeout=5)
        except Exception:  # noqa: BLE001 - closing a client whose scheduler is gone
            pass
        if cluster is not None:
            cluster.close()
