"""The signing time: the system clock in UTC, at the moment of signing.

A signature's time is a claim of the signer's system; it is never taken from
the caller or from the document. Tests pin it with the test-only variable
STRAPCAL_TEST_SIGNING_TIME (ISO 8601) to get reproducible signed bytes; the
command line has no way to set it.
"""

from __future__ import annotations

import datetime as dt
import os

from strapcal.errors import StrapcalError

TEST_CLOCK_ENV = "STRAPCAL_TEST_SIGNING_TIME"


def signing_clock() -> dt.datetime:
    """Now (UTC, whole seconds), or the test-only pinned time of STRAPCAL_TEST_SIGNING_TIME."""
    pinned = os.environ.get(TEST_CLOCK_ENV)
    if pinned:
        try:
            when = dt.datetime.fromisoformat(pinned)
        except ValueError:
            raise StrapcalError(TEST_CLOCK_ENV, "", f"not an ISO 8601 time: {pinned!r}") from None
        return when if when.tzinfo else when.replace(tzinfo=dt.UTC)
    # Whole seconds: CMS signingTime (UTCTime) carries no fraction.
    return dt.datetime.now(dt.UTC).replace(microsecond=0)
