"""``wingalign execute`` without the terminal: plan or read, check, execute, record.

:func:`prepare` gives the planned run, its check and its program; :func:`execute_to_folder`
executes a program through a link with a journal beside the output folder (it survives
``kill -9``) and writes the results folder atomically when the move has ended, whatever
the ending (completed, stopped, link lost, interrupted): ``execution.csv``,
``execution.json``, ``check.json`` and ``journal.jsonl``. :func:`execution_verdict` is the
command's one verdict (:mod:`wingalign.check.verdict`) of the check and the record: 0
completed (and every checked limit held), 1 stopped, or a move executed with ``--force``
although it breaks a limit, 3 link lost.
"""
from __future__ import annotations

import shutil
from dataclasses import dataclass
from pathlib import Path

from wingalign.execute.program import ProgramError, SetpointProgram
from wingalign.execute.record import ExecutionRecord

__all__ = ["Prepared", "prepare", "execute_to_folder", "execution_verdict", "journal_path"]


@dataclass
class Prepared:
    """cell: with the move. run: the plan. check: its CheckResult. program: its SetpointProgram."""

    cell: object
    run: object
    check: object
    program: SetpointProgram


def prepare(cell, plan_folder=None) -> Prepared:
    """Plan the cell's move (or read ``plan_folder``), check it against the cell's limits,
    and make its set-point program."""
    from wingalign.check.limits import check_run
    from wingalign.core.simulate import simulate

    if plan_folder is not None:
        from wingalign.execute.plan_folder import read_plan

        c, run = read_plan(plan_folder, cell)
    else:
        c, run = cell, simulate(cell)
    return Prepared(cell=c, run=run, check=check_run(run), program=SetpointProgram.from_run(run))


def journal_path(out) -> Path:
    """Where the journal is written during the run: ``<out>.journal.jsonl`` beside ``out``."""
    out = Path(out)
    return out.parent / f"{out.name}.journal.jsonl"


def execute_to_folder(link, prepared: Prepared, out, *, endpoint: str, on_feedback=None, should_stop=None, **options) -> ExecutionRecord:
    """Execute ``prepared.program`` through ``link`` and write ``out`` (atomically).

    The journal is written to :func:`journal_path` while the move runs and moved into the
    folder at the end. A KeyboardInterrupt raised while executing sends stop (best
    effort), is noted in the record, and the record is written before it propagates.
    """
    from wingalign.io.results import atomic_folder, write_json

    out = Path(out)
    out.parent.mkdir(parents=True, exist_ok=True)
    jp = journal_path(out)
    prog = prepared.program
    rec = ExecutionRecord(axes=prog.axes, plan_hash=prog.plan_hash, endpoint=endpoint)
    rec.open_journal(jp)
    interrupted = None
    write = True
    try:
        link.execute(prog, on_feedback=on_feedback, should_stop=should_stop, record=rec, **options)
    except ProgramError:
        # refused (start offset, axes, the controller's checks) before anything moved:
        # bad input, no results folder
        write = any(c["command"] == "start" for c in rec.commands)
        raise
    except KeyboardInterrupt as exc:
        interrupted = exc
        rec.command("stop", rec.last_t, reason="interrupted")
        try:
            link.stop()
        except Exception as e:  # noqa: BLE001 - the record must be written anyway
            rec.note(f"stop after the interrupt failed: {e}")
        rec.stop_reason = rec.stop_reason or "interrupted"
    finally:
        rec.close_journal()
        if write:
            with atomic_folder(out) as tmp:
                rec.write(tmp)
                write_json(tmp / "check.json", prepared.check.to_dict())
                shutil.copy2(jp, tmp / "journal.jsonl")
        jp.unlink(missing_ok=True)
    if interrupted is not None:
        raise interrupted
    return rec


def execution_verdict(check, record: dict | None, *, allow_unchecked: bool = False):
    """The verdict of ``wingalign execute``: the check's findings (``check`` a CheckResult)
    and, when the move was sent, the execution's (``record``: execution.json's content;
    None: nothing was sent). The move's limits are required: a move whose limits nobody
    checked is a no-go (even when it completed) unless ``allow_unchecked``. A lost link
    outranks the rest (exit 3)."""
    from wingalign.check.verdict import combine, from_execution

    return combine(check.verdict_findings(), [] if record is None else from_execution(record), require=("limits",),
                   allow_unchecked=allow_unchecked)
