"""The memory bank: samples and bank metadata.

Revision ID: 0001
Revises:
Create Date: 2026-12-14
"""
import sqlalchemy as sa
from alembic import op

revision = "0001"
down_revision = None
branch_labels = None
depends_on = None


def upgrade() -> None:
    op.create_table(
        "memory_samples",
        sa.Column("id", sa.Integer(), primary_key=True, autoincrement=True),
        sa.Column("created_at", sa.DateTime(timezone=True), nullable=False),
        sa.Column("source", sa.String(16), nullable=False),
        sa.Column("town", sa.String(128), nullable=False, server_default=""),
        sa.Column("case", sa.String(512), nullable=False, server_default=""),
        sa.Column("run_id", sa.String(64), nullable=False, server_default=""),
        sa.Column("sim_time", sa.Float(), nullable=False, server_default="0"),
        sa.Column("scene_text", sa.Text(), nullable=False),
        sa.Column("scene", sa.JSON(), nullable=True),
        sa.Column("caption", sa.Text(), nullable=False),
        sa.Column("reasoning", sa.Text(), nullable=False),
        sa.Column("decision", sa.String(8), nullable=False),
        sa.Column("ego", sa.JSON(), nullable=True),
        sa.Column("prompt_id", sa.String(64), nullable=True),
        sa.Column("model", sa.String(128), nullable=True),
        sa.Column("route_ds", sa.Float(), nullable=True),
        sa.Column("withdrawn", sa.Boolean(), nullable=False, server_default=sa.false()),
        sa.Column("corrects_id", sa.Integer(), nullable=True),
        sa.Column("corrects_time", sa.Float(), nullable=True),
        sa.Column("job_id", sa.String(64), nullable=True),
        sa.Column("event", sa.JSON(), nullable=True),
        sa.Column("dedup_key", sa.String(256), nullable=True, unique=True),
        sa.Column("embedding", sa.LargeBinary(), nullable=False),
        sa.Column("encoder", sa.String(128), nullable=False),
        sa.Column("dim", sa.Integer(), nullable=False),
    )
    for col in ("created_at", "source", "town", "run_id", "decision", "withdrawn"):
        op.create_index(f"ix_memory_samples_{col}", "memory_samples", [col])
    op.create_index("ix_memory_samples_active_town", "memory_samples", ["withdrawn", "town"])
    op.create_table(
        "bank_meta",
        sa.Column("key", sa.String(64), primary_key=True),
        sa.Column("value", sa.Text(), nullable=False),
    )


def downgrade() -> None:
    op.drop_table("bank_meta")
    op.drop_table("memory_samples")
