"""The drawing process (report.worker): the same figures as drawn in the command's own
process, errors raised in the command, a dead process replaced, no process left behind.

The drawing process is a real ``python -m wingalign.report.worker`` started by the code
under test; the figures are compared byte for byte with those drawn here.
"""
from __future__ import annotations

import os
import signal
import subprocess
import sys
import textwrap
import time
from pathlib import Path

import pytest

import wingalign
from wingalign.core.simulate import simulate
from wingalign.report import plots, worker
from wingalign.report.worker import drawing

ROOT = Path(__file__).resolve().parents[1]


@pytest.fixture
def forced(monkeypatch):
    """A drawing process started from this (pytest) process, stopped afterwards."""
    monkeypatch.setenv(worker.ENV, "1")
    worker.stop()
    assert worker.start() and worker.running()
    yield worker._proc
    worker.stop()


@pytest.fixture(scope="module")
def run():
    return simulate(wingalign.load_cell(None), engine="numpy")


def _pngs(folder: Path) -> dict:
    return {p.name: p.read_bytes() for p in sorted(folder.glob("*.png"))}


def test_drawn_by_the_process_equal_drawn_here(forced, run, tmp_path):
    (tmp_path / "here").mkdir()
    (tmp_path / "there").mkdir()
    worker.run_calls(plots.run_figure_calls(run, tmp_path / "here"))
    pending = worker.draw(plots.run_figure_calls(run, tmp_path / "there"))
    assert pending._proc is forced  # sent to the process, not drawn here
    pending.wait()
    here, there = _pngs(tmp_path / "here"), _pngs(tmp_path / "there")
    assert sorted(here) == ["displacement.png", "torque.png"]
    assert here == there


def test_servo_figures_drawn_by_the_process_equal_drawn_here(forced, tmp_path):
    from wingalign.report import servo_plots
    from wingalign.servo import api as S

    c = wingalign.load_cell(None).with_move(duration=2.0)
    srun = S.simulate_servo(c, ["P2.z:stall@1s"])
    (tmp_path / "here").mkdir()
    (tmp_path / "there").mkdir()
    worker.run_calls(servo_plots.servo_figure_calls(srun, tmp_path / "here"))
    worker.draw(servo_plots.servo_figure_calls(srun, tmp_path / "there")).wait()
    here = _pngs(tmp_path / "here")
    assert sorted(here) == ["servo.png", "servo_errors.png", "servo_torque.png"]
    assert here == _pngs(tmp_path / "there")
    # the overview from its plain data is the figure drawn from the run itself
    servo_plots.overview_figure(srun, tmp_path / "direct.png")
    assert (tmp_path / "direct.png").read_bytes() == here["servo.png"]


def test_a_drawing_error_is_raised_in_the_command(forced, run, tmp_path):
    calls = plots.run_figure_calls(run, tmp_path / "missing-folder")
    with pytest.raises(RuntimeError, match="drawing the figures failed: FileNotFoundError"):
        worker.draw(calls).wait()
    assert worker.running()  # and the process goes on serving
    worker.draw(plots.run_figure_calls(run, tmp_path)).wait()
    assert sorted(_pngs(tmp_path)) == ["displacement.png", "torque.png"]


def test_a_dead_process_is_replaced_by_drawing_here(forced, run, tmp_path):
    forced.kill()
    forced.wait()
    worker.draw(plots.run_figure_calls(run, tmp_path)).wait()
    assert sorted(_pngs(tmp_path)) == ["displacement.png", "torque.png"]


def test_killed_while_drawing_is_replaced_too(forced, run, tmp_path):
    pending = worker.draw(plots.run_figure_calls(run, tmp_path))
    forced.kill()
    pending.wait()  # no answer: drawn here
    assert sorted(_pngs(tmp_path)) == ["displacement.png", "torque.png"]


def test_the_block_error_wins_and_the_figures_are_awaited(forced, run, tmp_path):
    with pytest.raises(ValueError, match="the block's own"):
        with drawing(plots.run_figure_calls(run, tmp_path)):
            raise ValueError("the block's own error")
    assert worker.running()
    assert sorted(_pngs(tmp_path)) == ["displacement.png", "torque.png"]  # awaited before the error went on
    # that batch's reply was consumed: this batch gets its own answer (an error, raised after the block)
    with pytest.raises(RuntimeError, match="drawing the figures failed: FileNotFoundError") as info:
        with drawing(plots.run_figure_calls(run, tmp_path / "missing")):
            pass
    assert "in the drawing process:\nTraceback" in "\n".join(info.value.__notes__)


def test_not_started_when_matplotlib_is_loaded_or_disabled(monkeypatch):
    import matplotlib.pyplot  # noqa: F401

    worker.stop()
    monkeypatch.delenv(worker.ENV, raising=False)
    assert not worker.enabled()  # this process has matplotlib: drawing here is cheaper
    monkeypatch.setenv(worker.ENV, "0")
    assert not worker.start() and not worker.running()


