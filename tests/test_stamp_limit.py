"""One step limit per position, shared by the stamp repair and the step check
(`strapcal.fit.stamp_limit`), and a late first stamp left out as the tail's mirror:
a position read in many chunks gets the verdict and the repaired samples of the same
position read at once."""

from __future__ import annotations

from pathlib import Path

import numpy as np
import pytest
from conftest import EXAMPLES
from strapcal.errors import StrapcalError
from strapcal.fit import stamp_bursts, stamp_limit
from strapcal.fit.channels import specs_from_service
from strapcal.fit.collect import collect
from strapcal.fit.stamp_bursts import MAX_BURST
from strapcal.readers import read_data
from test_angle_steps import RATE, _turn
from test_stamp_bursts import BIB as BIB_SERVICE
from test_stamp_bursts import LOST, _check, _late, _plant


def _pc_latency(
    n: int, seed: int, mean: float, head: bool = False, rate: float = 0.02
) -> np.ndarray:
    """(n,) s of PC stamp latency: bursts of 1–4 late stamps (`rate` of the samples
    start one), each late by an exponential of `mean` s (as benchmarks/pc_stamps.py)."""
    rng = np.random.default_rng(seed)
    late, k = np.zeros(n), 0 if head else 1
    while k < n:
        if rng.random() < rate:
            b = int(rng.integers(1, MAX_BURST + 1))
            late[k : k + b] = rng.exponential(mean, size=len(late[k : k + b]))
            k += b + 1
        else:
            k += 1
    return late


def _stamped(n: int, seed: int, mean: float, head: bool = False):
    """A 10 Hz turn of n samples (ms, µdeg fields) with PC stamp latency."""
    t, a = _turn(n=n, seed=seed)
    return np.round((t + _pc_latency(n, 100 + seed, mean, head)) * 1e3) / 1e3, a


def _verdict(t: np.ndarray, a: np.ndarray, chunk: int):
    """('ok', [(sample, repaired time, head, tail)]) or ('refused', reason)."""
    try:
        late = _check(t, a, chunk)
    except StrapcalError as err:
        return "refused", err.reason
    return "ok", [(k, s.repaired, s.head, s.tail) for k, s in late]


@pytest.mark.parametrize("mean", [5e-3, 10e-3, 20e-3])  # ℓ ≈ 8 ms here
def test_chunked_and_unchunked_reads_agree(monkeypatch, mean: float) -> None:
    """600-sample turns with PC latency, the limit estimated from the first 100 steps
    (as from 4096 of a 72 s dwell at 1 kHz): read in chunks of 50, 37, 23 or at once, the
    same verdict and the same repaired samples and times, bit for bit; before (each
    chunk its own ℓ) chunks of 50 were refused where the whole read was accepted."""
    monkeypatch.setattr(stamp_limit, "REF_STEPS", 100)
    accepted = repaired = 0
    for seed in range(12):
        t, a = _stamped(600, seed, mean, head=seed % 2 == 0)
        whole = _verdict(t, a, 10_000)
        for chunk in (50, 37, 23):
            assert _verdict(t, a, chunk) == whole, (seed, chunk)
        accepted += whole[0] == "ok"
        repaired += len(whole[1]) if whole[0] == "ok" else 0
    assert accepted == 12 and repaired > 12  # the repairs are exercised, none refused


def test_chunked_and_unchunked_refuse_a_jump_alike(monkeypatch) -> None:
    monkeypatch.setattr(stamp_limit, "REF_STEPS", 40)
    t, a = _turn(n=300, jump_s=0.02)
    whole = _verdict(t, a, 10_000)
    assert whole[0] == "refused" and "a time column that jumps" in whole[1]
    assert _verdict(t, a, 50) == _verdict(t, a, 23) == whole


