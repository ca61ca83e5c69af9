"""Where the test suite finds the project's files. Everything it reads is inside this
checkout: the paper's cell file and check values are copies under ``tests/data/`` (see its
README for where they come from), so a clone anywhere passes ``make test``."""
from __future__ import annotations

from pathlib import Path

REPO = Path(__file__).resolve().parents[1]
DATA = REPO / "tests" / "data"
PAPER_CELL = DATA / "paper-2009.toml"
PAPER_VECTORS = DATA / "paper-2009-vectors.json"
