"""The link to a controller over OPC UA (asyncua): :class:`OpcUaLink`.

A synchronous :class:`~wingalign.execute.link.Link` whose I/O runs on an asyncio loop in
a thread of its own. Every request has a timeout (``request_timeout``, 1 s): a
controller that is gone (connection refused or reset) or silent raises
:class:`~wingalign.execute.link.LinkLost`. The heartbeat is written by a task on that
loop every ``heartbeat_period`` (0.1 s) while the caller keeps polling (each poll
renews it for ``liveness`` seconds), so a client that dies or hangs stops its heartbeat
and the controller's watchdog stops the axes.

Security: ``security`` = (client certificate, client private key, server certificate)
paths (as made by ``wingalign controller --make-certificates``) gives Basic256Sha256
Sign & Encrypt; ``user`` / ``password`` the session's identity.
"""
from __future__ import annotations

import asyncio
import math
import threading
import time
from pathlib import Path

import numpy as np

from wingalign.execute import opcua_names as names
from wingalign.execute.link import POLL_PERIOD, LinkLost, LinkStatus, run_program
from wingalign.execute.program import ProgramError, axis_names
from wingalign.model.errors import InputError

__all__ = ["OpcUaLink", "AccessRefused", "client_security_files"]

#: s: a request unanswered this long means the link is lost (polls, heartbeats)
HEALTH_PROBE = 5.0  # s between asyncua's checks that the server lives, and their timeout
REQUEST_TIMEOUT = 1.0
#: s more for the commands (load, start, stop, reset): not periodic, may take a moment
COMMAND_GRACE = 4.0
HEARTBEAT_PERIOD = 0.1


class AccessRefused(InputError):
    """The controller refused the session (credentials or certificates)."""


def client_security_files(folder) -> tuple[Path, Path, Path]:
    """(client-cert.der, client-key.pem, server-cert.der) of a --make-certificates folder."""
    d = Path(folder)
    files = (d / "client-cert.der", d / "client-key.pem", d / "server-cert.der")
    for f in files:
        if not f.is_file():
            raise InputError(f"{f}: missing (make the certificates with wingalign controller --make-certificates {d})")
    return files


class _Loop:
    """An asyncio loop in a daemon thread; :meth:`run` waits for a coroutine with a timeout."""

    def __init__(self):
        self.loop = asyncio.new_event_loop()
        self.thread = threading.Thread(target=self.loop.run_forever, name="opcua-link", daemon=True)
        self.thread.start()

    def run(self, coro, timeout: float):
        fut = asyncio.run_coroutine_threadsafe(coro, self.loop)
        try:
            return fut.result(timeout)
        except TimeoutError:
            fut.cancel()
            raise

    def close(self):
        self.loop.call_soon_threadsafe(self.loop.stop)
        self.thread.join(timeout=2)


