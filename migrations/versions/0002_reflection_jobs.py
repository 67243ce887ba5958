"""Reflection jobs.

Revision ID: 0002
Revises: 0001
Create Date: 2026-12-14
"""
import sqlalchemy as sa
from alembic import op

revision = "0002"
down_revision = "0001"
branch_labels = None
depends_on = None


def upgrade() -> None:
    op.create_table(
        "reflection_jobs",
        sa.Column("id", sa.String(40), primary_key=True),
        sa.Column("event_key", sa.String(512), nullable=False, unique=True),
        sa.Column("run_id", sa.String(64), nullable=False, server_default=""),
        sa.Column("case", sa.String(512), nullable=False, server_default=""),
        sa.Column("status", sa.String(16), nullable=False, server_default="queued"),
        sa.Column("attempts", sa.Integer(), nullable=False, server_default="0"),
        sa.Column("error", sa.Text(), nullable=True),
        sa.Column("result", sa.JSON(), nullable=True),
        sa.Column("event", sa.JSON(), nullable=False),
        sa.Column("created_at", sa.DateTime(timezone=True), nullable=False),
        sa.Column("updated_at", sa.DateTime(timezone=True), nullable=False),
    )
    op.create_index("ix_reflection_jobs_run_id", "reflection_jobs", ["run_id"])
    op.create_index("ix_reflection_jobs_status", "reflection_jobs", ["status"])


def downgrade() -> None:
    op.drop_table("reflection_jobs")
