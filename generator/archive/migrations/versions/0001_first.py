"""The first archive schema: blobs, calibrations, parameters, raw files, documents.

Revision ID: 0001
Revises:
"""

from __future__ import annotations

import sqlalchemy as sa
from alembic import op

revision = "0001"
down_revision = None
branch_labels = None
depends_on = None


def upgrade() -> None:
    op.create_table(
        "blob",
        sa.Column("id", sa.Integer(), primary_key=True),
        sa.Column("sha256", sa.String(64), nullable=False),
        sa.Column("size", sa.Integer(), nullable=False),
        sa.Column("data", sa.LargeBinary(), nullable=False),
    )
    op.create_index("ix_blob_sha256", "blob", ["sha256"])
    op.create_table(
        "calibration",
        sa.Column("id", sa.Integer(), primary_key=True),
        sa.Column("results_blob_id", sa.Integer(), sa.ForeignKey("blob.id"), nullable=False),
        sa.Column("results_sha256", sa.String(64), nullable=False, unique=True),
        sa.Column("device_type", sa.String(200), nullable=False),
        sa.Column("device_id", sa.String(200), nullable=False),
        sa.Column("model", sa.String(200), nullable=False),
        sa.Column("serial", sa.String(200), nullable=False),
        sa.Column("test_date", sa.Date(), nullable=False),
        sa.Column("issue_date", sa.Date(), nullable=True),
        sa.Column("stand", sa.String(200), nullable=False),
        sa.Column("operator", sa.String(200), nullable=False),
        sa.Column("passed", sa.Boolean(), nullable=False),
        sa.Column("service_sha256", sa.String(64), nullable=False),
        sa.Column("model_hash", sa.String(64), nullable=False),
        sa.Column("tool_version", sa.String(50), nullable=False),
        sa.Column("interval_days", sa.Integer(), nullable=True),
        sa.Column("recorded_at", sa.DateTime(), nullable=False),
    )
    op.create_index("ix_calibration_serial_date", "calibration", ["serial", "test_date"])
    op.create_index("ix_calibration_type_date", "calibration", ["device_type", "test_date"])
    op.create_table(
        "parameter",
        sa.Column("id", sa.Integer(), primary_key=True),
        sa.Column("calibration_id", sa.Integer(), sa.ForeignKey("calibration.id"), nullable=False),
        sa.Column("channel", sa.String(100), nullable=False),
        sa.Column("name", sa.String(100), nullable=False),
        sa.Column("value", sa.Float(), nullable=False),
        sa.Column("sigma", sa.Float(), nullable=False),
        sa.Column("unit", sa.String(50), nullable=False),
        sa.Column("nominal", sa.Float(), nullable=False),
        sa.Column("tolerance", sa.Float(), nullable=True),
        sa.Column("passed", sa.Boolean(), nullable=True),
    )
    op.create_index("ix_parameter_calibration_id", "parameter", ["calibration_id"])
    op.create_table(
        "raw_file",
        sa.Column("id", sa.Integer(), primary_key=True),
        sa.Column("calibration_id", sa.Integer(), sa.ForeignKey("calibration.id"), nullable=False),
        sa.Column("path", sa.Text(), nullable=False),
        sa.Column("sha256", sa.String(64), nullable=False),
        sa.Column("blob_id", sa.Integer(), sa.ForeignKey("blob.id"), nullable=True),
    )
    op.create_index("ix_raw_file_calibration_id", "raw_file", ["calibration_id"])
    op.create_table(
        "document",
        sa.Column("id", sa.Integer(), primary_key=True),
        sa.Column("calibration_id", sa.Integer(), sa.ForeignKey("calibration.id"), nullable=False),
        sa.Column("kind", sa.String(20), nullable=False),
        sa.Column("name", sa.Text(), nullable=False),
        sa.Column("blob_id", sa.Integer(), sa.ForeignKey("blob.id"), nullable=False),
        sa.Column("sha256", sa.String(64), nullable=False),
        sa.Column(
            "supersedes_id", sa.Integer(), sa.ForeignKey("document.id"), nullable=True, unique=True
        ),
        sa.Column("recorded_at", sa.DateTime(), nullable=False),
    )
    op.create_index("ix_document_calibration_id", "document", ["calibration_id"])


def downgrade() -> None:
    for table in ("document", "raw_file", "parameter", "calibration", "blob"):
        op.drop_table(table)
