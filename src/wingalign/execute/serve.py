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


def check_endpoint(endpoint: str, *, listen: bool = False, option: str = "--endpoint") -> tuple[str, int]:
    """(host, port) of an opc.tcp:// endpoint; InputError naming it otherwise (a malformed
    IPv6 address, an empty or out-of-range port). listen: port 0 (a free port) is allowed,
    as where a controller listens; a client's endpoint needs a real port. option: the
    option named in the message."""
    try:
        u = urlparse(endpoint)
        host = u.hostname
    except ValueError as exc:  # "opc.tcp://[::1:4840": an unclosed IPv6 bracket
        raise InputError(f"{option} {endpoint!r}: not a valid address ({exc}); expected opc.tcp://HOST:PORT, IPv6 as [::1]:PORT") from None
    if u.scheme != "opc.tcp" or not host:
        raise InputError(f"{option} {endpoint!r}: expected opc.tcp://HOST:PORT")
    if u.netloc.endswith(":"):
        raise InputError(f"{option} {endpoint!r}: the port is empty; expected opc.tcp://HOST:PORT")
    try:
        port = u.port if u.port is not None else 4840
    except ValueError:
        raise InputError(f"{option} {endpoint!r}: the port is not a number in 0..65535") from None
    if port == 0 and not listen:
        raise InputError(f"{option} {endpoint!r}: port 0 names no controller; give its port")
    return host, port


def serve(controller, endpoint: str, *, security=None, on_ready=None, stop_event: asyncio.Event | None = None) -> dict:
    """Serve ``controller`` at ``endpoint`` until a signal; returns the loop statistics.

    on_ready(server): called once listening (server.port is the bound port).
    """
    from wingalign.execute.opcua_server import ControllerServer

    async def main():
        srv = ControllerServer(controller, endpoint, security=security)
        try:
            await srv.start()
        except OSError as exc:  # the port in use, an address not of this machine: bad input, not a lost link
            raise InputError(f"--endpoint {endpoint}: cannot listen there ({exc.strerror or exc}); "
                             "choose another port (0: a free one)") from None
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
