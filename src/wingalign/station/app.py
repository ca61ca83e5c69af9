"""The station's ASGI app: :func:`create_app` (records, settings) -> FastAPI.

Everything the browser loads comes from this app (plotly.js from the installed plotly
package, the station's own script and style): nothing from the internet. Every response
carries a Content-Security-Policy that allows this origin only.
"""
from __future__ import annotations

import contextlib
from pathlib import Path

import jinja2
from fastapi import Depends, FastAPI, HTTPException, Request
from fastapi.exceptions import RequestValidationError
from fastapi.responses import FileResponse, HTMLResponse, JSONResponse, RedirectResponse
from fastapi.staticfiles import StaticFiles
from fastapi.templating import Jinja2Templates
from urllib.parse import quote

from wingalign.station.deps import COOKIE, NotLoggedIn, Station, login
from wingalign.station.load import LoadLimit, StopWorker
from wingalign.station.limits import BodyLimit, SecurityHeaders
from wingalign.station.moves import Moves
from wingalign.station.security import LoginSessions, RateLimiter, allowed
from wingalign.station.settings import StationSettings

__all__ = ["create_app", "plotly_js_path"]

HERE = Path(__file__).parent


def plotly_js_path() -> Path:
    """The minified plotly.js bundled with the installed plotly package."""
    import plotly

    return Path(plotly.__file__).parent / "package_data" / "plotly.min.js"


def _templates() -> Jinja2Templates:
    env = jinja2.Environment(loader=jinja2.FileSystemLoader(HERE / "templates"), autoescape=True)
    env.globals["allowed"] = allowed
    from wingalign.station import answer, views

    env.globals["words"] = answer  # the one mapping of states to words (station.answer)

    env.filters.update(views.FILTERS)
    return Jinja2Templates(env=env)


def _is_api(request: Request) -> bool:
    return request.url.path.startswith("/api/")


_TITLES = {401: "Please log in", 403: "Not allowed", 404: "Not found", 409: "Not possible now", 413: "The file is too large",
           422: "Please check the input", 429: "Too many attempts"}


def _error_page(request: Request, status: int, message):
    """An error for a person: a title in words, the message without server paths or
    command-line advice (station.forms.web_message), a field list said as "field: message"."""
    from wingalign.station.forms import errors_of

    st: Station = request.app.state.station
    who = getattr(request.state, "login", None)
    text = "; ".join(f"{k}: {v}" if k != "input" else v for k, v in errors_of(message).items())
    return st.templates.TemplateResponse(request, "error.html", {"who": who, "status": status, "message": text,
                                                                 "title": _TITLES.get(status)}, status_code=status)


def _install_handlers(app: FastAPI) -> None:
    @app.exception_handler(NotLoggedIn)
    async def not_logged_in(request: Request, exc: NotLoggedIn):
        if _is_api(request):
            return JSONResponse({"detail": "not logged in"}, status_code=401)
        if request.method == "GET":
            return RedirectResponse("/login?next=" + quote(request.url.path), status_code=303)
        return _error_page(request, 401, "not logged in (your session may have expired): log in again")

    @app.exception_handler(HTTPException)
    async def http_error(request: Request, exc: HTTPException):
        if _is_api(request):
            return JSONResponse({"detail": exc.detail}, status_code=exc.status_code, headers=exc.headers)
        return _error_page(request, exc.status_code, exc.detail)

    @app.exception_handler(RequestValidationError)
    async def invalid(request: Request, exc: RequestValidationError):
        errors = [{"loc": list(e.get("loc", ())), "msg": e.get("msg", ""), "type": e.get("type", "")} for e in exc.errors()]
        if _is_api(request):
            return JSONResponse({"detail": errors}, status_code=422)
        return _error_page(request, 422, errors)


def create_app(records, settings: StationSettings | None = None, *, service=None) -> FastAPI:
    """The station over an open :class:`wingalign.session.records.Records`.

    service: the alignment steps (default :class:`wingalign.station.service.Service` over
    the records and settings).
    """
    settings = settings or StationSettings()
    if service is None:
        from wingalign.station.service import Service

        service = Service(records, settings)
    moves = Moves(deadman=settings.deadman, start_grace=settings.start_grace)
    service.moves = moves

    stopper = StopWorker()

    @contextlib.asynccontextmanager
    async def lifespan(_app):
        import anyio.to_thread

        anyio.to_thread.current_default_thread_limiter().total_tokens = max(1, int(settings.read_threads))
        yield
        moves.shutdown()  # a server that stops leaves no move running
        stopper.close()

    app = FastAPI(title="wingalign station", version=_version(), lifespan=lifespan, docs_url=None, redoc_url=None,
                  openapi_url=None,
                  description="The operator station's JSON API. Log in with POST /api/login; send the returned "
                              "csrf token in the X-CSRF-Token header of every POST.")
    app.state.station = Station(records=records, settings=settings,
                                logins=LoginSessions(lifetime=settings.session_lifetime, idle=settings.session_idle),
                                limiter=RateLimiter(settings.login_attempts, settings.login_window),
                                service=service, moves=moves, templates=_templates(), stopper=stopper)
    app.add_middleware(LoadLimit, cookie=COOKIE, rate=settings.load_rate, burst=settings.load_burst,
                       inflight=settings.load_inflight, streams=settings.load_streams)
    app.add_middleware(SecurityHeaders)
    app.add_middleware(BodyLimit, limit=2 * settings.max_upload + 64 * 1024)
    _install_handlers(app)

    from wingalign.station import api, pages

    app.include_router(api.router)
    app.include_router(pages.router)
    app.mount("/static", StaticFiles(directory=HERE / "static"), name="static")

    @app.get("/api/openapi.json", include_in_schema=False)
    def openapi_json(who=Depends(login)):
        return app.openapi()

    @app.get("/vendor/plotly.min.js", include_in_schema=False)
    def plotly_js():
        return FileResponse(plotly_js_path(), media_type="text/javascript", headers={"Cache-Control": "max-age=86400"})

    return app


def _version() -> str:
    from wingalign._version import __version__

    return __version__
