"""The virtual controller as an OPC UA server (asyncua): ``wingalign controller``.

:class:`ControllerServer` serves a :class:`~wingalign.execute.controller.Controller`
under the address space of :mod:`wingalign.execute.opcua_names`. One asyncio task runs
the controller: every ``tick`` seconds of wall time it steps the servo up to the
present, and every ``publish`` seconds (and on every state change) writes the
variables. The watchdog is the controller's own: it does not depend on the client
being alive.

Methods (each returns a String, "" when it worked, else the reason it was refused):
``LoadProgram(AxisNames String[], Period Double, Setpoints ByteString, PlanHash String)``
(refused beyond the cell's strokes or speeds: the controller's software limits),
``Start(Token String)``, ``KeepAlive(Token String)`` (the heartbeat), ``Stop()`` (controlled stop along
the path, IEC 60204-1 category 1), ``Reset()``; and ``ReadFeedback(From UInt32) ->
(Next UInt32, Data Double[])``, the feedback samples from index ``From`` (see
:func:`~wingalign.execute.opcua_names.pack_feedback`).

The heartbeat belongs to the session that started the move: ``Start`` takes a token the
client chose (a secret of at least 16 characters, sent only in method arguments, which
no other session can read), and only ``KeepAlive`` calls with that token renew the
watchdog; another client's heartbeats do not keep a move alive after its client died.
The ``Heartbeat`` variable is read-only: the count of heartbeats accepted. ``Stop`` is
never refused, from any session (authenticated, when the server is secured).

Security (:class:`ServerSecurity`): with it, the only endpoint is Basic256Sha256 Sign &
Encrypt (client certificates must be in the trusted folder), and a session needs a user
name and a password checked against argon2 hashes; anonymous and wrong users are refused.
Without it (the default, for the virtual cell on loopback only) the endpoint is
unsecured and anonymous.
"""
from __future__ import annotations

import asyncio
import json
import logging
import math
import time
from dataclasses import dataclass
from pathlib import Path

import numpy as np

from wingalign.execute import opcua_names as names
from wingalign.execute.program import SetpointProgram
from wingalign.model.errors import InputError

__all__ = ["ControllerServer", "ServerSecurity", "make_certificates", "hash_password", "SERVER_URI", "CLIENT_URI"]

SERVER_URI = "urn:wingalign:controller"
#: s of servo computing one loop turn may take at most (the rest of the turn serves requests)
TURN_BUDGET = 0.04
CLIENT_URI = "urn:wingalign:execute"
#: the shortest heartbeat token Start accepts (the client sends 32 hex digits)
MIN_TOKEN = 16
_log = logging.getLogger(__name__)


def hash_password(password: str) -> str:
    """argon2id hash of a password (for the users file)."""
    from argon2 import PasswordHasher

    return PasswordHasher().hash(password)


@dataclass(frozen=True)
class ServerSecurity:
    """folder: made by :func:`make_certificates`: server-cert.der, server-key.pem,
    trusted/ (client certificates accepted) and users.json ({name: argon2 hash})."""

    folder: Path

    def users(self) -> dict:
        p = Path(self.folder) / "users.json"
        try:
            data = json.loads(p.read_text())
        except FileNotFoundError:
            raise InputError(f"{p}: no users file (make one with wingalign controller --make-certificates DIR --user NAME)") from None
        except (OSError, ValueError) as exc:
            raise InputError(f"{p}: not a users file ({exc})") from None
        if not isinstance(data, dict) or not data or not all(isinstance(v, str) for v in data.values()):
            raise InputError(f"{p}: expected an object {{name: argon2 hash}} with at least one user")
        return data


