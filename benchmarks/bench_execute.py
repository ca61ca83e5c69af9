"""Benchmark of the virtual controller and the execution link (issue 10 targets).

Run:  .venv/bin/python benchmarks/bench_execute.py [--real-time] [--calibration]

* anchor: the one-shot servo kernel over the paper's 20 s move at 1 kHz (simulate_kernel
  through run_inputs), measured in this run; the other figures are given as ratios to it
  too, so that a loaded machine shows as a loaded anchor.
* --speed 20 over OPC UA on loopback (a ControllerServer in this process's thread, the
  OpcUaLink client): the wall time of the 20 s move from Start to completion (target:
  about 1 s), of the load (7 MB of set-points), and of the whole execute.
* --real-time (20 s of wall time): the controller at speed 1, 1 kHz servo, publishing
  its variables at 10 Hz while a second client reads every axis's variables at 10 Hz:
  the loop's busy fraction (its margin is 1 / busy), the simulated time's lag behind the
  wall clock at the end, and the loop turns that overran their 5 ms.
* --calibration: the internal forces that 0.2 mm / 0.002 deg calibration errors cause
  on the paper's move against the cups' slip capacity, 20 seeds (docs/execute.md).
"""
from __future__ import annotations

import argparse
import asyncio
import os
import sys
import threading
import time
from pathlib import Path

import numpy as np

import wingalign
from wingalign.execute.controller import Controller
from wingalign.execute.opcua_link import OpcUaLink
from wingalign.execute.opcua_server import ControllerServer
from wingalign.execute.program import SetpointProgram
from wingalign.servo import api as S
from wingalign.virtual import CalibrationErrors, VirtualCell

sys.path.insert(0, str(Path(__file__).resolve().parent))
from _timing import timeit  # noqa: E402

LIMITS = Path(__file__).resolve().parents[1] / "cells" / "paper-2009-limits.toml"


class ServerThread:
    """A ControllerServer on a free loopback port, in a thread with its own event loop."""

    def __init__(self, controller):
        self.ctl = controller
        self.ready = threading.Event()
        self.done = None
        self.thread = threading.Thread(target=self._run, daemon=True)
        self.thread.start()
        if not self.ready.wait(60):
            raise TimeoutError("the server did not start")

    def _run(self):
        async def main():
            self.srv = ControllerServer(self.ctl, "opc.tcp://127.0.0.1:0")
            await self.srv.start()
            self.done = asyncio.Event()
            self.loop = asyncio.get_running_loop()
            self.ready.set()
            await self.done.wait()
            await self.srv.stop()

        asyncio.run(main())

    @property
    def endpoint(self):
        return f"opc.tcp://127.0.0.1:{self.srv.port}"

    def close(self):
        self.loop.call_soon_threadsafe(self.done.set)
        self.thread.join(10)


def anchor(cell, repeat):
    inp = S.build_inputs(cell)
    S.run_inputs(inp)
    med, mn = timeit(lambda: S.run_inputs(inp), repeat)
    print(f"anchor: one-shot servo kernel, {cell.move.duration:g} s at 1 kHz: median {med:.3f} s, min {mn:.3f} s ({cell.move.duration / mn:.1f}x real time)")
    return mn


def speed20(cell, prog, a0):
    st = ServerThread(Controller(VirtualCell(cell), speed=20, watchdog=2.0))
    try:
        t0 = time.perf_counter()
        link = OpcUaLink(st.endpoint, cell=cell)
        t1 = time.perf_counter()
        marks = {}

        def on_fb(s):
            marks.setdefault("first", time.perf_counter())
            marks["last"] = time.perf_counter()

        rec = link.execute(prog, on_feedback=on_fb)
        t2 = time.perf_counter()
        link.close()
    finally:
        st.close()
    start = next(c["wall"] for c in rec.commands if c["command"] == "start")
    load = next(c["wall"] for c in rec.commands if c["command"] == "load")
    end = next(c["wall"] for c in rec.state_changes if c["state"] == "idle" and c["t"] is not None)
    move = end - start
    print(f"--speed 20 over OPC UA: the {prog.duration:g} s move took {move:.3f} s from Start to completion (target about 1 s: {'ok' if move < 1.5 else 'MISSED'}; "
          f"{move / a0:.2f} x the anchor); load {start - load:.3f} s; connect {t1 - t0:.3f} s; whole execute {t2 - t1:.3f} s; completed={rec.completed}, {len(rec.feedback['t'])} samples")


