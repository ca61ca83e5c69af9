"""``python -m wingalign``: the command line (the same as the ``wingalign`` script)."""
from wingalign.cli import run

run()
