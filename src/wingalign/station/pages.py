"""The HTML pages (server-rendered, Jinja2 with autoescaping) and their form posts.

Every form carries the log-in session's CSRF token (the log-in form a token of its own,
double-submitted in a cookie); every post redirects (303) to the page to show next.
"""
from __future__ import annotations

import datetime as dt
import secrets
from typing import Optional
from urllib.parse import quote

from fastapi import APIRouter, Depends, File, Form, HTTPException, Request, UploadFile
from fastapi.responses import HTMLResponse, RedirectResponse, Response

from wingalign.station import actions, forms
from wingalign.station import users as us
from wingalign.station.deps import COOKIE, Station, login, may, station
from wingalign.station.security import LoginSession, ROLES, same_token

__all__ = ["router"]

router = APIRouter(include_in_schema=False)
LOGIN_CSRF = "wingalign_login"


def _page(st: Station, request: Request, name: str, who, status: int = 200, **context):
    return st.templates.TemplateResponse(request, name, {"who": who, "moving": st.moves.running(), **context},
                                         status_code=status)


def _safe_next(target: str | None) -> str:
    """Only a path of this site (no scheme, no //host, no backslash): else /sessions."""
    if target and target.startswith("/") and not target.startswith("//") and "\\" not in target:
        return target
    return "/sessions"


def _back(path: str) -> RedirectResponse:
    return RedirectResponse(path, status_code=303)


@router.get("/")
def home():
    return _back("/sessions")


@router.get("/login")
def login_page(request: Request, next: Optional[str] = None, st: Station = Depends(station)):
    token = secrets.token_urlsafe(24)
    r = _page(st, request, "login.html", None, csrf=token, next=_safe_next(next), error=None)
    r.set_cookie(LOGIN_CSRF, token, httponly=True, samesite="strict", secure=st.settings.secure_cookies, path="/login")
    return r


@router.post("/login")
def login_post(request: Request, user: str = Form(..., max_length=64), password: str = Form(..., max_length=1024),
               csrf: str = Form(""), next: str = Form("/sessions"), st: Station = Depends(station)):
    if not same_token(csrf, request.cookies.get(LOGIN_CSRF)):
        raise HTTPException(403, "missing or wrong CSRF token (reload the log-in page)")
    try:
        s = actions.log_in(st, request, user, password)
    except HTTPException as exc:
        if exc.status_code not in (401, 429):
            raise
        r = _page(st, request, "login.html", None, exc.status_code, csrf=csrf, next=_safe_next(next), error=exc.detail)
        return r
    r = _back(_safe_next(next))
    actions.set_cookie(st, r, s)
    r.delete_cookie(LOGIN_CSRF, path="/login")
    return r


@router.post("/logout")
def logout_post(who: LoginSession = Depends(may("read")), st: Station = Depends(station)):
    actions.log_out(st, who)
    r = _back("/login")
    r.delete_cookie(COOKIE, path="/")
    return r


@router.get("/sessions")
def sessions_page(request: Request, cell: Optional[str] = None, since: Optional[dt.date] = None,
                  until: Optional[dt.date] = None, who: LoginSession = Depends(login), st: Station = Depends(station)):
    rows = st.service.list_sessions(cell=cell or None, since=since, until=until)
    return _page(st, request, "sessions.html", who, rows=rows, cells=st.service.recorded_cells(),
                 filters={"cell": cell or "", "since": since or "", "until": until or ""})


def _new_form(st: Station, request: Request, who, values: dict | None = None, errors: dict | None = None, status: int = 200):
    defaults = st.service.defaults()
    typed = {k: v if i < 3 else f"{v:g} deg" for i, (k, v) in enumerate(zip(("x", "y", "z", "phi", "theta", "psi"), defaults["target"]))}
    typed.update(tolerance=defaults["tolerance"], unit="mm", angle_tolerance="", cell=st.service.cell_names()[0])
    typed.update({k: v for k, v in (values or {}).items() if v is not None})
    return _page(st, request, "new.html", who, status, cells=st.service.cell_names(), values=typed, errors=errors or {})


