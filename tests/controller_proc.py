"""A `wingalign controller` in a subprocess, for the OPC UA tests: on a free port (port 0,
read back from --port-file), killed in teardown; every wait bounded."""
from __future__ import annotations

import os
import signal
import subprocess
import sys
import time
from pathlib import Path

from paths import REPO

WINGALIGN = [sys.executable, "-m", "wingalign"]
LIMITS = REPO / "cells" / "paper-2009-limits.toml"
#: seconds a subprocess may take to start listening (imports and numba's cache on a loaded machine)
START_TIMEOUT = 120.0


def connect(endpoint: str, timeout: float = 60.0):
    """An OpcUaLink to the controller at ``endpoint``, retried (bounded by ``timeout`` s): a
    busy controller may accept late."""
    from wingalign.execute.link import LinkLost
    from wingalign.execute.opcua_link import OpcUaLink

    deadline = time.monotonic() + timeout
    while True:
        try:
            return OpcUaLink(endpoint)
        except LinkLost:
            if time.monotonic() > deadline:
                raise


def env() -> dict:
    e = dict(os.environ)
    e.setdefault("PYTHONUNBUFFERED", "1")
    return e


class ControllerProc:
    """``wingalign controller CELL --endpoint opc.tcp://127.0.0.1:0 ARGS`` in a subprocess."""

    def __init__(self, tmp: Path, *args, cell=LIMITS):
        self.port_file = Path(tmp) / f"port-{time.monotonic_ns()}"
        self.log = open(Path(tmp) / f"controller-{time.monotonic_ns()}.log", "w+")
        cmd = [*WINGALIGN, "controller", str(cell), "--endpoint", "opc.tcp://127.0.0.1:0", "--port-file", str(self.port_file), *map(str, args)]
        self.proc = subprocess.Popen(cmd, stdout=self.log, stderr=subprocess.STDOUT, env=env(), start_new_session=True)
        deadline = time.monotonic() + START_TIMEOUT
        while not (self.port_file.exists() and self.port_file.read_text().strip()):
            if self.proc.poll() is not None:
                raise RuntimeError(f"the controller exited with {self.proc.returncode}: {self.output()}")
            if time.monotonic() > deadline:
                self.kill()
                raise TimeoutError(f"the controller did not listen within {START_TIMEOUT} s: {self.output()}")
            time.sleep(0.1)
        self.port = int(self.port_file.read_text())
        self.endpoint = f"opc.tcp://127.0.0.1:{self.port}"

    def output(self) -> str:
        self.log.flush()
        self.log.seek(0)
        return self.log.read()[-3000:]

    def kill(self, sig=signal.SIGKILL) -> None:
        if self.proc.poll() is None:
            try:
                os.killpg(self.proc.pid, sig)
            except ProcessLookupError:
                pass
            try:
                self.proc.wait(timeout=10)
            except subprocess.TimeoutExpired:
                os.killpg(self.proc.pid, signal.SIGKILL)
                self.proc.wait(timeout=10)

    def close(self) -> None:
        self.kill(signal.SIGTERM)
        self.log.close()


def execute_cmd(endpoint: str, out: Path, *args, cell=LIMITS) -> list[str]:
    return [*WINGALIGN, "execute", str(cell), "--endpoint", endpoint, "--out", str(out), "--no-progress", *map(str, args)]


def run(cmd, timeout: float = 240.0, **kw) -> subprocess.CompletedProcess:
    """Run a command to its end (bounded), output captured."""
    return subprocess.run(cmd, capture_output=True, text=True, timeout=timeout, env=kw.pop("env", env()), **kw)
