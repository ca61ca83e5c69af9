"""Reading a planned move back from a results folder of ``simulate`` or ``plan``.

The folder's ``summary.json`` says the move (start, target, duration, path, rate) and
the cell it was planned for; ``trajectory.csv`` holds its joints. :func:`read_plan`
re-plans that move on the given cell and checks that it is the same plan: the axis
names of the CSV must be the cell's (a plan for another cell is refused), and the
re-planned joints must equal the CSV's within ``tolerance`` (a plan made with another
geometry is refused). Every problem is a :class:`PlanFolderError` (exit 2) naming the
file, the key or column, and the value.
"""
from __future__ import annotations

import csv
import json
from pathlib import Path

import numpy as np

from wingalign.model.errors import InputError

__all__ = ["PlanFolderError", "read_plan"]


class PlanFolderError(InputError):
    """A --plan folder that cannot be used."""


def _summary(folder: Path) -> dict:
    p = folder / "summary.json"
    try:
        s = json.loads(p.read_text())
    except FileNotFoundError:
        raise PlanFolderError(f"{folder}: no summary.json (expected a results folder of wingalign simulate or plan)") from None
    except (OSError, ValueError) as exc:
        raise PlanFolderError(f"{p}: not a summary.json ({exc})") from None
    for key in ("start", "target", "duration_s"):
        if key not in s:
            raise PlanFolderError(f"{p}: key {key!r} missing")
    return s


def _joints(folder: Path, names) -> tuple[np.ndarray, np.ndarray]:
    """(t (T,), joint (T, N, 3)) of trajectory.csv; the P_A_q columns must be the cell's axes."""
    p = folder / "trajectory.csv"
    try:
        with open(p, newline="") as fh:
            head = next(csv.reader(fh))
    except FileNotFoundError:
        raise PlanFolderError(f"{folder}: no trajectory.csv") from None
    except (OSError, StopIteration) as exc:
        raise PlanFolderError(f"{p}: cannot read the header ({exc})") from None
    have = [c[: -len("_q")] for c in head if c.endswith("_q")]
    want = [f"{n}_{a}" for n in names for a in "xyz"]
    if have != want:
        extra = sorted(set(have) - set(want))
        raise PlanFolderError(f"{p}: the plan's axes {', '.join(h.replace('_', '.') for h in have)} are not the cell's "
                              f"{', '.join(w.replace('_', '.') for w in want)}" + (f" ({', '.join(e.replace('_', '.') for e in extra)} unknown)" if extra else "")
                              + ": a plan for another cell")
    try:
        data = np.loadtxt(p, delimiter=",", skiprows=1, ndmin=2)
    except ValueError as exc:
        raise PlanFolderError(f"{p}: not a table of numbers ({exc})") from None
    cols = [head.index(f"{w}_q") for w in want]
    return data[:, head.index("t")], data[:, cols].reshape(len(data), -1, 3)


def read_plan(folder, cell, *, tolerance: float = 1e-6):
    """The cell with the folder's move, and the re-planned :class:`~wingalign.core.simulate.Run`.

    tolerance: m, largest accepted difference of the re-planned joints from the CSV's.
    Returns (cell with the move, run at the folder's rate).
    """
    from wingalign.core.simulate import simulate

    folder = Path(folder)
    if not folder.is_dir():
        raise PlanFolderError(f"--plan {folder}: not a folder")
    s = _summary(folder)
    t, joint = _joints(folder, cell.names)
    try:
        start = np.array(s["start"], dtype=float)
        target = np.array(s["target"], dtype=float)
        duration = float(s["duration_s"])
        rate = float(s.get("rate_Hz") or cell.move.rate)
    except (TypeError, ValueError) as exc:
        raise PlanFolderError(f"{folder / 'summary.json'}: start/target/duration_s/rate_Hz are not numbers ({exc})") from None
    if start.shape != (6,) or target.shape != (6,):
        raise PlanFolderError(f"{folder / 'summary.json'}: start and target must be 6 numbers each")
    c = cell.with_move(start=start, target=target, duration=duration, rate=rate, path=s.get("path", cell.move.path))
    run = simulate(c)
    if run.joint.shape != joint.shape:
        raise PlanFolderError(f"{folder / 'trajectory.csv'}: {len(t)} rows; the move re-planned on this cell has {len(run.t)}")
    d = np.abs(run.joint - joint)
    if d.max() > tolerance:
        kt, i, k = np.unravel_index(np.argmax(d), d.shape)
        raise PlanFolderError(f"{folder / 'trajectory.csv'}: column {cell.names[i]}_{'xyz'[k]}_q at t = {t[kt]:g} s differs by {d.max() * 1e3:.4g} mm "
                              f"from the move re-planned on {cell.name!r}: the plan was made with another cell geometry")
    return c, run
