"""wingalign.io: results folders on disk (atomic, one run per folder), CSV and JSON.

Imports flow report <- io <- cli: io may import model, core, check, servo and, to draw a
folder's figures, :mod:`wingalign.report` (lazily); report never imports io except
:mod:`wingalign.io.jsonplain` (plain JSON values, no files), a leaf any layer may use.
"""
