"""A throwaway PostgreSQL cluster for the tests (Debian's server, /usr/lib/postgresql/*/bin).

:func:`start` runs ``initdb`` in a fresh folder of /tmp owned by the ``postgres`` system
user (the server refuses to run as root; when the tests run as another user, as that
user), starts the server on a free loopback port with its socket in that folder, and
returns a :class:`Cluster`; :meth:`Cluster.stop` stops it (immediate mode) and removes the
folder. :meth:`Cluster.new_database` makes an empty database and returns its URL. The
fixture ``pg`` in conftest.py is one cluster for the whole test session; a machine without
the server skips its tests, and under CI fails them (:mod:`needs`).
"""
from __future__ import annotations

import glob
import itertools
import os
import pwd
import shutil
import socket
import subprocess
import tempfile
import time
from dataclasses import dataclass
from pathlib import Path

__all__ = ["find_bin", "start", "Cluster"]


def find_bin() -> Path | None:
    """The newest Debian PostgreSQL bin folder holding initdb and pg_ctl (None if none)."""
    found = sorted(glob.glob("/usr/lib/postgresql/*/bin/initdb"), key=lambda p: int(Path(p).parent.parent.name)
                   if Path(p).parent.parent.name.isdigit() else 0)
    return Path(found[-1]).parent if found else None


def _free_port() -> int:
    with socket.socket() as s:
        s.bind(("127.0.0.1", 0))
        return s.getsockname()[1]


def _as_server_user(cmd: list[str]) -> list[str]:
    """Run as ``postgres`` when we are root (the server refuses root), else as ourselves."""
    if os.geteuid() != 0:
        return cmd
    runuser = shutil.which("runuser")
    return [runuser, "-u", "postgres", "--", *cmd] if runuser else ["su", "postgres", "-s", "/bin/sh", "-c", " ".join(cmd)]


@dataclass
class Cluster:
    bin: Path
    folder: Path
    port: int
    _names = itertools.count()

    def url(self, database: str = "postgres") -> str:
        return f"postgresql://postgres@127.0.0.1:{self.port}/{database}"

    def new_database(self, prefix: str = "records") -> str:
        """A new empty database; its URL."""
        import psycopg

        name = f"{prefix}_{os.getpid()}_{next(self._names)}"
        with psycopg.connect(f"host=127.0.0.1 port={self.port} user=postgres dbname=postgres", autocommit=True) as c:
            c.execute(f'CREATE DATABASE "{name}"')
        return self.url(name)

    def restart(self, down: float) -> None:
        """Stop the server (fast: every connection cut), wait ``down`` s, start it again."""
        subprocess.run(_as_server_user([str(self.bin / "pg_ctl"), "-D", str(self.folder / "data"), "-m", "fast", "-w", "stop"]),
                       capture_output=True, timeout=60, check=True)
        time.sleep(down)
        subprocess.run(_as_server_user([str(self.bin / "pg_ctl"), "-D", str(self.folder / "data"), "-l", str(self.folder / "server.log"),
                                        "-o", _options(self.port, self.folder), "-w", "-t", "60", "start"]),
                       capture_output=True, timeout=70, check=True)

    def stop(self) -> None:
        subprocess.run(_as_server_user([str(self.bin / "pg_ctl"), "-D", str(self.folder / "data"), "-m", "immediate", "-w", "stop"]),
                       capture_output=True, timeout=60)
        shutil.rmtree(self.folder, ignore_errors=True)


def _options(port: int, folder: Path) -> str:
    return f"-p {port} -k {folder} -c listen_addresses=127.0.0.1 -c fsync=off -c max_connections=60"


def start(timeout: float = 60.0) -> Cluster:
    """A running throwaway cluster (RuntimeError with the server's log when it does not start)."""
    bin_ = find_bin()
    if bin_ is None:
        raise FileNotFoundError("PostgreSQL's initdb (/usr/lib/postgresql/*/bin)")
    folder = Path(tempfile.mkdtemp(prefix="wingalign-pg-"))
    if os.geteuid() == 0:
        pw = pwd.getpwnam("postgres")
        os.chown(folder, pw.pw_uid, pw.pw_gid)
    data, log = folder / "data", folder / "server.log"
    try:
        out = subprocess.run(_as_server_user([str(bin_ / "initdb"), "-D", str(data), "-U", "postgres", "-A", "trust",
                                              "-E", "UTF8", "--no-sync"]), capture_output=True, text=True, timeout=timeout)
        if out.returncode:
            raise RuntimeError(f"initdb failed: {out.stderr.strip() or out.stdout.strip()}")
        for _ in range(3):  # a free port can be taken between the probe and the bind: try again
            port = _free_port()
            opts = _options(port, folder)
            out = subprocess.run(_as_server_user([str(bin_ / "pg_ctl"), "-D", str(data), "-l", str(log), "-o", opts, "-w",
                                                  "-t", str(int(timeout)), "start"]), capture_output=True, text=True,
                                 timeout=timeout + 10)
            if out.returncode == 0:
                break
            time.sleep(0.5)
        else:
            raise RuntimeError(f"pg_ctl start failed: {out.stderr.strip()}\n{log.read_text() if log.exists() else ''}")
    except BaseException:
        shutil.rmtree(folder, ignore_errors=True)
        raise
    return Cluster(bin=bin_, folder=folder, port=port)
