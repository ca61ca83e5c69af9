"""What the API and the pages both do: log in and out, create, approve, execute, stop.

Each action writes its audit event (who, when) to the records. Errors are HTTP errors
the two front ends render their own way (JSON or a page).
"""
from __future__ import annotations

from dataclasses import dataclass

from fastapi import HTTPException, Request
from starlette.concurrency import run_in_threadpool

from wingalign.station import users as us
from wingalign.station.deps import COOKIE, Station
from wingalign.session.records import safe_file_name as safe_filename  # the one home of a stored name
from wingalign.station.moves import MoveBusy
from wingalign.station.security import LoginSession

__all__ = ["NewSession", "FieldError", "Conflict", "log_in", "set_cookie", "log_out", "detail_or_404", "create", "approve", "end", "measure",
           "execute", "stop", "safe_filename", "field_error", "check_form", "angle_field"]


@dataclass(frozen=True)
class NewSession:
    """The settings of a new session as typed: target posture (x, y, z mm; phi, theta, psi
    deg, Euler 313), tolerance (mm; angle deg or None), the point files' unit."""

    cell: str
    target_mm_deg: tuple
    tolerance_mm: float
    angle_tolerance_deg: float | None
    unit: str


class FieldError(Exception):
    """Bad input in one field (422 naming it)."""

    def __init__(self, field: str, message: str):
        super().__init__(message)
        self.field, self.message = field, message


class Conflict(Exception):
    """The session is not in the state the action needs (409)."""


def field_error(field: str, message: str) -> HTTPException:
    return HTTPException(422, [{"loc": ["body", field], "msg": message, "type": "value_error"}])


def angle_field(field: str, text: str | None, *, positive: bool = False) -> float | None:
    """An angle typed with its unit ("0.02 deg", "0.3 mrad", "10 arcsec"), in degrees
    (NewSession's unit); None for an empty field. A bare non-zero number is refused (422
    naming the field, both readings shown: model.units.angle_value)."""
    import math

    from wingalign.model.units import UnitError, angle_value

    if text is None or not str(text).strip():
        return None
    try:
        v = angle_value(str(text))
    except UnitError as exc:
        raise field_error(field, f"{field} = {exc}") from None
    if positive and not v > 0:
        raise field_error(field, f"{field} = {text!r}: must be positive")
    return math.degrees(v)


def _audit(st: Station, actor: str, kind: str, session_id: int | None = None, **detail) -> None:
    with st.records.session() as s, s.begin():
        us.record_event(s, actor, kind, session_id, **detail)


def _client(request: Request) -> str:
    return request.client.host if request.client else "?"


def log_in(st: Station, request: Request, name: str, password: str) -> LoginSession:
    """A new log-in session, or 401 (wrong name or password) / 429 (too many failures)."""
    keys = ("user:" + name.lower(), "addr:" + _client(request))
    wait = st.limiter.retry_after(*keys)
    if wait > 0:
        raise HTTPException(429, f"too many failed log-ins: try again in {wait:.0f} s", headers={"Retry-After": f"{wait:.0f}"})
    user = us.authenticate(st.records, name, password)
    if user is None:
        st.limiter.failed(*keys)
        _audit(st, name[:64], "login_failed", address=_client(request))
        raise HTTPException(401, "wrong user name or password")
    st.limiter.succeeded(keys[0])
    s = st.logins.create(user.id, user.name, user.role)
    _audit(st, user.name, "login", address=_client(request), role=user.role)
    return s


def set_cookie(st: Station, response, s: LoginSession) -> None:
    response.set_cookie(COOKIE, s.token, httponly=True, samesite="strict", secure=st.settings.secure_cookies, path="/",
                        max_age=int(st.settings.session_lifetime))


def log_out(st: Station, who: LoginSession) -> None:
    st.logins.end(who.token)
    _audit(st, who.user, "logout")


def detail_or_404(st: Station, session_id: int) -> dict:
    d = st.service.detail(session_id)
    if d is None:
        raise HTTPException(404, f"no session {session_id}")
    return d




async def _read_upload(st: Station, field: str, upload) -> tuple[str, bytes]:
    if upload is None or not getattr(upload, "filename", None):
        raise field_error(field, "no file chosen")
    data = await upload.read(st.settings.max_upload + 1)
    if len(data) > st.settings.max_upload:
        raise HTTPException(413, f"{field}: the file is over {st.settings.max_upload} bytes")
    return safe_filename(upload.filename, f"{field}.csv"), data


