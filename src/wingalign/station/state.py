"""A session's state as the station shows it, from its records and its move (if any).

awaiting_approval (a go plan nobody approved), approved (waiting for an operator),
awaiting_measurement (moved on a real cell: the tracker's new file is to be uploaded),
moving, no_go (the plan is no-go or refused by the one verdict: nothing to approve), in_tolerance (no move
needed or the last measurement is in tolerance), the session's outcome once it ended
otherwise (stopped, not_reached, interrupted: a server that held it stopped), or done
(moved, not ended: see the verdict).
"""
from __future__ import annotations

__all__ = ["session_state", "STATES"]

STATES = ("awaiting_approval", "approved", "awaiting_measurement", "moving", "no_go", "in_tolerance", "done")


def session_state(d: dict, job, waiting: str | None) -> str:
    """d: the session's detail; job: its move (or None); waiting: "awaiting_approval",
    "approved" or "awaiting_measurement" when this server holds the session, else None."""
    if job is not None and job.running:
        return "moving"
    if waiting is not None:
        return waiting
    if d["outcome"] == "in_tolerance":
        return "in_tolerance"
    its = d["iterations"]
    last = its[-1] if its else None
    if last is not None and last["plan"] is not None and last["plan"]["verdict"] != "go":
        return "no_go"
    if d["outcome"] in ("stopped", "not_reached", "interrupted"):  # ended: say how, not just "moved"
        return d["outcome"]
    if any(it["execution"] is not None for it in its):
        return "done"
    return d["outcome"]
