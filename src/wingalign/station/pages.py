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

from wingalign.station import actions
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


@router.get("/sessions/new")
def new_page(request: Request, who: LoginSession = Depends(may("create", change=False)), st: Station = Depends(station)):
    return _page(st, request, "new.html", who, cells=st.service.cell_names(), defaults=st.service.defaults())


@router.post("/sessions/new")
async def new_post(request: Request, cell: str = Form(...), nominal: UploadFile = File(...), measured: UploadFile = File(...),
                   x: float = Form(0.0), y: float = Form(0.0), z: float = Form(0.0), phi: float = Form(0.0),
                   theta: float = Form(0.0), psi: float = Form(0.0), tolerance: float = Form(..., gt=0),
                   angle_tolerance: Optional[str] = Form(None), unit: str = Form("mm"),
                   who: LoginSession = Depends(may("create")), st: Station = Depends(station)):
    angle = _optional_positive("angle_tolerance", angle_tolerance)
    form = actions.NewSession(cell=cell, target_mm_deg=(x, y, z, phi, theta, psi), tolerance_mm=tolerance,
                              angle_tolerance_deg=angle, unit=unit)
    sid = await actions.create(st, who, form, nominal, measured, api=False)
    return _back(f"/sessions/{sid}")


def _optional_positive(field: str, text: str | None) -> float | None:
    if text is None or not text.strip():
        return None
    try:
        v = float(text)
    except ValueError:
        raise actions.field_error(field, f"{text!r} is not a number") from None
    if not v > 0:
        raise actions.field_error(field, f"{text!r} must be positive")
    return v


@router.get("/sessions/{session_id}")
def session_page(session_id: int, request: Request, who: LoginSession = Depends(login), st: Station = Depends(station)):
    d = actions.detail_or_404(st, session_id)
    job = st.moves.get(session_id)
    return _page(st, request, "session.html", who, s=d, job=job, figures=st.service.figures(session_id))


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


@router.post("/sessions/{session_id}/execute")
def execute_post(session_id: int, who: LoginSession = Depends(may("execute")), st: Station = Depends(station)):
    actions.execute(st, who, session_id)
    return _back(f"/sessions/{session_id}#live")


@router.post("/sessions/{session_id}/measure")
async def measure_post(session_id: int, measured: UploadFile = File(...), unit: str = Form("mm"),
                       who: LoginSession = Depends(may("measure")), st: Station = Depends(station)):
    await actions.measure(st, who, session_id, measured, unit)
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
