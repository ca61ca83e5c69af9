"""``wingalign study``: Monte Carlo of the whole alignment session on virtual cells, on
Dask (:mod:`wingalign.study`)."""
from __future__ import annotations

import time
from pathlib import Path
from typing import List, Optional

import typer
from rich.markup import escape
from rich.progress import BarColumn, MofNCompleteColumn, Progress, TextColumn, TimeElapsedColumn, TimeRemainingColumn

from wingalign.cli.common import out_path, CellArg, JsonDataOpt, app, console, emit_json, folder_files, err_console, handles_input_errors, json_mode, load_cell_arg
from wingalign.model.errors import InputError

__all__ = ["study_cmd"]


def _progress_bar():
    """The runs' progress, on stderr (stdout keeps the results, or the --json document)."""
    return Progress(TextColumn("{task.description}"), BarColumn(), MofNCompleteColumn(), TimeElapsedColumn(), TimeRemainingColumn(),
                    console=err_console, transient=False, disable=not err_console.is_terminal)


def _partial(exc, results, out, meta, done, total, sweeps, figures, as_json):
    """A study that could not finish: the runs done written, marked partial; exit 1."""
    from wingalign.study.output import write_study, write_sweep

    msg = f"the study could not finish ({exc.reason}): {done} of {total} runs done"
    if not done:
        err_console.print(f"[bold red]error:[/] {escape(msg)}; nothing was written", highlight=False, soft_wrap=True)
        raise typer.Exit(1)
    meta.update(partial=True, partial_reason=exc.reason, runs_done=done, runs_asked=total)
    d = (write_sweep(out, results, meta, figures=figures) if sweeps
         else write_study(out, results[0][1], results[0][2], meta, figures=figures))
    err_console.print(f"[bold red]partial:[/] {escape(msg)}; wrote them to {escape(str(out))} (marked partial)", highlight=False, soft_wrap=True)
    if as_json:
        emit_json({"out": str(out), "files": folder_files(out), **d})
    raise typer.Exit(1)


def _scheduler(text: str) -> str:
    if text in ("local", "serial") or text.startswith("tcp://"):
        return text
    raise InputError(f"--scheduler {text!r}: use local, serial or a scheduler address tcp://HOST:PORT")


