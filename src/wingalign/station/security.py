"""Who may do what, passwords, log-in sessions, CSRF tokens and the log-in rate limit.

Roles are not a ladder: each role may do exactly what :data:`PERMISSIONS` lists (so the
engineer who approves a plan is not the operator who starts it). Every logged-in role may
read and stop.

Log-in sessions live on the server (:class:`LoginSessions`): the browser holds only a
random token in an HttpOnly, SameSite=Strict cookie; the session carries the user, role,
a CSRF token (sent back in every form and in the ``X-CSRF-Token`` header of every API
state change), an absolute lifetime and an idle timeout. A restart logs everyone out.
"""
from __future__ import annotations

import hmac
import secrets
import threading
import time
from collections import deque
from dataclasses import dataclass, field

from argon2 import PasswordHasher
from argon2.exceptions import InvalidHashError, VerificationError, VerifyMismatchError

__all__ = ["ROLES", "PERMISSIONS", "allowed", "hash_password", "verify_password", "LoginSession", "LoginSessions",
           "RateLimiter", "same_token"]

#: the roles, as the records' ``users.role`` check constraint has them
ROLES = ("viewer", "operator", "engineer", "admin")

#: action -> roles allowed
PERMISSIONS: dict[str, frozenset[str]] = {
    "read": frozenset(ROLES),
    "stop": frozenset(ROLES),
    "execute": frozenset({"operator"}),
    "create": frozenset({"engineer"}),
    "approve": frozenset({"engineer"}),
    "end": frozenset({"engineer"}),  # end a waiting session (nothing moving): its cell released
    "measure": frozenset({"operator", "engineer"}),  # the wing's new file after a move on a real cell
    "users": frozenset({"admin"}),
}

_hasher = PasswordHasher()  # argon2id, the library's (RFC 9106 low-memory) parameters
# a hash of nothing anyone knows: verified against when the user does not exist, so a
# wrong name takes as long as a wrong password
_DUMMY_HASH = _hasher.hash(secrets.token_hex(16))


def allowed(role: str | None, action: str) -> bool:
    """May ``role`` do ``action`` (a key of :data:`PERMISSIONS`)?"""
    return role in PERMISSIONS[action]


def hash_password(password: str) -> str:
    """The argon2id hash (PHC string) of ``password``."""
    return _hasher.hash(password)


def verify_password(password_hash: str | None, password: str) -> bool:
    """Does ``password`` match ``password_hash``? (None: unknown user; still costs one hash.)"""
    try:
        return _hasher.verify(password_hash or _DUMMY_HASH, password) and password_hash is not None
    except (VerifyMismatchError, VerificationError, InvalidHashError):
        return False


def same_token(a: str | None, b: str | None) -> bool:
    """Constant-time comparison of two tokens (False if either is missing)."""
    return bool(a) and bool(b) and hmac.compare_digest(str(a), str(b))


@dataclass
class LoginSession:
    """One logged-in browser: the user, role, CSRF token; times from ``time.monotonic``."""

    token: str
    user_id: int
    user: str
    role: str
    csrf: str
    created: float
    last_seen: float


class LoginSessions:
    """Server-side log-in sessions, thread-safe.

    lifetime: s from log-in after which the session ends whatever happens; idle: s
    without a request after which it ends. ``clock`` is ``time.monotonic`` (tests pass
    their own).
    """

    def __init__(self, *, lifetime: float, idle: float, clock=time.monotonic):
        self.lifetime, self.idle, self._clock = float(lifetime), float(idle), clock
        self._by_token: dict[str, LoginSession] = {}
        self._lock = threading.Lock()

    def create(self, user_id: int, user: str, role: str) -> LoginSession:
        now = self._clock()
        s = LoginSession(secrets.token_urlsafe(32), user_id, user, role, secrets.token_urlsafe(32), now, now)
        with self._lock:
            self._by_token[s.token] = s
        return s

    def get(self, token: str | None) -> LoginSession | None:
        """The live session of ``token`` (touching it), or None (unknown, expired: removed)."""
        if not token:
            return None
        now = self._clock()
        with self._lock:
            s = self._by_token.get(token)
            if s is None:
                return None
            if now - s.created > self.lifetime or now - s.last_seen > self.idle:
                del self._by_token[token]
                return None
            s.last_seen = now
            return s

    def end(self, token: str | None) -> None:
        with self._lock:
            self._by_token.pop(token or "", None)

    def end_user(self, user_id: int) -> int:
        """End every session of a user (removed or role changed); returns how many."""
        with self._lock:
            gone = [t for t, s in self._by_token.items() if s.user_id == user_id]
            for t in gone:
                del self._by_token[t]
        return len(gone)


@dataclass
class RateLimiter:
    """At most ``attempts`` failed log-ins per ``window`` s for one key (user name, client
    address); further attempts are refused until the oldest failure leaves the window."""

    attempts: int
    window: float
    clock: object = time.monotonic
    _fails: dict = field(default_factory=dict)
    _lock: threading.Lock = field(default_factory=threading.Lock)

    def _recent(self, key: str, now: float) -> deque:
        q = self._fails.setdefault(key, deque())
        while q and now - q[0] > self.window:
            q.popleft()
        return q

    def retry_after(self, *keys: str) -> float:
        """0 if every key may try now, else the s until the first may."""
        now = self.clock()
        wait = 0.0
        with self._lock:
            for k in keys:
                q = self._recent(k, now)
                if len(q) >= self.attempts:
                    wait = max(wait, self.window - (now - q[0]))
        return wait

    def failed(self, *keys: str) -> None:
        now = self.clock()
        with self._lock:
            for k in keys:
                self._recent(k, now).append(now)

    def succeeded(self, *keys: str) -> None:
        with self._lock:
            for k in keys:
                self._fails.pop(k, None)