def check_form(form: NewSession) -> NewSession:
    """The typed values of a new session against the shared bounds
    (:mod:`wingalign.model.bounds`, as the command line's): 422 naming the field for a
    value not finite or out of range (the form's units: mm, deg)."""
    import math

    from wingalign.model.bounds import BoundError, bounded

    checks = [("tolerance.position", "tolerance", form.tolerance_mm, 1e-3)]
    if form.angle_tolerance_deg is not None:
        checks.append(("tolerance.angle", "angle_tolerance", form.angle_tolerance_deg, math.pi / 180))
    for name, v in zip(("x", "y", "z"), form.target_mm_deg[:3]):
        checks.append(("posture.position", name, v, 1e-3))
    for name, v in zip(("phi", "theta", "psi"), form.target_mm_deg[3:]):
        checks.append(("posture.angle", name, v, math.pi / 180))
    for rule, field, v, scale in checks:
        try:
            bounded(rule, float(v) * scale, field, shown=v)
        except (BoundError, TypeError, ValueError) as exc:
            raise field_error(field, str(exc)) from None
    return form


async def create(st: Station, who: LoginSession, form: NewSession, nominal, measured, *, api: bool) -> int:
    """Fit, plan and check a new session from the uploaded files; its id (422 naming the
    field on bad input; 409 naming the session when the cell runs one already)."""
    check_form(form)
    files = {"nominal": await _read_upload(st, "nominal", nominal), "measured": await _read_upload(st, "measured", measured)}
    try:
        # fit, plan and check take a second or more: off the event loop, so live views and
        # the dead-man of a running move keep their pace meanwhile
        sid = await run_in_threadpool(st.service.create, who.user, form, files)
    except FieldError as exc:
        raise field_error(exc.field, exc.message) from None
    except Conflict as exc:  # the cell runs a session already (session.hold): 409 naming the cell and the session
        raise _conflict(exc) from None
    _audit(st, who.user, "session_created", sid, cell=form.cell, files={k: v[0] for k, v in files.items()})
    return sid


def _conflict(exc: Exception) -> HTTPException:
    return HTTPException(409, str(exc))


def approve(st: Station, who: LoginSession, session_id: int) -> None:
    detail_or_404(st, session_id)
    try:
        st.service.approve(who.user, session_id)  # the recorder writes the "approve" event (who, when, plan hash)
    except Conflict as exc:
        raise _conflict(exc) from None


def end(st: Station, who: LoginSession, session_id: int) -> None:
    """End a waiting session (409 if it is not waiting here or its move runs): recorded,
    its cell released."""
    detail_or_404(st, session_id)
    try:
        st.service.end(who.user, session_id)
    except Conflict as exc:
        raise _conflict(exc) from None
    _audit(st, who.user, "session_ended", session_id)


def execute(st: Station, who: LoginSession, session_id: int) -> None:
    """Start the approved plan's move in the background (409 if not approved or busy)."""
    detail_or_404(st, session_id)
    try:
        run, on_stop, plan_id = st.service.execution(who.user, session_id)
        _audit(st, who.user, "execute", session_id, plan_id=plan_id)
        st.moves.start(session_id, who.user, run, on_stop=on_stop, on_end=lambda job: _ended(st, job))
    except (Conflict, MoveBusy) as exc:
        raise _conflict(exc) from None


async def measure(st: Station, who: LoginSession, session_id: int, measured, unit: str) -> None:
    """The wing measured again after a move on a real cell (409 unless the session waits
    for it; 422 naming the field on bad input): fitted, judged, the next plan made."""
    detail_or_404(st, session_id)
    files = {"measured": await _read_upload(st, "measured", measured)}
    try:
        await run_in_threadpool(st.service.measure, who.user, session_id, files, unit)
    except FieldError as exc:
        raise field_error(exc.field, exc.message) from None
    except Conflict as exc:
        raise _conflict(exc) from None
    _audit(st, who.user, "measure", session_id, file=files["measured"][0])


def _ended(st: Station, job) -> None:
    """The audit event of a move's end: why the station stopped it (a user, the dead-man,
    the shutdown), or that it ran to its end; actor "station"."""
    result = job.result if isinstance(job.result, dict) else {}
    _audit(st, "station", "move_ended", job.session_id, started_by=job.started_by, stop_reason=job.stop_reason,
           stopped_by=job.stopped_by, completed=bool(result.get("completed")), error=job.error)


def stop(st: Station, who: LoginSession, session_id: int | None = None) -> str:
    """Stop the move (of ``session_id``, or whatever moves; allowed to every role):
    "stopping", or "not moving" (the controller is told to stop all the same).

    Nothing here waits for a thread, the records or the controller: the move's stop flag
    is set at once (the move's loop sends the stop at its next poll), and the link's stop
    call, then the audit event, run on the station's own stop worker
    (:class:`~wingalign.station.load.StopWorker`), never behind the reads."""
    job = st.moves.running() if session_id is None else st.moves.get(session_id)
    moving = job is not None and job.running
    run = st.stopper.submit if st.stopper is not None else (lambda fn, *a: fn(*a))
    if moving:
        job.request_stop(f"stop pressed by {who.user}", actor=who.user, dispatch=run)
    else:
        run(st.service.stop_cell)
    run(lambda: _audit(st, who.user, "stop", job.session_id if moving else session_id, moving=moving))
    return "stopping" if moving else "not moving"
