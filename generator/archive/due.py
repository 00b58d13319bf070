"""Which units fall due for recalibration: the newest calibration of each unit,
due at its test date + its interval (the interval recorded at `archive add`,
else the archive default DEFAULT_INTERVAL_DAYS = 365 days; the service file has
no interval setting yet)."""

from __future__ import annotations

import datetime as dt
from dataclasses import dataclass

from strapcal.archive.records import CalibrationRecord


@dataclass(frozen=True)
class DueUnit:
    """A unit whose calibration falls due; `days_left` < 0: overdue by that many days."""

    device_type: str
    serial: str
    calibration_id: int
    test_date: dt.date
    due_date: dt.date
    days_left: int


def due_units(latest: list[CalibrationRecord], on: dt.date, within_days: int) -> list[DueUnit]:
    """Units (one newest record each in `latest`) due on or before `on` + `within_days`,
    soonest first."""
    limit = on + dt.timedelta(days=within_days)
    out = [
        DueUnit(r.device_type, r.serial, r.id, r.test_date, r.due_date, (r.due_date - on).days)
        for r in latest
        if r.due_date <= limit
    ]
    return sorted(out, key=lambda u: (u.due_date, u.device_type, u.serial))
