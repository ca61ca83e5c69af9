"""Writing results folders: atomically, completely or not at all.

``atomic_folder(out)`` yields a temporary sibling folder; when the block ends without an
exception the temporary folder (holding the files already in ``out`` that were not
rewritten, plus the new ones) replaces ``out`` by renames. An interrupted or failed run
leaves ``out`` as it was.

The trajectory.csv / summary.json contract of ``simulate`` is written here (the peaks
themselves are :func:`wingalign.core.run.summary`, re-exported as ``summary``).
"""
from __future__ import annotations

import contextlib
import json
import os
import shutil
import tempfile
from pathlib import Path

import numpy as np

from wingalign.core.run import Run, summary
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


def write_run(run: Run, out: str | Path, *, figures: bool = True, extra_files=None, extra_summary: dict | None = None) -> Path:
    """Write trajectory.csv, summary.json and (figures=True) displacement.png, torque.png.

    summary.json: :func:`~wingalign.core.run.summary` of the run, with "optimal" (how the
    optimal distribution was solved) for an optimal run, updated by ``extra_summary``.
    extra_files: optional callable(tmp_folder) writing more files into the same atomic
    folder (e.g. a report). Returns the output folder.
    """
    out = Path(out)
    with atomic_folder(out) as tmp:
        cols, data = run.to_table()
        write_csv(tmp / "trajectory.csv", cols, data)
        s = summary(run)
        if run.optimal is not None:
            s["optimal"] = run.optimal.info()
        s.update(extra_summary or {})
        write_json(tmp / "summary.json", s)
        if figures:
            from wingalign.report import plots

            plots.displacement_figure(run, tmp / "displacement.png")
            plots.torque_figure(run, tmp / "torque.png")
        if extra_files is not None:
            extra_files(tmp)
    return out
