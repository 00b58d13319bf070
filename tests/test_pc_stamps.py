"""PC time stamps in the simulator (`strapcal.simulate.pc_stamps`) and a turn's rate σ
from its stamps' own scatter (`strapcal.fit.turn_rate.rate_sigmas`).

The simulator wrote stamps on the exact sample grid, which bib's millisecond field
does not round: no run carried the rounding or jitter of a real log. With them, a
30 °/s bib turn's least-squares rate scatters by σ_e/√Σ(t−t̄)² (≈ 8e-6 at 1 ms
stamps jittered by 0.5 ms) and its end-points' rate L/T by √2·σ_e/T (≈ 5e-5): the
order of the stand's rate accuracy (1e-5), and in no printed σ yet.
"""

from __future__ import annotations

import dataclasses

import numpy as np
import pytest
from conftest import EXAMPLES
from strapcal.fit.turn_rate import _ls, realised_rate, turn_line
from strapcal.service.loader import load_service_file
from strapcal.simulate.files import simulate_readings
from strapcal.simulate.inmemory import simulated_raw
from strapcal.simulate.pc_stamps import PcStamps
from strapcal.simulate.truth import ChannelNoise, load_truth

Q_PSI = np.radians(1e-6)  # bib's µdeg table angle


@pytest.fixture(scope="module")
def bib():
    sf = load_service_file(str(EXAMPLES / "bib" / "service.xml"))
    truth = load_truth(str(EXAMPLES / "bib" / "truth.xml"), sf)
    return sf, dataclasses.replace(truth, noise=tuple(ChannelNoise() for _ in truth.noise))


def _first(sf, kind: str):
    return next(p for p in sf.plan.positions if (p.kind == "static") == (kind == "static"))


def test_default_stamps_are_the_exact_sample_grid(bib) -> None:
    sf, truth = bib
    pos = _first(sf, "turn")
    sim = simulate_readings(sf, truth, pos, 1)
    n = max(int(round(pos.duration * sf.interface.sample_rate)), 1)
    assert truth.stamps is None
    assert np.array_equal(sim.time, np.arange(n) / sf.interface.sample_rate)


def test_pc_stamps_are_true_instants_jittered_and_rounded(bib) -> None:
    sf, truth = bib
    q = 1e-3
    st = dataclasses.replace(truth, stamps=PcStamps(q, 0.5e-3, 50e-6))
    turn, static = _first(sf, "turn"), _first(sf, "static")
    sim, exact = simulate_readings(sf, st, turn, 4), simulate_readings(sf, truth, turn, 4)
    steps = sim.time / q
    assert np.all(np.abs(steps - np.rint(steps)) < 1e-6)  # whole quanta
    # off the grid by the phase (< q), the clock's drift and the jitter's rounding
    off = sim.time - exact.time * (1.0 + 50e-6)
    assert np.ptp(off) > q and np.all(np.abs(off - np.median(off)) < 6 * 0.5e-3 + q)
    # the turn's angle is taken at the true instants, not the stamps
    assert not np.array_equal(sim.table_angle, exact.table_angle)
    # a static position's readings do not depend on when they were stamped
    a, b = simulate_readings(sf, st, static, 4), simulate_readings(sf, truth, static, 4)
    assert np.array_equal(a.readings, b.readings)
    with pytest.raises(ValueError, match="q_t > 0"):
        PcStamps(0.0)


def rate_sigmas(t: np.ndarray, angle: np.ndarray, rate: float) -> tuple[float, float]:
    """Relative 1σ of a turn's least-squares rate and of its end-points' L/T when its
    stamps t_k = τ_k + e_k carry independent errors of σ_e (ψ_k = ω·τ_k):
    σ_e/√Σ(t−t̄)² and √2·σ_e/T, σ_e the scatter of e = t − ψ/ω̂ (n − 2 dof)."""
    e = t - angle / rate
    e = e - e.mean()
    s_e = np.sqrt(e @ e / (len(t) - 2))
    dt = t - t.mean()
    return s_e / np.sqrt(dt @ dt), np.sqrt(2.0) * s_e / (t[-1] - t[0])


