"""Figures drawn on the second core: a drawing process started early, fed plain data.

A command that writes figures spends a large part of its time in matplotlib: importing it
(about 0.45 s of CPU) and drawing (0.1-0.2 s a figure). Where the rest of the command
needs longer than that (``servo``: its inputs, the servo run and servo.csv), the command
starts a drawing process (:func:`start`; ``cli.run`` starts ``servo``'s before the command
line is parsed); the process imports matplotlib while the command computes, makes the figure grids it is told
to prepare (:func:`prepare`), then draws the figures it is sent while the command writes
its other files. What the user waits for is the longer of the two, not their sum. (The
commands that are ready to draw within about 0.5 s draw in their own process: there the
drawing process would be the longer of the two; docs/performance.md has the figures.)

A figure is a *call*: ``(name, args, kwargs)`` of a drawing function of
:data:`CALLS` with plain arguments (arrays, strings, numbers, paths), the same call
whether it runs in the drawing process or here (:func:`draw` runs it here when no process
was started, e.g. in a library call or a test). The drawings are byte for byte the same
either way (``tests/test_figure_worker.py``).

Failing safe: the process draws into the results folder's temporary folder and the
command waits for it (:meth:`Pending.wait`) before the folder is committed. A drawing
error comes back as its traceback and is raised here; a process that died or never
started is replaced by drawing here; when the command ends the process is killed once it
owes no answer (:func:`stop`), and a command that is killed leaves it end-of-file: it exits. Importing this module loads no numpy and no matplotlib.

The protocol (stdin/stdout of the process, both binary): a batch is an 8-byte
little-endian length and a pickle of a list of calls; the reply is one JSON line,
``{"ok": true}`` or ``{"ok": false, "error": "<traceback>"}``.
"""
from __future__ import annotations

import atexit
import contextlib
import json
import os
import pickle
import subprocess
import sys
import threading

__all__ = ["CALLS", "Pending", "start", "stop", "draw", "drawing", "prepare", "running", "pid", "enabled"]

#: the drawing functions a call may name: "module:function" under wingalign.report
CALLS = {
    "axis_grids": "wingalign.report.plots:axis_grids",
    "servo_overview": "wingalign.report.servo_plots:overview_from",
    "prepare_grid": "wingalign.report.plots:prepare_grid",
    "prepare_figure": "wingalign.report.plots:prepare_figure",
}
#: this environment variable set to 0 keeps every figure in the command's own process, set
#: to 1 starts the drawing process even on a busy machine; unset: :func:`enabled` decides
ENV = "WINGALIGN_FIGURE_WORKER"

_lock = threading.Lock()
_proc: subprocess.Popen | None = None
_owed: set = set()  # the Pending batches sent (or being sent) whose answer the command has not read


def _resolve(name: str):
    mod, _, fn = CALLS[name].partition(":")
    import importlib

    return getattr(importlib.import_module(mod), fn)


def run_calls(calls) -> None:
    """Run ``calls`` here, in order: [(name of :data:`CALLS`, args tuple, kwargs dict)]."""
    for name, args, kwargs in calls:
        _resolve(name)(*args, **kwargs)


def enabled() -> bool:
    """Whether :func:`start` starts a process. :data:`ENV` = 0: never; = 1: always; unset:
    when matplotlib is not yet loaded here (a process that has it draws faster itself) and
    a core is free (the load average of the last minute at most the cores less a half: on
    a busy machine a second process only waits for a core, and the command takes longer)."""
    mode = os.environ.get(ENV, "")
    if mode in ("0", "1"):
        return mode == "1"
    if "matplotlib.pyplot" in sys.modules:
        return False
    cores = os.cpu_count() or 1
    try:
        load = os.getloadavg()[0]
    except OSError:
        return False
    return cores >= 2 and load <= cores - 0.5


def start() -> bool:
    """Start the drawing process (once; a no-op when not :func:`enabled`). Returns whether one runs."""
    global _proc
    with _lock:
        if _proc is not None and _proc.poll() is None:
            return True
        if not enabled():
            return False
        src = os.path.dirname(os.path.dirname(os.path.dirname(os.path.abspath(__file__))))  # the folder holding wingalign/
        env = dict(os.environ, PYTHONPATH=os.pathsep.join(p for p in (src, os.environ.get("PYTHONPATH", "")) if p))
        try:
            _proc = subprocess.Popen([sys.executable, "-m", "wingalign.report.worker"], stdin=subprocess.PIPE, stdout=subprocess.PIPE,
                                     stderr=subprocess.DEVNULL, env=env, close_fds=True)  # its errors come back in the replies
        except OSError:
            _proc = None
            return False
        return True


def running() -> bool:
    """Whether a drawing process is running."""
    return pid() is not None


def pid() -> int | None:
    """The running drawing process's id, or None."""
    p = _proc
    return p.pid if p is not None and p.poll() is None else None


