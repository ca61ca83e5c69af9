"""Serving the station's ASGI app with uvicorn: a hook once the socket listens (the bound
port, also for port 0), uvicorn's logs (access log included) on stderr."""
from __future__ import annotations

import copy

__all__ = ["run_server"]


def run_server(app, *, host: str, port: int, ssl_certfile=None, ssl_keyfile=None, on_ready=None) -> dict:
    """Serve ``app`` on ``host``:``port`` (0: a free port) until SIGINT / SIGTERM.

    on_ready(port): called once listening, with the bound port. Returns {"port": the bound
    port or None if it never listened}."""
    import uvicorn
    from uvicorn.config import LOGGING_CONFIG

    log_config = copy.deepcopy(LOGGING_CONFIG)
    for h in log_config.get("handlers", {}).values():
        if h.get("stream") == "ext://sys.stdout":
            h["stream"] = "ext://sys.stderr"  # stdout keeps what the command prints (its --json lines)
    config = uvicorn.Config(app, host=host, port=port, ssl_certfile=ssl_certfile and str(ssl_certfile),
                            ssl_keyfile=ssl_keyfile and str(ssl_keyfile), log_level="info", log_config=log_config,
                            timeout_graceful_shutdown=5)
    bound = {"port": None}

    class _Server(uvicorn.Server):
        async def startup(self, sockets=None):
            await super().startup(sockets=sockets)
            if self.started and self.servers:
                bound["port"] = int(self.servers[0].sockets[0].getsockname()[1])
                if on_ready is not None:
                    on_ready(bound["port"])

    try:
        _Server(config).run()
    except KeyboardInterrupt:  # uvicorn re-raises the SIGINT it captured once it has shut down (as uvicorn.run does: a clean stop)
        pass
    return bound
