"""The station's settings (what ``wingalign serve`` passes to :func:`create_app`)."""
from __future__ import annotations

from dataclasses import dataclass, field
from pathlib import Path

__all__ = ["StationSettings"]


@dataclass(frozen=True)
class StationSettings:
    """Settings of one station.

    cells: name -> cell file offered on the new-session page (empty: the built-in paper
      case only, under the name "paper-2009").
    controller: "virtual" (the virtual cell, in process) or an OPC UA endpoint
      ``opc.tcp://host:port/...``.
    controller_user / controller_password: the OPC UA credentials (or None).
    virtual_seed: the seed of the virtual cell's calibration errors and tracker noise.
    session_lifetime: s a log-in lasts at most; session_idle: s without a request that end it.
    login_attempts / login_window: failed log-ins allowed per user name and per client
      address in the window (s); then 429 until the window passes.
    max_upload: bytes a point file may have (413 beyond).
    deadman: s a running move may go without a live view (or heartbeat) watching it
      before the station stops it; start_grace: s after the start for a view to connect.
    secure_cookies: mark cookies Secure (set when serving over TLS).
    speed: the virtual link's time scale (1: real time; tests run faster).
    read_threads: threads serving the reads (few: see :mod:`wingalign.station.load`).
    load_rate / load_burst / load_inflight / load_streams: what one log-in may load
      (requests per second, the burst above it, requests at once, live streams open);
      429 beyond it. Stops are never limited.
    max_measurements / max_iterations: a session's budgets, as ``wingalign align``'s
      ``--max-measurements`` (every tracker use counts) and ``--max-iterations``
      (correcting moves); the measure-or-move rule ends the session "not reached" when one
      is spent, saying which.
    """

    cells: dict[str, Path] = field(default_factory=dict)
    controller: str = "virtual"
    controller_user: str | None = None
    controller_password: str | None = None
    virtual_seed: int = 0
    session_lifetime: float = 8 * 3600.0
    session_idle: float = 30 * 60.0
    login_attempts: int = 5
    login_window: float = 300.0
    max_upload: int = 2 * 1024 * 1024
    deadman: float = 5.0
    start_grace: float = 15.0
    secure_cookies: bool = False
    speed: float = 1.0
    read_threads: int = 4
    load_rate: float = 25.0
    load_burst: float = 100.0
    load_inflight: int = 6
    load_streams: int = 4
    max_measurements: int = 10
    max_iterations: int = 5