def make_certificates(folder, *, user: str | None = None, password: str | None = None, host: str = "localhost") -> dict:
    """Create the server's and a client's key and self-signed certificate (RSA 2048,
    SHA-256, one year; asyncua's cert_gen), trust the client's, and add ``user`` with
    ``password`` to users.json. Returns {what: path}.

    Every check comes first (the password as NIST SP 800-63B says,
    :func:`wingalign.model.passwords.check_password`; an existing users.json readable):
    nothing is written when one fails."""
    from cryptography.hazmat.primitives.serialization import Encoding
    from cryptography.x509 import DNSName, UniformResourceIdentifier
    from cryptography.x509.oid import ExtendedKeyUsageOID

    from asyncua.crypto import cert_gen

    from wingalign.model.passwords import check_password

    folder = Path(folder)
    if user is not None:
        if not password:
            raise InputError("--user needs a password (the WINGALIGN_PASSWORD environment variable or the prompt)")
        check_password(password, user=user, what=f"the password of OPC UA user {user!r}")
    users_file = folder / "users.json"
    try:
        users = json.loads(users_file.read_text()) if users_file.exists() else {}
    except (OSError, ValueError) as exc:
        raise InputError(f"{users_file}: not a users file ({exc}); nothing was written") from None
    if not isinstance(users, dict):
        raise InputError(f"{users_file}: not a users file (expected an object {{name: argon2 hash}}); nothing was written")
    if user is not None:
        users[user] = hash_password(password)
    (folder / "trusted").mkdir(parents=True, exist_ok=True)
    out = {}
    for who, uri, use in (("server", SERVER_URI, ExtendedKeyUsageOID.SERVER_AUTH), ("client", CLIENT_URI, ExtendedKeyUsageOID.CLIENT_AUTH)):
        key = cert_gen.generate_private_key()
        cert = cert_gen.generate_self_signed_app_certificate(
            key, f"wingalign {who}", {"organizationName": "wingalign"}, [UniformResourceIdentifier(uri), DNSName(host)], extended=[use], days=365)
        (folder / f"{who}-key.pem").write_bytes(cert_gen.dump_private_key_as_pem(key))
        (folder / f"{who}-key.pem").chmod(0o600)
        (folder / f"{who}-cert.der").write_bytes(cert.public_bytes(Encoding.DER))
        out[f"{who}_key"] = folder / f"{who}-key.pem"
        out[f"{who}_cert"] = folder / f"{who}-cert.der"
    (folder / "trusted" / "client-cert.der").write_bytes((folder / "client-cert.der").read_bytes())
    users_file.write_text(json.dumps(users, indent=1) + "\n")
    users_file.chmod(0o600)
    out["users"] = users_file
    return out


class _Users:
    """asyncua user manager: a user name and a password checked against argon2 hashes."""

    def __init__(self, hashes: dict):
        from argon2 import PasswordHasher

        self._hashes = {k.lower(): v for k, v in hashes.items()}
        self._ph = PasswordHasher()

    def get_user(self, iserver, username=None, password=None, certificate=None):
        from argon2.exceptions import VerificationError, InvalidHashError

        try:  # asyncua 1.1.8 and 2.x hold them here, 1.1.6 (the floor) in asyncua.server.users only
            from asyncua.crypto.permission_rules import User, UserRole
        except ImportError:
            from asyncua.server.users import User, UserRole

        h = self._hashes.get((username or "").lower())
        if h is None or password is None:
            return None
        try:
            self._ph.verify(h, password)
        except (VerificationError, InvalidHashError):
            return None
        return User(role=UserRole.User, name=username)


