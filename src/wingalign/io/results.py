"""Writing results folders: atomically, completely or not at all, one run per folder.

The folder rules (manifest, locking, --force, links) live in :mod:`wingalign.io.folder`;
``atomic_folder``, ``claim`` and ``note_input`` are re-exported here.

The trajectory.csv / summary.json contract of ``simulate`` is written here (the peaks
themselves are :func:`wingalign.core.run.summary`, re-exported as ``summary``).
"""
from __future__ import annotations

import json
from pathlib import Path

import numpy as np

from wingalign.core.run import Run, summary
from wingalign.io.folder import atomic_folder, claim, note_input  # noqa: F401  (re-exported)
from wingalign.io.jsonplain import to_plain

__all__ = ["atomic_folder", "claim", "note_input", "write_csv", "write_json", "summary", "write_run"]


#: rows formatted per string operation (bounds the text held in memory)
CSV_BLOCK_ROWS = 4096


def write_csv(path: Path, columns: list[str], data: np.ndarray, *, fmt: str = "%.17g", text=None) -> None:
    """A CSV with a header line; numbers with 17 significant digits by default (round-trip exact).

    data: (T, C) numbers; fmt: their printf format; text: optional (T,) strings written as a
    last column (its name the last of ``columns``). The text equals numpy's ``savetxt`` with
    ``delimiter=","`` (tests/test_servo_csv.py), made one string operation per block of
    :data:`CSV_BLOCK_ROWS` rows over all their values: savetxt formats row by row, about a
    third slower."""
    data = np.asarray(data, dtype=float)
    if data.ndim == 1:  # one column
        data = data[:, None]
    T, C = data.shape
    row = ",".join([fmt] * C)
    if text is not None:
        cells = np.empty((T, C + 1), dtype=object)
        cells[:, :C] = data
        cells[:, C] = text
        row += ",%s"
    else:
        cells = data
    row += "\n"
    with open(path, "w", newline="") as fh:
        fh.write(",".join(columns) + "\n")
        for a in range(0, T, CSV_BLOCK_ROWS):
            block = cells[a:a + CSV_BLOCK_ROWS]
            fh.write((row * len(block)) % tuple(block.ravel().tolist()))


def write_json(path: Path, obj) -> None:
    with open(path, "w") as fh:
        json.dump(to_plain(obj), fh, indent=1, allow_nan=False)
        fh.write("\n")


def write_run(run: Run, out: str | Path, *, figures: bool = True, extra_files=None, extra_summary: dict | None = None,
              force: bool = False) -> Path:
    """Write trajectory.csv, summary.json and (figures=True) displacement.png, torque.png.

    summary.json: :func:`~wingalign.core.run.summary` of the run, with "optimal" (how the
    optimal distribution was solved) for an optimal run, updated by ``extra_summary``.
    extra_files: optional callable(tmp_folder) writing more files into the same atomic
    folder (e.g. a report). force: replace a folder holding another run. A "verdict" in
    ``extra_summary`` goes into manifest.json too. Returns the output folder.
    """
    out = Path(out)
    verdict = (extra_summary or {}).get("verdict")
    with atomic_folder(out, force=force, manifest={"verdict": verdict} if verdict else None) as tmp:
        calls = ()
        if figures:
            from wingalign.report import plots

            calls = plots.run_figure_calls(run, tmp)
        from wingalign.report.worker import drawing

        with drawing(calls):  # drawn beside the rest (report.worker)
            cols, data = run.to_table()
            write_csv(tmp / "trajectory.csv", cols, data)
            s = summary(run)
            if run.optimal is not None:
                s["optimal"] = run.optimal.info()
            s.update(extra_summary or {})
            write_json(tmp / "summary.json", s)
            if extra_files is not None:
                extra_files(tmp)
    return out

