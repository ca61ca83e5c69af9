"""Monte Carlo of the servo simulation: runs with random drive gains, encoder offsets and friction.

:func:`monte_carlo` perturbs the kernel inputs of one :func:`~wingalign.servo.inputs.build_inputs`
call, runs the compiled kernel once per draw on a thread pool (the kernel releases the
GIL) without recording the time series, and gathers the peaks and stops per run in a
:class:`MonteCarlo`.

Arrays are run-leading, (M, N, 3) = (run, positioner, axis), SI units.
"""
from __future__ import annotations

import os
from concurrent.futures import ThreadPoolExecutor
from dataclasses import dataclass, field

import numpy as np

from wingalign.servo import kernel as K
from wingalign.servo.axes import ServoError
from wingalign.servo.inputs import KERNEL_INPUTS, build_inputs
from wingalign.servo.supervisor import REASONS

__all__ = ["MonteCarlo", "monte_carlo"]


@dataclass(frozen=True)
class MonteCarlo:
    """Monte Carlo runs with random gains, encoder offsets and friction.

    factors: dict of (M, N, 3) arrays: kp, kv, ki gain factors, friction factor;
    offset: (M, N, 3) encoder offsets, m. Results per run: max_following_error (M, N, 3) m,
    max_internal_force (M,) N, detected_at (M,) s (NaN: never), reason (M,) codes,
    cup_min (M, N, 3) least cup margins (hold, press, slip) N (NaN unchecked).
    settings: the spreads and seed.
    """

    factors: dict
    offset: np.ndarray
    max_following_error: np.ndarray
    max_internal_force: np.ndarray
    detected_at: np.ndarray
    stopped_at: np.ndarray
    reason: np.ndarray
    cup_min: np.ndarray
    settings: dict
    cell: object = field(repr=False, default=None)

    @property
    def runs(self) -> int:
        return len(self.max_internal_force)

    def summary(self) -> dict:
        fe = self.max_following_error.reshape(self.runs, -1).max(1)
        fi = self.max_internal_force
        cup_broken = np.nan_to_num(self.cup_min, nan=np.inf).reshape(self.runs, -1).min(1) < 0
        stopped = np.isfinite(self.detected_at)
        return {
            "runs": self.runs,
            "settings": self.settings,
            "max_following_error_m": _stats(fe),
            "max_internal_force_N": _stats(fi),
            "runs_stopped_by_supervisor": int(stopped.sum()),
            "stop_reasons": {str(REASONS[int(r)]): int((self.reason == r).sum()) for r in np.unique(self.reason[stopped])} if stopped.any() else {},
            "runs_with_cup_limit_broken": int(cup_broken.sum()),
            "cup_limits_checked": bool(self.cell.contact.present.any()) if self.cell is not None else None,
        }

    def table(self):
        """(columns, (M, C) array) of monte_carlo.csv, one row per run, SI."""
        names = self.cell.names
        cols, data = ["run"], [np.arange(self.runs)[:, None]]
        for key in ("kp", "kv", "ki", "friction"):
            cols += [f"{n}_{a}_{key}_factor" for n in names for a in "xyz"]
            data.append(self.factors[key].reshape(self.runs, -1))
        cols += [f"{n}_{a}_offset" for n in names for a in "xyz"]
        data.append(self.offset.reshape(self.runs, -1))
        cols += [f"{n}_{a}_max_err" for n in names for a in "xyz"]
        data.append(self.max_following_error.reshape(self.runs, -1))
        cols += ["max_internal", "detected_at", "stopped_at", "reason"]
        data += [self.max_internal_force[:, None], self.detected_at[:, None], self.stopped_at[:, None], self.reason[:, None].astype(float)]
        return cols, np.concatenate(data, axis=1)


def _stats(a) -> dict:
    return {"mean": float(np.mean(a)), "p50": float(np.percentile(a, 50)), "p95": float(np.percentile(a, 95)), "max": float(np.max(a)), "min": float(np.min(a))}


def monte_carlo(
    cell,
    runs: int = 100,
    faults=(),
    *,
    seed: int = 0,
    gain_spread: float = 0.3,
    offset_spread: float = 5e-6,
    friction_spread: float = 0.5,
    progress=None,
    workers: int | None = None,
    **options,
) -> MonteCarlo:
    """``runs`` servo simulations with random drive gains, encoder offsets and friction.

    Each gain of each axis is scaled by a factor uniform in [1 - gain_spread, 1 + gain_spread],
    each encoder reads an offset uniform in [-offset_spread, offset_spread] m from t = 0,
    each friction coefficient is scaled by a factor uniform in [1 - friction_spread,
    1 + friction_spread]; numpy's default_rng(seed). The runs go in parallel on ``workers``
    threads (default: the CPU count; the compiled kernel releases the GIL);
    progress(done, total) is called after each run. options: as :func:`build_inputs`.
    """
    _check_options(runs, gain_spread, friction_spread, offset_spread)
    base = build_inputs(cell, faults, seed=seed, **options)
    M = int(runs)
    fk, offset = _draw(M, cell.n, seed, gain_spread, friction_spread, offset_spread)
    max_error, cup_min, events = _run_parallel(base, _perturbed_tables(base, fk, offset), workers=workers, progress=progress)
    bad = events[:, K.EV_DIVERGED_AT] > 0
    if bad.any():
        from wingalign.servo.run import ServoDiverged

        first = int(np.flatnonzero(bad)[0])
        raise ServoDiverged(f"monte_carlo: {int(bad.sum())} of {M} runs diverged (first: run {first})", float(events[first, K.EV_DIVERGED_AT]))
    settings = {"seed": seed, "gain_spread": gain_spread, "offset_spread_m": offset_spread, "friction_spread": friction_spread, "faults": [f.spec for f in base.faults], "period_s": base.period, "substeps": base.substeps, "duration_s": (base.n_ticks - 1) * base.period}
    return MonteCarlo(
        factors=fk,
        offset=offset,
        max_following_error=max_error,
        max_internal_force=events[:, K.EV_MAX_INTERNAL_FORCE],
        detected_at=np.where(np.isfinite(events[:, K.EV_DETECTED_AT]), events[:, K.EV_DETECTED_AT], np.nan),
        stopped_at=np.where(np.isfinite(events[:, K.EV_STOPPED_AT]), events[:, K.EV_STOPPED_AT], np.nan),
        reason=events[:, K.EV_REASON].astype(int),
        cup_min=cup_min,
        settings=settings,
        cell=cell,
    )