class ControllerServer:
    """An OPC UA server around ``controller`` at ``endpoint`` (opc.tcp://host:port).

    security: :class:`ServerSecurity` or None. tick: s of wall time between controller
    steps. publish: s between variable updates. After :meth:`start`, :attr:`port` is
    the bound port (endpoint port 0: a free one).
    """

    def __init__(self, controller, endpoint: str = "opc.tcp://127.0.0.1:4840", *, security: ServerSecurity | None = None, tick: float = 0.005, publish: float = 0.1):
        self.ctl = controller
        self.endpoint = endpoint
        self.security = security
        self.tick = tick
        self.publish = publish
        self.port: int | None = None
        self.server = None
        self._task = None
        self._stopping = False
        self.last_error = ""
        self.overruns = 0
        self.loop_stats = {"steps": 0, "busy_s": 0.0, "started": None}
        self._tick_cost = 1e-4  # s of computing per servo tick, measured as the loop runs

    # ------------------------------------------------------------------ setup
    async def start(self) -> None:
        from asyncua import Server, ua

        self.warm_up_s = self.ctl.warm_up()
        user_manager = _Users(self.security.users()) if self.security else None
        srv = Server(user_manager=user_manager)
        await srv.init()
        srv.set_server_name("wingalign virtual controller")
        await srv.set_application_uri(SERVER_URI)
        srv.set_endpoint(self.endpoint)
        if self.security:
            await self._secure(srv, ua)
        else:
            srv.set_security_policy([ua.SecurityPolicyType.NoSecurity])
            srv.set_identity_tokens([ua.AnonymousIdentityToken])
        self.ns = await srv.register_namespace(names.NAMESPACE)
        await self._build(srv, ua)
        await srv.start()
        self.server = srv
        self.port = self._bound_port(srv)
        self.loop_stats["started"] = time.monotonic()
        await self._publish(force=True)
        self._task = asyncio.create_task(self._run())

    async def _secure(self, srv, ua) -> None:
        from asyncua.crypto.permission_rules import SimpleRoleRuleset
        from asyncua.crypto.truststore import TrustStore
        from asyncua.crypto.validator import CertificateValidator, CertificateValidatorOptions

        d = Path(self.security.folder)
        for f in ("server-cert.der", "server-key.pem"):
            if not (d / f).is_file():
                raise InputError(f"{d / f}: missing (make the certificates with wingalign controller --make-certificates {d})")
        srv.set_security_policy([ua.SecurityPolicyType.Basic256Sha256_SignAndEncrypt], permission_ruleset=SimpleRoleRuleset())
        srv.set_identity_tokens([ua.UserNameIdentityToken])
        await srv.load_certificate(str(d / "server-cert.der"))
        await srv.load_private_key(str(d / "server-key.pem"))
        store = TrustStore([d / "trusted"], [])
        await store.load()
        opts = CertificateValidatorOptions.EXT_VALIDATION | CertificateValidatorOptions.TRUSTED | CertificateValidatorOptions.PEER_CLIENT
        srv.set_certificate_validator(CertificateValidator(opts, store))

    @staticmethod
    def _bound_port(srv) -> int:
        try:
            return int(srv.bserver._server.sockets[0].getsockname()[1])
        except (AttributeError, IndexError, TypeError):  # pragma: no cover - asyncua internals moved
            return int(srv.endpoint.port)

    async def _build(self, srv, ua) -> None:
        from wingalign.execute import cnc_model

        ns = self.ns
        self.cnc = cnc = await cnc_model.load(srv)
        iface = await srv.nodes.objects.add_object(ns, names.INTERFACE, objecttype=ua.NodeId(cnc_model.TYPES["CncInterfaceType"], cnc))
        self.iface = iface
        self.vars = {}
        c = self.ctl
        await self._cnc_identity(iface, cnc, ua)
        init = {"State": c.state, "StopReason": "", "Heartbeat": 0, "ControllerTime": 0.0, "Completed": False, "StoppedAt": math.nan,
                "MinCupMargin": math.nan, "ProgramHash": "", "ProgramSamples": 0, "MaxSamples": c.max_samples, "WatchdogTime": c.watchdog,
                "Speed": c.speed, "ServoPeriod": c.period, "FeedbackCount": 0, "LastError": ""}
        for nm, typ in names.INTERFACE_VARIABLES.items():
            self.vars[nm] = await iface.add_variable(ns, nm, ua.Variant(init[nm], getattr(ua.VariantType, typ)))
        axl = await iface.get_child([ua.QualifiedName(names.AXIS_LIST, cnc)])
        self.axis_vars = []
        for j, a in enumerate(c.axes):
            obj = await axl.add_object(ns, a, objecttype=ua.NodeId(cnc_model.TYPES["CncAxisType"], cnc))
            self.axis_vars.append(await self._cnc_axis(obj, j, cnc_model, ua))
        S, D, U, B = ua.VariantType.String, ua.VariantType.Double, ua.VariantType.UInt32, ua.VariantType.ByteString
        await iface.add_method(ns, "LoadProgram", self._m_load, [S, D, B, S], [S])
        await iface.add_method(ns, "Start", self._m_start, [S], [S])
        await iface.add_method(ns, "KeepAlive", self._m_heartbeat, [S], [S])
        await iface.add_method(ns, "Stop", self._m_stop, [], [S])
        await iface.add_method(ns, "Reset", self._m_reset, [], [S])
        await iface.add_method(ns, "ReadFeedback", self._m_feedback, [U], [U, D])

    async def _cnc_identity(self, iface, cnc, ua) -> None:
        """The mandatory identity of a CncInterfaceType."""
        from wingalign._version import __version__

        for nm, v in (("VendorName", "wingalign (virtual controller)"), ("VendorRevision", __version__), ("Version", __version__)):
            await (await iface.get_child([ua.QualifiedName(nm, cnc)])).write_value(ua.Variant(v, ua.VariantType.String))

    async def _cnc_axis(self, obj, j: int, cnc_model, ua) -> dict:
        """An axis's value nodes {name: node} (names.AXIS_PATHS), each given its units and
        range; the spec's members we have no value for set to what is known (NaN: unknown)."""
        ns, cnc = self.ns, self.cnc
        lim = self.ctl.vcell.cell.limits
        i, k = divmod(j, 3)
        lo, hi = (float(x) for x in lim.stroke[i, k])
        trq, spd = float(lim.max_torque[i, k]), float(lim.max_speed[i, k])
        ranges = {"ActPos": (lo, hi), "CmdPos": (lo, hi), "RemDist": (lo - hi, hi - lo), "ActTorque": (-trq, trq),
                  "ActStatus": None, "ActSpeed": (-spd, spd), "FollowingError": (math.nan, math.nan)}  # SI
        self.scale = {nm: cnc_model.per_si(u) for nm, u in names.AXIS_UNITS.items()}  # wire units per SI unit
        d = {}
        for nm, (typ, _) in names.AXIS_VARIABLES.items():
            *parents, (where, leaf) = names.AXIS_PATHS[nm]
            node = obj
            for pns, pname in parents:
                node = await node.get_child([ua.QualifiedName(pname, cnc if pns == "cnc" else ns)])
            value = ua.Variant(0 if typ == "Int32" else 0.0, getattr(ua.VariantType, typ))
            if where == "cnc":
                d[nm] = await node.get_child([ua.QualifiedName(leaf, cnc)])
                await d[nm].write_value(value)
            else:
                d[nm] = await node.add_variable(ns, leaf, value)
            if ranges[nm] is not None:
                await cnc_model.describe(d[nm], names.AXIS_UNITS[nm], *(x * self.scale[nm] for x in ranges[nm]))
        for pos in ("PosDirect", "PosIndirect"):  # the position variables' own units and range (the spec's members)
            await cnc_model.describe(await obj.get_child([ua.QualifiedName(pos, cnc)]), names.AXIS_UNITS["ActPos"],
                                     lo * self.scale["ActPos"], hi * self.scale["ActPos"], ns=cnc)
        pind = await obj.get_child([ua.QualifiedName("PosIndirect", cnc)])
        for nm in ("ActPos", "CmdPos", "RemDist"):  # no work offsets here: read PosDirect
            await (await pind.get_child([ua.QualifiedName(nm, cnc)])).write_value(ua.Variant(math.nan, ua.VariantType.Double))
        for nm, v, unit in (("ZeroOffset", 0.0, "mm"), ("ActLoad", math.nan, None), ("ActPower", math.nan, None), ("CmdTorque", math.nan, "N m")):
            node = await obj.get_child([ua.QualifiedName(nm, cnc)])
            await node.write_value(ua.Variant(v, ua.VariantType.Double))
            await cnc_model.describe(node, unit, math.nan, math.nan)
        for nm, v in (("IsReferenced", True), ("IsRotational", False), ("IsInactive", False), ("IsVirtual", True)):
            await (await obj.get_child([ua.QualifiedName(nm, cnc)])).write_value(ua.Variant(v, ua.VariantType.Boolean))
        return d

    # ------------------------------------------------------------------ methods
    def _answer(self, fn):
        from asyncua import ua

        try:
            fn()
            self.last_error = ""
        except (InputError, ValueError) as exc:
            self.last_error = str(exc)
        return [ua.Variant(self.last_error, ua.VariantType.String)]

    async def _m_load(self, parent, axes, period, setpoints, plan_hash):
        def load():
            ax = list(axes.Value or [])
            arr = names.unpack_setpoints(setpoints.Value or b"", len(ax))
            T = next(iter(arr.values())).shape[0]
            if T > self.ctl.max_samples:
                raise ValueError(f"the program has {T} samples per axis; this controller accepts at most {self.ctl.max_samples}")
            prog = SetpointProgram(axes=tuple(ax), period=float(period.Value), t=np.arange(T) * float(period.Value), plan_hash=str(plan_hash.Value or ""), **arr)
            self.ctl.load(prog)

        out = self._answer(load)
        await self._publish(force=True)
        return out

    async def _m_start(self, parent, token):
        def start():
            t = str(token.Value or "")
            if len(t) < MIN_TOKEN:
                raise ValueError(f"Start needs the session's heartbeat token (at least {MIN_TOKEN} characters)")
            self.ctl.start(owner=t)

        out = self._answer(start)
        await self._publish(force=True)
        return out

    async def _m_heartbeat(self, parent, token):
        from asyncua import ua

        ok = self.ctl.state != "running" or self.ctl.heartbeat(owner=str(token.Value or ""))
        return [ua.Variant("" if ok else "not the session that started the move: its heartbeat does not count", ua.VariantType.String)]

    async def _m_stop(self, parent):
        # a safety command: never refused (nothing to do when not running)
        out = self._answer(lambda: self.ctl.stop("stop_command"))
        await self._publish(force=True)
        return out

    async def _m_reset(self, parent):
        out = self._answer(self.ctl.reset)
        await self._publish(force=True)
        return out

    async def _m_feedback(self, parent, start):
        from asyncua import ua

        k = int(start.Value)
        s = self.ctl.samples[k : k + names.MAX_FEEDBACK_PER_READ]
        return [ua.Variant(k + len(s), ua.VariantType.UInt32), ua.Variant(names.pack_feedback(s), ua.VariantType.Double)]

    # ------------------------------------------------------------------ the loop
    async def _run(self) -> None:
        last_pub = 0.0
        state = None
        while not self._stopping:
            t0 = time.monotonic()
            try:
                ts = time.perf_counter()
                ran = self.ctl.step(self._max_ticks())
                if ran > 0:  # the cost of a servo tick here, smoothed (sets the next turn's share)
                    self._tick_cost = 0.8 * self._tick_cost + 0.2 * (time.perf_counter() - ts) / ran
                if self.ctl.state != state or t0 - last_pub >= self.publish:
                    await self._publish()
                    last_pub = t0
                    state = self.ctl.state
            except Exception:  # noqa: BLE001 - the loop must go on (and stop the axes) whatever a step raised
                _log.exception("controller loop")
                self.ctl.stop("controller_error")
            busy = time.monotonic() - t0
            self.loop_stats["steps"] += 1
            self.loop_stats["busy_s"] += busy
            if busy > self.tick:
                self.overruns += 1
            await asyncio.sleep(max(0.0, self.tick - busy))

    def _max_ticks(self) -> int:
        """Servo ticks one loop turn may run: as many as compute in ``TURN_BUDGET`` seconds
        (by the measured cost of a tick), so that a loop behind real time catches up in
        few turns, and a computer too slow for ``speed`` lets the simulation lag instead of
        blocking the server (heartbeats, method calls and the watchdog keep being served)."""
        return max(1, int(TURN_BUDGET / max(self._tick_cost, 1e-7)))

    async def _publish(self, force: bool = False) -> None:
        from asyncua import ua

        c = self.ctl
        st = c.stepper
        row = st.row() if (st is not None and st.tick > 0) else None
        act = c.actual()
        moving = c.state in ("running", "stopping")
        parked = c.state in ("stopped", "fault")
        rem = c.remaining()
        for j, d in enumerate(self.axis_vars):
            i, k = divmod(j, 3)
            vals = {"ActPos": act[j], "CmdPos": (row["cmd_pos"][i, k] if row is not None and moving else act[j]), "RemDist": rem[j],
                    "ActTorque": (row["act_torque"][i, k] if row is not None else 0.0), "ActSpeed": (row["act_speed"][i, k] if row is not None and moving else 0.0),
                    "FollowingError": (row["following_error"][i, k] if row is not None and moving else 0.0)}
            status = names.AXIS_STATUS["Parked" if parked else ("Moving" if moving else "InPosition")]
            for nm, v in vals.items():
                await d[nm].write_value(ua.Variant(float(v) * self.scale[nm], ua.VariantType.Double))  # SI -> the wire's unit
            await d["ActStatus"].write_value(ua.Variant(status, ua.VariantType.Int32))
        V = self.vars
        put = {"State": c.state, "StopReason": c.stop_reason or "", "ControllerTime": c.t, "Completed": c.completed,
               "StoppedAt": (math.nan if c.stopped_at is None else c.stopped_at), "MinCupMargin": (math.nan if c.min_cup_margin() is None else c.min_cup_margin()),
               "ProgramHash": (c.program.plan_hash if c.program is not None else ""), "ProgramSamples": (c.program.n_samples if c.program is not None else 0),
               "FeedbackCount": len(c.samples), "LastError": self.last_error, "Heartbeat": c.heartbeat_count % 2**32}
        for nm, v in put.items():
            await V[nm].write_value(ua.Variant(v, getattr(ua.VariantType, names.INTERFACE_VARIABLES[nm])))

    async def serve_forever(self) -> None:
        while not self._stopping:
            await asyncio.sleep(0.2)

    async def stop(self) -> None:
        """Stop the axes (if moving) and the server."""
        self._stopping = True
        if self.ctl.state in ("running", "stopping"):
            self.ctl.stop("controller_shutdown")
            for _ in range(int(10 / self.tick)):
                self.ctl.step(self._max_ticks())
                if self.ctl.state not in ("running", "stopping"):
                    break
                await asyncio.sleep(self.tick)
        if self._task is not None:
            await asyncio.wait([self._task], timeout=2)
        if self.server is not None:
            await self.server.stop()
