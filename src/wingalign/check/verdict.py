"""The one verdict of every command: may the wing move?

Every command that judges something (``check``, ``plan``, ``simulate``, ``report``,
``servo``, ``measure``, ``fk``, and the execute / session / station / study commands)
collects :class:`Finding` s from the parts it ran and combines them with :func:`combine`
into one :class:`Verdict`; the command prints ``verdict.headline()``, writes
``verdict.to_dict()`` into its JSON (key ``"verdict"``) and exits with
``verdict.exit_code``:

====  ==========  ===================================================================
code  name        meaning
====  ==========  ===================================================================
0     GO          every part that was checked passed, and something was checked
1     NO_GO       a limit is broken, the measurement is poor, the servo run stopped or
                  broke a limit, or nothing was checked (unless ``--allow-unchecked``)
2     BAD_INPUT   a refusal: bad input, too few samples, a non-finite value in a result
                  (raised as :class:`~wingalign.model.errors.InputError`, nothing written)
3     LINK_LOST   the link to the controller was lost (the axes were told to stop)
70    INTERNAL    an unexpected exception (a bug): one line, details in a file
====  ==========  ===================================================================

The parts: :func:`from_limits` (a :class:`~wingalign.check.limits.CheckResult`),
:func:`from_measurement` (a metrology fit: outliers not rejected, rms above
``--max-rms``), :func:`from_servo` (``servo.json``'s summary: supervisor stop, cup limit,
following error, internal force, torque saturation, Monte Carlo runs) and
:func:`link_lost`; :func:`from_execution` (a move carried out on a controller:
``execution.json``'s record) and :func:`from_session` (an alignment session's outcome);
:func:`refused` is the verdict of a refusal that a command records
rather than raises (the session's correction that cannot be checked). The margin a check demands of every limit (``--margin 10%``) is
parsed by :func:`parse_margin`; the check applies it (one home: a limit holds when its
margin, as defined in :mod:`wingalign.check.limits`, is at least the required one).

Refusals that every command shares live here too: :func:`require_samples` (too few
samples to check a move) and :func:`require_finite` (a non-finite value anywhere in a
result). Imports only numpy and :mod:`wingalign.model.errors`.
"""
from __future__ import annotations

import math
import re
from dataclasses import dataclass, field
from enum import IntEnum


from wingalign.model.errors import InputError

__all__ = ["Exit", "Finding", "Verdict", "combine", "from_limits", "from_measurement", "from_servo", "from_execution", "from_session", "session_verdict",
           "link_lost", "refused",
           "parse_margin", "require_samples", "require_finite", "MIN_SAMPLES", "NonFiniteResult"]

#: a move is checked at no fewer samples (both ends included). The check refines every
#: margin minimum between its two neighbouring samples (wingalign.check.limits); a bracket
#: holds one extremum only if the samples resolve the quintic's 2 acceleration and 3 jerk
#: extrema: 11 samples (10 intervals) leave at least two intervals between them.
MIN_SAMPLES = 11


class Exit(IntEnum):
    """The exit codes of every wingalign command."""

    GO = 0
    NO_GO = 1
    BAD_INPUT = 2
    LINK_LOST = 3
    INTERNAL = 70


class NonFiniteResult(InputError):
    """A result holds a NaN or an infinity (overflowing inputs): a refusal, never a pass."""


@dataclass(frozen=True)
class Finding:
    """One judged part. part: "limits", "measurement", "servo", "link" or "unchecked";
    ok: it passed; message: one sentence for the terminal and the report; data: details
    (plain JSON)."""

    part: str
    ok: bool
    message: str
    data: dict = field(default_factory=dict)

    def to_dict(self) -> dict:
        return {"part": self.part, "ok": self.ok, "message": self.message, **({"data": self.data} if self.data else {})}


