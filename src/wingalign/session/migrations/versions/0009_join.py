"""The part the wing joins: its fit at each measurement and the key characteristics judged
(issue 25: align to the mating part).

Revision ID: 0009
Revises: 0008
"""
from __future__ import annotations

from alembic import op
import sqlalchemy as sa

revision = '0009'
down_revision = '0008'
branch_labels = None
depends_on = None


def upgrade() -> None:
    op.create_table('mating_fits',
    sa.Column('id', sa.Integer(), nullable=False),
    sa.Column('iteration_id', sa.Integer(), nullable=False),
    sa.Column('measurement_id', sa.Integer(), nullable=False),
    sa.Column('fit_id', sa.Integer(), nullable=True),
    sa.Column('at', sa.DateTime(), nullable=False),
    sa.Column('name', sa.String(length=200), nullable=False),
    sa.Column('posture', sa.JSON(), nullable=False),
    sa.Column('covariance', sa.JSON(), nullable=False),
    sa.Column('residuals', sa.JSON(), nullable=False),
    sa.Column('rejected', sa.JSON(), nullable=False),
    sa.Column('rms', sa.Float(), nullable=False),
    sa.Column('target', sa.JSON(), nullable=False),
    sa.Column('method', sa.String(length=20), nullable=False),
    sa.Column('objective', sa.Float(), nullable=False),
    sa.Column('moved', sa.JSON(), nullable=True),
    sa.Column('detail', sa.JSON(), nullable=False),
    sa.ForeignKeyConstraint(['fit_id'], ['fits.id'], name=op.f('fk_mating_fits_fit_id_fits')),
    sa.ForeignKeyConstraint(['iteration_id'], ['iterations.id'], name=op.f('fk_mating_fits_iteration_id_iterations'), ondelete='CASCADE'),
    sa.ForeignKeyConstraint(['measurement_id'], ['measurements.id'], name=op.f('fk_mating_fits_measurement_id_measurements'), ondelete='CASCADE'),
    sa.PrimaryKeyConstraint('id', name=op.f('pk_mating_fits'))
    )
    with op.batch_alter_table('mating_fits', schema=None) as batch_op:
        batch_op.create_index(batch_op.f('ix_mating_fits_iteration_id'), ['iteration_id'], unique=False)
        batch_op.create_index(batch_op.f('ix_mating_fits_measurement_id'), ['measurement_id'], unique=False)
    op.create_table('key_characteristics',
    sa.Column('id', sa.Integer(), nullable=False),
    sa.Column('mating_fit_id', sa.Integer(), nullable=False),
    sa.Column('name', sa.String(length=200), nullable=False),
    sa.Column('deviation', sa.JSON(), nullable=False),
    sa.Column('zone', sa.JSON(), nullable=False),
    sa.Column('sigma', sa.JSON(), nullable=False),
    sa.Column('normalised', sa.Float(), nullable=False),
    sa.Column('in_zone', sa.Boolean(), nullable=False),
    sa.Column('confidence', sa.Float(), nullable=False),
    sa.ForeignKeyConstraint(['mating_fit_id'], ['mating_fits.id'], name=op.f('fk_key_characteristics_mating_fit_id_mating_fits'), ondelete='CASCADE'),
    sa.PrimaryKeyConstraint('id', name=op.f('pk_key_characteristics'))
    )
    with op.batch_alter_table('key_characteristics', schema=None) as batch_op:
        batch_op.create_index(batch_op.f('ix_key_characteristics_mating_fit_id'), ['mating_fit_id'], unique=False)


def downgrade() -> None:
    with op.batch_alter_table('key_characteristics', schema=None) as batch_op:
        batch_op.drop_index(batch_op.f('ix_key_characteristics_mating_fit_id'))
    op.drop_table('key_characteristics')
    with op.batch_alter_table('mating_fits', schema=None) as batch_op:
        batch_op.drop_index(batch_op.f('ix_mating_fits_measurement_id'))
        batch_op.drop_index(batch_op.f('ix_mating_fits_iteration_id'))
    op.drop_table('mating_fits')
