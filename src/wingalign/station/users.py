"""Station users and the audit trail, in the session records (``users``, ``events``).

Used by the web station and by ``wingalign users``. A user name is 1-64 printable
characters (letters, digits, ``._-@``), unique ignoring case. Every user change is an
event (``user_added``, ``user_removed``) with who did it and when; the station adds
``login``, ``login_failed``, ``logout``, ``approve``, ``execute``, ``stop``...
"""
from __future__ import annotations

import re
from dataclasses import dataclass

from sqlalchemy import func, select

from wingalign.model.errors import InputError
from wingalign.session.records import Event, User, utcnow
from wingalign.station.security import ROLES, hash_password, verify_password

__all__ = ["UserError", "UserInfo", "check_name", "check_role", "check_password", "add_user", "remove_user", "list_users",
           "find_user", "authenticate", "record_event", "list_events", "MIN_PASSWORD"]

from wingalign.model.passwords import MIN_LENGTH as MIN_PASSWORD  # noqa: E402  (one home: model.passwords)
_NAME = re.compile(r"[A-Za-z0-9._@-]{1,64}")


class UserError(InputError):
    """A user name, role or password that cannot be used (the command line exits 2)."""


@dataclass(frozen=True)
class UserInfo:
    """A user without the hash: id, name, role, created_at (UTC)."""

    id: int
    name: str
    role: str
    created_at: object

    def to_dict(self) -> dict:
        """{"id", "name", "role", "created_at" (ISO 8601 UTC)}: what ``wingalign users --json`` prints (never the hash)."""
        return {"id": self.id, "name": self.name, "role": self.role,
                "created_at": None if self.created_at is None else self.created_at.isoformat()}


def _info(u: User) -> UserInfo:
    return UserInfo(u.id, u.name, u.role, u.created_at)


def check_name(name: str) -> str:
    if not isinstance(name, str) or not _NAME.fullmatch(name):
        raise UserError(f"user name {name!r}: use 1 to 64 letters, digits or . _ - @")
    return name


def check_role(role: str) -> str:
    if role not in ROLES:
        raise UserError(f"role {role!r}: must be one of {', '.join(ROLES)}")
    return role


def check_password(password: str, name: str | None = None) -> str:
    """NIST SP 800-63B (:func:`wingalign.model.passwords.check_password`, shared with the
    OPC UA controller's users): UserError saying which rule it breaks."""
    from wingalign.model.passwords import PasswordError, check_password as nist

    try:
        return nist(password, user=name)
    except PasswordError as exc:
        raise UserError(str(exc)) from None


def _by_name(s, name: str) -> User | None:
    return s.scalars(select(User).where(func.lower(User.name) == name.lower())).first()


def record_event(s, actor: str, kind: str, session_id: int | None = None, **detail) -> Event:
    """Add an audit event to ORM session ``s`` (committed with the caller's transaction)."""
    ev = Event(at=utcnow(), actor=actor, kind=kind, session_id=session_id, detail=detail)
    s.add(ev)
    return ev


def add_user(records, name: str, role: str, password: str, *, actor: str) -> UserInfo:
    """Add a user (argon2 hash of ``password``); UserError if the name is taken or bad."""
    check_name(name), check_role(role), check_password(password, name)
    with records.session() as s, s.begin():
        if _by_name(s, name) is not None:
            raise UserError(f"user {name!r} exists already (names are unique ignoring case)")
        u = User(name=name, role=role, password_hash=hash_password(password), created_at=utcnow())
        s.add(u)
        s.flush()
        record_event(s, actor, "user_added", user=name, role=role)
        return _info(u)


def remove_user(records, name: str, *, actor: str) -> UserInfo:
    """Remove a user; UserError if there is none of that name."""
    with records.session() as s, s.begin():
        u = _by_name(s, name)
        if u is None:
            raise UserError(f"no user {name!r}")
        info = _info(u)
        s.delete(u)
        record_event(s, actor, "user_removed", user=info.name, role=info.role)
        return info


def list_users(records) -> list[UserInfo]:
    with records.session() as s:
        return [_info(u) for u in s.scalars(select(User).order_by(func.lower(User.name)))]


def find_user(records, user_id: int) -> UserInfo | None:
    with records.session() as s:
        u = s.get(User, user_id)
        return None if u is None else _info(u)


def authenticate(records, name: str, password: str) -> UserInfo | None:
    """The user if ``password`` is theirs, else None (same cost for an unknown name)."""
    with records.session() as s:
        u = _by_name(s, name) if isinstance(name, str) and _NAME.fullmatch(name) else None
        ok = verify_password(u.password_hash if u is not None else None, password)
        return _info(u) if ok and u is not None else None


def list_events(records, *, session_id: int | None = None, limit: int = 500) -> list[dict]:
    """The newest audit events (of one session, or all), newest first."""
    with records.session() as s:
        q = select(Event).order_by(Event.id.desc()).limit(limit)
        if session_id is not None:
            q = q.where(Event.session_id == session_id)
        return [{"id": e.id, "at": e.at, "actor": e.actor, "kind": e.kind, "session_id": e.session_id, "detail": e.detail}
                for e in s.scalars(q)]
