"""Fault scenarios of the servo simulation, parsed from short text specs.

Grammar: ``[TARGET:]KIND[=VALUE][@TIME]``, TARGET a positioner (``P1``) or one of its axes
(``P2.z``), values and times with units (a plain number is SI):

=====================  ==================================================================
``P2.z:stall@5s``      the axis jams at 5 s: it stops dead and stays (its drive keeps
                       pushing).
``P1.x:lag=0.5mm``     the axis's drive follows its command late. A length is the lag at
                       the axis's peak planned speed (delay = lag / peak speed); a time
                       (``lag=0.3s``) is the delay itself. ``@t`` (default 0): from then
                       the drive's command is delayed (it holds still for the delay first).
``P3.y:offset=0.2mm``  the encoder reads this much more than the true position, from
                       ``@t`` (default 0: a wrong homing offset), so the drive puts the
                       axis this much off its command.
``P1:release@8s``      the cup of P1 loses its vacuum at 8 s: its contact can then only
                       push along the cup normal (no force when pulled), with a tangential
                       force up to static_friction times the normal force (0 if unset).
``estop@12s``          emergency stop at 12 s: the command freezes and every axis's brake
                       locks it, the axes one after another over a spread (default 20 ms,
                       ``estop=30ms@12s``), in a fixed random order (seeded).
=====================  ==================================================================

Every bad spec raises :class:`FaultError` (an :class:`~wingalign.model.errors.InputError`)
naming the spec and the bad part.
"""
from __future__ import annotations

import re
from dataclasses import dataclass

from wingalign.model.errors import InputError
from wingalign.model.units import UnitError, to_si

__all__ = ["Fault", "FaultError", "parse_fault", "parse_faults", "KINDS", "DEFAULT_ESTOP_SPREAD"]

#: kind -> (target: "axis" / "positioner" / None, value: "required" / "optional" / None, time required)
KINDS = {
    "stall": ("axis", None, True),
    "lag": ("axis", "required", False),
    "offset": ("axis", "required", False),
    "release": ("positioner", None, True),
    "estop": (None, "optional", True),
}
#: default spread of the brake instants of an e-stop, s
DEFAULT_ESTOP_SPREAD = 0.02

_RE = re.compile(r"^(?:(?P<target>[^:=@]+):)?(?P<kind>[A-Za-z_]+)(?:=(?P<value>[^@]*))?(?:@(?P<at>.*))?$")


class FaultError(InputError):
    """A fault spec that cannot be used; the message names the spec and the bad part."""


@dataclass(frozen=True)
class Fault:
    """One parsed fault.

    kind: "stall", "lag", "offset", "release" or "estop". spec: the text it came from.
    positioner: index (None for estop). axis: 0/1/2 for x/y/z (None unless an axis fault).
    value: SI value (lag: m or s per value_unit; offset: m; estop: spread, s), or None.
    value_unit: "length" or "time" (lag), "length" (offset), "time" (estop), or None.
    at: start time, s.
    """

    kind: str
    spec: str
    positioner: int | None = None
    axis: int | None = None
    value: float | None = None
    value_unit: str | None = None
    at: float = 0.0

    def target(self, names) -> str:
        """Human name of the target: "P2.z", "P1" or "cell"."""
        if self.positioner is None:
            return "cell"
        name = names[self.positioner]
        return name if self.axis is None else f"{name}.{'xyz'[self.axis]}"


def _quantity(spec: str, what: str, text: str, kinds: tuple[str, ...]):
    """(SI value, kind) of ``text``, trying each unit kind in order."""
    last = None
    try:  # a bare number is SI
        v = float(text.strip())
    except ValueError:
        pass
    else:
        if v == v and abs(v) != float("inf"):
            return v, kinds[0]
    for kind in kinds:
        try:
            return to_si(text.strip(), kind), kind
        except UnitError as exc:
            last = exc
    want = " or ".join(k.replace("_", " ") for k in kinds)
    raise FaultError(f"--fault {spec!r}: {what} = {text!r} is not a {want} ({last})") from None


