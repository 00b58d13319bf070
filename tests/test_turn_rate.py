"""A turn's rate from its logged angle and time (`strapcal.fit.turn_rate`): the plain
least-squares slope on clean data, bit for bit; late stamps below the step check's
limit no longer tilt it (on bib they moved the gyro coefficients by up to 52σ), nor
the realised rate's ends (`stamp_latency.TurnLine`)."""

from __future__ import annotations

from pathlib import Path

import numpy as np
import pytest
from conftest import EXAMPLES
from strapcal.fit.channels import specs_from_service
from strapcal.fit.collect import collect
from strapcal.fit.turn_rate import _ls, turn_rate
from strapcal.readers import read_data
from test_stamp_bursts import BIB, _late, _plant

RATE = np.radians(30.0)  # rad/s
Q_T, Q_PSI = 1e-3, np.radians(1e-6)  # bib's ms stamps and µdeg angles


def _logged(late: np.ndarray, jitter: float = 0.0, seed: int = 3):
    rng = np.random.default_rng(seed)
    t = np.arange(120) / 10.0
    a = np.round(np.degrees(RATE * t) * 1e6) / 1e6 * np.pi / 180
    stamp = t + late + rng.uniform(-jitter, jitter, t.size)
    return np.round(stamp / Q_T) * Q_T, a


def test_clean_data_give_the_least_squares_slope_bit_for_bit() -> None:
    for jitter in (0.0, 0.4e-3):
        t, a = _logged(np.zeros(120), jitter)
        assert turn_rate(t, a, Q_PSI, Q_T) == _ls(t, a)


def test_late_stamps_below_the_step_limit_do_not_tilt_the_rate() -> None:
    rng = np.random.default_rng(7)
    late = np.where(rng.random(120) < 0.05, rng.uniform(0.5e-3, 2.9e-3, 120), 0.0)
    late[[3, 4, 115, 116]] = 2.5e-3  # near the ends, where the slope is most sensitive
    t, a = _logged(late)
    plain = abs(_ls(t, a) / RATE - 1.0)
    robust = abs(turn_rate(t, a, Q_PSI, Q_T) / RATE - 1.0)
    assert plain > 1e-6 and robust < 1e-9, (plain, robust)


def test_a_symmetric_jitter_of_one_quantum_stays_unbiased() -> None:
    errs = []
    for seed in range(20):
        t, a = _logged(np.zeros(120), 1.0e-3, seed)
        errs.append(turn_rate(t, a, Q_PSI, Q_T) / RATE - 1.0)
    assert abs(np.mean(errs)) < 3 * np.std(errs) / np.sqrt(20) + 1e-9, errs


def test_a_cluster_of_one_quantum_late_stamps_is_screened_out() -> None:
    """Eleven stamps 1–2 ms late, seven of them in the last 16 samples (simulated bib at
    1 ms mean latency, run 3's D10: `benchmarks/pc_stamps_coverage.py`): about the
    tilted least-squares slope the residuals' trend swelled σ_e and the screen kept
    them, the rate 2.2e-5 off; about the median slope it leaves them out."""
    late = np.zeros(120)
    late[[58, 75, 104, 105, 106, 107, 115, 116]] = 1e-3
    late[[77, 117]] = 2e-3
    t, a = _logged(late)
    assert abs(_ls(t, a) / RATE - 1.0) > 1e-5
    assert abs(turn_rate(t, a, Q_PSI, Q_T) / RATE - 1.0) < 1e-12


@pytest.mark.parametrize("rows", [{119: 2}, {117: 1, 118: 2, 119: 1}, {0: 2}, {0: 1, 119: 2}])
def test_bib_realised_rate_ignores_end_stamps_late_under_the_repair_limit(
    tmp_path: Path, rows: dict[int, int]
) -> None:
    """bib's D33 (30 deg/s, 12 s) with its last or first stamps 1–2 ms late, under the
    repair's limit (3 ms at 30 deg/s: not repaired, no warning): the realised rate the
    canonical formulas divide by is the on-time run's (before, its ends were the first
    and last logged samples: 2 ms off over 12 s is 1.7e-4, canonical gyro β up to 12σ
    off on simulated bib at 1 ms mean latency, benchmarks/pc_stamps_coverage.py)."""
    raw = read_data(BIB, _plant(tmp_path, _late(rows)))
    got = collect(BIB, raw, specs_from_service(BIB), quiet=True)
    assert raw.warnings == []
    clean = collect(BIB, read_data(BIB, EXAMPLES / "bib" / "data"), specs_from_service(BIB))
    # the stamps step off the uniform grid: the times go on the sample clock, whose period
    # three 1–2 ms end stamps tilt by 2e-8 (within their rounding, so fitted): its own σ
    assert got.clock is not None
    bound = 3.0 * got.clock.relative_sigma + 1e-12
    assert got.realised_rate["D33"] == pytest.approx(clean.realised_rate["D33"], rel=bound)