def stop() -> None:
    """End the drawing process. It has answered every batch the command waited on (each
    :class:`Pending`), so it is killed at once: what it may still do is a hint (:func:`prepare`)
    or its own interpreter's teardown (about 0.15 s, which the command would wait for).
    With an answer still owed (a :meth:`Pending.wait` not called yet) it gets end-of-file and
    finishes first. Called when a command ends, and at exit."""
    global _proc
    with _lock:
        p, _proc = _proc, None
    if p is None:
        return
    owed = list(_owed)
    for pending in owed:  # a batch still being sent must be whole before end-of-file
        pending._sender.join(timeout=30)
    try:
        if not owed:
            p.kill()
        p.stdin.close()
    except OSError:
        pass
    try:
        p.wait(timeout=30)
    except subprocess.TimeoutExpired:
        p.kill()
        p.wait()
    if p.stdout is not None:
        p.stdout.close()


atexit.register(stop)


class Pending:
    """Figures being drawn by the process; :meth:`wait` before the folder is committed.

    The batch is sent from a thread (a servo run's figures are several MB through a pipe the
    process reads once it has drawn what it was doing), so the command goes on meanwhile."""

    def __init__(self, calls, proc):
        self._calls, self._proc, self._done = calls, proc, proc is None
        self._sent = None
        self._sender = None
        if proc is not None:
            _owed.add(self)
            self._sender = threading.Thread(target=self._send, name="wingalign-figures-send", daemon=True)
            self._sender.start()

    def _send(self) -> None:
        self._sent = _send(self._proc, self._calls, reply=True)

    def wait(self, *, fallback: bool = True) -> None:
        """Block until the figures are written; raise a drawing error as RuntimeError. A
        process that died without answering is replaced by drawing here (``fallback``;
        not when the command is failing anyway, e.g. on Ctrl-C, which the process got too)."""
        if self._done:
            return
        self._done = True
        self._sender.join()
        line = b""
        if self._sent:
            try:
                line = self._proc.stdout.readline()
            except (OSError, ValueError):
                pass
        _owed.discard(self)
        if not line:  # the process is gone: draw here
            _forget(self._proc)
            if fallback:
                run_calls(self._calls)
            return
        reply = json.loads(line)
        if not reply.get("ok"):
            tb = reply.get("error", "").rstrip()
            exc = RuntimeError(f"drawing the figures failed: {tb.splitlines()[-1] if tb else 'no reason given'}")
            exc.add_note(f"in the drawing process:\n{tb}")  # the whole traceback, e.g. in an internal error's file
            raise exc


def _forget(proc) -> None:
    global _proc
    with _lock:
        if _proc is proc:
            _proc = None


def _send(proc, calls, reply: bool) -> bool:
    data = pickle.dumps({"reply": reply, "calls": calls}, protocol=pickle.HIGHEST_PROTOCOL)
    try:
        proc.stdin.write(len(data).to_bytes(8, "little") + data)
        proc.stdin.flush()
    except (OSError, ValueError):  # it died
        _forget(proc)
        return False
    return True


def draw(calls) -> Pending:
    """Draw ``calls`` (see :func:`run_calls`): in the drawing process if one runs (returns at
    once), else here (returns when done). Wait on the result before using the files."""
    calls = list(calls)
    proc = _proc if running() else None
    if proc is not None:
        return Pending(calls, proc)  # sent from a thread; a failed send is drawn here in wait()
    run_calls(calls)
    return Pending(calls, None)


def prepare(calls) -> None:
    """Hint the drawing process to run ``calls`` now, while it waits for the figures (e.g. make
    an N x 3 grid's axes, :func:`wingalign.report.plots.prepare_grid`); no answer, errors
    ignored (the drawing that follows makes what is missing). Nothing without a process."""
    proc = _proc if running() else None
    if proc is not None:
        _send(proc, list(calls), reply=False)


@contextlib.contextmanager
def drawing(calls):
    """Draw ``calls`` (:func:`draw`) while the block runs; wait for them at its end, also when
    it raises (no figure is left being written into a folder that goes). Empty: nothing."""
    if not calls:
        yield
        return
    pending = draw(calls)
    try:
        yield
    except BaseException:
        try:
            pending.wait(fallback=False)  # nothing is drawn for a folder that goes
        except Exception:  # noqa: BLE001  the block's own error is the one to raise
            pass
        raise
    pending.wait()


def _serve() -> int:
    """The drawing process: import matplotlib and the drawing modules, then draw batches until end-of-file."""
    import traceback

    inp, out = sys.stdin.buffer, sys.stdout.buffer
    try:
        import wingalign.report as report
        from wingalign.report.plots import _mpl

        report.batch_process = True
        _mpl()  # matplotlib, Agg: the cost this process takes off the command

        for target in CALLS.values():
            __import__(target.partition(":")[0])
        while True:
            head = inp.read(8)
            if len(head) < 8:
                return 0
            n = int.from_bytes(head, "little")
            batch = pickle.loads(inp.read(n))
            try:
                run_calls(batch["calls"])
                reply = {"ok": True}
            except Exception:  # noqa: BLE001  sent back whole: the command raises it
                reply = {"ok": False, "error": traceback.format_exc()}
            if batch["reply"]:
                out.write((json.dumps(reply) + "\n").encode())
                out.flush()
    except (KeyboardInterrupt, BrokenPipeError):
        return 0
    except Exception:  # noqa: BLE001  it could not start or read: the command draws its figures itself
        return 1


if __name__ == "__main__":
    code = _serve()
    sys.stdout.flush()
    os._exit(code)  # no interpreter teardown (matplotlib's, numpy's): nothing is left to close
