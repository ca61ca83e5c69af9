"""wingalign.station: the operator station, a web page served by wingalign (FastAPI).

- :mod:`~wingalign.station.app`: :func:`create_app` (records, settings) -> the ASGI app;
- :mod:`~wingalign.station.security`: argon2 hashes, server-side login sessions with
  CSRF tokens and expiry, the log-in rate limiter, the roles and what each may do;
- :mod:`~wingalign.station.users`: users and the audit trail (``events``) in the records;
- :mod:`~wingalign.station.service`: the alignment steps the station drives (fit, plan,
  check, approve, execute) over :mod:`wingalign.session`;
- :mod:`~wingalign.station.moves`: moves in a background thread, the live feed, the
  dead-man (no live view watching: the move stops);
- :mod:`~wingalign.station.api` (JSON) and :mod:`~wingalign.station.pages` (HTML).
- :mod:`~wingalign.station.server`: uvicorn serving the app, with a hook once it listens.

May import :mod:`wingalign.session`, :mod:`wingalign.virtual`, :mod:`wingalign.execute`,
:mod:`wingalign.report`, :mod:`wingalign.metrology`, :mod:`wingalign.model`; never the
command line. Nothing here is imported by the math.
"""
