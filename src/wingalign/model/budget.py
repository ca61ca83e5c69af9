"""Bounds on the work a command may start: refuse (exit 2) before allocating, naming the option.

The arrays of the pipeline are (T, N, 3) per quantity, so the memory of a run grows as
samples x positioners (and, for the optimal distribution's per-sample programs, as
samples x positioners^2). :func:`require_memory` compares an estimate with
:func:`memory_budget` (half the memory the system reports available, at most
``WINGALIGN_MAX_MEMORY`` bytes when set) and raises an :class:`InputError` naming the
options that set the size. Imports only the standard library and the errors module.
"""
from __future__ import annotations

import os

from wingalign.model.errors import InputError

__all__ = ["memory_budget", "require_memory", "pipeline_bytes", "require_count", "MAX_SAMPLES"]

#: bytes per sample and positioner of the min-norm pipeline and its check (measured with
#: tracemalloc on the paper case at 1001 and 10001 samples: about 9 kB; x2 for headroom)
BYTES_PER_SAMPLE_POSITIONER = 20_000
#: bytes per sample and positioner^2 of the optimal distribution (the (T, m, 3N) program
#: matrices, m about 40 N rows of 8 bytes, plus the solver's copies)
BYTES_PER_SAMPLE_POSITIONER2 = 3_000
#: more samples than this are refused whatever the memory (10 hours at 100 Hz... or 1e7)
MAX_SAMPLES = 10_000_000


def memory_budget() -> int:
    """Bytes a command may use: half of MemAvailable (Linux), else 4 GiB; at most
    WINGALIGN_MAX_MEMORY when that environment variable is set."""
    budget = 4 << 30
    try:
        with open("/proc/meminfo") as fh:
            for line in fh:
                if line.startswith("MemAvailable:"):
                    budget = int(line.split()[1]) * 1024 // 2
                    break
    except (OSError, ValueError, IndexError):
        pass
    cap = os.environ.get("WINGALIGN_MAX_MEMORY")
    if cap:
        try:
            budget = min(budget, int(float(cap)))
        except ValueError:
            pass
    return budget


def pipeline_bytes(samples: int, positioners: int, distribution: str = "min-norm") -> int:
    """Estimated peak bytes of simulating and checking ``samples`` x ``positioners``."""
    b = samples * positioners * BYTES_PER_SAMPLE_POSITIONER
    if distribution == "optimal":
        b += samples * positioners * positioners * BYTES_PER_SAMPLE_POSITIONER2
    return b


def _size(b: float) -> str:
    for unit, f in (("TiB", 1 << 40), ("GiB", 1 << 30), ("MiB", 1 << 20)):
        if b >= f:
            return f"{b / f:.3g} {unit}"
    return f"{b / 1024:.3g} kiB"


def require_memory(nbytes: float, what: str, options: str) -> None:
    """Refuse work estimated at ``nbytes`` above :func:`memory_budget`.

    what: the work ("1e9 samples x 3 positioners"); options: the options that set its size."""
    budget = memory_budget()
    if nbytes > budget:
        raise InputError(f"{what} needs about {_size(nbytes)} of memory, more than the {_size(budget)} available: "
                         f"reduce {options}")


def require_samples_bound(samples: int, positioners: int, distribution: str = "min-norm") -> None:
    """Refuse a move of more than :data:`MAX_SAMPLES` samples or beyond the memory budget."""
    if samples > MAX_SAMPLES:
        raise InputError(f"the move has {samples:.4g} samples (duration x rate + 1), more than {MAX_SAMPLES:.0e}: reduce --rate or --duration")
    require_memory(pipeline_bytes(samples, positioners, distribution), f"{samples} samples x {positioners} positioners"
                   + (" with the optimal distribution" if distribution == "optimal" else ""),
                   "--rate or --duration" + (" (or use --distribution min-norm)" if distribution == "optimal" else ""))


def require_count(value: int, option: str, maximum: int, minimum: int = 0) -> None:
    """Refuse an integer option outside [minimum, maximum] (e.g. --monte-carlo, --substeps)."""
    if not (minimum <= value <= maximum):
        raise InputError(f"{option} = {value}: must be between {minimum} and {maximum}")
