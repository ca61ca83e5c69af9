"""wingalign.session: the alignment session (measure, fit, plan, check, execute, re-measure)
and its records.

- :mod:`~wingalign.session.records`: the SQLAlchemy 2 models and :func:`open_records`
  (SQLite in WAL mode, or any SQLAlchemy URL; Alembic migrations applied on open);
- :mod:`~wingalign.session.recorder`: the :class:`Recorder` protocol, the database
  recorder and an in-memory recorder (no database);
- :mod:`~wingalign.session.loop`: the loop step by step (``measure_and_fit``,
  ``plan_correction``, ``execute_plan``) and whole (``align``).

May import :mod:`wingalign.model`, :mod:`wingalign.core`, :mod:`wingalign.metrology`,
:mod:`wingalign.check`, :mod:`wingalign.io`, :mod:`wingalign.virtual` and
:mod:`wingalign.execute`; never the command line.
"""
