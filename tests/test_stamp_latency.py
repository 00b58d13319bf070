"""A turning position's stamps off the rate's line beyond the share the printed σ was
shown to hold for (`strapcal.fit.stamp_latency`): accepted with a warning naming the
file, the position, the share of its stamps off and their mean lateness; latency inside
that share is not warned about, however late."""

from __future__ import annotations

from pathlib import Path

import pytest
from strapcal.fit.channels import specs_from_service
from strapcal.fit.collect import collect
from strapcal.fit.stamp_latency import SHOWN_SHARE
from strapcal.readers import read_data
from test_stamp_bursts import BIB, _late, _plant


def _warnings(tmp_path: Path, rows: dict[int, int]) -> list[str]:
    raw = read_data(BIB, _plant(tmp_path, _late(rows)))
    collect(BIB, raw, specs_from_service(BIB), quiet=True)
    return [w for w in raw.warnings if "off the table angle's line" in w]


def test_a_fifth_of_a_turns_stamps_one_quantum_late_is_warned(tmp_path: Path) -> None:
    """24 of D33's 120 stamps 1 ms late (under the repair's limit: screened off the
    rate's line), 20 % > SHOWN_SHARE."""
    assert SHOWN_SHARE < 0.2
    got = _warnings(tmp_path, {k: 1 for k in range(4, 120, 5)})
    assert len(got) == 1, got
    assert got[0].startswith(
        "bib_179.csv: position D33: 24 of 120 time stamps (20 %) are off the table "
        "angle's line, 1 ms on average: the printed σ was shown to hold"
    ), got[0]


@pytest.mark.parametrize(
    "rows",
    [{20: 2, 60: 1, 100: 3}, {k: 9 for k in range(5, 120, 10)}, {k: 40 for k in (10, 30, 50)}],
)
def test_latency_inside_what_was_shown_is_not_warned(tmp_path: Path, rows) -> None:
    """A few stamps 1–3 ms late (screened), twelve 9 ms late (10 %, repaired), three
    40 ms late (repaired): inside the share shown, however late."""
    assert _warnings(tmp_path, rows) == []
