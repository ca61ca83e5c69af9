"""Rules of the test suite itself: a CI run cannot pass by skipping.

A test that needs an outside component goes through :mod:`needs` (skip on a developer's
machine, fail under CI); ``pytest.importorskip`` would skip under CI too, and on a module
of the package it would hide a broken import, so no test file may call it.
"""
from __future__ import annotations

import re

from paths import REPO


def test_no_test_file_calls_importorskip():
    offenders = [f"{p.name}:{n}" for p in sorted((REPO / "tests").glob("*.py")) for n, line in enumerate(p.read_text().splitlines(), 1) if re.search(r"\bimportorskip\s*\(", line)]
    assert offenders == [], f"use tests/needs.py (require / missing) instead of importorskip: {offenders}"


def test_pytest_options_keep_the_totals_line():
    """``addopts = "-q"`` would make ``pytest -q`` print no totals line (the count of passed,
    skipped, failed): the pytest settings must not add -q."""
    text = (REPO / "pyproject.toml").read_text()
    section = text.split("[tool.pytest.ini_options]", 1)[1].split("\n[", 1)[0]
    assert not re.search(r"addopts\s*=.*-q", section), section
