"""What a test needs from outside the package, and what happens when it is missing.

A test that needs a component the package does not ship (an independent engine such as
Pinocchio or MuJoCo, a browser) calls :func:`require` (in an autouse fixture) or :func:`missing`: on a developer's
machine a missing component skips the test with the reason; under CI (the environment
variable ``CI`` set, as ``.ci/run`` and most CI services do) it FAILS, so that a CI run
can never pass by skipping the checks it was meant to run. Never ``importorskip`` a module
of the package itself: a broken import must fail.
"""
from __future__ import annotations

import importlib
import os

import pytest

__all__ = ["under_ci", "missing", "try_import", "require"]


def under_ci() -> bool:
    """The CI environment variable is set (and not "0" or "false")."""
    return os.environ.get("CI", "").strip().lower() not in ("", "0", "false", "no")


def missing(what: str) -> None:
    """A component this test needs is missing: fail under CI, skip otherwise."""
    msg = f"this test needs {what}"
    if under_ci():
        pytest.fail(msg + "; CI is set, so a missing component fails instead of skipping", pytrace=False)
    pytest.skip(msg)


def try_import(module: str):
    """The module, or None if it cannot be imported (the test module then requires it per test
    with :func:`require`, so that under CI each of its tests fails and the rest of the suite
    still runs)."""
    try:
        return importlib.import_module(module)
    except ImportError:
        return None


def require(found, module: str, install: str) -> None:
    """:func:`missing` unless ``found`` (the result of :func:`try_import`) is a module.

    install: how to get it (e.g. "pip package mujoco, the engines extra")."""
    if found is None:
        missing(f"{module} ({install})")
