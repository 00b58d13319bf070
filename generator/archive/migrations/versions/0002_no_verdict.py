"""A calibration without any tolerance has no verdict: calibration.passed may be NULL.

Results files now store "no verdict" (the verdict's `passed` absent) where no
parameter has a tolerance; files written before said passed="true" there, and
their readers take that as no verdict (strapcal.results.rule). The archive follows:
the column becomes nullable, and every calibration already archived none of whose
parameter rows has a tolerance gets NULL, so `archive verify` still matches the
results file it was indexed from. Downgrade writes the old flag back (true).

Revision ID: 0002
Revises: 0001
"""

from __future__ import annotations

import sqlalchemy as sa
from alembic import op

revision = "0002"
down_revision = "0001"
branch_labels = None
depends_on = None

# Calibrations with no toleranced parameter row (ids of the calibration table).
_UNDECIDED = "id NOT IN (SELECT DISTINCT calibration_id FROM parameter WHERE tolerance IS NOT NULL)"


def _rebuild(nullable: bool) -> None:
    """Change the column's NULL constraint. SQLite rebuilds the table (copy, drop,
    rename); its rows are referenced by parameter, raw_file and document, so the
    archive runs migrations with SQLite's foreign keys off and checks them all before
    it commits (strapcal.archive.engine.upgrade)."""
    with op.batch_alter_table("calibration") as batch:
        batch.alter_column("passed", existing_type=sa.Boolean(), nullable=nullable)


def upgrade() -> None:
    _rebuild(nullable=True)
    op.execute(f"UPDATE calibration SET passed = NULL WHERE {_UNDECIDED}")


def downgrade() -> None:
    op.execute("UPDATE calibration SET passed = TRUE WHERE passed IS NULL")
    _rebuild(nullable=False)
