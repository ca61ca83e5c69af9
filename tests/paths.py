"""Where the test suite finds the project's files and the shared folder (SPEC.md, the
paper's cell, the check vectors). ``shared/`` sits beside the checkout, both here and in CI."""
from __future__ import annotations

from pathlib import Path

REPO = Path(__file__).resolve().parents[1]
SHARED = REPO.parent / "shared"
PAPER_CELL = SHARED / "cells" / "paper-2009.toml"
PAPER_VECTORS = SHARED / "vectors" / "paper-2009.json"