def _alive(pid: int) -> bool:
    try:
        os.kill(pid, 0)
    except ProcessLookupError:
        return False
    try:  # a zombie (exited, not yet reaped) is not alive
        with open(f"/proc/{pid}/stat") as fh:
            return fh.read().split(") ")[1][0] != "Z"
    except FileNotFoundError:
        return False


@pytest.mark.parametrize("how", ["exit", "kill -9"])
def test_no_drawing_process_outlives_the_command(tmp_path, how):
    """The command's process ends (normally, or by SIGKILL mid-command): its drawing process exits too."""
    code = ("import os, sys, time; from wingalign.report import worker; assert worker.start(); "
            "print(worker._proc.pid, flush=True); time.sleep(float(sys.argv[1]))")
    env = dict(os.environ, **{worker.ENV: "1"})
    p = subprocess.Popen([sys.executable, "-c", code, "0" if how == "exit" else "60"], stdout=subprocess.PIPE, text=True, env=env)
    child = int(p.stdout.readline())
    if how == "kill -9":
        assert _alive(child)
        p.send_signal(signal.SIGKILL)
    p.wait(timeout=60)
    deadline = time.monotonic() + 60
    while _alive(child) and time.monotonic() < deadline:
        time.sleep(0.05)
    assert not _alive(child), f"drawing process {child} still running after its command ended ({how})"


def test_cli_figures_equal_with_and_without_the_drawing_process(tmp_path):
    """The real command (servo starts the process): -v says the drawing process drew; its
    files equal those drawn in one process; simulate draws in its own process."""
    exe = Path(sys.executable).with_name("wingalign")
    outs = {}
    for mode in ("1", "0"):
        env = dict(os.environ, **{worker.ENV: mode})
        p = subprocess.run([str(exe), "-v", "servo", "--duration", "2", "--out", str(tmp_path / mode)], env=env, capture_output=True, text=True, cwd=ROOT)
        assert p.returncode in (0, 1), p.stderr
        assert ("drawn by process" in p.stderr) == (mode == "1"), p.stderr
        outs[mode] = _pngs(tmp_path / mode)
    assert sorted(outs["1"]) == ["servo.png", "servo_errors.png", "servo_torque.png"]
    assert outs["1"] == outs["0"]
    env = dict(os.environ, **{worker.ENV: "1"})
    p = subprocess.run([str(exe), "-v", "simulate", "--out", str(tmp_path / "sim")], env=env, capture_output=True, text=True, cwd=ROOT)
    assert p.returncode in (0, 1) and "drawn by process" not in p.stderr, p.stderr


def test_auto_starts_only_when_a_core_is_free(monkeypatch):
    monkeypatch.delenv(worker.ENV, raising=False)
    monkeypatch.delitem(sys.modules, "matplotlib.pyplot", raising=False)
    for cores, load, expected in ((2, 0.3, True), (2, 1.5, True), (2, 1.6, False), (1, 0.0, False), (8, 7.5, True), (8, 7.6, False)):
        monkeypatch.setattr(worker.os, "cpu_count", lambda c=cores: c)
        monkeypatch.setattr(worker.os, "getloadavg", lambda x=load: (x, x, x))
        assert worker.enabled() is expected, (cores, load)
    monkeypatch.setenv(worker.ENV, "1")
    assert worker.enabled()  # forced, whatever the load


def test_a_prepared_grid_gives_the_same_figures_and_no_reply(forced, run, tmp_path):
    """prepare() makes the grid ahead in the process; it answers nothing (the next draw's reply is its own)."""
    (tmp_path / "a").mkdir()
    worker.run_calls(plots.run_figure_calls(run, tmp_path / "a"))
    worker.prepare([("prepare_grid", (list(run.cell.names), plots.RUN_DPI), {})])
    worker.prepare([("prepare_grid", ("not a list of names", "bad dpi"), {})])  # an error in a hint is ignored
    worker.draw(plots.run_figure_calls(run, tmp_path)).wait()
    assert _pngs(tmp_path) == _pngs(tmp_path / "a")
    assert worker.running()


def test_a_failing_block_does_not_draw_what_the_dead_process_left(forced, run, tmp_path, monkeypatch):
    """Ctrl-C reaches the drawing process too: the command then does not draw the figures
    itself (the folder goes anyway); outside a failure it does (the dead-process test above)."""
    here = []
    monkeypatch.setattr(worker, "run_calls", lambda calls: here.append(calls))
    with pytest.raises(KeyboardInterrupt):
        with drawing(plots.run_figure_calls(run, tmp_path)):
            forced.kill()
            forced.wait()
            raise KeyboardInterrupt
    assert here == []
    with drawing(plots.run_figure_calls(run, tmp_path)):  # no process now: drawn here
        pass
    assert len(here) == 1


