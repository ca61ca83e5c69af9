"""Alembic environment of the session records (run by :func:`wingalign.session.records.open_records`).

The connection comes in ``config.attributes["connection"]``; no alembic.ini is needed.
"""
from __future__ import annotations

from alembic import context

from wingalign.session.models import Base

target_metadata = Base.metadata


def run_migrations_online() -> None:
    connection = context.config.attributes["connection"]
    context.configure(connection=connection, target_metadata=target_metadata,
                      render_as_batch=connection.dialect.name == "sqlite")
    with context.begin_transaction():
        context.run_migrations()


if context.is_offline_mode():  # pragma: no cover - offline SQL generation is not offered
    raise SystemExit("wingalign session records: offline migrations are not supported")
run_migrations_online()