@pytest.mark.parametrize("first", [1, 2, MAX_BURST])
def test_the_first_samples_off_are_left_out(first: int) -> None:
    """The first `first` stamps 20 ms late, or the clock 20 ms behind until sample
    `first` + 1: the same to the data (no earlier step), left out either way."""
    t, a = _turn()
    t[:first] += 0.02
    late = _check(t, a)
    assert [k for k, _ in late] == list(range(1, first + 1)), late
    assert all(s.head for _, s in late)
    for k, s in late:  # on the angle's line at the rate after them
        assert s.repaired == pytest.approx(t[first] - (a[first] - a[k - 1]) / RATE, abs=2e-3)


def test_a_clock_step_after_the_first_samples_is_refused() -> None:
    t, a = _turn()
    t[: MAX_BURST + 1] += 0.02
    with pytest.raises(StrapcalError, match="a time column that jumps"):
        _check(t, a)


def test_bib_chunked_read_has_the_whole_reads_warnings_and_sums(tmp_path: Path, monkeypatch):
    """bib's D33 with late stamps at its start, middle and end, the limit from its first
    40 steps, read in chunks of 50 (71 + 49 samples) and at once: the same warnings,
    the same samples in the fit and the same realised rate (the fit's inputs differ at
    1e-7 between the two reads whatever the stamps: the turn's rate is each chunk's
    slope, `turn_rate`). The first stamp is 30 ms late, off the sample grid by more than a
    quarter period, and record 91 is lost (the stamps do not confirm the records'
    order): D33 keeps its stamps and is repaired (`strapcal.fit.sample_clock`, its fifth
    warning)."""
    monkeypatch.setattr(stamp_limit, "REF_STEPS", 40)
    rows = {0: 30, 44: 20, 45: 9, 69: 7, 70: 12, 71: 5, 119: 8}
    data = _plant(tmp_path, _late(rows, LOST))
    got = []
    for chunk in (50, 65536):
        raw = read_data(BIB_SERVICE, data, chunk_samples=chunk)
        got.append((raw.warnings, collect(BIB_SERVICE, raw, specs_from_service(BIB_SERVICE))))
    (w50, c50), (w, c) = got
    assert w50 == w and len(w) == 5 and "its time stamps are kept" in w[4], w
    assert w[0].startswith(
        "bib_179.csv: position D33: sample 1 (t = 0 s logged), the position's first"
    )
    a, b = c50.accumulator.stats(), c.accumulator.stats()
    assert a.count == b.count
    assert c50.realised_rate["D33"] == pytest.approx(c.realised_rate["D33"], rel=1e-12)


def test_bib_clean_example_is_unchanged_by_the_shared_limit() -> None:
    """No stamp of the shipped bib data is repaired, read at once or in chunks of 50."""
    for chunk in (50, 65536):
        raw = read_data(BIB_SERVICE, EXAMPLES / "bib" / "data", chunk_samples=chunk)
        collect(BIB_SERVICE, raw, specs_from_service(BIB_SERVICE), quiet=True)
        assert raw.warnings == []


def test_a_cluster_longer_than_the_hold_is_decided_alike(monkeypatch) -> None:
    """Late events on 15 % of the samples (10 ms mean) chain off steps into clusters
    longer than the carried HOLD_MAX (50 here, as 1 024 of a long dwell): read in chunks
    of 50, 37, 23 or at once, the same verdict and repaired samples. Before (a cluster
    over HOLD_MAX decided as the chunk's programme stood), seed 0 read in chunks of 23
    had 70 samples repaired where the whole read has 72; now the chunk decides up to
    the cluster's last cut (no window crosses it), which the later steps cannot change."""
    monkeypatch.setattr(stamp_limit, "REF_STEPS", 100)
    monkeypatch.setattr(stamp_bursts, "HOLD_MAX", 50)
    for seed in range(40):
        t, a = _turn(n=600, seed=seed)
        late = _pc_latency(600, 100 + seed, 10e-3, rate=0.15)
        t = np.round((t + late) * 1e3) / 1e3
        whole = _verdict(t, a, 10_000)
        for chunk in (50, 37, 23):
            assert _verdict(t, a, chunk) == whole, (seed, chunk)