@dataclass(frozen=True)
class Verdict:
    """The combined verdict: exit_code (an :class:`Exit`), the findings, the parts checked."""

    exit_code: Exit
    findings: tuple
    checked: tuple
    allow_unchecked: bool = False

    @property
    def go(self) -> bool:
        return self.exit_code == Exit.GO

    @property
    def reasons(self) -> list[str]:
        """The messages of the findings that failed (empty for a go)."""
        return [f.message for f in self.findings if not f.ok]

    @property
    def label(self) -> str:
        return {Exit.GO: "GO", Exit.NO_GO: "NO-GO", Exit.BAD_INPUT: "REFUSED", Exit.LINK_LOST: "LINK LOST"}.get(self.exit_code, self.exit_code.name)

    def headline(self) -> str:
        """One line: "GO: limits, measurement checked" or "NO-GO: <first reason> (+2 more)"."""
        if self.go:
            if not self.checked:
                return "GO: nothing was checked (allowed by --allow-unchecked)"
            return f"GO: {', '.join(self.checked)} checked, all passed"
        r = self.reasons
        more = f" (+{len(r) - 1} more)" if len(r) > 1 else ""
        return f"{self.label}: {r[0]}{more}" if r else self.label

    def to_dict(self) -> dict:
        return {"go": self.go, "exit_code": int(self.exit_code), "label": self.label, "checked": list(self.checked),
                "reasons": self.reasons, "allow_unchecked": self.allow_unchecked, "findings": [f.to_dict() for f in self.findings]}


def combine(*parts, allow_unchecked: bool = False, require: tuple = (), offer: bool = True) -> Verdict:
    """One :class:`Verdict` from lists of :class:`Finding` (one list per part run).

    A part's findings with ok=True count as checked. Nothing checked is a no-go unless
    ``allow_unchecked``, and so is a part named in ``require`` that has no finding (a
    command judging a move requires "limits": a good measurement does not make a move
    whose limits nobody checked a go). A lost link (part "link") outranks a no-go.
    offer=False: the message does not point at ``--allow-unchecked`` (a command without it).
    """
    findings = [f for p in parts for f in p]
    checked = tuple(dict.fromkeys(f.part for f in findings if f.part not in ("unchecked", "link")))
    hint = "; --allow-unchecked accepts that" if offer else ""
    if not any(f.part == "link" for f in findings):
        missing = [p for p in require if not any(f.part == p for f in findings)]
        if not checked or missing:
            what = "nothing was checked" + ("" if not checked else f" of the move's {', '.join(missing)}")
            findings.append(Finding("unchecked", allow_unchecked, what + (
                " (allowed by --allow-unchecked)" if allow_unchecked else f": the cell sets no limit this command can check{hint}")))
    if any(f.part == "link" and not f.ok for f in findings):
        code = Exit.LINK_LOST
    elif all(f.ok for f in findings):
        code = Exit.GO
    else:
        code = Exit.NO_GO
    return Verdict(code, tuple(findings), checked, allow_unchecked)


# ---------------------------------------------------------------------------
# The parts
# ---------------------------------------------------------------------------


def _fmt_si(x: float, unit: str) -> str:
    from wingalign.model.display import format_si

    return format_si(x, unit)  # the display unit of the check's table and the report (rpm for a motor speed)


def from_limits(res) -> list[Finding]:
    """Findings of a :class:`~wingalign.check.limits.CheckResult`: one per broken limit
    (worst first), or one passing finding when every checked limit holds; [] when the
    cell sets no limit (nothing checked)."""
    if not res.margins and not res.violations:
        return []
    req = getattr(res, "required_margin", 0.0)
    out = []
    for v in res.violations:
        if v["quantity"] == "qp_status":
            msg = f"the optimal program failed at t = {v['time']:.6g} s ({v['worst']})"
        else:
            when = "" if v["time"] is None else f" at t = {v['time']:.4g} s"
            msg = (f"{v['positioner']}.{v['axis']} {v['quantity']}: {_fmt_si(v['worst'], v['unit'])} against a limit of "
                   f"{_fmt_si(v['limit'], v['unit'])} (margin {v['margin_pct']:.3g} %{f', {100 * req:g} % required' if req else ''}){when}")
        out.append(Finding("limits", False, msg, {k: v[k] for k in ("positioner", "axis", "quantity", "margin_pct", "time")}))
    if not out:
        t = res.tightest or {}
        n = sum(len(q) for axes in res.margins.values() for q in axes.values())
        msg = f"{n} limits hold" + (f" with at least {100 * req:g} % margin" if req else "") + (
            f"; tightest {t['positioner']}.{t['axis']} {t['quantity']} at {t['margin_pct']:.3g} %" if t else "")
        out.append(Finding("limits", True, msg, {"checked": n, "tightest": t}))
    return out


