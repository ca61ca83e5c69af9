"""The JSON API (``/api/...``): log in, list and read sessions, create, approve, execute, stop.

401 when not logged in, 403 when the CSRF token is missing or the role may not, 404 for
an unknown session, 409 when the session is not in the state the action needs, 413 for
a body too large, 422 with the field named (``detail[].loc``) for bad input, 429 when
log-ins are rate-limited. The live stream of a move is ``GET /api/sessions/{id}/live``
(server-sent events).
"""
from __future__ import annotations

import datetime as dt
from typing import Any, Optional

from fastapi import APIRouter, Depends, File, Form, HTTPException, Request, Response, UploadFile
from starlette.concurrency import run_in_threadpool
from pydantic import BaseModel, Field

from wingalign.station import actions
from wingalign.station.deps import COOKIE, Station, login, may, station
from wingalign.station.live import live_stream
from wingalign.station.security import LoginSession

__all__ = ["router"]

router = APIRouter(prefix="/api", tags=["api"])


class LoginIn(BaseModel):
    user: str = Field(min_length=1, max_length=64)
    password: str = Field(min_length=1, max_length=1024)


class LoginOut(BaseModel):
    user: str
    role: str
    csrf: str = Field(description="send it in the X-CSRF-Token header of every POST")


class SessionRow(BaseModel):
    id: int
    cell: str
    started_at: dt.datetime
    operator: str
    outcome: str
    step: Optional[str] = None
    deviation_max: Optional[float] = Field(None, description="m, the last measurement's largest target-point deviation")
    in_tolerance: Optional[bool] = None
    virtual: bool = Field(False, description="run on the virtual tracker or controller")


class ActionOut(BaseModel):
    id: int
    action: str
    state: str
    files: Optional[list[dict]] = Field(None, description="create, measure: how each point file was read "
                                                          "([{what, file, read}], e.g. 'SA ASCII export, mm, 8 points')")


@router.post("/login", response_model=LoginOut)
def api_login(body: LoginIn, request: Request, response: Response, st: Station = Depends(station)):
    s = actions.log_in(st, request, body.user, body.password)
    actions.set_cookie(st, response, s)
    return LoginOut(user=s.user, role=s.role, csrf=s.csrf)


@router.post("/logout", status_code=204)
def api_logout(request: Request, response: Response, who: LoginSession = Depends(may("read")),
               st: Station = Depends(station)):
    actions.log_out(st, who)
    response.delete_cookie(COOKIE, path="/")


@router.get("/sessions", response_model=list[SessionRow])
def api_sessions(cell: Optional[str] = None, since: Optional[dt.date] = None, until: Optional[dt.date] = None,
                 who: LoginSession = Depends(login), st: Station = Depends(station)):
    return st.service.list_sessions(cell=cell, since=since, until=until)


@router.get("/sessions/{session_id}", response_model=dict[str, Any])
def api_session(session_id: int, who: LoginSession = Depends(login), st: Station = Depends(station)):
    body = st.service.detail_json(session_id)  # encoded once per change (many viewers read it)
    if body is None:
        raise HTTPException(404, f"no session {session_id}")
    return Response(body, media_type="application/json")


@router.post("/sessions", response_model=ActionOut, status_code=201)
async def api_create(cell: str = Form(...), nominal: UploadFile = File(...), measured: UploadFile = File(...),
                     x: float = Form(0.0), y: float = Form(0.0), z: float = Form(0.0), phi: str = Form("0"),
                     theta: str = Form("0"), psi: str = Form("0"), tolerance: float = Form(...),
                     angle_tolerance: Optional[str] = Form(None), unit: str = Form("mm"),
                     who: LoginSession = Depends(may("create")), st: Station = Depends(station)):
    """Create a session from point files (nominal in {M}, measured in {F}; ``unit`` their
    length unit), the target posture (x, y, z mm; phi, theta, psi Euler 313, each angle with
    its unit, "0.02 deg") and the tolerance (mm on every point; angle_tolerance an angle
    with its unit): fits, plans, checks; then the
    plan waits for an engineer's approval. Every value is bounded by the command line's
    rules (:mod:`wingalign.model.bounds`): 422 naming the field otherwise."""
    angles = tuple(actions.angle_field(k, v) or 0.0 for k, v in (("phi", phi), ("theta", theta), ("psi", psi)))
    form = actions.NewSession(cell=cell, target_mm_deg=(x, y, z, *angles), tolerance_mm=tolerance,
                              angle_tolerance_deg=actions.angle_field("angle_tolerance", angle_tolerance, positive=True), unit=unit)
    sid = await actions.create(st, who, form, nominal, measured, api=True)
    return ActionOut(id=sid, action="create", state=st.service.state(sid), files=st.service.files_read(sid))


