"""A session's state as the station shows it, from its records and its move (if any).

awaiting_approval (a go plan nobody approved), approved (waiting for an operator),
moving, no_go (the plan breaks a limit: nothing to approve), in_tolerance (no move
needed or the last measurement is in tolerance), done (moved; see the verdict),
failed (a step was refused: see the problems), or the session's outcome.
"""
from __future__ import annotations

__all__ = ["session_state", "STATES"]

STATES = ("awaiting_approval", "approved", "moving", "no_go", "in_tolerance", "done", "failed")


def session_state(d: dict, job) -> str:
    if job is not None and job.running:
        return "moving"
    its = d["iterations"]
    last = its[-1] if its else None
    if last is None:
        return d["outcome"]
    plan, ex, fit = last["plan"], last["execution"], last["fit"]
    if plan is not None and ex is None:
        if plan["verdict"] != "go":
            return "no_go"
        return "approved" if plan["approved_by"] else "awaiting_approval"
    if ex is not None or any(it["execution"] is not None for it in its):
        return "done"
    if fit is not None and fit["in_tolerance"]:
        return "in_tolerance"
    return d["outcome"]
