"""wingalign.report: what a person looks at.

The self-contained HTML report (page), its plotly figures, wing meshes, and the static
matplotlib plots of results folders. May import model, core, metrology, check, servo
and io.jsonplain (never the rest of io: io draws its figures through report, so
report <- io <- cli). Imported by io (lazily, for figures) and cli.
"""

#: True in the command line's and the drawing process's own processes (cli.run,
#: report.worker): matplotlib is then imported without the property lists it writes into
#: every artist class's ``set`` docstring (report.plots._mpl), which nobody reads there
batch_process = False
