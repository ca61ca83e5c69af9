"""``wingalign controller`` without the terminal: serve a controller until a signal.

:func:`serve` runs a :class:`~wingalign.execute.opcua_server.ControllerServer` (over a
controller whose cell is a :class:`~wingalign.virtual.cell.VirtualCell`) until
SIGTERM/SIGINT (or ``stop_event``), then stops the axes and the server.
:func:`check_endpoint` reads ``--endpoint``.
"""
from __future__ import annotations

import asyncio
import ipaddress
import signal
from urllib.parse import urlparse

from wingalign.model.errors import InputError

__all__ = ["serve", "check_endpoint", "is_loopback"]


def is_loopback(host: str) -> bool:
    if host in ("localhost",):
        return True
    try:
        return ipaddress.ip_address(host).is_loopback
    except ValueError:
        return False


def check_endpoint(endpoint: str) -> tuple[str, int]:
    """(host, port) of an opc.tcp:// endpoint; InputError naming it otherwise."""
    u = urlparse(endpoint)
    if u.scheme != "opc.tcp" or not u.hostname:
        raise InputError(f"--endpoint {endpoint!r}: expected opc.tcp://HOST:PORT")
    try:
        port = u.port if u.port is not None else 4840
    except ValueError:
        raise InputError(f"--endpoint {endpoint!r}: the port is not a number in 0..65535") from None
    return u.hostname, port


def serve(controller, endpoint: str, *, security=None, on_ready=None, stop_event: asyncio.Event | None = None) -> dict:
    """Serve ``controller`` at ``endpoint`` until a signal; returns the loop statistics.

    on_ready(server): called once listening (server.port is the bound port).
    """
    from wingalign.execute.opcua_server import ControllerServer

    async def main():
        srv = ControllerServer(controller, endpoint, security=security)
        await srv.start()
        done = stop_event or asyncio.Event()
        loop = asyncio.get_running_loop()
        for sig in (signal.SIGTERM, signal.SIGINT):
            try:
                loop.add_signal_handler(sig, done.set)
            except (NotImplementedError, RuntimeError):  # pragma: no cover - not the main thread
                pass
        if on_ready is not None:
            on_ready(srv)
        await done.wait()
        await srv.stop()
        return {**srv.loop_stats, "overruns": srv.overruns}

    return asyncio.run(main())
