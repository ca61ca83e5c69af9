"""The force distributions other than min-norm, by name, and where each one's simulate is.

The packages above core register theirs (:mod:`wingalign.check` registers "optimal"), so
core never imports them. A registration is the function itself or its dotted path
``"package.module:function"``, imported on first use: ``import wingalign`` registers
"optimal" by path, and so loads no numpy (the command line's ``--help`` stays light).
Plain Python, no numpy.
"""
from __future__ import annotations

import importlib
from typing import Callable

__all__ = ["register_distribution", "distributions", "distribution_function"]

#: distribution name -> callable(cell, rate, *, friction) -> Run, or its "module:function" path
_DISTRIBUTIONS: dict[str, Callable | str] = {}


def register_distribution(name: str, simulate_fn: Callable | str) -> None:
    """Make ``simulate(cell, distribution=name)`` call ``simulate_fn(cell, rate, friction=...)``.

    simulate_fn: the function, or its path "package.module:function" (imported on first use).
    """
    if name == "min-norm":
        raise ValueError("register_distribution: 'min-norm' is the pipeline's own distribution")
    _DISTRIBUTIONS[name] = simulate_fn


def distributions() -> tuple[str, ...]:
    """The names ``simulate`` accepts for ``distribution``."""
    return ("min-norm", *_DISTRIBUTIONS)


def distribution_function(name: str) -> Callable | None:
    """The registered simulate function of ``name`` (imported if registered by path), or None."""
    fn = _DISTRIBUTIONS.get(name)
    if isinstance(fn, str):
        module, _, attr = fn.partition(":")
        fn = getattr(importlib.import_module(module), attr)
        _DISTRIBUTIONS[name] = fn
    return fn