def test_a_prepared_overview_gives_the_same_servo_figures(forced, tmp_path):
    """servo_figure_prepare makes servo.png's axes and the grids ahead, in the process and here alike."""
    from wingalign.report import servo_plots
    from wingalign.servo import api as S

    c = wingalign.load_cell(None).with_move(duration=1.0)
    srun = S.simulate_servo(c, [])
    for name in ("plain", "here", "there"):
        (tmp_path / name).mkdir()
    worker.run_calls(servo_plots.servo_figure_calls(srun, tmp_path / "plain"))
    worker.run_calls(servo_plots.servo_figure_prepare(c.names))
    assert plots._PREPARED  # made ahead, taken by the next overview
    worker.run_calls(servo_plots.servo_figure_calls(srun, tmp_path / "here"))
    assert not plots._PREPARED
    worker.prepare(servo_plots.servo_figure_prepare(c.names))
    worker.draw(servo_plots.servo_figure_calls(srun, tmp_path / "there")).wait()
    assert _pngs(tmp_path / "plain") == _pngs(tmp_path / "here") == _pngs(tmp_path / "there")


def test_servo_starts_its_drawing_process_before_parsing(monkeypatch):
    """cli.run starts servo's drawing process first thing, not for --no-figures, --help or other commands."""
    from wingalign import cli

    started = []
    monkeypatch.setattr(worker, "start", lambda: started.append(True) or True)
    for argv, expected in ((["servo", "--out", "x"], True), (["-v", "servo"], True), (["servo", "--no-figures"], False),
                           (["servo", "--help"], False), (["simulate", "--out", "x"], False), ([], False), (["-v"], False)):
        started.clear()
        cli._draw_early(argv)
        assert bool(started) is expected, argv
    monkeypatch.undo()
    monkeypatch.setenv(worker.ENV, "1")
    worker.stop()
    try:
        cli._draw_early(["servo", "--tail", "-2"])  # what the refused command below starts
        assert worker.running()
    finally:
        worker.stop()


def test_a_refused_servo_leaves_no_drawing_process(tmp_path):
    """The drawing process started before the options were read ends with the refused command."""
    mark = f"wingalign-test-{os.getpid()}-{time.monotonic_ns()}"
    exe = Path(sys.executable).with_name("wingalign")
    env = dict(os.environ, **{worker.ENV: "1", "WINGALIGN_TEST_MARK": mark})
    p = subprocess.run([str(exe), "servo", "--tail", "-2", "--out", str(tmp_path / "x")], env=env, capture_output=True, text=True, cwd=ROOT)
    assert p.returncode == 2 and "--tail" in p.stderr and not (tmp_path / "x").exists()

    def marked():
        found = []
        for d in Path("/proc").iterdir():
            try:
                if d.name.isdigit() and mark.encode() in (d / "environ").read_bytes():
                    found.append(int(d.name))
            except OSError:
                pass
        return found

    deadline = time.monotonic() + 30
    while marked() and time.monotonic() < deadline:
        time.sleep(0.05)
    assert not marked()


def test_matplotlib_without_set_docstrings_draws_the_same_bytes(tmp_path):
    """A command's process imports pyplot without the artists' set() docstrings
    (report.batch_process): the same PNG bytes as matplotlib imported as usual; kwdoc is back after."""
    code = textwrap.dedent("""
        import sys
        import wingalign, wingalign.report as report
        report.batch_process = sys.argv[2] == "1"
        from wingalign.core.simulate import simulate
        from wingalign.report import plots, worker
        worker.run_calls(plots.run_figure_calls(simulate(wingalign.load_cell(None), engine="numpy"), __import__("pathlib").Path(sys.argv[1])))
        import matplotlib.artist as artist
        from matplotlib.lines import Line2D
        print(len(Line2D.set.__doc__), len(artist.kwdoc(Line2D)) > 1000)
    """)
    docs = {}
    for flag in ("1", "0"):
        (tmp_path / flag).mkdir()
        p = subprocess.run([sys.executable, "-c", code, str(tmp_path / flag), flag], capture_output=True, text=True, cwd=ROOT)
        assert p.returncode == 0, p.stderr
        docs[flag] = p.stdout.split()
    assert _pngs(tmp_path / "1") == _pngs(tmp_path / "0") and len(_pngs(tmp_path / "1")) == 2
    assert int(docs["1"][0]) + 1000 < int(docs["0"][0])  # the property list (1,400-3,000 characters) is left out in the command's process only
    assert docs["1"][1] == docs["0"][1] == "True"  # matplotlib's own kwdoc is back after the import


def test_stop_kills_a_process_that_owes_nothing_and_lets_one_finish_that_does(forced, run, tmp_path):
    """stop() after every answer was read kills the process (its teardown is not waited
    for); with an answer still owed the process finishes the batch first."""
    (tmp_path / "a").mkdir()
    (tmp_path / "b").mkdir()
    worker.draw(plots.run_figure_calls(run, tmp_path / "a")).wait()
    proc = worker._proc
    worker.stop()
    assert proc.returncode == -signal.SIGKILL
    assert worker.start()
    proc = worker._proc
    worker.draw(plots.run_figure_calls(run, tmp_path / "b"))  # not waited on
    worker.stop()
    assert proc.returncode == 0  # read end-of-file after drawing
    assert sorted(_pngs(tmp_path / "b")) == ["displacement.png", "torque.png"]
