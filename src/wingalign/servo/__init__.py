"""wingalign.servo: the servo simulation, the cell run forward in time.

3N PID-driven axes holding one rigid wing through stiff contacts, with faults and a
supervisor; the compiled kernel (:mod:`wingalign.servo.kernel`, one file so that numba's
disk cache keys on it) and its numpy reference. The public names are those of
:mod:`wingalign.servo.api`, loaded on first use (the kernel needs numba). May import
model, core, check and io.jsonplain; never plotting or terminal output. Only
:mod:`wingalign.servo.api`, the public facade, sits at the io layer and re-exports the
writers of :mod:`wingalign.io.servo_output` (docs/layers.md); no other servo module imports it.
"""
from __future__ import annotations


def __getattr__(name: str):
    if name.startswith("__") or name == "api":
        raise AttributeError(f"module {__name__!r} has no attribute {name!r}")
    import importlib
    import importlib.util

    if importlib.util.find_spec(f"{__name__}.{name}") is not None:  # a submodule (from wingalign.servo import kernel)
        return importlib.import_module(f"{__name__}.{name}")
    api = importlib.import_module("wingalign.servo.api")
    try:
        value = getattr(api, name)
    except AttributeError:
        raise AttributeError(f"module {__name__!r} has no attribute {name!r}") from None
    globals()[name] = value
    return value
