"""The console script's exit (cli.run): the exit code, every byte of output and the atexit
handlers survive ending the process without the interpreter's teardown; with another
thread alive the normal exit waits for it. Real subprocesses of the real entry points."""
from __future__ import annotations

import json
import os
import subprocess
import sys
from pathlib import Path

ROOT = Path(__file__).resolve().parents[1]
SCRIPT = Path(sys.executable).with_name("wingalign")


def _run(code: str, *args, **kw):
    return subprocess.run([sys.executable, "-c", code, *map(str, args)], capture_output=True, text=True, cwd=ROOT, timeout=300, **kw)


def test_console_script_is_run_and_json_arrives_whole(tmp_path):
    assert 'wingalign = "wingalign.cli:run"' in (ROOT / "pyproject.toml").read_text()  # the console script's entry point
    for argv in ([str(SCRIPT)], [sys.executable, "-m", "wingalign"]):
        p = subprocess.run([*argv, "simulate", "--no-figures", "--json", "--out", str(tmp_path / argv[-1].replace("/", "_"))],
                           capture_output=True, text=True, cwd=ROOT, timeout=300)
        doc = json.loads(p.stdout)  # the whole document, flushed before the process ended
        assert p.returncode == doc["verdict"]["exit_code"] and p.returncode in (0, 1), p.stderr


def test_bad_input_exit_code_and_message():
    p = subprocess.run([str(SCRIPT), "simulate", "--rate", "-1", "--out", "/nonexistent/x"], capture_output=True, text=True, cwd=ROOT, timeout=120)
    assert p.returncode == 2 and "--rate" in p.stderr and "Traceback" not in p.stderr


def test_atexit_handlers_run_and_output_is_flushed(tmp_path):
    mark = tmp_path / "ran"
    code = ("import atexit, sys; mark = sys.argv[1]; atexit.register(lambda: open(mark, 'w').write('ran')); "
            "print('before', end=''); from wingalign.cli import run; sys.argv = ['wingalign', '--version']; run()")
    p = _run(code, mark)
    assert p.returncode == 0 and mark.read_text() == "ran"
    assert p.stdout.startswith("before") and "wingalign" in p.stdout


def test_a_string_exit_is_printed_with_code_1():
    code = ("import sys; from wingalign.cli import common, run\n"
            "@common.app.command('bye')\n"
            "def bye():\n    sys.exit('goodbye message')\n"
            "sys.argv = ['wingalign', 'bye']; run()")
    p = _run(code)
    assert p.returncode == 1 and "goodbye message" in p.stderr


def test_another_thread_alive_gets_the_normal_exit(tmp_path):
    mark = tmp_path / "thread"
    code = ("import sys, threading, time; mark = sys.argv[1]\n"
            "def late():\n    time.sleep(0.5); open(mark, 'w').write('done')\n"
            "threading.Thread(target=late).start()\n"
            "from wingalign.cli import run; sys.argv = ['wingalign', '--version']; run()")
    p = _run(code, mark)
    assert p.returncode == 0 and mark.read_text() == "done"  # os._exit would have killed the thread


def test_a_closed_pipe_is_no_traceback():
    """stdout a pipe whose reader is gone before anything is written (``wingalign ... | head``
    after head exited): every write fails (click turns the first into exit 1; cli.run's last
    flush must not raise either), and the command ends without a traceback."""
    read, write = os.pipe()
    os.close(read)
    try:
        p = subprocess.run([str(SCRIPT), "--help"], stdout=write, stderr=subprocess.PIPE, text=True, cwd=ROOT, timeout=120)
    finally:
        os.close(write)
    assert p.returncode == 1 and "Traceback" not in p.stderr and "Exception ignored" not in p.stderr, p.stderr
