"""The factory (issue 24): one cell has at most one running session, and the bytes of the
referenced files may live inside the database (PostgreSQL: every station reaches them).

- ``ux_sessions_running_cell``: a partial unique index on ``sessions.cell_name`` where
  ``outcome = 'running'``. Before it is made, running rows that a newer running row of the
  same cell overtook (left by killed processes: nothing enforced one before) are marked
  ``interrupted``, so the index can be built on any existing database.
- ``file_blobs``: ``(file_id, data)``, the bytes of a file row.
- ``iterations.step`` becomes Text: a step such as "interrupted (executing)" is longer than
  its 20 characters, which SQLite never enforced and PostgreSQL refuses.

Revision ID: 0008
Revises: 0003
"""
from __future__ import annotations

from alembic import op
import sqlalchemy as sa

revision = '0008'
down_revision = '0003'
branch_labels = None
depends_on = None


def upgrade() -> None:
    op.execute("UPDATE sessions SET outcome = 'interrupted', "
               "stop_reason = COALESCE(stop_reason, 'interrupted: overtaken by a newer running session of the cell') "
               "WHERE outcome = 'running' AND id < (SELECT MAX(s2.id) FROM sessions s2 "
               "WHERE s2.cell_name = sessions.cell_name AND s2.outcome = 'running')")
    op.create_index('ux_sessions_running_cell', 'sessions', ['cell_name'], unique=True,
                    sqlite_where=sa.text("outcome = 'running'"), postgresql_where=sa.text("outcome = 'running'"))
    op.create_table('file_blobs',
                    sa.Column('file_id', sa.Integer(), nullable=False),
                    sa.Column('data', sa.LargeBinary(), nullable=False),
                    sa.ForeignKeyConstraint(['file_id'], ['files.id'], name=op.f('fk_file_blobs_file_id_files'), ondelete='CASCADE'),
                    sa.PrimaryKeyConstraint('file_id', name=op.f('pk_file_blobs')))
    with op.batch_alter_table('iterations', schema=None) as batch_op:
        batch_op.alter_column('step', existing_type=sa.String(length=20), type_=sa.Text(), existing_nullable=False)


def downgrade() -> None:
    with op.batch_alter_table('iterations', schema=None) as batch_op:
        batch_op.alter_column('step', existing_type=sa.Text(), type_=sa.String(length=20), existing_nullable=False)
    op.drop_table('file_blobs')
    op.drop_index('ux_sessions_running_cell', table_name='sessions')
