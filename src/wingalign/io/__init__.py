"""wingalign.io: results folders on disk (atomic, one run per folder), CSV and JSON.

May import :mod:`wingalign.model`, :mod:`wingalign.core` and, to draw a folder's
figures, :mod:`wingalign.report` lazily. The math packages import only
:mod:`wingalign.io.jsonplain` (plain JSON values, no files).
"""
