"""The records' hash chain (wingalign.session.chain): one link per row written, each
hashed with the one before; rows recorded before this migration are linked by it, as
found (table by table, by id).

Revision ID: 0005
Revises: 0003
"""
from __future__ import annotations

from alembic import op
import sqlalchemy as sa

revision = '0005'
down_revision = '0003'
branch_labels = None
depends_on = None

#: the tables this migration links (frozen: the chain's list as it was when it was written;
#: a later migration links the tables added after it, e.g. 0010 the join's)
TABLES = ("sessions", "iterations", "measurements", "points", "fits", "plans", "executions", "commands",
          "state_changes", "problems", "files", "events", "users")


def upgrade() -> None:
    op.create_table('record_links',
    sa.Column('id', sa.Integer(), nullable=False),
    sa.Column('chain', sa.Integer(), nullable=False),
    sa.Column('seq', sa.Integer(), nullable=False),
    sa.Column('table_name', sa.String(length=40), nullable=False),
    sa.Column('row_id', sa.Integer(), nullable=False),
    sa.Column('op', sa.String(length=10), nullable=False),
    sa.Column('row_hash', sa.String(length=64), nullable=False),
    sa.Column('prev_hash', sa.String(length=64), nullable=False),
    sa.Column('link_hash', sa.String(length=64), nullable=False),
    sa.PrimaryKeyConstraint('id', name=op.f('pk_record_links'))
    )
    with op.batch_alter_table('record_links', schema=None) as batch_op:
        batch_op.create_index('ix_record_links_chain_seq', ['chain', 'seq'], unique=True)
        batch_op.create_index('ix_record_links_row', ['table_name', 'row_id'], unique=False)
    from wingalign.session.chain import LINKS, backfill

    import warnings

    conn = op.get_bind()
    meta = sa.MetaData()
    with warnings.catch_warnings():  # users' lower(name) index: not needed to read rows
        warnings.simplefilter("ignore", sa.exc.SAWarning)
        meta.reflect(conn, only=[*TABLES, LINKS])
    backfill(conn, meta.tables, TABLES)


def downgrade() -> None:
    with op.batch_alter_table('record_links', schema=None) as batch_op:
        batch_op.drop_index('ix_record_links_row')
        batch_op.drop_index('ix_record_links_chain_seq')
    op.drop_table('record_links')
