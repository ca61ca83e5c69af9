"""wingalign.report: what a person looks at.

The self-contained HTML report (page), its plotly figures, wing meshes, and the static
matplotlib plots of results folders. May import model, core, metrology, check, servo
and io.jsonplain (never the rest of io: io draws its figures through report, so
report <- io <- cli). Imported by io (lazily, for figures) and cli.
"""
