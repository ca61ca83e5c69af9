"""What the station says, in words: the one mapping of states, outcomes, verdicts and
move ends to the sentences an operator reads, and the answer at the top of a session
page (in tolerance or not, by how much, with what confidence, the next step).

Every page and figure of the station takes its words from here (no template spells a
state itself). :func:`next_step` is the station's reading of a session's state; while
the session waits for a measurement it defers to the measure-or-move rule's own words
(the "next_step" event of :func:`wingalign.session.rule.decide`: "measure again: 2 of 3
to average"), the same sentence ``wingalign align`` prints.
"""
from __future__ import annotations

import re

__all__ = ["STATE_WORDS", "CONTROLLER_WORDS", "state_words", "controller_words", "step_words", "reason_words", "move_words",
           "verdict_words", "move_verdict", "answer", "next_step", "rule_words", "kind_of", "stop_reason"]

#: a session's state (station.state) or outcome (the records) -> words
STATE_WORDS = {
    "awaiting_approval": "Waiting for approval",
    "approved": "Approved: waiting for an operator to start the move",
    "awaiting_measurement": "Waiting for the new measurement",
    "moving": "Moving",
    "no_go": "Not sent: the plan breaks a limit",
    "in_tolerance": "In tolerance",
    "done": "Moved",
    "stopped": "Stopped",
    "not_reached": "Not shown in tolerance within the allowed moves and measurements",
    "interrupted": "Interrupted: the station that held it stopped",
    "running": "In progress",
}

#: the controller's states (wingalign.execute.controller.STATES) -> words (the live panel)
CONTROLLER_WORDS = {"idle": "Idle", "running": "Moving", "stopping": "Stopping", "stopped": "Stopped",
                    "fault": "Fault: the controller stopped the axes"}

#: how a state looks: "ok" (nothing to colour), "attention" (someone must act), "bad" (a stop, a broken limit)
_KIND = {"in_tolerance": "ok", "awaiting_approval": "attention", "approved": "attention", "awaiting_measurement": "attention",
         "moving": "attention", "no_go": "bad", "stopped": "bad", "not_reached": "bad", "interrupted": "bad",
         "done": "ok", "running": "attention"}

_PRESSED = re.compile(r"stop pressed by (\S+)")


#: why a controller or the station's supervision stopped (the records' reason codes) -> words
_REASONS = {"stop_command": "the stop command", "following_error": "the following error", "internal_force": "the internal force",
            "vacuum_lost": "the lost vacuum", "cup_margin": "the cup margin", "estop": "the emergency stop",
            "watchdog": "the controller's watchdog (no heartbeat)", "diverged": "the simulation diverged"}


def reason_words(reason: str | None) -> str:
    """A stop reason in words: "following_error: P2.z" -> "the following error of P2.z",
    "client: internal_force" -> "the station's supervision: the internal force"."""
    if not reason:
        return "-"
    r = str(reason)
    head = ""
    if r.startswith("client: "):
        head, r = "the station's supervision: ", r[len("client: "):]
    code, _, target = r.partition(": ")
    if code in _REASONS:
        return head + _REASONS[code] + (f" of {target}" if target else "")
    return head + r


def _stop_words(reason: str | None) -> str:
    """Why a move or session stopped, in words."""
    if not reason:
        return "Stopped"
    m = _PRESSED.search(reason)
    if m:
        return f"Stopped by the operator ({m.group(1)})"
    if "no live view watched" in reason:
        return "Stopped: nobody was watching the move (" + reason + ")"
    if "the station shut down" in reason:
        return "Stopped: the station shut down"
    return "Stopped: " + reason_words(reason)


def state_words(state: str | None, stop_reason: str | None = None) -> str:
    """The words of a state or outcome; a stop says why ("Stopped by the operator (otto)")."""
    if state in ("stopped",):
        return _stop_words(stop_reason)
    return STATE_WORDS.get(state or "", (state or "Unknown").replace("_", " ").capitalize())


