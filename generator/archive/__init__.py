"""The calibration archive: every unit's calibrations, certificates and DCCs.

    import strapcal.archive
    with strapcal.archive.open("lab.sqlite") as archive:   # or "postgresql://…"
        archive.add("run/results.xml", certificate="run/certificate.pdf")
        in_force = archive.find("0001", datetime.date(2027, 3, 1))
        every = archive.history("0001")

SQLite by default (a file, WAL mode), PostgreSQL by URL; the schema is made and
upgraded by the Alembic migrations shipped in `strapcal.archive.migrations`.
"""

from strapcal.archive.records import (
    COVERAGE_K,
    DEFAULT_INTERVAL_DAYS,
    AddOutcome,
    CalibrationRecord,
    DocumentRecord,
    ParameterRecord,
)
from strapcal.archive.store import Archive
from strapcal.archive.store import open_archive as open

__all__ = [
    "COVERAGE_K",
    "DEFAULT_INTERVAL_DAYS",
    "AddOutcome",
    "Archive",
    "CalibrationRecord",
    "DocumentRecord",
    "ParameterRecord",
    "open",
]