def from_measurement(fit, *, max_rms: float | None = None, label: str = "") -> list[Finding]:
    """Findings of a metrology fit (``wingalign.metrology.fit``): a point scoring above k
    sigma that was not rejected is a no-go (``--reject`` drops it), and so is an rms above
    ``max_rms`` (m; None: no gate)."""
    import numpy as np  # here, not at import: a refusal of bad options loads no numpy

    out = []
    z = np.asarray(fit.normalized, dtype=float)
    for n, zi, d in zip(fit.names, z, fit.distance):
        if np.isfinite(zi) and zi > fit.k:
            out.append(Finding("measurement", False, f"{label}point {n!r} is a {zi:.1f}-sigma outlier (residual {d * 1e3:.4g} mm, "
                               f"k = {fit.k:g}): --reject drops it, or re-measure", {"point": n, "score": float(zi)}))
    if max_rms is not None and not fit.rms <= max_rms:
        out.append(Finding("measurement", False, f"{label}fit rms {fit.rms * 1e3:.4g} mm is above --max-rms {max_rms * 1e3:g} mm",
                           {"rms_m": float(fit.rms), "max_rms_m": max_rms}))
    if not out:
        gate = "" if max_rms is None else f" (<= {max_rms * 1e3:g} mm)"
        out.append(Finding("measurement", True, f"{label}fit rms {fit.rms * 1e3:.4g} mm{gate} over {len(fit.names)} points, no outlier",
                           {"rms_m": float(fit.rms)}))
    return out


def from_servo(s: dict, monte_carlo: dict | None = None) -> list[Finding]:
    """Findings of a servo run's summary (``servo.json``) and, optionally, of its Monte
    Carlo summary: a supervisor stop, a broken cup limit, a following error or internal
    force above its limit, torque saturation, Monte Carlo runs stopped or breaking a cup."""
    out = []
    lim = s.get("limits", {})
    if s.get("detected_at") is not None:
        out.append(Finding("servo", False, f"the supervisor stopped the move: {s.get('detection_reason')} ({s.get('detection_target')}) "
                           f"detected at {s['detected_at']:.4g} s", {"detected_at": s["detected_at"], "reason": s.get("detection_reason")}))
    if s.get("diverged_at") is not None:
        out.append(Finding("servo", False, f"the simulation diverged at {s['diverged_at']:.4g} s", {"diverged_at": s["diverged_at"]}))
    cup = s.get("cup_check") or {}
    if cup.get("broken"):
        fb = cup.get("first_break") or {}
        out.append(Finding("servo", False, f"cup limit broken: {fb.get('positioner')} {fb.get('condition')} at {fb.get('time_s', float('nan')):.4g} s",
                           {"first_break": fb}))
    for key, limkey, what, scale, unit in (("max_following_error", "max_following_error_m", "following error", 1e6, "µm"),
                                           ("max_internal_force", "max_internal_force_N", "internal force", 1.0, "N")):
        v, L = s.get(key), lim.get(limkey)
        if v is not None and L is not None and not v <= L:
            out.append(Finding("servo", False, f"peak {what} {v * scale:.4g} {unit} is above its limit {L * scale:g} {unit}", {key: v, limkey: L}))
    if s.get("saturated_samples"):
        out.append(Finding("servo", False, f"the drives saturated at their torque limit on {s['saturated_samples']} axis-samples",
                           {"saturated_samples": s["saturated_samples"]}))
    if monte_carlo:
        stopped, cups, runs = monte_carlo.get("runs_stopped_by_supervisor", 0), monte_carlo.get("runs_with_cup_limit_broken", 0), monte_carlo.get("runs")
        if stopped or cups:
            out.append(Finding("servo", False, f"Monte Carlo: {stopped} of {runs} runs stopped by the supervisor, {cups} broke a cup limit",
                               {"runs": runs, "stopped": stopped, "cup_broken": cups}))
    if not out:
        msg = "the servo run held every supervised limit" + ("" if cup.get("checked") else " (cups unchecked)")
        if monte_carlo:
            msg += f", and so did {monte_carlo.get('runs')} Monte Carlo runs"
        out.append(Finding("servo", True, msg))
    return out


def from_execution(rec: dict) -> list[Finding]:
    """Findings of a move carried out on a controller (``execution.json``'s content): the
    link lost (exit 3), the move stopped (no-go: a fault, a trip, the operator), or
    completed."""
    if rec.get("link_lost_at") is not None:
        return link_lost(f"the link to the controller was lost at t = {rec['link_lost_at']:.4g} s of the move "
                         "(the controller stops the axes itself)")
    if not rec.get("completed"):
        at = "" if rec.get("stopped_at") is None else f", at standstill at t = {rec['stopped_at']:.4g} s"
        return [Finding("execution", False, f"the move stopped: {rec.get('stop_reason')} (state {rec.get('state')}{at})",
                        {"stop_reason": rec.get("stop_reason"), "state": rec.get("state")})]
    return [Finding("execution", True, f"the move completed ({rec.get('samples', 0)} feedback samples, peak following error "
                    f"{1e6 * (rec.get('max_following_error') or 0.0):.4g} µm)")]


