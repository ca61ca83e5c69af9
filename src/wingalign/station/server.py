"""Serving the station's ASGI app with uvicorn: a hook once the socket listens (the bound
port, also for port 0), uvicorn's logs (access log included) on stderr.

Forwarded headers (``X-Forwarded-For``, ``X-Forwarded-Proto``) are trusted only from the
proxies named by ``forwarded_allow_ips`` (``serve --forwarded-allow-ips``); by default
from none, not even loopback (uvicorn's own default trusts 127.0.0.1: a client on the
station's machine could then claim any address and escape the per-address log-in limit)."""
from __future__ import annotations

import copy

__all__ = ["run_server", "server_config", "parse_forwarded_allow_ips", "check_can_listen"]


def check_can_listen(host: str, port: int) -> None:
    """InputError naming ``host``:``port`` if it cannot be bound now (another program holds
    it): said before anything is opened or written. Port 0 always can."""
    import socket

    from wingalign.model.errors import InputError

    if port == 0:
        return
    try:
        infos = socket.getaddrinfo(host, port, type=socket.SOCK_STREAM)
    except socket.gaierror as exc:
        raise InputError(f"--host {host!r}: not an address of this machine ({exc.strerror or exc})") from None
    fam, typ, proto, _, addr = infos[0]
    with socket.socket(fam, typ, proto) as s:
        s.setsockopt(socket.SOL_SOCKET, socket.SO_REUSEADDR, 1)  # as uvicorn binds
        try:
            s.bind(addr)
        except OSError as exc:
            raise InputError(f"--host {host} --port {port}: cannot listen there ({exc.strerror or exc}); "
                             "choose another port (--port 0: a free one)") from None


def parse_forwarded_allow_ips(text: str | None) -> list[str] | None:
    """``--forwarded-allow-ips "10.0.0.5, 10.1.0.0/16"`` -> the addresses and networks
    (None for none); InputError naming a bad one. '*' (every client) is refused."""
    import ipaddress

    from wingalign.model.errors import InputError

    if text is None or not text.strip():
        return None
    out = []
    for item in (x.strip() for x in text.split(",")):
        try:
            out.append(str(ipaddress.ip_network(item, strict=False)) if "/" in item else str(ipaddress.ip_address(item)))
        except ValueError:
            raise InputError(f"--forwarded-allow-ips {text!r}: {item!r} is not an IP address or network (the proxy's)") from None
    return out


def server_config(app, *, host: str, port: int, ssl_certfile=None, ssl_keyfile=None, forwarded_allow_ips=None, log_level="info"):
    """The uvicorn.Config of the station: forwarded headers trusted only from
    ``forwarded_allow_ips`` (a list of addresses/networks; None: from nobody)."""
    import uvicorn
    from uvicorn.config import LOGGING_CONFIG

    log_config = copy.deepcopy(LOGGING_CONFIG)
    for h in log_config.get("handlers", {}).values():
        if h.get("stream") == "ext://sys.stdout":
            h["stream"] = "ext://sys.stderr"  # stdout keeps what the command prints (its --json lines)
    return uvicorn.Config(app, host=host, port=port, ssl_certfile=ssl_certfile and str(ssl_certfile),
                          ssl_keyfile=ssl_keyfile and str(ssl_keyfile), log_level=log_level, log_config=log_config,
                          timeout_graceful_shutdown=5, proxy_headers=bool(forwarded_allow_ips),
                          forwarded_allow_ips=list(forwarded_allow_ips) if forwarded_allow_ips else [])


def run_server(app, *, host: str, port: int, ssl_certfile=None, ssl_keyfile=None, on_ready=None, forwarded_allow_ips=None) -> dict:
    """Serve ``app`` on ``host``:``port`` (0: a free port) until SIGINT / SIGTERM.

    on_ready(port): called once listening, with the bound port. forwarded_allow_ips: see
    :func:`server_config`. Returns {"port": the bound port or None if it never listened}."""
    import uvicorn

    config = server_config(app, host=host, port=port, ssl_certfile=ssl_certfile, ssl_keyfile=ssl_keyfile,
                           forwarded_allow_ips=forwarded_allow_ips)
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
    except SystemExit as exc:  # uvicorn's exit 3 (startup failure): the address taken or not ours
        if bound["port"] is None:
            from wingalign.model.errors import InputError

            raise InputError(f"--host {host} --port {port}: cannot listen there (in use by another program, or not an address "
                             "of this machine); choose another (--port 0: a free one)") from None
        raise exc
    except KeyboardInterrupt:  # uvicorn re-raises the SIGINT it captured once it has shut down (as uvicorn.run does: a clean stop)
        pass
    return bound
