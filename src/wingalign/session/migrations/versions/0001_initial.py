"""The initial schema: every table of the session records.

sessions, iterations, measurements, points, fits, plans, executions, commands,
state_changes, files, and for the station users and events. Times are stored
naive UTC (the models read them back timezone-aware). Frozen: a change of the schema is
a new migration, never an edit of this one.

Revision ID: 0001
Revises: (none)
Create Date: 2026-12-16 03:01:26.896663
"""
from __future__ import annotations

from alembic import op
import sqlalchemy as sa


revision = '0001'
down_revision = None
branch_labels = None
depends_on = None


def upgrade() -> None:
    op.create_table('sessions',
    sa.Column('id', sa.Integer(), nullable=False),
    sa.Column('cell_name', sa.String(length=200), nullable=False),
    sa.Column('cell_source', sa.Text(), nullable=True),
    sa.Column('cell_text', sa.Text(), nullable=False),
    sa.Column('cell_sha256', sa.String(length=64), nullable=False),
    sa.Column('software_version', sa.String(length=40), nullable=False),
    sa.Column('operator', sa.String(length=200), nullable=False),
    sa.Column('started_at', sa.DateTime(), nullable=False),
    sa.Column('ended_at', sa.DateTime(), nullable=True),
    sa.Column('outcome', sa.String(length=20), nullable=False),
    sa.Column('stop_reason', sa.Text(), nullable=True),
    sa.Column('exit_code', sa.Integer(), nullable=True),
    sa.Column('last_step', sa.Text(), nullable=True),
    sa.Column('target', sa.JSON(), nullable=False),
    sa.Column('tolerance', sa.JSON(), nullable=False),
    sa.Column('max_iterations', sa.Integer(), nullable=False),
    sa.Column('nominal', sa.JSON(), nullable=False),
    sa.Column('tracker', sa.Text(), nullable=False),
    sa.Column('controller', sa.Text(), nullable=False),
    sa.Column('settings', sa.JSON(), nullable=False),
    sa.Column('owner_pid', sa.Integer(), nullable=True),
    sa.Column('owner_host', sa.String(length=255), nullable=True),
    sa.Column('resumed_count', sa.Integer(), nullable=False),
    sa.CheckConstraint("outcome IN ('running', 'in_tolerance', 'not_reached', 'stopped', 'interrupted')", name=op.f('ck_sessions_outcome')),
    sa.PrimaryKeyConstraint('id', name=op.f('pk_sessions'))
    )
    with op.batch_alter_table('sessions', schema=None) as batch_op:
        batch_op.create_index(batch_op.f('ix_sessions_outcome'), ['outcome'], unique=False)

    op.create_table('users',
    sa.Column('id', sa.Integer(), nullable=False),
    sa.Column('name', sa.String(length=200), nullable=False),
    sa.Column('role', sa.String(length=20), nullable=False),
    sa.Column('password_hash', sa.Text(), nullable=False),
    sa.Column('created_at', sa.DateTime(), nullable=False),
    sa.CheckConstraint("role IN ('viewer', 'operator', 'engineer', 'admin')", name=op.f('ck_users_role')),
    sa.PrimaryKeyConstraint('id', name=op.f('pk_users'))
    )
    # names are unique ignoring case
    op.create_index('ix_users_name_lower', 'users', [sa.text('lower(name)')], unique=True)
    op.create_table('events',
    sa.Column('id', sa.Integer(), nullable=False),
    sa.Column('at', sa.DateTime(), nullable=False),
    sa.Column('actor', sa.String(length=200), nullable=False),
    sa.Column('kind', sa.String(length=40), nullable=False),
    sa.Column('session_id', sa.Integer(), nullable=True),
    sa.Column('detail', sa.JSON(), nullable=False),
    sa.ForeignKeyConstraint(['session_id'], ['sessions.id'], name=op.f('fk_events_session_id_sessions'), ondelete='SET NULL'),
    sa.PrimaryKeyConstraint('id', name=op.f('pk_events'))
    )
    with op.batch_alter_table('events', schema=None) as batch_op:
        batch_op.create_index(batch_op.f('ix_events_at'), ['at'], unique=False)
        batch_op.create_index(batch_op.f('ix_events_kind'), ['kind'], unique=False)
        batch_op.create_index(batch_op.f('ix_events_session_id'), ['session_id'], unique=False)

    op.create_table('files',
    sa.Column('id', sa.Integer(), nullable=False),
    sa.Column('session_id', sa.Integer(), nullable=True),
    sa.Column('kind', sa.String(length=40), nullable=False),
    sa.Column('path', sa.Text(), nullable=False),
    sa.Column('sha256', sa.String(length=64), nullable=False),
    sa.Column('size', sa.Integer(), nullable=False),
    sa.Column('created_at', sa.DateTime(), nullable=False),
    sa.ForeignKeyConstraint(['session_id'], ['sessions.id'], name=op.f('fk_files_session_id_sessions'), ondelete='CASCADE'),
    sa.PrimaryKeyConstraint('id', name=op.f('pk_files'))
    )
    with op.batch_alter_table('files', schema=None) as batch_op:
        batch_op.create_index(batch_op.f('ix_files_session_id'), ['session_id'], unique=False)

    op.create_table('iterations',
    sa.Column('id', sa.Integer(), nullable=False),
    sa.Column('session_id', sa.Integer(), nullable=False),
    sa.Column('number', sa.Integer(), nullable=False),
    sa.Column('started_at', sa.DateTime(), nullable=False),
    sa.Column('ended_at', sa.DateTime(), nullable=True),
    sa.Column('step', sa.String(length=20), nullable=False),
    sa.Column('joint_before', sa.JSON(), nullable=True),
    sa.Column('deviation_max', sa.Float(), nullable=True),
    sa.Column('angle_deviation', sa.Float(), nullable=True),
    sa.Column('in_tolerance', sa.Boolean(), nullable=True),
    sa.Column('confidence', sa.Float(), nullable=True),
    sa.ForeignKeyConstraint(['session_id'], ['sessions.id'], name=op.f('fk_iterations_session_id_sessions'), ondelete='CASCADE'),
    sa.PrimaryKeyConstraint('id', name=op.f('pk_iterations'))
    )
    with op.batch_alter_table('iterations', schema=None) as batch_op:
        batch_op.create_index('ix_iterations_session_number', ['session_id', 'number'], unique=True)

    op.create_table('measurements',
    sa.Column('id', sa.Integer(), nullable=False),
    sa.Column('iteration_id', sa.Integer(), nullable=False),
    sa.Column('at', sa.DateTime(), nullable=False),
    sa.Column('source', sa.Text(), nullable=False),
    sa.Column('instrument', sa.Text(), nullable=True),
    sa.Column('station', sa.JSON(), nullable=True),
    sa.Column('temperature', sa.Float(), nullable=True),
    sa.Column('pressure', sa.Float(), nullable=True),
    sa.Column('unit', sa.String(length=20), nullable=False),
    sa.Column('raw_sha256', sa.String(length=64), nullable=True),
    sa.Column('raw_file_id', sa.Integer(), nullable=True),
    sa.ForeignKeyConstraint(['iteration_id'], ['iterations.id'], name=op.f('fk_measurements_iteration_id_iterations'), ondelete='CASCADE'),
    sa.ForeignKeyConstraint(['raw_file_id'], ['files.id'], name=op.f('fk_measurements_raw_file_id_files')),
    sa.PrimaryKeyConstraint('id', name=op.f('pk_measurements'))
    )
    with op.batch_alter_table('measurements', schema=None) as batch_op:
        batch_op.create_index(batch_op.f('ix_measurements_iteration_id'), ['iteration_id'], unique=False)

    op.create_table('fits',
    sa.Column('id', sa.Integer(), nullable=False),
    sa.Column('iteration_id', sa.Integer(), nullable=False),
    sa.Column('measurement_id', sa.Integer(), nullable=False),
    sa.Column('at', sa.DateTime(), nullable=False),
    sa.Column('posture', sa.JSON(), nullable=False),
    sa.Column('covariance', sa.JSON(), nullable=False),
    sa.Column('residuals', sa.JSON(), nullable=False),
    sa.Column('rejected', sa.JSON(), nullable=False),
    sa.Column('flagged', sa.JSON(), nullable=False),
    sa.Column('lock', sa.JSON(), nullable=False),
    sa.Column('rms', sa.Float(), nullable=False),
    sa.Column('deviations', sa.JSON(), nullable=False),
    sa.Column('deviation_max', sa.Float(), nullable=False),
    sa.Column('angle_deviation', sa.Float(), nullable=False),
    sa.Column('in_tolerance', sa.Boolean(), nullable=False),
    sa.Column('confidence', sa.Float(), nullable=False),
    sa.Column('detail', sa.JSON(), nullable=False),
    sa.ForeignKeyConstraint(['iteration_id'], ['iterations.id'], name=op.f('fk_fits_iteration_id_iterations'), ondelete='CASCADE'),
    sa.ForeignKeyConstraint(['measurement_id'], ['measurements.id'], name=op.f('fk_fits_measurement_id_measurements'), ondelete='CASCADE'),
    sa.PrimaryKeyConstraint('id', name=op.f('pk_fits'))
    )
    with op.batch_alter_table('fits', schema=None) as batch_op:
        batch_op.create_index(batch_op.f('ix_fits_iteration_id'), ['iteration_id'], unique=False)
        batch_op.create_index(batch_op.f('ix_fits_measurement_id'), ['measurement_id'], unique=False)

    op.create_table('points',
    sa.Column('id', sa.Integer(), nullable=False),
    sa.Column('measurement_id', sa.Integer(), nullable=False),
    sa.Column('name', sa.String(length=200), nullable=False),
    sa.Column('x', sa.Float(), nullable=False),
    sa.Column('y', sa.Float(), nullable=False),
    sa.Column('z', sa.Float(), nullable=False),
    sa.Column('sx', sa.Float(), nullable=True),
    sa.Column('sy', sa.Float(), nullable=True),
    sa.Column('sz', sa.Float(), nullable=True),
    sa.ForeignKeyConstraint(['measurement_id'], ['measurements.id'], name=op.f('fk_points_measurement_id_measurements'), ondelete='CASCADE'),
    sa.PrimaryKeyConstraint('id', name=op.f('pk_points'))
    )
    with op.batch_alter_table('points', schema=None) as batch_op:
        batch_op.create_index(batch_op.f('ix_points_measurement_id'), ['measurement_id'], unique=False)

    op.create_table('plans',
    sa.Column('id', sa.Integer(), nullable=False),
    sa.Column('iteration_id', sa.Integer(), nullable=False),
    sa.Column('fit_id', sa.Integer(), nullable=True),
    sa.Column('at', sa.DateTime(), nullable=False),
    sa.Column('start', sa.JSON(), nullable=False),
    sa.Column('target', sa.JSON(), nullable=False),
    sa.Column('parameters', sa.JSON(), nullable=False),
    sa.Column('plan_hash', sa.String(length=64), nullable=False),
    sa.Column('verdict', sa.String(length=10), nullable=False),
    sa.Column('violations', sa.JSON(), nullable=False),
    sa.Column('check', sa.JSON(), nullable=False),
    sa.Column('approved_by', sa.String(length=200), nullable=True),
    sa.Column('approved_at', sa.DateTime(), nullable=True),
    sa.ForeignKeyConstraint(['fit_id'], ['fits.id'], name=op.f('fk_plans_fit_id_fits')),
    sa.ForeignKeyConstraint(['iteration_id'], ['iterations.id'], name=op.f('fk_plans_iteration_id_iterations'), ondelete='CASCADE'),
    sa.PrimaryKeyConstraint('id', name=op.f('pk_plans'))
    )
    with op.batch_alter_table('plans', schema=None) as batch_op:
        batch_op.create_index(batch_op.f('ix_plans_iteration_id'), ['iteration_id'], unique=False)

    op.create_table('executions',
    sa.Column('id', sa.Integer(), nullable=False),
    sa.Column('iteration_id', sa.Integer(), nullable=False),
    sa.Column('plan_id', sa.Integer(), nullable=False),
    sa.Column('started_at', sa.DateTime(), nullable=False),
    sa.Column('ended_at', sa.DateTime(), nullable=True),
    sa.Column('controller', sa.Text(), nullable=False),
    sa.Column('approved_by', sa.String(length=200), nullable=True),
    sa.Column('completed', sa.Boolean(), nullable=True),
    sa.Column('state', sa.String(length=40), nullable=True),
    sa.Column('stop_reason', sa.Text(), nullable=True),
    sa.Column('stopped_at', sa.Float(), nullable=True),
    sa.Column('link_lost_at', sa.Float(), nullable=True),
    sa.Column('max_following_error', sa.Float(), nullable=True),
    sa.Column('peak_internal_force', sa.Float(), nullable=True),
    sa.Column('min_cup_margin', sa.Float(), nullable=True),
    sa.Column('final_joint', sa.JSON(), nullable=True),
    sa.Column('detail', sa.JSON(), nullable=False),
    sa.Column('feedback_file_id', sa.Integer(), nullable=True),
    sa.ForeignKeyConstraint(['feedback_file_id'], ['files.id'], name=op.f('fk_executions_feedback_file_id_files')),
    sa.ForeignKeyConstraint(['iteration_id'], ['iterations.id'], name=op.f('fk_executions_iteration_id_iterations'), ondelete='CASCADE'),
    sa.ForeignKeyConstraint(['plan_id'], ['plans.id'], name=op.f('fk_executions_plan_id_plans'), ondelete='CASCADE'),
    sa.PrimaryKeyConstraint('id', name=op.f('pk_executions'))
    )
    with op.batch_alter_table('executions', schema=None) as batch_op:
        batch_op.create_index(batch_op.f('ix_executions_iteration_id'), ['iteration_id'], unique=False)
        batch_op.create_index(batch_op.f('ix_executions_plan_id'), ['plan_id'], unique=False)

    op.create_table('commands',
    sa.Column('id', sa.Integer(), nullable=False),
    sa.Column('execution_id', sa.Integer(), nullable=False),
    sa.Column('seq', sa.Integer(), nullable=False),
    sa.Column('wall_time', sa.DateTime(), nullable=True),
    sa.Column('controller_time', sa.Float(), nullable=True),
    sa.Column('name', sa.String(length=100), nullable=False),
    sa.Column('arguments', sa.JSON(), nullable=False),
    sa.ForeignKeyConstraint(['execution_id'], ['executions.id'], name=op.f('fk_commands_execution_id_executions'), ondelete='CASCADE'),
    sa.PrimaryKeyConstraint('id', name=op.f('pk_commands'))
    )
    with op.batch_alter_table('commands', schema=None) as batch_op:
        batch_op.create_index(batch_op.f('ix_commands_execution_id'), ['execution_id'], unique=False)

    op.create_table('state_changes',
    sa.Column('id', sa.Integer(), nullable=False),
    sa.Column('execution_id', sa.Integer(), nullable=False),
    sa.Column('seq', sa.Integer(), nullable=False),
    sa.Column('wall_time', sa.DateTime(), nullable=True),
    sa.Column('controller_time', sa.Float(), nullable=True),
    sa.Column('from_state', sa.String(length=40), nullable=True),
    sa.Column('to_state', sa.String(length=40), nullable=False),
    sa.Column('reason', sa.Text(), nullable=True),
    sa.ForeignKeyConstraint(['execution_id'], ['executions.id'], name=op.f('fk_state_changes_execution_id_executions'), ondelete='CASCADE'),
    sa.PrimaryKeyConstraint('id', name=op.f('pk_state_changes'))
    )
    with op.batch_alter_table('state_changes', schema=None) as batch_op:
        batch_op.create_index(batch_op.f('ix_state_changes_execution_id'), ['execution_id'], unique=False)