@router.post("/sessions/{session_id}/approve", response_model=ActionOut)
def api_approve(session_id: int, who: LoginSession = Depends(may("approve")), st: Station = Depends(station)):
    actions.approve(st, who, session_id)
    return ActionOut(id=session_id, action="approve", state=st.service.state(session_id))


@router.post("/sessions/{session_id}/end", response_model=ActionOut)
def api_end(session_id: int, who: LoginSession = Depends(may("end")), st: Station = Depends(station)):
    """End a session that waits (for approval, the move's start or a measurement) without
    going on: recorded as stopped by this engineer, the cell released for the next
    session. 409 when it is not waiting at this station or its move runs (STOP stops a move)."""
    actions.end(st, who, session_id)
    return ActionOut(id=session_id, action="end", state=st.service.state(session_id))


@router.post("/sessions/{session_id}/execute", response_model=ActionOut, status_code=202)
def api_execute(session_id: int, who: LoginSession = Depends(may("execute")), st: Station = Depends(station)):
    """Start the approved move in the background. Watch it on ``/api/sessions/{id}/live``:
    a move nobody watches for the station's dead-man time is stopped."""
    actions.execute(st, who, session_id)
    return ActionOut(id=session_id, action="execute", state="moving")


@router.post("/sessions/{session_id}/measure", response_model=ActionOut)
async def api_measure(session_id: int, measured: UploadFile = File(...), unit: str = Form("mm"),
                      who: LoginSession = Depends(may("measure")), st: Station = Depends(station)):
    """After a move on a real cell: the tracker's new point file of the wing (in {F};
    ``unit`` its length unit). It is fitted and judged; then the session ends in tolerance
    or the next correction is planned and waits for approval. 409 unless the session is
    ``awaiting_measurement``."""
    await actions.measure(st, who, session_id, measured, unit)
    return ActionOut(id=session_id, action="measure", state=st.service.state(session_id), files=st.service.files_read(session_id))


@router.post("/sessions/{session_id}/stop", response_model=ActionOut)
async def api_stop(session_id: int, who: LoginSession = Depends(may("stop")), st: Station = Depends(station)):
    state = actions.stop(st, who, session_id)
    return ActionOut(id=session_id, action="stop", state=state)


@router.get("/sessions/{session_id}/live", response_class=Response,
            responses={200: {"content": {"text/event-stream": {}}, "description": "server-sent events"}})
async def api_live(session_id: int, request: Request, who: LoginSession = Depends(login), st: Station = Depends(station)):
    """Server-sent events of the running move: ``sample`` (t s, joint positions m,
    following errors m, internal force N, least cup margin N, state), then ``done`` with the verdict."""
    if await run_in_threadpool(st.service.detail_json, session_id) is None:  # the kept copy, off the event loop
        raise HTTPException(404, f"no session {session_id}")
    return live_stream(st, session_id, request)


@router.post("/stop", response_model=ActionOut)
async def api_stop_all(who: LoginSession = Depends(may("stop")), st: Station = Depends(station)):
    """Stop whatever moves (the always-visible stop button); every logged-in role may."""
    job = st.moves.running()
    state = actions.stop(st, who, None)
    return ActionOut(id=job.session_id if job else 0, action="stop", state=state)
