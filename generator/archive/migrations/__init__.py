"""Alembic migrations of the archive schema (one file per version in versions/)."""