class OpcUaLink:
    """A :class:`~wingalign.execute.link.Link` to ``endpoint`` (opc.tcp://host:port).

    user, password: the session's identity (None: anonymous). security: None or a folder
    of ``--make-certificates`` (or a tuple (client cert, client key, server cert)).
    cell: the nominal cell (the supervision's model; its axes must be the controller's).
    Connects on construction (LinkLost if the controller cannot be reached,
    AccessRefused if it refuses the session).
    """

    def __init__(self, endpoint: str, user: str | None = None, password: str | None = None, security=None, *, cell=None,
                 request_timeout: float = REQUEST_TIMEOUT, heartbeat_period: float = HEARTBEAT_PERIOD, connect_timeout: float = 10.0):
        self.endpoint = endpoint
        self.cell = cell
        self.timeout = float(request_timeout)
        self.heartbeat_period = float(heartbeat_period)
        self._alive_until = 0.0
        self._lost = False
        self._hb_count = 0
        self._token = ""  # the heartbeat token of the move this session started (start)
        self._sent = 0
        self._io = _Loop()
        try:
            self._io.run(self._connect(user, password, security), connect_timeout)
        except TimeoutError:
            self._io.close()
            raise LinkLost(f"cannot reach the controller at {endpoint}: no answer within {connect_timeout:g} s") from None
        except BaseException:
            self._io.close()
            raise
        if cell is not None and tuple(axis_names(cell.names)) != self.axes:
            self.close()
            raise ProgramError(f"the controller at {endpoint} has axes {', '.join(self.axes)}; the cell {cell.name!r} has {', '.join(axis_names(cell.names))}")

    # ------------------------------------------------------------------ connection
    async def _connect(self, user, password, security) -> None:
        from asyncua import Client, ua

        from wingalign.execute.opcua_server import CLIENT_URI

        # asyncua's own request timeout is generous (a 7 MB program); each call here waits
        # for its answer with its own timeout (the poll's REQUEST_TIMEOUT, see _call).
        # asyncua's health probe (a read every watchdog_intervall, timed out after as long)
        # dropped the connection of a loaded controller busy for a second after a move; the
        # link's own timeouts and the controller's watchdog are what keep the axes safe
        cl = Client(self.endpoint, timeout=30.0, watchdog_intervall=HEALTH_PROBE)
        cl.application_uri = CLIENT_URI
        if security is not None:
            from asyncua.crypto.security_policies import SecurityPolicyBasic256Sha256

            cert, key, server_cert = client_security_files(security) if not isinstance(security, tuple) else security
            await cl.set_security(SecurityPolicyBasic256Sha256, str(cert), str(key), server_certificate=str(server_cert), mode=ua.MessageSecurityMode.SignAndEncrypt)
        if user is not None:
            cl.set_user(user)
            cl.set_password(password or "")
        try:
            await cl.connect()
        except (OSError, asyncio.TimeoutError, TimeoutError) as exc:
            raise LinkLost(f"cannot reach the controller at {self.endpoint}: {exc.strerror if isinstance(exc, OSError) and exc.strerror else type(exc).__name__}") from None
        except ua.UaStatusCodeError as exc:
            raise AccessRefused(f"the controller at {self.endpoint} refused the session: {type(exc).__name__} ({exc}); check the user, the password and the certificates") from None
        except Exception as exc:  # noqa: BLE001 - asyncua raises many kinds on a refused secure channel
            raise AccessRefused(f"the controller at {self.endpoint} refused the connection: {type(exc).__name__}: {exc}") from None
        self.client = cl
        self.ns = await cl.get_namespace_index(names.NAMESPACE)
        q = lambda *p: [ua.QualifiedName(x, self.ns) for x in p]  # noqa: E731
        root = cl.nodes.objects
        self.iface = await root.get_child(q(names.INTERFACE))
        self.v = {nm: await self.iface.get_child(q(nm)) for nm in names.INTERFACE_VARIABLES}
        self.m = {nm: await self.iface.get_child(q(nm)) for nm in names.METHODS}
        self.cnc = await cl.get_namespace_index(names.CNC_NAMESPACE)
        axl = await self.iface.get_child([ua.QualifiedName(names.AXIS_LIST, self.cnc)])
        self.axes = tuple([bn.Name for c in await axl.get_children(refs=ua.ObjectIds.HasComponent, nodeclassmask=ua.NodeClass.Object)
                           if (bn := await c.read_browse_name()).NamespaceIndex == self.ns])
        path = [ua.QualifiedName(nm, self.cnc if where == "cnc" else self.ns) for where, nm in names.AXIS_PATHS["ActPos"]]
        self.act_pos = [await axl.get_child([ua.QualifiedName(a, self.ns), *path]) for a in self.axes]
        from wingalign.execute.cnc_model import per_si

        self._act_pos_per_si = per_si(names.AXIS_UNITS["ActPos"])  # ActPos is in mm on the wire
        self.watchdog_time = float(await self.v["WatchdogTime"].read_value())
        self._hb_task = asyncio.get_running_loop().create_task(self._heartbeats())

    async def _heartbeats(self) -> None:
        from asyncua import ua

        while True:
            await asyncio.sleep(self.heartbeat_period)
            if time.monotonic() < self._alive_until and self._token:
                self._hb_count = (self._hb_count + 1) % 2**32
                try:  # the token Start was given: only this session's heartbeats keep the move alive
                    await self.iface.call_method(self.m["KeepAlive"], ua.Variant(self._token, ua.VariantType.String))
                except Exception:  # noqa: BLE001 - a lost link shows in the next poll
                    pass

    def _call(self, coro, what: str, timeout: float | None = None):
        try:
            return self._io.run(coro, self.timeout + 0.5 if timeout is None else timeout)
        except (ProgramError, AccessRefused):
            raise
        except Exception as exc:  # noqa: BLE001 - any failure of the transport is a lost link
            self._lost = True
            raise LinkLost(f"{what}: {type(exc).__name__}{': ' + str(exc) if str(exc) else ''}") from None

    async def _method(self, name: str, *args):
        res = await self.iface.call_method(self.m[name], *args)
        msg = res[0] if isinstance(res, list) else res
        if msg:
            raise ProgramError(f"the controller refused {name}: {msg}")

    # ------------------------------------------------------------------ the Port
    def status(self) -> LinkStatus:
        async def read():
            vals = await self.client.read_values([self.v["State"], self.v["StopReason"], *self.act_pos])
            return LinkStatus(vals[0], self.axes, np.array(vals[2:], dtype=float) / self._act_pos_per_si, vals[1] or None)

        return self._call(read(), "reading the status")

    def load(self, program) -> None:
        from asyncua import ua

        data = names.pack_setpoints(program)
        args = (ua.Variant(list(program.axes), ua.VariantType.String), ua.Variant(float(program.period), ua.VariantType.Double),
                ua.Variant(data, ua.VariantType.ByteString), ua.Variant(program.plan_hash, ua.VariantType.String))
        self._call(self._method("LoadProgram", *args), "loading the program", timeout=self.timeout + 25.0 + len(data) / 1e6)

    def start(self) -> None:
        import secrets

        from asyncua import ua

        self._sent = 0
        self._token = secrets.token_hex(16)  # this session's heartbeat token (opcua_server: the heartbeat's owner)
        self._alive_until = time.monotonic() + 5 * self.heartbeat_period + 1.0
        self._call(self._method("Start", ua.Variant(self._token, ua.VariantType.String)), "starting", timeout=self.timeout + COMMAND_GRACE)

    def stop(self) -> None:
        self._call(self._method("Stop"), "stopping", timeout=self.timeout + COMMAND_GRACE)

    def reset(self) -> None:
        self._call(self._method("Reset"), "resetting", timeout=self.timeout + COMMAND_GRACE)

    def heartbeat(self) -> None:
        """Renew the liveness the heartbeat task needs (the task writes Heartbeat)."""
        self._alive_until = time.monotonic() + max(1.0, 10 * self.heartbeat_period)

    def poll(self):
        from asyncua import ua

        async def read():
            nxt, data = await self.iface.call_method(self.m["ReadFeedback"], ua.Variant(self._sent, ua.VariantType.UInt32))
            vals = await self.client.read_values([self.v[k] for k in ("State", "StopReason", "ControllerTime", "StoppedAt", "MinCupMargin", "Completed")])
            return nxt, data, vals

        nxt, data, vals = self._call(read(), "reading the feedback")
        samples = names.unpack_feedback(data or [], len(self.axes))
        self._sent = int(nxt)
        fin = lambda x: None if x is None or not math.isfinite(x) else float(x)  # noqa: E731
        info = {"t": fin(vals[2]), "stopped_at": fin(vals[3]), "min_cup_margin": fin(vals[4]), "completed": bool(vals[5])}
        return vals[0], (vals[1] or None), samples, info

    def wait(self, seconds: float) -> None:
        time.sleep(seconds)

    # ------------------------------------------------------------------ the Link
    def execute(self, program, *, on_feedback=None, should_stop=None, **options):
        """Run ``program`` (see :func:`~wingalign.execute.link.run_program`); a controller
        left stopped or in fault by an earlier move is reset first."""
        if self.cell is None:
            raise ValueError("OpcUaLink.execute needs the cell (OpcUaLink(..., cell=cell))")
        st = self.status()
        if st.state in ("stopped", "fault"):
            self.reset()
        if options.get("link_timeout") is None:
            options["link_timeout"] = self.watchdog_time  # no feedback for longer than the controller's watchdog: lost
        options.setdefault("poll_period", POLL_PERIOD)
        return run_program(self, program, self.cell, on_feedback=on_feedback, should_stop=should_stop, **options)

    def close(self) -> None:
        """Close the session (the controller's watchdog stops a move still running)."""
        if getattr(self, "_io", None) is None:
            return

        async def bye():
            if getattr(self, "_hb_task", None) is not None:
                self._hb_task.cancel()
            if getattr(self, "client", None) is not None:
                await self.client.disconnect()

        try:
            self._io.run(bye(), 0.5 if self._lost else 3.0)
        except Exception:  # noqa: BLE001 - closing a dead link
            pass
        self._io.close()
        self._io = None