#: an iteration's last step as the records keep it -> words
STEP_WORDS = {"executed": "Moved", "no-go": "Not sent: the plan breaks a limit", "done: in tolerance": "Done: in tolerance",
              "done: not reached": "Done: not in tolerance after the last correction", "refused": "Refused by the controller",
              "link lost": "Stopped: the link to the controller was lost", "move stopped": "The move stopped"}


def step_words(step: str | None) -> str:
    """An iteration's step in words (a bare state name, as an older loop wrote it, through :func:`state_words`)."""
    if not step:
        return "-"
    if step in STATE_WORDS or "_" in step:
        return state_words(step)
    return STEP_WORDS.get(step, step[0].upper() + step[1:])


def controller_words(state: str | None) -> str:
    """The words of a controller's state (the live panel, the execution record, the CLI)."""
    return CONTROLLER_WORDS.get(state or "", (state or "Unknown").replace("_", " ").capitalize())


def kind_of(state: str | None) -> str:
    """ok, attention or bad (the colour class of a state; ok is not coloured)."""
    return _KIND.get(state or "", "attention")


def move_words(execution: dict | None) -> str:
    """How a move ended: "Completed", "Stopped by the operator (otto)", "Running"..."""
    if execution is None:
        return "-"
    if execution.get("ended_at") is None:
        return "Running"
    if execution.get("completed"):
        return "Completed"
    if execution.get("link_lost_at") is not None:
        return "Stopped: the link to the controller was lost"
    return _stop_words(execution.get("stop_reason") or execution.get("state"))


def verdict_words(verdict: str | None) -> str:
    """A plan's verdict in words."""
    return {"go": "Go: every limit holds", "no-go": "No-go: a limit is broken",
            "refused": "Refused: the plan could not be checked"}.get(verdict or "", "-")


def _mm(v: float) -> str:
    """m -> "0.041 mm": three decimals (the tracker's micrometres), never an exponent."""
    return f"{v * 1e3:.3f} mm"


def _by(dev: float, limit: float) -> str:
    """"largest deviation 0.041 mm, 0.059 mm inside the 0.100 mm tolerance" (or "beyond")."""
    if dev <= limit:
        return f"largest deviation {_mm(dev)}, {_mm(limit - dev)} inside the {_mm(limit)} tolerance"
    return f"largest deviation {_mm(dev)}, {_mm(dev - limit)} beyond the {_mm(limit)} tolerance"


def move_verdict(d: dict) -> dict | None:
    """The verdict after a session's last move, in words: {kind: ok|bad, text}, or None
    before any move and while one runs (an execution not ended has no verdict yet)."""
    ex = d.get("execution")
    if ex is None or ex.get("ended_at") is None:
        return None
    fit, tol = d.get("fit"), d.get("tolerance") or {}
    limit = float(tol.get("position") or 0.0)
    last_fit = (d.get("iterations") or [{}])[-1].get("fit")
    if d.get("outcome") == "in_tolerance" or (fit and fit["in_tolerance"] and last_fit is fit):
        return {"kind": "ok", "text": f"In tolerance after the move: {_by(float(fit['deviation_max']), limit)}."}
    if not ex.get("completed"):
        return {"kind": "bad", "text": move_words(ex) + "."}
    if fit is not None:
        return {"kind": "bad", "text": f"Not in tolerance after the move: {_by(float(fit['deviation_max']), limit)}."}
    return {"kind": "bad", "text": "The move completed; the wing has not been measured since."}


