"""Alembic environment: migrations run on the connection the archive hands over
(`config.attributes["connection"]`), inside its transaction; no alembic.ini."""

from __future__ import annotations

from alembic import context
from strapcal.archive.models import Base

if context.is_offline_mode():
    raise SystemExit("strapcal's archive migrations run online only")

context.configure(
    connection=context.config.attributes["connection"],
    target_metadata=Base.metadata,
    render_as_batch=True,  # SQLite alters tables by copy
    compare_type=True,
)
with context.begin_transaction():
    context.run_migrations()
