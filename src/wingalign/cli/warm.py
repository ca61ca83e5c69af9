"""``wingalign warm``: compile numba's kernels once, so the first real command starts fast.

The compiled code is cached beside the installed package (numba ``cache=True``); ``make run``
calls this after installing. docs/setup.md gives the cold-start cost it saves.
"""
from __future__ import annotations

import time

from wingalign.cli.common import JsonDataOpt, app, console, emit_json, handles_input_errors

__all__ = ["warm_cmd"]


@app.command("warm")
@handles_input_errors
def warm_cmd(json_out: bool = JsonDataOpt):
    """Compile the simulation and servo kernels into numba's cache (a one-time cost after installing)."""
    import wingalign
    from wingalign.servo import api as S

    cell = wingalign.load_cell(None)
    t0 = time.perf_counter()
    wingalign.simulate(cell.with_move(rate=10.0))
    t1 = time.perf_counter()
    S.run_inputs(S.build_inputs(cell.with_move(duration=0.2), []))
    t2 = time.perf_counter()
    if json_out:
        emit_json({"inverse_pipeline_s": t1 - t0, "servo_kernel_s": t2 - t1})
        return
    console.print(f"compiled: inverse pipeline {t1 - t0:.1f} s, servo kernel {t2 - t1:.1f} s", highlight=False)
