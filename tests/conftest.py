"""Test-suite settings shared by every file.

Under CI (the CI environment variable set, as `.ci/run` is run) hypothesis draws its
examples deterministically, so a submission's verdict does not depend on the draw; a
developer's run (no CI) explores new random examples each time. Under CI a test whose
engine or browser is missing fails instead of skipping (:mod:`needs`). The figures of the
commands are drawn in their own process (no drawing process, report.worker).
"""
import os

from hypothesis import settings
from needs import under_ci

# Figures are drawn in the command's own process in every test (commands run in-process and
# as subprocesses alike), so that monkeypatched drawing and the suite's load do not depend on
# the machine's load average; tests/test_figure_worker.py starts the drawing process itself.
os.environ["WINGALIGN_FIGURE_WORKER"] = "0"

settings.register_profile("ci", derandomize=True, print_blob=True)
if under_ci():
    settings.load_profile("ci")


import pytest  # noqa: E402


@pytest.fixture(scope="session")
def limits_cell():
    """The paper's cell with realistic limits and cups (cells/paper-2009-limits.toml)."""
    from paths import REPO

    from wingalign.model.cell import load_cell

    return load_cell(REPO / "cells" / "paper-2009-limits.toml")


@pytest.fixture(scope="session")
def limits_program(limits_cell):
    """The set-point program of that cell's move (wingalign.execute.program)."""
    from wingalign.execute.program import SetpointProgram

    return SetpointProgram.from_cell(limits_cell)


@pytest.fixture
def controller(tmp_path):
    """A factory of `wingalign controller` subprocesses on free loopback ports
    (:class:`controller_proc.ControllerProc`): controller(*args) starts one; all are
    killed at teardown."""
    from controller_proc import ControllerProc

    procs = []

    def start(*args, **kw):
        p = ControllerProc(tmp_path, *args, **kw)
        procs.append(p)
        return p

    yield start
    for p in procs:
        p.close()


@pytest.fixture(scope="session")
def pg():
    """A throwaway PostgreSQL cluster for the session (tests/pgserver.py): skipped when the
    server is not installed, failed under CI (needs.missing)."""
    import pgserver
    from needs import missing

    try:
        cluster = pgserver.start()
    except FileNotFoundError as exc:
        missing(f"a PostgreSQL server ({exc}; Debian's postgresql package)")
    try:
        yield cluster
    finally:
        cluster.stop()