def _turn_rates(sf, truth, stamps: PcStamps, draws: int):
    """(LS rates, end-point rates over every sample, the white σ estimates: (draws, 2))
    of bib's first turn as logged (simulated_raw: the fields' rounding), `draws` seeds."""
    st = dataclasses.replace(truth, stamps=stamps)
    at = next(k for k, p in enumerate(sf.plan.positions) if p.kind != "static")
    ls, ends, sig = [], [], []
    for seed in range(draws):
        chunk = next(iter(simulated_raw(sf, st, seed).positions[at].chunks()))
        t, a = chunk.time, np.unwrap(chunk.table_angle)
        rate = _ls(t, a)
        ls.append(rate)
        ends.append(realised_rate((t[0], a[0]), (t[-1], a[-1])))
        sig.append(rate_sigmas(t, a, rate))
    return np.array(ls), np.array(ends), np.array(sig)


@pytest.mark.parametrize(
    "stamps",
    [PcStamps(1e-3, 0.5e-3), PcStamps(1e-3, 1e-3, 50e-6), PcStamps(10e-3, 5e-3)],
    ids=["1ms-j0.5", "1ms-j1-clock50ppm", "10ms-j5"],
)
def test_jittered_stamps_scatter_the_rate_as_independent_errors(bib, stamps) -> None:
    """With a jitter of half a quantum or more the rounding errors are independent: the
    rate's spread over draws is the white formula's (the brief's estimate), and the
    ends' several times the slope's."""
    sf, truth = bib
    ls, ends, sig = _turn_rates(sf, truth, stamps, 300)
    rel_ls, rel_ends = np.std(ls / ls.mean(), ddof=1), np.std(ends / ends.mean(), ddof=1)
    # 300 draws: an sd's own relative σ is 1/√600 ≈ 4 %, the band ±15 % is ~3.7 of them
    assert 0.85 < rel_ls / np.median(sig[:, 0]) < 1.15
    assert 0.85 < rel_ends / np.median(sig[:, 1]) < 1.15
    assert rel_ends > 3 * rel_ls
    # …and the order the stand's rate accuracy (1e-5) is given at
    assert rel_ls > 2e-6 and rel_ends > 1e-5


def test_rounding_of_a_drifting_grid_is_a_sawtooth_not_white(bib) -> None:
    """Without jitter, a device clock 50 ppm off the PC's moves bib's 10 Hz instants by
    0.6 ms over a 12 s turn: the stamps stay on the device's grid until one whole
    quantum flips, so the slope sees the clock's error (≈ 5e-5), many times what the
    white formula gives from the same stamps' scatter."""
    sf, truth = bib
    ls, _, sig = _turn_rates(sf, truth, PcStamps(1e-3, 0.0, 50e-6), 100)
    rel_ls = np.std(ls / ls.mean(), ddof=1)
    assert rel_ls > 3 * np.median(sig[:, 0]) and rel_ls > 2e-5


def test_exact_stamps_give_no_rate_scatter(bib) -> None:
    """On the exact grid (the shipped examples) the σ from the stamps is the angle's
    rounding alone: far below the stand's rate accuracy."""
    sf, truth = bib
    at = next(k for k, p in enumerate(sf.plan.positions) if p.kind != "static")
    chunk = next(iter(simulated_raw(sf, truth, 1).positions[at].chunks()))
    t, a = chunk.time, np.unwrap(chunk.table_angle)
    rate, on = turn_line(t, a, Q_PSI, 1e-3)
    assert on.all()
    s_ls, s_ends = rate_sigmas(t, a, rate)
    assert s_ls < 1e-7 and s_ends < 1e-6