def downgrade() -> None:
    with op.batch_alter_table('state_changes', schema=None) as batch_op:
        batch_op.drop_index(batch_op.f('ix_state_changes_execution_id'))

    op.drop_table('state_changes')
    with op.batch_alter_table('commands', schema=None) as batch_op:
        batch_op.drop_index(batch_op.f('ix_commands_execution_id'))

    op.drop_table('commands')
    with op.batch_alter_table('executions', schema=None) as batch_op:
        batch_op.drop_index(batch_op.f('ix_executions_plan_id'))
        batch_op.drop_index(batch_op.f('ix_executions_iteration_id'))

    op.drop_table('executions')
    with op.batch_alter_table('plans', schema=None) as batch_op:
        batch_op.drop_index(batch_op.f('ix_plans_iteration_id'))

    op.drop_table('plans')
    with op.batch_alter_table('points', schema=None) as batch_op:
        batch_op.drop_index(batch_op.f('ix_points_measurement_id'))

    op.drop_table('points')
    with op.batch_alter_table('fits', schema=None) as batch_op:
        batch_op.drop_index(batch_op.f('ix_fits_measurement_id'))
        batch_op.drop_index(batch_op.f('ix_fits_iteration_id'))

    op.drop_table('fits')
    with op.batch_alter_table('measurements', schema=None) as batch_op:
        batch_op.drop_index(batch_op.f('ix_measurements_iteration_id'))

    op.drop_table('measurements')
    with op.batch_alter_table('iterations', schema=None) as batch_op:
        batch_op.drop_index('ix_iterations_session_number')

    op.drop_table('iterations')
    with op.batch_alter_table('files', schema=None) as batch_op:
        batch_op.drop_index(batch_op.f('ix_files_session_id'))

    op.drop_table('files')
    with op.batch_alter_table('events', schema=None) as batch_op:
        batch_op.drop_index(batch_op.f('ix_events_session_id'))
        batch_op.drop_index(batch_op.f('ix_events_kind'))
        batch_op.drop_index(batch_op.f('ix_events_at'))

    op.drop_table('events')
    op.drop_index('ix_users_name_lower', table_name='users')
    op.drop_table('users')
    with op.batch_alter_table('sessions', schema=None) as batch_op:
        batch_op.drop_index(batch_op.f('ix_sessions_outcome'))

    op.drop_table('sessions')