def parse_fault(spec: str, names, *, duration: float | None = None) -> Fault:
    """Parse one fault spec for a cell whose positioners are ``names``.

    duration: the simulated time, s (a fault starting after it is an error).
    """
    if not isinstance(spec, str) or not spec.strip():
        raise FaultError(f"--fault {spec!r}: empty fault spec (e.g. 'P2.z:stall@5s')")
    text = spec.strip().replace(" ", "")
    m = _RE.match(text)
    if m is None:
        raise FaultError(f"--fault {spec!r}: cannot read it; the form is [TARGET:]KIND[=VALUE][@TIME], e.g. 'P2.z:stall@5s'")
    kind = m["kind"].lower()
    if kind not in KINDS:
        raise FaultError(f"--fault {spec!r}: unknown fault kind {m['kind']!r} (known: {', '.join(KINDS)})")
    want_target, want_value, need_time = KINDS[kind]
    target, value, at = m["target"], m["value"], m["at"]

    pos = axis = None
    if want_target is None:
        if target is not None:
            raise FaultError(f"--fault {spec!r}: {kind} acts on the whole cell and takes no target (got {target!r})")
    else:
        if target is None:
            example = "P2.z" if want_target == "axis" else "P1"
            raise FaultError(f"--fault {spec!r}: {kind} needs a target {'axis' if want_target == 'axis' else 'positioner'}, e.g. '{example}:{kind}'")
        if target in names:
            pos = list(names).index(target)
        elif "." in target and target.rsplit(".", 1)[0] in names:
            pname, aname = target.rsplit(".", 1)
            pos = list(names).index(pname)
            if aname.lower() not in ("x", "y", "z"):
                raise FaultError(f"--fault {spec!r}: axis {aname!r} of {pname} must be x, y or z")
            axis = "xyz".index(aname.lower())
        else:
            raise FaultError(f"--fault {spec!r}: no positioner named {target.rsplit('.', 1)[0]!r} in this cell (positioners: {', '.join(names)})")
        if want_target == "axis" and axis is None:
            raise FaultError(f"--fault {spec!r}: {kind} needs an axis, e.g. '{names[pos]}.x:{kind}'")
        if want_target == "positioner" and axis is not None:
            raise FaultError(f"--fault {spec!r}: {kind} acts on a positioner's cup, give '{names[pos]}:{kind}' without an axis")

    val = unit = None
    if value is not None and want_value is None:
        raise FaultError(f"--fault {spec!r}: {kind} takes no value (got {value!r})")
    if value is None and want_value == "required":
        raise FaultError(f"--fault {spec!r}: {kind} needs a value, e.g. '{kind}=0.5mm'")
    if value is not None:
        if value == "":
            raise FaultError(f"--fault {spec!r}: empty value after '='")
        if kind == "lag":
            val, unit = _quantity(spec, "lag", value, ("length", "time"))
            if not val > 0:
                raise FaultError(f"--fault {spec!r}: lag = {value!r} must be positive")
        elif kind == "offset":
            val, unit = _quantity(spec, "offset", value, ("length",))
            if val == 0:
                raise FaultError(f"--fault {spec!r}: offset = {value!r} must be non-zero")
        elif kind == "estop":
            val, unit = _quantity(spec, "spread", value, ("time",))
            if not val >= 0:
                raise FaultError(f"--fault {spec!r}: spread = {value!r} must be >= 0")
    if kind == "estop" and val is None:
        val, unit = DEFAULT_ESTOP_SPREAD, "time"

    if at is None:
        if need_time:
            raise FaultError(f"--fault {spec!r}: {kind} needs a start time, e.g. '{text}@5s'")
        t0 = 0.0
    else:
        if at == "":
            raise FaultError(f"--fault {spec!r}: empty time after '@'")
        t0, _ = _quantity(spec, "time", at, ("time",))
        if t0 < 0:
            raise FaultError(f"--fault {spec!r}: time {at!r} must be >= 0")
        if duration is not None and t0 > duration:
            raise FaultError(f"--fault {spec!r}: time {at!r} is after the end of the simulation ({duration:g} s)")
    return Fault(kind=kind, spec=spec, positioner=pos, axis=axis, value=val, value_unit=unit, at=t0)


def parse_faults(specs, names, *, duration: float | None = None) -> tuple[Fault, ...]:
    """Parse several specs; at most one fault of a kind per target (and one e-stop)."""
    out = []
    seen = {}
    for s in specs or ():
        f = s if isinstance(s, Fault) else parse_fault(s, names, duration=duration)
        key = (f.kind, f.positioner, f.axis)
        if key in seen:
            raise FaultError(f"--fault {f.spec!r}: a second {f.kind} fault on {f.target(names)} (first: {seen[key]!r})")
        seen[key] = f.spec
        out.append(f)
    return tuple(out)