def answer(d: dict) -> dict:
    """The answer to the operator, from a session's detail (station.service.Service.detail).

    {"headline": "In tolerance" | "Not in tolerance" | "Not measured yet" | a stop,
     "kind": ok | attention | bad, "by": "largest deviation 0.041 mm, 0.059 mm inside the
     0.100 mm tolerance" (or None), "confidence": "99.2 % confidence that every point is
     within (95 % required)" (or None), "next": the next step in words, "rule": the
     measure-or-move rule's step after the last measurement (:func:`rule_words`, or None)}.
    A session still running whose estimate is within the confidence but is measured again
    to confirm reads "In tolerance, to be confirmed" (the session is not done yet).
    """
    fit, tol, state = d.get("fit"), d.get("tolerance") or {}, d.get("state")
    out = {"headline": "Not measured yet", "kind": "attention", "by": None, "confidence": None, "next": next_step(d),
           "rule": rule_words(d)}
    if fit is not None:
        limit, dev = float(tol.get("position") or 0.0), float(fit["deviation_max"])
        ok = bool(fit["in_tolerance"])
        out["headline"] = "In tolerance" if ok else "Not in tolerance"
        out["kind"] = "ok" if ok else "bad"
        if ok and _rule_action(d) == "measure" and state == "awaiting_measurement":
            out["headline"], out["kind"] = "In tolerance, to be confirmed", "attention"
        out["by"] = _by(dev, limit)
        out["confidence"] = (f"{100 * fit['confidence']:.1f} % confidence that every point is within "
                             f"({100 * float(tol.get('confidence') or 0.95):.0f} % required)")
    if state == "moving":
        out["headline"], out["kind"] = "Moving", "attention"
    elif state in ("stopped", "interrupted", "no_go") and not (fit and fit["in_tolerance"]):
        out["headline"], out["kind"] = state_words(state, stop_reason(d)), "bad"
    return out


def stop_reason(d: dict) -> str | None:
    """Why a session stopped: its last move's stop reason, else the session's."""
    ex = d.get("execution") or {}
    return ex.get("stop_reason") or d.get("stop_reason")


def _rule_action(d: dict) -> str | None:
    return (d.get("rule") or {}).get("action")


def rule_words(d: dict) -> str | None:
    """The measure-or-move rule's step after the last measurement, as the operator reads
    it ("Measure again: 2 of 3 to average (8 measurements left)"); None when there is none,
    or while a measurement after a move is awaited (the step was that move, done)."""
    words = (d.get("rule") or {}).get("words")
    if not words or (d.get("state") == "awaiting_measurement" and _rule_action(d) != "measure"):
        return None
    return words[:1].upper() + words[1:]


def next_step(d: dict) -> str:
    """The next step of a session, in one sentence, from its state (one place)."""
    state = d.get("state")
    plan = d.get("plan") or {}
    if state == "awaiting_measurement" and _rule_action(d) == "measure":
        return (f"Next: {rule_words(d)}. Measure the wing again with the tracker (nothing has moved) and upload the file "
                "below.")
    if state == "awaiting_approval":
        return "Next: an engineer reviews the correction (checked: go) and approves it."
    if state == "approved":
        return f"Next: an operator starts the move (approved by {plan.get('approved_by') or 'an engineer'})."
    if state == "awaiting_measurement":
        return "Next: measure the wing with the tracker after the move and upload the file below."
    if state == "moving":
        return "The cell is moving: watch the live view; press STOP at any sign of trouble."
    if state == "in_tolerance":
        return "Nothing more to do: the wing is in tolerance. The record is complete."
    if state == "no_go":
        return "Nothing was sent: the correction breaks a limit (see the plan). An engineer must look at the cell or the target."
    if state == "not_reached":
        from wingalign.station.forms import web_message

        why = d.get("stop_reason")  # the rule's reason: which budget (moves or measurements) was spent, and what was reached
        why = web_message(why) if why else why
        return (f"Not reached: {why}. " if why else "Not reached in the allowed corrections and measurements: ") + \
            "An engineer must look at the cell before a new session."
    if state == "stopped":
        return "The session ended stopped: check the cell before anything moves again; an engineer may resume it or start a new session."
    if state == "interrupted":
        return "The station that held this session stopped: an engineer may resume it."
    if state == "done":
        return "Moved: see the verdict below."
    return "-"
