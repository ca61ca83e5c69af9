"""The record of one execution: commands, state changes, feedback, outcome.

:class:`ExecutionRecord` is filled while a :class:`~wingalign.execute.link.Link` executes a
program. Every command sent and every state change is appended to its lists and, when a
journal file is attached (:meth:`ExecutionRecord.open_journal`), written to it as one
JSON line, flushed and fsync'ed before the link goes on: the journal survives ``kill -9``
of the process. :func:`write_execution` writes ``execution.csv`` and ``execution.json``
(:meth:`ExecutionRecord.to_dict`).

Times: ``t`` / controller times are the controller's clock since the start of the move
(s, simulated time on a virtual controller); ``wall`` times are seconds since the epoch.
"""
from __future__ import annotations

import json
import os
import time
from dataclasses import dataclass, field

import numpy as np

from wingalign.io.jsonplain import to_plain

__all__ = ["ExecutionRecord", "FEEDBACK_FIELDS", "feedback_columns"]

#: per-sample feedback fields (arrays (K, 3N) but t, state, internal_force, cup_margin (K,))
FEEDBACK_FIELDS = ("t", "act_pos", "cmd_pos", "following_error", "act_torque", "state", "internal_force", "cup_margin")


def feedback_columns(axes) -> list[str]:
    """Columns of execution.csv: t, per axis ActPos, CmdPos, FollowingError, ActTorque, then
    internal_force_est, cup_margin_est (the least cup margin estimated from the torques, N;
    empty where the cell sets no cup limit) and State."""
    cols = ["t"]
    for a in axes:
        cols += [f"{a}.ActPos", f"{a}.CmdPos", f"{a}.FollowingError", f"{a}.ActTorque"]
    return cols + ["internal_force_est", "cup_margin_est", "State"]