@app.command("study")
@handles_input_errors
def study_cmd(
    cell: Optional[Path] = CellArg,
    runs: int = typer.Option(100, "--runs", "-n", help="Runs per study (per grid point with --sweep)."),
    out: Path = typer.Option(Path("out/study"), "--out", "-o", parser=out_path, help="Results folder (written atomically)."),
    seed: int = typer.Option(0, "--seed", help="Study seed: run i draws from SeedSequence(seed).spawn(...)[i]."),
    study: Optional[Path] = typer.Option(None, "--study", help="Study file (TOML) of the distributions; default: the built-in defaults (docs/study.md)."),
    scheduler: str = typer.Option("local", "--scheduler", help="local (a Dask LocalCluster of this machine's cores), serial (this process) or tcp://HOST:8786."),
    connect_timeout: float = typer.Option(10.0, "--connect-timeout", help="Seconds to reach a tcp:// scheduler; then exit 2 naming it."),
    workers: Optional[int] = typer.Option(None, "--workers", help="--scheduler local: worker processes (default: the cores)."),
    batch: Optional[int] = typer.Option(None, "--batch", help="Runs per Dask task (default: >= 4 tasks per worker, at most 25 runs)."),
    sweep: Optional[List[str]] = typer.Option(None, "--sweep", help="KEY=V1,V2,...: a cell or study parameter over a grid (at most two --sweep)."),
    only: Optional[int] = typer.Option(None, "--only", help="Redo run INDEX alone (prints its row as JSON, writes nothing)."),
    figures: bool = typer.Option(True, help="Write the figures."),
    as_json: bool = JsonDataOpt,
):
    """Monte Carlo of the whole alignment session: how often tolerance is reached in 1, 2, 3 moves, how close the cups come to slipping."""
    from wingalign.study import runner
    from wingalign.study.summary import headline
    from wingalign.study.output import grid, write_study, write_sweep
    from wingalign.study.spec import load_spec, parse_sweep, with_value

    from wingalign.model.bounds import bounded, bounded_or_none

    import logging

    json_mode(as_json)
    if scheduler != "serial" and logging.getLogger("wingalign").getEffectiveLevel() > logging.DEBUG:  # -vv shows them
        import distributed  # noqa: F401  (it sets its loggers' levels when imported: set ours after)

        for name in [n for n in logging.root.manager.loggerDict if n.split(".")[0] == "distributed"] + ["distributed"]:
            logging.getLogger(name).setLevel(logging.CRITICAL)  # a lost scheduler is said in one line, not its tracebacks
    runs = bounded("runs", runs, "--runs")
    batch = bounded_or_none("batch", batch, "--batch")
    workers = bounded_or_none("workers", workers, "--workers")
    connect_timeout = bounded("timeout", connect_timeout, "--connect-timeout")
    c = load_cell_arg(cell)
    spec = load_spec(study)
    sched = _scheduler(scheduler)
    if only is not None:
        if only < 0:
            raise InputError(f"--only {only}: a run index is >= 0")
        t = runner.run_study(c, spec, seed, [only], scheduler="serial")
        emit_json({k: v[0] for k, v in t.items()})
        return
    sweeps = [parse_sweep(s) for s in (sweep or [])]
    if len(sweeps) > 2:
        raise InputError(f"--sweep given {len(sweeps)} times: at most two parameters")
    if len(sweeps) == 2 and sweeps[0][0] == sweeps[1][0]:
        raise InputError(f"--sweep {sweeps[0][0]} given twice")
    points = grid(sweeps) if sweeps else [{}]
    specs = []
    for values in points:
        s = spec
        for k, v in values.items():
            s = with_value(s, k, v)
        specs.append(s)
    meta = {"cell": c.name, "cell_file": c.source, "cell_sha256": c.sha256, "seed": seed, "scheduler": sched, "runs_per_point": runs}
    results = []
    partial = None
    t0 = time.perf_counter()
    with _progress_bar() as bar:
        for values, s in zip(points, specs):
            label = ", ".join(f"{k}={v:g}" for k, v in values.items()) or "runs"
            task = bar.add_task(escape(label), total=runs)
            try:
                table = runner.run_study(c, s, seed, range(runs), scheduler=sched, workers=workers, batch=batch, connect_timeout=connect_timeout,
                                         progress=lambda done, total, task=task: bar.update(task, completed=done))
            except runner.StudyIncomplete as exc:  # keep the runs done, marked partial (exit 1)
                partial = exc
                if exc.table.get("index"):
                    results.append((values, exc.table, s))
                break
            results.append((values, table, s))
    wall = time.perf_counter() - t0
    done = sum(len(t["index"]) for _, t, _ in results)
    meta.update(wall_s=wall, seconds_per_run=wall / max(1, done))
    if partial is not None:
        _partial(partial, results, out, meta, done, runs * len(points), sweeps, figures, as_json)
    d = write_sweep(out, results, meta, figures=figures) if sweeps else write_study(out, results[0][1], results[0][2], meta, figures=figures)
    if as_json:
        emit_json({"out": str(out), "files": folder_files(out), **d})
        return
    if sweeps:
        for pt in d["points"]:
            p1 = pt["summary"]["tolerance_probability"][0]["probability"]
            console.print(f"{escape(str(pt['values']))}: P(in tolerance after 1 move) = {p1:.3f}; "
                          f"{escape(headline(pt['summary']['decisions']))}", highlight=False)
    else:
        for p in d["tolerance_probability"]:
            console.print(f"P(in tolerance after {p['iterations']} move(s)) = {p['probability']:.3f} "
                          f"[{p['ci_low']:.3f}, {p['ci_high']:.3f}]", highlight=False)
        console.print(escape(headline(d["decisions"])), highlight=False)
        if d["errors"]:
            console.print(f"[yellow]{d['errors']} run(s) raised an error[/] (see study.parquet, column error)")
    console.print(f"{runs * len(points)} runs in {wall:.1f} s ({wall / (runs * len(points)):.3f} s per run); wrote {escape(str(out))}", highlight=False)