def real_time(cell, prog, a0, seconds):
    c = Controller(VirtualCell(cell), speed=1.0, watchdog=2.0)
    st = ServerThread(c)
    stop = threading.Event()
    reads = [0]

    def reader():  # a second client reading every axis's variables at 10 Hz (an HMI)
        other = OpcUaLink(st.endpoint)
        try:
            while not stop.is_set():
                other.status()
                reads[0] += 1
                time.sleep(0.1)
        finally:
            other.close()

    try:
        link = OpcUaLink(st.endpoint, cell=cell)
        th = threading.Thread(target=reader, daemon=True)
        th.start()
        s0 = dict(st.srv.loop_stats)
        w0 = time.perf_counter()
        rec = link.execute(prog)
        wall = time.perf_counter() - w0
        stop.set()
        th.join(5)
        link.close()
        s1 = dict(st.srv.loop_stats)
        busy = (s1["busy_s"] - s0["busy_s"]) / wall
        turns = s1["steps"] - s0["steps"]
        over = st.srv.overruns
    finally:
        st.close()
    end = next(x["wall"] for x in rec.state_changes if x["state"] == "idle" and x["t"] is not None)
    start = next(x["wall"] for x in rec.commands if x["command"] == "start")
    lag = (end - start) - prog.duration
    print(f"real time (speed 1, 1 kHz servo, variables published at 10 Hz, a second client reading them at 10 Hz, {reads[0]} reads):")
    print(f"  the {prog.duration:g} s move completed {lag:+.3f} s after its real-time end; the loop was busy {100 * busy:.1f} % of the wall time "
          f"(margin {1 / busy:.1f}x); {over} of {turns} loop turns overran 5 ms; completed={rec.completed}")
    print(f"  busy time per simulated second {busy:.3f} s = {busy / (a0 / prog.duration):.2f} x the anchor's")


def calibration(cell, prog, seeds):
    from wingalign.servo import kernel as K
    from wingalign.servo.supervisor import cup_margins, internal_force_limit

    e = CalibrationErrors(0.2e-3, np.deg2rad(0.002))
    c = cell.contact
    rows = []
    for seed in range(seeds):
        vc = VirtualCell(cell, errors=e, seed=seed)
        p = prog.start_at(vc.encoders().ravel())
        inp = vc.prepare_move(p)
        # the supervisor off, so that the forces of the whole move are seen (with it, the
        # moves past the derived internal-force limit or a cup margin are stopped)
        for slot in (K.SUP_MAX_FOLLOWING_ERROR, K.SUP_MAX_INTERNAL_FORCE, K.SUP_VACUUM_DELAY):
            inp.supervisor[slot] = np.inf
        inp.supervisor[K.SUP_CUP_MARGIN] = 0.0
        st = vc.start_move(p, prepared=inp)
        st.run_to_end()
        v = st.run_view()
        F = v.contact_force_wing
        fn = np.einsum("tni,ni->tn", F, c.normal)
        ft = np.linalg.norm(F - fn[..., None] * c.normal, axis=-1)
        util = (ft / (c.static_friction * (fn + c.vacuum_hold) / c.safety_factor)).max()
        hold, press, slip = cup_margins(cell, F)
        rows.append((v.internal_force.max(), np.nanmin(slip), util, np.nanmin(hold), np.nanmin(press), st.completed, v.events["reason"]))
    a = np.array([r[:5] for r in rows])
    print(f"calibration errors 0.2 mm / 0.002 deg, {seeds} seeds, {cell.name}:")
    print(f"  peak internal force: median {np.median(a[:, 0]):.0f} N, worst {a[:, 0].max():.0f} N")
    print(f"  least slip margin: median {np.median(a[:, 1]):.0f} N, worst {a[:, 1].min():.0f} N; tangential / slip capacity: median {np.median(a[:, 2]):.2f}, worst {a[:, 2].max():.2f}")
    print(f"  least hold margin {a[:, 3].min():.0f} N, least press margin {a[:, 4].min():.0f} N; seeds over 0.9 of the slip capacity: {[k for k in range(seeds) if a[k, 2] > 0.9]}")
    lim = internal_force_limit(cell)
    print(f"  the supervisor's derived internal-force limit {lim:.0f} N would stop seeds {[k for k in range(seeds) if a[k, 0] > lim]}")


def main() -> None:
    ap = argparse.ArgumentParser()
    ap.add_argument("--repeat", type=int, default=3)
    ap.add_argument("--real-time", action="store_true")
    ap.add_argument("--calibration", action="store_true")
    ap.add_argument("--seeds", type=int, default=20)
    a = ap.parse_args()
    cell = wingalign.load_cell(LIMITS)
    prog = SetpointProgram.from_cell(cell)
    print(f"{cell.name}: {prog.duration:g} s move, {prog.n_samples} samples x {len(prog.axes)} axes; {os.cpu_count()} CPUs, load average {os.getloadavg()[0]:.1f}")
    a0 = anchor(cell, a.repeat)
    speed20(cell, prog, a0)
    if a.real_time:
        real_time(cell, prog, a0, prog.duration)
    if a.calibration:
        calibration(cell, prog, a.seeds)


if __name__ == "__main__":
    main()