@dataclass
class ExecutionRecord:
    """What happened when a program was executed (SI units).

    completed: the program ran to its last set-point. state: the controller's final state
    (idle, running, stopping, stopped, fault). stop_reason: why it stopped (None if it
    completed), e.g. "following_error: P2.z", "stop_command", "watchdog", "client:
    internal_force". stopped_at: controller time of standstill, s. max_following_error: m
    (with max_following_error_axis). final_joint: {"P1.x": m, ...} the last ActPos.
    link_lost_at: controller time of the last feedback before the link was lost, s (None
    if it was not). peak_internal_force: N, estimated from the torques. min_cup_margin: N,
    the least cup margin the controller reported (None if unchecked). commands: [{"command",
    "wall", "t", ...}]. state_changes: [{"state", "wall", "t", "reason"}]. feedback: dict of
    arrays (see :data:`FEEDBACK_FIELDS`). plan_hash, endpoint, shift ({"P1.x": m}).
    stopped_by: who stopped a move that did not complete, for the audit trail: the
    user who asked (a :class:`~wingalign.execute.link.StopAsked`'s actor), "station" for
    the station's own supervision or dead-man, "controller" when the controller stopped
    by itself (its watchdog, its supervisor), "operator" for a bare ``True``.
    """

    axes: tuple
    plan_hash: str = ""
    endpoint: str = ""
    completed: bool = False
    state: str = "idle"
    stop_reason: str | None = None
    stopped_at: float | None = None
    max_following_error: float = 0.0
    max_following_error_axis: str | None = None
    final_joint: dict = field(default_factory=dict)
    link_lost_at: float | None = None
    peak_internal_force: float = 0.0
    min_cup_margin: float | None = None
    shift: dict = field(default_factory=dict)
    commands: list = field(default_factory=list)
    state_changes: list = field(default_factory=list)
    notes: list = field(default_factory=list)
    controller: dict = field(default_factory=dict)
    stopped_by: str | None = None
    _rows: list = field(default_factory=list, repr=False)
    _journal: object = field(default=None, repr=False)

    # ------------------------------------------------------------------ journal
    def open_journal(self, path) -> None:
        """Append every command and state change to ``path`` (JSON lines, fsync'ed)."""
        self._journal = open(path, "a", encoding="utf-8")
        self._write_journal({"event": "open", "axes": list(self.axes), "plan_hash": self.plan_hash, "endpoint": self.endpoint, "wall": time.time()})

    def close_journal(self) -> None:
        if self._journal is not None:
            self._journal.close()
            self._journal = None

    def _write_journal(self, obj) -> None:
        if self._journal is None:
            return
        self._journal.write(json.dumps(to_plain(obj), allow_nan=False) + "\n")
        self._journal.flush()
        os.fsync(self._journal.fileno())

    # ------------------------------------------------------------------ events
    def command(self, name: str, t: float | None = None, **detail) -> dict:
        """Record a command sent (before sending it): name, wall time, controller time."""
        ev = {"command": name, "wall": time.time(), "t": t, **detail}
        self.commands.append(ev)
        self._write_journal({"event": "command", **ev})
        return ev

    def state_change(self, state: str, t: float | None = None, reason: str | None = None) -> None:
        """Record a new controller state (only when it differs from the last one)."""
        if self.state_changes and self.state_changes[-1]["state"] == state:
            return
        ev = {"state": state, "wall": time.time(), "t": t, "reason": reason}
        self.state_changes.append(ev)
        self.state = state
        self._write_journal({"event": "state", **ev})

    def note(self, text: str) -> None:
        self.notes.append(text)
        self._write_journal({"event": "note", "text": text, "wall": time.time()})

    def add_feedback(self, sample: dict) -> None:
        """Append one feedback sample (t, act_pos (3N,), cmd_pos, following_error,
        act_torque, state, internal_force, cup_margin) and update the peaks and the final joints."""
        self._rows.append(sample)
        fe = np.abs(np.asarray(sample["following_error"], dtype=float))
        j = int(np.argmax(fe))
        if fe[j] > self.max_following_error:
            self.max_following_error = float(fe[j])
            self.max_following_error_axis = self.axes[j]
        fi = sample.get("internal_force")
        if fi is not None and np.isfinite(fi) and fi > self.peak_internal_force:
            self.peak_internal_force = float(fi)
        self.final_joint = {a: float(v) for a, v in zip(self.axes, sample["act_pos"])}

    @property
    def last_t(self) -> float | None:
        return float(self._rows[-1]["t"]) if self._rows else None

    @property
    def feedback(self) -> dict:
        """The samples as arrays: t (K,), act_pos/cmd_pos/following_error/act_torque (K, 3N), state (K,) str,
        internal_force (K,) N, cup_margin (K,) N (NaN: not estimated or no cup limit)."""
        n = len(self.axes)
        rows = self._rows
        out = {"t": np.array([r["t"] for r in rows], dtype=float), "state": np.array([r["state"] for r in rows], dtype=object),
               "internal_force": np.array([r.get("internal_force", np.nan) for r in rows], dtype=float),
               "cup_margin": np.array([np.nan if r.get("cup_margin") is None else r["cup_margin"] for r in rows], dtype=float)}
        for k in ("act_pos", "cmd_pos", "following_error", "act_torque"):
            out[k] = np.array([r[k] for r in rows], dtype=float).reshape(len(rows), n)
        return out

    # ------------------------------------------------------------------ output
    def to_dict(self) -> dict:
        """The content of execution.json (plain JSON types, SI units)."""
        return to_plain({
            "completed": self.completed, "state": self.state, "stop_reason": self.stop_reason, "stopped_at": self.stopped_at,
            "max_following_error": self.max_following_error, "max_following_error_axis": self.max_following_error_axis,
            "final_joint": self.final_joint, "link_lost_at": self.link_lost_at, "peak_internal_force": self.peak_internal_force,
            "min_cup_margin": self.min_cup_margin, "plan_hash": self.plan_hash, "endpoint": self.endpoint, "start_shift": self.shift,
            "samples": len(self._rows), "commands": self.commands, "state_changes": self.state_changes, "notes": self.notes,
            "controller": self.controller, "stopped_by": self.stopped_by,
        })

    def table(self) -> tuple[list[str], np.ndarray, np.ndarray]:
        """(columns, numbers (K, C - 1), states (K,)) of execution.csv."""
        fb = self.feedback
        K = len(fb["t"])
        per = np.stack([fb["act_pos"], fb["cmd_pos"], fb["following_error"], fb["act_torque"]], axis=-1).reshape(K, 4 * len(self.axes))
        data = np.concatenate([fb["t"][:, None], per, fb["internal_force"][:, None], fb["cup_margin"][:, None]], axis=1)
        return feedback_columns(self.axes), data, fb["state"]

    def write(self, folder) -> None:
        """Write execution.csv and execution.json into ``folder`` (an existing folder)."""
        from pathlib import Path

        from wingalign.io.results import write_json

        folder = Path(folder)
        cols, data, states = self.table()
        with open(folder / "execution.csv", "w", newline="") as fh:
            fh.write(",".join(cols) + "\n")
            for row, st in zip(data, states):
                fh.write(",".join(f"{v:.17g}" for v in row) + f",{st}\n")
        write_json(folder / "execution.json", self.to_dict())
