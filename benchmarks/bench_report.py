"""Time and size of the HTML report (wingalign.report.build_report).

Cases: the paper's cell at 100 Hz (2,001 samples) and 1 kHz (20,001), and the example
cell with a wing mesh (cells/paper-2009-mesh.toml, 1,040 triangles). Prints the best of
3 builds (simulation excluded) and the page's size, with the part that is plotly.js.
Run: .venv/bin/python benchmarks/bench_report.py
"""
import time
from pathlib import Path

from plotly.offline import get_plotlyjs

import wingalign
from wingalign.report import build_report

ROOT = Path(__file__).resolve().parents[1]


def bench(label, cell, rate=None, repeat=3):
    run = wingalign.simulate(cell, rate=rate)
    best = float("inf")
    for _ in range(repeat):
        t0 = time.perf_counter()
        page = build_report(run)
        best = min(best, time.perf_counter() - t0)
    size = len(page.encode())
    js = len(get_plotlyjs().encode())
    print(f"{label:<34} {len(run.t):>6} samples  build {best * 1e3:7.1f} ms  page {size / 1e6:5.2f} MB (plotly.js {js / 1e6:.2f} MB, rest {(size - js) / 1e6:.2f} MB)")


if __name__ == "__main__":
    paper = wingalign.load_cell(None)
    bench("paper-2009, 100 Hz", paper)
    bench("paper-2009, 1 kHz", paper, rate=1000)
    bench("paper-2009-mesh (STL wing), 100 Hz", wingalign.load_cell(ROOT / "cells" / "paper-2009-mesh.toml"))
    bench("paper-2009-limits (checks), 100 Hz", wingalign.load_cell(ROOT / "cells" / "paper-2009-limits.toml"))
