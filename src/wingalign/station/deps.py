"""FastAPI dependencies: the station, the logged-in user, the CSRF check, the role check.

Order on every state change: logged in (else 401, or the log-in page for a page), CSRF
token right (else 403), role allowed (else 403). Reads need a log-in only.
"""
from __future__ import annotations

from dataclasses import dataclass

from fastapi import Depends, HTTPException, Request

from wingalign.station.security import LoginSession, allowed, same_token

__all__ = ["COOKIE", "CSRF_HEADER", "NotLoggedIn", "station", "login", "csrf_ok", "may", "Station"]

COOKIE = "wingalign_session"
CSRF_HEADER = "X-CSRF-Token"


class NotLoggedIn(Exception):
    """No (live) log-in session: 401 from the API, a redirect to /login from a page."""


@dataclass
class Station:
    """What every handler needs: records, settings, log-ins, rate limiter, service, moves, templates."""

    records: object
    settings: object
    logins: object
    limiter: object
    service: object
    moves: object
    templates: object
    stopper: object = None  # the stop worker (wingalign.station.load.StopWorker)


# the dependencies are ``async`` (cheap, in memory): run on the event loop, they never
# wait for a thread of the pool the reads use, so a stop is taken at once whatever the load
async def station(request: Request) -> Station:
    return request.app.state.station


async def login(request: Request, st: Station = Depends(station)) -> LoginSession:
    """The request's log-in session; NotLoggedIn without one."""
    s = st.logins.get(request.cookies.get(COOKIE))
    if s is None:
        raise NotLoggedIn()
    request.state.login = s
    return s


async def csrf_ok(request: Request, who: LoginSession = Depends(login)) -> LoginSession:
    """403 unless the request carries the session's CSRF token (header or form field ``csrf``)."""
    token = request.headers.get(CSRF_HEADER)
    if token is None and request.headers.get("content-type", "").split(";")[0].strip() in (
            "application/x-www-form-urlencoded", "multipart/form-data"):
        token = (await request.form()).get("csrf")
    if not same_token(token, who.csrf):
        raise HTTPException(403, "missing or wrong CSRF token (reload the page)")
    return who


def may(action: str, *, change: bool = True):
    """Dependency: logged in, (CSRF right if ``change``), and the role allows ``action``."""

    async def check(who: LoginSession = Depends(csrf_ok if change else login)) -> LoginSession:
        if not allowed(who.role, action):
            raise HTTPException(403, f"a {who.role} may not {action}")
        return who

    return check
