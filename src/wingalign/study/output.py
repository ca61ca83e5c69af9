"""Writing a study's results folder (atomically: wingalign.io.results.atomic_folder).

``study.parquet`` (a row per run, pyarrow), ``study.json`` (statistics, the study's
settings, the worst runs with their seeds), ``histograms.png`` and ``tolerance.png``. A
sweep writes one such set per grid point under ``point-NNN/`` plus ``sweep.json``,
``sweep.parquet`` (every run, with the grid values as columns) and ``sweep.png``.
"""
from __future__ import annotations

import dataclasses
import itertools
from pathlib import Path

import numpy as np

from wingalign.io.results import atomic_folder, write_json
from wingalign.study.summary import summarize

__all__ = ["write_study", "write_sweep", "spec_dict", "write_parquet", "grid"]


def spec_dict(spec) -> dict:
    d = dataclasses.asdict(spec)
    d["points"] = None if spec.points is None else {n: p for n, p in zip(spec.point_names, np.asarray(spec.points))}
    d.pop("point_names")
    return d


def write_parquet(path: Path, table: dict, extra: dict | None = None) -> None:
    import pyarrow as pa
    import pyarrow.parquet as pq

    cols = {}
    for k, v in table.items():
        if k in ("outcome", "stop_reason", "error"):
            cols[k] = pa.array([str(x) for x in v], pa.string())
        elif k in ("in_tolerance", "true_in_tolerance", "stopped"):
            cols[k] = pa.array([bool(x) for x in v], pa.bool_())
        elif k in ("index", "seed", "cell_seed", "iterations", "measurements"):
            cols[k] = pa.array([int(x) for x in v], pa.int64())
        else:
            cols[k] = pa.array([np.nan if x is None else float(x) for x in v], pa.float64())
    for k, v in (extra or {}).items():
        cols[k] = pa.array(v)
    pq.write_table(pa.table(cols), path)


def _one(folder: Path, table: dict, spec, meta: dict, figures: bool) -> dict:
    s = summarize(table, max_iterations=spec.max_iterations)
    s.update(meta)
    s["study"] = spec_dict(spec)
    write_parquet(folder / "study.parquet", table)
    if figures:
        from wingalign.study.figures import write_figures

        s["figures"] = write_figures(folder, table, s, meta.get("cell", "study"), spec.tolerance)
    write_json(folder / "study.json", s)
    return s


def write_study(out, table: dict, spec, meta: dict, *, figures: bool = True) -> dict:
    """Write one study's folder; returns the summary (study.json's content)."""
    with atomic_folder(Path(out)) as tmp:
        return _one(tmp, table, spec, meta, figures)


def grid(sweeps: list[tuple[str, list]]) -> list[dict]:
    """The grid points of one or two swept keys: [{key: value, ...}], first key slowest."""
    keys = [k for k, _ in sweeps]
    return [dict(zip(keys, vals)) for vals in itertools.product(*[v for _, v in sweeps])]


def write_sweep(out, results: list[tuple[dict, dict, object]], meta: dict, *, figures: bool = True) -> dict:
    """results: [(grid values, table, spec)] per grid point. Returns sweep.json's content."""
    keys = list(results[0][0]) if results else []
    with atomic_folder(Path(out)) as tmp:
        points, all_rows, extra = [], {}, {k: [] for k in keys}
        for i, (values, table, spec) in enumerate(results):
            name = f"point-{i:03d}"
            (tmp / name).mkdir()
            s = _one(tmp / name, table, spec, {**meta, "grid_point": values}, figures)
            points.append({"folder": name, "values": values, "summary": {k: s[k] for k in ("runs", "tolerance_probability", "stopped_runs", "errors", "decisions")}
                           | {"final_deviation_m": s["quantiles"].get("final_deviation_m")}})
            for c, v in table.items():
                all_rows.setdefault(c, []).extend(v)
            for k in keys:
                extra[k].extend([float(values[k])] * len(table["index"]))
        write_parquet(tmp / "sweep.parquet", all_rows, {f"grid_{k}": v for k, v in extra.items()})
        d = {**meta, "keys": keys, "points": points}
        if figures and points:
            from wingalign.study.figures import sweep_figure

            sweep_figure(points, keys, meta.get("cell", "sweep"), tmp / "sweep.png")
            d["figures"] = ["sweep.png"]
        write_json(tmp / "sweep.json", d)
    return d
