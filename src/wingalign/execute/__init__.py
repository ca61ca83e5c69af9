"""wingalign.execute: carry a planned move out on a positioners' controller.

* :mod:`wingalign.execute.program`: :class:`SetpointProgram`, the set-points of a planned
  move at the servo period, and the start-offset rule.
* :mod:`wingalign.execute.record`: :class:`ExecutionRecord`, what happened (commands,
  state changes, feedback), and its journal that survives ``kill -9``.
* :mod:`wingalign.execute.controller`: :class:`Controller`, the virtual controller's
  logic (program, states, supervisor, watchdog) over a :class:`~wingalign.virtual.VirtualCell`.
* :mod:`wingalign.execute.link`: the :class:`Link` protocol and :class:`SimLink` (in process).
* :mod:`wingalign.execute.opcua_server` / :mod:`wingalign.execute.opcua_link`: the same
  over OPC UA (asyncua).
* :mod:`wingalign.execute.export`: set-points as files (CSV, Parquet, G-code).

May import model, core, metrology, check, servo, virtual and io; never rich or typer.
"""
from __future__ import annotations

import importlib

_NAMES = {
    "SetpointProgram": "program",
    "StartOffsetError": "program",
    "ProgramError": "program",
    "ExecutionRecord": "record",
    "Link": "link",
    "LinkStatus": "link",
    "SimLink": "link",
    "Supervision": "supervision",
    "Controller": "controller",
    "OpcUaLink": "opcua_link",
}


def __getattr__(name: str):
    mod = _NAMES.get(name)
    if mod is None:
        raise AttributeError(f"module {__name__!r} has no attribute {name!r}")
    return getattr(importlib.import_module(f"{__name__}.{mod}"), name)


__all__ = sorted(_NAMES)
