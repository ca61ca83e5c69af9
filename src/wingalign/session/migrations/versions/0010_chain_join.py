"""The records' hash chain covers the join's tables (issue 25): the mating part's fits and
their key characteristics, written from now on with a link each like every other
recorded row (wingalign.session.chain); the rows recorded before this migration are
linked by it, as found (table by table, by id). No column changes: the chain lives in
``record_links`` (migration 0005).

Revision ID: 0010
Revises: 0009
"""
from __future__ import annotations

from alembic import op
import sqlalchemy as sa

revision = '0010'
down_revision = '0009'
branch_labels = None
depends_on = None

#: the tables this migration links (frozen), and those their chain is found through
TABLES = ("mating_fits", "key_characteristics")
PARENTS = ("sessions", "iterations")


def upgrade() -> None:
    import warnings

    from wingalign.session.chain import LINKS, backfill

    conn = op.get_bind()
    meta = sa.MetaData()
    with warnings.catch_warnings():
        warnings.simplefilter("ignore", sa.exc.SAWarning)
        meta.reflect(conn, only=[*PARENTS, *TABLES, LINKS])
    backfill(conn, meta.tables, TABLES)


def downgrade() -> None:
    pass  # the links stay: removing links from the middle of a chain would break it