def _check_options(runs, gain_spread, friction_spread, offset_spread) -> None:
    if int(runs) != runs or runs < 1:
        raise ServoError(f"monte_carlo: runs = {runs!r} must be a positive integer")
    for nm, v, hi in (("gain_spread", gain_spread, 1.0), ("friction_spread", friction_spread, 1.0), ("offset_spread", offset_spread, np.inf)):
        if not (0 <= v < hi):
            raise ServoError(f"monte_carlo: {nm} = {v!r} must be in [0, {hi})")


def _draw(M: int, N: int, seed: int, gain_spread: float, friction_spread: float, offset_spread: float):
    """The random draws: ({kp, kv, ki, friction: (M, N, 3) factors}, (M, N, 3) encoder offsets m)."""
    rng = np.random.default_rng(seed)
    fk = {key: rng.uniform(1 - gain_spread, 1 + gain_spread, (M, N, 3)) for key in ("kp", "kv", "ki")}
    fk["friction"] = rng.uniform(1 - friction_spread, 1 + friction_spread, (M, N, 3))
    offset = rng.uniform(-offset_spread, offset_spread, (M, N, 3))
    return fk, offset


def _perturbed_tables(base, fk, offset):
    """Per-run copies of the kernel's ``axis_params``, ``axis_faults`` and ``integrator0``
    with the draws applied: (M, N, 3, AXIS_SLOTS), (M, N, 3, FAULT_SLOTS), (M, N, 3). An
    encoder offset adds to a faulty one."""
    M = offset.shape[0]
    axis_params = np.repeat(base.axis_params[None], M, axis=0)
    axis_params[..., K.AXIS_KP] *= fk["kp"]
    axis_params[..., K.AXIS_KV] *= fk["kv"]
    axis_params[..., K.AXIS_KI] *= fk["ki"]
    axis_params[..., K.AXIS_FRICTION] *= fk["friction"]
    axis_faults = np.repeat(base.axis_faults[None], M, axis=0)
    has_offset = np.isfinite(axis_faults[..., K.FAULT_OFFSET_AT])
    axis_faults[..., K.FAULT_OFFSET] = np.where(has_offset, axis_faults[..., K.FAULT_OFFSET] + offset, offset)
    axis_faults[..., K.FAULT_OFFSET_AT] = np.where(has_offset, axis_faults[..., K.FAULT_OFFSET_AT], 0.0)
    integrator0 = np.repeat(base.integrator0[None], M, axis=0)
    return {"axis_params": axis_params, "axis_faults": axis_faults, "integrator0": integrator0}


def _run_parallel(base, per_run, *, workers, progress):
    """Run the kernel once per run on a thread pool, without records; per_run: kernel
    inputs by name (:data:`~wingalign.servo.inputs.KERNEL_INPUTS`), each with a leading
    run axis (M, ...), that replace those of ``base``.

    Returns max_error (M, N, 3) m, cup_min (M, N, MARGIN_SLOTS) N, events (M, EV_SLOTS)."""
    M = next(iter(per_run.values())).shape[0]
    N = base.cell.n
    max_error = np.zeros((M, N, 3))
    cup_min = np.zeros((M, N, K.MARGIN_SLOTS))
    events = np.zeros((M, K.EV_SLOTS))
    if workers is None:
        workers = max(1, os.cpu_count() or 1)
    shared = dict(zip(KERNEL_INPUTS, base.kernel_args()))
    unused_axes, unused_force, unused_scalars = np.empty((1, N, 3, K.AXIS_REC_SLOTS)), np.empty((1, N, 3)), np.empty((1, K.REC_SLOTS))

    def one(m):
        args = {**shared, **{name: table[m] for name, table in per_run.items()}}
        # the kernel releases the GIL (nogil): the threads run in parallel
        K.simulate_kernel(*(args[name] for name in KERNEL_INPUTS), base.substeps, base.n_ticks, False, unused_axes, unused_force, unused_scalars, max_error[m], cup_min[m], events[m])
        return m

    if progress is not None:
        progress(0, M)
    done = 0
    with ThreadPoolExecutor(max_workers=workers) as pool:
        for _ in pool.map(one, range(M)):
            done += 1
            if progress is not None:
                progress(done, M)
    return max_error, cup_min, events
