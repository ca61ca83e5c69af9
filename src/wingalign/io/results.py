"""Writing results folders: atomically, completely or not at all.

``atomic_folder(out)`` yields a temporary sibling folder; when the block ends without an
exception the temporary folder (holding the files already in ``out`` that were not
rewritten, plus the new ones) replaces ``out`` by renames. An interrupted or failed run
leaves ``out`` as it was.

The trajectory.csv / summary.json contract of ``simulate`` is written here.
"""
from __future__ import annotations

import contextlib
import json
import os
import shutil
import tempfile
from pathlib import Path

import numpy as np

from wingalign.io.jsonplain import to_plain

__all__ = ["atomic_folder", "write_csv", "write_json", "summary", "write_run"]


@contextlib.contextmanager
def atomic_folder(out: str | Path):
    """Context manager: yields a temporary folder Path that replaces ``out`` on success."""
    out = Path(out)
    out.parent.mkdir(parents=True, exist_ok=True)
    tmp = Path(tempfile.mkdtemp(prefix=f".{out.name}.tmp-", dir=out.parent))
    umask = os.umask(0)
    os.umask(umask)
    os.chmod(tmp, 0o777 & ~umask)  # mkdtemp makes 0700; a results folder is an ordinary folder
    try:
        yield tmp
        if out.exists():
            if not out.is_dir():
                raise NotADirectoryError(f"{out}: exists and is not a folder")
            for item in out.iterdir():  # keep other tools' files (report next to trajectory)
                if not (tmp / item.name).exists():
                    dst = tmp / item.name
                    if item.is_dir():
                        shutil.copytree(item, dst)
                    else:
                        shutil.copy2(item, dst)
            old = Path(tempfile.mkdtemp(prefix=f".{out.name}.old-", dir=out.parent))
            os.replace(out, old / out.name)
            os.replace(tmp, out)
            shutil.rmtree(old, ignore_errors=True)
        else:
            os.replace(tmp, out)
    except BaseException:
        shutil.rmtree(tmp, ignore_errors=True)
        raise


def write_csv(path: Path, columns: list[str], data: np.ndarray) -> None:
    """A CSV with a header line; numbers with 17 significant digits (round-trip exact)."""
    with open(path, "w", newline="") as fh:
        fh.write(",".join(columns) + "\n")
        np.savetxt(fh, data, delimiter=",", fmt="%.17g")


def write_json(path: Path, obj) -> None:
    with open(path, "w") as fh:
        json.dump(to_plain(obj), fh, indent=1, allow_nan=False)
        fh.write("\n")


def _peak(t, x):
    """(max |x|, time of it) over the leading time axis; x: (T, ...)."""
    a = np.abs(x)
    k = np.argmax(a, axis=0)
    return np.take_along_axis(a, k[None], 0)[0], t[k]


def summary(run) -> dict:
    """Peaks of a :class:`~wingalign.core.simulate.Run`, SI units.

    Per axis: peak |force| and |torque| with their times, stroke used (max - min of the
    joint coordinate), joint range, peak |speed| and |acceleration| with times. Per
    positioner: peak contact-force magnitude with its time. Plus the peak internal force.
    """
    cell, t = run.cell, run.t
    fpk, ft = _peak(t, run.force)
    tpk, tt = _peak(t, run.torque)
    vpk, vt = _peak(t, run.velocity)
    apk, at = _peak(t, run.acceleration)
    lo, hi = run.joint.min(0), run.joint.max(0)
    cmag = np.linalg.norm(run.contact_force, axis=-1)
    axes = {}
    for i, name in enumerate(cell.names):
        for k, ax in enumerate("xyz"):
            axes[f"{name}.{ax}"] = {
                "positioner": name,
                "axis": ax,
                "peak_force_N": fpk[i, k],
                "peak_force_time_s": ft[i, k],
                "peak_torque_Nm": tpk[i, k],
                "peak_torque_time_s": tt[i, k],
                "stroke_used_m": hi[i, k] - lo[i, k],
                "joint_min_m": lo[i, k],
                "joint_max_m": hi[i, k],
                "final_displacement_m": run.displacement[-1, i, k],
                "peak_speed_m_s": vpk[i, k],
                "peak_speed_time_s": vt[i, k],
                "peak_accel_m_s2": apk[i, k],
                "peak_accel_time_s": at[i, k],
            }
    pos = {}
    for i, name in enumerate(cell.names):
        k = int(np.argmax(cmag[:, i]))
        pos[name] = {"peak_contact_force_N": cmag[k, i], "peak_contact_force_time_s": t[k], "contact_force_t0_N": run.contact_force[0, i]}
    ki = int(np.argmax(run.internal_force))
    return {
        "cell": cell.name,
        "distribution": run.distribution,
        "samples": len(t),
        "duration_s": t[-1] - t[0],
        "rate_Hz": (len(t) - 1) / (t[-1] - t[0]) if len(t) > 1 else None,
        "start": run.U[0],
        "target": run.U[-1],
        "path": getattr(cell.move, "path", "euler313"),
        "axes": axes,
        "positioners": pos,
        "peak_internal_force_N": run.internal_force[ki],
        "peak_internal_force_time_s": t[ki],
    }


def write_run(run, out: str | Path, *, figures: bool = True, extra_files=None) -> Path:
    """Write trajectory.csv, summary.json and (figures=True) displacement.png, torque.png.

    extra_files: optional callable(tmp_folder) writing more files into the same atomic
    folder (e.g. a report). Returns the output folder.
    """
    out = Path(out)
    with atomic_folder(out) as tmp:
        cols, data = run.to_table()
        write_csv(tmp / "trajectory.csv", cols, data)
        s = summary(run)
        s.update(run.extra.get("summary", {}))
        write_json(tmp / "summary.json", s)
        if figures:
            from wingalign.report import plots

            plots.displacement_figure(run, tmp / "displacement.png")
            plots.torque_figure(run, tmp / "torque.png")
        if extra_files is not None:
            extra_files(tmp)
    return out