@router.get("/sessions/new")
def new_page(request: Request, who: LoginSession = Depends(may("create", change=False)), st: Station = Depends(station)):
    return _new_form(st, request, who)


@router.post("/sessions/new")
async def new_post(request: Request, nominal: Optional[UploadFile] = File(None), measured: Optional[UploadFile] = File(None),
                   cell: Optional[str] = Form(None), unit: Optional[str] = Form(None), x: Optional[str] = Form(None),
                   y: Optional[str] = Form(None), z: Optional[str] = Form(None), phi: Optional[str] = Form(None),
                   theta: Optional[str] = Form(None), psi: Optional[str] = Form(None), tolerance: Optional[str] = Form(None),
                   angle_tolerance: Optional[str] = Form(None),
                   who: LoginSession = Depends(may("create")), st: Station = Depends(station)):
    """The form comes back (422) with each message beside its field and the typed values
    kept (the files must be chosen again: a browser never refills a file input)."""
    values = {"cell": cell, "unit": unit, "x": x, "y": y, "z": z, "phi": phi, "theta": theta, "psi": psi,
              "tolerance": tolerance, "angle_tolerance": angle_tolerance}
    form, errors = forms.read_new_session(values)
    status = 422
    if form is not None:
        try:
            sid = await actions.create(st, who, form, nominal, measured, api=False)
        except HTTPException as exc:
            if exc.status_code not in (409, 413, 422):
                raise
            errors = forms.errors_of(exc.detail) if exc.status_code == 422 else {
                "cell": forms.web_message(str(exc.detail))} if exc.status_code == 409 else {
                "measured" if "measured" in str(exc.detail) else "nominal": forms.web_message(str(exc.detail))}
            status = exc.status_code if exc.status_code == 409 else 422  # the cell runs a session already: beside the cell
        else:
            return _back(f"/sessions/{sid}")
    return _new_form(st, request, who, values, errors, status)


def _session_view(st: Station, request: Request, who, session_id: int, status: int = 200, **extra):
    from wingalign.station import answer, panels

    d = actions.detail_or_404(st, session_id)
    job = st.moves.get(session_id)
    live = panels.live_of(st.records, session_id, job)
    return _page(st, request, "session.html", who, status, s=d, job=job, figures=st.service.figures(session_id),
                 answer=answer.answer(d), words=answer, deviation=panels.deviation_of(st.records, session_id), live=live,
                 zones=panels.zones_of(d),
                 controller_words=answer.CONTROLLER_WORDS, **extra)


@router.get("/sessions/{session_id}")
def session_page(session_id: int, request: Request, who: LoginSession = Depends(login), st: Station = Depends(station)):
    return _session_view(st, request, who, session_id)


@router.get("/sessions/{session_id}/report")
def report_download(session_id: int, who: LoginSession = Depends(login), st: Station = Depends(station)):
    actions.detail_or_404(st, session_id)
    html = st.service.report_html(session_id)
    if html is None:
        raise HTTPException(404, f"session {session_id} has no plan to report")
    return Response(html, media_type="text/html; charset=utf-8",
                    headers={"Content-Disposition": f'attachment; filename="session-{session_id}-report.html"'})


@router.post("/sessions/{session_id}/approve")
def approve_post(session_id: int, who: LoginSession = Depends(may("approve")), st: Station = Depends(station)):
    actions.approve(st, who, session_id)
    return _back(f"/sessions/{session_id}")


@router.post("/sessions/{session_id}/end")
def end_post(session_id: int, who: LoginSession = Depends(may("end")), st: Station = Depends(station)):
    actions.end(st, who, session_id)
    return _back(f"/sessions/{session_id}")


@router.post("/sessions/{session_id}/execute")
def execute_post(session_id: int, who: LoginSession = Depends(may("execute")), st: Station = Depends(station)):
    actions.execute(st, who, session_id)
    return _back(f"/sessions/{session_id}#live")


