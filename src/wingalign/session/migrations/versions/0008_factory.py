"""The factory (issue 24): one cell is held by at most one session, and the bytes of the
referenced files may live inside the database (PostgreSQL: every station reaches them).

- ``sessions.cell_hold``: the cell's name while the session's process holds the cell
  (``wingalign align``, from its start to its end), null otherwise; a unique index on it
  (nulls never collide, on SQLite and PostgreSQL alike): a second session holding a cell
  cannot be committed. Existing rows hold nothing (null).
- ``file_blobs``: ``(file_id, data)``, the bytes of a file row.
- ``iterations.step`` becomes Text: a step such as "interrupted (executing)" is longer than
  its 20 characters, which SQLite never enforced and PostgreSQL refuses.

Revision ID: 0008
Revises: 0005
"""
from __future__ import annotations

from alembic import op
import sqlalchemy as sa

revision = '0008'
down_revision = '0005'
branch_labels = None
depends_on = None


def upgrade() -> None:
    with op.batch_alter_table('sessions', schema=None) as batch_op:
        batch_op.add_column(sa.Column('cell_hold', sa.String(length=200), nullable=True))
        batch_op.create_index('ux_sessions_cell_hold', ['cell_hold'], unique=True)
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
    with op.batch_alter_table('sessions', schema=None) as batch_op:
        batch_op.drop_index('ux_sessions_cell_hold')
        batch_op.drop_column('cell_hold')
