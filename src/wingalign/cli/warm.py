"""``wingalign warm``: compile the kernels once, so the first real command starts fast.

The ahead-of-time builds of the inverse pipeline and the servo loop (core.compiled) and
numba's JIT of the servo loop (Monte Carlo, the station) are cached beside the installed
package; ``make run`` calls this after installing. docs/setup.md gives the cold-start cost.
"""
from __future__ import annotations

import time

from wingalign.cli.common import JsonDataOpt, app, console, emit_json, handles_input_errors

__all__ = ["warm_cmd"]


@app.command("warm")
@handles_input_errors
def warm_cmd(json_out: bool = JsonDataOpt):
    """Build the simulation and servo kernels ahead of time, and numba's JIT of the servo loop (a one-time cost after installing)."""
    import wingalign
    from wingalign.core import compiled
    from wingalign.core import kernel as CK
    from wingalign.servo import api as S

    cell = wingalign.load_cell(None).with_move(rate=10.0)
    t0 = time.perf_counter()
    wingalign.simulate(cell)  # the kernel (engine="numba"), from its ahead-of-time build
    t1 = time.perf_counter()
    servo = S.warm_up()
    inverse_ahead = compiled.built(CK._samples)
    if json_out:
        emit_json({"inverse_pipeline_s": t1 - t0, "servo_kernel_s": servo["ahead_s"], "servo_jit_s": servo["jit_s"],
                   "ahead_of_time": {"inverse_pipeline": inverse_ahead, "servo_kernel": servo["ahead"]}})
        return
    how = {True: "ahead of time", False: "numba's JIT only (no build: see docs/performance.md)"}
    console.print(f"compiled: inverse pipeline {t1 - t0:.1f} s ({how[inverse_ahead]}), servo kernel {servo['ahead_s']:.1f} s "
                  f"({how[servo['ahead']]}), servo JIT for Monte Carlo and the station {servo['jit_s']:.1f} s", highlight=False)