@router.post("/sessions/{session_id}/measure")
async def measure_post(request: Request, session_id: int, measured: Optional[UploadFile] = File(None), unit: str = Form("mm"),
                       who: LoginSession = Depends(may("measure")), st: Station = Depends(station)):
    """A bad file: the session page comes back (422) with the message beside the field."""
    try:
        await actions.measure(st, who, session_id, measured, unit)
    except HTTPException as exc:
        if exc.status_code not in (413, 422):
            raise
        errors = forms.errors_of(exc.detail) if exc.status_code == 422 else {"measured": forms.web_message(str(exc.detail))}
        return _session_view(st, request, who, session_id, 422, measure_errors=errors, measure_unit=unit)
    return _back(f"/sessions/{session_id}")


@router.post("/sessions/{session_id}/stop")
async def stop_post(session_id: int, who: LoginSession = Depends(may("stop")), st: Station = Depends(station)):
    actions.stop(st, who, session_id)
    return _back(f"/sessions/{session_id}#live")


@router.post("/stop")
async def stop_all_post(request: Request, who: LoginSession = Depends(may("stop")), st: Station = Depends(station)):
    job = st.moves.running()
    actions.stop(st, who, None)
    return _back(f"/sessions/{job.session_id}#live" if job else "/sessions")


@router.get("/cells")
def cells_page(request: Request, who: LoginSession = Depends(login), st: Station = Depends(station)):
    """The floor: every cell and what it is doing (its latest session's state, in words)."""
    from wingalign.station import answer

    rows = st.service.list_sessions()
    cells = []
    for name in st.service.recorded_cells():
        latest = next((r for r in rows if r["cell"] == name), None)
        d = st.service.detail(latest["id"]) if latest else None
        cells.append({"name": name, "session": latest, "state": d["state"] if d else None,
                      "words": answer.state_words(d["state"], answer.stop_reason(d)) if d else "No session yet",
                      "kind": answer.kind_of(d["state"]) if d else "ok"})
    return _page(st, request, "cells.html", who, cells=cells)


@router.get("/cells/{cell_name}")
def cell_page(cell_name: str, request: Request, virtual: bool = False, who: LoginSession = Depends(login),
              st: Station = Depends(station)):
    """One cell's history: the individuals chart of the deviation each session left."""
    from wingalign.metrology.spc import RULE_TEXT
    from wingalign.session.query import trend
    from wingalign.station.trendfig import trend_figures

    if cell_name not in st.service.recorded_cells():
        raise HTTPException(404, f"no cell {cell_name!r} on this station or in its records")
    t = trend(st.records, cell_name, virtual=virtual)
    return _page(st, request, "cell.html", who, cell=cell_name, trend=t, figures=trend_figures(t), virtual=virtual,
                 rule_text=RULE_TEXT)


@router.get("/users")
def users_page(request: Request, who: LoginSession = Depends(may("users", change=False)), st: Station = Depends(station)):
    return _page(st, request, "users.html", who, users=us.list_users(st.records), roles=ROLES,
                 events=us.list_events(st.records, limit=100))


@router.post("/users/add")
def users_add(name: str = Form(...), role: str = Form(...), password: str = Form(...),
              who: LoginSession = Depends(may("users")), st: Station = Depends(station)):
    try:
        us.add_user(st.records, name, role, password, actor=who.user)
    except us.UserError as exc:
        field = "name" if str(exc).startswith("user") else "role" if str(exc).startswith("role") else "password"
        raise actions.field_error(field, str(exc)) from None
    return _back("/users")


@router.post("/users/remove")
def users_remove(name: str = Form(...), who: LoginSession = Depends(may("users")), st: Station = Depends(station)):
    try:
        info = us.remove_user(st.records, name, actor=who.user)
    except us.UserError as exc:
        raise actions.field_error("name", str(exc)) from None
    st.logins.end_user(info.id)
    return _back("/users")


@router.get("/docs", response_class=HTMLResponse)
def api_docs(request: Request, who: LoginSession = Depends(login), st: Station = Depends(station)):
    """The API's OpenAPI description rendered here (Swagger UI would load from a CDN)."""
    return _page(st, request, "docs.html", who, spec=request.app.openapi(), quote=quote)
