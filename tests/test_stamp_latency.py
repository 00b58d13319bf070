"""A turning position's stamps off the rate's line beyond the share the printed σ was
shown to hold for (`strapcal.fit.stamp_latency`): accepted with a warning naming the
file, the position, the share of its stamps off and their mean lateness; latency inside
that share is not warned about, however late."""

from __future__ import annotations

from pathlib import Path

import pytest
from conftest import EXAMPLES
from strapcal.fit.channels import specs_from_service
from strapcal.fit.collect import collect
from strapcal.fit.stamp_latency import SHOWN_SHARE
from strapcal.readers import read_data
from test_stamp_bursts import BIB, _late, _plant


def _warnings(tmp_path: Path, rows: dict[int, int]) -> list[str]:
    raw = read_data(BIB, _plant(tmp_path, _late(rows)))
    collect(BIB, raw, specs_from_service(BIB), quiet=True)
    return [w for w in raw.warnings if "off the table angle's line" in w]


def test_a_fifth_of_a_turns_stamps_one_quantum_late_is_put_on_the_sample_grid(
    tmp_path: Path,
) -> None:
    """24 of D33's 120 stamps 1 ms late (20 % > SHOWN_SHARE): off the uniform grid, so
    the run's times are the device's sample grid (`strapcal.fit.sample_clock`), which
    the late stamps do not reach: no stamp is off the rate's line, none is warned, and
    D33's rate is the on-time one to the period's fit (these stamps once tilted it)."""
    assert SHOWN_SHARE < 0.2
    raw = read_data(BIB, _plant(tmp_path, _late({k: 1 for k in range(4, 120, 5)})))
    data = collect(BIB, raw, specs_from_service(BIB), quiet=True)
    assert data.clock is not None and not data.clock.kept
    assert [w for w in raw.warnings if "time stamp" in w] == []
    on_time = collect(
        BIB, read_data(BIB, EXAMPLES / "bib" / "data"), specs_from_service(BIB), quiet=True
    )
    rate, ref = data.realised_rate["D33"], on_time.realised_rate["D33"]
    assert abs(rate / ref - 1.0) < 3.0 * data.clock.relative_sigma + 1e-9


@pytest.mark.parametrize(
    "rows",
    [{20: 2, 60: 1, 100: 3}, {k: 9 for k in range(5, 120, 10)}, {k: 40 for k in (10, 30, 50)}],
)
def test_latency_inside_what_was_shown_is_not_warned(tmp_path: Path, rows) -> None:
    """A few stamps 1–3 ms late (screened), twelve 9 ms late (10 %, repaired), three
    40 ms late (repaired): inside the share shown, however late."""
    assert _warnings(tmp_path, rows) == []
