"""Time and size of the HTML report (wingalign.report.page.build_report).

Cases: the paper's cell at 100 Hz (2,001 samples) and 1 kHz (20,001), and the example
cell with a wing mesh (cells/paper-2009-mesh.toml, 1,040 triangles). Prints the best of
3 builds (simulation excluded) and the page's size, with the part that is plotly.js.
Run: .venv/bin/python benchmarks/bench_report.py
"""
import sys
from pathlib import Path

from plotly.offline import get_plotlyjs

import wingalign
from wingalign.report.page import build_report

sys.path.insert(0, str(Path(__file__).resolve().parent))  # this folder: the shared _timing module
from _timing import best  # noqa: E402

ROOT = Path(__file__).resolve().parents[1]


def bench(label, cell, rate=None, repeat=3):
    run = wingalign.simulate(cell, rate=rate)
    seconds, page = best(lambda: build_report(run), repeat, warm=0)
    size = len(page.encode())
    js = len(get_plotlyjs().encode())
    print(f"{label:<34} {len(run.t):>6} samples  build {seconds * 1e3:7.1f} ms  page {size / 1e6:5.2f} MB (plotly.js {js / 1e6:.2f} MB, rest {(size - js) / 1e6:.2f} MB)")


if __name__ == "__main__":
    paper = wingalign.load_cell(None)
    bench("paper-2009, 100 Hz", paper)
    bench("paper-2009, 1 kHz", paper, rate=1000)
    bench("paper-2009-mesh (STL wing), 100 Hz", wingalign.load_cell(ROOT / "cells" / "paper-2009-mesh.toml"))
    bench("paper-2009-limits (checks), 100 Hz", wingalign.load_cell(ROOT / "cells" / "paper-2009-limits.toml"))