def from_session(outcome: str, reason: str | None, exit_code: int) -> list[Finding]:
    """Findings of an alignment session's outcome (:mod:`wingalign.session.loop`): in
    tolerance (go), not reached or stopped (no-go), or the link lost (exit code 3)."""
    if int(exit_code) == Exit.LINK_LOST:
        return link_lost(reason or "the link to the controller was lost")
    ok = outcome == "in_tolerance" and int(exit_code) == Exit.GO
    return [Finding("session", ok, "the wing is in tolerance" if ok else f"{outcome}: {reason or 'the session did not reach tolerance'}",
                    {"outcome": outcome})]


def session_verdict(outcome: str, reason: str | None, exit_code: int) -> Verdict:
    """The one verdict of an alignment session as recorded: refused (exit 2: a tolerance
    it cannot show, a correction it could not check) with its reason; otherwise
    :func:`from_session`'s findings combined (go, no-go, or the link lost)."""
    if int(exit_code) == Exit.BAD_INPUT:
        return refused(f"{outcome}: {reason or 'a correction was refused'}")
    return combine(from_session(outcome, reason, exit_code))


def refused(message: str) -> Verdict:
    """The verdict of a refusal (exit 2) where a command records it instead of raising the
    :class:`~wingalign.model.errors.InputError` (the alignment session: a correction it
    cannot check, e.g. a non-finite value or too few samples, is recorded and not sent)."""
    return Verdict(Exit.BAD_INPUT, (Finding("refused", False, message),), ())


def link_lost(message: str) -> list[Finding]:
    """The finding of a lost controller link (exit 3): the axes were told to stop."""
    return [Finding("link", False, message)]


# ---------------------------------------------------------------------------
# Shared refusals and the margin option
# ---------------------------------------------------------------------------

_MARGIN = re.compile(r"^\s*([0-9]+(?:\.[0-9]*)?|\.[0-9]+)\s*%\s*$")


def parse_margin(text: str | None, option: str = "--margin") -> float:
    """``"10%"`` -> 0.10: the margin every limit must keep (a fraction in [0, 1)).

    Only percentages are accepted ("0.1" could mean 0.1 % or 10 %)."""
    if text is None or str(text).strip() == "":
        return 0.0
    m = _MARGIN.match(str(text))
    if not m:
        raise InputError(f"{option} = {text!r}: write a percentage, e.g. '10%'")
    v = float(m.group(1)) / 100.0
    if not (0.0 <= v < 1.0):
        raise InputError(f"{option} = {text!r}: must be at least 0 % and below 100 %")
    return v


def require_samples(samples: int, what: str = "the move") -> None:
    """Refuse to check a move sampled fewer than :data:`MIN_SAMPLES` times."""
    if samples < MIN_SAMPLES:
        raise InputError(f"{what} has {samples} sample(s): too few to check (at least {MIN_SAMPLES}); "
                         "raise --rate or --duration (samples = duration x rate + 1)")


def require_finite(where: str, t, **arrays) -> None:
    """Refuse a result holding a NaN or an infinity: ``where`` names the result, ``t``
    (T,) its times, ``arrays`` name -> array with a leading time axis (T, ...)."""
    import numpy as np  # here, not at import: a refusal of bad options loads no numpy

    for name, a in arrays.items():
        a = np.asarray(a, dtype=float)
        if a.size and not np.isfinite(a).all():
            bad = ~np.isfinite(a.reshape(a.shape[0], -1)).all(axis=1) if a.ndim else np.array([True])
            k = int(np.flatnonzero(bad)[0])
            when = f" (first at t = {float(t[k]):.6g} s)" if t is not None and len(t) > k else ""
            raise NonFiniteResult(f"{where}: {name} is not finite at {int(bad.sum())} sample(s){when}: an input overflows "
                                  "(gravity, masses, inertia, leads or the move's size); nothing was judged")


def finite_or_none(x) -> float | None:
    """float(x) if finite, else None (for JSON)."""
    x = float(x)
    return x if math.isfinite(x) else None
